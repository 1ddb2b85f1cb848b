//! The `[tolerances]` section: manufacturing tolerances of the hip cam drive, read by
//! `gaitcam study tolerance` (docs/tolerance.md). Every field is a length with its unit; a field the file
//! leaves out takes the assumed default stated on it, and the study says which values were assumed.

use super::problems::Problems;
use super::reader::Section;
use crate::core::units::Dimension::Length;
use serde::Serialize;
use toml::Table;

/// Assumed default of the link-length tolerances (r1, r3, r4): +-0.05 mm on a bore-to-bore distance of a
/// CNC-machined link (a third of ISO 2768-1 class f, +-0.15 mm over 30 to 120 mm).
pub const DEFAULT_LINK_LENGTH_M: f64 = 0.05e-3;
/// Assumed default of the hip-pivot position tolerances (x and y): +-0.05 mm, as the links.
pub const DEFAULT_PIVOT_POSITION_M: f64 = 0.05e-3;
/// Assumed default of the guide-offset tolerance (the follower guide's line from the cam centre):
/// +-0.05 mm, as the links.
pub const DEFAULT_GUIDE_OFFSET_M: f64 = 0.05e-3;
/// Assumed default of the cam profile's normal error: +-0.025 mm (0.001 in) along the flank normal, a
/// usual profile tolerance of a CNC-milled cam groove.
pub const DEFAULT_PROFILE_NORMAL_M: f64 = 0.025e-3;
/// Assumed default of the roller-diameter tolerance: +-0.0125 mm (catalog cam followers hold their
/// outer diameter to 0 / -0.025 mm; taken here as the same width about the nominal).
pub const DEFAULT_ROLLER_DIAMETER_M: f64 = 0.0125e-3;
/// Assumed default of the largest diametral clearance of the follower in its guide: 0.03 mm (an H7/g6
/// fit on a 10 to 18 mm guide leaves 6 to 35 um).
pub const DEFAULT_GUIDE_CLEARANCE_M: f64 = 0.03e-3;
/// The largest tolerance accepted, in metres: a manufacturing tolerance, not a design change
/// (`gaitcam study step-length` changes links by millimetres).
pub const MAX_TOLERANCE_M: f64 = 1e-3;

/// Manufacturing tolerances of the hip cam drive, in metres. Each is the half-width of a symmetric band
/// about the nominal (a dimension lies in nominal +- tolerance), except `guide_clearance_m`, the largest
/// clearance (it lies in [0, guide_clearance_m]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ManufacturingTolerances {
    /// r1 = |OH|, cam centre to hip pivot, in m. Default `DEFAULT_LINK_LENGTH_M`.
    pub r1_m: f64,
    /// r3 = |AB|, the coupler, in m. Default `DEFAULT_LINK_LENGTH_M`.
    pub r3_m: f64,
    /// r4 = |HB|, the crank, in m. Default `DEFAULT_LINK_LENGTH_M`.
    pub r4_m: f64,
    /// The hip pivot's x coordinate (ground frame), in m. Default `DEFAULT_PIVOT_POSITION_M`.
    pub hip_pivot_x_m: f64,
    /// The hip pivot's y coordinate, in m. Default `DEFAULT_PIVOT_POSITION_M`.
    pub hip_pivot_y_m: f64,
    /// The guide offset e (the guide line's distance from the cam centre), in m.
    /// Default `DEFAULT_GUIDE_OFFSET_M`.
    pub guide_offset_m: f64,
    /// The groove flank's displacement along its normal, in m (the same along the whole flank).
    /// Default `DEFAULT_PROFILE_NORMAL_M`.
    pub profile_normal_m: f64,
    /// The roller's diameter, in m. Default `DEFAULT_ROLLER_DIAMETER_M`.
    pub roller_diameter_m: f64,
    /// The largest diametral clearance of the follower in its guide, in m.
    /// Default `DEFAULT_GUIDE_CLEARANCE_M`.
    pub guide_clearance_m: f64,
    /// The design-file keys that were written; the others are the assumed defaults.
    pub given: Vec<String>,
}

/// The section's keys, with the default of each.
pub const TOLERANCE_KEYS: [(&str, f64); 9] = [
    ("r1", DEFAULT_LINK_LENGTH_M),
    ("r3", DEFAULT_LINK_LENGTH_M),
    ("r4", DEFAULT_LINK_LENGTH_M),
    ("hip-pivot-x", DEFAULT_PIVOT_POSITION_M),
    ("hip-pivot-y", DEFAULT_PIVOT_POSITION_M),
    ("guide-offset", DEFAULT_GUIDE_OFFSET_M),
    ("profile-normal", DEFAULT_PROFILE_NORMAL_M),
    ("roller-diameter", DEFAULT_ROLLER_DIAMETER_M),
    ("guide-clearance", DEFAULT_GUIDE_CLEARANCE_M),
];

impl ManufacturingTolerances {
    /// The values in the order of `TOLERANCE_KEYS`, in metres.
    pub fn values_m(&self) -> [f64; 9] {
        [
            self.r1_m,
            self.r3_m,
            self.r4_m,
            self.hip_pivot_x_m,
            self.hip_pivot_y_m,
            self.guide_offset_m,
            self.profile_normal_m,
            self.roller_diameter_m,
            self.guide_clearance_m,
        ]
    }

    /// Tolerances from values in the order of `TOLERANCE_KEYS`, in metres.
    pub fn from_values_m(v: [f64; 9], given: Vec<String>) -> Self {
        ManufacturingTolerances {
            r1_m: v[0],
            r3_m: v[1],
            r4_m: v[2],
            hip_pivot_x_m: v[3],
            hip_pivot_y_m: v[4],
            guide_offset_m: v[5],
            profile_normal_m: v[6],
            roller_diameter_m: v[7],
            guide_clearance_m: v[8],
            given,
        }
    }

    /// True when no field was written (every value is the assumed default).
    pub fn all_assumed(&self) -> bool {
        self.given.is_empty()
    }

    /// Whether the value of `key` is the assumed default.
    pub fn is_assumed(&self, key: &str) -> bool {
        !self.given.iter().any(|g| g == key)
    }
}

impl Default for ManufacturingTolerances {
    /// Every tolerance at its assumed default.
    fn default() -> Self {
        Self::from_values_m(TOLERANCE_KEYS.map(|(_, d)| d), Vec::new())
    }
}

/// The `[tolerances]` section: every key a length in [0, `MAX_TOLERANCE_M`].
pub(super) fn tolerances_spec(root: &Section, p: &mut Problems) -> ManufacturingTolerances {
    let empty = Table::new();
    let s = root
        .section("tolerances", false, p)
        .unwrap_or_else(|| Section::absent(&root.path_of("tolerances"), &empty));
    let mut given = Vec::new();
    let values = TOLERANCE_KEYS.map(|(key, default)| {
        if s.has(key) {
            given.push(key.to_string());
        }
        let v = s.quantity(key, Length, Some(default), p);
        if v.is_finite() && !(0.0..=MAX_TOLERANCE_M).contains(&v) {
            p.push(
                s.path_of(key),
                format!(
                    "must be a length in 0 mm .. {} mm (a manufacturing tolerance), got {}",
                    MAX_TOLERANCE_M * 1e3,
                    s.raw_text(key)
                ),
            );
        }
        v
    });
    s.finish(p);
    ManufacturingTolerances::from_values_m(values, given)
}
