//! The arguments of `gaitcam export` and the request they make (`gaitcam::jobs::export`).

use super::failure::context;
use clap::{Args, ValueEnum};
use gaitcam::core::units::{parse_si, Dimension};
use gaitcam::export::{self, ContourForm, DrawingUnits, ExportOptions, Formats, KeyStandard};
use gaitcam::jobs::export::ExportRequest;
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
    pub design: Option<PathBuf>,
    /// Output folder, written as one set (default: outputs/<design-name>-drawings/).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Files to write, comma-separated.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "dxf,svg,csv")]
    format: Vec<FileFormat>,
    /// Drawing and CSV units.
    #[arg(long, value_enum, default_value = "mm")]
    units: UnitsArg,
    /// Largest distance of the exported arcs from the exact flanks, with its unit.
    #[arg(long, default_value = export::DEFAULT_TOLERANCE_TEXT)]
    tolerance: String,
    /// Bore (shaft) diameter, with its unit (default: hip-cam.shaft.diameter, or the shaft diameter the
    /// strength checks selected: the smallest preferred size that passes them).
    #[arg(long)]
    bore: Option<String>,
    /// Keyway standard (default: the bore's unit system, DIN for a metric bore, ANSI for an inch one).
    #[arg(long, value_enum)]
    keyway: Option<KeywayArg>,
    /// CMM point spacing along each flank (arc length), with its unit.
    #[arg(long, default_value = export::DEFAULT_SPACING_TEXT)]
    spacing: String,
    /// Decimals of the CMM point lists' numbers.
    #[arg(long, default_value_t = export::DEFAULT_DECIMALS)]
    decimals: u32,
    /// Largest sagitta of the chord DXF's chords against the exact curves, with its unit.
    #[arg(long, default_value = export::DEFAULT_CHORD_TOLERANCE_TEXT)]
    chord_tolerance: String,
    /// DXF contours as arcs and lines, or as polylines with bulges.
    #[arg(long, value_enum, default_value = "arcs")]
    contour: ContourArg,
    /// Replace an earlier export in the output folder, whole (a folder holding files of your own is
    /// refused even so). A drawing of a cam that fails a check is marked NOT FOR MANUFACTURE either way.
    #[arg(long)]
    pub force: bool,
}

impl ExportArgs {
    /// The drawings' settings, the bore and the keyway as given.
    pub fn request(&self) -> anyhow::Result<ExportRequest> {
        let length = |what: &str, text: &str| {
            parse_si(text, Dimension::Length).map_err(|e| context(format!("--{what}"), e))
        };
        let options = self.options(&length)?;
        Ok(ExportRequest {
            bore_m: match &self.bore {
                Some(b) => Some(length("bore", b)?),
                None => None,
            },
            keyway: self.keyway.map(|k| match k {
                KeywayArg::Ansi => KeyStandard::AnsiB17_1,
                KeywayArg::Din => KeyStandard::Din6885,
                KeywayArg::None => KeyStandard::None,
            }),
            hip_moment_sto: self.format.contains(&FileFormat::Sto),
            out_dir: self.out.clone(),
            force: self.force,
            options,
        })
    }

    fn options(
        &self,
        length: &dyn Fn(&str, &str) -> anyhow::Result<f64>,
    ) -> anyhow::Result<ExportOptions> {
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
            keyway: ExportOptions::default().keyway,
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
