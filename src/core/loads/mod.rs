//! Loads as vocabulary: what the mechanism must carry over one stride, and where those figures came
//! from. Below `strength` and `optimize`, which read loads only through [`LoadHistory`].
//!
//! Two sources fill it: the walking dynamics of the design's PGO (`stages::walk::loads`, one history per leg:
//! the engine's hip joint moment at its output samples over the last simulated stride, the peak hip
//! power and the peak ground force on that foot), or the design file's `[load-case]` when it is given as an
//! override (a peak hip moment applied at every phase, an envelope, or a hip-moment curve from a CSV file;
//! the study's simulated peak follower force, hip power and ground force).
//!
//! Conventions: the joint moment M ([`JointMoment`]) is the moment the drive applies to the leg about
//! the cam's joint (the hip pivot for the hip cam, the knee for a knee cam), counter-clockwise positive
//! (the sense of theta4 = the joint's flexion, `strength::load_path`); stride fractions t in [0, 1] are
//! the cam's clock (the argument of the leg's series, the same for both legs), so a history is read at
//! the same t as the cam's states.
//!
//! The Rust names are the joint's (`moment`, `power_peak_w`, `moment_n_m`); the JSON names stay those
//! of the hip cam, the first the files had (`hip_moment`, `hip_power_peak_w`, `hip_moment_n_m`).

mod history;
pub use history::{
    parse_hip_moment_csv, JointMoment, JointMomentAt, LegLoads, LoadError, LoadHistory, LoadSource,
    MomentSample, HIP_MOMENT_CELL_MAX_N_M,
};
