//! Worm and wheel sets: geometry, efficiency, self-locking, momentary overload and the AGMA rating.
//!
//! - Geometry (brief sec. 5): axial pitch p = pi D / N_wheel, lead L = N_starts p, lead angle
//!   tan(lambda) = L / (pi d), axial module m = p / pi, ratio i = N_wheel / N_starts.
//! - Efficiency, worm driving (Shigley, MED, force analysis of worm gearing, ch. 13):
//!   eta_f = (cos phi_n - f tan lambda) / (cos phi_n + f cot lambda); wheel driving (back-driving):
//!   eta_b = (cos phi_n - f cot lambda) / (cos phi_n + f tan lambda). eta_b <= 0 means the set holds any
//!   wheel torque (f >= cos phi_n tan lambda); the brief's stricter rule is tan lambda < f, which implies it.
//! - Momentary overload capacity of the wheel (Stokes 1992, as quoted in the brief, sec. 5):
//!   T = 4 S_bw l_r D_f m cos(lambda), l_r = 0.3686 p the root length of a wheel tooth, S_bw the bending
//!   stress factor (10000 psi for a bronze wheel). Consistent in any units; computed in SI.
//! - AGMA 6034-B92 rating of cylindrical wormgearing (the approximations in Shigley sec. 15-8):
//!   W_t,all = C_s D^0.8 F_e C_m C_v (lbf; D the wheel pitch diameter and F_e the effective face width in
//!   inches), see [`agma_rating`] for the factors and the validity conditions.

use serde::Serialize;

use crate::io::catalog::worm_sets::WormSetEntry;

use super::check::{Check, CheckList, Location};
use super::error::{positive, positive_opt, StrengthError};
use super::report::WormGearReport;
use crate::core::units::{INCH_M, M_S_PER_FT_MIN, N_M_PER_LBF_IN, PA_PER_PSI};

/// Root length of a wheel tooth as a fraction of the axial pitch, l_r = 0.3686 p (Stokes 1992).
pub const ROOT_LENGTH_PER_PITCH: f64 = 0.3686;
/// Bending stress factor S_bw of a bronze wheel, 10000 psi (Stokes 1992), in psi.
pub const BRONZE_BENDING_STRESS_FACTOR_PSI: f64 = 10_000.0;

/// What the wheel is made of (the AGMA rating covers bronze wheels on hardened steel worms).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum WheelMaterial {
    /// Sand-cast bronze.
    SandCastBronze,
    /// Chilled-cast (static chill) bronze.
    ChilledCastBronze,
    /// Centrifugally cast bronze.
    CentrifugallyCastBronze,
    /// Bronze, casting method not stated: rated as sand-cast (the lowest AGMA materials factor).
    Bronze,
    /// Anything else (steel, cast iron, plastic): no AGMA rating, no default S_bw.
    Other,
}

impl WheelMaterial {
    /// The material of a design or catalog name ("bronze", "sand-cast-bronze", "chilled-cast-bronze",
    /// "centrifugally-cast-bronze"); any other name is `Other`.
    pub fn from_name(name: &str) -> Self {
        match name {
            "bronze" => Self::Bronze,
            "sand-cast-bronze" => Self::SandCastBronze,
            "chilled-cast-bronze" => Self::ChilledCastBronze,
            "centrifugally-cast-bronze" => Self::CentrifugallyCastBronze,
            _ => Self::Other,
        }
    }

    /// True for the bronzes.
    pub fn is_bronze(self) -> bool {
        !matches!(self, Self::Other)
    }
}

/// A worm and wheel set (all SI).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WormGeometry {
    /// Catalog designation, free text.
    pub designation: String,
    /// Number of wheel teeth N_wheel.
    pub wheel_teeth: u32,
    /// Number of worm starts (threads) N_starts.
    pub starts: u32,
    /// Wheel pitch (reference) diameter D, in m.
    pub wheel_pitch_diameter_m: f64,
    /// Worm pitch diameter d, in m.
    pub worm_pitch_diameter_m: f64,
    /// Normal pressure angle phi_n, in rad.
    pub normal_pressure_angle_rad: f64,
    /// Coefficient of friction between worm and wheel (used for self-locking and both efficiencies).
    pub friction_coefficient: f64,
    /// Centre distance, in m. Default: (D + d) / 2.
    pub center_distance_m: Option<f64>,
    /// Wheel face width F_G, in m. Default: none (the AGMA rating is then not evaluated).
    pub face_width_m: Option<f64>,
    /// Wheel material. Default: bronze (casting method not stated).
    pub wheel_material: WheelMaterial,
    /// Bending stress factor S_bw of the momentary-overload formula, in Pa. Default: 10000 psi for a bronze
    /// wheel (Stokes 1992); required for other materials.
    pub bending_stress_factor_pa: Option<f64>,
    /// Catalog output torque rating, in N*m. Default: none.
    pub catalog_output_torque_n_m: Option<f64>,
    /// Worm speed at which the catalog rating holds, in rad/s. Default: none.
    pub catalog_speed_rad_s: Option<f64>,
}

impl From<&WormSetEntry> for WormGeometry {
    /// A catalog set (`io::catalog::worm_sets`): its wheel material by name, no S_bw of its own.
    fn from(e: &WormSetEntry) -> Self {
        Self {
            designation: e.designation.clone(),
            wheel_teeth: e.wheel_teeth,
            starts: e.starts,
            wheel_pitch_diameter_m: e.wheel_pitch_diameter_m,
            worm_pitch_diameter_m: e.worm_pitch_diameter_m,
            normal_pressure_angle_rad: e.normal_pressure_angle_rad,
            friction_coefficient: e.friction_coefficient,
            center_distance_m: e.center_distance_m,
            face_width_m: e.face_width_m,
            wheel_material: WheelMaterial::from_name(&e.wheel_material),
            bending_stress_factor_pa: None,
            catalog_output_torque_n_m: e.catalog_output_torque_n_m,
            catalog_speed_rad_s: e.catalog_speed_rad_s,
        }
    }
}

impl WormGeometry {
    /// Checks the fields (`field` prefixes the paths in errors).
    pub fn validate(&self, field: &str) -> Result<(), StrengthError> {
        if self.wheel_teeth == 0 || self.starts == 0 {
            return Err(StrengthError::input(
                format!("{field}.wheel_teeth"),
                "teeth and starts must be >= 1",
            ));
        }
        positive(
            &format!("{field}.wheel_pitch_diameter_m"),
            self.wheel_pitch_diameter_m,
        )?;
        positive(
            &format!("{field}.worm_pitch_diameter_m"),
            self.worm_pitch_diameter_m,
        )?;
        let phi = self.normal_pressure_angle_rad;
        if !(phi.is_finite() && phi > 0.0 && phi < std::f64::consts::FRAC_PI_2) {
            return Err(StrengthError::input(
                format!("{field}.normal_pressure_angle_rad"),
                format!("must lie in (0, pi/2), got {phi}"),
            ));
        }
        let f = self.friction_coefficient;
        if !(f.is_finite() && f >= 0.0) {
            return Err(StrengthError::input(
                format!("{field}.friction_coefficient"),
                format!("must be >= 0, got {f}"),
            ));
        }
        positive_opt(
            &format!("{field}.center_distance_m"),
            self.center_distance_m,
        )?;
        positive_opt(&format!("{field}.face_width_m"), self.face_width_m)?;
        positive_opt(
            &format!("{field}.bending_stress_factor_pa"),
            self.bending_stress_factor_pa,
        )?;
        positive_opt(
            &format!("{field}.catalog_output_torque_n_m"),
            self.catalog_output_torque_n_m,
        )?;
        positive_opt(
            &format!("{field}.catalog_speed_rad_s"),
            self.catalog_speed_rad_s,
        )
    }

    /// Speed ratio i = N_wheel / N_starts (worm turns per wheel turn).
    pub fn ratio(&self) -> f64 {
        f64::from(self.wheel_teeth) / f64::from(self.starts)
    }

    /// Axial (linear) pitch p = pi D / N_wheel, in m.
    pub fn axial_pitch_m(&self) -> f64 {
        std::f64::consts::PI * self.wheel_pitch_diameter_m / f64::from(self.wheel_teeth)
    }

    /// Lead L = N_starts p, in m.
    pub fn lead_m(&self) -> f64 {
        f64::from(self.starts) * self.axial_pitch_m()
    }

    /// Lead angle lambda = atan(L / (pi d)), in rad.
    pub fn lead_angle_rad(&self) -> f64 {
        (self.lead_m() / (std::f64::consts::PI * self.worm_pitch_diameter_m)).atan()
    }

    /// Axial module m = p / pi, in m.
    pub fn axial_module_m(&self) -> f64 {
        self.axial_pitch_m() / std::f64::consts::PI
    }

    /// Centre distance: the stated one, else (D + d) / 2, in m.
    pub fn center_distance_or_default_m(&self) -> f64 {
        self.center_distance_m
            .unwrap_or(0.5 * (self.wheel_pitch_diameter_m + self.worm_pitch_diameter_m))
    }

    /// Forward efficiency (worm driving) with this set's friction coefficient.
    pub fn forward_efficiency(&self) -> f64 {
        forward_efficiency(
            self.lead_angle_rad(),
            self.normal_pressure_angle_rad,
            self.friction_coefficient,
        )
    }

    /// Back-driving efficiency (wheel driving) with this set's friction coefficient.
    pub fn back_driving_efficiency(&self) -> f64 {
        back_driving_efficiency(
            self.lead_angle_rad(),
            self.normal_pressure_angle_rad,
            self.friction_coefficient,
        )
    }

    /// Self-locking by the brief's rule, tan(lambda) < f.
    pub fn self_locking(&self) -> bool {
        self.lead_angle_rad().tan() < self.friction_coefficient
    }

    /// S_bw: the stated value, else 10000 psi for a bronze wheel, else `None`.
    pub fn bending_stress_factor_or_default_pa(&self) -> Option<f64> {
        self.bending_stress_factor_pa.or_else(|| {
            self.wheel_material
                .is_bronze()
                .then_some(BRONZE_BENDING_STRESS_FACTOR_PSI * PA_PER_PSI)
        })
    }

    /// Momentary overload capacity of the wheel, T = 4 S_bw l_r D_f m cos(lambda), in N*m (Stokes 1992);
    /// `None` when S_bw is unknown.
    pub fn momentary_overload_capacity_n_m(&self) -> Option<f64> {
        let s_bw = self.bending_stress_factor_or_default_pa()?;
        let p = self.axial_pitch_m();
        Some(
            4.0 * s_bw
                * ROOT_LENGTH_PER_PITCH
                * p
                * self.wheel_pitch_diameter_m
                * self.axial_module_m()
                * self.lead_angle_rad().cos(),
        )
    }

    /// Sliding speed between worm and wheel at the worm's pitch diameter, V_s = omega_w (d/2) / cos(lambda),
    /// in m/s, for the worm speed `worm_speed_rad_s`.
    pub fn sliding_speed_m_s(&self, worm_speed_rad_s: f64) -> f64 {
        worm_speed_rad_s.abs() * 0.5 * self.worm_pitch_diameter_m / self.lead_angle_rad().cos()
    }
}

/// Forward efficiency (worm driving), eta_f = (cos phi_n - f tan lambda) / (cos phi_n + f cot lambda).
pub fn forward_efficiency(lead_angle_rad: f64, normal_pressure_angle_rad: f64, f: f64) -> f64 {
    let c = normal_pressure_angle_rad.cos();
    let t = lead_angle_rad.tan();
    (c - f * t) / (c + f / t)
}

/// Back-driving efficiency (wheel driving), eta_b = (cos phi_n - f cot lambda) / (cos phi_n + f tan lambda);
/// <= 0 when the set is self-locking.
pub fn back_driving_efficiency(lead_angle_rad: f64, normal_pressure_angle_rad: f64, f: f64) -> f64 {
    let c = normal_pressure_angle_rad.cos();
    let t = lead_angle_rad.tan();
    (c - f / t) / (c + f * t)
}

/// Coefficient of friction of a hardened steel worm on a bronze wheel against sliding speed V_s (ft/min),
/// AGMA 6034-B92 as approximated in Shigley sec. 15-8: 0.15 at V_s = 0; 0.124 exp(-0.074 V_s^0.645) for
/// V_s <= 10 ft/min; 0.103 exp(-0.110 V_s^0.450) + 0.012 above.
pub fn agma_friction_coefficient(sliding_speed_ft_min: f64) -> f64 {
    let v = sliding_speed_ft_min.abs();
    if v == 0.0 {
        0.15
    } else if v <= 10.0 {
        0.124 * (-0.074 * v.powf(0.645)).exp()
    } else {
        0.103 * (-0.110 * v.powf(0.450)).exp() + 0.012
    }
}

/// The AGMA rating of a worm set at one sliding speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AgmaRating {
    /// Materials factor C_s.
    pub materials_factor: f64,
    /// Ratio correction factor C_m.
    pub ratio_factor: f64,
    /// Velocity factor C_v.
    pub velocity_factor: f64,
    /// Effective face width F_e = min(F_G, 0.67 d), in m.
    pub effective_face_width_m: f64,
    /// Sliding speed, in m/s.
    pub sliding_speed_m_s: f64,
    /// Allowable tangential force on the wheel, in N.
    pub allowable_tangential_force_n: f64,
    /// Allowable wheel torque W_t,all D / 2, in N*m.
    pub allowable_wheel_torque_n_m: f64,
    /// Friction coefficient at this sliding speed by the AGMA curve.
    pub friction_coefficient: f64,
}

/// The AGMA 6034-B92 allowable tangential load on the wheel (Shigley sec. 15-8), or the reasons the method
/// does not apply.
///
/// W_t,all = C_s D^0.8 F_e C_m C_v lbf (D, F_e in inches), with, for centre distance C and D in inches:
/// - C_s = 720 + 10.37 C^3 for C <= 3 in, else (and capped by) 1000 for sand-cast D <= 2.5 in,
///   1190 - 477 log10 D above; chilled-cast 1000 for D <= 8 in, 1412 - 456 log10 D above; centrifugally
///   cast 1000 for D <= 25 in, 1251 - 180 log10 D above;
/// - C_m = 0.02 sqrt(-m_G^2 + 40 m_G - 76) + 0.46 for 3 < m_G <= 20, 0.0107 sqrt(-m_G^2 + 56 m_G + 5145)
///   for 20 < m_G <= 76, 1.1483 - 0.00658 m_G above (m_G = N_wheel / N_starts);
/// - C_v = 0.659 exp(-0.0011 V_s) for V_s < 700 ft/min, 13.31 V_s^-0.571 up to 3000, 65.52 V_s^-0.774 above;
/// - F_e = min(F_G, 0.67 d).
///
/// Validity (the sets the rating was fitted to): a bronze wheel on a hardened steel worm (the worm's
/// hardness is not checked); the face width known; m_G > 3; V_s <= 6000 ft/min; and the worm pitch diameter
/// within the AGMA proportions C^0.875 / 3 <= d <= C^0.875 / 1.6 (inches).
pub fn agma_rating(worm: &WormGeometry, worm_speed_rad_s: f64) -> Result<AgmaRating, Vec<String>> {
    let mut reasons = Vec::new();
    if !worm.wheel_material.is_bronze() {
        reasons.push(
            "the wheel is not bronze (AGMA 6034-B92 rates bronze wheels on steel worms)"
                .to_string(),
        );
    }
    let c_in = worm.center_distance_or_default_m() / INCH_M;
    let d_in = worm.worm_pitch_diameter_m / INCH_M;
    let big_d_in = worm.wheel_pitch_diameter_m / INCH_M;
    let (d_lo, d_hi) = (c_in.powf(0.875) / 3.0, c_in.powf(0.875) / 1.6);
    if d_in < d_lo || d_in > d_hi {
        reasons.push(format!(
            "worm pitch diameter {d_in:.3} in is outside the AGMA proportions C^0.875/3 .. C^0.875/1.6 = \
             {d_lo:.3} .. {d_hi:.3} in for C = {c_in:.3} in"
        ));
    }
    let m_g = worm.ratio();
    if m_g <= 3.0 {
        reasons.push(format!(
            "ratio {m_g} is not above 3 (C_m is defined for m_G > 3)"
        ));
    }
    let v_s = worm.sliding_speed_m_s(worm_speed_rad_s);
    let v_ft = v_s / M_S_PER_FT_MIN;
    if v_ft > 6000.0 {
        reasons.push(format!(
            "sliding speed {v_ft:.0} ft/min is above 6000 ft/min"
        ));
    }
    let face = match worm.face_width_m {
        Some(f) => f,
        None => {
            reasons.push("the wheel face width is not given".to_string());
            0.0
        }
    };
    if !reasons.is_empty() {
        return Err(reasons);
    }
    let c_s_centre = 720.0 + 10.37 * c_in.powi(3);
    let c_s_cast = match worm.wheel_material {
        WheelMaterial::ChilledCastBronze if big_d_in > 8.0 => 1412.0 - 456.0 * big_d_in.log10(),
        WheelMaterial::CentrifugallyCastBronze if big_d_in > 25.0 => {
            1251.0 - 180.0 * big_d_in.log10()
        }
        WheelMaterial::SandCastBronze | WheelMaterial::Bronze if big_d_in > 2.5 => {
            1190.0 - 477.0 * big_d_in.log10()
        }
        _ => 1000.0,
    };
    let c_s = if c_in <= 3.0 {
        c_s_centre.min(c_s_cast)
    } else {
        c_s_cast
    };
    let c_m = if m_g <= 20.0 {
        0.02 * (-m_g * m_g + 40.0 * m_g - 76.0).sqrt() + 0.46
    } else if m_g <= 76.0 {
        0.0107 * (-m_g * m_g + 56.0 * m_g + 5145.0).sqrt()
    } else {
        1.1483 - 0.00658 * m_g
    };
    let c_v = if v_ft < 700.0 {
        0.659 * (-0.0011 * v_ft).exp()
    } else if v_ft < 3000.0 {
        13.31 * v_ft.powf(-0.571)
    } else {
        65.52 * v_ft.powf(-0.774)
    };
    let f_e_in = (face / INCH_M).min(0.67 * d_in);
    let w_lbf = c_s * big_d_in.powf(0.8) * f_e_in * c_m * c_v;
    let w_n = w_lbf * crate::core::units::LBF_N;
    Ok(AgmaRating {
        materials_factor: c_s,
        ratio_factor: c_m,
        velocity_factor: c_v,
        effective_face_width_m: f_e_in * INCH_M,
        sliding_speed_m_s: v_s,
        allowable_tangential_force_n: w_n,
        allowable_wheel_torque_n_m: w_n * 0.5 * worm.wheel_pitch_diameter_m,
        friction_coefficient: agma_friction_coefficient(v_ft),
    })
}

/// What a worm set must carry.
#[derive(Debug, Clone, PartialEq)]
pub struct WormDemand {
    /// Wheel torque held while self-locked, or the peak wheel torque carried, in N*m.
    pub holding_torque_n_m: f64,
    /// Where the holding torque peaks.
    pub holding_location: Location,
    /// What the holding torque is, in words.
    pub holding_basis: String,
    /// Peak running wheel torque, in N*m.
    pub running_torque_n_m: f64,
    /// Peak worm speed, in rad/s.
    pub worm_speed_peak_rad_s: f64,
    /// Whether the drive must be self-locking.
    pub self_locking_required: bool,
    /// Required safety factor of the momentary overload capacity over the holding torque.
    pub overload_safety_factor: f64,
}

/// The report and checks of one worm set; check ids start with `worm.<name>`.
pub fn check_worm(name: &str, w: &WormGeometry, d: &WormDemand) -> (WormGearReport, CheckList) {
    let mut out = CheckList::default();
    let id = |s: &str| format!("worm.{name}.{s}");
    let lambda = w.lead_angle_rad();
    let tan_l = lambda.tan();
    let eta_b = w.back_driving_efficiency();
    if d.self_locking_required {
        out.push(
            Check::at_most(id("self_locking"), tan_l, w.friction_coefficient, "1")
                .describe(format!("tan(lead angle) against the friction coefficient (lead angle {:.3} deg)", lambda.to_degrees()))
                .method("self-locking when tan(lambda) < f (brief sec. 5); back-driving efficiency (cos phi_n - f cot lambda) / (cos phi_n + f tan lambda) <= 0")
                .at(Location::Static)
                .note(format!("back-driving efficiency {eta_b:.4}")),
        );
    }
    let capacity = w.momentary_overload_capacity_n_m();
    match capacity {
        Some(cap) => out.push(
            Check::at_most(id("momentary_overload"), d.overload_safety_factor * d.holding_torque_n_m, cap, "N*m")
                .describe(format!(
                    "wheel torque {} ({:.1} lbf*in) x SF {} against the wheel's momentary overload capacity ({:.1} lbf*in)",
                    d.holding_basis,
                    d.holding_torque_n_m / N_M_PER_LBF_IN,
                    d.overload_safety_factor,
                    cap / N_M_PER_LBF_IN
                ))
                .method("T = 4 S_bw l_r D_f m cos(lambda), l_r = 0.3686 p, S_bw = 10000 psi for bronze (Stokes 1992)")
                .at(d.holding_location),
        ),
        None => out.skip(id("momentary_overload"), "no bending stress factor S_bw for a non-bronze wheel: give bending_stress_factor_pa"),
    }
    let agma = agma_rating(w, d.worm_speed_peak_rad_s);
    match &agma {
        Ok(r) => out.push(
            Check::at_most(
                id("agma_running"),
                d.running_torque_n_m,
                r.allowable_wheel_torque_n_m,
                "N*m",
            )
            .describe(format!(
                "peak running wheel torque against the AGMA allowable W_t D/2 at V_s = {:.2} m/s",
                r.sliding_speed_m_s
            ))
            .method("AGMA 6034-B92: W_t,all = C_s D^0.8 F_e C_m C_v (Shigley MED sec. 15-8)")
            .at(Location::Static)
            .note(format!(
                "C_s = {:.1}, C_m = {:.4}, C_v = {:.4}",
                r.materials_factor, r.ratio_factor, r.velocity_factor
            )),
        ),
        Err(reasons) => out.skip(
            id("agma_running"),
            format!(
                "outside this method's range (AGMA 6034-B92): {}",
                reasons.join("; ")
            ),
        ),
    }
    if let Some(rating) = w.catalog_output_torque_n_m {
        let mut c = Check::at_most(id("catalog_rating"), d.running_torque_n_m, rating, "N*m")
            .describe("peak running wheel torque against the catalog output rating")
            .method("manufacturer's catalog rating")
            .at(Location::Static);
        if let Some(speed) = w.catalog_speed_rad_s {
            c = c.note(format!(
                "rating stated at {:.0} rpm of the worm, the drive runs up to {:.0} rpm; ratings fall with speed",
                speed * 60.0 / std::f64::consts::TAU,
                d.worm_speed_peak_rad_s * 60.0 / std::f64::consts::TAU
            ));
        }
        out.push(c);
    }
    let report = WormGearReport {
        designation: w.designation.clone(),
        ratio: w.ratio(),
        axial_pitch_m: w.axial_pitch_m(),
        lead_angle_deg: lambda.to_degrees(),
        tan_lead_angle: tan_l,
        friction_coefficient: w.friction_coefficient,
        self_locking: w.self_locking(),
        self_locking_required: d.self_locking_required,
        forward_efficiency: w.forward_efficiency(),
        back_driving_efficiency: eta_b,
        momentary_overload_capacity_n_m: capacity,
        momentary_overload_capacity_lbf_in: capacity.map(|c| c / N_M_PER_LBF_IN),
        demand_n_m: d.holding_torque_n_m,
        demand_lbf_in: d.holding_torque_n_m / N_M_PER_LBF_IN,
        demand_basis: d.holding_basis.clone(),
        safety_factor: capacity
            .and_then(|c| (d.holding_torque_n_m > 0.0).then(|| c / d.holding_torque_n_m)),
        running_torque_n_m: d.running_torque_n_m,
        worm_speed_peak_rad_s: d.worm_speed_peak_rad_s,
        agma: agma.as_ref().ok().cloned(),
        agma_outside_range: agma.err().unwrap_or_default(),
    };
    (report, out)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// The reference foot-release set (brief sec. 5): 20 teeth, D = 2 in, d = 1.25 in, single start,
    /// 14.5 deg, f = 0.1 (design file).
    pub(crate) fn reference_set() -> WormGeometry {
        WormGeometry {
            designation: "stock worm set, ratio 20, 1.625 in centre distance".into(),
            wheel_teeth: 20,
            starts: 1,
            wheel_pitch_diameter_m: 2.0 * INCH_M,
            worm_pitch_diameter_m: 1.25 * INCH_M,
            normal_pressure_angle_rad: 14.5f64.to_radians(),
            friction_coefficient: 0.1,
            center_distance_m: Some(1.625 * INCH_M),
            face_width_m: None,
            wheel_material: WheelMaterial::Bronze,
            bending_stress_factor_pa: None,
            catalog_output_torque_n_m: Some(470.0 * N_M_PER_LBF_IN),
            catalog_speed_rad_s: Some(100.0 * std::f64::consts::TAU / 60.0),
        }
    }

    /// Brief sec. 5: p = pi * 2 / 20 in = 0.314159 in, tan(lambda) = p / (pi * 1.25) = 0.08 exactly, lambda =
    /// 4.5739 deg ("about 4.57 deg"), m = p / pi = 0.1 in, ratio 20.
    #[test]
    fn reference_geometry() {
        let w = reference_set();
        assert!((w.axial_pitch_m() / INCH_M - std::f64::consts::PI / 10.0).abs() < 1e-14);
        assert!((w.lead_angle_rad().tan() - 0.08).abs() < 1e-15);
        assert!((w.lead_angle_rad().to_degrees() - 4.573_921_259_900_861).abs() < 1e-12);
        assert!((w.axial_module_m() / INCH_M - 0.1).abs() < 1e-15);
        assert_eq!(w.ratio(), 20.0);
        assert!((w.center_distance_or_default_m() - 1.625 * INCH_M).abs() < 1e-15);
    }

    /// Hand calculation, Shigley's efficiency formulas with phi_n = 14.5 deg (cos = 0.968148), tan(lambda) =
    /// 0.08, f = 0.1: eta_f = (0.968148 - 0.008) / (0.968148 + 1.25) = 0.432860;
    /// eta_b = (0.968148 - 1.25) / (0.968148 + 0.008) = -0.288739 (self-locking).
    #[test]
    fn reference_efficiencies_and_self_locking() {
        let w = reference_set();
        let c = 14.5f64.to_radians().cos();
        assert!((c - 0.968_147_640_378_108).abs() < 1e-12);
        assert!((w.forward_efficiency() - (c - 0.008) / (c + 1.25)).abs() < 1e-15);
        assert!((w.forward_efficiency() - 0.432_860).abs() < 1e-6);
        assert!((w.back_driving_efficiency() - (c - 1.25) / (c + 0.008)).abs() < 1e-15);
        assert!((w.back_driving_efficiency() + 0.288_739).abs() < 1e-6);
        assert!(w.self_locking());
        // Frictionless: eta_f = 1, eta_b = 1; f = tan(lambda): not self-locking by tan(lambda) < f.
        assert!((forward_efficiency(0.3, 0.3, 0.0) - 1.0).abs() < 1e-15);
        assert!((back_driving_efficiency(0.3, 0.3, 0.0) - 1.0).abs() < 1e-15);
        let mut edge = reference_set();
        edge.friction_coefficient = 0.08;
        assert!(!edge.self_locking());
    }

    /// Brief sec. 5 (Stokes 1992): T = 4 * 10000 * (0.3686 p) * 2 * (p / pi) * cos(lambda) lbf*in with
    /// p = 0.314159 in: 4 * 10000 * 0.115799 * 2 * 0.1 * 0.996815 = 923.44 lbf*in = 104.33 N*m; against the
    /// study's 361 lbf*in demand the safety factor is 2.558.
    #[test]
    fn reference_momentary_overload_capacity() {
        let w = reference_set();
        let p_in = std::f64::consts::PI / 10.0;
        let cos_l = 1.0 / (1.0f64 + 0.08 * 0.08).sqrt();
        let hand_lbf_in =
            4.0 * 10_000.0 * (0.3686 * p_in) * 2.0 * (p_in / std::f64::consts::PI) * cos_l;
        assert!((hand_lbf_in - 923.442).abs() < 1e-3, "{hand_lbf_in}");
        let t = w.momentary_overload_capacity_n_m().unwrap();
        assert!((t / N_M_PER_LBF_IN / hand_lbf_in - 1.0).abs() < 1e-12);
        assert!((t - 104.335).abs() < 1e-3, "{t}");
        assert!((hand_lbf_in / 361.0 - 2.558).abs() < 1e-3);
        let mut steel = reference_set();
        steel.wheel_material = WheelMaterial::Other;
        assert_eq!(steel.momentary_overload_capacity_n_m(), None);
    }

    #[test]
    fn unit_factors() {
        // 361 lbf*in = 40.787 N*m (brief: 40.8 N*m); 1 ft/min = 0.00508 m/s.
        assert!((361.0 * N_M_PER_LBF_IN - 40.787).abs() < 1e-3);
        assert!((M_S_PER_FT_MIN - 0.00508).abs() < 1e-15);
    }

    /// The reference set is outside the AGMA proportions: C = 1.625 in, C^0.875 = 1.52929, so d must lie
    /// in 0.510 .. 0.956 in, and d = 1.25 in; its face width is not given either.
    #[test]
    fn reference_set_is_outside_agma_range() {
        let reasons = agma_rating(&reference_set(), 300.0).unwrap_err();
        assert_eq!(reasons.len(), 2, "{reasons:?}");
        assert!(reasons[0].contains("0.510 .. 0.956 in"), "{}", reasons[0]);
        assert!(reasons[1].contains("face width"));
    }

    /// Hand calculation of the AGMA factors for a set inside the range: C = 2 in, d = 0.8 in
    /// (C^0.875 = 1.8340: range 0.611 .. 1.146 in), D = 3.2 in, 30 teeth, single start, F_G = 0.5 in,
    /// sand-cast bronze, worm at 1800 rpm.
    /// C_s = min(720 + 10.37 * 8, 1190 - 477 log10 3.2) = min(802.96, 949.04) = 802.96;
    /// C_m = 0.0107 sqrt(-900 + 1680 + 5145) = 0.0107 * 76.974 = 0.82362;
    /// lambda = atan((pi 3.2 / 30) / (pi 0.8)) = atan(0.13333) = 7.5946 deg;
    /// V_s = pi 0.8 1800 / 12 / cos(lambda) = 376.99 / 0.991228 = 380.33 ft/min; C_v = 0.659 exp(-0.41836) =
    /// 0.43370; F_e = min(0.5, 0.536) = 0.5 in;
    /// W = 802.96 * 3.2^0.8 * 0.5 * 0.82362 * 0.43370 = 802.96 * 2.53583 * 0.5 * 0.82362 * 0.43370 = 363.67 lbf.
    #[test]
    fn agma_factors_hand_calculation() {
        let w = WormGeometry {
            designation: String::new(),
            wheel_teeth: 30,
            starts: 1,
            wheel_pitch_diameter_m: 3.2 * INCH_M,
            worm_pitch_diameter_m: 0.8 * INCH_M,
            normal_pressure_angle_rad: 20f64.to_radians(),
            friction_coefficient: 0.05,
            center_distance_m: Some(2.0 * INCH_M),
            face_width_m: Some(0.5 * INCH_M),
            wheel_material: WheelMaterial::SandCastBronze,
            bending_stress_factor_pa: None,
            catalog_output_torque_n_m: None,
            catalog_speed_rad_s: None,
        };
        let r = agma_rating(&w, 1800.0 * std::f64::consts::TAU / 60.0).unwrap();
        assert!((r.materials_factor - 802.96).abs() < 1e-9);
        assert!(
            (r.ratio_factor - 0.823_62).abs() < 1e-5,
            "{}",
            r.ratio_factor
        );
        assert!((r.sliding_speed_m_s / M_S_PER_FT_MIN - 380.33).abs() < 0.01);
        assert!(
            (r.velocity_factor - 0.433_70).abs() < 1e-4,
            "{}",
            r.velocity_factor
        );
        assert!((r.effective_face_width_m / INCH_M - 0.5).abs() < 1e-12);
        let w_lbf = r.allowable_tangential_force_n / crate::core::units::LBF_N;
        assert!((w_lbf - 363.67).abs() < 0.01, "{w_lbf}");
        assert!(
            (r.allowable_wheel_torque_n_m - r.allowable_tangential_force_n * 1.6 * INCH_M).abs()
                < 1e-9
        );
    }

    /// AGMA friction curve: 0.15 at rest, continuous near 10 ft/min (0.124 e^{-0.074 * 4.4157} = 0.08944
    /// vs 0.103 e^{-0.110 * 2.8184} + 0.012 = 0.08754), and 0.0258 at 637 ft/min.
    #[test]
    fn agma_friction_curve() {
        assert_eq!(agma_friction_coefficient(0.0), 0.15);
        assert!((agma_friction_coefficient(10.0) - 0.089_44).abs() < 1e-4);
        assert!((agma_friction_coefficient(10.0001) - 0.087_54).abs() < 1e-4);
        assert!((agma_friction_coefficient(637.0) - 0.0258).abs() < 1e-3);
    }
}
