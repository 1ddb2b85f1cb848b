//! The main job itself: its errors, its report, and `run`: every stage on one design, then the run
//! folder written.

use crate::design::Design;
use crate::io::output::{
    check_folder_target, check_replaceable, refuse_inputs_inside, replace_folder, OutputFile,
    WriteError,
};
use crate::render::html::WhyNotMade;
use crate::stages::analysis::{Analysis, AnalysisError, LoadStage};
use crate::stages::cam::CamStage;
use crate::stages::trajectory::HipTrajectories;
use std::path::{Path, PathBuf};

/// Why a run stopped with an error (bad input or internal failure; exit code 2).
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The gait data could not be fitted.
    #[error("gait stage: {0}")]
    Gait(#[from] crate::math::gait::GaitError),
    /// The walking model could not be built.
    #[error("walking dynamics: {0}")]
    Dynamics(#[from] crate::math::dynamics::DynamicsError),
    /// The strength checks could not run (bad input).
    #[error("strength checks: {0}")]
    Strength(#[from] crate::math::strength::StrengthError),
    /// A study's settings were refused (a bug: the run's own).
    #[error(transparent)]
    Study(#[from] crate::study::StudyError),
    /// A chart could not be drawn.
    #[error(transparent)]
    Plot(#[from] crate::io::plot::PlotError),
    /// The optimizer could not run.
    #[error(transparent)]
    Optimize(#[from] crate::optimize::OptimizeError),
    /// The optimized design file could not be written or loaded again.
    #[error(transparent)]
    Recheck(#[from] crate::optimize::recheck::RecheckError),
    /// The optimized design file could not be written.
    #[error(transparent)]
    WriteDesign(#[from] crate::optimize::write::WriteDesignError),
    /// A file could not be written.
    #[error(transparent)]
    Write(#[from] WriteError),
    /// The report could not be rendered (a bug).
    #[error(transparent)]
    Report(#[from] crate::render::html::ReportError),
    /// A JSON document or CSV table would carry a non-finite number (a bug upstream).
    #[error(transparent)]
    NonFinite(#[from] crate::io::output::NonFinite),
    /// Serialisation failed (a bug).
    #[error("internal error serialising {what}: {reason}")]
    Serialize {
        /// What was being written.
        what: String,
        /// The cause.
        reason: String,
    },
}

impl From<crate::io::output::JsonError> for RunError {
    fn from(e: crate::io::output::JsonError) -> Self {
        match e {
            crate::io::output::JsonError::NonFinite(e) => RunError::NonFinite(e),
            crate::io::output::JsonError::Serialize { document, source } => RunError::Serialize {
                what: document,
                reason: source.to_string(),
            },
        }
    }
}

impl From<AnalysisError> for RunError {
    fn from(e: AnalysisError) -> Self {
        match e {
            AnalysisError::Gait(e) => RunError::Gait(e),
            AnalysisError::Strength(e) => RunError::Strength(e),
            AnalysisError::Dynamics(e) => RunError::Dynamics(e),
        }
    }
}

/// What a finished run produced.
#[derive(Debug)]
pub struct RunReport {
    /// The design's name.
    pub design_name: String,
    /// Where the files went.
    pub out_dir: PathBuf,
    /// The files written, in order.
    pub files: Vec<PathBuf>,
    /// One line per stage: what it found.
    pub stage_summaries: Vec<String>,
    /// The stage results, for callers that want the numbers.
    pub trajectories: HipTrajectories,
    /// The cam stage, unless the design was infeasible.
    pub cams: Option<CamStage>,
    /// True when any check failed or the design is infeasible.
    pub any_check_failed: bool,
    /// True when every output was made: the cams could be synthesized and drawn, and the design's PGO
    /// walks (or a load case gives the loads).
    pub complete: bool,
    /// The verdict in one line, as report.html's verdict box shows it (`report::verdict`): PASS, or
    /// FAILED with the cause ("no cam can be made: the linkage does not assemble at 43 % of the stride
    /// (left leg)") or the number of failed checks.
    pub headline: String,
}

/// The default output folder of a run of `design`: `outputs/<design-name>/`.
pub fn default_out_dir(design: &Design) -> PathBuf {
    PathBuf::from("outputs").join(&design.name)
}

/// Runs every stage on `design` and writes the results as the folder `out_dir`, replacing a previous
/// run's folder there whole. Refused before any work: a folder that is not exactly a gaitcam run folder
/// (a file of the user's, a changed file: [`crate::io::output::check_replaceable`]), and a folder that
/// holds the design file or a file it reads ([`crate::io::output::refuse_inputs_inside`]).
///
/// `source` and `overrides` are the design file and the `--set` overrides, from which the optimized
/// design file is written.
pub fn run(
    design: &Design,
    source: &crate::design::DesignSource,
    overrides: &[crate::design::Override],
    out_dir: &Path,
    progress: &mut dyn FnMut(&str),
) -> Result<RunReport, RunError> {
    check_folder_target(out_dir)?;
    refuse_inputs_inside(out_dir, &design.input_files(source))?;
    check_replaceable(out_dir)?;
    let mut outputs = Vec::new();
    let mut summaries = Vec::new();
    let mut any_check_failed = false;
    super::files::design_files(design, &mut outputs)?;
    progress("fitting hip trajectories, synthesizing the hip cams, strength and drive checks");
    let analysis = Analysis::full(design)?;
    let trajectories = &analysis.trajectories;
    super::files::trajectory_files(design, trajectories, &mut outputs, &mut summaries)?;

    // The PGO's walk: the one the loads came from, else (a load-case override) walked here.
    progress("walking dynamics");
    let dynamics = match &analysis.loads {
        LoadStage::Simulated { walk, .. } => crate::math::dynamics::Outcome::Walked(walk.clone()),
        LoadStage::NotWalking { divergence, .. } => {
            crate::math::dynamics::Outcome::NotWalking(divergence.clone())
        }
        LoadStage::Stated(_) | LoadStage::NotRun => {
            let mut d = design.clone();
            d.dynamics.variant = d.dynamics.pgo_variant;
            crate::stages::walk::simulate(&d)?
        }
    };
    let variant = design.dynamics.pgo_variant.name();
    match &dynamics {
        crate::math::dynamics::Outcome::Walked(sim) => {
            let f = &sim.figures;
            summaries.push(format!(
                "walking dynamics (the {variant} PGO): peak vertical ground force {:.1} N, stance {:.1} %, simulated step length at heel strike {:.1} mm, stride {}, slip {:.1} mm per stance, vertical force {:.3} body weights RMS from Winter's",
                f.peak_vertical_force_n, f.stance_percent, 1e3 * f.step_length_m,
                f.stride_length_m.map_or("not evaluated".to_string(), |s| format!("{:.1} mm", 1e3 * s)),
                1e3 * f.slip_per_stance_m, f.vertical_force_rms_vs_winter_bw
            ));
            crate::io::output::check_json(
                "dynamics/dynamics.json",
                &crate::render::text::walk::json(&design.name, sim),
            )?;
            for (name, bytes) in crate::render::text::walk::files(&design.name, sim)? {
                outputs.push(OutputFile {
                    name: format!("dynamics/{name}"),
                    bytes,
                });
            }
        }
        crate::math::dynamics::Outcome::NotWalking(d) => {
            any_check_failed = true;
            summaries.push(format!(
                "walking dynamics (the {variant} PGO): DOES NOT WALK: {d}"
            ));
        }
    }
    summaries.extend(crate::stages::analysis::loads::load_summary(&analysis));

    // A PGO that does not walk gives no loads: the design cannot be sized, an infeasible design.
    let mut complete = !matches!(analysis.loads, LoadStage::NotWalking { .. });
    let mut drawings_error = None;
    match &analysis.cams {
        Ok(stage) => {
            // Every row of the analysis' checks (`Analysis::checks`), the knee cams' and the strength
            // checks' included.
            any_check_failed |= !analysis.all_pass();
            super::files::cam_files(
                design,
                stage,
                analysis.knee.as_ref(),
                &mut outputs,
                &mut summaries,
            )?;
            // A full analysis of cams that could be made always has its strength checks.
            if let Some(drive) = &analysis.drive {
                super::files::drive_files(drive, &mut outputs, &mut summaries)?;
            }
            progress("drawing the cams");
            let (options, _) = crate::export::bore::drawing_options(
                design,
                &analysis,
                crate::export::ExportOptions::default(),
                None,
                None,
            );
            match crate::jobs::export::draw_cams(design, &analysis, stage, &options) {
                Ok(export) => {
                    summaries.push(export.summary());
                    outputs.extend(export.files.into_iter().map(|(name, bytes)| OutputFile {
                        name: format!("drawings/{name}"),
                        bytes,
                    }));
                }
                Err(e) => {
                    any_check_failed = true;
                    complete = false;
                    summaries.push(format!("cam drawings: NOT MADE: {e}"));
                    drawings_error = Some(e.to_string());
                }
            }
        }
        Err(infeasible) => {
            any_check_failed = true;
            complete = false;
            summaries.push(format!("cam synthesis: INFEASIBLE: {infeasible}"));
            let diag = crate::stages::cam::infeasible_report(&design.name, infeasible);
            outputs.push(OutputFile {
                name: "cam.json".into(),
                bytes: super::files::json("cam.json", &diag)?,
            });
        }
    }

    progress("optimizing the link lengths");
    let spec = crate::optimize::OptimizeSpec::from_design(design);
    let optimizer = super::files::optimize_files(
        design,
        &analysis,
        &spec,
        source,
        overrides,
        out_dir,
        &mut outputs,
        &mut summaries,
    )?;
    any_check_failed |= optimizer.failed;

    progress("the Pareto front and the step-length study");
    let studies = super::studies::study_files(
        design,
        &analysis,
        &spec,
        &optimizer.optimized,
        &mut outputs,
        &mut summaries,
    );

    progress("writing the report");
    // The report shows a study that was not made by its reason.
    let source_name = Path::new(&source.name)
        .file_name()
        .map_or_else(|| source.name.clone(), |n| n.to_string_lossy().into_owned());
    let view = crate::render::html::ReportView::new(&crate::render::html::ReportInput {
        design,
        source_name: &source_name,
        analysis: &analysis,
        dynamics: Some(&dynamics),
        optimizer: Some((&optimizer.optimized, &optimizer.recheck)),
        pareto: Some(studies.pareto.as_deref().map_err(|e| e as WhyNotMade)),
        step_length: Some(studies.step_length.as_ref().map_err(|e| e as WhyNotMade)),
        drawings_error: drawings_error.as_deref(),
        files: &outputs,
        stage_summaries: &summaries,
    });
    let html = crate::render::html::render(&view)?;
    outputs.push(OutputFile {
        name: crate::render::html::REPORT_FILE.into(),
        bytes: html.into_bytes(),
    });

    progress("writing files");
    // The boundary: no table leaves with a non-finite cell (the JSON documents were checked as made).
    for file in outputs.iter().filter(|f| f.name.ends_with(".csv")) {
        crate::io::output::check_csv(&file.name, &String::from_utf8_lossy(&file.bytes))?;
    }
    let about = format!("design {}, hash {}", design.name, design.content_hash);
    let written = replace_folder(out_dir, &outputs, &about)?;
    Ok(RunReport {
        design_name: design.name.clone(),
        out_dir: out_dir.to_path_buf(),
        files: written,
        stage_summaries: summaries,
        trajectories: analysis.trajectories.clone(),
        cams: analysis.cams.ok(),
        any_check_failed,
        complete,
        headline: view.headline,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::{load_design, DesignSource};

    /// One `gaitcam run` synthesizes the starting design's cams once (both legs), and the optimized
    /// design's once for its re-check: four legs on this thread (the optimizer's candidate rollers,
    /// other designs, are analysed on rayon's threads). Before the one analysis, the optimizer's
    /// limits, its roller selection, its drive parts and the re-check each synthesized the starting cams
    /// again.
    #[test]
    fn a_run_synthesizes_the_starting_cams_once() {
        let source = DesignSource::builtin();
        let design = load_design(&source, &[]).unwrap();
        let dir = tempfile::tempdir().unwrap();
        let before = crate::stages::cam::legs_synthesized_on_this_thread();
        let report = run(&design, &source, &[], &dir.path().join("out"), &mut |_| {}).unwrap();
        assert!(report.complete);
        assert_eq!(
            crate::stages::cam::legs_synthesized_on_this_thread() - before,
            4
        );
    }
}
