//! The stages of the data flow, each from a checked `Design`: the legs' trajectories, the cams, the drive's
//! strength checks, the design walked (`walk`: its loads), and one design analysed once (`analysis`).
//!
//! `stages` imports `core`, `io`, `math` and `design`; never `study`, `optimize` or anything above them.

pub mod analysis;
pub mod cam;
pub mod drive;
pub mod trajectory;
pub mod walk;
