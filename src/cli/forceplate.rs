//! `gaitcam forceplate FILE.csv --calibration-file CAL.csv --calibration "130 lbf"`: force-plate recordings
//! (brief section 8) to vertical and friction force over time (`gaitcam::jobs::forceplate`).

use super::Outcome;
use crate::cli::printer::Printer;
use clap::{Args, ValueEnum};
use gaitcam::jobs::forceplate::{forceplate, ForcePlateRequest};
use gaitcam::math::forceplate::csv;
use std::path::PathBuf;

/// Output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PlateFormat {
    /// A summary.
    Text,
    /// `t_s,vertical_n,friction_n`.
    Csv,
}

#[derive(Debug, Args)]
pub struct ForcePlateArgs {
    /// The recording: CSV with t_s, Z1, Z2, Z3, Z4, X12, X34, Y14, Y23 (volts).
    recording: PathBuf,
    /// The calibration recording (the known weight alone on the plate), same columns.
    #[arg(long, value_name = "CAL.csv")]
    calibration_file: PathBuf,
    /// The known calibration weight, with its unit ("130 lbf").
    #[arg(long, value_name = "FORCE")]
    calibration: String,
    /// The drop below the preload that counts as clearance, with its unit ("50 N"); without it, 6
    /// standard deviations of the preload window's noise.
    #[arg(long, value_name = "FORCE")]
    clearance_drop: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    format: PlateFormat,
    /// Write the forces over time as an SVG chart.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
}

pub fn run(args: &ForcePlateArgs, printer: &Printer) -> anyhow::Result<Outcome> {
    let processed = forceplate(&ForcePlateRequest {
        recording: args.recording.clone(),
        calibration_file: args.calibration_file.clone(),
        calibration: args.calibration.clone(),
        clearance_drop: args.clearance_drop.clone(),
        plot: args.plot.clone(),
    })?;
    if let Some(path) = &processed.plot {
        printer.note(&format!("chart written to {}", path.display()));
    }
    match args.format {
        PlateFormat::Csv => printer.csv("the forces", &csv(&processed.forces))?,
        PlateFormat::Text => printer.result(&processed.text()),
    }
    Ok(Outcome::Ok)
}
