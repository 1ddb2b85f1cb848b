//! Hertz line contact between two parallel cylinders (roller on cam flank).
//!
//! For cylinders of radii R1, R2 (curvatures 1/R, negative for a concave surface), length l, pressed
//! together by F (Shigley's Mechanical Engineering Design, 10th ed., eqs. 3-73 and 3-74; Johnson, Contact
//! Mechanics, 1985, sec. 4.2):
//!
//! ```text
//!     half-width   b     = sqrt( (2 F / (pi l)) * [(1 - nu1^2)/E1 + (1 - nu2^2)/E2] / (1/d1 + 1/d2) )
//!     max pressure p_max = 2 F / (pi b l)
//! ```
//!
//! with d = 2 R. Written with the curvature sum k = 1/R1 + 1/R2 = 2 (1/d1 + 1/d2) and the compliance sum
//! c = (1 - nu1^2)/E1 + (1 - nu2^2)/E2: b = sqrt(4 F c / (pi l k)), p_max = sqrt(F k / (pi l c)).
//! The largest subsurface shear is 0.30 p_max at depth 0.786 b (nu = 0.3; Shigley Fig. 3-37).
//! Validity: elastic, frictionless, l much larger than b, uniform load along l (no edge loading, no crown).

use serde::Serialize;

/// Largest subsurface shear stress of a line contact as a fraction of p_max (nu = 0.3), Shigley Fig. 3-37.
pub const MAX_SHEAR_RATIO: f64 = 0.300;

/// Depth of the largest subsurface shear stress as a multiple of the half-width b, Shigley Fig. 3-37.
pub const MAX_SHEAR_DEPTH_RATIO: f64 = 0.786;

/// The result of a Hertz line-contact computation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LineContact {
    /// Half-width b of the contact band, in metres.
    pub half_width_m: f64,
    /// Largest contact pressure p_max, in Pa.
    pub max_pressure_pa: f64,
    /// Largest subsurface shear stress, 0.30 p_max, in Pa.
    pub max_shear_pa: f64,
    /// Depth of the largest shear stress, 0.786 b, in metres.
    pub max_shear_depth_m: f64,
}

/// Hertz line contact (see the module doc).
///
/// `force_n` >= 0, `length_m` > 0, `curvature_sum_per_m` = 1/R1 + 1/R2 (convex > 0, concave < 0, flat 0),
/// `compliance_sum_per_pa` = (1 - nu1^2)/E1 + (1 - nu2^2)/E2. Returns `None` when the curvature sum is not
/// positive (a concave surface at least as tight as the roller: conformal, no Hertz contact).
pub fn line_contact(
    force_n: f64,
    length_m: f64,
    curvature_sum_per_m: f64,
    compliance_sum_per_pa: f64,
) -> Option<LineContact> {
    if curvature_sum_per_m.is_nan() || curvature_sum_per_m <= 0.0 {
        return None;
    }
    let f = force_n.abs();
    let b = (4.0 * f * compliance_sum_per_pa
        / (std::f64::consts::PI * length_m * curvature_sum_per_m))
        .sqrt();
    let p = if b > 0.0 {
        2.0 * f / (std::f64::consts::PI * b * length_m)
    } else {
        0.0
    };
    Some(LineContact {
        half_width_m: b,
        max_pressure_pa: p,
        max_shear_pa: MAX_SHEAR_RATIO * p,
        max_shear_depth_m: MAX_SHEAR_DEPTH_RATIO * b,
    })
}

/// The largest force a line contact carries at the allowable pressure p: F = pi l c p^2 / k (the inverse of
/// p_max = sqrt(F k / (pi l c))), in newtons.
pub fn force_at_pressure_n(
    pressure_pa: f64,
    length_m: f64,
    curvature_sum_per_m: f64,
    compliance_sum_per_pa: f64,
) -> f64 {
    std::f64::consts::PI * length_m * compliance_sum_per_pa * pressure_pa * pressure_pa
        / curvature_sum_per_m
}

/// The force that brings a roller of radius `roller_radius_m` on a flat track to the pressure p:
/// F_flat = pi l c p^2 R (`force_at_pressure_n` with the curvature sum 1 / R). On a flank of pitch-curve
/// curvature kappa the same pressure is reached at F_flat (1 -/+ R kappa) (inner/outer flank, effective
/// radius R (1 -/+ R kappa)), which is how the optimizer's contact rows use it.
pub fn flat_track_force_n(
    pressure_pa: f64,
    length_m: f64,
    roller_radius_m: f64,
    compliance_sum_per_pa: f64,
) -> f64 {
    std::f64::consts::PI
        * length_m
        * compliance_sum_per_pa
        * pressure_pa
        * pressure_pa
        * roller_radius_m
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::units::PA_PER_PSI;

    const IN: f64 = crate::core::units::INCH_M;
    const LBF: f64 = crate::core::units::LBF_N;

    /// RBC Bearings cam follower catalog, eq. (1), from Roark's Formulas for Stress and Strain: a steel
    /// roller of diameter D and contact length l on a flat steel track under F carries
    /// sigma = 3237 sqrt(F / (l D)) psi (F in lbf, l and D in in). The constant is 0.591 sqrt(E) with
    /// E = 30e6 psi, nu = 0.3: the general Hertz computation with those constants gives
    /// sqrt(2 E* / pi) with E* = E / (2 (1 - nu^2)), i.e. 3239.4; the catalog rounds to 3237 (0.07 %).
    #[test]
    fn roark_steel_roller_on_flat_steel_track() {
        let e = 30e6 * PA_PER_PSI;
        let c = 2.0 * (1.0 - 0.09) / e;
        for &(f_lbf, l_in, d_in) in &[
            (1000.0, 0.5, 1.0),
            (3000.0, 0.875, 1.75),
            (1628.8, 0.433, 0.6),
        ] {
            let hertz = line_contact(f_lbf * LBF, l_in * IN, 2.0 / (d_in * IN), c).unwrap();
            let roark_psi = 3237.0 * (f_lbf / (l_in * d_in)).sqrt();
            let rel = hertz.max_pressure_pa / PA_PER_PSI / roark_psi - 1.0;
            assert!(
                rel.abs() < 1e-3,
                "F = {f_lbf} lbf: relative difference {rel}"
            );
            // The unrounded constant for E = 30e6 psi, nu = 0.3: sqrt(E / (pi (1 - nu^2))) = 3239.4 psi^0.5.
            let exact_psi =
                (30e6 / (std::f64::consts::PI * 0.91)).sqrt() * (f_lbf / (l_in * d_in)).sqrt();
            assert!((hertz.max_pressure_pa / PA_PER_PSI / exact_psi - 1.0).abs() < 1e-12);
        }
    }

    /// Hand calculation (Shigley eqs. 3-73, 3-74): two steel cylinders d1 = 20 mm, d2 = 40 mm, l = 10 mm,
    /// F = 5 kN, E = 207 GPa, nu = 0.3. c = 2 * 0.91 / 207e9 = 8.792e-12 1/Pa; 1/d1 + 1/d2 = 75 1/m;
    /// b = sqrt(2 * 5000 / (pi * 0.01) * 8.792e-12 / 75) = sqrt(3.7316e-8) = 1.9317e-4 m;
    /// p_max = 2 * 5000 / (pi * 1.9317e-4 * 0.01) = 1.6478e9 Pa.
    #[test]
    fn two_steel_cylinders_hand_calculation() {
        let c = 2.0 * 0.91 / 207e9;
        let k = 1.0 / 0.010 + 1.0 / 0.020;
        let lc = line_contact(5000.0, 0.010, k, c).unwrap();
        let b = (2.0 * 5000.0 / (std::f64::consts::PI * 0.01) * c / 75.0).sqrt();
        assert!((lc.half_width_m / b - 1.0).abs() < 1e-12);
        assert!((lc.half_width_m - 1.9317e-4).abs() < 1e-8);
        assert!(
            (lc.max_pressure_pa - 1.6478e9).abs() < 1e5,
            "{}",
            lc.max_pressure_pa
        );
        assert!((lc.max_shear_pa - 0.3 * lc.max_pressure_pa).abs() < 1.0);
        // The inverse gives the force back.
        let f = force_at_pressure_n(lc.max_pressure_pa, 0.010, k, c);
        assert!((f / 5000.0 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn conformal_and_zero_force() {
        assert_eq!(line_contact(1.0, 0.01, 0.0, 1e-11), None);
        assert_eq!(line_contact(1.0, 0.01, -5.0, 1e-11), None);
        let z = line_contact(0.0, 0.01, 100.0, 1e-11).unwrap();
        assert_eq!(z.max_pressure_pa, 0.0);
    }
}
