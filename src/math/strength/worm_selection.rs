//! The selection of the smallest stock worm set for a self-locking drive, from the worm-set catalog
//! (`io::catalog::worm_sets`).
//!
//! **Selection**: in catalog order (smallest centre distance first), the first set that self-locks
//! strictly (tan(lambda) < f_s, brief sec. 5) and whose momentary overload capacity (Stokes 1992, module
//! `worm`) carries the held wheel torque times the required safety factor, and whose catalog rating, where
//! it has one, carries the peak running wheel torque.

use serde::Serialize;

use super::worm::WormGeometry;
use crate::io::catalog::worm_sets::WormSetCatalog;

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
            let w = &WormGeometry::from(e);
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
        assert!((WormGeometry::from(brief).lead_angle_rad().tan() - 0.08).abs() < 1e-12);
        let trials = rate_worm_sets(&c, 42.87, 2.0, 10.5);
        assert!(!trials[0].adequate);
        assert!(
            (trials[0].overload_safety_factor.unwrap() - 60.36 / 42.87).abs() < 2e-3,
            "{:?}",
            trials[0]
        );
        let first = trials.iter().find(|t| t.adequate).unwrap();
        assert_eq!(first.designation, brief.designation);
        assert!((first.overload_safety_factor.unwrap() - 104.335 / 42.87).abs() < 1e-3);
        // Strictly: a set with f equal to tan(lambda) does not self-lock.
        let mut edge = c.clone();
        edge.sets[1].friction_coefficient = 0.08;
        assert!(!rate_worm_sets(&edge, 42.87, 2.0, 10.5)[1].adequate);
    }
}
