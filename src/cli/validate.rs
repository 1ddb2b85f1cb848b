//! `gaitcam validate FILE`: check a design and print it resolved in SI units (`gaitcam::jobs::validate`).

use super::{Outcome, ReportFormat as Format};
use crate::cli::printer::Printer;
use clap::Args;
use gaitcam::design::{design_text, Override};
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct ValidateArgs {
    /// The design file (TOML).
    file: PathBuf,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
}

pub fn run(args: &ValidateArgs, set: &[Override], printer: &Printer) -> anyhow::Result<Outcome> {
    let validation = gaitcam::jobs::validate::validate(&args.file, set);
    let document = match validation.valid {
        true => "the resolved design",
        false => "the validation",
    };
    if args.format == Format::Json {
        printer.json_sorted(document, &validation)?;
    }
    match (validation.design, validation.error) {
        (_, Some(e)) => Err(e.into()),
        (Some(design), None) => {
            if args.format == Format::Text {
                printer.result(&design_text(&design));
            }
            printer.note(&format!("{}: valid", args.file.display()));
            Ok(Outcome::Ok)
        }
        (None, None) => Err(super::failure::message(
            "internal error: no design and no error",
        )),
    }
}
