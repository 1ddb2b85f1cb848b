//! The worm-set catalog (`designs/catalogs/worm_sets.toml`): stock worm sets, smallest centre distance
//! first, with where their figures come from and which are assumed.
//!
//! Read by serde: the rows as the file writes them, then a [`WormSetEntry`] in SI. The strength checks'
//! `WormGeometry` (a design file can also give its own) is made from an entry by `From` in
//! `math::strength::worm`; the selection of the smallest adequate set is `math::strength::worm_selection`.

use serde::{Deserialize, Serialize};

use super::quantity::{Angle, AngularSpeed, Length, Positive, Quantity, Torque};
use super::read::{CatalogError, Layout};

const LAYOUT: Layout = Layout {
    catalog: "worm-set",
    rows: &[("worm-set", "designation")],
};

/// The most teeth (or starts) a catalog set may have.
const MAX_TEETH: u32 = 10_000;

/// One stock worm set (SI).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WormSetEntry {
    /// Catalog name.
    pub designation: String,
    /// Where the figures come from.
    pub source: String,
    /// Which figures are assumed (empty: all published).
    pub assumed: Vec<String>,
    /// Number of wheel teeth (>= 1).
    pub wheel_teeth: u32,
    /// Number of worm starts (>= 1).
    pub starts: u32,
    /// Wheel pitch diameter D, in m.
    pub wheel_pitch_diameter_m: f64,
    /// Worm pitch diameter d, in m.
    pub worm_pitch_diameter_m: f64,
    /// Centre distance, in m (`None`: (D + d) / 2).
    pub center_distance_m: Option<f64>,
    /// Normal pressure angle, in rad, in (0, pi/2).
    pub normal_pressure_angle_rad: f64,
    /// Wheel material name ("bronze", "chilled-cast-bronze", ...).
    pub wheel_material: String,
    /// Breakaway friction coefficient (near zero sliding speed).
    pub friction_coefficient: f64,
    /// Wheel face width, in m (`None`: not given).
    pub face_width_m: Option<f64>,
    /// The catalog's output torque rating, in N*m (`None`: no rating).
    pub catalog_output_torque_n_m: Option<f64>,
    /// The speed the rating refers to, in rad/s.
    pub catalog_speed_rad_s: Option<f64>,
}

/// The worm-set catalog.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct WormSetCatalog {
    /// The sets, smallest first.
    pub sets: Vec<WormSetEntry>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct WormSetFile {
    schema_version: Option<toml::Value>,
    #[serde(default)]
    worm_set: Vec<WormSetRow>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct WormSetRow {
    designation: String,
    source: String,
    #[serde(default)]
    assumed: Vec<String>,
    wheel_teeth: u32,
    starts: u32,
    wheel_pitch_diameter: Quantity<Length>,
    worm_pitch_diameter: Quantity<Length>,
    center_distance: Option<Quantity<Length>>,
    pressure_angle: Quantity<Angle>,
    wheel_material: String,
    friction_coefficient: Positive,
    face_width: Option<Quantity<Length>>,
    catalog_output_torque: Option<Quantity<Torque>>,
    catalog_speed: Option<Quantity<AngularSpeed>>,
    #[serde(default)]
    #[allow(dead_code)]
    note: String,
}

fn entry(index: usize, row: WormSetRow) -> Result<WormSetEntry, CatalogError> {
    let err = |field: &str, message: String| {
        LAYOUT.row_error("worm-set", index, &row.designation, field, message)
    };
    for (field, n) in [("wheel-teeth", row.wheel_teeth), ("starts", row.starts)] {
        if !(1..=MAX_TEETH).contains(&n) {
            return Err(err(
                field,
                format!("must be a whole number from 1 to {MAX_TEETH}, got {n}"),
            ));
        }
    }
    let phi = row.pressure_angle.si();
    if phi >= std::f64::consts::FRAC_PI_2 {
        return Err(err(
            "pressure-angle",
            format!("must be below 90 deg, got {:.4} deg", phi.to_degrees()),
        ));
    }
    Ok(WormSetEntry {
        wheel_teeth: row.wheel_teeth,
        starts: row.starts,
        wheel_pitch_diameter_m: row.wheel_pitch_diameter.si(),
        worm_pitch_diameter_m: row.worm_pitch_diameter.si(),
        center_distance_m: row.center_distance.map(Quantity::si),
        normal_pressure_angle_rad: phi,
        friction_coefficient: row.friction_coefficient.0,
        face_width_m: row.face_width.map(Quantity::si),
        catalog_output_torque_n_m: row.catalog_output_torque.map(Quantity::si),
        catalog_speed_rad_s: row.catalog_speed.map(Quantity::si),
        designation: row.designation,
        source: row.source,
        assumed: row.assumed,
        wheel_material: row.wheel_material,
    })
}

impl WormSetCatalog {
    /// Reads a catalog from TOML text; errors name the entry and the field.
    pub fn from_toml_str(text: &str) -> Result<Self, CatalogError> {
        let file: WormSetFile = LAYOUT.read(text)?;
        LAYOUT.schema(&file.schema_version)?;
        let sets = file
            .worm_set
            .into_iter()
            .enumerate()
            .map(|(i, r)| entry(i, r))
            .collect::<Result<_, _>>()?;
        Ok(Self { sets })
    }

    /// The set with this designation.
    pub fn set_named(&self, name: &str) -> Option<&WormSetEntry> {
        self.sets.iter().find(|s| s.designation == name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BUILTIN: &str = include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/designs/catalogs/worm_sets.toml"
    ));

    /// The built-in catalog reads in SI: the brief's set (ratio 20, 1.625 in, 470 lbf*in at 100 rpm).
    #[test]
    fn builtin_worm_sets_read_in_si() {
        let c = WormSetCatalog::from_toml_str(BUILTIN).unwrap();
        let s = c
            .set_named("stock worm set, ratio 20, 1.625 in centre distance")
            .unwrap();
        assert_eq!((s.wheel_teeth, s.starts), (20, 1));
        assert!((s.center_distance_m.unwrap() - 1.625 * 0.0254).abs() < 1e-15);
        assert!((s.normal_pressure_angle_rad - 14.5f64.to_radians()).abs() < 1e-15);
        assert!(
            (s.catalog_speed_rad_s.unwrap() - 100.0 * std::f64::consts::TAU / 60.0).abs() < 1e-12
        );
        assert_eq!(s.wheel_material, "bronze");
    }

    /// A set's counts and pressure angle are checked as the file writes them.
    #[test]
    fn worm_set_errors_name_the_file_field() {
        let one = BUILTIN
            .split("\n[[worm-set]]")
            .take(2)
            .collect::<Vec<_>>()
            .join("\n[[worm-set]]");
        let e = WormSetCatalog::from_toml_str(&one.replace("starts = 1", "starts = 0"))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("worm-set[0]") && e.contains("field `starts`: must be a whole number"),
            "{e}"
        );
        let e = WormSetCatalog::from_toml_str(&one.replace("\"14.5 deg\"", "\"95 deg\""))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("field `pressure-angle`: must be below 90 deg"),
            "{e}"
        );
        let e = WormSetCatalog::from_toml_str(
            &one.replace("friction-coefficient = 0.1", "friction-coefficient = -0.1"),
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("field `friction-coefficient`: must be a number > 0, got -0.1"),
            "{e}"
        );
    }
}
