//! Position kinematics of gaitcam's planar linkages: vector loops, their closed forms and Newton solutions.
//!
//! - `slider_crank`: the hip cam's loop (roller follower A on a straight guide, coupler AB, crank HB fixed
//!   to the leg), solved for the cam (theta4 given: r2, theta3 and their derivatives) and the other way for
//!   a given cam (r2 given: theta3, theta4), with explicit assembly branches.
//! - `cam_profile`: a cam as a periodic function r2(psi) of the cam-frame angle (Fourier interpolation of
//!   its samples, or of a CSV table); `cam_forward`: the slider crank driven by a given cam through a
//!   possibly changed linkage, the hip curve theta4(t) it produces (brief section 6).
//! - `four_bar`: the older prototype's four-bar hip drive (Freudenstein's equation, Grashof class).
//! - `newton`: the 2x2 Newton driver both use; `on_branch`: Newton on a loop, then the branch check
//!   (every loop solved from a guess); `error`: the outcomes that are not a pose.
//!
//! All quantities are SI (metres, radians); angles are measured counter-clockwise from the x axis of the
//! ground frame. This module depends only on `crate::core` (tolerances, units, scalars).

pub mod cam_forward;
pub mod cam_profile;
pub mod error;
pub mod four_bar;
pub mod newton;
pub mod on_branch;
pub mod slider_crank;

pub use cam_forward::{
    design_crank_branch, CamGuide, ForwardCurve, ForwardProblem, ForwardSample, ForwardStop,
};
pub use cam_profile::{CamProfile, ProfileError};
pub use error::{AssemblyFailure, ForwardFailure, GeometryError, LoopFailure, SynthesisFailure};
pub use four_bar::{
    FourBar, FourBarBranch, FourBarGuess, FourBarPose, FourBarSolution, GrashofClass,
    RockerErrorStats, TargetComparisonFailure,
};
pub use newton::{
    solve_2x2, NewtonFailure, NewtonFailureReason, NewtonSettings, NewtonSettingsError,
    NewtonSolution,
};
pub use slider_crank::{
    compose_jet, Branch, CrankBranch, ForwardGuess, ForwardPose, ForwardSolution, Jet, LinkBars,
    LoopJet, LoopPose, LoopSolution, SliderCrank, SynthesisGuess, STUDY_FIRST_GUESS,
};

use nalgebra::Vector2;

use crate::core::scalar::Real;
use crate::core::tolerance;

/// Wraps an angle to (-pi, pi], in radians.
/// (Generic in the scalar: the whole turns taken off are constants, so a dual number keeps its
/// derivatives.)
pub fn wrap_angle_rad<T: Real>(angle_rad: T) -> T {
    use std::f64::consts::{PI, TAU};
    let w = angle_rad - TAU * ((angle_rad.value() + PI) / TAU).floor();
    // floor puts w in [-pi, pi); move the closed end to +pi.
    if w.value() <= -PI {
        w + TAU
    } else {
        w
    }
}

/// Golden-section search for the least value of `f` on [a, b], down to an interval of `tol`; returns the
/// interval's middle. For a unimodal `f` this brackets the minimum (Press et al., *Numerical Recipes*,
/// 10.2); the synthesis scans that use it refine their best scan point in the intervals beside it.
pub fn golden_section_min(f: &impl Fn(f64) -> f64, mut a: f64, mut b: f64, tol: f64) -> f64 {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
    let (mut f1, mut f2) = (f(x1), f(x2));
    while b - a > tol {
        if f1 <= f2 {
            (b, x2, f2) = (x2, x1, f1);
            x1 = b - g * (b - a);
            f1 = f(x1);
        } else {
            (a, x1, f1) = (x1, x2, f2);
            x2 = a + g * (b - a);
            f2 = f(x2);
        }
    }
    0.5 * (a + b)
}

/// Transmission angle mu between coupler and crank: the angle between the vectors B - A (coupler, direction
/// theta3) and B - H (crank, direction theta4), mu = |wrap(theta3 - theta4)| in [0, pi].
///
/// It is the interior angle at the pin B of the triangle A B H (for the four-bar, H is the rocker pivot O4
/// and theta4 the rocker angle). mu = 0 or pi is a toggle (coupler and crank collinear: the coupler force
/// has no moment about H); mu = pi/2 transmits best. The usual design rule keeps mu within 40 deg to
/// 140 deg (Norton, *Design of Machinery*, ch. 4, transmission angle); `min(mu, pi - mu)` is the acute form
/// some texts quote.
pub fn transmission_angle_rad<T: Real>(theta3_rad: T, theta4_rad: T) -> T {
    wrap_angle_rad(theta3_rad - theta4_rad).abs()
}

/// 2-D cross product a x b = a_x b_y - a_y b_x (positive when b is counter-clockwise from a).
pub(crate) fn cross(a: &Vector2<f64>, b: &Vector2<f64>) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// Closes a dyad: the point B at distance `from_a_m` from A and `from_p_m` from P, on the side `side`
/// (+1: left of the directed line A -> P, i.e. (P - A) x (B - A) > 0; -1: right).
///
/// Circle-circle intersection with d = |P - A|, e = (P - A) / d, e_perp = e rotated by +90 deg:
/// a = (from_a^2 - from_p^2 + d^2) / (2 d), h = sqrt(from_a^2 - a^2), B = A + a e + side h e_perp.
/// Assembly needs |from_a - from_p| <= d <= from_a + from_p.
pub(crate) fn close_dyad(
    a: &Vector2<f64>,
    p: &Vector2<f64>,
    from_a_m: f64,
    from_p_m: f64,
    side: f64,
) -> Result<Vector2<f64>, AssemblyFailure> {
    let ap = p - a;
    let d = ap.norm();
    check_dyad(d, from_a_m, from_p_m)?;
    let e = ap / d;
    let e_perp = Vector2::new(-e[1], e[0]);
    let along = (from_a_m * from_a_m - from_p_m * from_p_m + d * d) / (2.0 * d);
    let h = (from_a_m * from_a_m - along * along).max(0.0).sqrt();
    Ok(a + e * along + e_perp * (side * h))
}

/// Whether a dyad of links `from_a_m` and `from_p_m` can join two points `distance_m` apart:
/// |from_a - from_p| <= distance <= from_a + from_p (and distance > `tolerance::LENGTH_M`, else the
/// direction of the dyad is undefined). NaN fails as too short.
pub(crate) fn check_dyad(
    distance_m: f64,
    from_a_m: f64,
    from_p_m: f64,
) -> Result<(), AssemblyFailure> {
    let reach = from_a_m + from_p_m;
    let min = (from_a_m - from_p_m).abs();
    if distance_m.is_nan() || distance_m > reach {
        return Err(AssemblyFailure::DyadTooShort {
            distance_m,
            reach_m: reach,
        });
    }
    if distance_m < min || distance_m <= tolerance::LENGTH_M {
        return Err(AssemblyFailure::DyadTooClose {
            distance_m,
            min_m: min,
        });
    }
    Ok(())
}

/// Distance, in metres, between two directions of a link of length `length_m`: the chord
/// |length (e^{i a} - e^{i b})| = 2 length |sin((a - b) / 2)|, which ignores whole turns.
pub(crate) fn chord_m(length_m: f64, a_rad: f64, b_rad: f64) -> f64 {
    2.0 * length_m * (0.5 * (a_rad - b_rad)).sin().abs()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn wrap_angle_range_and_identity() {
        assert_eq!(wrap_angle_rad(PI), PI);
        assert_eq!(wrap_angle_rad(-PI), PI);
        assert!((wrap_angle_rad(3.0 * PI) - PI).abs() < 1e-15);
        assert!((wrap_angle_rad(0.5 + 4.0 * PI) - 0.5).abs() < 1e-14);
        assert!((wrap_angle_rad(-0.5 - 6.0 * PI) + 0.5).abs() < 1e-14);
        assert_eq!(wrap_angle_rad(0.0), 0.0);
    }

    #[test]
    fn dyad_3_4_5_triangle() {
        // A = (0, 0), P = (5, 0), |AB| = 3, |PB| = 4: B = (9/5, +-12/5).
        let a = Vector2::new(0.0, 0.0);
        let p = Vector2::new(5.0, 0.0);
        let left = close_dyad(&a, &p, 3.0, 4.0, 1.0).unwrap();
        let right = close_dyad(&a, &p, 3.0, 4.0, -1.0).unwrap();
        assert!((left - Vector2::new(1.8, 2.4)).norm() < 1e-15);
        assert!((right - Vector2::new(1.8, -2.4)).norm() < 1e-15);
        assert!(cross(&(p - a), &(left - a)) > 0.0);
    }

    #[test]
    fn dyad_failures_carry_numbers() {
        let a = Vector2::new(0.0, 0.0);
        let far = close_dyad(&a, &Vector2::new(8.0, 0.0), 3.0, 4.0, 1.0).unwrap_err();
        assert_eq!(
            far,
            AssemblyFailure::DyadTooShort {
                distance_m: 8.0,
                reach_m: 7.0
            }
        );
        let near = close_dyad(&a, &Vector2::new(0.5, 0.0), 3.0, 4.0, 1.0).unwrap_err();
        assert_eq!(
            near,
            AssemblyFailure::DyadTooClose {
                distance_m: 0.5,
                min_m: 1.0
            }
        );
        assert!(near.to_string().contains(
            "the pivots are 500.0 mm too close (distance 500.0 mm < |coupler - crank| = 1000.0 mm)"
        ));
        assert!(far
            .to_string()
            .contains("coupler + crank are 1000.0 mm short of the pivot distance"));
    }
}
