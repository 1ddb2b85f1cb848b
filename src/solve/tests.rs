//! The solvers through their traits alone, on a small problem with a closed-form optimum, independent
//! of the cam problem:
//!
//! ```text
//! minimise (x - 0.8)^2 + (y - 0.7)^2  subject to  x + y <= 1,  0 <= x, y <= 1,
//! the model undefined where x < 0.2 (restoration row 0.2 - x)
//! ```
//!
//! The unconstrained minimum (0.8, 0.7) violates the constraint; the optimum is its projection on
//! x + y = 1: (0.55, 0.45), objective 2 (0.25)^2 = 0.125, multiplier 2 (0.8 - 0.55) = 0.5 (the
//! gradient 2 (x - 0.8, y - 0.7) = (-0.5, -0.5) balances 0.5 (1, 1)). Values are computed by one generic
//! function at f64 and at dual numbers (the exact first derivatives), as the cam problem does.

use super::multistart::{from_multistart, halton_starts, multistart, run_from};
use super::phase_one::restore;
use super::problem::{GlobalProblem, SearchProgress};
use super::sqp::{self, FirstOrder, SmoothProblem, SqpSettings, SqpStop};
use super::swarm::{local_after_swarm, particle_swarm, SwarmSettings};
use crate::core::scalar::{gradient, seeded, Dual, Real};
use nalgebra::{DMatrix, DVector};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// The optimum (x, y), its objective and the constraint's multiplier (module doc).
const OPTIMUM: [f64; 2] = [0.55, 0.45];
const OPTIMAL_OBJECTIVE: f64 = 0.125;
const MULTIPLIER: f64 = 0.5;
/// The model is undefined where x < X_DEFINED.
const X_DEFINED: f64 = 0.2;

/// The toy problem, counting its evaluations.
#[derive(Default)]
struct Projection {
    evaluations: Arc<AtomicUsize>,
}

/// Objective and constraint row at (x, y), for f64 and dual numbers alike.
fn model<T: Real>(x: T, y: T) -> (T, T) {
    let f = (x - 0.8) * (x - 0.8) + (y - 0.7) * (y - 0.7);
    (f, x + y - 1.0)
}

impl Projection {
    fn defined(&self, x: &[f64]) -> bool {
        self.evaluations.fetch_add(1, Ordering::Relaxed);
        x[0] >= X_DEFINED
    }
}

impl SmoothProblem for Projection {
    fn dimension(&self) -> usize {
        2
    }
    fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![0.0; 2], vec![1.0; 2])
    }
    fn evaluate(&self, x: &[f64]) -> Option<(f64, Vec<f64>)> {
        self.defined(x).then(|| {
            let (f, g) = model(x[0], x[1]);
            (f, vec![g])
        })
    }
    fn has_derivatives(&self) -> bool {
        true
    }
    fn first_order(&self, x: &[f64]) -> Option<FirstOrder> {
        if !self.defined(x) {
            return None;
        }
        let (f, g) = model::<Dual<2>>(seeded(x[0], 0, 1.0), seeded(x[1], 1, 1.0));
        Some(FirstOrder {
            f: f.value(),
            g: vec![g.value()],
            grad: DVector::from_row_slice(&gradient(&f)),
            jac: DMatrix::from_row_slice(1, 2, &gradient(&g)),
        })
    }
}

impl GlobalProblem for Projection {
    fn design_dimension(&self) -> usize {
        2
    }
    fn lift(&self, xi: &[f64]) -> Option<Vec<f64>> {
        self.defined(xi).then(|| xi.to_vec())
    }
    fn penalty_cost(&self, xi: &[f64]) -> f64 {
        if !self.defined(xi) {
            return 1e4 * (1.0 + X_DEFINED - xi[0]);
        }
        let (f, g) = model(xi[0], xi[1]);
        f + 100.0 * g.max(0.0)
    }
    fn objective_if_feasible(&self, xi: &[f64]) -> Option<f64> {
        let (f, g) = model(xi[0], xi[1]);
        (self.defined(xi) && g <= 0.0).then_some(f)
    }
    fn restoration_rows(&self, xi: &[f64]) -> Vec<f64> {
        self.evaluations.fetch_add(1, Ordering::Relaxed);
        vec![X_DEFINED - xi[0]]
    }
    fn evaluation_counter(&self) -> &Arc<AtomicUsize> {
        &self.evaluations
    }
}

/// The point is the optimum to 1e-7 and its objective 0.125 to 1e-10.
fn assert_optimum(x: &[f64], objective: f64) {
    assert!(
        (x[0] - OPTIMUM[0]).abs() < 1e-7 && (x[1] - OPTIMUM[1]).abs() < 1e-7,
        "{x:?}"
    );
    assert!((objective - OPTIMAL_OBJECTIVE).abs() < 1e-10, "{objective}");
}

/// The SQP method from an infeasible point reaches the projection, with the multiplier 0.5.
#[test]
fn sqp_reaches_the_closed_form_optimum_through_the_trait() {
    let p = Projection::default();
    let r = sqp::solve(&p, &[0.3, 0.9], &SqpSettings::default());
    assert_eq!(r.stop, SqpStop::Converged, "{r:?}");
    assert_optimum(&r.x, r.objective);
    assert!((r.multipliers[0] - MULTIPLIER).abs() < 1e-6, "{r:?}");
    assert!(r.infeasibility <= 1e-9 && r.stationarity <= 1e-6, "{r:?}");
}

/// A start where the model is undefined (x = 0.05 < 0.2) goes through phase one, which stops where the
/// restoration row is at most -PHASE_ONE_DEPTH (x >= 0.25), and the local method then reaches the
/// optimum; the run's evaluations are the problem's own count.
#[test]
fn phase_one_then_the_local_method_from_where_the_model_is_undefined() {
    let p = Projection::default();
    let (xi, _) = restore(&p, &[0.05, 0.1], &SqpSettings::default());
    let depth = crate::core::tolerance::PHASE_ONE_DEPTH;
    assert!(xi[0] >= X_DEFINED + depth - 1e-6, "{xi:?}");
    let q = Projection::default();
    let run = run_from(&q, 0, &[0.05, 0.1], &SqpSettings::default());
    assert!(run.phase_one.is_some());
    let local = run.local.expect("phase one reached the defined region");
    assert_eq!(local.stop, SqpStop::Converged, "{local:?}");
    assert_optimum(&local.x, local.objective);
    // run_from counts all but phase one's first look at the rows.
    assert_eq!(run.evaluations + 1, q.evaluations());
}

/// The multi-start (seeded Halton starts, one of them undefined) and the swarm followed by the local
/// method both end at the closed-form optimum, and the global phase's record is consistent: the
/// multi-start's other starts are its history, the swarm has one row per iteration.
#[test]
fn multistart_and_swarm_find_the_closed_form_optimum() {
    let settings = SqpSettings::default();
    let heard = Mutex::new(0usize);
    let progress = |_: SearchProgress| *heard.lock().unwrap() += 1;
    let p = Projection::default();
    let runs = multistart(&p, &[0.05, 0.05], 7, 4, &settings, &progress);
    assert_eq!(runs.len(), 5);
    assert_eq!(*heard.lock().unwrap(), 5);
    let tol = settings.feasibility_tol * 1e3;
    let (phase, chosen) = from_multistart(&p, &[0.05, 0.05], runs, tol);
    let (_, _, r) = chosen.expect("a run was chosen");
    assert_optimum(&r.x, r.objective);
    assert_eq!(phase.history.len(), 4);
    assert!(phase.best_cost <= OPTIMAL_OBJECTIVE + 1e-9, "{phase:?}");

    let p = Projection::default();
    let swarm = SwarmSettings {
        seed: 7,
        particles: 12,
        iterations: 10,
    };
    let phase = particle_swarm(&p, swarm, Arc::new(|_| {})).unwrap();
    // One row per iteration, the initial population's first.
    assert_eq!(phase.history.len(), 10, "{phase:?}");
    assert_eq!(phase.evaluations, p.evaluations());
    let runs = local_after_swarm(&p, &[0.05, 0.05], &phase, &settings, tol, &|_| {});
    let (_, before, r) = &runs[0];
    assert!(*before >= phase.evaluations);
    assert_optimum(&r.x, r.objective);
}

/// The seeded stream is ChaCha12 of `seed_from_u64`, bit for bit what rand 0.9's `StdRng` gave
/// before rand_chacha replaced it (the optimize goldens depend on it): the first draws of seed 7 and
/// the first Halton start of seed 7 (its shift), both recorded from `StdRng::seed_from_u64(7)`.
#[test]
fn the_seeded_stream_is_the_one_the_goldens_were_made_with() {
    use rand::{RngCore, SeedableRng};
    let mut rng = rand_chacha::ChaCha12Rng::seed_from_u64(7);
    let draws: Vec<u64> = (0..4).map(|_| rng.next_u64()).collect();
    assert_eq!(
        draws,
        [
            559256596868823998,
            5664742077951270790,
            2631283358781127885,
            10007675695454462105
        ]
    );
    let first: Vec<u64> = halton_starts(1, 3, 7)[0]
        .iter()
        .map(|v| v.to_bits())
        .collect();
    assert_eq!(
        first,
        [
            4602951893682836767,
            4603943606639606390,
            4599844112274862011
        ]
    );
}
