//! The bore and keyway a cam's drawings carry, decided once for `gaitcam export` and `gaitcam run`: the
//! bore given (`export --bore`), else the design's shaft diameter, else the largest shaft diameter the
//! strength checks selected (`drive::bore_diameter_m`), else [`ExportOptions`]'s default when the
//! strength checks were not evaluated; the keyway given, else the bore's unit system's standard
//! ([`KeyStandard::for_bore`]).

use super::{ExportOptions, KeyStandard};
use crate::design::Design;
use crate::stages::analysis::Analysis;

/// Where the drawn bore's diameter came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BoreSource {
    /// Given by the caller (`export --bore`).
    Given,
    /// The design's shaft diameter, or the one the cam shaft's strength check selected.
    StrengthCheck,
    /// [`ExportOptions`]'s default: the strength checks were not evaluated.
    Default,
}

/// `options` with the bore and keyway of the drawings of `design`'s cams decided: `bore_m` and `keyway`
/// when given, else as the module says. Returns the options and where the bore came from.
pub fn drawing_options(
    design: &Design,
    analysis: &Analysis,
    options: ExportOptions,
    bore_m: Option<f64>,
    keyway: Option<KeyStandard>,
) -> (ExportOptions, BoreSource) {
    let (bore_diameter_m, source) = match (bore_m, &analysis.drive) {
        (Some(b), _) => (b, BoreSource::Given),
        (None, Some(drive)) => (
            crate::stages::drive::bore_diameter_m(design, drive),
            BoreSource::StrengthCheck,
        ),
        (None, None) => (
            ExportOptions::default().bore_diameter_m,
            BoreSource::Default,
        ),
    };
    let keyway = keyway.unwrap_or_else(|| KeyStandard::for_bore(bore_diameter_m));
    (
        ExportOptions {
            bore_diameter_m,
            keyway,
            ..options
        },
        source,
    )
}
