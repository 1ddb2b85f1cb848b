//! What the solvers read of a problem: two small traits, the problem's side of every method in this
//! folder (as argmin's `CostFunction` and `Gradient` are its solvers'), and the progress they report.
//!
//! - `sqp::SmoothProblem`, the SQP method's form (`sqp/problem.rs`: objective and constraints at f64,
//!   with exact first derivatives where the problem has them, `sqp::FirstOrder`), which `sqp` reads
//!   alone (it imports nothing else of `solve`);
//! - [`GlobalProblem`], what the global phase adds (`multistart`, `swarm`, `phase_one`): the design
//!   variables, the first `design_dimension()` of x, in the box of their bounds; the point x a design
//!   point lifts to (e.g. epigraph variables at their values); a penalty cost finite everywhere in the
//!   box; and restoration rows, defined everywhere, that phase one drives below zero where the model is
//!   undefined.

use super::sqp::SmoothProblem;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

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
