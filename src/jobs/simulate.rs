//! `gaitcam simulate`: the walking dynamics of a design (its `dynamics.variant` walked, or the one asked
//! for), and on request its files written as one folder.

use crate::design::{Design, DesignSource};
use crate::io::output::{
    check_replaceable, refuse_inputs_inside, replace_folder, OutputFile, WriteError,
};
use crate::math::dynamics::settings::Variant;
use crate::math::dynamics::{DynamicsError, Outcome, Simulation};
use crate::render::text::walk as report;
use crate::stages::walk::simulate as walk;
use std::path::{Path, PathBuf};

/// What to walk.
#[derive(Debug, Clone, Default)]
pub struct SimulateRequest {
    /// The variant walked, when not the design's `dynamics.variant`.
    pub variant: Option<Variant>,
    /// Strides to simulate, when not the design's `dynamics.strides`.
    pub strides: Option<usize>,
    /// Write `dynamics.json`, `dynamics.csv` and the charts as this folder.
    pub plot: Option<PathBuf>,
}

/// Why the walk could not run (bad input or internal failure; exit 2).
#[derive(Debug, thiserror::Error)]
pub enum SimulateJobError {
    /// The walking model could not be built.
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    /// A chart could not be drawn.
    #[error(transparent)]
    Plot(#[from] crate::io::plot::PlotError),
    /// The folder could not be written, or is refused.
    #[error(transparent)]
    Write(#[from] WriteError),
}

/// A design's walk.
#[derive(Debug)]
pub enum Walk {
    /// The PGO does not walk (exit 1).
    NotWalking {
        /// Why, in one line.
        message: String,
    },
    /// The walk and its figures.
    Walked {
        /// The design's name.
        design: String,
        /// The walk.
        sim: Box<Simulation>,
        /// The folder written, if asked.
        plot: Option<PathBuf>,
    },
}

/// Walks `design` (read from `source`) as `request` asks.
pub fn simulate(
    design: &Design,
    source: &DesignSource,
    request: &SimulateRequest,
) -> Result<Walk, SimulateJobError> {
    if let Some(dir) = &request.plot {
        refuse_inputs_inside(dir, &design.input_files(source))?;
        check_replaceable(dir)?;
    }
    let mut design = design.clone();
    if let Some(v) = request.variant {
        design.dynamics.variant = v;
    }
    if let Some(n) = request.strides {
        design.dynamics.strides = n;
    }
    let sim = match walk(&design)? {
        Outcome::Walked(s) => s,
        Outcome::NotWalking(d) => {
            let message = format!("infeasible design: the PGO does not walk: {d}");
            return Ok(Walk::NotWalking { message });
        }
    };
    if let Some(dir) = &request.plot {
        write_files(dir, &design, &sim)?;
    }
    Ok(Walk::Walked {
        design: design.name.clone(),
        sim,
        plot: request.plot.clone(),
    })
}

fn write_files(dir: &Path, design: &Design, sim: &Simulation) -> Result<(), SimulateJobError> {
    let files: Vec<OutputFile> = report::files(&design.name, sim)?
        .into_iter()
        .map(|(name, bytes)| OutputFile { name, bytes })
        .collect();
    let about = format!(
        "gaitcam simulate --plot, design {}, hash {}",
        design.name, design.content_hash
    );
    replace_folder(dir, &files, &about)?;
    Ok(())
}
