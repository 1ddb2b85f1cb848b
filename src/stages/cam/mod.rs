//! The cams of the joints (hip, and knee for the knee-release variants): synthesis from the joint's
//! trajectory, groove geometry and every kinematic check, by one code path for either joint
//! ([`CamSettings`] says which joint, linkage, roller and drive phase).
//!
//! - `settings`: what a joint's synthesis needs ([`CamSettings`]); `leg`: one leg's cam ([`CamLeg`]);
//!   `stage`: both legs' ([`CamStage`]).
//! - `synthesis`: theta4(t) -> r2, theta3 at every sample (Newton, checked against the closed form), and
//!   from the analytic derivatives the pitch curve, flanks, pressure and transmission angles, SVAJ.
//! - `geometry`: the pitch curve in the cam frame, curvature, true offsets, pressure angle formula.
//! - `intersection`: self-intersection of a closed polyline (a groove flank).
//! - `checks`: the kinematic checks against the design's limits.
//! - `pair`: are the two legs' cams one profile turned by half a revolution?
//! - `summary`: the JSON contract (its text and SVG plots: `render::text::cam`, `render::charts::cam`).
//! - `cause`: why a cam cannot be made, in a few words ([`Infeasible::cause`]).
//!
//! Equations: `docs/theory.md`.

mod cause;
pub mod checks;
pub mod geometry;
pub mod intersection;
mod leg;
pub mod pair;
mod settings;
pub mod stage;
pub mod summary;
pub mod synthesis;

pub use checks::{kinematic_checks, FlankDefect};
pub use leg::{synthesize_cam, CamLeg};
pub use pair::{compare_legs, LegComparison};
pub use settings::CamSettings;
pub use stage::{legs_synthesized_on_this_thread, points_csv, run_cam_stage, CamStage};
pub use summary::{
    infeasible_report, CamLegSummary, CamReport, InfeasibleReport, KneeCamReport, PointSummary,
};
pub use synthesis::{point_at, stride_fractions, synthesize_points, CamPoint, Infeasible};

#[cfg(test)]
pub(crate) mod knee_tests;
#[cfg(test)]
mod tests;
