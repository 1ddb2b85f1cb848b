//! `gaitcam check`: the strength and drive checks of both legs (and of the knee cams), with the cams'
//! kinematic checks counted.

use crate::design::Design;
use crate::stages::analysis::{Analysis, AnalysisError};
use crate::stages::drive::DriveStage;

/// Why the checks could not run (bad input or internal failure; exit 2).
#[derive(Debug, thiserror::Error)]
pub enum CheckJobError {
    /// The design could not be analysed.
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
    /// The cams were made and the PGO walks, yet no strength checks ran (a bug).
    #[error("internal error: the strength checks did not run")]
    NotRun,
}

/// The checks of a design, or why they could not be made.
#[derive(Debug)]
pub enum Checked {
    /// No strength checks: the cams cannot be made, or the PGO does not walk (exit 1).
    NotChecked {
        /// Why, in one line.
        message: String,
    },
    /// The strength and drive checks.
    Checked {
        /// The drive stage: every strength and drive check (`--format json` prints it).
        drive: DriveStage,
        /// Every kinematic check of the hip and knee cams passes.
        kinematics_pass: bool,
        /// Problems to report beside the checks, one line each.
        problems: Vec<String>,
        /// Every check passes and every cam could be made.
        passes: bool,
        /// Some check could not be evaluated.
        not_evaluated: bool,
    },
}

/// Every check of `design`.
pub fn check(design: &Design) -> Result<Checked, CheckJobError> {
    let mut analysis = Analysis::full(design)?;
    let cams = match (&analysis.cams, &analysis.drive) {
        (Ok(c), Some(_)) => c,
        (Err(e), _) => {
            let message = format!("infeasible design: {e}");
            return Ok(Checked::NotChecked { message });
        }
        (Ok(_), None) => {
            return match analysis.loads.walking_check() {
                Some(c) => Ok(Checked::NotChecked {
                    message: format!("{}: {}", c.description, c.note.unwrap_or_default()),
                }),
                None => Err(CheckJobError::NotRun),
            }
        }
    };
    // The knee cams' kinematic checks count too; knee cams that cannot be made leave the hip's shaft and
    // drive without their torque, so the check says so and fails.
    let mut problems = Vec::new();
    if let Some(Err(e)) = analysis.knee.as_ref().map(|k| &k.cams) {
        problems.push(format!(
            "knee cam: infeasible design: {e}; its strength checks, and its torque on the hip cam's shaft, were not run"
        ));
    }
    let kinematics_pass = cams.all_pass() && analysis.knee.as_ref().is_none_or(|k| k.all_pass());
    let drive = analysis.drive.take().ok_or(CheckJobError::NotRun)?;
    let not_evaluated = drive
        .legs
        .values()
        .chain(drive.knee.values())
        .any(|r| !r.not_evaluated.is_empty());
    Ok(Checked::Checked {
        passes: drive.all_pass && kinematics_pass && problems.is_empty(),
        drive,
        kinematics_pass,
        problems,
        not_evaluated,
    })
}
