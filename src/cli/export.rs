//! `gaitcam export DESIGN --out DIR`: manufacturing drawings (DXF, SVG) and CSV points of each leg's cam
//! (the hip cams, and the knee cams of a design with a `[knee-cam]`),
//! and on request the interchange formats (SolidWorks curves, CMM point lists, OpenSim motion and hip
//! moment, a chord-polyline DXF).

use super::{load, Failure, Outcome};
use crate::cli::printer::Printer;
use clap::{Args, ValueEnum};
use gaitcam::core::units::{parse_si, Dimension};
use gaitcam::design::{Design, Override};
use gaitcam::export::marks::BORE_CHECK_ID;
use gaitcam::export::{
    export_cams, opensim, with_knee_cams, ContourForm, DrawingChecks, DrawingUnits, ExportError,
    ExportOptions, Formats, KeyStandard,
};
use gaitcam::io::output::{
    check_folder_target, replace_folder, OutputFile, DRAWINGS_FOLDER_SUFFIX,
};
use gaitcam::stages::analysis::{Analysis, Scope};
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum FileFormat {
    Dxf,
    Svg,
    Csv,
    /// SolidWorks curve files (Curve Through XYZ Points) of both flanks and the pitch curve.
    Sldcrv,
    /// CMM point lists of both flanks (--spacing, --decimals).
    Cmm,
    /// OpenSim motion of the device (device_motion.mot).
    Mot,
    /// OpenSim storage of the device's hip moment (device_hip_moment.sto).
    Sto,
    /// DXF with the flanks as chord polylines (--chord-tolerance).
    ChordDxf,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum UnitsArg {
    Mm,
    In,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum KeywayArg {
    /// ANSI B17.1 square key (inch bores).
    Ansi,
    /// DIN 6885-1 form A (metric bores).
    Din,
    /// No keyway; a timing mark instead.
    None,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum ContourArg {
    /// ARC and LINE entities.
    Arcs,
    /// One closed LWPOLYLINE with bulges per contour.
    Polyline,
}

#[derive(Debug, Args)]
pub struct ExportArgs {
    /// The design file (TOML); without it, the built-in reference design.
    design: Option<PathBuf>,
    /// Output folder, written as one set (default: outputs/<design-name>-drawings/).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Files to write, comma-separated.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "dxf,svg,csv")]
    format: Vec<FileFormat>,
    /// Drawing and CSV units.
    #[arg(long, value_enum, default_value = "mm")]
    units: UnitsArg,
    /// Largest distance of the exported arcs from the exact flanks, with its unit.
    #[arg(long, default_value = "0.01 mm")]
    tolerance: String,
    /// Bore (shaft) diameter, with its unit (default: hip-cam.shaft.diameter, or the shaft diameter the
    /// strength checks selected: the smallest preferred size that passes them).
    #[arg(long)]
    bore: Option<String>,
    /// Keyway standard (default: the bore's unit system, DIN for a metric bore, ANSI for an inch one).
    #[arg(long, value_enum)]
    keyway: Option<KeywayArg>,
    /// CMM point spacing along each flank (arc length), with its unit.
    #[arg(long, default_value = "0.5 mm")]
    spacing: String,
    /// Decimals of the CMM point lists' numbers.
    #[arg(long, default_value_t = 4)]
    decimals: u32,
    /// Largest sagitta of the chord DXF's chords against the exact curves, with its unit.
    #[arg(long, default_value = "0.01 mm")]
    chord_tolerance: String,
    /// DXF contours as arcs and lines, or as polylines with bulges.
    #[arg(long, value_enum, default_value = "arcs")]
    contour: ContourArg,
    /// Replace an earlier export in the output folder, whole (a folder holding files of your own is
    /// refused even so). A drawing of a cam that fails a check is marked NOT FOR MANUFACTURE either way.
    #[arg(long)]
    force: bool,
}

impl ExportArgs {
    fn options(&self) -> Result<ExportOptions, Failure> {
        let length = |what: &str, text: &str| {
            parse_si(text, Dimension::Length).map_err(|e| Failure::context(format!("--{what}"), e))
        };
        Ok(ExportOptions {
            units: match self.units {
                UnitsArg::Mm => DrawingUnits::Mm,
                UnitsArg::In => DrawingUnits::In,
            },
            chordal_tolerance_m: length("tolerance", &self.tolerance)?,
            bore_diameter_m: match &self.bore {
                Some(b) => length("bore", b)?,
                None => ExportOptions::default().bore_diameter_m,
            },
            keyway: match self.keyway {
                Some(KeywayArg::Ansi) => KeyStandard::AnsiB17_1,
                Some(KeywayArg::Din) => KeyStandard::Din6885,
                Some(KeywayArg::None) => KeyStandard::None,
                None => ExportOptions::default().keyway,
            },
            contour: match self.contour {
                ContourArg::Arcs => ContourForm::Arcs,
                ContourArg::Polyline => ContourForm::Polyline,
            },
            formats: Formats {
                dxf: self.format.contains(&FileFormat::Dxf),
                svg: self.format.contains(&FileFormat::Svg),
                csv: self.format.contains(&FileFormat::Csv),
                sldcrv: self.format.contains(&FileFormat::Sldcrv),
                cmm: self.format.contains(&FileFormat::Cmm),
                opensim: self.format.contains(&FileFormat::Mot),
                chord_dxf: self.format.contains(&FileFormat::ChordDxf),
            },
            cmm_spacing_m: length("spacing", &self.spacing)?,
            cmm_decimals: self.decimals,
            chord_tolerance_m: length("chord-tolerance", &self.chord_tolerance)?,
        })
    }
}

pub fn run(args: &ExportArgs, set: &[Override], printer: &Printer) -> Result<Outcome, Failure> {
    let options = args.options()?;
    // The library names its settings fields; the user wrote options.
    options.validate().map_err(|e| match e {
        ExportError::Option { field, reason, .. } => {
            let flag = match field {
                "chordal_tolerance_m" => "tolerance",
                "bore_diameter_m" => "bore",
                "cmm_spacing_m" => "spacing",
                "cmm_decimals" => "decimals",
                "chord_tolerance_m" => "chord-tolerance",
                other => other,
            };
            Failure::message(format!("--{flag}: {reason}"))
        }
        other => other.into(),
    })?;
    let design = load(args.design.as_deref(), set)?;
    let out_dir = args
        .out
        .clone()
        .unwrap_or_else(|| drawings_out_dir(&design));
    // Refuse before any work: a target that is not a folder, or an earlier export without --force.
    check_folder_target(&out_dir)?;
    if !args.force && holds_anything(&out_dir) {
        return Err(Failure::message(format!(
            "{}: exists; --force replaces it",
            out_dir.display()
        )));
    }
    // The strength checks always run: the cam shaft's least diameter checks the bore, and the cam
    // part's checks (follower, contact, shaft) mark a drawing that fails them; the .sto needs the loads.
    let analysis = Analysis::of(&design, &Scope::full())?;
    let traj = &analysis.trajectories;
    let stage = match &analysis.cams {
        Ok(s) => s,
        Err(infeasible) => {
            printer.error(&format!("infeasible design, no cam to draw: {infeasible}"));
            return Ok(Outcome::CheckFailed);
        }
    };
    let mut options = options;
    match (&args.bore, &analysis.drive) {
        (None, Some(drive)) => {
            options.bore_diameter_m = gaitcam::stages::drive::bore_diameter_m(&design, drive);
            printer.note(&format!(
                "bore {} (from the cam shaft's strength check)",
                length(options.bore_diameter_m, options.units)
            ));
        }
        (None, None) => printer.note(&format!(
            "bore {} (the default: the strength checks were not evaluated)",
            length(options.bore_diameter_m, options.units)
        )),
        (Some(_), _) => {}
    }
    if args.keyway.is_none() {
        options.keyway = KeyStandard::for_bore(options.bore_diameter_m);
    }
    let checks = DrawingChecks::of(&analysis);
    let drawn = export_cams(&design, traj, stage, &checks, &options)
        .and_then(|hip| with_knee_cams(&design, analysis.knee.as_ref(), &checks, &options, hip));
    let mut export = match drawn {
        Ok(e) => e,
        Err(e) if e.is_design_outcome() => {
            printer.error(&format!("drawings NOT MADE: {e}"));
            return Ok(Outcome::CheckFailed);
        }
        Err(e) => return Err(e.into()),
    };
    if args.format.contains(&FileFormat::Sto) {
        let Some(loads) = analysis.loads.loads() else {
            let why = analysis
                .loads
                .walking_check()
                .and_then(|c| c.note)
                .unwrap_or_else(|| "no loads".into());
            printer.error(&format!("{} NOT MADE: {why}", opensim::MOMENT_FILE));
            return Ok(Outcome::CheckFailed);
        };
        export.files.push((
            opensim::MOMENT_FILE.to_string(),
            opensim::device_hip_moment_sto(&design, &stage.settings, loads).into_bytes(),
        ));
    }
    // One set: written into a temporary folder beside the target and swapped in whole, so that a refused,
    // failed or killed export leaves the earlier set as it was.
    let files: Vec<OutputFile> = export
        .files
        .iter()
        .map(|(name, bytes)| OutputFile {
            name: name.clone(),
            bytes: bytes.clone(),
        })
        .collect();
    let about = format!(
        "gaitcam export of design {}, hash {}",
        design.name, design.content_hash
    );
    let written = replace_folder(&out_dir, &files, &about)?;
    let mut text = export.curves_text();
    for (path, f) in written.iter().zip(&files) {
        text.push_str(&format!("  {} ({} bytes)\n", path.display(), f.bytes.len()));
    }
    printer.result(&text);
    let mut outcome = Outcome::Ok;
    for leg in export.legs.iter().filter(|l| !l.verdict.passes()) {
        outcome = Outcome::CheckFailed;
        printer.error(&format!(
            "{} drawn marked {}: {}",
            leg.label(),
            leg.verdict.heading(),
            leg.verdict.lines(options.units).join("; ")
        ));
    }
    if let Some(least) = export
        .legs
        .iter()
        .flat_map(|l| &l.verdict.failed)
        .filter(|c| c.id == BORE_CHECK_ID)
        .map(|c| c.limit)
        .reduce(f64::max)
    {
        printer.error(&format!(
            "bore {} below the cam shaft's least diameter {} (gaitcam check: shaft.diameter)",
            length(options.bore_diameter_m, options.units),
            length(least, options.units)
        ));
    }
    if let Some(Err(infeasible)) = analysis.knee.as_ref().map(|k| &k.cams) {
        printer.error(&format!("knee cams NOT DRAWN: infeasible: {infeasible}"));
        outcome = Outcome::CheckFailed;
    }
    Ok(outcome)
}

/// The default output folder of a design's drawings: `outputs/<design-name>-drawings/`, beside the run
/// folder (whose `drawings/` is the run's own).
fn drawings_out_dir(design: &Design) -> PathBuf {
    PathBuf::from("outputs").join(format!("{}{DRAWINGS_FOLDER_SUFFIX}", design.name))
}

/// True when `dir` is a folder with anything in it.
fn holds_anything(dir: &Path) -> bool {
    std::fs::read_dir(dir).is_ok_and(|mut entries| entries.next().is_some())
}

/// A length in the drawing's units: "31.55 mm", "1.2421 in".
fn length(value_m: f64, units: DrawingUnits) -> String {
    format!(
        "{:.*} {}",
        units.decimals(),
        value_m * units.per_metre(),
        units.name()
    )
}
