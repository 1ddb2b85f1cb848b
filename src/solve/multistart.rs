//! The global phase by multi-start: the local SQP method from the starting point and from `starts`
//! points of a Halton sequence over the design box, each rotated by the same seeded shift
//! (Cranley-Patterson), all in parallel (rayon). The starts are the best by penalty cost of eight times
//! as many Halton points (`screened_starts`). A start where the model is undefined goes through phase
//! one first (`phase_one`). The best feasible run wins (least objective, then the lowest start index);
//! the others are the global phase (`from_multistart`; docs/optimize.md, "Method").
//!
//! The Halton sequence (bases 2, 3, 5, 7, 11: one prime per variable) fills the box evenly for any
//! number of points, so a few starts cover it better than as many random ones; the rotation by a seeded
//! uniform shift keeps that property and lets the seed vary the starts. The shift is drawn from
//! ChaCha12 (rand_chacha) seeded by `seed_from_u64`: a stream that does not change with the rand
//! crate's version.

use super::global::{GlobalIterate, GlobalPhase};
use super::phase_one::restore;
use super::problem::{GlobalProblem, SearchProgress};
use super::sqp::{self, SqpResult, SqpSettings};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha12Rng;
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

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
    let mut rng = ChaCha12Rng::seed_from_u64(seed);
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

/// `count` Halton points (`halton_starts`) mapped onto the box of the problem's design variables:
/// lo + (hi - lo) u in each coordinate (u itself in the unit box).
pub fn halton_points<P: GlobalProblem>(problem: &P, count: usize, seed: u64) -> Vec<Vec<f64>> {
    let n = problem.design_dimension();
    let (lo, hi) = problem.bounds();
    let mut points = halton_starts(count, n, seed);
    for p in &mut points {
        for (j, u) in p.iter_mut().enumerate() {
            *u = lo[j] + (hi[j] - lo[j]) * *u;
        }
    }
    points
}

/// The `starts` best of `SCREENED_PER_START` times as many Halton points (seed `seed`) by the global
/// phase's penalty cost (`GlobalProblem::penalty_cost`), evaluated in parallel; ties keep the
/// sequence's order. A start deep in the infeasible region costs the local method many large
/// subproblems and rarely reaches the optimum: screening spends one evaluation a point to skip those.
pub fn screened_starts<P: GlobalProblem>(problem: &P, starts: usize, seed: u64) -> Vec<Vec<f64>> {
    let points = halton_points(problem, starts * SCREENED_PER_START, seed);
    let costs: Vec<f64> = points
        .par_iter()
        .map(|xi| problem.penalty_cost(xi))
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
    /// Index of the start (0: the starting point).
    pub start: usize,
    /// Phase one's run, when the model was undefined at the start.
    pub phase_one: Option<SqpResult>,
    /// The SQP run (`None` when phase one did not reach a point where the model is defined).
    pub local: Option<SqpResult>,
    /// Model evaluations of this start (phase one, lifting and the SQP run).
    pub evaluations: usize,
}

/// The local SQP method from the design point `xi`, through phase one when the model is undefined
/// there.
pub fn run_from<P: GlobalProblem>(
    problem: &P,
    start: usize,
    xi: &[f64],
    settings: &SqpSettings,
) -> StartRun {
    let mut evaluations = 1;
    let (mut point, mut phase_one) = (xi.to_vec(), None);
    let mut lifted = problem.lift(&point);
    if lifted.is_none() {
        let (p, r) = restore(problem, &point, settings);
        evaluations += r.evaluations + 1;
        point = p;
        phase_one = Some(r);
        lifted = problem.lift(&point);
    }
    let local = lifted.map(|x| {
        let r = sqp::solve(problem, &x, settings);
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

/// The runs from the starting point `xi0` and from `starts` Halton points (seed `seed`), in start order;
/// `progress` hears each start finish.
pub fn multistart<P: GlobalProblem>(
    problem: &P,
    xi0: &[f64],
    seed: u64,
    starts: usize,
    settings: &SqpSettings,
    progress: &(dyn Fn(SearchProgress) + Send + Sync),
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
            progress(SearchProgress::Global {
                iteration: finished,
                of: total,
                best_cost: run.local.as_ref().map_or(f64::NAN, |r| r.objective),
            });
            run
        })
        .collect()
}

/// The multi-start's runs as the global phase and the chosen run (start index, evaluations before it,
/// the run): the best feasible run (least objective; the lowest start index among equals), else the
/// least infeasible (`tol`: the largest violation that counts as feasible). The global phase is the other
/// starts, in start order: its history holds, after each, the least penalty cost of the runs' end points
/// so far (the objective at a feasible point), and its evaluations are theirs, counted as if they ran
/// before the chosen one.
pub fn from_multistart<P: GlobalProblem>(
    problem: &P,
    xi0: &[f64],
    runs: Vec<StartRun>,
    tol: f64,
) -> (GlobalPhase, Option<(usize, usize, SqpResult)>) {
    let n = problem.design_dimension();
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
            let cost = problem.penalty_cost(&r.x[..n]);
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
        // phase one included) the starting point, reported as it stands.
        (best, best_cost) = match &chosen {
            Some((_, _, r)) => (r.x[..n].to_vec(), r.objective),
            None => (xi0.to_vec(), problem.penalty_cost(xi0)),
        };
    }
    let phase = GlobalPhase {
        best,
        best_cost,
        history,
        evaluations,
    };
    (phase, chosen)
}

#[cfg(test)]
mod tests {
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
}
