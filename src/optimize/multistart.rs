//! The global phase by multi-start: the local SQP method from the starting design and from `starts`
//! points of a Halton sequence over the normalised box, each rotated by the same seeded shift
//! (Cranley-Patterson), all in parallel (rayon). The starts are the best by penalty cost of eight times
//! as many Halton points (`screened_starts`). A start whose linkage does not assemble goes through
//! phase one first (`phase_one`). The best feasible run wins (least objective, then the lowest start
//! index); the others are the global phase (docs/optimize.md, "Method").
//!
//! The Halton sequence (bases 2, 3, 5, 7, 11: one prime per variable) fills the box evenly for any
//! number of points, so a few starts cover it better than as many random ones; the rotation by a seeded
//! uniform shift keeps that property and lets the seed vary the starts.

use super::phase_one::assemble;
use super::problem::CamProblem;
use super::sqp::{self, SqpResult, SqpSettings};
use super::Progress;
use rand::{Rng, SeedableRng};
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

/// The primes of the Halton sequence, one per variable (at most five variables).
const HALTON_BASES: [u64; 5] = [2, 3, 5, 7, 11];

/// The radical inverse of `i` in base `b`: the digits of i mirrored about the radix point.
pub fn radical_inverse(mut i: u64, b: u64) -> f64 {
    let (mut x, mut f) = (0.0, 1.0 / b as f64);
    while i > 0 {
        x += f * (i % b) as f64;
        i /= b;
        f /= b as f64;
    }
    x
}

/// `count` points of the Halton sequence in [0, 1)^n (indices 1..=count), each coordinate shifted by the
/// seed's uniform offset modulo 1.
pub fn halton_starts(count: usize, n: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let shift: Vec<f64> = (0..n).map(|_| rng.random::<f64>()).collect();
    (1..=count as u64)
        .map(|i| {
            (0..n)
                .map(|j| {
                    (radical_inverse(i, HALTON_BASES[j % HALTON_BASES.len()]) + shift[j]).fract()
                })
                .collect()
        })
        .collect()
}

/// The `starts` best of `SCREENED_PER_START` times as many Halton points (seed `seed`) by the global
/// phase's penalty cost (`global::penalty_cost`: the scaled objective plus 100 times the violation of
/// each constraint group, a large cost for a linkage that does not close), evaluated in parallel; ties
/// keep the sequence's order. A start deep in the infeasible region costs the local method many large
/// subproblems and rarely reaches the optimum: screening spends one evaluation a point to skip those.
pub fn screened_starts(problem: &CamProblem, starts: usize, seed: u64) -> Vec<Vec<f64>> {
    let points = halton_starts(starts * SCREENED_PER_START, problem.vars.len(), seed);
    let costs: Vec<f64> = points
        .par_iter()
        .map(|xi| super::global::penalty_cost(problem, xi))
        .collect();
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by(|&a, &b| costs[a].total_cmp(&costs[b]).then(a.cmp(&b)));
    order.truncate(starts);
    order.sort_unstable();
    order.into_iter().map(|k| points[k].clone()).collect()
}

/// Halton points screened per start kept (`screened_starts`).
pub const SCREENED_PER_START: usize = 8;

/// One start and its runs.
#[derive(Debug, Clone)]
pub struct StartRun {
    /// Index of the start (0: the starting design).
    pub start: usize,
    /// Phase one's run, when the start did not assemble.
    pub phase_one: Option<SqpResult>,
    /// The SQP run (`None` when phase one did not reach an assembling point).
    pub local: Option<SqpResult>,
    /// Model evaluations of this start (phase one, lifting and the SQP run).
    pub evaluations: usize,
}

/// The local SQP method from `xi` (normalised design variables), through phase one when the linkage
/// does not assemble there.
pub fn run_from(
    problem: &CamProblem,
    start: usize,
    xi: &[f64],
    settings: &SqpSettings,
) -> StartRun {
    let mut evaluations = 1;
    let (mut point, mut phase_one) = (xi.to_vec(), None);
    let mut ev = problem.evaluate_design(&point);
    if ev.is_err() {
        let (p, r) = assemble(problem, &point, settings);
        evaluations += r.evaluations + 1;
        point = p;
        phase_one = Some(r);
        ev = problem.evaluate_design(&point);
    }
    let local = ev.ok().map(|ev| {
        let r = sqp::solve(problem, &problem.lift(&point, &ev), settings);
        evaluations += r.evaluations;
        r
    });
    StartRun {
        start,
        phase_one,
        local,
        evaluations,
    }
}

/// The runs from the starting design `xi0` and from `starts` Halton points (seed `seed`), in start order.
pub fn multistart(
    problem: &CamProblem,
    xi0: &[f64],
    seed: u64,
    starts: usize,
    settings: &SqpSettings,
    progress: Arc<dyn Fn(Progress) + Send + Sync>,
) -> Vec<StartRun> {
    let mut points = vec![xi0.to_vec()];
    points.extend(screened_starts(problem, starts, seed));
    let done = AtomicUsize::new(0);
    let total = points.len() as u64;
    points
        .par_iter()
        .enumerate()
        .map(|(k, xi)| {
            let run = run_from(problem, k, xi, settings);
            let finished = done.fetch_add(1, Ordering::Relaxed) as u64 + 1;
            progress(Progress::Global {
                iteration: finished,
                of: total,
                best_cost: run.local.as_ref().map_or(f64::NAN, |r| r.objective),
            });
            run
        })
        .collect()
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;

    /// The radical inverse by hand: 6 = 110 in base 2 mirrors to 0.011 = 3/8; 5 = 12 in base 3 to
    /// 0.21 = 7/9.
    #[test]
    fn radical_inverse_by_hand() {
        assert_eq!(radical_inverse(6, 2), 0.375);
        assert!((radical_inverse(5, 3) - 7.0 / 9.0).abs() < 1e-15);
        assert_eq!(radical_inverse(0, 5), 0.0);
    }

    /// The starts fill the box evenly: every one of the 8 halves-by-coordinate of [0, 1)^3 holds
    /// 64 +- 8 of 512 points for every seed (the sequence's low discrepancy survives the shift), and
    /// the same seed gives the same points.
    #[test]
    fn halton_starts_fill_the_box() {
        for seed in [1, 7, 99] {
            let pts = halton_starts(512, 3, seed);
            assert_eq!(pts, halton_starts(512, 3, seed));
            let mut cells = [0usize; 8];
            for p in &pts {
                assert!(p.iter().all(|v| (0.0..1.0).contains(v)));
                let k = (p[0] >= 0.5) as usize
                    + 2 * (p[1] >= 0.5) as usize
                    + 4 * (p[2] >= 0.5) as usize;
                cells[k] += 1;
            }
            assert!(
                cells.iter().all(|c| c.abs_diff(64) <= 8),
                "{seed}: {cells:?}"
            );
        }
    }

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
