//! `gaitcam study step-length`: the design's cams kept, one link length or pivot coordinate changed by a
//! list of offsets, both legs forward-solved (brief section 6: `study::step_length`).

use super::failure::{joint_settings, NoCams, StudyJobError};
use crate::core::legs::{Joint, Leg};
use crate::design::Design;
use crate::io::output::write_atomic;
use crate::render::charts::study::step_length_svg;
use crate::stages::analysis::{Analysis, Scope};
use crate::stages::cam::CamSettings;
use crate::study::{
    step_length_study, JointCams, StepLengthSettings, StepLengthStudy, StudyVariable,
};
use std::path::PathBuf;

/// The study's default variable and offsets, as the command line shows and parses them: the crank r4
/// moved by -5 to +5 mm.
pub const DEFAULT_VARIABLE_TEXT: &str = "r4";
/// See [`DEFAULT_VARIABLE_TEXT`].
pub const DEFAULT_OFFSETS_TEXT: &str = "-5mm,-2mm,0mm,2mm,5mm";

/// What to change.
#[derive(Debug, Clone)]
pub struct StepLengthRequest {
    /// The link or pivot coordinate changed.
    pub variable: StudyVariable,
    /// The offsets from the design's value, m.
    pub offsets_m: Vec<f64>,
    /// The joint whose linkage is changed.
    pub joint: Joint,
    /// Toe-off as a fraction of the stride, when not the design's `gait.toe-off`.
    pub toe_off_fraction: Option<f64>,
    /// Draw the curves to this SVG file.
    pub plot: Option<PathBuf>,
}

/// The study, with each variant's failure in one line.
#[derive(Debug)]
pub struct StepLength {
    /// The study.
    pub study: StepLengthStudy,
    /// Where the curves were drawn, if asked.
    pub plot: Option<PathBuf>,
    /// Each variant and leg that could not be solved, one line each.
    pub problems: Vec<String>,
}

/// The study of `design` as `request` asks, or why its cams cannot be made.
pub fn step_length(
    design: &Design,
    request: &StepLengthRequest,
) -> Result<Result<StepLength, NoCams>, StudyJobError> {
    let settings = StepLengthSettings {
        variable: request.variable,
        offsets_m: request.offsets_m.clone(),
        toe_off_fraction: request
            .toe_off_fraction
            .unwrap_or(design.gait.toe_off_fraction),
        joint: request.joint,
    };
    settings.validate()?;
    if request.joint == Joint::Knee {
        joint_settings(design, Joint::Knee)?;
    }
    let analysis = Analysis::of(design, &Scope::cams(&Leg::BOTH))?;
    let stage = match &analysis.cams {
        Ok(s) => s,
        Err(infeasible) => return Ok(Err(NoCams::hip(infeasible))),
    };
    let hip_settings = CamSettings::from_design(design);
    let hip = JointCams::of(&hip_settings, &analysis.trajectories, stage)
        .ok_or(StudyJobError::LegMissing)?;
    let knee = match &analysis.knee {
        Some(k) => match &k.cams {
            Ok(knee_stage) => Some(
                JointCams::of(&k.settings, &k.trajectories, knee_stage)
                    .ok_or(StudyJobError::LegMissing)?,
            ),
            Err(infeasible) => return Ok(Err(NoCams::knee(infeasible))),
        },
        None => None,
    };
    let study = step_length_study(design, hip, knee, &settings)?;
    if let Some(path) = &request.plot {
        write_atomic(path, step_length_svg(&study)?.as_bytes(), true)?;
    }
    let mut problems = Vec::new();
    for v in &study.variants {
        let knee_failures = v.knee.iter().flat_map(|k| &k.failures);
        for (f, joint) in v
            .failures
            .iter()
            .map(|f| (f, "leg"))
            .chain(knee_failures.map(|f| (f, "knee")))
        {
            problems.push(format!(
                "{} {:+.1} mm: {} {joint}: {}",
                study.variable,
                1e3 * v.offset_m,
                f.leg,
                f.reason
            ));
        }
    }
    Ok(Ok(StepLength {
        study,
        plot: request.plot.clone(),
        problems,
    }))
}
