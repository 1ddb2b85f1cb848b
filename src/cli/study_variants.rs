//! `gaitcam study variants [DESIGN]`: the study's PGO variants walked side by side.

use super::{load, Failure, Outcome};
use crate::cli::printer::Printer;
use clap::{Args, ValueEnum};
use gaitcam::design::Override;
use gaitcam::io::output::write_atomic;
use gaitcam::io::plot::render_svg;
use gaitcam::stages::walk::variants::compare;
use gaitcam::stages::walk::variants_chart::variants_chart;
use gaitcam::stages::walk::variants_text::{release_text, variants_text};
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

pub fn run(args: &VariantsArgs, set: &[Override], printer: &Printer) -> Result<Outcome, Failure> {
    let design = load(args.design.as_deref(), set)?;
    printer.progress("walking every variant");
    let rows = compare(&design)?;
    if let Some(path) = &args.plot {
        let chart = variants_chart(&design.name, &rows);
        write_atomic(path, render_svg(&chart)?.as_bytes(), true)?;
        printer.note(&format!("chart written to {}", path.display()));
    }
    match args.format {
        VariantsFormat::Text => printer.result(&variants_text(&rows)),
        VariantsFormat::Json => {
            // The typed rows first: `json!` would turn a non-finite number into null.
            gaitcam::io::output::check_json("the variants study", &rows)?;
            printer.json(
                "the variants study",
                &serde_json::json!({"design": design.name, "variants": rows}),
            )?
        }
    }
    Ok(if rows.iter().any(|r| r.diverged.is_some()) {
        Outcome::CheckFailed
    } else {
        Outcome::Ok
    })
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
) -> Result<Outcome, Failure> {
    for (name, list) in [("--starts", &args.starts), ("--durations", &args.durations)] {
        if let Some(bad) = list.iter().find(|x| {
            !(x.is_finite() && **x >= 0.0 && **x < 1.0) || (name == "--durations" && **x <= 0.0)
        }) {
            return Err(Failure::message(format!(
                "{name}: every value must be a stride fraction in (0, 1), got {bad}"
            )));
        }
        if list.len() > 50 {
            return Err(Failure::message(format!(
                "{name}: at most 50 values, got {}",
                list.len()
            )));
        }
    }
    let design = load(args.design.as_deref(), set)?;
    let variant = match args.variant {
        ReleasingVariant::FootRelease => gaitcam::math::dynamics::settings::Variant::FootRelease,
        ReleasingVariant::FootKneeRelease => {
            gaitcam::math::dynamics::settings::Variant::FootKneeRelease
        }
    };
    printer.progress("walking every release timing");
    let swing = 1.0 - design.gait.toe_off_fraction;
    let rows = gaitcam::stages::walk::variants::release_sweep(
        &design,
        variant,
        &args.starts,
        &args.durations,
        swing,
    )?;
    match args.format {
        VariantsFormat::Json => {
            gaitcam::io::output::check_json("the release study", &rows)?;
            printer.json(
                "the release study",
                &serde_json::json!({"design": design.name, "variant": variant.name(), "timings": rows}),
            )?
        }
        VariantsFormat::Text => printer.result(&release_text(
            &design.name,
            variant,
            design.dynamics.orthosis.stroke_m,
            &rows,
        )),
    }
    Ok(Outcome::Ok)
}
