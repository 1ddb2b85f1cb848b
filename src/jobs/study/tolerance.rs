//! `gaitcam study tolerance`: the design's `[tolerances]` in a seeded Monte Carlo over the as-built
//! machine, worst-case corners and the ranking of the tolerances (`study::tolerance`, docs/tolerance.md).

use super::failure::{NoCams, StudyJobError};
use crate::core::legs::Leg;
use crate::design::Design;
use crate::io::output::write_atomic;
use crate::render::charts::tolerance::tolerance_band_svg;
use crate::render::charts::tolerance::tolerance_histogram_svg;
use crate::stages::analysis::{Analysis, Scope};
use crate::study::tolerance::{tolerance_study, ToleranceSettings, ToleranceStudy};
use std::path::PathBuf;

/// Monte Carlo samples of a study when none are asked for.
pub const DEFAULT_SAMPLES: usize = 10_000;

/// Seed of the per-sample generators when none is given.
pub const DEFAULT_SEED: u64 = 1;

/// What to study.
#[derive(Debug, Clone)]
pub struct ToleranceRequest {
    /// Monte Carlo samples.
    pub samples: usize,
    /// Seed of the per-sample generators.
    pub seed: u64,
    /// The leg whose hip curve is studied, when not the design's data leg.
    pub leg: Option<Leg>,
    /// Draw the hip-curve band to this SVG file.
    pub band_plot: Option<PathBuf>,
    /// Draw the histogram of the peak hip error to this SVG file.
    pub histogram: Option<PathBuf>,
}

/// The study, with what did not run in one line each.
#[derive(Debug)]
pub struct Tolerance {
    /// The study.
    pub study: ToleranceStudy,
    /// The charts drawn: what, and where.
    pub plots: Vec<(&'static str, PathBuf)>,
    /// The as-built machines and corners that do not run, one line each.
    pub problems: Vec<String>,
}

/// The tolerance study of `design` as `request` asks, or why its cams cannot be made.
pub fn tolerance(
    design: &Design,
    request: &ToleranceRequest,
    progress: &mut dyn FnMut(&str),
) -> Result<Result<Tolerance, NoCams>, StudyJobError> {
    let settings = ToleranceSettings {
        samples: request.samples,
        seed: request.seed,
        leg: request.leg.unwrap_or(design.gait.data_leg),
    };
    settings.validate()?;
    let analysis = Analysis::of(design, &Scope::cams(&Leg::BOTH))?;
    let stage = match &analysis.cams {
        Ok(s) => s,
        Err(infeasible) => return Ok(Err(NoCams::hip(infeasible))),
    };
    let (Some(right), Some(left)) = (stage.leg(Leg::Right), stage.leg(Leg::Left)) else {
        return Err(StudyJobError::LegMissing);
    };
    progress(&format!("{} as-built machines", settings.samples));
    let study = tolerance_study(design, &analysis.trajectories, [right, left], &settings)?;
    let mut plots = Vec::new();
    if let Some(path) = &request.band_plot {
        write_atomic(path, tolerance_band_svg(&study)?.as_bytes(), true)?;
        plots.push(("band plot", path.clone()));
    }
    if let Some(path) = &request.histogram {
        write_atomic(path, tolerance_histogram_svg(&study)?.as_bytes(), true)?;
        plots.push(("histogram", path.clone()));
    }
    let mut problems = Vec::new();
    if let Some(f) = &study.first_failure {
        problems.push(format!(
            "{} of {} as-built machines do not run; first: {f}",
            study.failed_samples, study.samples
        ));
    }
    if study.worst_case.failed_corners > 0 {
        problems.push(format!(
            "{} worst-case corners do not run",
            study.worst_case.failed_corners
        ));
    }
    Ok(Ok(Tolerance {
        study,
        plots,
        problems,
    }))
}
