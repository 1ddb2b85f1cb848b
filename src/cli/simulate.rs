//! `gaitcam simulate [DESIGN]`: the walking dynamics of a design (normal walking).

use super::{Failure, Format, Outcome};
use crate::cli::printer::Printer;
use clap::Args;
use gaitcam::design::{load_design, DesignSource, Override};
use gaitcam::io::output::{check_replaceable, refuse_inputs_inside, replace_folder, OutputFile};
use gaitcam::math::dynamics::settings::Variant;
use gaitcam::math::dynamics::{report, Outcome as Walk};
use gaitcam::stages::walk::simulate;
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
    /// Write dynamics.json, dynamics.csv and the SVG charts as this folder, replaced whole (a folder
    /// holding files of your own is refused).
    #[arg(long, value_name = "DIR")]
    plot: Option<PathBuf>,
}

pub fn run(args: &SimulateArgs, set: &[Override], printer: &Printer) -> Result<Outcome, Failure> {
    let source = match args.design.as_deref() {
        Some(p) => DesignSource::from_path(p)?,
        None => DesignSource::builtin(),
    };
    let mut design = load_design(&source, set)?;
    if let Some(dir) = &args.plot {
        refuse_inputs_inside(dir, &design.input_files(&source))?;
        check_replaceable(dir)?;
    }
    if let Some(v) = args.variant {
        design.dynamics.variant = v;
    }
    if let Some(n) = args.strides {
        design.dynamics.strides = n as usize;
    }
    printer.progress("walking");
    let sim = match simulate(&design)? {
        Walk::Walked(s) => s,
        Walk::NotWalking(d) => {
            printer.error(&format!("infeasible design: the PGO does not walk: {d}"));
            return Ok(Outcome::CheckFailed);
        }
    };
    if let Some(dir) = &args.plot {
        let files: Vec<OutputFile> = report::files(&design.name, &sim)?
            .into_iter()
            .map(|(name, bytes)| OutputFile { name, bytes })
            .collect();
        let about = format!(
            "gaitcam simulate --plot, design {}, hash {}",
            design.name, design.content_hash
        );
        replace_folder(dir, &files, &about)?;
        printer.note(&format!("dynamics files written to {}", dir.display()));
    }
    match args.format {
        Format::Text => printer.result(&report::text(&design.name, &sim)),
        Format::Json => printer.json("the walk", &report::json(&design.name, &sim))?,
        Format::Csv => printer.csv("the walk", &report::csv(&sim))?,
    }
    Ok(Outcome::Ok)
}
