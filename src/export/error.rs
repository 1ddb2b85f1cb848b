//! Why a drawing could not be made: bad export settings, a curve that cannot be fitted, a bore that does
//! not fit or has no key, a device motion that cannot be solved, a DXF library failure.

use super::biarc::FitFailure;
use super::keyway::KeyStandard;
use super::DrawingUnits;
use crate::core::legs::Leg;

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
