//! `gaitcam run [DESIGN] [--out DIR]`: the main job (`gaitcam::jobs::run`).

use super::{load_with_source, Outcome};
use crate::cli::printer::Printer;
use clap::Args;
use gaitcam::design::Override;
use gaitcam::jobs::run::default_out_dir;
use gaitcam::jobs::run::text::run_text;
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct RunArgs {
    /// The design file (TOML); without it, the built-in reference design (thesis_foot_release).
    design: Option<PathBuf>,
    /// Output folder (default: outputs/<design-name>/).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Exit 1 when any check fails (without it, 1 only when the cams cannot be synthesized or drawn, or
    /// the design's PGO does not walk).
    #[arg(long)]
    strict: bool,
}

pub fn run(args: &RunArgs, set: &[Override], printer: &Printer) -> anyhow::Result<Outcome> {
    let (design, source) = load_with_source(args.design.as_deref(), set)?;
    let out_dir = args.out.clone().unwrap_or_else(|| default_out_dir(&design));
    printer.note(&format!(
        "gaitcam run: design {} (hash {})",
        design.name, design.content_hash
    ));
    let report = gaitcam::jobs::run::run(&design, &source, set, &out_dir, &mut |stage| {
        printer.progress(stage)
    })?;
    printer.result(&run_text(&report));
    Ok(Outcome::of(
        report.complete && !(args.strict && report.any_check_failed),
    ))
}
