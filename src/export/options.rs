//! What to export and how: the drawings' units, the DXF contour form, the files to write, the fitting
//! and point tolerances, the bore and its keyway standard ([`ExportOptions`], checked by
//! [`ExportOptions::validate`]).

use super::keyway::{KeyStandard, DEFAULT_BORE_DIAMETER_M};
use super::ExportError;
use crate::core::units::display_si;
use serde::Serialize;

/// Units of a drawing and of the CSV points.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum DrawingUnits {
    /// Millimetres (DXF $INSUNITS 4).
    Mm,
    /// Inches (DXF $INSUNITS 1).
    In,
}

impl DrawingUnits {
    /// Drawing units per metre.
    pub fn per_metre(self) -> f64 {
        match self {
            DrawingUnits::Mm => 1e3,
            DrawingUnits::In => 1.0 / crate::core::units::INCH_M,
        }
    }

    /// "mm" or "in".
    pub fn name(self) -> &'static str {
        match self {
            DrawingUnits::Mm => "mm",
            DrawingUnits::In => "in",
        }
    }

    /// Decimals for dimension text: 0.01 mm, 0.0001 in (the usual drawing resolution of each).
    pub fn decimals(self) -> usize {
        match self {
            DrawingUnits::Mm => 2,
            DrawingUnits::In => 4,
        }
    }

    /// Decimals of point coordinates in the CSV point file: 6 in mm (1 nm), 7 in inches (2.5 nm).
    pub fn point_decimals(self) -> usize {
        match self {
            DrawingUnits::Mm => 6,
            DrawingUnits::In => 7,
        }
    }
}

/// How the groove flanks (and the pitch curve, keyed bore) are written in the DXF.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ContourForm {
    /// Separate ARC and LINE entities, end to end (what CAM software chains and machines best).
    Arcs,
    /// One closed LWPOLYLINE per contour carrying the same arcs as bulges (identical geometry).
    Polyline,
}

/// Which files to write.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Formats {
    /// DXF drawing.
    pub dxf: bool,
    /// SVG drawing.
    pub svg: bool,
    /// CSV points.
    pub csv: bool,
    /// SolidWorks curve files of both flanks and the pitch curve.
    pub sldcrv: bool,
    /// CMM point lists of both flanks.
    pub cmm: bool,
    /// OpenSim motion (`.mot`) of the device, both legs together. The hip moment (`.sto`) reads the
    /// analysis' load history: [`opensim::device_hip_moment_sto`], which `gaitcam export` adds.
    pub opensim: bool,
    /// The DXF with the flanks as chord polylines.
    pub chord_dxf: bool,
}

impl Default for Formats {
    /// The drawings and points (DXF, SVG, CSV); the interchange formats only when asked for.
    fn default() -> Self {
        Formats {
            dxf: true,
            svg: true,
            csv: true,
            sldcrv: false,
            cmm: false,
            opensim: false,
            chord_dxf: false,
        }
    }
}

/// Export settings. The design file does not carry these yet; the defaults are documented per field.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ExportOptions {
    /// Units of the drawings and CSV files. Default mm.
    pub units: DrawingUnits,
    /// Largest distance of the exported arcs and lines from the exact flank, m. Default 1e-5 (0.01 mm).
    pub chordal_tolerance_m: f64,
    /// Bore (cam shaft) diameter, m. Default 0.75 in = 19.05 mm; `gaitcam run` and `gaitcam export` pass the
    /// design's shaft diameter, or the strength check's least shaft diameter, instead.
    pub bore_diameter_m: f64,
    /// Keyway standard for the bore. Default ANSI B17.1 (3/16 in square key for the 3/4 in bore).
    pub keyway: KeyStandard,
    /// DXF contour form. Default arcs and lines.
    pub contour: ContourForm,
    /// Files to write. Default DXF, SVG and CSV.
    pub formats: Formats,
    /// Spacing of the CMM points along each flank (arc length), m; adjusted to divide the flank evenly.
    /// Default 5e-4 (0.5 mm).
    pub cmm_spacing_m: f64,
    /// Decimals of the CMM point lists' numbers. Default 4 (0.1 um in mm).
    pub cmm_decimals: u32,
    /// Largest sagitta of the chord DXF's chords against the exact curves, m. Default 1e-5 (0.01 mm).
    pub chord_tolerance_m: f64,
}

impl Default for ExportOptions {
    fn default() -> Self {
        ExportOptions {
            units: DrawingUnits::Mm,
            chordal_tolerance_m: 1e-5,
            bore_diameter_m: DEFAULT_BORE_DIAMETER_M,
            keyway: KeyStandard::AnsiB17_1,
            contour: ContourForm::Arcs,
            formats: Formats::default(),
            cmm_spacing_m: 5e-4,
            cmm_decimals: DEFAULT_DECIMALS,
            chord_tolerance_m: 1e-5,
        }
    }
}

/// The command line's defaults, as it shows and parses them: [`ExportOptions::default`]'s chordal
/// tolerance, CMM spacing, CMM decimals and chord tolerance (held equal by a test).
pub const DEFAULT_TOLERANCE_TEXT: &str = "0.01 mm";
/// See [`DEFAULT_TOLERANCE_TEXT`].
pub const DEFAULT_SPACING_TEXT: &str = "0.5 mm";
/// See [`DEFAULT_TOLERANCE_TEXT`].
pub const DEFAULT_DECIMALS: u32 = 4;
/// See [`DEFAULT_TOLERANCE_TEXT`].
pub const DEFAULT_CHORD_TOLERANCE_TEXT: &str = "0.01 mm";

/// Largest chordal tolerance accepted, m: 1 mm is far coarser than any cam is made to.
const CHORDAL_TOLERANCE_MAX_M: f64 = 1e-3;

/// Smallest chordal tolerance accepted, m (0.1 um: below this the arcs outnumber any use, and f32
/// SVG coordinates no longer resolve it).
const CHORDAL_TOLERANCE_MIN_M: f64 = 1e-7;

/// Smallest CMM point spacing accepted, m (1 um: finer than any probe can resolve along a flank).
const CMM_SPACING_MIN_M: f64 = 1e-6;

/// Largest CMM point spacing accepted, m (50 mm: a few points per flank).
const CMM_SPACING_MAX_M: f64 = 5e-2;

/// A length setting within [min, max] or an error naming the field.
fn length_within(field: &'static str, v: f64, min: f64, max: f64) -> Result<(), ExportError> {
    if v.is_finite() && (min..=max).contains(&v) {
        return Ok(());
    }
    Err(ExportError::Option {
        field,
        value: v,
        reason: format!(
            "must be between {} and {}, got {}",
            display_si(min, "m", 4),
            display_si(max, "m", 4),
            display_si(v, "m", 4)
        ),
    })
}

impl ExportOptions {
    /// Checks the settings: finite, positive, in range.
    pub fn validate(&self) -> Result<(), ExportError> {
        for (field, v) in [
            ("chordal_tolerance_m", self.chordal_tolerance_m),
            ("chord_tolerance_m", self.chord_tolerance_m),
        ] {
            length_within(field, v, CHORDAL_TOLERANCE_MIN_M, CHORDAL_TOLERANCE_MAX_M)?;
        }
        length_within(
            "cmm_spacing_m",
            self.cmm_spacing_m,
            CMM_SPACING_MIN_M,
            CMM_SPACING_MAX_M,
        )?;
        if self.cmm_decimals > crate::core::units::decimal::MAX_DECIMALS {
            return Err(ExportError::Option {
                field: "cmm_decimals",
                value: f64::from(self.cmm_decimals),
                reason: format!(
                    "must be at most {}, got {}",
                    crate::core::units::decimal::MAX_DECIMALS,
                    self.cmm_decimals
                ),
            });
        }
        let d = self.bore_diameter_m;
        if !(d.is_finite() && d > 0.0) {
            return Err(ExportError::Option {
                field: "bore_diameter_m",
                value: d,
                reason: format!("must be > 0, got {}", display_si(d, "m", 3)),
            });
        }
        Ok(())
    }
}

#[cfg(test)]
mod default_text_tests {
    use super::*;
    use crate::core::units::{parse_si, Dimension};

    /// The command line's default texts are the library's defaults: one value, shown once.
    #[test]
    fn the_command_lines_defaults_are_the_options_defaults() {
        let d = ExportOptions::default();
        let len = |t| parse_si(t, Dimension::Length).unwrap();
        assert_eq!(len(DEFAULT_TOLERANCE_TEXT), d.chordal_tolerance_m);
        assert_eq!(len(DEFAULT_SPACING_TEXT), d.cmm_spacing_m);
        assert_eq!(len(DEFAULT_CHORD_TOLERANCE_TEXT), d.chord_tolerance_m);
        assert_eq!(DEFAULT_DECIMALS, d.cmm_decimals);
    }
}
