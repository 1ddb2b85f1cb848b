//! Phase one: a start where the model is undefined is first moved to one where it is defined, by
//! minimising the largest of the problem's restoration rows r_i (`GlobalProblem::restoration_rows`,
//! defined everywhere; docs/optimize.md, "Phase one"):
//!
//! ```text
//! minimise t  over (xi, t)  subject to  r_i(xi) <= t  for every row i,
//!                                        lo <= xi <= hi,  -PHASE_ONE_DEPTH <= t
//! ```
//!
//! A point with t < 0 is one where the model is defined; the bound on t asks for a little margin beyond
//! that, so the main problem starts inside the region where it is defined. The rows are smooth; the SQP
//! method solves it with central differences.

use super::problem::GlobalProblem;
use super::sqp::{self, SmoothProblem, SqpResult, SqpSettings};
use crate::core::tolerance::{EPIGRAPH_MAX, PHASE_ONE_DEPTH};

/// The phase-one problem of a problem: its design variables and t.
pub struct RestorationProblem<'p, P> {
    /// The problem whose restoration rows it minimises.
    pub problem: &'p P,
}

impl<P: GlobalProblem> SmoothProblem for RestorationProblem<'_, P> {
    fn dimension(&self) -> usize {
        self.problem.design_dimension() + 1
    }

    fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        let n = self.problem.design_dimension();
        let (mut lo, mut hi) = self.problem.bounds();
        lo.truncate(n);
        hi.truncate(n);
        lo.push(-PHASE_ONE_DEPTH);
        hi.push(EPIGRAPH_MAX);
        (lo, hi)
    }

    fn linear_variables(&self) -> Vec<bool> {
        (0..self.dimension())
            .map(|j| j == self.problem.design_dimension())
            .collect()
    }

    fn evaluate(&self, x: &[f64]) -> Option<(f64, Vec<f64>)> {
        let n = self.problem.design_dimension();
        let t = x[n];
        let g = self
            .problem
            .restoration_rows(&x[..n])
            .into_iter()
            .map(|r| r - t)
            .collect();
        Some((t, g))
    }
}

/// Phase one from the design point `xi`: the design point it reached and its SQP run.
pub fn restore<P: GlobalProblem>(
    problem: &P,
    xi: &[f64],
    settings: &SqpSettings,
) -> (Vec<f64>, SqpResult) {
    let phase = RestorationProblem { problem };
    let n = xi.len();
    let worst = problem
        .restoration_rows(xi)
        .into_iter()
        .fold(f64::NEG_INFINITY, f64::max);
    let mut x0 = xi.to_vec();
    x0.push(worst.max(-PHASE_ONE_DEPTH));
    let r = sqp::solve(&phase, &x0, settings);
    (r.x[..n].to_vec(), r)
}
