//! Studies of a given cam and of other drives: what a design does when something about it changes.
//!
//! - `forward`: a synthesized cam as a profile (`math::kinematics::CamProfile`) and the report of
//!   `gaitcam study forward`, the hip curve a cam produces with a possibly changed linkage (brief
//!   section 6; the solve is `math::kinematics::cam_forward`) against the design's.
//! - `step_length`: the step-length study, one link length or pivot coordinate of the hip's or the
//!   knee's linkage changed by a list of offsets, both legs forward-solved, hip (and knee) figures and
//!   the kinematic step length, knee locked (and knee flexed, for a design with a knee cam).
//! - `four_bar_drive`: the older prototype's four-bar hip drive against a design's target trajectory.
//! - `error`: bad input to a study; `joint_names`: the JSON names of a knee cam's figures.
//! - `tolerance`: the tolerance study, a seeded Monte Carlo, worst-case corners and sensitivities of
//!   the as-built machine (manufacturing tolerances of links, pivots, cam, roller and guide).
//! - their text, CSV and SVG plots: `render::text::study`, `render::charts::study`.
//!
//! Depends on `kinematics`, `design`, `trajectory`, `cam`, `plot` and `dynamics::body` (the thigh length
//! of the knee-flexed step length); nothing depends on it but the CLI and the pipeline.

mod error;
pub mod forward;
pub mod four_bar_drive;
mod joint_names;
pub mod step_length;
pub mod tolerance;

pub use error::StudyError;
pub use forward::{cam_leg_profile, ForwardPoint, ForwardReport};
pub use four_bar_drive::{
    fit_phase, CrankDirection, DriveComparison, DriveSample, DriveStop, FourBarDrive, FourBarTarget,
};
pub use joint_names::joint_named;
pub use step_length::{
    kinematic_step_length_m, knee_flexed_step_length_m, sole_point_x_m, step_length_study,
    CurvePoint, DesignLeg, HipFigures, JointCams, KneeStepLength, KneeVariant, LegResult,
    StepLengthSettings, StepLengthStudy, StepLengthVariant, StudyVariable, UnknownVariable,
    VariantFailure, WINTER_TOE_OFF_FRACTION,
};
