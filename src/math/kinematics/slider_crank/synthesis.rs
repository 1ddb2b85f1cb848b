//! Newton synthesis as in the design study (brief section 3): one pose from a guess, checked against the
//! closed form of the design's branch, and a cycle of poses warm-started from sample to sample.

use std::f64::consts::PI;

use nalgebra::{Matrix2, Vector2};
use serde::Serialize;

use super::{Branch, SliderCrank, SynthesisCycle};
use crate::math::kinematics::error::{LoopFailure, SynthesisFailure};
use crate::math::kinematics::newton::NewtonSettings;
use crate::math::kinematics::on_branch::newton_on_branch;
use crate::math::kinematics::{chord_m, wrap_angle_rad};

/// Starting point of a synthesis Newton iteration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SynthesisGuess {
    /// Follower position r2, in metres.
    pub r2_m: f64,
    /// Coupler angle theta3, in radians.
    pub theta3_rad: f64,
}

/// The design study's first guess (brief section 3): r2 = 1 in (0.0254 m exactly), theta3 = 150 deg.
pub const STUDY_FIRST_GUESS: SynthesisGuess = SynthesisGuess {
    r2_m: crate::core::units::INCH_M,
    theta3_rad: 150.0 * PI / 180.0,
};

/// A synthesis pose found by Newton.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LoopSolution {
    /// Follower position r2, in metres.
    pub r2_m: f64,
    /// Coupler angle theta3, in radians (in (-pi, pi] for a single solve; continuous along a cycle).
    pub theta3_rad: f64,
    /// Newton steps taken.
    pub iterations: u32,
    /// Largest loop residual component at the solution, in metres.
    pub residual_m: f64,
}

impl SliderCrank {
    /// Distance in metres between two synthesis poses: max(|r2_a - r2_b|, chord of the coupler
    /// 2 r3 |sin((theta3_a - theta3_b) / 2)|); whole turns of theta3 do not count.
    fn synthesis_distance_m(&self, r2_a: f64, theta3_a: f64, r2_b: f64, theta3_b: f64) -> f64 {
        (r2_a - r2_b)
            .abs()
            .max(chord_m(self.r3_m, theta3_a, theta3_b))
    }

    /// Newton on the loop for (r2, theta3), then the branch check (`on_branch::newton_on_branch`).
    /// Returns theta3 as iterated (unwrapped).
    pub(super) fn synthesis_newton(
        &self,
        theta4_rad: f64,
        guess: SynthesisGuess,
        settings: &NewtonSettings,
    ) -> Result<LoopSolution, LoopFailure<Branch>> {
        let (c2, s2) = (self.theta2_rad.cos(), self.theta2_rad.sin());
        let r3 = self.r3_m;
        let sol = newton_on_branch(
            self.branch,
            |b| self.closed_form_on(theta4_rad, b),
            |x| self.loop_residual_m(x[0], x[1], theta4_rad),
            |x| Matrix2::new(c2, -r3 * x[1].sin(), s2, r3 * x[1].cos()),
            Vector2::new(guess.r2_m, guess.theta3_rad),
            settings,
            |x, p| self.synthesis_distance_m(x[0], x[1], p.r2_m, p.theta3_rad),
        )?;
        Ok(LoopSolution {
            r2_m: sol.x[0],
            theta3_rad: sol.x[1],
            iterations: sol.iterations,
            residual_m: sol.residual_norm,
        })
    }

    /// Newton synthesis of one pose: (r2, theta3) for the crank angle theta4, from `guess`.
    ///
    /// Residual F = r2 u + e n + r3 e^{i theta3} - r4 e^{i theta4} - r1 e^{i theta1}; Jacobian with respect to
    /// (r2, theta3): [[cos theta2, -r3 sin theta3], [sin theta2, r3 cos theta3]] (the offset e n is constant),
    /// det = r3 cos(theta3 - theta2), singular with the coupler perpendicular to the guide. After
    /// convergence the pose is compared with the closed form of the design's branch: more than
    /// `tolerance::BRANCH_MATCH_M` away (`synthesis_distance_m`) is `LoopFailure::OffBranch`. The assembly
    /// condition is checked first, so an impossible pose reports `NoAssembly` with its numbers rather than a
    /// Newton failure. theta3 is returned in (-pi, pi].
    pub fn solve_newton(
        &self,
        theta4_rad: f64,
        guess: SynthesisGuess,
        settings: &NewtonSettings,
    ) -> Result<LoopSolution, LoopFailure<Branch>> {
        let mut sol = self.synthesis_newton(theta4_rad, guess, settings)?;
        sol.theta3_rad = wrap_angle_rad(sol.theta3_rad);
        Ok(sol)
    }

    /// Newton synthesis over a cycle of crank angles, warm-started from sample to sample.
    ///
    /// Sample 0 starts from `first_guess`, each later sample from the previous solution (the design
    /// study's scheme). theta3 of sample 0 is in (-pi, pi] and continuous (unwrapped) after that. The first
    /// sample that fails stops the cycle with a `SynthesisFailure` naming it. Each sample is one
    /// `SynthesisCycle::solve`.
    pub fn synthesize_cycle(
        &self,
        theta4_samples: &[f64],
        first_guess: SynthesisGuess,
        settings: &NewtonSettings,
    ) -> Result<Vec<LoopSolution>, SynthesisFailure> {
        let mut cycle = SynthesisCycle::new(self, first_guess, settings);
        theta4_samples
            .iter()
            .map(|&theta4| cycle.solve(theta4).map(|s| s.solution))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::kinematics::error::AssemblyFailure;
    use crate::math::kinematics::newton::NewtonFailureReason;
    use crate::math::kinematics::slider_crank::test_support::*;
    use crate::math::kinematics::slider_crank::CrankBranch;
    use proptest::prelude::*;

    #[test]
    fn impossible_geometry_reports_its_numbers() {
        // r4 = 5 in > r3 = 3.7 in: at theta4 = 0, c = r4 cos 0 = 0.1270 m > r3 = 0.0940 m.
        let sc = SliderCrank {
            r4_m: 5.0 * IN,
            ..reference(Branch::Outward)
        };
        let e = sc.closed_form(0.0).unwrap_err();
        assert_eq!(
            e,
            AssemblyFailure::PinBeyondCoupler {
                c_abs_m: 5.0 * IN,
                r3_m: 3.7 * IN
            }
        );
        assert!(
            e.to_string()
                .contains("r3 is 33.0 mm short (the crank pin is |c| = 127.0 mm from the guide, r3 = 94.0 mm)"),
            "{e}"
        );
        // Newton reports the same condition rather than a bare non-convergence.
        let n = sc
            .solve_newton(0.0, STUDY_FIRST_GUESS, &NewtonSettings::default())
            .unwrap_err();
        assert_eq!(n, LoopFailure::NoAssembly(e));
        // Forward: r2 = -5 in puts A 5 in above O, |AH| = 10 in > r3 + r4 = 6.3 in.
        let f = reference(Branch::Outward)
            .forward_closed_form(-5.0 * IN, CrankBranch::Left)
            .unwrap_err();
        assert_eq!(
            f,
            AssemblyFailure::DyadTooShort {
                distance_m: 10.0 * IN,
                reach_m: 6.3 * IN
            }
        );
        assert!(
            f.to_string().contains(
                "coupler + crank are 94.0 mm short of the pivot distance (254.0 mm > 160.0 mm)"
            ),
            "{f}"
        );
    }

    /// Regression (found by the Newton-against-closed-form property test): a small coupler (r3 = 0.02 m)
    /// with cos(theta3 - theta2) = 0.54 stopped at a residual of 1.3e-14 m, which left theta3 1.2e-12 rad
    /// off the closed form. The driver's polishing step now brings it to round-off.
    #[test]
    fn newton_on_small_coupler_reaches_closed_form_to_round_off() {
        let sc = SliderCrank {
            r1_m: 0.02,
            r3_m: 0.02,
            r4_m: 0.15406624512803455,
            theta1_rad: 0.0,
            theta2_rad: 0.0,
            guide_offset_m: 0.0,
            branch: Branch::Outward,
        };
        let theta4 = -0.10911293190765964;
        let cf = sc.closed_form(theta4).unwrap();
        let guess = SynthesisGuess {
            r2_m: cf.r2_m,
            theta3_rad: cf.theta3_rad + 0.05 * 0.8456542154800774,
        };
        let sol = sc
            .solve_newton(theta4, guess, &NewtonSettings::default())
            .unwrap();
        assert!((sol.r2_m - cf.r2_m).abs() <= 1e-12, "{sol:?} vs {cf:?}");
        assert!(
            wrap_angle_rad(sol.theta3_rad - cf.theta3_rad).abs() <= 1e-12,
            "{sol:?} vs {cf:?}"
        );
    }

    #[test]
    fn newton_with_one_iteration_from_far_does_not_converge() {
        let s = NewtonSettings {
            max_iterations: 1,
            ..NewtonSettings::default()
        };
        let e = reference(Branch::Outward)
            .solve_newton(0.0, STUDY_FIRST_GUESS, &s)
            .unwrap_err();
        match e {
            LoopFailure::Newton(n) => {
                assert_eq!(n.reason, NewtonFailureReason::NoConvergence);
                assert_eq!(n.iterations, 1);
                assert!(n.residual_norm > s.residual_tol_m);
            }
            other => panic!("expected a Newton failure, got {other}"),
        }
    }

    #[test]
    fn newton_from_coupler_normal_to_guide_is_singular() {
        // theta3 = theta2 + 90 deg = 0: det J = r3 cos(theta3 - theta2) = 0.
        let guess = SynthesisGuess {
            r2_m: IN,
            theta3_rad: 0.0,
        };
        let e = reference(Branch::Outward)
            .solve_newton(0.0, guess, &NewtonSettings::default())
            .unwrap_err();
        match e {
            LoopFailure::Newton(n) => {
                assert_eq!(n.reason, NewtonFailureReason::SingularJacobian);
                assert_eq!(n.iterations, 0);
            }
            other => panic!("expected a singular Jacobian, got {other}"),
        }
    }

    /// Branch finding (pinned): Newton from the study's first guess (r2 = 1 in, theta3 = 150 deg) converges
    /// onto the outward branch for every theta4 in [-0.2, 0.4] rad, in 5 or 6 iterations, so an
    /// inward design started there is reported off-branch.
    #[test]
    fn study_first_guess_converges_to_the_outward_branch() {
        let s = NewtonSettings::default();
        let out = reference(Branch::Outward);
        let inw = reference(Branch::Inward);
        for i in 0..=60 {
            let theta4 = -0.2 + 0.01 * i as f64;
            let sol = out.solve_newton(theta4, STUDY_FIRST_GUESS, &s).unwrap();
            assert!((5..=6).contains(&sol.iterations), "{sol:?}");
            let e = inw.solve_newton(theta4, STUDY_FIRST_GUESS, &s).unwrap_err();
            match e {
                LoopFailure::OffBranch {
                    expected, found, ..
                } => {
                    assert_eq!(expected, Branch::Inward);
                    assert_eq!(found, Some(Branch::Outward));
                }
                other => panic!("expected off-branch at theta4 = {theta4}, got {other}"),
            }
        }
        let cycle = inw
            .synthesize_cycle(&theta4_cycle(), STUDY_FIRST_GUESS, &s)
            .unwrap_err();
        assert_eq!(cycle.sample_index, 0);
        assert!(cycle.to_string().contains("off branch"), "{cycle}");
    }

    #[test]
    fn synthesis_failure_names_the_sample() {
        // r4 = 4 in > r3 = 3.7 in: c = r4 cos theta4 exceeds r3 near theta4 = 0.
        let sc = SliderCrank {
            r4_m: 4.0 * IN,
            ..reference(Branch::Outward)
        };
        let e = sc
            .synthesize_cycle(
                &[1.2, 0.9, 0.0],
                STUDY_FIRST_GUESS,
                &NewtonSettings::default(),
            )
            .unwrap_err();
        assert_eq!(e.sample_index, 2);
        assert_eq!(e.theta4_rad, 0.0);
        assert!(matches!(
            e.condition,
            LoopFailure::NoAssembly(AssemblyFailure::PinBeyondCoupler { .. })
        ));
        assert!(
            e.to_string().starts_with("synthesis failed at sample 2"),
            "{e}"
        );
    }

    proptest! {
        #[test]
        fn newton_from_nearby_guess_matches_closed_form(
            (sc, theta4) in feasible_case(),
            dr2 in -1.0..1.0f64,
            dth3 in -1.0..1.0f64,
        ) {
            let cf = sc.closed_form(theta4).unwrap();
            let guess = SynthesisGuess {
                r2_m: cf.r2_m + 0.05 * sc.r3_m * dr2,
                theta3_rad: cf.theta3_rad + 0.05 * dth3,
            };
            let sol = sc.solve_newton(theta4, guess, &NewtonSettings::default()).unwrap();
            prop_assert!((sol.r2_m - cf.r2_m).abs() <= 1e-12, "{:?} vs {:?}", sol, cf);
            prop_assert!(wrap_angle_rad(sol.theta3_rad - cf.theta3_rad).abs() <= 1e-12, "{:?} vs {:?}", sol, cf);
        }
    }
}
