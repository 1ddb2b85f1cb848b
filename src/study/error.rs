//! Why a study cannot be made from its input (bad input: exit 2 from the CLI); outcomes such as "no
//! assembly" are values in the studies' reports.

use super::{tolerance, StudyVariable};
use crate::core::legs::Leg;
use crate::math::kinematics::ProfileError;
use crate::math::kinematics::{AssemblyFailure, GeometryError};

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
