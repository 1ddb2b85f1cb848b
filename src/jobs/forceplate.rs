//! `gaitcam forceplate`: an 8-channel force-plate recording (brief section 8), calibrated by a recording
//! of a known weight alone on the plate, to vertical and friction force over time (`math::forceplate`).

use crate::core::units::{parse_si, Dimension, UnitError};
use crate::io::input::{read_text, ReadError};
use crate::io::output::{write_atomic, WriteError};
use crate::io::plot::{render_svg, PlotError};
use crate::math::forceplate::{
    calibration_n_per_v, chart, forces_text, parse_recording, process, ForcePlateError, Forces,
    Recording, ThresholdRule,
};
use std::path::{Path, PathBuf};

/// What to process, as given (forces with their units).
#[derive(Debug, Clone)]
pub struct ForcePlateRequest {
    /// The recording.
    pub recording: PathBuf,
    /// The calibration recording.
    pub calibration_file: PathBuf,
    /// The known calibration weight ("130 lbf").
    pub calibration: String,
    /// The drop below the preload that counts as clearance ("50 N"); without it, the noise's rule.
    pub clearance_drop: Option<String>,
    /// Draw the forces over time to this SVG file.
    pub plot: Option<PathBuf>,
}

/// Why the recording could not be processed (bad input or internal failure; exit 2).
#[derive(Debug, thiserror::Error)]
pub enum ForcePlateJobError {
    /// A force that is not a force.
    #[error("{option}: {source}")]
    Force {
        /// The option (`--calibration`, `--clearance-drop`).
        option: &'static str,
        /// The cause.
        source: UnitError,
    },
    /// The calibration weight is not above zero.
    #[error("--calibration: must be > 0, got \"{0}\"")]
    Weight(String),
    /// The clearance drop is not above zero.
    #[error("--clearance-drop: must be a force > 0, got \"{0}\"")]
    Drop(String),
    /// A recording could not be read.
    #[error("{what}: {source}")]
    Read {
        /// Which file (`--calibration-file`, `recording`).
        what: &'static str,
        /// The cause.
        source: ReadError,
    },
    /// A recording is not one.
    #[error(transparent)]
    Recording(#[from] ForcePlateError),
    /// The chart could not be drawn.
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// The chart could not be written.
    #[error(transparent)]
    Write(#[from] WriteError),
}

/// The recording processed.
#[derive(Debug)]
pub struct Processed {
    /// The forces over time.
    pub forces: Forces,
    /// The calibration coefficient, N/V.
    pub coefficient_n_per_v: f64,
    /// The calibration weight, N.
    pub weight_n: f64,
    /// Where the chart was drawn, if asked.
    pub plot: Option<PathBuf>,
}

impl Processed {
    /// The summary for people.
    pub fn text(&self) -> String {
        forces_text(self.coefficient_n_per_v, self.weight_n, &self.forces)
    }
}

fn force(option: &'static str, text: &str) -> Result<f64, ForcePlateJobError> {
    parse_si(text, Dimension::Force).map_err(|source| ForcePlateJobError::Force { option, source })
}

fn read(path: &Path, what: &'static str) -> Result<Recording, ForcePlateJobError> {
    let text = read_text(path).map_err(|source| ForcePlateJobError::Read { what, source })?;
    Ok(parse_recording(&path.display().to_string(), &text)?)
}

/// The recording of `request` calibrated and processed.
pub fn forceplate(request: &ForcePlateRequest) -> Result<Processed, ForcePlateJobError> {
    let weight_n = force("--calibration", &request.calibration)?;
    if !(weight_n > 0.0 && weight_n.is_finite()) {
        return Err(ForcePlateJobError::Weight(request.calibration.clone()));
    }
    let rule = match &request.clearance_drop {
        None => ThresholdRule::Noise,
        Some(text) => {
            let drop_n = force("--clearance-drop", text)?;
            if !(drop_n > 0.0 && drop_n.is_finite()) {
                return Err(ForcePlateJobError::Drop(text.clone()));
            }
            ThresholdRule::StatedDrop { drop_n }
        }
    };
    let cal = read(&request.calibration_file, "--calibration-file")?;
    let rec = read(&request.recording, "recording")?;
    let c = calibration_n_per_v(&cal, weight_n)?;
    let forces = process(&rec, c, rule);
    if let Some(path) = &request.plot {
        let title = format!("force plate: {}", request.recording.display());
        write_atomic(path, render_svg(&chart(&title, &forces))?.as_bytes(), true)?;
    }
    Ok(Processed {
        forces,
        coefficient_n_per_v: c,
        weight_n,
        plot: request.plot.clone(),
    })
}
