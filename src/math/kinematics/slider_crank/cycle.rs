//! The cycle engine of Newton synthesis (`SynthesisCycle`): one sample after the other, with the loop's
//! constant terms computed once and the sines and cosines of Newton's iterates by angle addition
//! (`LoopTrig`).

use nalgebra::{Matrix2, Vector2};
use serde::Serialize;

use super::{Branch, BranchPose, LoopSolution, SliderCrank, SynthesisGuess};
use crate::core::tolerance;
use crate::math::kinematics::error::{LoopFailure, SynthesisFailure};
use crate::math::kinematics::newton::{solve_2x2_joint, NewtonSettings};
use crate::math::kinematics::wrap_angle_rad;

/// Newton synthesis along a cycle of crank angles, one sample at a time: the engine of
/// `SliderCrank::synthesize_cycle`, driven directly by the cam synthesis, which also keeps each sample's
/// closed form (`CycleSample::pose`) for the derivatives.
///
/// Each sample is what `solve_newton` does, from the previous sample's solution: the closed form of the
/// design's branch (`branch_pose`: one `sin_cos` of theta4 - theta2, one square root; it also names a
/// failed assembly), then Newton (the iteration of `solve_2x2`, as `solve_2x2_joint`) on the same residual
/// and Jacobian, then the branch check. What differs is only how the terms are evaluated, each to
/// round-off:
/// - the loop's constant terms (u, e n, H) are computed once per cycle, and the crank pin
///   B = H + r4 e^{i theta4} from the closed form's sin_cos as e^{i theta2} e^{i (theta4 - theta2)};
/// - sin and cos of Newton's iterates theta3 come from one `sin_cos` at the guess and the angle-addition
///   formulas for the step from it (`LoopTrig`), shared by the residual and the Jacobian at an iterate;
/// - the branch check measures the coupler chord between unit vectors,
///   |e^{i theta3} - e^{i theta3_cf}| = 2 |sin((theta3 - theta3_cf) / 2)|, with
///   e^{i theta3_cf} = e^{i theta2} (s g + i c) / r3 from the closed form (no `atan2`).
///
/// A sample where Newton fails, or whose chord distance is not below half of
/// `tolerance::BRANCH_MATCH_M` (far beyond any round-off difference), is solved again by `solve_newton`'s
/// own code (`synthesis_newton`), so a failure is reported with exactly its numbers and the branch
/// decision is the same.
#[derive(Debug, Clone)]
pub struct SynthesisCycle<'a> {
    link: &'a SliderCrank,
    settings: &'a NewtonSettings,
    /// Newton's start at the next sample.
    guess: SynthesisGuess,
    /// theta3 of the previous sample (unwrapped), for continuity.
    previous_theta3_rad: Option<f64>,
    /// Index of the next sample.
    sample_index: usize,
    /// u = (cos theta2, sin theta2).
    u: [f64; 2],
    /// e n, in metres.
    offset_m: [f64; 2],
    /// H, in metres.
    hip_m: [f64; 2],
    /// H in the guide's frame (`SliderCrank::hip_on_guide_m`).
    hip_on_guide_m: (f64, f64),
}

/// One solved sample of a `SynthesisCycle`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CycleSample {
    /// Newton's solution; theta3 continuous along the cycle.
    pub solution: LoopSolution,
    /// The closed form of the design's branch at the same theta4, which the solution was checked against.
    pub pose: BranchPose,
}

impl<'a> SynthesisCycle<'a> {
    /// A cycle on `link` whose first sample starts from `first_guess`.
    pub fn new(
        link: &'a SliderCrank,
        first_guess: SynthesisGuess,
        settings: &'a NewtonSettings,
    ) -> Self {
        let (u, n, h) = (
            link.guide_direction(),
            link.guide_normal(),
            link.hip_pivot_m(),
        );
        let e = link.guide_offset_m;
        Self {
            link,
            settings,
            guess: first_guess,
            previous_theta3_rad: None,
            sample_index: 0,
            u: [u[0], u[1]],
            offset_m: [e * n[0], e * n[1]],
            hip_m: [h[0], h[1]],
            hip_on_guide_m: link.hip_on_guide_m(),
        }
    }

    /// Solves the next sample, at crank angle `theta4_rad`.
    pub fn solve(&mut self, theta4_rad: f64) -> Result<CycleSample, SynthesisFailure> {
        let link = self.link;
        let sample_index = self.sample_index;
        self.sample_index += 1;
        let fail = |condition: LoopFailure<Branch>| SynthesisFailure {
            sample_index,
            theta4_rad,
            iterations: condition.iterations(),
            residual_m: condition.residual_m(),
            condition,
        };
        let d = (theta4_rad - link.theta2_rad).sin_cos();
        let pose = link
            .branch_pose_with(theta4_rad, d, self.hip_on_guide_m)
            .map_err(|a| fail(LoopFailure::NoAssembly(a)))?;
        let mut solution = match self.newton(&pose) {
            Some(s) => s,
            None => link
                .synthesis_newton(theta4_rad, self.guess, self.settings)
                .map_err(fail)?,
        };
        solution.theta3_rad = match self.previous_theta3_rad {
            None => wrap_angle_rad(solution.theta3_rad),
            Some(prev) => prev + wrap_angle_rad(solution.theta3_rad - prev),
        };
        self.previous_theta3_rad = Some(solution.theta3_rad);
        self.guess = SynthesisGuess {
            r2_m: solution.r2_m,
            theta3_rad: solution.theta3_rad,
        };
        Ok(CycleSample { solution, pose })
    }

    /// Newton from the guess with the branch check against `pose`; `None` for anything but a clear pass.
    fn newton(&self, pose: &BranchPose) -> Option<LoopSolution> {
        let link = self.link;
        let (r3, r4) = (link.r3_m, link.r4_m);
        let ([c2, s2], [en_x, en_y]) = (self.u, self.offset_m);
        let (sin_d, cos_d) = (pose.sin_d, pose.cos_d);
        let pin = [
            self.hip_m[0] + r4 * (c2 * cos_d - s2 * sin_d),
            self.hip_m[1] + r4 * (s2 * cos_d + c2 * sin_d),
        ];
        let mut trig = LoopTrig::new(self.guess.theta3_rad);
        let sol = solve_2x2_joint(
            |x| {
                let (s3, c3) = trig.sin_cos(x[1]);
                let residual = Vector2::new(
                    x[0] * c2 + en_x + r3 * c3 - pin[0],
                    x[0] * s2 + en_y + r3 * s3 - pin[1],
                );
                (residual, Matrix2::new(c2, -r3 * s3, s2, r3 * c3))
            },
            Vector2::new(self.guess.r2_m, self.guess.theta3_rad),
            self.settings,
        )
        .ok()?;
        let (r2, theta3) = (sol.x[0], sol.x[1]);
        let (s3, c3) = trig.sin_cos(theta3);
        let sg = link.branch.sign() * pose.g_m;
        let (cf_c, cf_s) = (
            (c2 * sg - s2 * pose.c_m) / r3,
            (s2 * sg + c2 * pose.c_m) / r3,
        );
        let chord = r3 * ((c3 - cf_c) * (c3 - cf_c) + (s3 - cf_s) * (s3 - cf_s)).sqrt();
        let distance = (r2 - pose.r2_m).abs().max(chord);
        (distance <= 0.5 * tolerance::BRANCH_MATCH_M).then_some(LoopSolution {
            r2_m: r2,
            theta3_rad: theta3,
            iterations: sol.iterations,
            residual_m: sol.residual_norm,
        })
    }
}

/// Largest |step| from the last exactly evaluated angle that `LoopTrig` takes by angle addition, in
/// radians (2^-5). The Taylor series of sin and cos - 1 to the 9th and 10th power leave a truncation
/// error below (2^-5)^11 / 11! = 7e-25, far below one ulp of the result.
const SMALL_STEP_RAD: f64 = 1.0 / 32.0;

/// sin and cos of the angles one Newton solve visits: exact (`sin_cos`) at an anchor angle a, and for an
/// angle a + d with |d| <= `SMALL_STEP_RAD` by angle addition,
/// sin(a + d) = sin a + (sin a (cos d - 1) + cos a sin d), cos(a + d) = cos a + (cos a (cos d - 1) - sin a sin d),
/// with sin d and cos d - 1 from their Taylor series. The correction is at most |d| and carries a
/// relative error of a few ulp, so the result is within about one ulp of `sin_cos`; every step is taken
/// from the anchor (a fresh `sin_cos` when it is farther), so errors do not accumulate. The two angles
/// evaluated last are remembered: Newton's first iterate is the anchor itself, and its root is the last
/// iterate or, when the polishing step was not kept, the one before.
#[derive(Debug, Clone, Copy)]
struct LoopTrig {
    /// [a, sin a, cos a].
    anchor: [f64; 3],
    /// [angle, sin, cos] of the last two angles asked for, newest first.
    recent: [[f64; 3]; 2],
}

impl LoopTrig {
    fn new(anchor_rad: f64) -> Self {
        let (s, c) = anchor_rad.sin_cos();
        let a = [anchor_rad, s, c];
        Self {
            anchor: a,
            recent: [a, [f64::NAN; 3]],
        }
    }

    /// (sin, cos) of `angle_rad`.
    fn sin_cos(&mut self, angle_rad: f64) -> (f64, f64) {
        if let Some(r) = self.recent.iter().find(|r| r[0] == angle_rad) {
            return (r[1], r[2]);
        }
        let [a, sa, ca] = self.anchor;
        let d = angle_rad - a;
        let v = if d.abs() <= SMALL_STEP_RAD {
            let d2 = d * d;
            let sin_d = d - d
                * d2
                * (1.0 / 6.0 - d2 * (1.0 / 120.0 - d2 * (1.0 / 5040.0 - d2 * (1.0 / 362_880.0))));
            let cos_d_m1 = -d2
                * (0.5
                    - d2 * (1.0 / 24.0
                        - d2 * (1.0 / 720.0 - d2 * (1.0 / 40_320.0 - d2 * (1.0 / 3_628_800.0)))));
            [
                angle_rad,
                sa + (sa * cos_d_m1 + ca * sin_d),
                ca + (ca * cos_d_m1 - sa * sin_d),
            ]
        } else {
            let (s, c) = angle_rad.sin_cos();
            self.anchor = [angle_rad, s, c];
            self.anchor
        };
        self.recent = [v, self.recent[0]];
        (v[1], v[2])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::kinematics::slider_crank::test_support::*;

    /// The cycle engine takes the steps `solve_newton` takes from the same guesses, on either branch,
    /// and lands on the same pose to round-off.
    #[test]
    fn cycle_engine_matches_solve_newton_sample_by_sample() {
        let s = NewtonSettings::default();
        let theta4 = theta4_cycle();
        for branch in [Branch::Outward, Branch::Inward] {
            let sc = reference(branch);
            let start = sc.closed_form(theta4[0]).unwrap();
            let first_guess = SynthesisGuess {
                r2_m: start.r2_m + 0.002,
                theta3_rad: start.theta3_rad - 0.05,
            };
            let cycle = sc.synthesize_cycle(&theta4, first_guess, &s).unwrap();
            let mut guess = first_guess;
            let mut engine = SynthesisCycle::new(&sc, first_guess, &s);
            for (sol, &th4) in cycle.iter().zip(&theta4) {
                // The engine's own Newton, not its fallback to `synthesis_newton`, solved the sample.
                let pose = sc
                    .branch_pose(th4, (th4 - sc.theta2_rad).sin_cos())
                    .unwrap();
                assert!(engine.newton(&pose).is_some(), "{branch} at theta4 = {th4}");
                assert_eq!(engine.solve(th4).unwrap().solution, *sol);
                let one = sc.solve_newton(th4, guess, &s).unwrap();
                assert_eq!(sol.iterations, one.iterations, "{branch} at theta4 = {th4}");
                assert!((sol.r2_m - one.r2_m).abs() <= 1e-16, "{sol:?} vs {one:?}");
                assert!(wrap_angle_rad(sol.theta3_rad - one.theta3_rad).abs() <= 1e-15);
                assert!(sol.residual_m <= s.residual_tol_m);
                guess = SynthesisGuess {
                    r2_m: sol.r2_m,
                    theta3_rad: sol.theta3_rad,
                };
            }
        }
    }
}
