//! `gaitcam run [DESIGN] [--out DIR]`: the main job.

use super::{default_out_dir, Failure, Outcome};
use crate::cli::printer::Printer;
use clap::Args;
use gaitcam::design::{load_design, DesignSource, Override};
use gaitcam::pipeline::run_text;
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

pub fn run(args: &RunArgs, set: &[Override], printer: &Printer) -> Result<Outcome, Failure> {
    let source = match args.design.as_deref() {
        Some(p) => DesignSource::from_path(p)?,
        None => DesignSource::builtin(),
    };
    let design = load_design(&source, set)?;
    let out_dir = args.out.clone().unwrap_or_else(|| default_out_dir(&design));
    printer.note(&format!(
        "gaitcam run: design {} (hash {})",
        design.name, design.content_hash
    ));
    let report = gaitcam::pipeline::run(&design, &source, set, &out_dir, &mut |stage| {
        printer.progress(stage)
    })?;
    printer.result(&run_text(&report));
    Ok(
        if !report.complete || (args.strict && report.any_check_failed) {
            Outcome::CheckFailed
        } else {
            Outcome::Ok
        },
    )
}
