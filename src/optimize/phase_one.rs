//! Phase one: a start whose linkage does not assemble is first moved to one that does, by minimising
//! the assembly violation (docs/optimize.md, "Phase one"):
//!
//! ```text
//! minimise t  over (xi, t)  subject to  (c_i / r3)^2 - (1 - m)^2 <= t  at every sample i,
//!                                        0 <= xi <= 1,  -PHASE_ONE_DEPTH <= t
//! ```
//!
//! with c = r1 sin(theta1 - theta2) + r4 sin(theta4 - theta2) - e the pin's distance from the guide
//! (defined for every candidate, assembling or not). A point with t < 0 closes the loop at every sample;
//! the bound on t asks for a little margin beyond that, so the main problem starts inside the region
//! where it is defined. The rows are smooth; the SQP method solves it with central differences.

use super::evaluate::Candidate;
use super::problem::CamProblem;
use super::sqp::{self, SmoothProblem, SqpResult, SqpSettings};
use crate::core::tolerance::{ASSEMBLY_MARGIN, PHASE_ONE_DEPTH};
use std::sync::atomic::Ordering;

/// The phase-one problem of a cam problem.
pub struct AssemblyProblem<'p> {
    /// The cam problem whose assembly rows it minimises.
    pub problem: &'p CamProblem,
}

impl AssemblyProblem<'_> {
    /// The assembly rows (c_i / r3)^2 - (1 - m)^2 of the normalised design point `xi`.
    pub fn rows(&self, xi: &[f64]) -> Vec<f64> {
        let p = self.problem;
        p.evaluations.fetch_add(1, Ordering::Relaxed);
        let s = p.settings(xi);
        let c = Candidate::of(&s);
        let margin = 1.0 - ASSEMBLY_MARGIN;
        let mut rows = Vec::with_capacity(p.samples.len());
        for leg in &p.samples.legs {
            for sample in &leg.points {
                let theta4 = c.crank_offset_rad + sample.hip_rad[0];
                let q = c.linkage.pin_offset_m(theta4) / c.linkage.r3_m;
                rows.push(q * q - margin * margin);
            }
        }
        rows
    }
}

impl SmoothProblem for AssemblyProblem<'_> {
    fn dimension(&self) -> usize {
        self.problem.vars.len() + 1
    }

    fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        let n = self.problem.vars.len();
        let mut lo = vec![0.0; n];
        let mut hi = vec![1.0; n];
        lo.push(-PHASE_ONE_DEPTH);
        hi.push(crate::core::tolerance::EPIGRAPH_MAX);
        (lo, hi)
    }

    fn linear_variables(&self) -> Vec<bool> {
        (0..self.dimension())
            .map(|j| j == self.problem.vars.len())
            .collect()
    }

    fn evaluate(&self, x: &[f64]) -> Option<(f64, Vec<f64>)> {
        let n = self.problem.vars.len();
        let t = x[n];
        let g = self.rows(&x[..n]).into_iter().map(|r| r - t).collect();
        Some((t, g))
    }
}

/// Phase one from `xi`: the point it reached (normalised design variables) and its SQP run.
pub fn assemble(problem: &CamProblem, xi: &[f64], settings: &SqpSettings) -> (Vec<f64>, SqpResult) {
    let phase = AssemblyProblem { problem };
    let n = xi.len();
    let worst = phase.rows(xi).into_iter().fold(f64::NEG_INFINITY, f64::max);
    let mut x0 = xi.to_vec();
    x0.push(worst.max(-PHASE_ONE_DEPTH));
    let r = sqp::solve(&phase, &x0, settings);
    (r.x[..n].to_vec(), r)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::{load_design, DesignSource};
    use crate::optimize::{build_problem, limits_from_checks, OptimizeSpec};
    use crate::stages::analysis::Analysis;

    /// From a corner of the box where the reference linkage does not close (the shortest coupler and
    /// the longest crank: |c| > r3), phase one reaches a point where the cam problem is defined at
    /// every sample, with the margin it asks for.
    #[test]
    fn phase_one_repairs_a_linkage_that_does_not_assemble() {
        let d = load_design(&DesignSource::builtin(), &[]).unwrap();
        let a = Analysis::full(&d).unwrap();
        let (limits, _) = limits_from_checks(&d, &a);
        let spec = OptimizeSpec::from_design(&d);
        let (p, _) = build_problem(&d, &spec, &limits, &a.trajectories).unwrap();
        // r1, r3, r4 at (1, 0, 1) of their bounds.
        let bad = vec![1.0, 0.0, 1.0];
        assert!(
            p.evaluate_design(&bad).is_err(),
            "the corner must not assemble"
        );
        let (xi, r) = assemble(&p, &bad, &SqpSettings::default());
        assert!(p.evaluate_design(&xi).is_ok(), "{r:?}");
        let worst = AssemblyProblem { problem: &p }
            .rows(&xi)
            .into_iter()
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(worst <= -PHASE_ONE_DEPTH + 1e-6, "worst row {worst}");
    }
}
