//! Studies of a given cam and of other drives: what a design does when something about it changes.
//!
//! - `cam_profile`: a cam as a periodic function r2(psi) of the cam-frame angle, from a synthesized cam
//!   or a CSV table, with Fourier interpolation between the samples.
//! - `forward`: the loop solved the other way, cam known: the hip curve theta4(t) a cam produces with a
//!   possibly changed linkage (brief section 6).
//! - `step_length`: the step-length study, one link length or pivot coordinate of the hip's or the
//!   knee's linkage changed by a list of offsets, both legs forward-solved, hip (and knee) figures and
//!   the kinematic step length, knee locked (and knee flexed, for a design with a knee cam).
//! - `four_bar_drive`: the older prototype's four-bar hip drive against a design's target trajectory.
//! - `charts`: SVG plots of both.
//! - `error`: bad input to a study; `joint_names`: the JSON names of a knee cam's figures.
//! - `tolerance`: the tolerance study, a seeded Monte Carlo, worst-case corners and sensitivities of
//!   the as-built machine (manufacturing tolerances of links, pivots, cam, roller and guide).
//!
//! Depends on `kinematics`, `design`, `trajectory`, `cam`, `plot` and `dynamics::body` (the thigh length
//! of the knee-flexed step length); nothing depends on it but the CLI and the pipeline.

pub mod cam_profile;
pub mod charts;
mod error;
pub mod forward;
pub mod four_bar_drive;
mod joint_names;
pub mod step_length;
mod text;
pub mod tolerance;

pub use cam_profile::{CamProfile, ProfileError};
pub use charts::{four_bar_svg, step_length_svg};
pub use error::StudyError;
pub use forward::{
    design_crank_branch, CamGuide, ForwardCurve, ForwardPoint, ForwardProblem, ForwardReport,
    ForwardSample, ForwardStop,
};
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
pub use text::{
    forward_csv, forward_text, four_bar_csv, four_bar_text, linkage_text, serde_name,
    step_length_csv, step_length_text,
};
