//! `gaitcam cam`: the hip cam of each chosen leg with every kinematic check, and the knee cam of each
//! leg when the design has a `[knee-cam]` (no strength checks: `Scope::cams`); on request their charts
//! written as one folder.

use crate::core::legs::Leg;
use crate::design::{Design, DesignSource};
use crate::io::output::{
    check_replaceable, refuse_inputs_inside, replace_folder, OutputFile, WriteError,
};
use crate::io::plot::PlotError;
use crate::render::charts::cam::cam_charts;
use crate::stages::analysis::{Analysis, AnalysisError, Scope};
use crate::stages::cam::{infeasible_report, points_csv, CamReport, InfeasibleReport};
use std::path::{Path, PathBuf};

/// Why the cam job could not run (bad input or internal failure; exit 2).
#[derive(Debug, thiserror::Error)]
pub enum CamJobError {
    /// The design could not be analysed.
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
    /// A chart could not be drawn.
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// The plot folder could not be written, or is refused.
    #[error(transparent)]
    Write(#[from] WriteError),
}

/// The cams of a design, or why there are none.
#[derive(Debug)]
pub enum Cams {
    /// The hip cams cannot be synthesized.
    Infeasible {
        /// The diagnostic (`--format json` prints it).
        report: InfeasibleReport,
        /// The cause in one line.
        message: String,
    },
    /// The cams were made.
    Made {
        /// The cam report (hip, and the knee cams' inside).
        report: CamReport,
        /// The points of each cam drawn (hip legs, then knee legs), one CSV table each.
        points_csv: Vec<String>,
        /// The plot folder written and the number of charts in it.
        plots: Option<(PathBuf, usize)>,
        /// Every kinematic check of every cam passes.
        passes: bool,
    },
}

/// The cams of `legs` of `design` (read from `source`), their charts written as the folder `plot` when
/// given (refused before any work when it holds an input of the design or a file gaitcam did not write).
pub fn cam(
    design: &Design,
    source: &DesignSource,
    legs: &[Leg],
    plot: Option<&Path>,
) -> Result<Cams, CamJobError> {
    if let Some(dir) = plot {
        refuse_inputs_inside(dir, &design.input_files(source))?;
        check_replaceable(dir)?;
    }
    let analysis = Analysis::of(design, &Scope::cams(legs))?;
    let stage = match &analysis.cams {
        Ok(s) => s,
        Err(infeasible) => {
            return Ok(Cams::Infeasible {
                report: infeasible_report(&design.name, infeasible),
                message: format!("infeasible design: {infeasible}"),
            })
        }
    };
    // The stages drawn and listed: the hip's, then the knee's when it could be made.
    let knee_stage = analysis.knee.as_ref().and_then(|k| k.cams.as_ref().ok());
    let stages: Vec<_> = std::iter::once((&analysis.cam_settings, stage))
        .chain(
            analysis
                .knee
                .as_ref()
                .zip(knee_stage)
                .map(|(k, s)| (&k.settings, s)),
        )
        .collect();
    let mut report = stage.report(&design.name);
    if let Some(knee) = &analysis.knee {
        report = knee.joined_report(report);
    }
    let legs = || {
        stages
            .iter()
            .flat_map(|(s, stage)| stage.legs.iter().map(move |l| (*s, l)))
    };
    let plots = match plot {
        Some(dir) => {
            let mut charts = Vec::new();
            for (settings, leg) in legs() {
                let drawn = cam_charts(&design.name, settings, leg, design.gait.toe_off_fraction)?;
                charts.extend(drawn.into_iter().map(|(name, svg)| OutputFile {
                    name,
                    bytes: svg.into_bytes(),
                }));
            }
            let about = format!(
                "gaitcam cam --plot, design {}, hash {}",
                design.name, design.content_hash
            );
            replace_folder(dir, &charts, &about)?;
            Some((dir.to_path_buf(), charts.len()))
        }
        None => None,
    };
    Ok(Cams::Made {
        report,
        points_csv: legs().map(|(_, leg)| points_csv(leg)).collect(),
        plots,
        passes: analysis.all_pass(),
    })
}
