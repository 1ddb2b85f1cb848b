//! Newton on a vector loop, then the branch check: how every loop of gaitcam is solved from a guess
//! (the slider crank's synthesis, theta4 given, and its forward solve, r2 given; the four-bar), written
//! once.
//!
//! A loop closes in two poses (its assembly branches). Newton from a guess converges onto either, so
//! its root is checked against the closed form of the branch asked for: farther than
//! `tolerance::BRANCH_MATCH_M` is `LoopFailure::OffBranch`, which also names the other branch when the
//! root is its pose. The closed form comes first: it names a failed assembly condition with its numbers,
//! where Newton could only report that it did not converge.

use nalgebra::{Matrix2, Vector2};

use super::error::{AssemblyFailure, LoopFailure};
use super::four_bar::FourBarBranch;
use super::newton::{solve_2x2, NewtonSettings, NewtonSolution};
use super::slider_crank::{Branch, CrankBranch};
use crate::core::tolerance;

/// A loop's assembly branch: one of the two poses a vector loop closes in.
pub trait LoopBranch: Copy {
    /// The other branch.
    fn other(self) -> Self;
}

impl LoopBranch for Branch {
    fn other(self) -> Self {
        Branch::other(self)
    }
}

impl LoopBranch for CrankBranch {
    fn other(self) -> Self {
        CrankBranch::other(self)
    }
}

impl LoopBranch for FourBarBranch {
    fn other(self) -> Self {
        FourBarBranch::other(self)
    }
}

/// Newton on a loop for its two unknowns x from `x0`, then the branch check against the closed form on
/// `branch`.
///
/// Steps: `closed_form(branch)` (its `AssemblyFailure` is `LoopFailure::NoAssembly`); `solve_2x2` with
/// `residual` and `jacobian` (its failure is `LoopFailure::Newton`); `distance_m(root, closed form)`, a
/// length in metres (the largest of the links' chords and, for a slider, the slider's difference). Above
/// `tolerance::BRANCH_MATCH_M` the root is `LoopFailure::OffBranch`, `found` the other branch when the
/// root is within that distance of its closed form. The root is returned as iterated (angles not
/// wrapped).
pub fn newton_on_branch<B, P>(
    branch: B,
    closed_form: impl Fn(B) -> Result<P, AssemblyFailure>,
    residual: impl FnMut(&Vector2<f64>) -> Vector2<f64>,
    jacobian: impl FnMut(&Vector2<f64>) -> Matrix2<f64>,
    x0: Vector2<f64>,
    settings: &NewtonSettings,
    distance_m: impl Fn(&Vector2<f64>, &P) -> f64,
) -> Result<NewtonSolution, LoopFailure<B>>
where
    B: LoopBranch,
{
    let expected = closed_form(branch).map_err(LoopFailure::NoAssembly)?;
    let sol = solve_2x2(residual, jacobian, x0, settings).map_err(LoopFailure::Newton)?;
    let distance = distance_m(&sol.x, &expected);
    if distance > tolerance::BRANCH_MATCH_M {
        let other = branch.other();
        let found = closed_form(other)
            .ok()
            .and_then(|o| (distance_m(&sol.x, &o) <= tolerance::BRANCH_MATCH_M).then_some(other));
        return Err(LoopFailure::OffBranch {
            expected: branch,
            found,
            distance_m: distance,
            iterations: sol.iterations,
            residual_m: sol.residual_norm,
        });
    }
    Ok(sol)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::kinematics::error::AssemblyFailure;
    use crate::math::kinematics::newton::NewtonFailureReason;

    /// A loop of one circle: x = (cos a, sin a) solved for a and a radius r, with two "branches" (the
    /// closed forms at a = 0.3 and a = 0.3 + pi with r = 1), so that each outcome of the scheme can be
    /// made on purpose.
    fn solve(
        branch: Branch,
        x0: [f64; 2],
        assembles: bool,
    ) -> Result<NewtonSolution, LoopFailure<Branch>> {
        let target = |b: Branch| match b {
            Branch::Outward => 0.3,
            Branch::Inward => 0.3 + std::f64::consts::PI,
        };
        let point = |b: Branch| Vector2::new(target(b).cos(), target(b).sin());
        newton_on_branch(
            branch,
            |b| {
                if assembles {
                    Ok(point(b))
                } else {
                    Err(AssemblyFailure::DyadTooShort {
                        distance_m: 2.0,
                        reach_m: 1.0,
                    })
                }
            },
            // The root is the point of the Outward branch: r (cos a, sin a) = point(Outward).
            |x| x[1] * Vector2::new(x[0].cos(), x[0].sin()) - point(Branch::Outward),
            |x| {
                let (s, c) = x[0].sin_cos();
                Matrix2::new(-x[1] * s, c, x[1] * c, s)
            },
            Vector2::new(x0[0], x0[1]),
            &NewtonSettings::default(),
            |x, p| (x[1] * Vector2::new(x[0].cos(), x[0].sin()) - p).amax(),
        )
    }

    #[test]
    fn a_root_on_the_branch_asked_for_is_returned() {
        let sol = solve(Branch::Outward, [0.2, 0.9], true).unwrap();
        assert!((sol.x[0] - 0.3).abs() < 1e-12 && (sol.x[1] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn a_root_on_the_other_branch_is_off_branch_and_names_it() {
        let e = solve(Branch::Inward, [0.2, 0.9], true).unwrap_err();
        match e {
            LoopFailure::OffBranch {
                expected,
                found,
                distance_m,
                ..
            } => {
                assert_eq!((expected, found), (Branch::Inward, Some(Branch::Outward)));
                assert!(
                    (distance_m - 2.0 * 0.3f64.cos()).abs() < 1e-9,
                    "{distance_m}"
                );
            }
            other => panic!("expected off branch, got {other}"),
        }
    }

    #[test]
    fn the_closed_form_names_a_failed_assembly_before_newton_runs() {
        let e = solve(Branch::Outward, [0.2, 0.9], false).unwrap_err();
        assert!(matches!(
            e,
            LoopFailure::NoAssembly(AssemblyFailure::DyadTooShort { .. })
        ));
    }

    #[test]
    fn a_newton_failure_is_reported_as_newton() {
        // r = 0: the Jacobian's determinant -r is zero.
        let e = solve(Branch::Outward, [0.2, 0.0], true).unwrap_err();
        match e {
            LoopFailure::Newton(n) => assert_eq!(n.reason, NewtonFailureReason::SingularJacobian),
            other => panic!("expected a Newton failure, got {other}"),
        }
    }
}
