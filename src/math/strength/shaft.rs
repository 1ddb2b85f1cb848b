//! The cam shaft: least diameter for combined bending and torsion, and the least distance between the cam
//! centre and the roller centre (the lower bound on r2 for the optimizer).
//!
//! The follower's normal force N bends the shaft (the guide's side force goes into the guide, not the
//! shaft); the drive torque T twists it (the shaft's: this cam's plus any other cam's on the same shaft, at
//! every phase, `shared_shaft`). The bending force is the follower's design force
//! (`follower::DesignForce`), the one force the follower and contact checks read: at every phase
//! F_k = max(|N_k|, F_sim), with F_sim the load case's simulated follower force when the loads give one
//! (an envelope of the simulated force, as `contact.simulated_force` takes it), so its peak is the
//! follower's design force max(max |N|, F_sim). Bending moment at the cam M = N x lever, with the lever set by the
//! supports: a cam between two bearings a span L apart, at a from one of them, lever a (L - a) / L; a cam
//! overhung by c beyond the nearer bearing, lever c. The shaft turns under a load fixed in the frame, so
//! its bending is fully reversed.
//!
//! - Static yield, distortion energy (von Mises) on a solid round shaft (Shigley, MED 10th ed., sec. 7-4):
//!   sigma' = (16 / (pi d^3)) sqrt(4 M^2 + 3 T^2) <= S_y / n, so
//!   d_static = (16 n sqrt(4 M^2 + 3 T^2) / (pi S_y))^(1/3), at the worst phase of the cycle.
//! - Fatigue, DE-Goodman (Shigley eq. 7-8):
//!   d = ((16 n / pi) (sqrt(4 (K_f M_a)^2 + 3 (K_fs T_a)^2) / S_e + sqrt(4 (K_f M_m)^2 + 3 (K_fs T_m)^2) / S_ut))^(1/3)
//!   with M_a = max |M| (rotating shaft), M_m = 0, T_m and T_a the mean and half range of T over the
//!   cycle (for a load envelope, T_m = 0 and T_a = max |T|, conservative). S_e is the part's corrected
//!   endurance limit (Marin factors applied by the user). Default K_f = 2.14, K_fs = 3.0: an end-milled
//!   keyseat, Shigley Table 7-1 (first-iteration estimates of K_t and K_ts, used as K_f and K_fs:
//!   conservative, notch sensitivity taken as 1).
//! - The diameter: the design's when it names one (`shaft.diameter` checks it against the least);
//!   otherwise the smallest preferred size (`shaft_sizes`) at least the least diameter, reported as
//!   selected; the next smaller preferred size fails the same check.
//! - The least distance from the cam centre to the roller centre:
//!   r2_min = d / 2 + hub wall + roller radius + clearance, with d the diameter given or selected.

use serde::Serialize;

use super::check::{Check, CheckList, Location};
use super::error::{non_negative, positive, positive_opt, StrengthError};
use super::follower::DesignForce;
use super::load_path::PhaseLoads;
use super::material::Material;
use super::shaft_sizes::{smallest_preferred_m, PREFERRED_SHAFT_DIAMETERS_SOURCE};
use super::StrengthInput;

/// Bending fatigue stress-concentration factor of an end-milled keyseat, Shigley Table 7-1.
pub const KEYSEAT_KF: f64 = 2.14;
/// Torsional fatigue stress-concentration factor of an end-milled keyseat, Shigley Table 7-1.
pub const KEYSEAT_KFS: f64 = 3.0;

/// Where the cam sits relative to the shaft's bearings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum ShaftSupports {
    /// Between two bearings `span_m` apart, the cam `cam_position_m` from one of them.
    Between {
        /// Bearing span L, in m.
        span_m: f64,
        /// Distance a of the cam from one bearing, in m (0 < a < L).
        cam_position_m: f64,
    },
    /// Overhung: the cam `overhang_m` beyond the nearer bearing.
    Overhung {
        /// Overhang c, in m.
        overhang_m: f64,
    },
}

/// Default safety factor of the shaft on yield and fatigue (`hip-cam.shaft.safety-factor`).
pub const DEFAULT_SAFETY_FACTOR: f64 = 2.0;
/// Default wall of the cam hub around the shaft, in m (`hip-cam.shaft.hub-wall`).
pub const DEFAULT_HUB_WALL_M: f64 = 0.003;
/// Default clearance between the hub and the roller, in m (`hip-cam.shaft.clearance`).
pub const DEFAULT_CLEARANCE_M: f64 = 0.001;

/// Default bearing span, in m (`hip-cam.shaft.supports.span`); the cam sits midway by default.
pub const DEFAULT_SPAN_M: f64 = 0.05;

impl Default for ShaftSupports {
    /// Between two bearings 50 mm apart, the cam midway.
    fn default() -> Self {
        Self::Between {
            span_m: DEFAULT_SPAN_M,
            cam_position_m: 0.5 * DEFAULT_SPAN_M,
        }
    }
}

/// The cam shaft.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShaftSpec {
    /// Shaft material: needs `yield_strength_pa`; `ultimate_strength_pa` and `endurance_limit_pa` for the
    /// fatigue check.
    pub material: Material,
    /// Bearing layout.
    pub supports: ShaftSupports,
    /// Safety factor n on yield and fatigue. Default 2.0.
    pub safety_factor: f64,
    /// Bending fatigue stress-concentration factor K_f. Default 2.14 (end-milled keyseat).
    pub bending_stress_concentration: f64,
    /// Torsional fatigue stress-concentration factor K_fs. Default 3.0 (end-milled keyseat).
    pub torsion_stress_concentration: f64,
    /// Radial wall of the cam hub between the shaft bore and the roller's groove, in m. Default 3 mm.
    pub hub_wall_m: f64,
    /// Running clearance between the roller and the hub, in m. Default 1 mm.
    pub clearance_m: f64,
    /// The shaft diameter chosen, in m. Default: none (the smallest preferred size that passes is
    /// selected, `shaft_sizes`).
    pub diameter_m: Option<f64>,
}

impl Default for ShaftSpec {
    /// The shaft of a design that writes no `[hip-cam.shaft]`: AISI 1045 cold drawn, between bearings
    /// 50 mm apart, n = 2, end-milled keyseat K_f 2.14 and K_fs 3.0, 3 mm hub wall, 1 mm clearance, the
    /// diameter selected.
    fn default() -> Self {
        Self {
            material: Material::default_shaft(),
            supports: ShaftSupports::default(),
            safety_factor: DEFAULT_SAFETY_FACTOR,
            bending_stress_concentration: KEYSEAT_KF,
            torsion_stress_concentration: KEYSEAT_KFS,
            hub_wall_m: DEFAULT_HUB_WALL_M,
            clearance_m: DEFAULT_CLEARANCE_M,
            diameter_m: None,
        }
    }
}

impl ShaftSpec {
    /// Checks the fields.
    pub fn validate(&self) -> Result<(), StrengthError> {
        self.material.validate("shaft.material")?;
        if self.material.yield_strength_pa.is_none() {
            return Err(StrengthError::input(
                "shaft.material.yield_strength_pa",
                "is required for the shaft check",
            ));
        }
        match self.supports {
            ShaftSupports::Between {
                span_m,
                cam_position_m,
            } => {
                positive("shaft.supports.span_m", span_m)?;
                if !(cam_position_m > 0.0 && cam_position_m < span_m) {
                    return Err(StrengthError::input(
                        "shaft.supports.cam_position_m",
                        format!("must lie strictly between the bearings (0, {span_m}), got {cam_position_m}"),
                    ));
                }
            }
            ShaftSupports::Overhung { overhang_m } => {
                positive("shaft.supports.overhang_m", overhang_m)?
            }
        }
        positive("shaft.safety_factor", self.safety_factor)?;
        positive(
            "shaft.bending_stress_concentration",
            self.bending_stress_concentration,
        )?;
        positive(
            "shaft.torsion_stress_concentration",
            self.torsion_stress_concentration,
        )?;
        non_negative("shaft.hub_wall_m", self.hub_wall_m)?;
        non_negative("shaft.clearance_m", self.clearance_m)?;
        positive_opt("shaft.diameter_m", self.diameter_m)
    }

    /// The lever from the follower force to the bending moment at the cam, in m.
    pub fn bending_lever_m(&self) -> f64 {
        match self.supports {
            ShaftSupports::Between {
                span_m,
                cam_position_m,
            } => cam_position_m * (span_m - cam_position_m) / span_m,
            ShaftSupports::Overhung { overhang_m } => overhang_m,
        }
    }
}

/// d_static = (16 n sqrt(4 M^2 + 3 T^2) / (pi S_y))^(1/3), in m.
pub fn static_diameter_m(
    bending_n_m: f64,
    torque_n_m: f64,
    yield_pa: f64,
    safety_factor: f64,
) -> f64 {
    let eq = (4.0 * bending_n_m * bending_n_m + 3.0 * torque_n_m * torque_n_m).sqrt();
    (16.0 * safety_factor * eq / (std::f64::consts::PI * yield_pa)).cbrt()
}

/// The loads of the DE-Goodman shaft equation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FatigueLoads {
    /// Alternating bending moment M_a, in N*m.
    pub bending_alternating_n_m: f64,
    /// Mean bending moment M_m, in N*m.
    pub bending_mean_n_m: f64,
    /// Alternating torque T_a, in N*m.
    pub torque_alternating_n_m: f64,
    /// Mean torque T_m, in N*m.
    pub torque_mean_n_m: f64,
}

/// DE-Goodman least diameter (Shigley eq. 7-8), in m.
pub fn de_goodman_diameter_m(
    loads: &FatigueLoads,
    kf: f64,
    kfs: f64,
    endurance_pa: f64,
    ultimate_pa: f64,
    safety_factor: f64,
) -> f64 {
    let alt = (4.0 * (kf * loads.bending_alternating_n_m).powi(2)
        + 3.0 * (kfs * loads.torque_alternating_n_m).powi(2))
    .sqrt();
    let mean = (4.0 * (kf * loads.bending_mean_n_m).powi(2)
        + 3.0 * (kfs * loads.torque_mean_n_m).powi(2))
    .sqrt();
    (16.0 * safety_factor / std::f64::consts::PI * (alt / endurance_pa + mean / ultimate_pa)).cbrt()
}

/// Where the shaft diameter the checks use comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum DiameterSource {
    /// The design names it (`hip-cam.shaft.diameter`).
    Given,
    /// The design names none: the smallest preferred size at least the least diameter.
    Selected,
    /// The design names none and no preferred size is large enough: the least diameter.
    Least,
}

/// The shaft results.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShaftReport {
    /// Largest bending force over the cycle (the follower's design force), in N.
    pub bending_force_peak_n: f64,
    /// Where the bending force comes from, in words.
    pub bending_force_basis: String,
    /// Lever from follower force to bending moment, in m.
    pub bending_lever_m: f64,
    /// Largest bending moment over the cycle, in N*m.
    pub bending_peak_n_m: f64,
    /// Largest |torque| over the cycle, in N*m.
    pub torque_peak_n_m: f64,
    /// Least diameter for static yield, in m.
    pub static_diameter_m: f64,
    /// Stride fraction of the phase that sets the static diameter.
    pub static_stride_fraction: f64,
    /// The fatigue loads used.
    pub fatigue_loads: FatigueLoads,
    /// Least diameter for fatigue (DE-Goodman), in m; `None` without S_e and S_ut.
    pub fatigue_diameter_m: Option<f64>,
    /// The least diameter, max of the static and fatigue ones, in m.
    pub least_diameter_m: f64,
    /// The diameter the checks and the r2 bound use: the given one, else the selected preferred size,
    /// else (no preferred size large enough) the least, in m.
    pub diameter_used_m: f64,
    /// Where `diameter_used_m` comes from.
    pub diameter_source: DiameterSource,
    /// The roller radius used for the r2 bound, in m.
    pub roller_radius_m: f64,
    /// The least distance cam centre to roller centre, d/2 + hub wall + roller radius + clearance, in m.
    pub r2_lower_bound_m: f64,
}

/// Sizes the shaft for the per-phase bending forces and torques (see the module doc).
pub fn analyse_shaft(
    spec: &ShaftSpec,
    normal_forces_n: &[f64],
    torques_n_m: &[f64],
    stride_fractions: &[f64],
    envelope: bool,
    roller_radius_m: f64,
) -> ShaftReport {
    let lever = spec.bending_lever_m();
    let yield_pa = spec.material.yield_strength_pa.unwrap_or(f64::NAN);
    let n = spec.safety_factor;
    let mut d_static = 0.0;
    let mut at = stride_fractions.first().copied().unwrap_or(0.0);
    let mut bending_peak: f64 = 0.0;
    let mut t_max = f64::NEG_INFINITY;
    let mut t_min = f64::INFINITY;
    let mut t_abs: f64 = 0.0;
    for ((f, t), s) in normal_forces_n
        .iter()
        .zip(torques_n_m)
        .zip(stride_fractions)
    {
        let m = f.abs() * lever;
        bending_peak = bending_peak.max(m);
        t_max = t_max.max(*t);
        t_min = t_min.min(*t);
        t_abs = t_abs.max(t.abs());
        let d = static_diameter_m(m, *t, yield_pa, n);
        if d > d_static {
            d_static = d;
            at = *s;
        }
    }
    let fatigue_loads = if envelope {
        FatigueLoads {
            bending_alternating_n_m: bending_peak,
            bending_mean_n_m: 0.0,
            torque_alternating_n_m: t_abs,
            torque_mean_n_m: 0.0,
        }
    } else {
        FatigueLoads {
            bending_alternating_n_m: bending_peak,
            bending_mean_n_m: 0.0,
            torque_alternating_n_m: 0.5 * (t_max - t_min),
            torque_mean_n_m: 0.5 * (t_max + t_min),
        }
    };
    let fatigue = match (
        spec.material.endurance_limit_pa,
        spec.material.ultimate_strength_pa,
    ) {
        (Some(se), Some(sut)) => Some(de_goodman_diameter_m(
            &fatigue_loads,
            spec.bending_stress_concentration,
            spec.torsion_stress_concentration,
            se,
            sut,
            n,
        )),
        _ => None,
    };
    let least = fatigue.map_or(d_static, |f| f.max(d_static));
    let (used, diameter_source) = match spec.diameter_m {
        Some(d) => (d, DiameterSource::Given),
        None => smallest_preferred_m(least).map_or((least, DiameterSource::Least), |d| {
            (d, DiameterSource::Selected)
        }),
    };
    ShaftReport {
        bending_force_peak_n: normal_forces_n.iter().fold(0.0, |a, f| a.max(f.abs())),
        bending_force_basis: String::new(),
        bending_lever_m: lever,
        bending_peak_n_m: bending_peak,
        torque_peak_n_m: t_abs,
        static_diameter_m: d_static,
        static_stride_fraction: at,
        fatigue_loads,
        fatigue_diameter_m: fatigue,
        least_diameter_m: least,
        diameter_used_m: used,
        diameter_source,
        roller_radius_m,
        r2_lower_bound_m: 0.5 * used + spec.hub_wall_m + roller_radius_m + spec.clearance_m,
    }
}

/// The cam shaft's sizes for the cycle's loads, bent by the follower's design force `force` (module
/// doc), and its checks (the diameter given or selected, fatigue, least r2).
pub fn check_shaft(
    input: &StrengthInput,
    phases: &[PhaseLoads],
    shaft_phases: &[PhaseLoads],
    envelope: bool,
    force: &DesignForce,
) -> (ShaftReport, CheckList) {
    let mut list = CheckList::default();
    let simulated = force.simulated_n.unwrap_or(0.0);
    let forces: Vec<f64> = phases
        .iter()
        .map(|p| p.normal_force_n.abs().max(simulated))
        .collect();
    // Twisted by the shaft's torque: this cam's and the other cams' on it (`shared_shaft`).
    let torques: Vec<f64> = shaft_phases
        .iter()
        .map(|p| {
            if envelope {
                p.cam_torque_n_m.abs()
            } else {
                p.cam_torque_n_m
            }
        })
        .collect();
    let fractions: Vec<f64> = phases.iter().map(|p| p.stride_fraction).collect();
    let spec = &input.shaft;
    let mut r = analyse_shaft(
        spec,
        &forces,
        &torques,
        &fractions,
        envelope,
        0.5 * input.follower.roller_diameter_m,
    );
    r.bending_force_basis = force.basis.clone();
    let time_of = |t: f64| t * input.stride_period_s;
    let method = format!(
        "static: d = (16 n sqrt(4 M^2 + 3 T^2) / (pi S_y))^(1/3) (von Mises, Shigley sec. 7-4) = {:.2} mm; \
         fatigue: DE-Goodman (Shigley eq. 7-8) = {}",
        r.static_diameter_m * 1e3,
        r.fatigue_diameter_m.map_or("not evaluated".to_string(), |d| format!("{:.2} mm", d * 1e3))
    );
    let loads = format!(
        "bending {:.1} N*m ({} x lever {:.1} mm) and torsion {:.1} N*m",
        r.bending_peak_n_m,
        force.basis,
        r.bending_lever_m * 1e3,
        r.torque_peak_n_m
    );
    let (value, description) = match r.diameter_source {
        DiameterSource::Given => (
            r.diameter_used_m,
            format!("chosen cam shaft diameter against the least for {loads}"),
        ),
        DiameterSource::Selected => (
            r.diameter_used_m,
            format!(
                "selected, not given: the smallest preferred shaft diameter ({PREFERRED_SHAFT_DIAMETERS_SOURCE}) \
                 at least the least for {loads}"
            ),
        ),
        DiameterSource::Least => (
            super::shaft_sizes::preferred_diameters_m().fold(0.0, f64::max),
            format!(
                "no preferred shaft diameter ({PREFERRED_SHAFT_DIAMETERS_SOURCE}) reaches the least for {loads}: \
                 the largest one against it"
            ),
        ),
    };
    list.push(
        Check::at_least("shaft.diameter", value, r.least_diameter_m, "m")
            .describe(description)
            .method(method)
            .at(Location::stride(
                r.static_stride_fraction,
                time_of(r.static_stride_fraction),
            )),
    );
    if r.fatigue_diameter_m.is_none() {
        list.skip("shaft.fatigue", "the shaft material needs ultimate_strength_pa and endurance_limit_pa for the fatigue check");
    }
    let closest = phases
        .iter()
        .min_by(|a, b| {
            a.roller_radius_from_cam_centre_m
                .total_cmp(&b.roller_radius_from_cam_centre_m)
        })
        .expect("validated: at least two phases");
    list.push(
        Check::at_least("shaft.r2_min", closest.roller_radius_from_cam_centre_m, r.r2_lower_bound_m, "m")
            .describe(format!(
                "least cam-centre to roller-centre distance against shaft radius + hub wall + roller radius + clearance \
                 = {:.2} + {:.2} + {:.2} + {:.2} mm",
                0.5 * r.diameter_used_m * 1e3,
                spec.hub_wall_m * 1e3,
                r.roller_radius_m * 1e3,
                spec.clearance_m * 1e3
            ))
            .method("r2_min = d/2 + hub wall + R_roller + clearance (the optimizer's lower bound on r2)")
            .at(Location::stride(closest.stride_fraction, closest.time_s)),
    );
    (r, list)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hand calculation: M = 50 N*m, T = 20 N*m, S_y = 530 MPa, n = 2: sqrt(4 * 2500 + 3 * 400) = 105.830;
    /// d^3 = 16 * 2 * 105.830 / (pi * 530e6) = 2.03392e-6 m^3, d = 12.670 mm.
    #[test]
    fn static_von_mises_hand_calculation() {
        let d = static_diameter_m(50.0, 20.0, 530e6, 2.0);
        assert!((d - 0.012_670).abs() < 1e-6, "{d}");
        // Check back: the von Mises stress at that diameter is S_y / n.
        let pi = std::f64::consts::PI;
        let sigma = 32.0 * 50.0 / (pi * d.powi(3));
        let tau = 16.0 * 20.0 / (pi * d.powi(3));
        assert!(((sigma * sigma + 3.0 * tau * tau).sqrt() / 265e6 - 1.0).abs() < 1e-12);
    }

    /// Hand calculation of the DE-Goodman equation: M_a = 142 N*m, T_m = 124 N*m, K_f = 1.7,
    /// K_fs = 1.5, S_e = 205 MPa, S_ut = 690 MPa, n = 1.5:
    /// alt = sqrt(4 (1.7 * 142)^2) = 482.8; mean = sqrt(3 (1.5 * 124)^2) = 322.16;
    /// d^3 = 16 * 1.5 / pi * (482.8 / 205e6 + 322.16 / 690e6) = 7.6394 * (2.35512e-6 + 4.66899e-7)
    /// = 2.15578e-5 m^3, d = 27.83 mm.
    #[test]
    fn de_goodman_hand_calculation() {
        let loads = FatigueLoads {
            bending_alternating_n_m: 142.0,
            bending_mean_n_m: 0.0,
            torque_alternating_n_m: 0.0,
            torque_mean_n_m: 124.0,
        };
        let d = de_goodman_diameter_m(&loads, 1.7, 1.5, 205e6, 690e6, 1.5);
        assert!((d - 0.027_83).abs() < 2e-5, "{d}");
    }

    #[test]
    fn levers_and_r2_bound() {
        let mat = Material {
            name: "1045 CD".into(),
            youngs_modulus_pa: 207e9,
            poisson: 0.29,
            hardness_hrc: None,
            yield_strength_pa: Some(530e6),
            ultimate_strength_pa: None,
            endurance_limit_pa: None,
            allowable_contact_stress_pa: None,
        };
        let mut spec = ShaftSpec {
            material: mat,
            supports: ShaftSupports::Between {
                span_m: 0.05,
                cam_position_m: 0.02,
            },
            safety_factor: 2.0,
            bending_stress_concentration: KEYSEAT_KF,
            torsion_stress_concentration: KEYSEAT_KFS,
            hub_wall_m: 0.003,
            clearance_m: 0.001,
            diameter_m: Some(0.02),
        };
        spec.validate().unwrap();
        // a (L - a) / L = 0.02 * 0.03 / 0.05 = 0.012 m.
        assert!((spec.bending_lever_m() - 0.012).abs() < 1e-15);
        let r = analyse_shaft(
            &spec,
            &[1000.0, -2000.0],
            &[5.0, -3.0],
            &[0.0, 0.5],
            false,
            0.00762,
        );
        assert!((r.bending_peak_n_m - 24.0).abs() < 1e-12);
        assert_eq!(r.static_stride_fraction, 0.5);
        assert!((r.fatigue_loads.torque_mean_n_m - 1.0).abs() < 1e-12);
        assert!((r.fatigue_loads.torque_alternating_n_m - 4.0).abs() < 1e-12);
        assert_eq!(r.fatigue_diameter_m, None);
        // 0.01 + 0.003 + 0.00762 + 0.001 = 0.02162 m.
        assert!((r.r2_lower_bound_m - 0.02162).abs() < 1e-15);
        spec.supports = ShaftSupports::Overhung { overhang_m: 0.015 };
        assert_eq!(spec.bending_lever_m(), 0.015);
        spec.supports = ShaftSupports::Between {
            span_m: 0.05,
            cam_position_m: 0.06,
        };
        assert!(spec
            .validate()
            .unwrap_err()
            .to_string()
            .contains("cam_position_m"));
    }
}
