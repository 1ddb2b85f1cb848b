//! One analysis of a design, computed once and passed down: its trajectories, its loads, its cams (or
//! why they cannot be made) and the strength and drive checks of both legs.
//!
//! Every command that needs more than the design reads an [`Analysis`]: `gaitcam run` (the pipeline),
//! `cam`, `check`, `export`, the step-length and forward studies, the optimizer's starting point (its
//! strength limits, its roller selection, its drive parts) and the optimizer's re-check, which compares
//! the optimized design's checks with the starting design's. Each stage has one implementation with its
//! own inputs (`trajectory::hip_trajectories`, `cam::run_cam_stage`, `drive::run_drive_checks`); this
//! module only runs them in data-flow order, once:
//!
//! ```text
//! Design --hip_trajectories--> HipTrajectories
//! HipTrajectories + CamSettings --run_cam_stage--> CamStage | Infeasible (an outcome, not an error)
//! Design --LoadStage::of--> the PGO's walk and its LegLoads (or the load-case override, or "does not walk")
//! LoadStage --knee_loads--> the knee moments of a design's knee cams (KneeCams.loads)
//! Design + CamStage + LegLoads [+ KneeDrive] --run_drive_checks--> DriveStage (per leg: Strength report;
//!                                             per knee cam: its report, the shaft carrying both torques)
//! ```

pub mod knee;
pub mod loads;
pub use knee::KneeCams;
pub use loads::LoadStage;
mod chain;
#[cfg(test)]
pub(crate) use chain::tests;
pub use chain::{Analysis, AnalysisError, Scope};
