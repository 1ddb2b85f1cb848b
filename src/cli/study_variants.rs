//! `gaitcam study variants [DESIGN]`: the study's PGO variants walked side by side, and `gaitcam study
//! release`: the release timing swept (`gaitcam::jobs::study::variants`).

use super::{load, Outcome};
use crate::cli::printer::Printer;
use clap::{Args, ValueEnum};
use gaitcam::design::Override;
use gaitcam::jobs::study::variants::{check_timings, release, variants};
use gaitcam::math::dynamics::settings::Variant;
use std::path::PathBuf;

/// Output format of the comparison.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum VariantsFormat {
    /// A table.
    Text,
    /// JSON (unit-suffixed names).
    Json,
}

#[derive(Debug, Args)]
pub struct VariantsArgs {
    /// The design file (TOML); without it, the built-in reference design.
    design: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    format: VariantsFormat,
    /// Write a bar chart of the power ratio and the peak hip moment (SVG).
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
}

pub fn run(args: &VariantsArgs, set: &[Override], printer: &Printer) -> anyhow::Result<Outcome> {
    let design = load(args.design.as_deref(), set)?;
    printer.progress("walking every variant");
    let walked = variants(&design, args.plot.as_deref())?;
    if let Some(path) = &walked.plot {
        printer.note(&format!("chart written to {}", path.display()));
    }
    match args.format {
        VariantsFormat::Text => printer.result(&walked.text()),
        VariantsFormat::Json => printer.json_sorted("the variants study", &walked)?,
    }
    Ok(Outcome::of(walked.all_walk()))
}

/// A releasing variant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ReleasingVariant {
    /// Knee locked, hip cam, foot release (the reference).
    FootRelease,
    /// Hip and knee cams and foot release.
    FootKneeRelease,
}

#[derive(Debug, Args)]
pub struct ReleaseArgs {
    /// The design file (TOML); without it, the built-in reference design.
    design: Option<PathBuf>,
    /// The variant walked.
    #[arg(long, value_enum, default_value = "foot-release")]
    variant: ReleasingVariant,
    /// Release starts, stride fractions of the leg's own cycle.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "0.35,0.4,0.45,0.5,0.55,0.6"
    )]
    starts: Vec<f64>,
    /// Release durations, stride fractions.
    #[arg(long, value_delimiter = ',', default_value = "0.3,0.36")]
    durations: Vec<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    format: VariantsFormat,
}

pub fn run_release(
    args: &ReleaseArgs,
    set: &[Override],
    printer: &Printer,
) -> anyhow::Result<Outcome> {
    check_timings("--starts", &args.starts, false)?;
    check_timings("--durations", &args.durations, true)?;
    let design = load(args.design.as_deref(), set)?;
    let variant = match args.variant {
        ReleasingVariant::FootRelease => Variant::FootRelease,
        ReleasingVariant::FootKneeRelease => Variant::FootKneeRelease,
    };
    printer.progress("walking every release timing");
    let swept = release(&design, variant, &args.starts, &args.durations)?;
    match args.format {
        VariantsFormat::Json => printer.json_sorted("the release study", &swept)?,
        VariantsFormat::Text => printer.result(&swept.text()),
    }
    Ok(Outcome::Ok)
}
