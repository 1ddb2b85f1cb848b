//! `gaitcam validate FILE`: check a design and print it resolved in SI units.

use super::{load, Failure, Outcome, ReportFormat as Format};
use crate::cli::printer::Printer;
use clap::Args;
use gaitcam::design::{Design, Override};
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
                printer.result(&serde_json::to_string_pretty(
                    &serde_json::json!({"valid": false, "error": e}),
                )?);
            }
            return Err(Failure(e.to_string()));
        }
    };
    match args.format {
        Format::Json => {
            let v = serde_json::json!({"valid": true, "design": design});
            printer.result(&serde_json::to_string_pretty(&v)?);
        }
        Format::Text => printer.result(&text(&design)),
    }
    printer.note(&format!("{}: valid", args.file.display()));
    Ok(Outcome::Ok)
}

/// The resolved design as `path = value unit` lines, flattened from its JSON form.
fn text(design: &Design) -> String {
    let value = serde_json::to_value(design).unwrap_or_default();
    let mut lines = Vec::new();
    flatten("", &value, &mut lines);
    lines.join("\n")
}

fn flatten(prefix: &str, v: &serde_json::Value, out: &mut Vec<String>) {
    match v {
        serde_json::Value::Object(map) => {
            for (k, x) in map {
                let p = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                flatten(&p, x, out);
            }
        }
        other => out.push(format!("{prefix} = {other}")),
    }
}
