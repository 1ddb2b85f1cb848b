//! The KKT measures of the SQP method: constraint violation, stationarity of the Lagrangian projected on
//! the bounds, complementarity, and the convergence test built from them.

use super::linearization::{lagrangian_gradient, Linearization};
use super::method::Sqp;
use super::SmoothProblem;
use super::SqpSettings;

/// Total violation sum max(0, g_i).
pub(super) fn violation(g: &[f64]) -> f64 {
    g.iter().map(|v| v.max(0.0)).sum()
}

/// Largest violation max(0, g_i).
pub(super) fn max_violation(g: &[f64]) -> f64 {
    g.iter().fold(0.0f64, |a, v| a.max(*v))
}

/// Complementarity max |lambda_i g_i|.
pub(super) fn complementarity(lambda: &[f64], g: &[f64]) -> f64 {
    lambda
        .iter()
        .zip(g)
        .map(|(l, g)| (l * g).abs())
        .fold(0.0, f64::max)
}

/// Stationarity of the Lagrangian projected on the bounds.
pub(super) fn stationarity(
    lin: &Linearization,
    lambda: &[f64],
    x: &[f64],
    lo: &[f64],
    hi: &[f64],
) -> f64 {
    let r = lagrangian_gradient(lin, lambda);
    let mut worst = 0.0f64;
    for j in 0..x.len() {
        let at_lo = x[j] <= lo[j] + crate::core::tolerance::BOUND_ACTIVE;
        let at_hi = x[j] >= hi[j] - crate::core::tolerance::BOUND_ACTIVE;
        let v = if (at_lo && r[j] > 0.0) || (at_hi && r[j] < 0.0) {
            0.0
        } else {
            r[j].abs()
        };
        worst = worst.max(v);
    }
    worst
}

/// The KKT residuals at the current point with the current multipliers.
#[derive(Debug, Clone, Copy)]
pub(super) struct Kkt {
    /// |grad f + J' lambda|_inf, projected on the bounds (`stationarity`).
    pub(super) stationarity: f64,
    /// max(0, g_i).
    pub(super) infeasibility: f64,
    /// max |lambda_i g_i|.
    pub(super) complementarity: f64,
}

impl Kkt {
    /// Feasible, and stationary and complementary within `stationarity_tol`, or with a negligible step
    /// `step_norm` (infinity norm) left to take.
    pub(super) fn converged(&self, settings: &SqpSettings, step_norm: f64) -> bool {
        self.infeasibility <= settings.feasibility_tol
            && ((self.stationarity <= settings.stationarity_tol
                && self.complementarity <= settings.stationarity_tol)
                || step_norm <= crate::core::tolerance::STEP_NEGLIGIBLE)
    }
}

impl<P: SmoothProblem> Sqp<'_, P> {
    /// The KKT residuals at the current point and linearisation with the current multipliers.
    pub(super) fn kkt(&self) -> Kkt {
        Kkt {
            stationarity: stationarity(&self.lin, &self.lambda, &self.x, &self.lo, &self.hi),
            infeasibility: max_violation(&self.lin.g),
            complementarity: complementarity(&self.lambda, &self.lin.g),
        }
    }
}
