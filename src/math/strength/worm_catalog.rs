//! The worm-set catalog (`designs/catalogs/worm_sets.toml`) and the selection of the smallest stock set
//! for a self-locking drive.
//!
//! **Selection**: in catalog order (smallest centre distance first), the first set that self-locks
//! strictly (tan(lambda) < f_s, brief sec. 5) and whose momentary overload capacity (Stokes 1992, module
//! `worm`) carries the held wheel torque times the required safety factor, and whose catalog rating, where
//! it has one, carries the peak running wheel torque.

use serde::Serialize;

use super::catalog_entry::{entries, parse_text, Entry};
use super::error::StrengthError;
use super::worm::{WheelMaterial, WormGeometry};
use crate::core::units::Dimension;

/// One stock worm set.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WormSetEntry {
    /// The set (its `designation` is the catalog name).
    pub set: WormGeometry,
    /// Where the figures come from.
    pub source: String,
    /// Which figures are assumed (empty: all published).
    pub assumed: Vec<String>,
}

/// The worm-set catalog.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct WormSetCatalog {
    /// The sets, smallest first.
    pub sets: Vec<WormSetEntry>,
}

const KEYS: [&str; 15] = [
    "designation",
    "source",
    "assumed",
    "wheel-teeth",
    "starts",
    "wheel-pitch-diameter",
    "worm-pitch-diameter",
    "center-distance",
    "pressure-angle",
    "wheel-material",
    "friction-coefficient",
    "face-width",
    "catalog-output-torque",
    "catalog-speed",
    "note",
];

fn parse_set(i: usize, v: &toml::Value) -> Result<WormSetEntry, StrengthError> {
    let e = Entry::new("worm-set", "worm-set", i, v, "designation", &KEYS)?;
    let count = |field: &str| -> Result<u32, StrengthError> {
        match e.number(field)? {
            Some(x) if x.fract() == 0.0 && x <= 10_000.0 => Ok(x as u32),
            Some(x) => Err(e.err(field, format!("must be a whole number, got {x}"))),
            None => Err(e.err(field, "missing".into())),
        }
    };
    let wheel_material = WheelMaterial::from_name(&e.text("wheel-material")?);
    let set = WormGeometry {
        designation: e.text("designation")?,
        wheel_teeth: count("wheel-teeth")?,
        starts: count("starts")?,
        wheel_pitch_diameter_m: e.required("wheel-pitch-diameter", Dimension::Length)?,
        worm_pitch_diameter_m: e.required("worm-pitch-diameter", Dimension::Length)?,
        normal_pressure_angle_rad: e.required("pressure-angle", Dimension::Angle)?,
        friction_coefficient: e
            .number("friction-coefficient")?
            .ok_or_else(|| e.err("friction-coefficient", "missing".into()))?,
        center_distance_m: e.quantity("center-distance", Dimension::Length)?,
        face_width_m: e.quantity("face-width", Dimension::Length)?,
        wheel_material,
        bending_stress_factor_pa: None,
        catalog_output_torque_n_m: e.quantity("catalog-output-torque", Dimension::Torque)?,
        catalog_speed_rad_s: e.quantity("catalog-speed", Dimension::AngularSpeed)?,
    };
    set.validate("worm-set")
        .map_err(|x| e.err("-", x.to_string()))?;
    Ok(WormSetEntry {
        set,
        source: e.text("source")?,
        assumed: e.texts("assumed")?,
    })
}

impl WormSetCatalog {
    /// Reads a catalog from TOML text; errors name the entry and the field.
    pub fn from_toml_str(text: &str) -> Result<Self, StrengthError> {
        let top = parse_text("worm-set", text)?;
        let lists = entries("worm-set", &top, &["worm-set"])?;
        let sets = lists[0]
            .1
            .iter()
            .enumerate()
            .map(|(i, v)| parse_set(i, v))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self { sets })
    }

    /// The set with this designation.
    pub fn set_named(&self, name: &str) -> Option<&WormSetEntry> {
        self.sets.iter().find(|s| s.set.designation == name)
    }
}

/// One candidate set against the demand.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WormSetTrial {
    /// Catalog designation.
    pub designation: String,
    /// Centre distance, in m.
    pub center_distance_m: f64,
    /// tan(lambda) < f_s.
    pub self_locking: bool,
    /// Momentary overload capacity / held wheel torque (`None`: no S_bw).
    pub overload_safety_factor: Option<f64>,
    /// Adequate on every count.
    pub adequate: bool,
    /// Why not, in words (empty when adequate).
    pub shortfalls: Vec<String>,
    /// Which catalog figures are assumed.
    pub assumed: Vec<String>,
}

/// Every set of the catalog against the demand (module doc), in catalog order.
pub fn rate_worm_sets(
    catalog: &WormSetCatalog,
    holding_wheel_torque_n_m: f64,
    overload_safety_factor: f64,
    running_wheel_torque_n_m: f64,
) -> Vec<WormSetTrial> {
    catalog
        .sets
        .iter()
        .map(|e| {
            let w = &e.set;
            let mut shortfalls = Vec::new();
            if !w.self_locking() {
                shortfalls.push(format!(
                    "does not self-lock (tan lambda {:.4} >= f {})",
                    w.lead_angle_rad().tan(),
                    w.friction_coefficient
                ));
            }
            let sf = w
                .momentary_overload_capacity_n_m()
                .map(|c| c / holding_wheel_torque_n_m.max(f64::MIN_POSITIVE));
            match sf {
                Some(s) if s >= overload_safety_factor => {}
                Some(s) => shortfalls.push(format!(
                    "overload safety factor {s:.2} < {overload_safety_factor}"
                )),
                None => shortfalls.push("no overload capacity (not bronze)".into()),
            }
            if let Some(r) = w.catalog_output_torque_n_m {
                if r < running_wheel_torque_n_m {
                    shortfalls.push(format!(
                        "catalog rating {r:.1} N*m < running {running_wheel_torque_n_m:.1} N*m"
                    ));
                }
            }
            WormSetTrial {
                designation: w.designation.clone(),
                center_distance_m: w.center_distance_or_default_m(),
                self_locking: w.self_locking(),
                overload_safety_factor: sf,
                adequate: shortfalls.is_empty(),
                shortfalls,
                assumed: e.assumed.clone(),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const BUILTIN: &str = include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/designs/catalogs/worm_sets.toml"
    ));

    /// The built-in catalog: the brief's set (ratio 20, 1.625 in) is in it with tan(lambda) = 0.08; for the
    /// reference demand (42.87 N*m held, SF 2, 10.5 N*m running) the 1.333 in set fails on its overload
    /// factor (hand: p = pi 1.6667 / 20 = 0.26180 in, m = 0.083333 in, 4 x 10000 x 0.3686 x 0.26180 x
    /// 1.6667 x 0.083333 x cos(4.764 deg) = 534.2 lbf*in = 60.36 N*m, 60.36 / 42.87 = 1.41 < 2) and the
    /// brief's set is the smallest adequate one (104.33 / 42.87 = 2.43).
    #[test]
    fn smallest_self_locking_set_with_the_overload_factor() {
        let c = WormSetCatalog::from_toml_str(BUILTIN).unwrap();
        let brief = c
            .set_named("stock worm set, ratio 20, 1.625 in centre distance")
            .unwrap();
        assert!((brief.set.lead_angle_rad().tan() - 0.08).abs() < 1e-12);
        let trials = rate_worm_sets(&c, 42.87, 2.0, 10.5);
        assert!(!trials[0].adequate);
        assert!(
            (trials[0].overload_safety_factor.unwrap() - 60.36 / 42.87).abs() < 2e-3,
            "{:?}",
            trials[0]
        );
        let first = trials.iter().find(|t| t.adequate).unwrap();
        assert_eq!(first.designation, brief.set.designation);
        assert!((first.overload_safety_factor.unwrap() - 104.335 / 42.87).abs() < 1e-3);
        // Strictly: a set with f equal to tan(lambda) does not self-lock.
        let mut edge = c.clone();
        edge.sets[1].set.friction_coefficient = 0.08;
        assert!(!rate_worm_sets(&edge, 42.87, 2.0, 10.5)[1].adequate);
    }
}
