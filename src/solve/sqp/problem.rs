//! The SQP method's side of a problem: the form it solves,
//!
//! ```text
//! minimise f(x)  subject to  g_i(x) <= 0,  lo <= x <= hi
//! ```
//!
//! values at f64, and where the problem has them, exact first derivatives ([`FirstOrder`], e.g. from
//! dual numbers, `core::scalar::Dual`), else central differences.

use nalgebra::{DMatrix, DVector};

/// A smooth constrained problem. `evaluate` returns `None` where the model is undefined (for a linkage:
/// it does not assemble); the method then shrinks its step.
pub trait SmoothProblem: Sync {
    /// Number of variables.
    fn dimension(&self) -> usize;
    /// Lower and upper bounds of the variables.
    fn bounds(&self) -> (Vec<f64>, Vec<f64>);
    /// Objective and constraint values g (feasible where every g_i <= 0).
    fn evaluate(&self, x: &[f64]) -> Option<(f64, Vec<f64>)>;
    /// Variables in which the objective and every constraint are linear (their Hessian rows are zero and
    /// need no finite differences). Default: none.
    fn linear_variables(&self) -> Vec<bool> {
        vec![false; self.dimension()]
    }
    /// Whether `first_order` gives the exact first derivatives (one evaluation a linearisation instead
    /// of 1 + 2n by central differences). Default: no.
    fn has_derivatives(&self) -> bool {
        false
    }
    /// The values at `x` with their exact first derivatives (`None` where the model is undefined);
    /// called only when `has_derivatives`.
    fn first_order(&self, _x: &[f64]) -> Option<FirstOrder> {
        None
    }
}

/// A problem's values at one point with their exact first derivatives.
#[derive(Debug, Clone)]
pub struct FirstOrder {
    /// Objective value f.
    pub f: f64,
    /// Constraint values g.
    pub g: Vec<f64>,
    /// Gradient of f.
    pub grad: DVector<f64>,
    /// Jacobian of g (one row per constraint).
    pub jac: DMatrix<f64>,
}
