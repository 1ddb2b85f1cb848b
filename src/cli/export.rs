//! `gaitcam export DESIGN --out DIR`: manufacturing drawings (DXF, SVG) and CSV points of each leg's cam
//! (the hip cams, and the knee cams of a design with a `[knee-cam]`),
//! and on request the interchange formats (SolidWorks curves, CMM point lists, OpenSim motion and hip
//! moment, a chord-polyline DXF).

use super::{default_out_dir, load, Failure, Outcome};
use crate::cli::printer::Printer;
use clap::{Args, ValueEnum};
use gaitcam::analysis::{Analysis, Scope};
use gaitcam::design::Override;
use gaitcam::export::{
    export_cams, opensim, with_knee_cams, ContourForm, DrawingUnits, ExportError, ExportOptions,
    Formats, KeyStandard,
};
use gaitcam::output::{check_target, write_atomic};
use gaitcam::trajectory::Leg;
use gaitcam::units::{parse_si, Dimension};
use std::path::PathBuf;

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
    /// Output folder (default: outputs/<design-name>/drawings/).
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
    /// Overwrite existing files.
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
        .unwrap_or_else(|| default_out_dir(&design).join("drawings"));
    let analysis = Analysis::of(
        &design,
        &Scope {
            legs: Leg::BOTH.to_vec(),
            // The bore comes from the cam shaft's strength check unless --bore gives it; the .sto
            // file needs the loads.
            strength: args.bore.is_none() || args.format.contains(&FileFormat::Sto),
            load_case: true,
        },
    )?;
    let traj = &analysis.trajectories;
    let stage = match &analysis.cams {
        Ok(s) => s,
        Err(infeasible) => {
            printer.error(&format!("infeasible design, no cam to draw: {infeasible}"));
            return Ok(Outcome::CheckFailed);
        }
    };
    let mut options = options;
    if let Some(drive) = &analysis.drive {
        options.bore_diameter_m = gaitcam::drive::bore_diameter_m(&design, drive);
        printer.note(&format!(
            "bore {:.2} mm (from the cam shaft's strength check)",
            1e3 * options.bore_diameter_m
        ));
    }
    if args.keyway.is_none() {
        options.keyway = KeyStandard::for_bore(options.bore_diameter_m);
    }
    let drawn = export_cams(&design, traj, stage, &options)
        .and_then(|hip| with_knee_cams(&design, analysis.knee.as_ref(), &options, hip));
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
    // Refuse before writing anything, so a refused export leaves the folder as it was. A symbolic link
    // (even a dangling one), a device or a FIFO is refused with --force too.
    for (name, _) in &export.files {
        check_target(&out_dir.join(name), args.force)?;
    }
    let mut text = export.curves_text();
    for (name, bytes) in &export.files {
        let path = out_dir.join(name);
        write_atomic(&path, bytes, args.force)?;
        text.push_str(&format!("  {} ({} bytes)\n", path.display(), bytes.len()));
    }
    printer.result(&text);
    if let Some(Err(infeasible)) = analysis.knee.as_ref().map(|k| &k.cams) {
        printer.error(&format!("knee cams NOT DRAWN: infeasible: {infeasible}"));
        return Ok(Outcome::CheckFailed);
    }
    if !stage.all_pass() || analysis.knee.as_ref().is_some_and(|k| !k.all_pass()) {
        printer.note("note: some kinematic checks of this cam fail (see `gaitcam cam`); the drawings show it as designed");
    }
    Ok(Outcome::Ok)
}
