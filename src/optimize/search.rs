//! The cam problem as the solvers' global phase searches it (`solve::problem::GlobalProblem`): the
//! normalised design variables xi in [0, 1]^n, lifted to the SQP form by the epigraph variables at
//! their peaks (`CamProblem::lift`), an exact-penalty cost for the swarm and the multi-start's
//! screening,
//!
//! ```text
//! cost(xi) = objective(xi) + PENALTY * sum over constraint groups of max(0, max_i g_i(xi))
//! ```
//!
//! and for a linkage that does not assemble, ASSEMBLY_COST * (1 + how far it is from assembling); and
//! phase one's restoration rows, the assembly rows (docs/optimize.md, "Phase one"):
//!
//! ```text
//! (c_i / r3)^2 - (1 - m)^2  at every sample i,  m = ASSEMBLY_MARGIN
//! ```
//!
//! with c = r1 sin(theta1 - theta2) + r4 sin(theta4 - theta2) - e the pin's distance from the guide
//! (defined for every candidate, assembling or not): all below zero where the loop closes at every
//! sample.

use super::evaluate::{Candidate, Group};
use super::problem::CamProblem;
use crate::core::tolerance::{ASSEMBLY_MARGIN, CONSTRAINT_SATISFIED};
use crate::solve::problem::GlobalProblem;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

/// Penalty weight per unit of scaled constraint violation.
pub const PENALTY: f64 = 100.0;
/// Cost of a linkage that does not assemble, per unit of its distance from assembling (plus one).
pub const ASSEMBLY_COST: f64 = 1e4;

impl CamProblem {
    /// The assembly rows (c_i / r3)^2 - (1 - m)^2 of the normalised design point `xi` (module doc).
    pub fn assembly_rows(&self, xi: &[f64]) -> Vec<f64> {
        self.evaluations.fetch_add(1, Ordering::Relaxed);
        let s = self.settings(xi);
        let c = Candidate::of(&s);
        let margin = 1.0 - ASSEMBLY_MARGIN;
        let mut rows = Vec::with_capacity(self.samples.len());
        for leg in &self.samples.legs {
            for sample in &leg.points {
                let theta4 = c.crank_offset_rad + sample.hip_rad[0];
                let q = c.linkage.pin_offset_m(theta4) / c.linkage.r3_m;
                rows.push(q * q - margin * margin);
            }
        }
        rows
    }
}

impl GlobalProblem for CamProblem {
    fn design_dimension(&self) -> usize {
        self.vars.len()
    }

    fn lift(&self, xi: &[f64]) -> Option<Vec<f64>> {
        let ev = self.evaluate_design(xi).ok()?;
        Some(CamProblem::lift(self, xi, &ev))
    }

    fn penalty_cost(&self, xi: &[f64]) -> f64 {
        match self.evaluate_design(xi) {
            Err(na) => ASSEMBLY_COST * (1.0 + na.amount),
            Ok(ev) => {
                // Each group's worst violation (0 when satisfied), summed in the groups' order.
                let mut worst = [0.0f64; Group::ALL.len()];
                for (g, grp) in ev.g.iter().zip(&ev.groups) {
                    let w = &mut worst[grp.index()];
                    *w = w.max(*g);
                }
                self.objective(&ev) + PENALTY * worst.iter().sum::<f64>()
            }
        }
    }

    fn objective_if_feasible(&self, xi: &[f64]) -> Option<f64> {
        self.evaluate_design(xi)
            .ok()
            .filter(|ev| ev.g.iter().all(|g| *g <= CONSTRAINT_SATISFIED))
            .map(|ev| self.objective(&ev))
    }

    fn restoration_rows(&self, xi: &[f64]) -> Vec<f64> {
        self.assembly_rows(xi)
    }

    fn evaluation_counter(&self) -> &Arc<AtomicUsize> {
        &self.evaluations
    }
}

#[cfg(test)]
mod tests {
    use crate::core::tolerance::PHASE_ONE_DEPTH;
    use crate::design::{load_design, DesignSource};
    use crate::optimize::{build_problem, limits_from_checks, OptimizeSpec};
    use crate::solve::phase_one::restore;
    use crate::solve::sqp::SqpSettings;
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
        let (xi, r) = restore(&p, &bad, &SqpSettings::default());
        assert!(p.evaluate_design(&xi).is_ok(), "{r:?}");
        let worst = p
            .assembly_rows(&xi)
            .into_iter()
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(worst <= -PHASE_ONE_DEPTH + 1e-6, "worst row {worst}");
    }
}
