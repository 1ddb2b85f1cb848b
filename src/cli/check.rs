//! `gaitcam check DESIGN`: strength and drive checks of both legs (`gaitcam::jobs::check`).

use super::{load, Outcome, ReportFormat as Format};
use crate::cli::printer::Printer;
use clap::Args;
use gaitcam::design::Override;
use gaitcam::jobs::check::{check, Checked};
use gaitcam::render::text::drive::drive_text;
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

pub fn run(args: &CheckArgs, set: &[Override], printer: &Printer) -> anyhow::Result<Outcome> {
    let design = load(args.design.as_deref(), set)?;
    let (drive, kinematics_pass, problems, passes, not_evaluated) = match check(&design)? {
        Checked::NotChecked { message } => {
            printer.error(&message);
            return Ok(Outcome::CheckFailed);
        }
        Checked::Checked {
            drive,
            kinematics_pass,
            problems,
            passes,
            not_evaluated,
        } => (drive, kinematics_pass, problems, passes, not_evaluated),
    };
    for line in &problems {
        printer.error(line);
    }
    match args.format {
        Format::Json => printer.json("the strength report", &drive)?,
        Format::Text => printer.result(&drive_text(&drive, kinematics_pass)),
    }
    Ok(Outcome::of(passes && !(args.strict && not_evaluated)))
}
