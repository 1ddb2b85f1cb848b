//! `gaitcam study tolerance [DESIGN]`: the design's `[tolerances]` in a seeded Monte Carlo over the
//! as-built machine, worst-case corners and the ranking of the tolerances (docs/tolerance.md; `gaitcam::jobs::study::tolerance`).
//!
//! Exit codes: 0 every sample and corner runs; 1 some as-built machine does not assemble (or the cams
//! cannot be synthesized); 2 bad input.

use super::study_choices::LegChoice;
use super::{load, Format, Outcome};
use crate::cli::printer::Printer;
use clap::Args;
use gaitcam::design::Override;
use gaitcam::jobs::study::tolerance::{tolerance, ToleranceRequest, DEFAULT_SAMPLES, DEFAULT_SEED};
use gaitcam::render::text::tolerance::tolerance_csv;
use gaitcam::render::text::tolerance::tolerance_text;
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct ToleranceArgs {
    /// The design file (TOML, its `[tolerances]` section); without it, the built-in reference design.
    design: Option<PathBuf>,
    /// Monte Carlo samples.
    #[arg(long, default_value_t = DEFAULT_SAMPLES)]
    samples: usize,
    /// Seed of the per-sample generators (reported in every output).
    #[arg(long, default_value_t = DEFAULT_SEED)]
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

pub fn run(args: &ToleranceArgs, set: &[Override], printer: &Printer) -> anyhow::Result<Outcome> {
    let design = load(args.design.as_deref(), set)?;
    let request = ToleranceRequest {
        samples: args.samples,
        seed: args.seed,
        leg: args.leg.map(Into::into),
        band_plot: args.plot.clone(),
        histogram: args.histogram.clone(),
    };
    let made = match tolerance(&design, &request, &mut |p| printer.progress(p))? {
        Ok(m) => m,
        Err(no_cams) => {
            printer.error(&no_cams.message);
            return Ok(Outcome::CheckFailed);
        }
    };
    let study = &made.study;
    match args.format {
        Format::Json => printer.json("the tolerance study", study)?,
        Format::Csv => printer.csv("the tolerance study", &tolerance_csv(study))?,
        Format::Text => printer.result(&tolerance_text(study)),
    }
    for (what, path) in &made.plots {
        printer.note(&format!("{what} written to {}", path.display()));
    }
    for line in &made.problems {
        printer.error(line);
    }
    Ok(Outcome::of(study.all_solved()))
}
