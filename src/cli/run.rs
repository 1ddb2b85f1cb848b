//! `gaitcam run [DESIGN] [--out DIR]`: the main job.

use super::{default_out_dir, Failure, Outcome};
use crate::cli::printer::Printer;
use clap::Args;
use gaitcam::design::{load_design, DesignSource, Override};
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct RunArgs {
    /// The design file (TOML); without it, the built-in reference design (thesis_foot_release).
    design: Option<PathBuf>,
    /// Output folder (default: outputs/<design-name>/).
    #[arg(long)]
    out: Option<PathBuf>,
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
    let mut text = String::new();
    for s in &report.stage_summaries {
        text.push_str(s);
        text.push('\n');
    }
    text.push_str(&format!(
        "{} files written to {}:",
        report.files.len(),
        report.out_dir.display()
    ));
    for f in &report.files {
        text.push_str(&format!("\n  {}", f.display()));
    }
    printer.result(&text);
    Ok(if report.any_check_failed {
        Outcome::CheckFailed
    } else {
        Outcome::Ok
    })
}
