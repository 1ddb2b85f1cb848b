//! First-order sensitivity of the hip angle to each toleranced dimension: the linearized loop
//! (`as_built::loop_sensitivity_rad_per_m`) at every nominal pose ranks the tolerances; a central
//! difference of the exact as-built model beside it checks it (docs/tolerance.md, "Sensitivity").

use serde::Serialize;

use super::as_built::{loop_sensitivity_rad_per_m, Feature, LegCam, Pose, FEATURES};
use super::monte_carlo::curve_error;
use super::statistics::peak_abs as peak;
use crate::core::tolerance::TOLERANCE_STUDY_FD_STEP_M;
use crate::design::ManufacturingTolerances;
use crate::math::kinematics::SliderCrank;

/// The sensitivity of the hip angle to one feature.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sensitivity {
    /// Rank by contribution, 1 = the tolerance to tighten first.
    pub rank: usize,
    /// The feature (its `[tolerances]` key).
    pub feature: Feature,
    /// In words.
    pub description: String,
    /// Its tolerance, in metres.
    pub tolerance_m: f64,
    /// The tolerance is the assumed default (not written in the design).
    pub assumed: bool,
    /// Largest |d hip / d x| over the stride by the linearized loop, in degrees per millimetre.
    pub peak_deg_per_mm: f64,
    /// Stride fraction of that peak.
    pub at_stride_fraction: f64,
    /// peak x tolerance: the hip error this tolerance alone can cause to first order, in degrees.
    pub contribution_deg: f64,
    /// The same peak by a central difference of the exact as-built model (step
    /// `tolerance::TOLERANCE_STUDY_FD_STEP_M`), in degrees per millimetre.
    pub finite_difference_peak_deg_per_mm: f64,
}

/// d theta4 / d x at each stride fraction for every feature (linearized loop), in radians per metre.
pub fn loop_sensitivities(linkage: &SliderCrank, nominal: &[Pose]) -> [Vec<f64>; FEATURES] {
    Feature::ALL.map(|f| {
        nominal
            .iter()
            .map(|p| loop_sensitivity_rad_per_m(linkage, p, f))
            .collect()
    })
}

/// The same by central differences of the exact model: (theta4(+h) - theta4(-h)) / 2h, in rad/m;
/// `None` when a perturbed machine does not run.
pub fn finite_difference_sensitivity(
    cam: &LegCam,
    linkage: &SliderCrank,
    nominal: &[Pose],
    ts: &[f64],
    feature: Feature,
) -> Option<Vec<f64>> {
    let h = TOLERANCE_STUDY_FD_STEP_M;
    let mut dev = [0.0; FEATURES];
    dev[feature as usize] = h;
    let plus = curve_error(cam, linkage, nominal, ts, &dev).ok()?;
    dev[feature as usize] = -h;
    let minus = curve_error(cam, linkage, nominal, ts, &dev).ok()?;
    Some(
        plus.errors_rad
            .iter()
            .zip(&minus.errors_rad)
            .map(|(p, m)| (p - m) / (2.0 * h))
            .collect(),
    )
}

/// The ranking: every feature's peak sensitivity, contribution and finite-difference check, sorted by
/// contribution (largest first; ties keep the order of `Feature::ALL`).
pub fn rank_sensitivities(
    cam: &LegCam,
    linkage: &SliderCrank,
    nominal: &[Pose],
    ts: &[f64],
    tolerances: &ManufacturingTolerances,
    loop_rad_per_m: &[Vec<f64>; FEATURES],
) -> Vec<Sensitivity> {
    let deg_per_mm = 1e-3f64.to_degrees();
    let mut rows: Vec<Sensitivity> = Feature::ALL
        .iter()
        .zip(loop_rad_per_m)
        .map(|(&f, s)| {
            let (p, at) = peak(s);
            let fd = finite_difference_sensitivity(cam, linkage, nominal, ts, f)
                .map_or(f64::NAN, |v| peak(&v).0);
            let t = f.tolerance_m(tolerances);
            Sensitivity {
                rank: 0,
                feature: f,
                description: f.description().to_string(),
                tolerance_m: t,
                assumed: tolerances.is_assumed(f.key()),
                peak_deg_per_mm: p * deg_per_mm,
                at_stride_fraction: ts.get(at).copied().unwrap_or(0.0),
                contribution_deg: (p * t).to_degrees(),
                finite_difference_peak_deg_per_mm: fd * deg_per_mm,
            }
        })
        .collect();
    rows.sort_by(|a, b| b.contribution_deg.total_cmp(&a.contribution_deg));
    for (k, r) in rows.iter_mut().enumerate() {
        r.rank = k + 1;
    }
    rows
}

/// The first-order worst case: max over the stride of sum_i |d theta4 / d x_i| T_i, in radians.
pub fn linear_worst_case_rad(
    loop_rad_per_m: &[Vec<f64>; FEATURES],
    tolerances: &ManufacturingTolerances,
) -> f64 {
    let n = loop_rad_per_m[0].len();
    (0..n)
        .map(|k| {
            Feature::ALL
                .iter()
                .zip(loop_rad_per_m)
                .map(|(f, s)| s[k].abs() * f.tolerance_m(tolerances))
                .sum::<f64>()
        })
        .fold(0.0, f64::max)
}
