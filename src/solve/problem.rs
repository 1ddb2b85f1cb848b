//! What the solvers read of a problem: two small traits, the problem's side of every method in this
//! folder (as argmin's `CostFunction` and `Gradient` are its solvers'), and the progress they report.
//!
//! - [`SmoothProblem`], the SQP method's form (`sqp`):
//!
//!   ```text
//!   minimise f(x)  subject to  g_i(x) <= 0,  lo <= x <= hi
//!   ```
//!
//!   values at f64, and where the problem has them, exact first derivatives ([`FirstOrder`], e.g. from
//!   dual numbers, `core::scalar::Dual`), else central differences.
//! - [`GlobalProblem`], what the global phase adds (`multistart`, `swarm`, `phase_one`): the design
//!   variables, the first `design_dimension()` of x, in the box of their bounds; the point x a design
//!   point lifts to (e.g. epigraph variables at their values); a penalty cost finite everywhere in the
//!   box; and restoration rows, defined everywhere, that phase one drives below zero where the model is
//!   undefined.

use nalgebra::{DMatrix, DVector};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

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

/// A smooth problem the global phase searches: over its design variables xi, the first
/// `design_dimension()` of the SQP form's variables, in the box of their bounds (`bounds()`).
pub trait GlobalProblem: SmoothProblem {
    /// Number of design variables n (at most `dimension()`).
    fn design_dimension(&self) -> usize;
    /// The SQP form's point of the design point `xi` (n values), where the local method starts; `None`
    /// where the model is undefined there (phase one then moves `xi` first). One evaluation.
    fn lift(&self, xi: &[f64]) -> Option<Vec<f64>>;
    /// The global phase's cost of the design point `xi`: finite everywhere in the box, the objective
    /// where every constraint holds, more where one does not, more still where the model is
    /// undefined. One evaluation.
    fn penalty_cost(&self, xi: &[f64]) -> f64;
    /// The SQP form's objective at the design point `xi` when every constraint holds there (`None`
    /// when one does not or the model is undefined): what a local run must not end worse than. One
    /// evaluation.
    fn objective_if_feasible(&self, xi: &[f64]) -> Option<f64>;
    /// Rows defined at every design point of the box, smooth, and all below zero only where the model
    /// is defined: phase one minimises their maximum (`phase_one`). One evaluation.
    fn restoration_rows(&self, xi: &[f64]) -> Vec<f64>;
    /// The problem's count of its evaluations (every method above and `SmoothProblem`'s add one), shared
    /// by the parallel runs and read while the swarm runs.
    fn evaluation_counter(&self) -> &Arc<AtomicUsize>;
    /// Evaluations of the problem so far.
    fn evaluations(&self) -> usize {
        self.evaluation_counter().load(Ordering::Relaxed)
    }
}

/// Progress of the global phase, for a progress bar.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SearchProgress {
    /// The swarm finished an iteration, or the multi-start one of its starts.
    Global {
        /// Iteration (swarm) or starts finished (multi-start).
        iteration: u64,
        /// Of how many.
        of: u64,
        /// Best penalty cost so far (swarm), or the finished start's objective (multi-start).
        best_cost: f64,
    },
    /// The local method ran from start `start` (the chosen one, or one after the swarm).
    Local {
        /// Which start.
        start: usize,
    },
}
