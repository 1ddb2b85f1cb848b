//! The seeded global phase. By default a multi-start of the local SQP method (`multistart`), whose
//! runs other than the chosen one this module turns into the phase's record (`from_multistart`); or
//! argmin's particle swarm (Zambrano-Bigiarini et al., SPSO 2011) over the normalised box, on an
//! exact-penalty cost, evaluated in parallel (argmin's rayon `bulk_cost`).
//!
//! cost(xi) = objective(xi) + PENALTY * sum over constraint groups of max(0, max_i g_i(xi)),
//! and for a linkage that does not assemble, ASSEMBLY_COST * (1 + how far it is from assembling).

use super::evaluate::Group;
use super::multistart::StartRun;
use super::problem::CamProblem;
use super::sqp::SqpResult;
use super::Progress;
use crate::design::GlobalMethod;
use argmin::core::observers::{Observe, ObserverMode};
use argmin::core::{CostFunction, Error, Executor, PopulationState, State, KV};
use argmin::solver::particleswarm::{Particle, ParticleSwarm};
use rand::SeedableRng;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// Penalty weight per unit of scaled constraint violation.
pub const PENALTY: f64 = 100.0;
/// Cost of a linkage that does not assemble, per unit of its distance from assembling (plus one).
pub const ASSEMBLY_COST: f64 = 1e4;

struct PenaltyCost<'a> {
    problem: &'a CamProblem,
}

/// The penalty cost of a normalised design point.
pub fn penalty_cost(problem: &CamProblem, xi: &[f64]) -> f64 {
    match problem.evaluate_design(xi) {
        Err(na) => ASSEMBLY_COST * (1.0 + na.amount),
        Ok(ev) => {
            // Each group's worst violation (0 when satisfied), summed in the groups' order.
            let mut worst = [0.0f64; Group::ALL.len()];
            for (g, grp) in ev.g.iter().zip(&ev.groups) {
                let w = &mut worst[grp.index()];
                *w = w.max(*g);
            }
            problem.objective(&ev) + PENALTY * worst.iter().sum::<f64>()
        }
    }
}

impl CostFunction for PenaltyCost<'_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, xi: &Self::Param) -> Result<f64, Error> {
        Ok(penalty_cost(self.problem, xi))
    }
}

struct ProgressObserver {
    report: Arc<dyn Fn(Progress) + Send + Sync>,
    total: u64,
    evaluations: Arc<AtomicUsize>,
    history: Arc<Mutex<Vec<GlobalIterate>>>,
}

/// One iteration of the swarm: the best penalty cost so far and the model evaluations spent so far.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GlobalIterate {
    /// Swarm iteration (0: the initial population).
    pub iteration: u64,
    /// Model evaluations of the problem so far (the problem's own counter).
    pub evaluations: usize,
    /// Best penalty cost so far.
    pub best_cost: f64,
}

/// What the global phase found.
#[derive(Debug, Clone)]
pub struct GlobalPhase {
    /// How it searched.
    pub method: GlobalMethod,
    /// The best point (normalised variables).
    pub best: Vec<f64>,
    /// Its penalty cost.
    pub best_cost: f64,
    /// The best cost after each iteration (swarm) or each start (multi-start).
    pub history: Vec<GlobalIterate>,
    /// Model evaluations the phase spent.
    pub evaluations: usize,
}

/// The multi-start's runs as the global phase and the chosen run (start index, evaluations before it,
/// the run): the best feasible run (least objective; the lowest start index among equals), else the
/// least infeasible. The global phase is the other starts, in start order: its history holds, after
/// each, the least penalty cost of the runs' end points so far (the scaled objective at a feasible
/// point), and its evaluations are theirs, counted as if they ran before the chosen one.
pub fn from_multistart(
    problem: &CamProblem,
    xi0: &[f64],
    runs: Vec<StartRun>,
    tol: f64,
) -> (GlobalPhase, Option<(usize, usize, SqpResult)>) {
    let n = problem.vars.len();
    let feasible = |r: &SqpResult| r.infeasibility <= tol;
    let chosen = runs
        .iter()
        .filter_map(|s| s.local.as_ref().map(|r| (s.start, r)))
        .min_by(|(ka, a), (kb, b)| {
            feasible(b)
                .cmp(&feasible(a))
                .then(if feasible(a) && feasible(b) {
                    a.objective.total_cmp(&b.objective)
                } else {
                    a.infeasibility.total_cmp(&b.infeasibility)
                })
                .then(ka.cmp(kb))
        })
        .map(|(k, _)| k);
    let mut history = Vec::new();
    let mut evaluations = 0;
    let (mut best, mut best_cost) = (Vec::new(), f64::INFINITY);
    let mut picked = None;
    for run in runs {
        if Some(run.start) == chosen {
            picked = Some(run);
            continue;
        }
        evaluations += run.evaluations;
        if let Some(r) = &run.local {
            let cost = penalty_cost(problem, &r.x[..n]);
            if cost < best_cost {
                (best, best_cost) = (r.x[..n].to_vec(), cost);
            }
        }
        if best_cost.is_finite() {
            history.push(GlobalIterate {
                iteration: run.start as u64,
                evaluations,
                best_cost,
            });
        }
    }
    let chosen = picked.and_then(|run| {
        let before = evaluations + run.phase_one.as_ref().map_or(0, |p| p.evaluations + 1);
        run.local.map(|r| (run.start, before, r))
    });
    if best.is_empty() {
        // No other run ended anywhere: the chosen run's point, or (when no run could start at all,
        // phase one included) the starting design, reported as it stands.
        (best, best_cost) = match &chosen {
            Some((_, _, r)) => (r.x[..n].to_vec(), r.objective),
            None => (xi0.to_vec(), penalty_cost(problem, xi0)),
        };
    }
    let phase = GlobalPhase {
        method: GlobalMethod::Multistart,
        best,
        best_cost,
        history,
        evaluations,
    };
    (phase, chosen)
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
        (self.report)(Progress::Global {
            iteration: state.get_iter(),
            of: self.total,
            best_cost: state.get_best_cost(),
        });
        Ok(())
    }
}

/// The best point the swarm found, its cost and the history of the best cost.
pub fn particle_swarm(
    problem: &CamProblem,
    seed: u64,
    particles: usize,
    iterations: u64,
    report: Arc<dyn Fn(Progress) + Send + Sync>,
) -> Result<GlobalPhase, String> {
    let history = Arc::new(Mutex::new(Vec::new()));
    let n = problem.vars.len();
    let solver = ParticleSwarm::new((vec![0.0; n], vec![1.0; n]), particles)
        .with_rng_generator(rand::rngs::StdRng::seed_from_u64(seed));
    let result = Executor::new(PenaltyCost { problem }, solver)
        .configure(|s| s.max_iters(iterations))
        .add_observer(
            ProgressObserver {
                report,
                total: iterations,
                evaluations: problem.evaluations.clone(),
                history: history.clone(),
            },
            ObserverMode::Always,
        )
        .run()
        .map_err(|e| format!("particle swarm failed: {e}"))?;
    let best = result
        .state()
        .get_best_param()
        .ok_or("particle swarm returned no best point")?;
    let history = history.lock().map(|h| h.clone()).unwrap_or_default();
    Ok(GlobalPhase {
        method: GlobalMethod::Swarm,
        best: best.position.clone(),
        best_cost: result.state().get_best_cost(),
        history,
        evaluations: problem.evaluations.load(Ordering::Relaxed),
    })
}
