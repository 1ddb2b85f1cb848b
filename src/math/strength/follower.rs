//! Roller (cam) followers: the selection of the smallest adequate follower from the catalog
//! (`io::catalog::rollers`), its rating life, and the follower's part of the strength checks.
//!
//! **Selection.** The follower must carry F_design x SF, where F_design is the larger of the load path's
//! peak normal force and the load case's simulated follower force. An entry's capacity is
//! min(C0, max static load, track capacity x k(H_cam) / k(H_ref)), with k the entry's hardness-factor table
//! (track capacity rises with track hardness; RBC and IKO publish such tables for a reference of HRC 40).
//! The smallest adequate roller diameter (then width) is selected.
//!
//! **Rating life** (ISO 281 for roller bearings, exponent 10/3, as THK and IKO use for cam followers):
//! L10 = (C / P)^(10/3) 10^6 revolutions, with the cycle's equivalent load
//! P = (sum w_k v_k |F_k|^(10/3) / sum w_k v_k)^(3/10) (w_k time weights, v_k the roller's rolling speed,
//! taken as the pitch-curve speed) and the roller revolutions per stride sum(w_k v_k) T / (pi D).

use serde::Serialize;

use super::check::{Check, CheckList, Location};
use super::error::{positive, positive_opt, StrengthError};
use super::input::StrengthInput;
use super::load_path::PhaseLoads;
use super::material::{interpolate_clamped_above, Material};
use crate::io::catalog::rollers::{FollowerCatalog, FollowerEntry, OuterRing, TrackFactorTable};

/// Load-life exponent of roller bearings (ISO 281).
pub const ROLLER_LIFE_EXPONENT: f64 = 10.0 / 3.0;

/// Default safety factor on the design force for the follower selection (`hip-cam.follower-safety-factor`):
/// THK's static safety factor for impact loads is 2 to 3, and walking loads start with a heel strike.
pub const DEFAULT_SAFETY_FACTOR: f64 = 2.0;

/// The design's roller follower.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FollowerSpec {
    /// Catalog designation of the follower in use; `None`: the first catalog entry of the diameter.
    pub designation: Option<String>,
    /// Roller diameter the cam was synthesised with, in m.
    pub roller_diameter_m: f64,
    /// Roller width (contact length), in m. Default: the width of the catalog entry of this diameter,
    /// else of the entry nearest in diameter (the report says which).
    pub roller_width_m: Option<f64>,
    /// Roller material. Default: bearing steel, E = 208 GPa, nu = 0.3, 58 HRC.
    pub roller_material: Material,
    /// Safety factor on the design force for the selection. Default 2.0 (THK's static safety factor for
    /// impact loads is 2 to 3; walking loads start with a heel strike).
    pub safety_factor: f64,
    /// Required L10 life, in hours of walking. Default: none (life reported, not checked).
    pub required_life_h: Option<f64>,
}

impl Default for FollowerSpec {
    /// The study's 0.6 in roller, its width from the catalog, bearing steel, SF 2.0, no life required.
    fn default() -> Self {
        Self {
            designation: None,
            roller_diameter_m: 0.6 * crate::core::units::INCH_M,
            roller_width_m: None,
            roller_material: Material::bearing_steel(),
            safety_factor: DEFAULT_SAFETY_FACTOR,
            required_life_h: None,
        }
    }
}

impl FollowerSpec {
    /// Checks the fields.
    pub fn validate(&self) -> Result<(), StrengthError> {
        positive("follower.roller_diameter_m", self.roller_diameter_m)?;
        positive_opt("follower.roller_width_m", self.roller_width_m)?;
        self.roller_material.validate("follower.roller_material")?;
        positive("follower.safety_factor", self.safety_factor)?;
        positive_opt("follower.required_life_h", self.required_life_h)
    }
}

/// What limits a candidate's capacity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum CapacityLimit {
    /// The basic static rating C0.
    StaticRating,
    /// The stud's maximum static load.
    StudStrength,
    /// The track capacity scaled to the cam's hardness.
    TrackCapacity,
}

impl CapacityLimit {
    /// Words for reports.
    pub fn label(self) -> &'static str {
        match self {
            Self::StaticRating => "the basic static rating C0",
            Self::StudStrength => "the stud's maximum static load",
            Self::TrackCapacity => "the track capacity",
        }
    }
}

/// One catalog entry rated for this cam.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CandidateRating {
    /// Designation.
    pub designation: String,
    /// Roller diameter, in m.
    pub roller_diameter_m: f64,
    /// Outer-ring shape.
    pub outer_ring: OuterRing,
    /// Track capacity scaled to the cam's hardness, in N (`None`: the cam's hardness is unknown).
    pub track_capacity_scaled_n: Option<f64>,
    /// The capacity, min of C0, stud strength and scaled track capacity, in N.
    pub capacity_n: f64,
    /// What sets the capacity.
    pub limited_by: CapacityLimit,
    /// capacity >= required capacity.
    pub adequate: bool,
    /// The entry has assumed figures.
    pub assumed: bool,
}

/// The result of the follower selection.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FollowerSelection {
    /// The force the follower is sized for, in N.
    pub design_force_n: f64,
    /// The safety factor applied.
    pub safety_factor: f64,
    /// design force x safety factor, in N.
    pub required_capacity_n: f64,
    /// The cam's hardness used for the track-capacity scaling, HRC.
    pub cam_hardness_hrc: Option<f64>,
    /// Every entry, rated.
    pub candidates: Vec<CandidateRating>,
    /// Index into `candidates` of the smallest adequate entry, if any.
    pub selected: Option<usize>,
}

impl FollowerSelection {
    /// The selected candidate.
    pub fn selected(&self) -> Option<&CandidateRating> {
        self.selected.map(|i| &self.candidates[i])
    }
}

/// The track-capacity factor k at `hrc` by linear interpolation in the catalog's table; the last value
/// above the table (conservative, k increases with hardness); `None` below it.
pub fn track_factor_at(table: &TrackFactorTable, hrc: f64) -> Option<f64> {
    let rows: Vec<(f64, f64)> = table
        .hardness_hrc
        .iter()
        .copied()
        .zip(table.factor.iter().copied())
        .collect();
    interpolate_clamped_above(&rows, hrc)
}

/// Rates one entry on a cam of hardness `cam_hrc` (see the module doc).
pub fn rate_entry(
    catalog: &FollowerCatalog,
    e: &FollowerEntry,
    cam_hrc: Option<f64>,
    required_n: f64,
) -> CandidateRating {
    let table = &catalog.track_factor_tables[&e.track_factor_table];
    let track = cam_hrc.map(|h| {
        let reference = track_factor_at(table, e.track_hardness_hrc).unwrap_or(1.0);
        // Below the table the factor is unknown: rate the track as carrying nothing (not adequate).
        track_factor_at(table, h).map_or(0.0, |k| e.track_capacity_n * k / reference)
    });
    let mut capacity = e.static_rating_n;
    let mut limited_by = CapacityLimit::StaticRating;
    if let Some(stud) = e.max_static_load_n {
        if stud < capacity {
            capacity = stud;
            limited_by = CapacityLimit::StudStrength;
        }
    }
    if let Some(t) = track {
        if t < capacity {
            capacity = t;
            limited_by = CapacityLimit::TrackCapacity;
        }
    }
    CandidateRating {
        designation: e.designation.clone(),
        roller_diameter_m: e.roller_diameter_m,
        outer_ring: e.outer_ring,
        track_capacity_scaled_n: track,
        capacity_n: capacity,
        limited_by,
        adequate: capacity >= required_n,
        assumed: e.assumed,
    }
}

/// Rates every entry and selects the smallest adequate one (roller diameter, then width, then file order).
pub fn select_follower(
    catalog: &FollowerCatalog,
    design_force_n: f64,
    safety_factor: f64,
    cam: &Material,
) -> FollowerSelection {
    let required = design_force_n * safety_factor;
    let candidates: Vec<CandidateRating> = catalog
        .followers
        .iter()
        .map(|e| rate_entry(catalog, e, cam.hardness_hrc, required))
        .collect();
    let mut selected: Option<usize> = None;
    for (i, c) in candidates.iter().enumerate() {
        if !c.adequate {
            continue;
        }
        let better = match selected {
            None => true,
            Some(j) => {
                let (a, b) = (&catalog.followers[i], &catalog.followers[j]);
                (a.roller_diameter_m, a.roller_width_m) < (b.roller_diameter_m, b.roller_width_m)
            }
        };
        if better {
            selected = Some(i);
        }
    }
    FollowerSelection {
        design_force_n,
        safety_factor,
        required_capacity_n: required,
        cam_hardness_hrc: cam.hardness_hrc,
        candidates,
        selected,
    }
}

/// The rating life of a follower over the gait cycle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RatingLife {
    /// Cycle equivalent load P, in N.
    pub equivalent_load_n: f64,
    /// Roller revolutions per stride.
    pub revolutions_per_stride: f64,
    /// L10 life, in roller revolutions.
    pub l10_revolutions: f64,
    /// L10 life, in strides.
    pub l10_strides: f64,
    /// L10 life, in hours of walking.
    pub l10_hours: f64,
}

/// Rating life (module doc) from the loads `forces_n`, rolling speeds `speeds_m_s` and time weights
/// `weights` (summing to 1 over a stride) at the phases; `None` when the roller does not roll or carries
/// nothing.
pub fn rating_life(
    dynamic_rating_n: f64,
    roller_diameter_m: f64,
    stride_period_s: f64,
    forces_n: &[f64],
    speeds_m_s: &[f64],
    weights: &[f64],
) -> Option<RatingLife> {
    let mut rolled = 0.0;
    let mut damage = 0.0;
    for ((f, v), w) in forces_n.iter().zip(speeds_m_s).zip(weights) {
        rolled += w * v.abs();
        damage += w * v.abs() * f.abs().powf(ROLLER_LIFE_EXPONENT);
    }
    if !(rolled > 0.0 && damage > 0.0) {
        return None;
    }
    let p = (damage / rolled).powf(1.0 / ROLLER_LIFE_EXPONENT);
    let revs_per_stride = rolled * stride_period_s / (std::f64::consts::PI * roller_diameter_m);
    let l10 = (dynamic_rating_n / p).powf(ROLLER_LIFE_EXPONENT) * 1e6;
    let strides = l10 / revs_per_stride;
    Some(RatingLife {
        equivalent_load_n: p,
        revolutions_per_stride: revs_per_stride,
        l10_revolutions: l10,
        l10_strides: strides,
        l10_hours: strides * stride_period_s / 3600.0,
    })
}

/// The roller follower.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FollowerReport {
    /// The design's roller diameter, in m.
    pub roller_diameter_m: f64,
    /// The catalog entry of the design's roller diameter, if there is one.
    pub in_use: Option<String>,
    /// The selection from the catalog.
    pub selection: FollowerSelection,
    /// Rating life of the roller in use over the cycle, if it is in the catalog.
    pub rating_life: Option<RatingLife>,
}

/// The assumed figures of a catalog entry, for a check's `assumed` (empty when all are published).
fn assumed_entry(e: &FollowerEntry) -> Vec<String> {
    if e.assumed {
        vec![format!("catalog entry {}: {}", e.designation, e.note)]
    } else {
        Vec::new()
    }
}

/// The one force the follower is selected for and the cam shaft is bent by (module doc, "Selection";
/// `shaft`): the larger of the load path's peak normal force and the load case's simulated follower
/// force, with words saying which.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignForce {
    /// The force, in N.
    pub force_n: f64,
    /// The load case's simulated follower force, in N, when the loads give one (the shaft's bending
    /// force at every phase is at least this).
    pub simulated_n: Option<f64>,
    /// Where the force comes from, in words.
    pub basis: String,
}

impl DesignForce {
    /// max(load path peak, simulated) and its basis.
    pub fn new(load_path_peak_n: f64, simulated_n: Option<f64>) -> Self {
        let basis = match simulated_n {
            Some(f) if f > load_path_peak_n => format!(
                "the load case's simulated {f:.0} N (load path peak {load_path_peak_n:.0} N)"
            ),
            _ => format!("the load path's peak normal force {load_path_peak_n:.0} N"),
        };
        DesignForce {
            force_n: simulated_n.map_or(load_path_peak_n, |f| f.max(load_path_peak_n)),
            simulated_n,
            basis,
        }
    }
}

/// The follower report and checks for the design force `force`; returns it with the contact width and
/// where the width comes from.
pub fn check_follower(
    input: &StrengthInput,
    phases: &[PhaseLoads],
    weights: &[f64],
    force: &DesignForce,
) -> (FollowerReport, CheckList, f64, String) {
    let mut list = CheckList::default();
    let spec = &input.follower;
    let catalog = &input.catalog;
    let (design_force, force_basis) = (force.force_n, &force.basis);
    let selection = select_follower(
        catalog,
        design_force,
        spec.safety_factor,
        &input.cam_material,
    );
    let method =
        "capacity = min(C0, stud max static load, track capacity x k(H_cam) / k(H_ref)) >= F x SF \
                  (catalog track-capacity hardness factors)";
    let hardness_note = match input.cam_material.hardness_hrc {
        Some(h) => format!("track capacities scaled to the cam's HRC {h}"),
        None => "the cam's hardness is unknown: track capacity not applied".to_string(),
    };
    match selection.selected() {
        Some(sel) => {
            let e = &catalog.followers[selection.selected.unwrap_or(0)];
            list.push(
                Check::at_most(
                    "follower.selection",
                    selection.required_capacity_n,
                    sel.capacity_n,
                    "N",
                )
                .describe(format!(
                    "smallest catalog follower carrying {force_basis} x SF {}: {} (D = {:.2} mm)",
                    spec.safety_factor,
                    sel.designation,
                    sel.roller_diameter_m * 1e3
                ))
                .method(method)
                .at(Location::WholeCycle)
                .note(format!(
                    "limited by {}; {hardness_note}",
                    sel.limited_by.label()
                ))
                .note(if e.assumed {
                    format!("catalog entry has assumed figures: {}", e.note)
                } else {
                    format!("source: {}", e.source)
                })
                .assumed_figures(assumed_entry(e)),
            );
            list.push(
                Check::at_least("follower.diameter", spec.roller_diameter_m, sel.roller_diameter_m, "m")
                    .describe(format!(
                        "design roller diameter {:.2} mm against the smallest adequate catalog roller {:.2} mm",
                        spec.roller_diameter_m * 1e3,
                        sel.roller_diameter_m * 1e3
                    ))
                    .method(method)
                    .at(Location::WholeCycle),
            );
        }
        None => {
            let best = selection
                .candidates
                .iter()
                .map(|c| c.capacity_n)
                .fold(0.0, f64::max);
            list.push(
                Check::at_most(
                    "follower.selection",
                    selection.required_capacity_n,
                    best,
                    "N",
                )
                .describe(format!(
                    "no catalog follower carries {force_basis} x SF {}",
                    spec.safety_factor
                ))
                .method(method)
                .at(Location::WholeCycle)
                .note(hardness_note.clone()),
            );
            list.skip("follower.diameter", "no catalog follower is adequate");
        }
    }
    let in_use = catalog.entry_in_use(spec.designation.as_deref(), spec.roller_diameter_m);
    let mut rating_life = None;
    match in_use {
        Some(e) => {
            let r = rate_entry(
                catalog,
                e,
                input.cam_material.hardness_hrc,
                selection.required_capacity_n,
            );
            list.push(
                Check::at_most(
                    "follower.capacity",
                    selection.required_capacity_n,
                    r.capacity_n,
                    "N",
                )
                .describe(format!(
                    "the design's roller {} against {force_basis} x SF {}",
                    e.designation, spec.safety_factor
                ))
                .method(method)
                .at(Location::WholeCycle)
                .note(format!("limited by {}", r.limited_by.label()))
                .assumed_figures(assumed_entry(e)),
            );
            let forces: Vec<f64> = phases.iter().map(|p| p.normal_force_n).collect();
            let speeds: Vec<f64> = phases.iter().map(|p| p.pitch_speed_m_s).collect();
            rating_life = self::rating_life(
                e.dynamic_rating_n,
                e.roller_diameter_m,
                input.stride_period_s,
                &forces,
                &speeds,
                weights,
            );
            match (spec.required_life_h, rating_life) {
                (Some(req), Some(life)) => list.push(
                    Check::at_least("follower.rating_life", life.l10_hours, req, "h")
                        .describe(format!("L10 life of {} over the gait cycle (P = {:.0} N)", e.designation, life.equivalent_load_n))
                        .method("L10 = (C / P)^(10/3) 1e6 rev (ISO 281), P cube-mean over the cycle weighted by rolling")
                        .at(Location::WholeCycle),
                ),
                (None, _) => list.skip("follower.rating_life", "no required life given (life is reported)"),
                (Some(_), None) => list.skip("follower.rating_life", "the roller does not roll or carries no load"),
            }
        }
        None => {
            let reason = format!(
                "the design's roller ({:.2} mm) is not in the catalog: its ratings are unknown",
                spec.roller_diameter_m * 1e3
            );
            list.skip("follower.capacity", reason.clone());
            list.skip("follower.rating_life", reason);
        }
    }
    let (width, source) = match (spec.roller_width_m, in_use) {
        (Some(w), _) => (w, "design".to_string()),
        (None, Some(e)) => (e.roller_width_m, format!("catalog entry {}", e.designation)),
        (None, None) => {
            let e = catalog.nearest_diameter(spec.roller_diameter_m);
            (
                e.roller_width_m,
                format!(
                    "assumed: width of {}, the catalog entry nearest in diameter",
                    e.designation
                ),
            )
        }
    };
    (
        FollowerReport {
            roller_diameter_m: spec.roller_diameter_m,
            in_use: in_use.map(|e| e.designation.clone()),
            selection,
            rating_life,
        },
        list,
        width,
        source,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cam(hrc: Option<f64>) -> Material {
        Material {
            name: "cam".into(),
            youngs_modulus_pa: 205e9,
            poisson: 0.29,
            hardness_hrc: hrc,
            yield_strength_pa: None,
            ultimate_strength_pa: None,
            endurance_limit_pa: None,
            allowable_contact_stress_pa: None,
        }
    }

    /// RBC's table (26, 40, 58 HRC -> 0.45, 1, 2.78): at 49 HRC, 1 + (9 / 18) 1.78 = 1.89; above the table
    /// its last value; below it none.
    #[test]
    fn track_factor_interpolates_and_clamps_above() {
        let c = FollowerCatalog::from_toml_str(crate::io::catalog::rollers::SMALL).unwrap();
        let t = &c.track_factor_tables["rbc"];
        assert!((track_factor_at(t, 49.0).unwrap() - 1.89).abs() < 1e-12);
        assert_eq!(track_factor_at(t, 62.0), Some(2.78));
        assert_eq!(track_factor_at(t, 20.0), None);
    }

    /// 3000 N x SF 2 = 6000 N. On a 58 HRC cam: A: min(C0 8000, 5000 x 2.78) = 8000 (static rating);
    /// B: min(3650, 1950, 1040 x 2.78 = 2891.2) = 1950 (stud). Only A is adequate, although B is smaller.
    /// On a 30 HRC cam (k = 0.45 + (0.55)(4/14) = 0.60714): A's track carries 3035.7 N < 6000: none adequate.
    #[test]
    fn selection_scales_track_capacity_with_hardness() {
        let c = FollowerCatalog::from_toml_str(crate::io::catalog::rollers::SMALL).unwrap();
        let s = select_follower(&c, 3000.0, 2.0, &cam(Some(58.0)));
        assert_eq!(s.required_capacity_n, 6000.0);
        assert_eq!(s.candidates[0].capacity_n, 8000.0);
        assert_eq!(s.candidates[0].limited_by, CapacityLimit::StaticRating);
        assert!((s.candidates[1].track_capacity_scaled_n.unwrap() - 2891.2).abs() < 1e-9);
        assert_eq!(s.candidates[1].limited_by, CapacityLimit::StudStrength);
        assert_eq!(s.selected().unwrap().designation, "A");
        let soft = select_follower(&c, 3000.0, 2.0, &cam(Some(30.0)));
        assert!((soft.candidates[0].capacity_n - 5000.0 * (0.45 + 0.55 * 4.0 / 14.0)).abs() < 1e-9);
        assert_eq!(soft.selected, None);
        // A small load picks the smaller roller.
        let light = select_follower(&c, 500.0, 2.0, &cam(Some(58.0)));
        assert_eq!(light.selected().unwrap().designation, "B");
    }

    /// Constant load F = C / 2 rolling steadily: P = F, L10 = 2^(10/3) 10^6 = 10.079e6 revolutions.
    /// Roller D = 20 mm rolling at 0.1 m/s for a 1 s stride: 0.1 / (pi 0.02) = 1.5915 rev per stride.
    #[test]
    fn rating_life_constant_load() {
        let n = 10;
        let w = vec![0.1; n];
        let l = rating_life(10_000.0, 0.02, 1.0, &vec![5000.0; n], &vec![0.1; n], &w).unwrap();
        assert!((l.equivalent_load_n - 5000.0).abs() < 1e-9);
        assert!((l.l10_revolutions - 2f64.powf(10.0 / 3.0) * 1e6).abs() < 1e-3);
        assert!((l.revolutions_per_stride - 0.1 / (std::f64::consts::PI * 0.02)).abs() < 1e-12);
        assert!((l.l10_hours - l.l10_strides / 3600.0).abs() < 1e-9);
        assert_eq!(rating_life(1.0, 0.02, 1.0, &[0.0], &[0.0], &[1.0]), None);
    }
}
