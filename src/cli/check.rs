//! `gaitcam check DESIGN`: strength and drive checks of both legs.

use super::{load, Failure, Outcome, ReportFormat as Format};
use crate::cli::printer::Printer;
use clap::Args;
use gaitcam::core::check::CheckKind;
use gaitcam::design::Override;
use gaitcam::stages::analysis::Analysis;
use gaitcam::stages::drive::drive_text;
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct CheckArgs {
    /// The design file (TOML); without it, the built-in reference design.
    design: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    /// Also exit 1 when a check could not be evaluated (any failed check, kinematic checks of the cams
    /// included, exits 1 anyway).
    #[arg(long)]
    strict: bool,
}

pub fn run(args: &CheckArgs, set: &[Override], printer: &Printer) -> Result<Outcome, Failure> {
    let design = load(args.design.as_deref(), set)?;
    let analysis = Analysis::full(&design)?;
    let stage = match (&analysis.cams, &analysis.drive) {
        (Ok(_), Some(d)) => d,
        (Err(e), _) => {
            printer.error(&format!("infeasible design: {e}"));
            return Ok(Outcome::CheckFailed);
        }
        (Ok(_), None) => match analysis.loads.walking_check() {
            Some(c) => {
                printer.error(&format!(
                    "{}: {}",
                    c.description,
                    c.note.unwrap_or_default()
                ));
                return Ok(Outcome::CheckFailed);
            }
            None => {
                return Err(Failure::message(
                    "internal error: the strength checks did not run",
                ))
            }
        },
    };
    // The knee cams' kinematic checks count too; knee cams that cannot be made leave the hip's shaft and
    // drive without their torque, so the run says so and fails.
    let knee_infeasible = match analysis.knee.as_ref().map(|k| &k.cams) {
        Some(Err(e)) => {
            printer.error(&format!(
                "knee cam: infeasible design: {e}; its strength checks, and its torque on the hip cam's shaft, were not run"
            ));
            true
        }
        _ => false,
    };
    // The analysis' rows (`Analysis::checks`), as the report and the re-check read them.
    let rows = analysis.checks();
    let failed = |kind: Option<CheckKind>| {
        rows.iter()
            .any(|r| !r.check.pass && kind.is_none_or(|k| r.key.kind == k))
    };
    let kinematics_pass = !knee_infeasible && !failed(Some(CheckKind::Kinematic));
    match args.format {
        Format::Json => printer.json("the strength report", stage)?,
        Format::Text => printer.result(&drive_text(stage, kinematics_pass)),
    }
    let not_evaluated = !analysis.not_evaluated().is_empty();
    Ok(
        if failed(None) || knee_infeasible || (args.strict && not_evaluated) {
            Outcome::CheckFailed
        } else {
            Outcome::Ok
        },
    )
}
