//! What stops a study: bad input or an internal failure ([`StudyJobError`], exit 2), or the design's cams
//! that cannot be synthesized ([`NoCams`], an outcome: exit 1).

use crate::core::legs::Joint;
use crate::design::Design;
use crate::stages::cam::{CamSettings, Infeasible};
use std::path::PathBuf;

/// Why a study could not run (bad input or internal failure; exit 2).
#[derive(Debug, thiserror::Error)]
pub enum StudyJobError {
    /// The study's settings or input are bad.
    #[error(transparent)]
    Study(#[from] crate::study::StudyError),
    /// The design could not be analysed.
    #[error(transparent)]
    Analysis(#[from] crate::stages::analysis::AnalysisError),
    /// The design's gait could not be fitted.
    #[error(transparent)]
    Gait(#[from] crate::math::gait::GaitError),
    /// A linkage's geometry is meaningless.
    #[error(transparent)]
    Geometry(#[from] crate::math::kinematics::GeometryError),
    /// The walking model could not be built.
    #[error(transparent)]
    Dynamics(#[from] crate::math::dynamics::DynamicsError),
    /// A chart could not be drawn.
    #[error(transparent)]
    Plot(#[from] crate::io::plot::PlotError),
    /// A file could not be written.
    #[error(transparent)]
    Write(#[from] crate::io::output::WriteError),
    /// A JSON document would carry a non-finite number.
    #[error(transparent)]
    NonFinite(#[from] crate::io::output::NonFinite),
    /// A value could not be serialised (a bug).
    #[error(transparent)]
    Serialize(#[from] serde_json::Error),
    /// `--joint knee` on a design without a knee cam.
    #[error("--joint knee: the design {design} has no [knee-cam] section")]
    NoKneeCam {
        /// The design's name.
        design: String,
    },
    /// The imported cam could not be read.
    #[error("--cam: cannot read \"{}\": {source}", path.display())]
    CamRead {
        /// The cam table's path.
        path: PathBuf,
        /// The cause.
        source: crate::io::input::ReadError,
    },
    /// The imported cam is not a profile.
    #[error("{}: {source}", path.display())]
    Profile {
        /// The cam table's path.
        path: PathBuf,
        /// The cause.
        source: crate::math::kinematics::ProfileError,
    },
    /// A list of release timings is out of range.
    #[error("{0}")]
    ReleaseTimings(String),
    /// A leg's cam is missing from the cam stage (a bug).
    #[error("internal error: the cam stage did not synthesize both legs")]
    LegMissing,
}

/// The design's cams cannot be synthesized, so there is nothing to study (an outcome: exit 1).
#[derive(Debug, Clone)]
pub struct NoCams {
    /// Why, in one line.
    pub message: String,
}

impl NoCams {
    /// The hip cams cannot be synthesized.
    pub fn hip(infeasible: &Infeasible) -> Self {
        NoCams {
            message: format!("the design's cams cannot be synthesized: {infeasible}"),
        }
    }

    /// The knee cams cannot be synthesized.
    pub fn knee(infeasible: &Infeasible) -> Self {
        NoCams {
            message: format!("the design's knee cams cannot be synthesized: {infeasible}"),
        }
    }
}

/// The cam settings of `design`'s cam of `joint`, or the error naming `[knee-cam]` when it has none.
pub fn joint_settings(design: &Design, joint: Joint) -> Result<CamSettings, StudyJobError> {
    match joint {
        Joint::Knee => CamSettings::knee(design).ok_or_else(|| StudyJobError::NoKneeCam {
            design: design.name.clone(),
        }),
        _ => Ok(CamSettings::from_design(design)),
    }
}
