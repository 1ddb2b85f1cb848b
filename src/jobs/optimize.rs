//! `gaitcam optimize`: the link lengths of the hip cam or the knee cam chosen (`optimize::roller`), the
//! optimized design file written and checked again in full (`optimize::recheck`); or, instead, the
//! Pareto front of cam size against peak follower force.
//!
//! [`pareto_front`] is the one front of gaitcam: `gaitcam optimize --pareto` and `gaitcam run`
//! (`optimize_pareto.json`) both draw it, for the optimizer's design (its chosen roller) under the limits
//! that optimization honoured (`Optimized::limits`: `optimize::limits::limits_of` of that design, the
//! follower force bounded by `limits::follower_force_limit` whether or not the roller is in the catalog),
//! every point re-checked in full (`optimize::pareto::pareto_of`).

use crate::core::legs::Joint;
use crate::design::{Design, DesignSource, Override};
use crate::io::output::{write_atomic, WriteError};
use crate::optimize::pareto::{pareto_chart, pareto_of, ParetoPoint};
use crate::optimize::recheck::{write_and_recheck, Recheck, RecheckError};
use crate::optimize::roller::{optimize_design, Optimized};
use crate::optimize::write::{relocate_paths, WriteDesignError};
use crate::optimize::{OptimizeError, OptimizeSpec, Progress, Status};
use crate::render::text::optimize::{optimize_json, OptimizeJson};
use crate::stages::analysis::{Analysis, AnalysisError};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The most designs of a Pareto front (each one a whole optimization).
pub const MAX_PARETO_POINTS: usize = 100;

/// Why an optimization could not run (bad input or internal failure; exit 2).
#[derive(Debug, thiserror::Error)]
pub enum OptimizeJobError {
    /// `--joint knee` on a design without a knee cam.
    #[error("--joint knee: design \"{design}\" has no [knee-cam] section, so there is no knee cam to optimize (the knee-release variants have one, e.g. designs/knee_release.toml)")]
    NoKneeCam {
        /// The design's name.
        design: String,
    },
    /// A Pareto front of too few or too many designs.
    #[error(
        "--pareto: needs 2 to {MAX_PARETO_POINTS} designs (each one a whole optimization), got {0}"
    )]
    ParetoPoints(usize),
    /// The starting design could not be analysed.
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
    /// The optimizer could not run.
    #[error(transparent)]
    Optimize(#[from] OptimizeError),
    /// The optimized design could not be written or checked again.
    #[error(transparent)]
    Recheck(#[from] RecheckError),
    /// The optimized design's paths could not be relocated.
    #[error(transparent)]
    WriteDesign(#[from] WriteDesignError),
    /// A file could not be written.
    #[error(transparent)]
    Write(#[from] WriteError),
    /// The front's chart could not be drawn.
    #[error(transparent)]
    Plot(#[from] crate::io::plot::PlotError),
}

/// A design ready to optimize: the starting design analysed once (its cams and strength checks give the
/// optimizer's limits, its roller selection, its drive parts and the re-check's comparison) and the
/// problem's spec for the cam of `joint`.
pub struct Start {
    /// The design.
    pub design: Design,
    /// Its analysis.
    pub analysis: Analysis,
    /// The optimization's spec (joint, variables and bounds, objective, seed).
    pub spec: OptimizeSpec,
}

impl Start {
    /// `design` analysed, with the spec of its cam of `joint`; refused when it has no such cam.
    pub fn of(design: Design, joint: Joint) -> Result<Self, OptimizeJobError> {
        if joint == Joint::Knee && design.knee_cam.is_none() {
            return Err(OptimizeJobError::NoKneeCam {
                design: design.name.clone(),
            });
        }
        let analysis = Analysis::full(&design)?;
        let spec = OptimizeSpec::for_joint(&design, joint)?;
        Ok(Start {
            design,
            analysis,
            spec,
        })
    }
}

/// An optimization and its optimized design checked again in full.
pub struct Optimization {
    /// The optimizer's result (outcome, rollers, drive parts, notes).
    pub optimized: Optimized,
    /// The optimized design file's text.
    pub design_text: String,
    /// The optimized design checked in full.
    pub recheck: Recheck,
    /// Where the optimized design file was written, if asked.
    pub written_to: Option<PathBuf>,
}

impl Optimization {
    /// The report `--format json` prints: the optimizer's, with its drive parts.
    pub fn report(&self) -> OptimizeJson<'_> {
        optimize_json(&self.optimized, &self.recheck, true)
    }

    /// True when the optimizer found a feasible design and the optimized design passes every check.
    pub fn passes(&self) -> bool {
        !matches!(self.optimized.outcome.result, Status::Infeasible { .. }) && self.recheck.passes
    }
}

/// Optimizes `start`, writes the optimized design file (from the design file `source` and its
/// `overrides`) to `write` when given (`overwrite`: replace an existing file), and checks it again.
pub fn optimize(
    start: &Start,
    source: &DesignSource,
    overrides: &[Override],
    write: Option<(&Path, bool)>,
    progress: Arc<dyn Fn(Progress) + Send + Sync>,
) -> Result<Optimization, OptimizeJobError> {
    let optimized = optimize_design(&start.design, &start.analysis, &start.spec, progress)?;
    let (design_text, recheck) = write_and_recheck(
        &start.design,
        &start.analysis,
        source,
        overrides,
        &optimized,
    )?;
    let written_to = match write {
        Some((path, overwrite)) => {
            let text = relocate_paths(&design_text, &source.base_dir, path)?;
            write_atomic(path, text.as_bytes(), overwrite)?;
            Some(path.to_path_buf())
        }
        None => None,
    };
    Ok(Optimization {
        optimized,
        design_text,
        recheck,
        written_to,
    })
}

/// The Pareto front of `gaitcam run` and `gaitcam optimize --pareto`: that of the optimization
/// `optimized` of the design analysed as `start`, under the spec `spec` it ran with and the limits it
/// honoured, with `points` designs, each re-checked in full.
pub fn pareto_front(
    optimized: &Optimized,
    start: &Analysis,
    spec: &OptimizeSpec,
    points: usize,
) -> Result<Vec<ParetoPoint>, OptimizeError> {
    pareto_of(optimized, start, spec, points)
}

/// A Pareto front made on its own (`gaitcam optimize --pareto N`).
pub struct Front {
    /// The optimization whose design the front is of.
    pub optimized: Optimized,
    /// The front's designs, from the smallest cam to the least follower force.
    pub points: Vec<ParetoPoint>,
    /// Where the front was drawn, if asked.
    pub plot: Option<PathBuf>,
    /// The notes for people, in order: the roller, the optimizer's notes, the joint.
    pub notes: Vec<String>,
}

impl Front {
    /// True when every design on the front is feasible.
    pub fn all_feasible(&self) -> bool {
        self.points.iter().all(|p| p.feasible)
    }
}

/// The optimizer's design of `start` (with the roller among the variables, the roller it chooses: the
/// roller is not varied along the front) and its [`pareto_front`] of `points` designs (2 to
/// [`MAX_PARETO_POINTS`]), drawn to `plot` when given.
pub fn pareto(
    start: &Start,
    points: usize,
    plot: Option<&Path>,
) -> Result<Front, OptimizeJobError> {
    if !(2..=MAX_PARETO_POINTS).contains(&points) {
        return Err(OptimizeJobError::ParetoPoints(points));
    }
    let optimized = optimize_design(
        &start.design,
        &start.analysis,
        &start.spec,
        Arc::new(|_| {}),
    )?;
    let mut notes = Vec::new();
    if let Some(r) = optimized.rollers.iter().find(|r| r.chosen) {
        notes.push(format!(
            "note: the front is drawn for the roller the optimizer chooses, {} ({:.1} mm)",
            r.designation,
            1e3 * r.roller_diameter_m
        ));
    }
    notes.extend(optimized.notes.iter().map(|n| format!("note: {n}")));
    if start.spec.joint == Joint::Knee {
        notes.push("note: the front of the knee cam (the hip cam held)".into());
    }
    let front = pareto_front(&optimized, &start.analysis, &start.spec, points)?;
    if let Some(path) = plot {
        let svg = crate::io::plot::render_svg(&pareto_chart(&front, &start.design.name))?;
        write_atomic(path, svg.as_bytes(), true)?;
    }
    Ok(Front {
        optimized,
        points: front,
        plot: plot.map(Path::to_path_buf),
        notes,
    })
}
