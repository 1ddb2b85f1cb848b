//! `gaitcam validate FILE`: check a design and print it resolved in SI units.

use super::{load, Failure, Outcome, ReportFormat as Format};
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

pub fn run(args: &ValidateArgs, set: &[Override], printer: &Printer) -> Result<Outcome, Failure> {
    let design = match load(Some(&args.file), set) {
        Ok(d) => d,
        Err(e) => {
            if args.format == Format::Json {
                printer.json(
                    "the validation",
                    &serde_json::json!({"valid": false, "error": e}),
                )?;
            }
            return Err(e.into());
        }
    };
    match args.format {
        Format::Json => {
            gaitcam::io::output::check_json("the resolved design", &design)?;
            let v = serde_json::json!({"valid": true, "design": design});
            printer.json("the resolved design", &v)?;
        }
        Format::Text => printer.result(&design_text(&design)),
    }
    printer.note(&format!("{}: valid", args.file.display()));
    Ok(Outcome::Ok)
}
