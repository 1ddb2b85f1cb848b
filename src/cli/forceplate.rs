//! `gaitcam forceplate FILE.csv --calibration-file CAL.csv --calibration "130 lbf"`: force-plate recordings
//! (brief section 8) to vertical and friction force over time.

use super::{Failure, Outcome};
use crate::cli::printer::Printer;
use clap::{Args, ValueEnum};
use gaitcam::core::units::{parse_si, Dimension};
use gaitcam::io::output::write_atomic;
use gaitcam::io::plot::render_svg;
use gaitcam::math::forceplate::{
    calibration_n_per_v, chart, csv, forces_text, parse_recording, process, ThresholdRule,
};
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

pub fn run(args: &ForcePlateArgs, printer: &Printer) -> Result<Outcome, Failure> {
    let weight = parse_si(&args.calibration, Dimension::Force)
        .map_err(|e| Failure::context("--calibration", e))?;
    if !(weight > 0.0 && weight.is_finite()) {
        return Err(Failure::message(format!(
            "--calibration: must be > 0, got \"{}\"",
            args.calibration
        )));
    }
    let rule = match &args.clearance_drop {
        None => ThresholdRule::Noise,
        Some(text) => {
            let drop_n = parse_si(text, Dimension::Force)
                .map_err(|e| Failure::context("--clearance-drop", e))?;
            if !(drop_n > 0.0 && drop_n.is_finite()) {
                return Err(Failure::message(format!(
                    "--clearance-drop: must be a force > 0, got \"{text}\""
                )));
            }
            ThresholdRule::StatedDrop { drop_n }
        }
    };
    let read = |p: &PathBuf, what: &str| -> Result<gaitcam::math::forceplate::Recording, Failure> {
        let text = gaitcam::io::input::read_text(p).map_err(|e| Failure::context(what, e))?;
        Ok(parse_recording(&p.display().to_string(), &text)?)
    };
    let cal = read(&args.calibration_file, "--calibration-file")?;
    let rec = read(&args.recording, "recording")?;
    let c = calibration_n_per_v(&cal, weight)?;
    let f = process(&rec, c, rule);
    if let Some(path) = &args.plot {
        let svg = render_svg(&chart(
            &format!("force plate: {}", args.recording.display()),
            &f,
        ))?;
        write_atomic(path, svg.as_bytes(), true)?;
        printer.note(&format!("chart written to {}", path.display()));
    }
    match args.format {
        PlateFormat::Csv => printer.csv("the forces", &csv(&f))?,
        PlateFormat::Text => printer.result(&forces_text(c, weight, &f)),
    }
    Ok(Outcome::Ok)
}
