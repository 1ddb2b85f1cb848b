//! `gaitcam fit`: a Fourier series fitted to one joint's gait data, or to a designed key-point trajectory
//! (`gaitcam::jobs::fit`).

use super::{Format, Outcome};
use crate::cli::printer::Printer;
use clap::Args;
use gaitcam::jobs::fit::{fit, FitJobRequest};
use gaitcam::math::gait::PeriodConvention;
use gaitcam::render::text::trajectory::fit_text;
use gaitcam::stages::trajectory::fit_csv;
use std::path::PathBuf;

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Period {
    /// Open sampling (also the study's choice for Winter): all samples (51 for Winter) as one period.
    #[value(alias = "open")]
    Thesis,
    /// Closed sampling: the repeated last sample dropped (50 for Winter).
    #[value(alias = "closed")]
    Exact,
}

#[derive(Debug, Args)]
pub struct FitArgs {
    /// Gait data CSV (columns by name, degrees) or OpenSim .mot/.sto; default: Winter's natural-cadence
    /// table, embedded.
    #[arg(long, conflicts_with = "key_points")]
    data: Option<PathBuf>,
    /// A designed trajectory: a TOML file with key-points = [[stride fraction, "angle"], ...] (cubic
    /// Bezier control points), resampled on 100 points and fitted.
    #[arg(long)]
    key_points: Option<PathBuf>,
    /// Joint (hip, knee, ankle) or column name.
    #[arg(long, default_value = "hip")]
    joint: String,
    /// Period convention (open = thesis, closed = exact); default: from the data's cycle_percent
    /// (closed when the last row repeats the first), else exact.
    #[arg(long, value_enum)]
    period: Option<Period>,
    /// Harmonics to keep, e.g. 1,2,3,5,8,10 (default: the study's set for hip, knee and ankle).
    #[arg(long, value_delimiter = ',', conflicts_with = "max_error")]
    harmonics: Option<Vec<u32>>,
    /// Automatic selection: the fewest harmonics, largest first, reaching this max error, e.g. 0.2deg.
    #[arg(long)]
    max_error: Option<String>,
    /// Minimax (Chebyshev) fit instead of least squares.
    #[arg(long)]
    minimax: bool,
    /// Circular shift of the samples before fitting (the study used 25 for the opposite leg).
    #[arg(long, default_value_t = 0, allow_hyphen_values = true)]
    shift_samples: isize,
    /// Phase shift of the fitted series, stride fraction (0.5 = the opposite leg, exactly).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    phase_shift: f64,
    /// Negate the data before fitting (the study fitted -hip).
    #[arg(long)]
    negate: bool,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    /// Also draw data and fit to this SVG file.
    #[arg(long)]
    plot: Option<PathBuf>,
}

pub fn run(args: &FitArgs, printer: &Printer) -> anyhow::Result<Outcome> {
    let request = FitJobRequest {
        data: args.data.clone(),
        key_points: args.key_points.clone(),
        joint: args.joint.clone(),
        period: args.period.map(|p| match p {
            Period::Thesis => PeriodConvention::Thesis,
            Period::Exact => PeriodConvention::Exact,
        }),
        harmonics: args.harmonics.clone(),
        max_error: args.max_error.clone(),
        minimax: args.minimax,
        shift_samples: args.shift_samples,
        phase_shift: args.phase_shift,
        negate: args.negate,
        plot: args.plot.clone(),
    };
    let fitted = fit(&request)?;
    let outcome = &fitted.outcome;
    match args.format {
        Format::Json => printer.json("the fit", &fitted.summary)?,
        Format::Csv => printer.csv("the fit", &fit_csv(&outcome.fit, &outcome.samples_deg))?,
        Format::Text => printer.result(&fit_text(&fitted.summary)),
    }
    if let Some(path) = &fitted.plot {
        printer.note(&format!("plot written to {}", path.display()));
    }
    Ok(Outcome::Ok)
}
