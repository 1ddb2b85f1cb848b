//! The worst-case corner analysis: every dimension at one end of its band, all 2^k corners of the k
//! features whose tolerance is not zero (k <= 8, at most 256 machines per leg). For a response linear
//! in the deviations the extremes over the box of tolerances lie at corners, so the corners bound
//! the Monte Carlo (docs/tolerance.md, "Worst case").

use rayon::prelude::*;
use serde::Serialize;

use super::as_built::{Deviations, Feature, LegCam, Pose, FEATURES};
use super::monte_carlo::{curve_error, heel_strike_error, CurveError};
use crate::design::ManufacturingTolerances;
use crate::math::kinematics::SliderCrank;

/// Every corner's deviations: bit i of the corner number is the sign of the i-th toleranced feature
/// (0: -T, 1: +T), in the order of `Feature::ALL`.
pub fn corners(tolerances: &ManufacturingTolerances) -> Vec<Deviations> {
    let active: Vec<Feature> = Feature::ALL
        .into_iter()
        .filter(|f| f.tolerance_m(tolerances) > 0.0)
        .collect();
    (0..1usize << active.len())
        .map(|mask| {
            let mut d = [0.0; FEATURES];
            for (bit, f) in active.iter().enumerate() {
                let t = f.tolerance_m(tolerances);
                d[*f as usize] = if mask >> bit & 1 == 1 { t } else { -t };
            }
            d
        })
        .collect()
}

/// One corner, by its deviations.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Corner {
    /// (feature, deviation in metres) of every toleranced feature.
    pub deviations_m: Vec<(Feature, f64)>,
}

impl Corner {
    fn of(d: &Deviations) -> Self {
        Corner {
            deviations_m: Feature::ALL
                .iter()
                .zip(d)
                .filter(|(_, x)| **x != 0.0)
                .map(|(f, x)| (*f, *x))
                .collect(),
        }
    }
}

/// The corners' hip curves of one leg: per-point envelope and the worst corner.
#[derive(Debug, Clone, PartialEq)]
pub struct CornerCurves {
    /// Corners evaluated.
    pub corners: usize,
    /// Corners whose machine does not run.
    pub failed: usize,
    /// Smallest error over the corners at each stride fraction, in radians.
    pub error_min_rad: Vec<f64>,
    /// Largest error over the corners at each stride fraction, in radians.
    pub error_max_rad: Vec<f64>,
    /// Largest peak |error|, in radians, and its corner.
    pub peak_rad: f64,
    /// The corner of that peak.
    pub worst: Corner,
    /// Largest peak |pressure angle| over the corners, in radians.
    pub pressure_angle_peak_rad: f64,
}

/// Runs every corner of one leg over the stride.
pub fn corner_curves(
    cam: &LegCam,
    linkage: &SliderCrank,
    nominal: &[Pose],
    ts: &[f64],
    tolerances: &ManufacturingTolerances,
) -> CornerCurves {
    let all = corners(tolerances);
    let results: Vec<Option<CurveError>> = all
        .par_iter()
        .map(|d| curve_error(cam, linkage, nominal, ts, d).ok())
        .collect();
    let n = ts.len();
    let mut out = CornerCurves {
        corners: all.len(),
        failed: 0,
        error_min_rad: vec![0.0; n],
        error_max_rad: vec![0.0; n],
        peak_rad: 0.0,
        worst: Corner::of(&[0.0; FEATURES]),
        pressure_angle_peak_rad: 0.0,
    };
    for (d, r) in all.iter().zip(&results) {
        let Some(c) = r else {
            out.failed += 1;
            continue;
        };
        for (k, &e) in c.errors_rad.iter().enumerate() {
            out.error_min_rad[k] = out.error_min_rad[k].min(e);
            out.error_max_rad[k] = out.error_max_rad[k].max(e);
        }
        let (p, _) = c.peak();
        if p > out.peak_rad {
            out.peak_rad = p;
            out.worst = Corner::of(d);
        }
        out.pressure_angle_peak_rad = out.pressure_angle_peak_rad.max(c.pressure_angle_peak_rad);
    }
    out
}

/// (smallest, largest) hip error at t = 0 over one leg's corners, in radians, and the corners that
/// do not run.
pub fn heel_strike_extremes(
    cam: &LegCam,
    linkage: &SliderCrank,
    nominal_at_zero: &Pose,
    tolerances: &ManufacturingTolerances,
) -> ((f64, f64), usize) {
    let mut failed = 0;
    let mut lo_hi = (0.0f64, 0.0f64);
    for d in corners(tolerances) {
        match heel_strike_error(cam, linkage, nominal_at_zero, &d) {
            Ok(e) => lo_hi = (lo_hi.0.min(e), lo_hi.1.max(e)),
            Err(_) => failed += 1,
        }
    }
    (lo_hi, failed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corners_are_every_sign_pattern_of_the_active_features() {
        let mut t = ManufacturingTolerances::default();
        assert_eq!(corners(&t).len(), 256);
        t.r1_m = 0.0;
        t.hip_pivot_x_m = 0.0;
        let c = corners(&t);
        assert_eq!(c.len(), 64);
        assert!(c.iter().all(|d| d[0] == 0.0 && d[3] == 0.0));
        assert!(c.iter().all(|d| d[2].abs() == t.r4_m));
        let distinct: std::collections::HashSet<Vec<u64>> = c
            .iter()
            .map(|d| d.iter().map(|x| x.to_bits()).collect())
            .collect();
        assert_eq!(distinct.len(), 64);
        let none = ManufacturingTolerances::from_values_m([0.0; 9], Vec::new());
        assert_eq!(corners(&none), vec![[0.0; FEATURES]]);
    }
}
