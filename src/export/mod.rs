//! Manufacturing drawings of the hip cams: DXF and SVG drawings at true scale and CSV point files.
//!
//! For each leg's cam: both groove flanks as closed chains of arcs and lines fitted within a chordal
//! tolerance ([`biarc`]), the pitch curve as construction geometry, the keyed bore, the blank's outer
//! circle, centre lines, the heel-strike (t = 0) mark, the direction of rotation, dimensions and a title
//! block, on named layers ([`drawing::Layer`]). The drawing is the cam seen as the synthesis sees it
//! (angles counter-clockwise positive, the cam turning clockwise; not mirrored).
//!
//! - `biarc`: biarc fitting of a smooth closed curve, adaptive, G1.
//! - `profile`: the exact pitch curve and flanks of a leg as functions of t, and their chains.
//! - `keyway`: hub keyways by ANSI B17.1 and DIN 6885.
//! - `drawing`: the format-neutral drawing; `sheet`: the cam drawing's layout.
//! - `dxf_writer` (R2000, the `dxf` crate), `svg_writer` (the `svg` crate), `points_csv`.
//! - Interchange formats: `sldcrv` (SolidWorks curve files), `cmm` (CMM point lists by arc length with
//!   normals), `opensim` (the device's motion `.mot` and hip moment `.sto`), `chords` and `chord_dxf`
//!   (flanks as chord polylines within a chord tolerance).
//!
//! - `marks`: the "NOT FOR MANUFACTURE" note of a cam that fails a check, from the analysis' check rows.
//!
//! Everything is a pure function of the design, the cam stage and its check results: identical input
//! gives identical bytes (no dates, no random identifiers). Files are returned as bytes; the caller
//! writes them as one set ([`crate::io::output::replace_folder`]). Conventions and CAD/CAM import:
//! `docs/export.md`.

pub mod biarc;
pub mod bore;
pub mod chord_dxf;
pub mod chords;
pub mod cmm;
pub mod drawing;
mod dxf_writer;
#[cfg(test)]
mod interchange_tests;
pub mod keyway;
pub mod marks;
pub mod opensim;
mod points_csv;
pub mod profile;
mod sheet;
pub mod sldcrv;
mod svg_writer;
#[cfg(test)]
mod tests;
mod text;

pub use dxf_writer::{dxf_bytes, dxf_entity_counts};
pub use keyway::{keyway_for_bore, KeyStandard, Keyway};
pub use marks::{DrawingChecks, Verdict, NOT_FOR_MANUFACTURE};
pub use points_csv::points_csv;
pub use profile::{fit_curve, Curve, FittedCurve};
pub use sheet::{cam_drawing, CamSheet};
pub use svg_writer::svg_string;

use crate::core::legs::Joint;
use crate::core::legs::Leg;
use crate::core::units::display_si;
use crate::design::Design;
use crate::stages::cam::{CamLeg, CamStage};
use crate::stages::trajectory::{HipTrajectories, LegTrajectory};
use biarc::FitFailure;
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
            bore_diameter_m: 0.75 * crate::core::units::INCH_M,
            keyway: KeyStandard::AnsiB17_1,
            contour: ContourForm::Arcs,
            formats: Formats::default(),
            cmm_spacing_m: 5e-4,
            cmm_decimals: 4,
            chord_tolerance_m: 1e-5,
        }
    }
}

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

/// Why a drawing could not be made (bad input or a cam that cannot be drawn; exit code 2).
#[derive(Debug, Clone, thiserror::Error)]
pub enum ExportError {
    /// An export setting is out of range.
    #[error("export option {field} = {value}: {reason}")]
    Option {
        /// The field.
        field: &'static str,
        /// The value.
        value: f64,
        /// Why.
        reason: String,
    },
    /// A curve could not be fitted with arcs (a cusp, an undercut).
    #[error("{leg} leg {curve}: {failure}")]
    Fit {
        /// The leg.
        leg: Leg,
        /// The curve.
        curve: &'static str,
        /// The diagnostic.
        failure: FitFailure,
    },
    /// The keyed bore does not fit inside the groove's inner flank.
    #[error(
        "{leg} leg: the bore (diameter {}, keyway top {} from the centre) leaves no wall inside the base circle (radius {})",
        length_text(*.bore_diameter_m, *.units),
        length_text(*.keyway_top_m, *.units),
        length_text(*.base_circle_radius_m, *.units)
    )]
    BoreTooLarge {
        /// The leg.
        leg: Leg,
        /// The drawing's units, in which the message gives the lengths.
        units: DrawingUnits,
        /// Bore diameter, m.
        bore_diameter_m: f64,
        /// Keyway top from the centre (or bore radius without keyway), m.
        keyway_top_m: f64,
        /// Base circle radius, m.
        base_circle_radius_m: f64,
    },
    /// The standard has no key for this bore.
    #[error(
        "no {standard:?} key for a bore of diameter {}; choose another standard or none",
        length_text(*.bore_diameter_m, *.units)
    )]
    NoKey {
        /// The standard.
        standard: KeyStandard,
        /// The drawing's units, in which the message gives the diameter.
        units: DrawingUnits,
        /// Bore diameter, m.
        bore_diameter_m: f64,
    },
    /// The device's motion could not be solved forward from a cam (an outcome of the design).
    #[error("{leg} leg: the device motion cannot be made: {reason}")]
    Motion {
        /// The leg.
        leg: Leg,
        /// Why.
        reason: String,
    },
    /// The DXF library failed (a bug).
    #[error("internal error writing the DXF of the {leg} leg: {reason}")]
    Dxf {
        /// The leg.
        leg: Leg,
        /// The cause.
        reason: String,
    },
}

impl ExportError {
    /// True when the design's cams cannot be drawn as asked (an undercut or cusp in a flank, a bore with
    /// no wall or no key): an outcome of a valid design, not bad input or a bug.
    pub fn is_design_outcome(&self) -> bool {
        matches!(
            self,
            ExportError::Fit { .. }
                | ExportError::BoreTooLarge { .. }
                | ExportError::NoKey { .. }
                | ExportError::Motion { .. }
        )
    }
}

/// A length in a drawing's units with its decimals: "60.00 mm", "2.3622 in".
fn length_text(value_m: f64, units: DrawingUnits) -> String {
    format!(
        "{:.*} {}",
        units.decimals(),
        value_m * units.per_metre(),
        units.name()
    )
}

/// What was exported for one leg's cam.
#[derive(Debug, Clone, Serialize)]
pub struct LegExport {
    /// The joint whose cam it is.
    pub joint: Joint,
    /// The leg.
    pub leg: Leg,
    /// Per curve (inner flank, outer flank, pitch): arcs, lines, deviation, tangency.
    pub curves: Vec<CurveFit>,
    /// Cam blank outer radius, m.
    pub cam_outer_radius_m: f64,
    /// The keyway, if any.
    pub keyway: Option<Keyway>,
    /// What the drawing says of the cam's checks: empty when it passes them all, else the failed checks
    /// (and what was not evaluated) that its "NOT FOR MANUFACTURE" note names.
    #[serde(skip_serializing_if = "Verdict::passes")]
    pub verdict: Verdict,
}

/// How one curve was fitted.
#[derive(Debug, Clone, Serialize)]
pub struct CurveFit {
    /// Which curve.
    pub curve: Curve,
    /// Number of arcs.
    pub arcs: usize,
    /// Number of lines.
    pub lines: usize,
    /// Largest sampled deviation from the exact curve, m.
    pub max_deviation_m: f64,
    /// Largest angle between consecutive pieces, rad.
    pub max_joint_angle_rad: f64,
}

/// The export of every leg: the files (name, bytes) and the fit figures.
#[derive(Debug, Clone)]
pub struct Export {
    /// Files in a predictable order: per leg (right, then left as synthesized) DXF, SVG, CSV, then the
    /// leg's SolidWorks curves, CMM lists and chord DXF; last the device motion (`.mot`).
    pub files: Vec<(String, Vec<u8>)>,
    /// Per leg.
    pub legs: Vec<LegExport>,
}

/// The file names of one leg's hip cam drawings: `hip_cam_<leg>_<units>.dxf`, `.svg`,
/// `hip_cam_<leg>_<units>_points.csv`.
pub fn file_stem(leg: Leg, units: DrawingUnits) -> String {
    joint_file_stem(Joint::Hip, leg, units)
}

/// The file names of one joint's cam drawings: `<joint>_cam_<leg>_<units>` (`knee_cam_right_mm.dxf`).
pub fn joint_file_stem(joint: Joint, leg: Leg, units: DrawingUnits) -> String {
    format!("{}_cam_{}_{}", joint.name(), leg.name(), units.name())
}

/// Draws every leg's cam of the cam stage (a hip or a knee cam stage: the files are named after its
/// joint) and returns the files with the fit figures. The device motion (`.mot`) is the hip cams'. A cam
/// that fails a check of `checks` (or its bore the cam shaft's least diameter), or whose checks are not
/// all evaluated, is drawn with the "NOT FOR MANUFACTURE" note ([`marks`]) in every drawing (DXF, SVG,
/// chord DXF).
pub fn export_cams(
    design: &Design,
    traj: &HipTrajectories,
    stage: &CamStage,
    checks: &DrawingChecks,
    options: &ExportOptions,
) -> Result<Export, ExportError> {
    options.validate()?;
    let mut out = Export {
        files: Vec::new(),
        legs: Vec::new(),
    };
    for cam in &stage.legs {
        let (sheet, verdict) = marked_cam_drawing(
            design,
            &stage.settings,
            traj.leg(cam.leg),
            cam,
            checks,
            options,
        )?;
        let stem = joint_file_stem(cam.joint, cam.leg, options.units);
        if options.formats.dxf {
            out.files.push((
                format!("{stem}.dxf"),
                dxf_bytes(
                    &sheet.drawing,
                    options.contour,
                    &guid_seed(design, cam),
                    cam.leg,
                )?,
            ));
        }
        if options.formats.svg {
            out.files.push((
                format!("{stem}.svg"),
                svg_string(&sheet.drawing, &sheet.title).into_bytes(),
            ));
        }
        if options.formats.csv {
            out.files.push((
                format!("{stem}_points.csv"),
                points_csv(cam, options.units).into_bytes(),
            ));
        }
        interchange_files(
            design,
            traj.leg(cam.leg),
            stage,
            cam,
            &sheet,
            options,
            &mut out,
        )?;
        out.legs.push(leg_export(cam, &sheet, verdict));
    }
    if options.formats.opensim && stage.settings.joint == Joint::Hip {
        out.files.push((
            opensim::MOTION_FILE.to_string(),
            opensim::device_motion_mot(design, traj, stage)?.into_bytes(),
        ));
    }
    Ok(out)
}

/// One leg's cam drawing ([`cam_drawing`]) with the "NOT FOR MANUFACTURE" note of its verdict under
/// the title block when the cam fails a check of `checks` ([`marks`]), and the verdict.
pub fn marked_cam_drawing(
    design: &Design,
    settings: &crate::stages::cam::CamSettings,
    traj: &LegTrajectory,
    cam: &CamLeg,
    checks: &DrawingChecks,
    options: &ExportOptions,
) -> Result<(CamSheet, Verdict), ExportError> {
    let mut sheet = cam_drawing(design, settings, traj, cam, options)?;
    let verdict = checks.verdict(cam.joint, cam.leg, options.bore_diameter_m);
    marks::draw_mark(&mut sheet.drawing, &verdict);
    Ok((sheet, verdict))
}

/// The hip cams' drawings with the knee cams' after them, when the design has knee cams that could be
/// made (knee cams that cannot be made have no drawings; the run's summary says why).
pub fn with_knee_cams(
    design: &Design,
    knee: Option<&crate::stages::analysis::KneeCams>,
    checks: &DrawingChecks,
    options: &ExportOptions,
    mut hip: Export,
) -> Result<Export, ExportError> {
    if let Some((k, stage)) = knee.and_then(|k| k.cams.as_ref().ok().map(|s| (k, s))) {
        hip.append(export_cams(
            design,
            &k.trajectories,
            stage,
            checks,
            options,
        )?);
    }
    Ok(hip)
}

/// What the DXF's fixed GUIDs are made from: the design's hash for a hip cam (as always), the hash and
/// the joint for another joint's cam, so that the knee cam's file is not the hip cam's by its GUIDs.
fn guid_seed(design: &Design, cam: &CamLeg) -> String {
    match cam.joint {
        Joint::Hip => design.content_hash.clone(),
        joint => format!("{} {}", design.content_hash, joint.name()),
    }
}

/// One leg's interchange files (SolidWorks curves, CMM point lists, chord DXF), as `options` asks.
fn interchange_files(
    design: &Design,
    traj: &LegTrajectory,
    stage: &CamStage,
    cam: &CamLeg,
    sheet: &CamSheet,
    options: &ExportOptions,
    out: &mut Export,
) -> Result<(), ExportError> {
    let stem = joint_file_stem(cam.joint, cam.leg, options.units);
    if options.formats.sldcrv {
        for curve in Curve::ALL {
            out.files.push((
                format!("{stem}_{}.sldcrv", curve.slug()),
                sldcrv::sldcrv_text(cam, curve, options.units).into_bytes(),
            ));
        }
    }
    if options.formats.cmm {
        for curve in [Curve::InnerFlank, Curve::OuterFlank] {
            let points = cmm::cmm_points(&stage.settings, traj, curve, options.cmm_spacing_m)
                .map_err(|failure| ExportError::Fit {
                    leg: cam.leg,
                    curve: curve.name(),
                    failure,
                })?;
            out.files.push((
                format!("{stem}_{}_cmm.csv", curve.slug()),
                cmm::cmm_csv(&points, options.units, options.cmm_decimals).into_bytes(),
            ));
        }
    }
    if options.formats.chord_dxf {
        let chords = chord_dxf::chord_curves(&stage.settings, traj, options.chord_tolerance_m)?;
        let drawing =
            chord_dxf::chord_drawing(sheet, &chords, options.chord_tolerance_m, options.units);
        out.files.push((
            format!("{stem}_chords.dxf"),
            dxf_bytes(
                &drawing,
                ContourForm::Polyline,
                &guid_seed(design, cam),
                cam.leg,
            )?,
        ));
    }
    Ok(())
}

/// The files only: (file name, bytes) for every leg, for callers that just write them.
pub fn export_files(
    design: &Design,
    traj: &HipTrajectories,
    stage: &CamStage,
    checks: &DrawingChecks,
    options: &ExportOptions,
) -> Result<Vec<(String, Vec<u8>)>, ExportError> {
    Ok(export_cams(design, traj, stage, checks, options)?.files)
}

impl LegExport {
    /// "right leg" for a hip cam (as the hip's outputs always said), "right leg knee cam" for a knee cam.
    pub fn label(&self) -> String {
        match self.joint {
            Joint::Hip => format!("{} leg", self.leg.name()),
            joint => format!("{} leg {} cam", self.leg.name(), joint.name()),
        }
    }
}

impl Export {
    /// The files and figures of `other` (another joint's cams) after these.
    pub fn append(&mut self, other: Export) {
        self.files.extend(other.files);
        self.legs.extend(other.legs);
    }

    /// One line for a run's summary: arcs per flank and the largest deviation, per leg.
    pub fn summary(&self) -> String {
        let legs: Vec<String> = self
            .legs
            .iter()
            .map(|l| {
                let flank = |c: Curve| l.curves.iter().find(|f| f.curve == c);
                let (inner, outer) = (flank(Curve::InnerFlank), flank(Curve::OuterFlank));
                let pieces = |f: Option<&CurveFit>| f.map_or(0, |f| f.arcs + f.lines);
                let dev = [inner, outer]
                    .iter()
                    .flatten()
                    .map(|f| f.max_deviation_m)
                    .fold(0.0, f64::max);
                format!(
                    "{} {} + {} arcs, max deviation {:.1} um",
                    l.label(),
                    pieces(inner),
                    pieces(outer),
                    1e6 * dev
                )
            })
            .collect();
        let marked: Vec<String> = self
            .legs
            .iter()
            .filter(|l| !l.verdict.passes())
            .map(|l| {
                format!(
                    "{} ({})",
                    l.label(),
                    l.verdict.lines(DrawingUnits::Mm).join("; ")
                )
            })
            .collect();
        let marked = if marked.is_empty() {
            String::new()
        } else {
            format!("; marked {NOT_FOR_MANUFACTURE}: {}", marked.join("; "))
        };
        format!(
            "cam drawings: {} files; {}{marked}",
            self.files.len(),
            legs.join("; ")
        )
    }
}

fn leg_export(cam: &CamLeg, sheet: &CamSheet, verdict: Verdict) -> LegExport {
    LegExport {
        joint: cam.joint,
        leg: cam.leg,
        curves: sheet
            .curves
            .iter()
            .map(|c| CurveFit {
                curve: c.curve,
                arcs: c.arcs(),
                lines: c.lines(),
                max_deviation_m: c.max_deviation_m,
                max_joint_angle_rad: c.max_joint_angle_rad,
            })
            .collect(),
        cam_outer_radius_m: cam.cam_outer_radius_m,
        keyway: sheet.keyway,
        verdict,
    }
}
