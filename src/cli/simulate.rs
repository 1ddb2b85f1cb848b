//! `gaitcam simulate [DESIGN]`: the walking dynamics of a design (normal walking).

use super::{load, Failure, Format, Outcome};
use crate::cli::printer::Printer;
use clap::Args;
use gaitcam::design::Override;
use gaitcam::dynamics::settings::Variant;
use gaitcam::dynamics::{report, simulate, Outcome as Walk};
use gaitcam::output::write_atomic;
use std::path::PathBuf;

/// A variant's name as `Variant::name` spells it.
fn parse_variant(text: &str) -> Result<Variant, String> {
    Variant::ALL
        .into_iter()
        .find(|v| v.name() == text)
        .ok_or_else(|| {
            let names: Vec<&str> = Variant::ALL.iter().map(|v| v.name()).collect();
            format!(
                "unknown variant \"{text}\"; expected one of {}",
                names.join(", ")
            )
        })
}

/// Every variant by name, listed in `--help` ([possible values: ...]) from `Variant::ALL`.
fn variant_parser() -> impl clap::builder::TypedValueParser<Value = Variant> {
    use clap::builder::TypedValueParser;
    clap::builder::PossibleValuesParser::new(Variant::ALL.map(Variant::name))
        .try_map(|text: String| parse_variant(&text))
}

#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// The design file (TOML); without it, the built-in reference design.
    design: Option<PathBuf>,
    /// What walks (default: the design's dynamics.variant, normal walking unless it says otherwise).
    #[arg(long, value_parser = variant_parser())]
    variant: Option<Variant>,
    /// Strides to simulate (the first is discarded); overrides dynamics.strides.
    #[arg(long, value_parser = clap::value_parser!(u32).range(3..=50))]
    strides: Option<u32>,
    /// Output format: text, json (dynamics.json) or csv (the time series).
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    /// Write dynamics.json, dynamics.csv and the SVG charts into this folder.
    #[arg(long, value_name = "DIR")]
    plot: Option<PathBuf>,
}

pub fn run(args: &SimulateArgs, set: &[Override], printer: &Printer) -> Result<Outcome, Failure> {
    let mut design = load(args.design.as_deref(), set)?;
    if let Some(v) = args.variant {
        design.dynamics.variant = v;
    }
    if let Some(n) = args.strides {
        design.dynamics.strides = n as usize;
    }
    printer.progress("walking");
    let sim = match simulate(&design)? {
        Walk::Walked(s) => s,
        Walk::Diverged(d) => {
            printer.error(&d.to_string());
            return Ok(Outcome::CheckFailed);
        }
    };
    if let Some(dir) = &args.plot {
        for (name, bytes) in report::files(&design.name, &sim)? {
            write_atomic(&dir.join(&name), &bytes, true)?;
        }
        printer.note(&format!("dynamics files written to {}", dir.display()));
    }
    match args.format {
        Format::Text => printer.result(&report::text(&design.name, &sim)),
        Format::Json => printer.json("the walk", &report::json(&design.name, &sim))?,
        Format::Csv => printer.csv("the walk", &report::csv(&sim))?,
    }
    Ok(Outcome::Ok)
}
