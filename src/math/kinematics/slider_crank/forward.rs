//! The forward solve for a given cam (r2 given: theta3 and theta4, brief section 6): the crank branch of a
//! synthesis pose, the closed form (circle-circle, `CrankBranch`), Newton, and a cycle of follower positions.

use nalgebra::{Matrix2, Vector2};
use serde::Serialize;

use super::{CrankBranch, LoopPose, SliderCrank};
use crate::math::kinematics::error::{AssemblyFailure, ForwardFailure, LoopFailure};
use crate::math::kinematics::newton::NewtonSettings;
use crate::math::kinematics::on_branch::newton_on_branch;
use crate::math::kinematics::{chord_m, close_dyad, cross, wrap_angle_rad};

/// A forward pose (r2 given): coupler and crank angles.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ForwardPose {
    /// Coupler angle theta3, in (-pi, pi], in radians.
    pub theta3_rad: f64,
    /// Crank angle theta4, in (-pi, pi], in radians.
    pub theta4_rad: f64,
}

/// Starting point of a forward Newton iteration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ForwardGuess {
    /// Coupler angle theta3, in radians.
    pub theta3_rad: f64,
    /// Crank angle theta4, in radians.
    pub theta4_rad: f64,
}

/// A forward pose found by Newton.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ForwardSolution {
    /// Coupler angle theta3, in radians (in (-pi, pi] for a single solve; continuous along a cycle).
    pub theta3_rad: f64,
    /// Crank angle theta4, in radians (in (-pi, pi] for a single solve; continuous along a cycle).
    pub theta4_rad: f64,
    /// Newton steps taken.
    pub iterations: u32,
    /// Largest loop residual component at the solution, in metres.
    pub residual_m: f64,
}

impl SliderCrank {
    /// The forward branch that reproduces a synthesis pose: `Left` when (H - A) x (B - A) >= 0 with
    /// A = r2 u + e n and B = H + r4 e^{i theta4}, else `Right`. (At a toggle, cross = 0, both coincide.)
    pub fn crank_branch(&self, pose: &LoopPose) -> CrankBranch {
        let a = self.roller_m(pose.r2_m);
        let h = self.hip_pivot_m();
        let b = self.pin_m(pose.theta4_rad);
        if cross(&(h - a), &(b - a)) >= 0.0 {
            CrankBranch::Left
        } else {
            CrankBranch::Right
        }
    }

    /// Closed-form forward solve: theta3 and theta4 for a known follower position r2, on `branch`.
    ///
    /// A = r2 u + e n is known; B lies on the circle of radius r3 about A and of radius r4 about H.
    /// With d = |H - A|, w = (H - A)/d and w_perp = w turned by +90 deg:
    /// a = (r3^2 - r4^2 + d^2) / (2 d), h = sqrt(r3^2 - a^2), B = A + a w + sign h w_perp (sign +1 `Left`);
    /// theta3 = arg(B - A), theta4 = arg(B - H). No assembly when d > r3 + r4 or d < |r3 - r4|.
    pub fn forward_closed_form(
        &self,
        r2_m: f64,
        branch: CrankBranch,
    ) -> Result<ForwardPose, AssemblyFailure> {
        let a = self.roller_m(r2_m);
        let h = self.hip_pivot_m();
        let b = close_dyad(&a, &h, self.r3_m, self.r4_m, branch.sign())?;
        let ab = b - a;
        let hb = b - h;
        Ok(ForwardPose {
            theta3_rad: ab[1].atan2(ab[0]),
            theta4_rad: hb[1].atan2(hb[0]),
        })
    }

    /// Distance in metres between two forward poses: the larger of the coupler and crank chords.
    fn forward_distance_m(&self, a: (f64, f64), b: (f64, f64)) -> f64 {
        chord_m(self.r3_m, a.0, b.0).max(chord_m(self.r4_m, a.1, b.1))
    }

    /// Newton on the loop for (theta3, theta4), then the branch check (`on_branch::newton_on_branch`).
    /// Returns the angles as iterated.
    fn forward_newton_raw(
        &self,
        r2_m: f64,
        guess: ForwardGuess,
        branch: CrankBranch,
        settings: &NewtonSettings,
    ) -> Result<ForwardSolution, LoopFailure<CrankBranch>> {
        let (r3, r4) = (self.r3_m, self.r4_m);
        let sol = newton_on_branch(
            branch,
            |b| self.forward_closed_form(r2_m, b),
            |x| self.loop_residual_m(r2_m, x[0], x[1]),
            |x| {
                let (s3, c3) = x[0].sin_cos();
                let (s4, c4) = x[1].sin_cos();
                Matrix2::new(-r3 * s3, r4 * s4, r3 * c3, -r4 * c4)
            },
            Vector2::new(guess.theta3_rad, guess.theta4_rad),
            settings,
            |x, p| self.forward_distance_m((x[0], x[1]), (p.theta3_rad, p.theta4_rad)),
        )?;
        Ok(ForwardSolution {
            theta3_rad: sol.x[0],
            theta4_rad: sol.x[1],
            iterations: sol.iterations,
            residual_m: sol.residual_norm,
        })
    }

    /// Newton forward solve of one pose: (theta3, theta4) for a known follower position r2, from `guess`.
    ///
    /// Residual as in `solve_newton`; Jacobian with respect to (theta3, theta4):
    /// [[-r3 sin theta3, r4 sin theta4], [r3 cos theta3, -r4 cos theta4]], det = r3 r4 sin(theta3 - theta4),
    /// singular when coupler and crank are collinear (transmission angle 0 or pi). After convergence the pose
    /// is compared with `forward_closed_form` on `branch` (off by more than `tolerance::BRANCH_MATCH_M` in
    /// either link's chord is `OffBranch`); the assembly condition is checked first. Angles are returned in
    /// (-pi, pi].
    pub fn forward_newton(
        &self,
        r2_m: f64,
        guess: ForwardGuess,
        branch: CrankBranch,
        settings: &NewtonSettings,
    ) -> Result<ForwardSolution, LoopFailure<CrankBranch>> {
        let mut sol = self.forward_newton_raw(r2_m, guess, branch, settings)?;
        sol.theta3_rad = wrap_angle_rad(sol.theta3_rad);
        sol.theta4_rad = wrap_angle_rad(sol.theta4_rad);
        Ok(sol)
    }

    /// Newton forward solve over a cycle of follower positions, warm-started from sample to sample.
    ///
    /// The hip-angle curve a given cam produces (brief section 6: the same cam with a changed link).
    /// Angles of sample 0 are in (-pi, pi], continuous (unwrapped) after that; the first failing sample
    /// stops the cycle with a `ForwardFailure`.
    pub fn forward_cycle(
        &self,
        r2_samples: &[f64],
        guess: ForwardGuess,
        branch: CrankBranch,
        settings: &NewtonSettings,
    ) -> Result<Vec<ForwardSolution>, ForwardFailure> {
        let mut out: Vec<ForwardSolution> = Vec::with_capacity(r2_samples.len());
        let mut guess = guess;
        for (i, &r2) in r2_samples.iter().enumerate() {
            let mut sol = self
                .forward_newton_raw(r2, guess, branch, settings)
                .map_err(|condition| ForwardFailure {
                    sample_index: i,
                    r2_m: r2,
                    iterations: condition.iterations(),
                    residual_m: condition.residual_m(),
                    condition,
                })?;
            match out.last() {
                None => {
                    sol.theta3_rad = wrap_angle_rad(sol.theta3_rad);
                    sol.theta4_rad = wrap_angle_rad(sol.theta4_rad);
                }
                Some(prev) => {
                    sol.theta3_rad =
                        prev.theta3_rad + wrap_angle_rad(sol.theta3_rad - prev.theta3_rad);
                    sol.theta4_rad =
                        prev.theta4_rad + wrap_angle_rad(sol.theta4_rad - prev.theta4_rad);
                }
            }
            guess = ForwardGuess {
                theta3_rad: sol.theta3_rad,
                theta4_rad: sol.theta4_rad,
            };
            out.push(sol);
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::kinematics::slider_crank::test_support::*;
    use crate::math::kinematics::slider_crank::{Branch, STUDY_FIRST_GUESS};
    use proptest::prelude::*;

    #[test]
    fn reference_cycle_synthesis_and_forward_round_trip() {
        let sc = reference(Branch::Outward);
        let s = NewtonSettings::default();
        let theta4 = theta4_cycle();
        let synth = sc.synthesize_cycle(&theta4, STUDY_FIRST_GUESS, &s).unwrap();
        assert_eq!(synth.len(), 101);
        for (sol, &th4) in synth.iter().zip(&theta4) {
            let cf = sc.closed_form(th4).unwrap();
            assert!((sol.r2_m - cf.r2_m).abs() < 1e-12);
            assert!(wrap_angle_rad(sol.theta3_rad - cf.theta3_rad).abs() < 1e-12);
            assert!(sol.iterations <= 5 && sol.residual_m <= s.residual_tol_m);
        }
        // Warm-started samples need 2 or 3 steps.
        assert!(synth[1..].iter().all(|x| x.iterations <= 3));
        // Reference ranges over this trajectory (pinned from this computation).
        let r2: Vec<f64> = synth.iter().map(|x| x.r2_m).collect();
        let th3: Vec<f64> = synth.iter().map(|x| x.theta3_rad).collect();
        let (r2_lo, r2_hi) = lo_hi(&r2);
        let (th3_lo, th3_hi) = lo_hi(&th3);
        assert!((r2_lo - 0.031441).abs() < 1e-6 && (r2_hi - 0.070825).abs() < 1e-6);
        assert!((th3_lo + 0.859205).abs() < 1e-6 && (th3_hi + 0.791608).abs() < 1e-6);

        // The forward solve on the synthesis pose's crank branch returns theta4.
        let branch = sc.crank_branch(&sc.closed_form(theta4[0]).unwrap());
        assert_eq!(branch, CrankBranch::Left);
        let guess = ForwardGuess {
            theta3_rad: synth[0].theta3_rad + 0.05,
            theta4_rad: theta4[0] - 0.05,
        };
        let fwd = sc.forward_cycle(&r2, guess, branch, &s).unwrap();
        for ((f, &th4), sy) in fwd.iter().zip(&theta4).zip(&synth) {
            assert!((f.theta4_rad - th4).abs() < 1e-9, "{f:?} vs {th4}");
            assert!((f.theta3_rad - sy.theta3_rad).abs() < 1e-9);
            let cf = sc.forward_closed_form(sy.r2_m, branch).unwrap();
            assert!((cf.theta4_rad - th4).abs() < 1e-9);
        }
        // The other crank branch is a different pose, and asking for it from this guess is off-branch.
        let other = sc
            .forward_newton(r2[0], guess, branch.other(), &s)
            .unwrap_err();
        assert!(matches!(
            other,
            LoopFailure::OffBranch {
                found: Some(CrankBranch::Left),
                ..
            }
        ));
    }

    /// Brief section 6: with the same cam, a shorter crank r4 lowers the hip curve and widens its range, a
    /// longer one raises it and narrows it (the study's finding for the moved coupler-crank joint).
    #[test]
    fn changed_crank_length_shifts_hip_curve_as_in_the_study() {
        let sc = reference(Branch::Outward);
        let s = NewtonSettings::default();
        let theta4 = theta4_cycle();
        let r2: Vec<f64> = theta4
            .iter()
            .map(|&t| sc.closed_form(t).unwrap().r2_m)
            .collect();
        let (lo0, hi0) = lo_hi(&theta4);
        let guess = ForwardGuess {
            theta3_rad: -0.8,
            theta4_rad: theta4[0],
        };
        for dr4_m in [-0.005, -0.002, 0.002, 0.005] {
            let changed = SliderCrank {
                r4_m: sc.r4_m + dr4_m,
                ..sc
            };
            let th: Vec<f64> = changed
                .forward_cycle(&r2, guess, CrankBranch::Left, &s)
                .unwrap()
                .iter()
                .map(|x| x.theta4_rad)
                .collect();
            let (lo, hi) = lo_hi(&th);
            if dr4_m < 0.0 {
                assert!(th[0] < theta4[0] && hi - lo > hi0 - lo0, "dr4 = {dr4_m}");
            } else {
                assert!(th[0] > theta4[0] && hi - lo < hi0 - lo0, "dr4 = {dr4_m}");
            }
        }
    }

    proptest! {
        #[test]
        fn forward_of_synthesis_returns_theta4((sc, theta4) in feasible_case(), dth in -1.0..1.0f64) {
            let pose = sc.closed_form(theta4).unwrap();
            let branch = sc.crank_branch(&pose);
            let cf = sc.forward_closed_form(pose.r2_m, branch).unwrap();
            prop_assert!(wrap_angle_rad(cf.theta4_rad - theta4).abs() < 1e-9, "{:?} vs {}", cf, theta4);
            prop_assert!(wrap_angle_rad(cf.theta3_rad - pose.theta3_rad).abs() < 1e-9);
            let guess = ForwardGuess {
                theta3_rad: pose.theta3_rad + 0.02 * dth,
                theta4_rad: theta4 - 0.02 * dth,
            };
            let s = NewtonSettings::default();
            // Near a toggle (coupler and crank nearly collinear) Newton may legitimately report a
            // singular Jacobian; otherwise it must land on the closed form.
            if pose.transmission_angle_rad().sin() > 0.1 {
                let sol = sc.forward_newton(pose.r2_m, guess, branch, &s).unwrap();
                prop_assert!(wrap_angle_rad(sol.theta4_rad - theta4).abs() < 1e-9);
            }
        }
    }
}
