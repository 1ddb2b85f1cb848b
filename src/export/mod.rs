//! Manufacturing drawings of the hip cams: DXF and SVG drawings at true scale and CSV point files.
//!
//! For each leg's cam: both groove flanks as closed chains of arcs and lines fitted within a chordal
//! tolerance ([`biarc`]), the pitch curve as construction geometry, the keyed bore, the blank's outer
//! circle, centre lines, the heel-strike (t = 0) mark, the direction of rotation, dimensions and a title
//! block, on named layers ([`drawing::Layer`]). The drawing is the cam seen as the synthesis sees it
//! (angles counter-clockwise positive, the cam turning clockwise; not mirrored).
//!
//! - `cam_files`: the set of files of a cam stage's cams ([`export_cams`]); `knee`: the knee cams' after
//!   the hip cams' ([`with_knee_cams`]); `exported`: what was made ([`Export`]); `text`: it for people.
//! - `options`: what to export and how ([`ExportOptions`]); `error`: why a drawing cannot be made.
//! - `biarc`: biarc fitting of a smooth closed curve, adaptive, G1.
//! - `profile`: the exact pitch curve and flanks of a leg as functions of t, and their chains.
//! - `keyway`: the bore and its keyway: the default bore, the standard of a bore, keyways by ANSI B17.1
//!   and DIN 6885.
//! - `drawing`: the format-neutral drawing; `sheet`: the cam drawing's layout.
//! - `dxf_writer` (R2000, the `dxf` crate), `svg_writer` (the `svg` crate), `points_csv`.
//! - Interchange formats: `sldcrv` (SolidWorks curve files), `cmm` (CMM point lists by arc length with
//!   normals), `opensim` (the device's motion `.mot` and hip moment `.sto`), `chords` and `chord_dxf`
//!   (flanks as chord polylines within a chord tolerance).
//!
//! - `marks`: the "NOT FOR MANUFACTURE" note of a cam that fails a check, from the analysis' check rows,
//!   on its drawing ([`marked_cam_drawing`]).
//!
//! Everything is a pure function of the design, the cam stage and its check results: identical input
//! gives identical bytes (no dates, no random identifiers). Files are returned as bytes; the caller
//! writes them as one set ([`crate::io::output::replace_folder`]). Conventions and CAD/CAM import:
//! `docs/export.md`.

pub mod biarc;
pub mod bore;
mod cam_files;
pub mod chord_dxf;
pub mod chords;
pub mod cmm;
pub mod drawing;
mod dxf_writer;
mod error;
mod exported;
#[cfg(test)]
mod interchange_tests;
pub mod keyway;
mod knee;
pub mod marks;
pub mod opensim;
mod options;
mod points_csv;
pub mod profile;
mod sheet;
pub mod sldcrv;
mod svg_writer;
#[cfg(test)]
mod tests;

pub use cam_files::{export_cams, export_files, file_stem, joint_file_stem};
pub use dxf_writer::{dxf_bytes, dxf_entity_counts};
pub use error::ExportError;
pub use exported::{CurveFit, Export, LegExport};
pub use keyway::{keyway_for_bore, KeyStandard, Keyway, DEFAULT_BORE_DIAMETER_M};
pub use knee::with_knee_cams;
pub use marks::{marked_cam_drawing, DrawingChecks, Verdict, NOT_FOR_MANUFACTURE};
pub use options::{
    ContourForm, DrawingUnits, ExportOptions, Formats, DEFAULT_CHORD_TOLERANCE_TEXT,
    DEFAULT_DECIMALS, DEFAULT_SPACING_TEXT, DEFAULT_TOLERANCE_TEXT,
};
pub use points_csv::points_csv;
pub use profile::{fit_curve, Curve, CurveError, FittedCurve};
pub use sheet::{cam_drawing, CamSheet};
pub use svg_writer::svg_string;
