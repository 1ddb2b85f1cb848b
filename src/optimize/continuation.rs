//! The local method from given starts, without a global search: for a family of neighbouring problems
//! whose members' optima lie close together, where a neighbour's optimum is the start that matters
//! (the points of a Pareto front, one force limit after the other; the rollers of a roller choice
//! after the first). Each start runs the SQP method (through phase one where the linkage does not
//! assemble), the starting design too when asked, so that the optimum is never worse than the design
//! as given; the best feasible run wins as in the multi-start (`outcome_of_runs`), whose report it shares
//! with the method named [`GlobalMethod::Neighbours`].

use super::{build_problem, LoadLimits, OptimizeError, OptimizeOutcome, OptimizeSpec};
use crate::design::Design;
use crate::design::GlobalMethod;
use crate::solve::multistart::run_from;

/// The normalised variables of an outcome's optimum (the start its neighbours take).
pub fn optimum_point(spec: &OptimizeSpec, o: &OptimizeOutcome) -> Vec<f64> {
    spec.variables
        .iter()
        .zip(&o.optimum.variables)
        .map(|(b, v)| b.normalised(v.value_si).clamp(0.0, 1.0))
        .collect()
}

/// Optimizes `design` by the local method from `starts` (normalised design variables, e.g.
/// [`optimum_point`] of a neighbouring problem), and first from the design's own starting point when
/// `from_design`, one after the other.
pub fn optimize_from(
    design: &Design,
    traj: &crate::stages::trajectory::JointTrajectories,
    spec: &OptimizeSpec,
    limits: &LoadLimits,
    starts: &[Vec<f64>],
    from_design: bool,
) -> Result<OptimizeOutcome, OptimizeError> {
    super::check_spec(spec)?;
    let (problem, xi0) = build_problem(design, spec, limits, traj)?;
    let settings = super::sqp_settings()?;
    let tol = settings.feasibility_tol * 1e3;
    let own = from_design.then_some(&xi0);
    let runs: Vec<_> = own
        .into_iter()
        .chain(starts)
        .enumerate()
        .map(|(k, xi)| run_from(&problem, k, xi, &settings))
        .collect();
    let spec = OptimizeSpec {
        global: GlobalMethod::Neighbours,
        ..spec.clone()
    };
    super::outcome_of_runs(&problem, design, &spec, &xi0, runs, tol, &|_| {})
}
