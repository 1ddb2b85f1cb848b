//! `gaitcam export DESIGN --out DIR`: manufacturing drawings (DXF, SVG) and CSV points of each leg's cam
//! (the hip cams, and the knee cams of a design with a `[knee-cam]`), and on request the interchange
//! formats (`gaitcam::jobs::export`; the bore and keyway decided by `export::bore`).

use super::export_args::ExportArgs;
use super::failure::message;
use super::{load, Outcome};
use crate::cli::printer::Printer;
use gaitcam::design::Override;
use gaitcam::export::ExportError;

pub fn run(args: &ExportArgs, set: &[Override], printer: &Printer) -> anyhow::Result<Outcome> {
    let request = args.request()?;
    // The library names its settings fields; the user wrote options.
    request.options.validate().map_err(|e| match e {
        ExportError::Option { field, reason, .. } => {
            let flag = match field {
                "chordal_tolerance_m" => "tolerance",
                "bore_diameter_m" => "bore",
                "cmm_spacing_m" => "spacing",
                "cmm_decimals" => "decimals",
                "chord_tolerance_m" => "chord-tolerance",
                other => other,
            };
            message(format!("--{flag}: {reason}"))
        }
        other => other.into(),
    })?;
    let design = load(args.design.as_deref(), set)?;
    let exported = gaitcam::jobs::export::export(&design, &request)?;
    if let Some(note) = exported.bore_note() {
        printer.note(&note);
    }
    if let Some(text) = exported.text() {
        printer.result(&text);
    }
    for line in &exported.problems {
        printer.error(line);
    }
    Ok(Outcome::of(exported.passes))
}
