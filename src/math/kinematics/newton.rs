//! A small Newton-Raphson driver for two equations in two unknowns.
//!
//! Every vector loop gaitcam solves (the hip cam's slider crank both ways, the four-bar) is one complex
//! equation, i.e. two real equations in two unknowns. This driver takes the residual F(x) and its Jacobian
//! J(x) as closures (`solve_2x2`), or both from one closure when they share their expensive terms
//! (`solve_2x2_joint`), and iterates x <- x - J(x)^-1 F(x) until both residual components are below
//! `residual_tol_m`, then takes one polishing step. Why it stopped is a value: `Ok(NewtonSolution)` or
//! `Err(NewtonFailure)` with a `NewtonFailureReason` (singular Jacobian, no convergence, non-finite numbers).
//! It never panics and never prints.

use std::fmt;

use nalgebra::{Matrix2, Vector2};
use serde::Serialize;

use crate::core::tolerance;

/// Settings of the 2x2 Newton iteration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct NewtonSettings {
    /// Stop when both residual components are at most this, in metres (the loop residual is a length).
    /// Default `tolerance::LOOP_RESIDUAL_M` (1e-12 m).
    pub residual_tol_m: f64,
    /// Give up after this many Newton steps. Default `tolerance::LOOP_MAX_ITERATIONS` (50).
    pub max_iterations: u32,
}

impl Default for NewtonSettings {
    fn default() -> Self {
        Self {
            residual_tol_m: tolerance::LOOP_RESIDUAL_M,
            max_iterations: tolerance::LOOP_MAX_ITERATIONS,
        }
    }
}

/// Settings that cannot be used, with the field at fault.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NewtonSettingsError {
    /// `residual_tol_m` is not a finite positive number.
    #[error("newton.residual_tol_m: must be finite and > 0, got {0:e} m")]
    ResidualTolerance(f64),
    /// `max_iterations` is zero.
    #[error("newton.max_iterations: must be >= 1, got 0")]
    MaxIterations,
}

impl NewtonSettings {
    /// Checks the settings: `residual_tol_m` finite and positive, `max_iterations` at least 1.
    ///
    /// The driver itself does not call this: with unusable settings it simply reports `NoConvergence`
    /// (never a panic). Call it where settings enter the program (design file, CLI).
    pub fn validate(&self) -> Result<(), NewtonSettingsError> {
        if !(self.residual_tol_m.is_finite() && self.residual_tol_m > 0.0) {
            return Err(NewtonSettingsError::ResidualTolerance(self.residual_tol_m));
        }
        if self.max_iterations == 0 {
            return Err(NewtonSettingsError::MaxIterations);
        }
        Ok(())
    }
}

/// A converged Newton iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonSolution {
    /// The root.
    pub x: Vector2<f64>,
    /// Newton steps taken (0 when the guess already satisfied the tolerance).
    pub iterations: u32,
    /// Largest absolute residual component at `x` (metres for loop equations).
    pub residual_norm: f64,
}

/// Why a Newton iteration stopped without a root.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum NewtonFailureReason {
    /// |det J| <= `tolerance::JACOBIAN_SINGULAR_RELATIVE` * ||J||_F^2 / 2: the step is undefined
    /// (for a vector loop: two links are collinear, a toggle or dead-centre position).
    SingularJacobian,
    /// `max_iterations` steps did not bring the residual below the tolerance.
    NoConvergence,
    /// The residual, the Jacobian or the iterate became NaN or infinite.
    NonFinite,
}

impl fmt::Display for NewtonFailureReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::SingularJacobian => "singular Jacobian",
            Self::NoConvergence => "no convergence",
            Self::NonFinite => "non-finite value",
        })
    }
}

/// A Newton iteration that stopped without a root, with where it was.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, thiserror::Error)]
#[error(
    "Newton stopped: {reason} after {iterations} iterations at x = ({:.6e}, {:.6e}), residual {residual_norm:.3e}",
    last_x[0],
    last_x[1]
)]
pub struct NewtonFailure {
    /// Why it stopped.
    pub reason: NewtonFailureReason,
    /// Newton steps taken.
    pub iterations: u32,
    /// The last iterate (serialized as a two-element array).
    #[serde(serialize_with = "serialize_vector2")]
    pub last_x: Vector2<f64>,
    /// Largest absolute residual component at `last_x` (NaN if it could not be evaluated).
    pub residual_norm: f64,
}

/// Writes a `Vector2` as `[x0, x1]` (nalgebra's own serde support is a feature gaitcam does not enable).
fn serialize_vector2<S: serde::Serializer>(v: &Vector2<f64>, s: S) -> Result<S::Ok, S::Error> {
    [v[0], v[1]].serialize(s)
}

/// Largest absolute component: both residual components must be below the tolerance.
fn max_abs(v: &Vector2<f64>) -> f64 {
    v[0].abs().max(v[1].abs())
}

/// Solves F(x) = 0 for x in R^2 by Newton-Raphson from `x0`.
///
/// Iteration: x_{k+1} = x_k - J(x_k)^-1 F(x_k), stopped when max(|F_1|, |F_2|) <= `residual_tol_m`
/// (checked before each step, so a guess that is already a root reports 0 iterations). At that point one
/// polishing step is taken and kept if it does not increase the residual (see `polish`): the returned root
/// is accurate to round-off, not only to the tolerance. `iterations` counts the steps needed to meet the
/// tolerance, not the polishing step. A Jacobian with
/// |det J| <= `tolerance::JACOBIAN_SINGULAR_RELATIVE` * ||J||_F^2 / 2 is singular.
pub fn solve_2x2<R, J>(
    residual: R,
    jacobian: J,
    x0: Vector2<f64>,
    settings: &NewtonSettings,
) -> Result<NewtonSolution, NewtonFailure>
where
    R: FnMut(&Vector2<f64>) -> Vector2<f64>,
    J: FnMut(&Vector2<f64>) -> Matrix2<f64>,
{
    iterate(&mut Separate { residual, jacobian }, x0, settings)
}

/// `solve_2x2` with the residual and the Jacobian from one evaluation, `(F(x), J(x)) = eval(x)`: the same
/// iteration, for equations whose two parts share their expensive terms (the sines and cosines of a
/// loop's angles). J is evaluated with every F, including at the last iterate, where it is not needed.
pub fn solve_2x2_joint<E>(
    eval: E,
    x0: Vector2<f64>,
    settings: &NewtonSettings,
) -> Result<NewtonSolution, NewtonFailure>
where
    E: FnMut(&Vector2<f64>) -> (Vector2<f64>, Matrix2<f64>),
{
    let joint = &mut Joint {
        eval,
        at: Vector2::repeat(f64::NAN),
        jacobian: Matrix2::repeat(f64::NAN),
    };
    iterate(joint, x0, settings)
}

/// The equations as the iteration sees them: F at any x, then J at the x of the last F.
trait Equations {
    fn residual(&mut self, x: &Vector2<f64>) -> Vector2<f64>;
    fn jacobian(&mut self, x: &Vector2<f64>) -> Matrix2<f64>;
}

/// F and J from separate closures (`solve_2x2`).
struct Separate<R, J> {
    residual: R,
    jacobian: J,
}

impl<R, J> Equations for Separate<R, J>
where
    R: FnMut(&Vector2<f64>) -> Vector2<f64>,
    J: FnMut(&Vector2<f64>) -> Matrix2<f64>,
{
    fn residual(&mut self, x: &Vector2<f64>) -> Vector2<f64> {
        (self.residual)(x)
    }
    fn jacobian(&mut self, x: &Vector2<f64>) -> Matrix2<f64> {
        (self.jacobian)(x)
    }
}

/// F and J from one closure (`solve_2x2_joint`), J kept from the last evaluation.
struct Joint<E> {
    eval: E,
    /// Where `jacobian` was evaluated.
    at: Vector2<f64>,
    jacobian: Matrix2<f64>,
}

impl<E> Equations for Joint<E>
where
    E: FnMut(&Vector2<f64>) -> (Vector2<f64>, Matrix2<f64>),
{
    fn residual(&mut self, x: &Vector2<f64>) -> Vector2<f64> {
        let (f, j) = (self.eval)(x);
        (self.at, self.jacobian) = (*x, j);
        f
    }
    fn jacobian(&mut self, x: &Vector2<f64>) -> Matrix2<f64> {
        if *x == self.at {
            self.jacobian
        } else {
            (self.eval)(x).1
        }
    }
}

/// The iteration of `solve_2x2`.
fn iterate<E: Equations>(
    eq: &mut E,
    x0: Vector2<f64>,
    settings: &NewtonSettings,
) -> Result<NewtonSolution, NewtonFailure> {
    let mut x = x0;
    let mut iterations = 0;
    loop {
        let f = eq.residual(&x);
        let norm = max_abs(&f);
        let fail = |reason, residual_norm| NewtonFailure {
            reason,
            iterations,
            last_x: x,
            residual_norm,
        };
        if !norm.is_finite() || !x.iter().all(|v| v.is_finite()) {
            return Err(fail(NewtonFailureReason::NonFinite, norm));
        }
        if norm <= settings.residual_tol_m {
            let (x, residual_norm) = polish(eq, x, f, norm);
            return Ok(NewtonSolution {
                x,
                iterations,
                residual_norm,
            });
        }
        if iterations >= settings.max_iterations {
            return Err(fail(NewtonFailureReason::NoConvergence, norm));
        }
        let j = eq.jacobian(&x);
        if !j.iter().all(|v| v.is_finite()) {
            return Err(fail(NewtonFailureReason::NonFinite, norm));
        }
        let Some(dx) = newton_step(&j, &f) else {
            return Err(fail(NewtonFailureReason::SingularJacobian, norm));
        };
        x -= dx;
        iterations += 1;
    }
}

/// The Newton step dx solving J dx = F (Cramer's rule), or `None` when J is singular:
/// |det J| <= `tolerance::JACOBIAN_SINGULAR_RELATIVE` * ||J||_F^2 / 2.
fn newton_step(j: &Matrix2<f64>, f: &Vector2<f64>) -> Option<Vector2<f64>> {
    let det = j.determinant();
    if det.abs() <= tolerance::JACOBIAN_SINGULAR_RELATIVE * 0.5 * j.norm_squared() {
        return None;
    }
    Some(Vector2::new(
        (j[(1, 1)] * f[0] - j[(0, 1)] * f[1]) / det,
        (j[(0, 0)] * f[1] - j[(1, 0)] * f[0]) / det,
    ))
}

/// One more Newton step from a point that already meets the tolerance, kept only if it does not increase
/// the residual.
///
/// Stopping at max|F| <= tol leaves an error in x of about tol / s_min(J), which for a coupler angle is
/// tol / (r3 |cos(theta3 - theta2)|): up to 1e-10 rad for small, badly conditioned links. With quadratic
/// convergence one further step costs one evaluation and takes the error to round-off.
fn polish<E: Equations>(
    eq: &mut E,
    x: Vector2<f64>,
    f: Vector2<f64>,
    norm: f64,
) -> (Vector2<f64>, f64) {
    let Some(dx) = newton_step(&eq.jacobian(&x), &f) else {
        return (x, norm);
    };
    let polished = x - dx;
    let polished_norm = max_abs(&eq.residual(&polished));
    if polished_norm <= norm {
        (polished, polished_norm)
    } else {
        (x, norm)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Circle x^2 + y^2 = 4 meets the line x = y at (sqrt 2, sqrt 2).
    fn circle_line(x: &Vector2<f64>) -> Vector2<f64> {
        Vector2::new(x[0] * x[0] + x[1] * x[1] - 4.0, x[0] - x[1])
    }
    fn circle_line_jacobian(x: &Vector2<f64>) -> Matrix2<f64> {
        Matrix2::new(2.0 * x[0], 2.0 * x[1], 1.0, -1.0)
    }

    #[test]
    fn converges_quadratically_to_known_root() {
        let s = NewtonSettings::default();
        let sol = solve_2x2(
            circle_line,
            circle_line_jacobian,
            Vector2::new(1.0, 2.0),
            &s,
        )
        .unwrap();
        assert!((sol.x[0] - 2f64.sqrt()).abs() < 1e-14);
        assert!((sol.x[1] - 2f64.sqrt()).abs() < 1e-14);
        assert!(sol.residual_norm <= s.residual_tol_m);
        assert!(sol.iterations <= 6, "took {} iterations", sol.iterations);
    }

    #[test]
    fn polishing_step_reaches_round_off_on_a_badly_scaled_problem() {
        // F = (x0^2 - 2, 1e-4 (x1^3 - 8)): with tol = 1e-6 a stop without polishing may leave x1 off by
        // up to 1e-6 / (1e-4 * 3 * 2^2), about 1e-3; the polishing step squares that error.
        let s = NewtonSettings {
            residual_tol_m: 1e-6,
            ..NewtonSettings::default()
        };
        let sol = solve_2x2(
            |x| Vector2::new(x[0] * x[0] - 2.0, 1e-4 * (x[1].powi(3) - 8.0)),
            |x| Matrix2::new(2.0 * x[0], 0.0, 0.0, 3e-4 * x[1] * x[1]),
            Vector2::new(1.0, 3.0),
            &s,
        )
        .unwrap();
        assert!((sol.x[1] - 2.0).abs() < 1e-12, "{sol:?}");
        assert!((sol.x[0] - 2f64.sqrt()).abs() < 1e-15, "{sol:?}");
    }

    /// One closure for F and J gives the same iterates as two.
    #[test]
    fn joint_evaluation_is_the_same_iteration() {
        let s = NewtonSettings::default();
        for x0 in [
            Vector2::new(1.0, 2.0),
            Vector2::new(-3.0, 0.5),
            Vector2::new(0.0, 0.0),
        ] {
            let separate = solve_2x2(circle_line, circle_line_jacobian, x0, &s);
            let joint = solve_2x2_joint(|x| (circle_line(x), circle_line_jacobian(x)), x0, &s);
            assert_eq!(separate, joint);
        }
    }

    #[test]
    fn root_as_guess_takes_zero_steps() {
        let r = 2f64.sqrt();
        let sol = solve_2x2(
            circle_line,
            circle_line_jacobian,
            Vector2::new(r, r),
            &NewtonSettings::default(),
        )
        .unwrap();
        assert_eq!(sol.iterations, 0);
    }

    #[test]
    fn one_iteration_from_far_is_no_convergence() {
        let s = NewtonSettings {
            max_iterations: 1,
            ..NewtonSettings::default()
        };
        let e = solve_2x2(
            circle_line,
            circle_line_jacobian,
            Vector2::new(10.0, -3.0),
            &s,
        )
        .unwrap_err();
        assert_eq!(e.reason, NewtonFailureReason::NoConvergence);
        assert_eq!(e.iterations, 1);
        assert!(e.residual_norm > s.residual_tol_m);
        assert!(
            e.to_string().contains("no convergence after 1 iterations"),
            "{e}"
        );
    }

    #[test]
    fn singular_jacobian_at_origin() {
        // J = [[0, 0], [1, -1]] at the origin.
        let e = solve_2x2(
            circle_line,
            circle_line_jacobian,
            Vector2::new(0.0, 0.0),
            &NewtonSettings::default(),
        )
        .unwrap_err();
        assert_eq!(e.reason, NewtonFailureReason::SingularJacobian);
        assert_eq!(e.iterations, 0);
        assert_eq!(e.residual_norm, 4.0);
    }

    #[test]
    fn nan_guess_is_non_finite() {
        let e = solve_2x2(
            circle_line,
            circle_line_jacobian,
            Vector2::new(f64::NAN, 1.0),
            &NewtonSettings::default(),
        )
        .unwrap_err();
        assert_eq!(e.reason, NewtonFailureReason::NonFinite);
    }

    #[test]
    fn validate_rejects_bad_settings() {
        assert!(NewtonSettings::default().validate().is_ok());
        let bad_tol = NewtonSettings {
            residual_tol_m: -1.0,
            ..NewtonSettings::default()
        };
        assert_eq!(
            bad_tol.validate(),
            Err(NewtonSettingsError::ResidualTolerance(-1.0))
        );
        let nan_tol = NewtonSettings {
            residual_tol_m: f64::NAN,
            ..NewtonSettings::default()
        };
        assert!(nan_tol.validate().is_err());
        let zero_it = NewtonSettings {
            max_iterations: 0,
            ..NewtonSettings::default()
        };
        assert_eq!(zero_it.validate(), Err(NewtonSettingsError::MaxIterations));
    }
}
