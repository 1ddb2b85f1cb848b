//! The seeded Monte Carlo over as-built machines (docs/tolerance.md, "Sampling").
//!
//! Sample i draws its deviations from its own generator, ChaCha12 (`rand_chacha::ChaCha12Rng`, a
//! stream its crate keeps fixed, unlike rand's `StdRng`) keyed by (seed, i): the draws do not depend
//! on the order or the thread the samples run in, so any thread count gives the same bytes. Every
//! sample draws the same 17 numbers u in [0, 1) in the same order (right leg's 8 features, left leg's
//! 8, the guide clearance), and a tolerance T maps u to T (2 u - 1), uniform over the band (0 when
//! T = 0), the clearance C to C u: changing one tolerance changes no other draw.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha12Rng;
use serde::Serialize;

use super::as_built::{AsBuilt, AsBuiltStop, Deviations, Feature, LegCam, Pose, FEATURES};
use crate::core::legs::Leg;
use crate::design::ManufacturingTolerances;
use crate::math::kinematics::{wrap_angle_rad, SliderCrank};

/// The generator of sample `index` of a study seeded with `seed`.
pub fn sample_rng(seed: u64, index: usize) -> ChaCha12Rng {
    let mut key = [0u8; 32];
    key[..8].copy_from_slice(&seed.to_le_bytes());
    key[8..16].copy_from_slice(&(index as u64).to_le_bytes());
    ChaCha12Rng::from_seed(key)
}

/// One sample's draws: each leg's deviations (right, left) and the guide clearance, in metres.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Draws {
    /// Right leg's deviations, in the order of `Feature::ALL`, in metres.
    pub right_m: Deviations,
    /// Left leg's deviations, in metres.
    pub left_m: Deviations,
    /// The study leg's follower clearance in its guide, in metres.
    pub guide_clearance_m: f64,
}

impl Draws {
    /// The draws of sample `index` (module doc).
    pub fn of(tolerances: &ManufacturingTolerances, seed: u64, index: usize) -> Self {
        let mut rng = sample_rng(seed, index);
        let mut leg = || {
            let mut d = [0.0; FEATURES];
            for (x, f) in d.iter_mut().zip(Feature::ALL) {
                let u: f64 = rng.random();
                let t = f.tolerance_m(tolerances);
                *x = if t == 0.0 { 0.0 } else { t * (2.0 * u - 1.0) };
            }
            d
        };
        let right_m = leg();
        let left_m = leg();
        let u: f64 = rng.random();
        Draws {
            right_m,
            left_m,
            guide_clearance_m: tolerances.guide_clearance_m * u,
        }
    }

    /// The deviations of one leg.
    pub fn leg(&self, leg: Leg) -> &Deviations {
        match leg {
            Leg::Right => &self.right_m,
            Leg::Left => &self.left_m,
        }
    }
}

/// A machine's hip curve against the nominal: hip-angle errors at the stride fractions and the peak
/// pressure angle.
#[derive(Debug, Clone, PartialEq)]
pub struct CurveError {
    /// theta4_built - theta4_nominal at each stride fraction, in radians (wrapped to (-pi, pi]).
    pub errors_rad: Vec<f64>,
    /// Largest |pressure angle| over the stride, in radians.
    pub pressure_angle_peak_rad: f64,
}

impl CurveError {
    /// (largest |error|, the index of its stride fraction).
    pub fn peak(&self) -> (f64, usize) {
        super::statistics::peak_abs(&self.errors_rad)
    }
}

/// The hip curve of `deviations` on `cam` at `ts` against the nominal poses there.
pub fn curve_error(
    cam: &LegCam,
    nominal_linkage: &SliderCrank,
    nominal: &[Pose],
    ts: &[f64],
    deviations: &Deviations,
) -> Result<CurveError, AsBuiltStop> {
    let built = AsBuilt::new(nominal_linkage, deviations);
    let mut errors_rad = Vec::with_capacity(ts.len());
    let mut pressure_angle_peak_rad: f64 = 0.0;
    for (&t, n) in ts.iter().zip(nominal) {
        let pose = cam.pose(&built, t)?;
        errors_rad.push(wrap_angle_rad(pose.theta4_rad - n.theta4_rad));
        pressure_angle_peak_rad = pressure_angle_peak_rad.max(pose.pressure_angle_rad.abs());
    }
    Ok(CurveError {
        errors_rad,
        pressure_angle_peak_rad,
    })
}

/// theta4_built - theta4_nominal at t = 0 of one machine, in radians (the step length's instant).
pub fn heel_strike_error(
    cam: &LegCam,
    nominal_linkage: &SliderCrank,
    nominal_at_zero: &Pose,
    deviations: &Deviations,
) -> Result<f64, AsBuiltStop> {
    let pose = cam.pose(&AsBuilt::new(nominal_linkage, deviations), 0.0)?;
    Ok(wrap_angle_rad(pose.theta4_rad - nominal_at_zero.theta4_rad))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_depend_on_seed_and_index_only_and_stay_in_the_bands() {
        let t = ManufacturingTolerances::default();
        let a = Draws::of(&t, 7, 123);
        assert_eq!(a, Draws::of(&t, 7, 123));
        assert_ne!(a, Draws::of(&t, 7, 124));
        assert_ne!(a, Draws::of(&t, 8, 123));
        for i in 0..200 {
            let d = Draws::of(&t, 7, i);
            for leg in Leg::BOTH {
                for (x, f) in d.leg(leg).iter().zip(Feature::ALL) {
                    assert!(x.abs() <= f.tolerance_m(&t), "{f:?} {x}");
                }
            }
            assert!((0.0..=t.guide_clearance_m).contains(&d.guide_clearance_m));
        }
        // A zero tolerance draws zero and leaves the other draws as they were.
        let mut z = t.clone();
        z.r3_m = 0.0;
        let b = Draws::of(&z, 7, 123);
        assert_eq!(b.right_m[1], 0.0);
        assert_eq!(b.right_m[2], a.right_m[2]);
        assert_eq!(b.guide_clearance_m, a.guide_clearance_m);
    }
}
