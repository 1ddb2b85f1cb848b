//! `gaitcam study tolerance [DESIGN]`: the design's `[tolerances]` in a seeded Monte Carlo over the
//! as-built machine, worst-case corners and the ranking of the tolerances (docs/tolerance.md).
//!
//! Exit codes: 0 every sample and corner runs; 1 some as-built machine does not assemble (or the cams
//! cannot be synthesized); 2 bad input.

use super::{load, Failure, Format, Outcome};
use crate::cli::printer::Printer;
use clap::{Args, ValueEnum};
use gaitcam::core::legs::Leg;
use gaitcam::design::Override;
use gaitcam::io::output::write_atomic;
use gaitcam::render::charts::tolerance::tolerance_band_svg;
use gaitcam::render::charts::tolerance::tolerance_histogram_svg;
use gaitcam::render::text::tolerance::tolerance_csv;
use gaitcam::render::text::tolerance::tolerance_text;
use gaitcam::stages::analysis::{Analysis, Scope};
use gaitcam::study::tolerance::{tolerance_study, ToleranceSettings};
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum LegChoice {
    Right,
    Left,
}

#[derive(Debug, Args)]
pub struct ToleranceArgs {
    /// The design file (TOML, its `[tolerances]` section); without it, the built-in reference design.
    design: Option<PathBuf>,
    /// Monte Carlo samples.
    #[arg(long, default_value_t = 10_000)]
    samples: usize,
    /// Seed of the per-sample generators (reported in every output).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The leg whose hip curve is studied; default: the design's data leg (`gait.data-leg`).
    #[arg(long, value_enum)]
    leg: Option<LegChoice>,
    /// Output format (csv: one row per sample, its draws and figures).
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    /// Write the hip-curve band (nominal, 5-95 %, min-max, corners) to this SVG file.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    /// Write the histogram of the peak hip error to this SVG file.
    #[arg(long, value_name = "FILE.svg")]
    histogram: Option<PathBuf>,
}

fn write_svg(path: &Path, svg: &str, what: &str, printer: &Printer) -> Result<(), Failure> {
    write_atomic(path, svg.as_bytes(), true)?;
    printer.note(&format!("{what} written to {}", path.display()));
    Ok(())
}

pub fn run(args: &ToleranceArgs, set: &[Override], printer: &Printer) -> Result<Outcome, Failure> {
    let design = load(args.design.as_deref(), set)?;
    let settings = ToleranceSettings {
        samples: args.samples,
        seed: args.seed,
        leg: match args.leg {
            Some(LegChoice::Right) => Leg::Right,
            Some(LegChoice::Left) => Leg::Left,
            None => design.gait.data_leg,
        },
    };
    settings.validate()?;
    let analysis = Analysis::of(&design, &Scope::cams(&Leg::BOTH))?;
    let Some(stage) = super::study::synthesized_cams(&analysis, printer) else {
        return Ok(Outcome::CheckFailed);
    };
    let (Some(right), Some(left)) = (stage.leg(Leg::Right), stage.leg(Leg::Left)) else {
        return Err(Failure::message(
            "internal error: the cam stage did not synthesize both legs",
        ));
    };
    printer.progress(&format!("{} as-built machines", settings.samples));
    let study = tolerance_study(&design, &analysis.trajectories, [right, left], &settings)?;
    match args.format {
        Format::Json => printer.json("the tolerance study", &study)?,
        Format::Csv => printer.csv("the tolerance study", &tolerance_csv(&study))?,
        Format::Text => printer.result(&tolerance_text(&study)),
    }
    if let Some(path) = &args.plot {
        write_svg(path, &tolerance_band_svg(&study)?, "band plot", printer)?;
    }
    if let Some(path) = &args.histogram {
        write_svg(
            path,
            &tolerance_histogram_svg(&study)?,
            "histogram",
            printer,
        )?;
    }
    if let Some(f) = &study.first_failure {
        printer.error(&format!(
            "{} of {} as-built machines do not run; first: {f}",
            study.failed_samples, study.samples
        ));
    }
    if study.worst_case.failed_corners > 0 {
        printer.error(&format!(
            "{} worst-case corners do not run",
            study.worst_case.failed_corners
        ));
    }
    Ok(if study.all_solved() {
        Outcome::Ok
    } else {
        Outcome::CheckFailed
    })
}
