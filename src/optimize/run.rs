//! The optimizer's run on a design's cam: the problem built (`build`), the global phase by the
//! method the specification names (`solve::multistart`, or `solve::swarm` then the local method), the
//! local SQP method (`solve::sqp`), and the outcome's report (`report`); with its progress.

use super::build::build_problem;
use super::outcome::{self, OptimizeOutcome};
use super::problem::CamProblem;
use super::{LoadLimits, OptimizeError, OptimizeSpec};
use crate::design::Design;
use crate::design::GlobalMethod;
use crate::solve::multistart::{self, StartRun};
use crate::solve::problem::{GlobalProblem, SearchProgress};
use crate::solve::sqp;
use crate::solve::swarm::{self, SwarmSettings};
use std::sync::Arc;

/// Progress of a run, for a progress bar.
#[derive(Debug, Clone, Copy)]
pub enum Progress {
    /// The swarm finished an iteration.
    Global {
        /// Iteration number.
        iteration: u64,
        /// Of how many.
        of: u64,
        /// Best penalty cost so far.
        best_cost: f64,
    },
    /// The local phase took an iteration.
    Local {
        /// Which start (0: swarm's best, 1: the starting design).
        start: usize,
    },
    /// With the roller chosen from the catalog: one candidate roller's optimization finished.
    Roller {
        /// Candidates finished.
        done: usize,
        /// Of how many.
        of: usize,
    },
}

/// A specification the optimizer can run: at least one variable and one objective term.
pub(crate) fn check_spec(spec: &OptimizeSpec) -> Result<(), OptimizeError> {
    if spec.variables.is_empty() || spec.terms.is_empty() {
        return Err(OptimizeError::Spec(
            "needs at least one variable and one objective term".into(),
        ));
    }
    Ok(())
}

/// The SQP method's settings, validated.
pub(crate) fn sqp_settings() -> Result<sqp::SqpSettings, OptimizeError> {
    let settings = sqp::SqpSettings::default();
    settings
        .validate()
        .map_err(|e| OptimizeError::Spec(format!("SQP settings: {e}")))?;
    Ok(settings)
}

impl From<SearchProgress> for Progress {
    fn from(p: SearchProgress) -> Self {
        match p {
            SearchProgress::Global {
                iteration,
                of,
                best_cost,
            } => Progress::Global {
                iteration,
                of,
                best_cost,
            },
            SearchProgress::Local { start } => Progress::Local { start },
        }
    }
}

/// The outcome of local runs from several starts (the multi-start's, or a continuation's): the best
/// feasible run is the optimum and the others are the global phase (`multistart::from_multistart`),
/// reported with `spec`'s global method; `progress` hears which start was chosen.
pub(crate) fn outcome_of_runs(
    problem: &CamProblem,
    design: &Design,
    spec: &OptimizeSpec,
    xi0: &[f64],
    runs: Vec<StartRun>,
    tol: f64,
    progress: &(dyn Fn(Progress) + Send + Sync),
) -> Result<OptimizeOutcome, OptimizeError> {
    let (global, chosen) = multistart::from_multistart(problem, xi0, runs, tol);
    if let Some((k, _, _)) = &chosen {
        progress(Progress::Local { start: *k });
    }
    let evaluations = problem.evaluations();
    outcome::build(
        problem,
        design,
        spec,
        xi0,
        &global,
        chosen.into_iter().collect(),
        evaluations,
    )
}

/// Runs the optimizer on the design's cam of `spec.joint` (`traj`: that joint's trajectories, from the
/// design's analysis: `joint::trajectories`).
pub fn optimize(
    design: &Design,
    traj: &crate::stages::trajectory::JointTrajectories,
    spec: &OptimizeSpec,
    limits: &LoadLimits,
    progress: Arc<dyn Fn(Progress) + Send + Sync>,
) -> Result<OptimizeOutcome, OptimizeError> {
    check_spec(spec)?;
    let (problem, xi0) = build_problem(design, spec, limits, traj)?;
    let settings = sqp_settings()?;
    let tol = settings.feasibility_tol * 1e3;
    let heard = progress.clone();
    let search: Arc<dyn Fn(SearchProgress) + Send + Sync> = Arc::new(move |p| heard(p.into()));
    if spec.global == GlobalMethod::Multistart {
        let runs =
            multistart::multistart(&problem, &xi0, spec.seed, spec.starts, &settings, &*search);
        return outcome_of_runs(&problem, design, spec, &xi0, runs, tol, &*progress);
    }
    let swarm_settings = SwarmSettings {
        seed: spec.seed,
        particles: spec.particles,
        iterations: spec.iterations,
    };
    let global = swarm::particle_swarm(&problem, swarm_settings, search.clone())?;
    let runs = swarm::local_after_swarm(&problem, &xi0, &global, &settings, tol, &*search);
    let evaluations = problem.evaluations();
    outcome::build(&problem, design, spec, &xi0, &global, runs, evaluations)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// The multi-start reaches the same optimum from 30 seeds on the reference design (the issue's
    /// target; SLSQP from 30 random starts found it 17 times): the cam size to 1e-8 relative and every
    /// variable to 1e-6. Runs that converge to the same KKT point differ by what the feasibility
    /// tolerance (1e-9 in scaled constraint units) leaves open: 1.7e-9 of the cam size at worst here.
    #[test]
    fn the_same_optimum_from_every_seed() {
        use crate::design::{load_design, DesignSource};
        use crate::optimize::{limits_from_checks, optimize, OptimizeSpec, Status};
        use crate::stages::analysis::Analysis;
        let d = load_design(&DesignSource::builtin(), &[]).unwrap();
        let a = Analysis::full(&d).unwrap();
        let (limits, _) = limits_from_checks(&d, &a);
        let quiet: Arc<dyn Fn(Progress) + Send + Sync> = Arc::new(|_| {});
        let mut first: Option<(Vec<f64>, f64)> = None;
        for seed in 1..=30 {
            let mut spec = OptimizeSpec::from_design(&d);
            spec.seed = seed;
            let o = optimize(&d, &a.trajectories, &spec, &limits, quiet.clone()).unwrap();
            assert!(
                matches!(o.result, Status::Optimal),
                "seed {seed}: {:?}",
                o.result
            );
            assert_same_optimum(seed, &o, &mut first);
        }
    }

    /// Holds the optimum `o` of seed `seed` to the first seed's (`first`, set by the first call): the
    /// cam size to 1e-8 relative and every variable to 1e-6.
    pub(crate) fn assert_same_optimum(
        seed: u64,
        o: &crate::optimize::OptimizeOutcome,
        first: &mut Option<(Vec<f64>, f64)>,
    ) {
        let vars: Vec<f64> = o.optimum.variables.iter().map(|v| v.value_si).collect();
        let size = o.optimum.objective_terms[0].value_si;
        match first {
            None => *first = Some((vars, size)),
            Some((v0, s0)) => {
                assert!(
                    (size - *s0).abs() <= 1e-8 * *s0,
                    "seed {seed}: {size} vs {s0}"
                );
                for (a, b) in vars.iter().zip(v0.iter()) {
                    assert!(
                        (a - b).abs() <= 1e-6 * b.abs(),
                        "seed {seed}: {vars:?} vs {v0:?}"
                    );
                }
            }
        }
    }
}
