//! The global phase by argmin's particle swarm (Zambrano-Bigiarini et al., SPSO 2011) over the box of
//! the design variables, on the problem's penalty cost (`GlobalProblem::penalty_cost`), evaluated in
//! parallel (argmin's rayon `bulk_cost`), seeded: the swarm draws from ChaCha12 (rand_chacha) seeded by
//! `seed_from_u64`, a stream that does not change with the rand crate's version. Then the local method
//! from the swarm's best point, and from the starting point when that first run does not settle it
//! (`swarm_then_local`).

use super::global::{GlobalIterate, GlobalPhase};
use super::multistart::run_from;
use super::problem::{GlobalProblem, SearchProgress};
use super::sqp::{SqpResult, SqpSettings, SqpStop};
use argmin::core::observers::{Observe, ObserverMode};
use argmin::core::{CostFunction, Error, Executor, PopulationState, State, KV};
use argmin::solver::particleswarm::{Particle, ParticleSwarm};
use rand::SeedableRng;
use rand_chacha::ChaCha12Rng;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// Why the swarm could not run (an internal failure, not an outcome).
#[derive(Debug, thiserror::Error)]
pub enum SwarmError {
    /// argmin's executor failed.
    #[error("particle swarm failed: {0}")]
    Failed(Error),
    /// The swarm ended without a best particle.
    #[error("particle swarm returned no best point")]
    NoBest,
}

/// The swarm's settings: seed, particles and iterations.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SwarmSettings {
    /// Seed of the swarm's random stream.
    pub seed: u64,
    /// Particles.
    pub particles: usize,
    /// Iterations.
    pub iterations: u64,
}

struct PenaltyCost<'a, P> {
    problem: &'a P,
}

impl<P: GlobalProblem> CostFunction for PenaltyCost<'_, P> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, xi: &Self::Param) -> Result<f64, Error> {
        Ok(self.problem.penalty_cost(xi))
    }
}

/// Records the best cost after each iteration, with the problem's evaluations so far, and reports it.
struct ProgressObserver {
    report: Arc<dyn Fn(SearchProgress) + Send + Sync>,
    total: u64,
    evaluations: Arc<AtomicUsize>,
    history: Arc<Mutex<Vec<GlobalIterate>>>,
}

impl Observe<PopulationState<Particle<Vec<f64>, f64>, f64>> for ProgressObserver {
    fn observe_iter(
        &mut self,
        state: &PopulationState<Particle<Vec<f64>, f64>, f64>,
        _kv: &KV,
    ) -> Result<(), Error> {
        if let Ok(mut h) = self.history.lock() {
            h.push(GlobalIterate {
                iteration: state.get_iter(),
                evaluations: self.evaluations.load(Ordering::Relaxed),
                best_cost: state.get_best_cost(),
            });
        }
        (self.report)(SearchProgress::Global {
            iteration: state.get_iter(),
            of: self.total,
            best_cost: state.get_best_cost(),
        });
        Ok(())
    }
}

/// The best point the swarm found in the box of the design variables, its cost and the history of
/// the best cost; `report` hears each iteration.
pub fn particle_swarm<P: GlobalProblem>(
    problem: &P,
    swarm: SwarmSettings,
    report: Arc<dyn Fn(SearchProgress) + Send + Sync>,
) -> Result<GlobalPhase, SwarmError> {
    let history = Arc::new(Mutex::new(Vec::new()));
    let n = problem.design_dimension();
    let (mut lo, mut hi) = problem.bounds();
    lo.truncate(n);
    hi.truncate(n);
    let solver = ParticleSwarm::new((lo, hi), swarm.particles)
        .with_rng_generator(ChaCha12Rng::seed_from_u64(swarm.seed));
    let result = Executor::new(PenaltyCost { problem }, solver)
        .configure(|s| s.max_iters(swarm.iterations))
        .add_observer(
            ProgressObserver {
                report,
                total: swarm.iterations,
                evaluations: problem.evaluation_counter().clone(),
                history: history.clone(),
            },
            ObserverMode::Always,
        )
        .run()
        .map_err(SwarmError::Failed)?;
    let best = result.state().get_best_param().ok_or(SwarmError::NoBest)?;
    let history = history.lock().map(|h| h.clone()).unwrap_or_default();
    Ok(GlobalPhase {
        best: best.position.clone(),
        best_cost: result.state().get_best_cost(),
        history,
        evaluations: problem.evaluations(),
    })
}

/// The local method after the swarm: from the swarm's best point (start 0), then from the starting
/// point `xi0` (start 1) unless the first run ended at a feasible KKT point (largest violation at most
/// `tol`) no worse than `xi0`'s objective where `xi0` is feasible
/// (`GlobalProblem::objective_if_feasible`, within `OBJECTIVE_NO_WORSE`). The runs (start index, the
/// problem's evaluations when it began, the run), best first: feasible with the least objective, else
/// the least infeasible; `progress` hears each.
pub fn local_after_swarm<P: GlobalProblem>(
    problem: &P,
    xi0: &[f64],
    swarm: &GlobalPhase,
    settings: &SqpSettings,
    tol: f64,
    progress: &(dyn Fn(SearchProgress) + Send + Sync),
) -> Vec<(usize, usize, SqpResult)> {
    // The starting point's objective when it is feasible: the optimum may not be worse.
    let start_objective = problem.objective_if_feasible(xi0);
    let mut runs: Vec<(usize, usize, SqpResult)> = Vec::new();
    for (k, start) in [swarm.best.clone(), xi0.to_vec()].into_iter().enumerate() {
        // The second start, the starting point itself, is needed only when the first run did not end
        // at a feasible KKT point at least as good as the starting point.
        if let Some((_, _, first)) = runs.first() {
            let settled = first.stop == SqpStop::Converged
                && first.infeasibility <= tol
                && start_objective.is_none_or(|f0| {
                    first.objective <= f0 + crate::core::tolerance::OBJECTIVE_NO_WORSE
                });
            if settled {
                break;
            }
        }
        // A start where the model is undefined goes through phase one first.
        let before = problem.evaluations();
        let Some(r) = run_from(problem, k, &start, settings).local else {
            continue;
        };
        progress(SearchProgress::Local { start: k });
        runs.push((k, before, r));
    }
    // Best: feasible with the least objective; otherwise the least infeasible.
    runs.sort_by(|a, b| {
        let fa = a.2.infeasibility <= tol;
        let fb = b.2.infeasibility <= tol;
        fb.cmp(&fa).then(if fa && fb {
            a.2.objective.total_cmp(&b.2.objective)
        } else {
            a.2.infeasibility.total_cmp(&b.2.infeasibility)
        })
    });
    runs
}
