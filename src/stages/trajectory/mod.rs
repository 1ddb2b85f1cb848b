//! Hip trajectories of both legs, from the design's gait data and fit settings.
//!
//! The data leg's hip series (`[gait] data-leg`, the study's left hip by default) is fitted to the data
//! column as it is (negated first when the design says so, as the study did); the other leg's is made by
//! the design's opposite-leg rule: the study's circular shift of the samples before fitting, or an exact
//! half-stride phase shift of the fitted series. The stride fraction t is the data's: t = 0 is the data
//! leg's heel strike, the other leg's is a shift later (half a stride, or s / N). Each
//! leg's crank angle is theta4(t) = sign * series(t) * pi / 180, with sign = -1 for a negated fit, so that
//! theta4 is always the hip flexion angle in radians (brief section 2).
//!
//! - `legs`: the trajectory types; `joint`: building them from a design; `request`: a fit of a table
//!   (`gaitcam fit`); `summary`: the JSON and charts of a fit (its text: `render::text::trajectory`).

mod joint;
mod legs;
mod request;
mod summary;

pub use joint::{
    fit_joint_samples, hip_trajectories, joint_trajectories, knee_trajectories,
    opposite_heel_strike_fraction, shift_in_period,
};
pub use legs::{HipTrajectories, JointTrajectories, LegTrajectory};
pub use request::{run_fit, FitOutcome, FitRequest};
pub use summary::{fit_chart, fit_csv, hip_chart, key_point_series, FitSummary, TermJson};
