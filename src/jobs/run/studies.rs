//! The studies of a run, after the optimizer: its Pareto front (cam size against peak follower force, for
//! the roller the optimizer chose: `jobs::optimize::pareto_front`, the front of `gaitcam optimize
//! --pareto`) and the step-length study of the design's cams
//! (brief section 6, `study::step_length`), each written as JSON and SVG.
//!
//! A study that cannot be made is an outcome, not an error: its reason goes to the run's summary and the
//! report, and the run writes everything else (exit codes as before: a study never makes a run exit 1
//! or 2).

use super::files::json;
use super::RunError;
use crate::core::units::display;
use crate::design::Design;
use crate::io::output::OutputFile;
use crate::io::plot::render_svg;
use crate::optimize::pareto::{pareto_chart, ParetoPoint};
use crate::optimize::roller::Optimized;
use crate::optimize::{OptimizeSpec, Status};
use crate::render::charts::study::step_length_svg;
use crate::render::html::studies::{PARETO_JSON, PARETO_SVG, STEP_LENGTH_JSON, STEP_LENGTH_SVG};
use crate::stages::analysis::Analysis;
use crate::stages::cam::CamSettings;
use crate::study::StudyVariable;
use crate::study::{step_length_study, JointCams, StepLengthSettings, StepLengthStudy};

/// Designs on a run's Pareto front, each a whole optimization (`gaitcam optimize --pareto N` draws
/// more): 5 keep the run's added time near 2 s (docs/performance.md).
pub const RUN_PARETO_POINTS: usize = 5;

/// The link a run's step-length study changes: the crank length r4, moving the coupler-crank joint as
/// the study did (brief section 6).
pub const RUN_STEP_LENGTH_VARIABLE: StudyVariable = StudyVariable::R4;

/// The offsets of a run's step-length study: the study's 0.2 cm and 0.5 cm each way (brief section 6),
/// and the design itself, m.
pub const RUN_STEP_LENGTH_OFFSETS_M: [f64; 5] = [-0.005, -0.002, 0.0, 0.002, 0.005];

/// Why a run's study was not made (an outcome: the run goes on and says so).
#[derive(Debug, Clone, thiserror::Error)]
pub enum NotMade {
    /// The optimizer found no feasible design.
    #[error("the optimizer found no feasible design to start the front from")]
    NoFeasibleStart,
    /// The design's cams cannot be made.
    #[error("the design's cams cannot be made (the verdict says why)")]
    NoCams,
    /// The design's knee cams cannot be made.
    #[error("the design's knee cams cannot be made (the verdict says why)")]
    NoKneeCams,
    /// A leg's cam is missing from the cam stage (a bug).
    #[error("the cam stage did not synthesize both legs")]
    LegMissing,
    /// The study or its files failed.
    #[error(transparent)]
    Failed(std::sync::Arc<RunError>),
}

impl<E: Into<RunError>> From<E> for NotMade {
    fn from(e: E) -> Self {
        NotMade::Failed(std::sync::Arc::new(e.into()))
    }
}

/// What a run's studies made, or why each could not be made.
#[derive(Debug, Clone)]
pub struct Studies {
    /// The Pareto front, or why not.
    pub pareto: Result<Vec<ParetoPoint>, NotMade>,
    /// The step-length study, or why not.
    pub step_length: Result<StepLengthStudy, NotMade>,
}

/// Runs both studies and adds their files and summary lines.
pub(super) fn study_files(
    design: &Design,
    analysis: &Analysis,
    spec: &OptimizeSpec,
    optimized: &Optimized,
    out: &mut Vec<OutputFile>,
    summaries: &mut Vec<String>,
) -> Studies {
    let pareto = pareto_files(design, analysis, spec, optimized, out);
    summaries.push(match &pareto {
        Ok(front) => pareto_summary(front, optimized),
        Err(e) => format!("Pareto front: NOT MADE: {e}"),
    });
    let step_length = step_length_files(design, analysis, out);
    summaries.push(match &step_length {
        Ok(s) => step_length_summary(s),
        Err(e) => format!("step-length study: NOT MADE: {e}"),
    });
    Studies {
        pareto,
        step_length,
    }
}

/// The front of the optimizer's design (its chosen roller) under the limits its optimization honoured,
/// every point re-checked (`jobs::optimize::pareto_front`, as `gaitcam optimize --pareto` draws it).
fn pareto_files(
    design: &Design,
    analysis: &Analysis,
    spec: &OptimizeSpec,
    optimized: &Optimized,
    out: &mut Vec<OutputFile>,
) -> Result<Vec<ParetoPoint>, NotMade> {
    if let Status::Infeasible { .. } = optimized.outcome.result {
        return Err(NotMade::NoFeasibleStart);
    }
    let front = crate::jobs::optimize::pareto_front(optimized, analysis, spec, RUN_PARETO_POINTS)?;
    let svg = render_svg(&pareto_chart(&front, &design.name))?;
    let bytes = json(PARETO_JSON, &front)?;
    out.push(OutputFile {
        name: PARETO_JSON.into(),
        bytes,
    });
    out.push(OutputFile {
        name: PARETO_SVG.into(),
        bytes: svg.into_bytes(),
    });
    Ok(front)
}

fn pareto_summary(front: &[ParetoPoint], optimized: &Optimized) -> String {
    let feasible: Vec<&ParetoPoint> = front.iter().filter(|p| p.feasible).collect();
    let span = |f: &dyn Fn(&ParetoPoint) -> f64, unit: &str| {
        let (lo, hi) = feasible
            .iter()
            .map(|p| f(p))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                (a.min(x), b.max(x))
            });
        format!("{} .. {}", display(lo, unit), display(hi, unit))
    };
    let roller = optimized
        .rollers
        .iter()
        .find(|r| r.chosen)
        .map(|r| format!(", roller {}", r.designation))
        .unwrap_or_default();
    let spans = if feasible.is_empty() {
        String::new()
    } else {
        format!(
            ", cam outer radius {} for peak follower force {}",
            span(&|p| p.cam_size_m, "m"),
            span(&|p| p.follower_force_n, "N"),
        )
    };
    format!(
        "Pareto front (cam size against peak follower force{roller}): {} designs, {} feasible{}{spans}; written {PARETO_JSON}",
        front.len(),
        feasible.len(),
        crate::optimize::pareto::recheck_words(front),
    )
}

/// The study of the design's own cams with the crank length changed.
fn step_length_files(
    design: &Design,
    analysis: &Analysis,
    out: &mut Vec<OutputFile>,
) -> Result<StepLengthStudy, NotMade> {
    let stage = analysis.cams.as_ref().map_err(|_| NotMade::NoCams)?;
    let hip_settings = CamSettings::from_design(design);
    let hip =
        JointCams::of(&hip_settings, &analysis.trajectories, stage).ok_or(NotMade::LegMissing)?;
    let knee = match &analysis.knee {
        Some(k) => {
            let knee_stage = k.cams.as_ref().map_err(|_| NotMade::NoKneeCams)?;
            Some(
                JointCams::of(&k.settings, &k.trajectories, knee_stage)
                    .ok_or(NotMade::LegMissing)?,
            )
        }
        None => None,
    };
    let settings = StepLengthSettings {
        variable: RUN_STEP_LENGTH_VARIABLE,
        offsets_m: RUN_STEP_LENGTH_OFFSETS_M.to_vec(),
        toe_off_fraction: design.gait.toe_off_fraction,
        joint: crate::core::legs::Joint::Hip,
    };
    let study = step_length_study(design, hip, knee, &settings)?;
    let svg = step_length_svg(&study)?;
    let bytes = json(STEP_LENGTH_JSON, &study)?;
    out.push(OutputFile {
        name: STEP_LENGTH_JSON.into(),
        bytes,
    });
    out.push(OutputFile {
        name: STEP_LENGTH_SVG.into(),
        bytes: svg.into_bytes(),
    });
    Ok(study)
}

fn step_length_summary(s: &StepLengthStudy) -> String {
    let steps: Vec<f64> = s
        .variants
        .iter()
        .filter_map(|v| v.step_length_raw_m)
        .collect();
    let (lo, hi) = steps
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    let unsolved = s.variants.iter().filter(|v| !v.solved).count();
    format!(
        "step-length study ({} changed by {} variants, cams kept): kinematic step length, locked knee {} .. {} (design {}){}; written {STEP_LENGTH_JSON}",
        s.variable,
        s.variants.len(),
        display(lo, "m"),
        display(hi, "m"),
        display(s.design_step_length_m, "m"),
        if unsolved == 0 {
            String::new()
        } else {
            format!(", {unsolved} variant(s) could not be solved")
        }
    )
}
