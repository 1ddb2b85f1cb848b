//! `gaitcam simulate [DESIGN]`: the walking dynamics of a design (normal walking): `gaitcam::jobs::simulate`.

use super::{load_with_source, Format, Outcome};
use crate::cli::printer::Printer;
use clap::Args;
use gaitcam::design::Override;
use gaitcam::jobs::simulate::{simulate, SimulateRequest, Walk};
use gaitcam::math::dynamics::settings::Variant;
use gaitcam::render::text::walk as report;
use std::path::PathBuf;

/// A name `--variant` does not know.
#[derive(Debug, thiserror::Error)]
#[error("unknown variant \"{text}\"; expected one of {names}")]
struct UnknownVariant {
    text: String,
    names: String,
}

/// A variant's name as `Variant::name` spells it.
fn parse_variant(text: &str) -> Result<Variant, UnknownVariant> {
    Variant::ALL
        .into_iter()
        .find(|v| v.name() == text)
        .ok_or_else(|| {
            let names: Vec<&str> = Variant::ALL.iter().map(|v| v.name()).collect();
            UnknownVariant {
                text: text.to_string(),
                names: names.join(", "),
            }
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
    /// Write dynamics.json, dynamics.csv and the SVG charts as this folder, replaced whole (a folder
    /// holding files of your own is refused).
    #[arg(long, value_name = "DIR")]
    plot: Option<PathBuf>,
}

pub fn run(args: &SimulateArgs, set: &[Override], printer: &Printer) -> anyhow::Result<Outcome> {
    let (design, source) = load_with_source(args.design.as_deref(), set)?;
    let request = SimulateRequest {
        variant: args.variant,
        strides: args.strides.map(|n| n as usize),
        plot: args.plot.clone(),
    };
    printer.progress("walking");
    let (name, sim, plot) = match simulate(&design, &source, &request)? {
        Walk::NotWalking { message } => {
            printer.error(&message);
            return Ok(Outcome::CheckFailed);
        }
        Walk::Walked { design, sim, plot } => (design, sim, plot),
    };
    if let Some(dir) = plot {
        printer.note(&format!("dynamics files written to {}", dir.display()));
    }
    match args.format {
        Format::Text => printer.result(&report::text(&name, &sim)),
        Format::Json => printer.json("the walk", &report::json(&name, &sim))?,
        Format::Csv => printer.csv("the walk", &report::csv(&sim))?,
    }
    Ok(Outcome::Ok)
}
