//! Test helpers of the slider crank's tests: the study's reference design, a test hip trajectory, random
//! feasible geometries and finite-difference checks.

use std::f64::consts::PI;

use proptest::prelude::*;

use super::{Branch, Jet, SliderCrank};
use crate::math::kinematics::wrap_angle_rad;

/// One inch in metres (exact by definition).
pub(super) const IN: f64 = crate::core::units::INCH_M;

/// The study's final hip cam (brief section 3).
pub(super) fn reference(branch: Branch) -> SliderCrank {
    SliderCrank {
        r1_m: 5.0 * IN,
        r3_m: 3.7 * IN,
        r4_m: 2.6 * IN,
        theta1_rad: -PI / 2.0,
        theta2_rad: -PI / 2.0,
        guide_offset_m: 0.0,
        branch,
    }
}

/// The test hip trajectory theta4(t) = 0.1 + 0.25 sin(2 pi t) + 0.05 cos(6 pi t) rad and its
/// derivatives in t.
pub(super) fn theta4_jet(t: f64) -> Jet {
    let (w1, w3) = (2.0 * PI, 6.0 * PI);
    let (s1, c1) = (w1 * t).sin_cos();
    let (s3, c3) = (w3 * t).sin_cos();
    [
        0.1 + 0.25 * s1 + 0.05 * c3,
        0.25 * w1 * c1 - 0.05 * w3 * s3,
        -0.25 * w1 * w1 * s1 - 0.05 * w3 * w3 * c3,
        -0.25 * w1.powi(3) * c1 + 0.05 * w3.powi(3) * s3,
    ]
}

/// 101 samples t = i / 100 of the test trajectory.
pub(super) fn theta4_cycle() -> Vec<f64> {
    (0..=100).map(|i| theta4_jet(i as f64 / 100.0)[0]).collect()
}

pub(super) fn branch_strategy() -> impl Strategy<Value = Branch> {
    prop_oneof![Just(Branch::Outward), Just(Branch::Inward)]
}

/// Random geometries with r1, r3, r4 in 0.02..0.2 m, any theta1, theta2, |e| < 0.01 m, and a theta4
/// at which the loop assembles with margin (|c| <= 0.9 r3).
pub(super) fn feasible_case() -> impl Strategy<Value = (SliderCrank, f64)> {
    (
        (0.02..0.2f64, 0.02..0.2f64, 0.02..0.2f64),
        (-PI..PI, -PI..PI, -0.01..0.01f64),
        (-1.0..1.0f64, any::<bool>(), branch_strategy()),
    )
        .prop_filter_map(
            "the loop must assemble",
            |((r1, r3, r4), (theta1, theta2, e), (k, mirror, branch))| {
                let sc = SliderCrank {
                    r1_m: r1,
                    r3_m: r3,
                    r4_m: r4,
                    theta1_rad: theta1,
                    theta2_rad: theta2,
                    guide_offset_m: e,
                    branch,
                };
                // Aim c at k * 0.9 r3 and solve sin(theta4 - theta2) for it.
                let sin_d = (k * 0.9 * r3 - r1 * (theta1 - theta2).sin() + e) / r4;
                if sin_d.abs() > 1.0 {
                    return None;
                }
                let d = if mirror {
                    PI - sin_d.asin()
                } else {
                    sin_d.asin()
                };
                Some((sc, wrap_angle_rad(theta2 + d)))
            },
        )
}

pub(super) fn lo_hi(v: &[f64]) -> (f64, f64) {
    (
        v.iter().cloned().fold(f64::MAX, f64::min),
        v.iter().cloned().fold(f64::MIN, f64::max),
    )
}

/// Central difference (f(x + h) - f(x - h)) / (2 h).
pub(super) fn central(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
    (f(x + h) - f(x - h)) / (2.0 * h)
}

pub(super) fn assert_fd(
    fd: f64,
    analytic: f64,
    scale: f64,
    what: &str,
) -> Result<(), TestCaseError> {
    prop_assert!(
        (fd - analytic).abs() <= 1e-6 * (scale + analytic.abs()),
        "{what}: finite difference {fd}, analytic {analytic}"
    );
    Ok(())
}
