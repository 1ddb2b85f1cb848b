//! Studies of a given cam and of other drives: what a design does when something about it changes.
//!
//! - `forward`: a synthesized cam as a profile (`math::kinematics::CamProfile`) and the report of
//!   `gaitcam study forward`, the hip curve a cam produces with a possibly changed linkage (brief
//!   section 6; the solve is `math::kinematics::cam_forward`) against the design's.
//! - `step_length`: the step-length study, one link length or pivot coordinate of the hip's or the
//!   knee's linkage changed by a list of offsets, both legs forward-solved, hip (and knee) figures and
//!   the kinematic step length, knee locked (and knee flexed, for a design with a knee cam).
//! - `four_bar_drive`: the older prototype's four-bar hip drive against a design's target trajectory.
//! - their text, CSV and SVG plots: `render::text::study`, `render::charts::study`.
//! - `tolerance`: the tolerance study, a seeded Monte Carlo, worst-case corners and sensitivities of
//!   the as-built machine (manufacturing tolerances of links, pivots, cam, roller and guide).
//!
//! Depends on `kinematics`, `design`, `trajectory`, `cam`, `plot` and `dynamics::body` (the thigh length
//! of the knee-flexed step length); nothing depends on it but the CLI and the pipeline.

pub mod forward;
pub mod four_bar_drive;
pub mod step_length;
pub mod tolerance;

pub use forward::{cam_leg_profile, ForwardPoint, ForwardReport};
pub use four_bar_drive::{
    fit_phase, CrankDirection, DriveComparison, DriveSample, DriveStop, FourBarDrive, FourBarTarget,
};
pub use step_length::{
    kinematic_step_length_m, knee_flexed_step_length_m, sole_point_x_m, step_length_study,
    CurvePoint, DesignLeg, HipFigures, JointCams, KneeStepLength, KneeVariant, LegResult,
    StepLengthSettings, StepLengthStudy, StepLengthVariant, StudyVariable, VariantFailure,
    WINTER_TOE_OFF_FRACTION,
};

use crate::core::legs::Leg;
use crate::math::kinematics::{AssemblyFailure, GeometryError, ProfileError};

/// Bad input to a study (exit 2 from the CLI); outcomes such as "no assembly" are values in the reports.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StudyError {
    /// No offsets to study.
    #[error("offsets: give at least one offset")]
    NoOffsets,
    /// An offset that is NaN or infinite.
    #[error("offsets: {0} m is not a finite number")]
    NonFiniteOffset(f64),
    /// A toe-off fraction outside (0, 1).
    #[error("toe-off: must be a stride fraction in (0, 1), got {0}")]
    ToeOff(f64),
    /// An offset that makes the linkage meaningless (a link length at or below zero).
    #[error("{variable} offset {offset_m} m: {source}")]
    Variant {
        /// The variable.
        variable: StudyVariable,
        /// The offset, in metres.
        offset_m: f64,
        /// What is wrong with the changed linkage.
        source: GeometryError,
    },
    /// A cam that cannot be read as a profile.
    #[error("{0} leg cam: {1}")]
    Profile(Leg, ProfileError),
    /// The cam of the wrong leg.
    #[error("expected the {expected} leg's cam, got the {found} leg's")]
    WrongLeg {
        /// The leg expected.
        expected: Leg,
        /// The leg given.
        found: Leg,
    },
    /// The design's own linkage does not assemble at heel strike (its cam could not have been made).
    #[error("{0} leg: the design's linkage at heel strike: {1}")]
    DesignPose(Leg, AssemblyFailure),
    /// A Monte Carlo sample count out of range.
    #[error("--samples: must be 1 to {max}, got {0}", max = tolerance::MAX_TOLERANCE_SAMPLES)]
    ToleranceSamples(usize),
    /// The nominal machine of the tolerance study does not run on its own cam (an internal error).
    #[error("{0} leg: the nominal machine does not run on its cam: {1}")]
    NominalMachine(Leg, String),
    /// A target curve that cannot be compared with.
    #[error("four-bar target: {0}")]
    Target(String),
    /// A knee study of a design without a knee cam.
    #[error("--joint knee: the design has no [knee-cam] section")]
    NoKneeCam,
    /// The walking model's body (the thigh length of the knee-flexed step length) cannot be built.
    #[error("knee-flexed step length: {0}")]
    Body(crate::math::dynamics::body::BodyError),
}

/// A JSON value of one joint's figures with its names saying the joint: every object key with the word
/// `hip` (`hip_min_deg`, `aligned_hip_at_toe_off_deg`) gets the joint's name instead (`knee_min_deg`).
/// The hip's own values are returned unchanged, so hip outputs keep their names.
pub fn joint_named(value: serde_json::Value, joint: crate::core::legs::Joint) -> serde_json::Value {
    use serde_json::Value;
    if joint == crate::core::legs::Joint::Hip {
        return value;
    }
    let key = |k: String| {
        k.split('_')
            .map(|w| if w == "hip" { joint.name() } else { w })
            .collect::<Vec<_>>()
            .join("_")
    };
    match value {
        Value::Object(map) => Value::Object(
            map.into_iter()
                .map(|(k, v)| (key(k), joint_named(v, joint)))
                .collect(),
        ),
        Value::Array(items) => {
            Value::Array(items.into_iter().map(|v| joint_named(v, joint)).collect())
        }
        other => other,
    }
}
