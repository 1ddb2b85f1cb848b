//! The SQP method's iterations (module `sqp`): `solve` and the state `Sqp` carried from one iteration to
//! the next, each iteration in named steps whose bodies live beside it (`linearization`, `subproblem`,
//! `kkt`, `trust_region`).

use nalgebra::DMatrix;

use super::kkt::max_violation;
use super::linearization::{
    damped_bfgs, lagrangian_gradient, lagrangian_hessian, linearize, Linearization,
};
use super::SmoothProblem;
use super::{HessianModel, SqpIterate, SqpResult, SqpSettings, SqpStop};

/// Runs the SQP method from `x0`.
pub fn solve<P: SmoothProblem>(problem: &P, x0: &[f64], settings: &SqpSettings) -> SqpResult {
    let (lo, hi) = problem.bounds();
    let x: Vec<f64> = x0
        .iter()
        .zip(lo.iter().zip(&hi))
        .map(|(v, (a, b))| v.clamp(*a, *b))
        .collect();
    let Some((lin, evaluations)) = linearize(problem, &x, settings.fd_step, &lo, &hi) else {
        return SqpResult::undefined_start(x);
    };
    let mut sqp = Sqp::new(problem, settings, (lo, hi), x, lin, evaluations);
    let mut stop = SqpStop::MaxIterations;
    let mut iterations = 0;
    for k in 0..settings.max_iterations {
        iterations = k + 1;
        if let Some(s) = sqp.iterate(k) {
            stop = s;
            break;
        }
    }
    sqp.finish(stop, iterations)
}

/// The state of an SQP run from one iteration to the next.
pub(super) struct Sqp<'a, P> {
    pub(super) problem: &'a P,
    pub(super) settings: &'a SqpSettings,
    /// Number of variables.
    pub(super) n: usize,
    /// Lower bounds of the variables.
    pub(super) lo: Vec<f64>,
    /// Upper bounds of the variables.
    pub(super) hi: Vec<f64>,
    /// The current point.
    pub(super) x: Vec<f64>,
    /// The linearisation at `x`.
    pub(super) lin: Linearization,
    /// The Hessian model B.
    pub(super) b: DMatrix<f64>,
    /// The point and multipliers (concatenated) B was computed at (finite-difference model).
    pub(super) hessian_at: Option<Vec<f64>>,
    /// The previous point and its linearisation, after a step was accepted (BFGS model).
    pub(super) previous: Option<(Vec<f64>, Linearization)>,
    /// BFGS updates made so far.
    pub(super) bfgs_updates: usize,
    /// Linearisations of this iteration's trial points (problems with exact derivatives: the trial's
    /// evaluation gives its linearisation, so an accepted step costs no further evaluation).
    pub(super) trial_linearizations: Vec<(Vec<f64>, Linearization)>,
    /// Trust radius Delta (infinity norm).
    pub(super) radius: f64,
    /// Penalty weight nu.
    pub(super) nu: f64,
    /// Multiplier estimates of the constraints.
    pub(super) lambda: Vec<f64>,
    /// The last subproblem's active set, where the next one's starts.
    pub(super) active_hint: Vec<usize>,
    /// Problem evaluations so far.
    pub(super) evaluations: usize,
    /// One record per iteration.
    pub(super) history: Vec<SqpIterate>,
}

impl<'a, P: SmoothProblem> Sqp<'a, P> {
    /// The state at the start point `x`, linearised (`lin`, after `evaluations` evaluations).
    fn new(
        problem: &'a P,
        settings: &'a SqpSettings,
        (lo, hi): (Vec<f64>, Vec<f64>),
        x: Vec<f64>,
        lin: Linearization,
        evaluations: usize,
    ) -> Self {
        let n = problem.dimension();
        let lambda = vec![0.0; lin.g.len()];
        // BFGS starts from the identity on the variables that are not linear (zero on the others, whose
        // Hessian rows are zero).
        let linear = problem.linear_variables();
        let b = DMatrix::<f64>::from_fn(n, n, |r, c| if r == c && !linear[r] { 1.0 } else { 0.0 });
        Sqp {
            problem,
            settings,
            n,
            lo,
            hi,
            x,
            lin,
            b,
            hessian_at: None,
            previous: None,
            bfgs_updates: 0,
            trial_linearizations: Vec::new(),
            radius: settings.initial_radius,
            nu: settings.initial_penalty,
            lambda,
            active_hint: Vec::new(),
            evaluations,
            history: Vec::new(),
        }
    }

    /// Iteration `k`; `Some` when the method stops there.
    fn iterate(&mut self, k: usize) -> Option<SqpStop> {
        self.update_hessian();
        let Some(step) = self.qp_step() else {
            return Some(SqpStop::SubproblemFailed);
        };
        let lambda_max = step.lambda.iter().fold(0.0f64, |a, v| a.max(*v));
        let step_norm = step.d.amax();
        // The subproblem's multipliers estimate the Lagrange multipliers, also when the trust region
        // bounds the step (its bounds carry their own multipliers): keeping an older estimate instead lets
        // the Lagrangian Hessian miss the curvature of constraints that became active since, and the
        // trust region then cannot grow along them.
        self.lambda = step.lambda;
        // The multipliers belong to the linearisation at x + d: at a KKT point of x itself the rows they
        // weigh are on their limits at x (complementarity), not only after the step.
        let kkt = self.kkt();
        self.track_multipliers(lambda_max);
        if kkt.converged(self.settings, step_norm) {
            self.record(k, kkt.infeasibility, kkt.stationarity);
            return Some(SqpStop::Converged);
        }
        let merit = self.merit_model(&step.d);
        if kkt.infeasibility <= self.settings.feasibility_tol && merit.negligible() {
            // Nothing left to gain at round-off level: a KKT point of the subproblem.
            self.record(k, kkt.infeasibility, kkt.stationarity);
            return Some(
                if kkt.stationarity <= crate::core::tolerance::KKT_STATIONARITY_ROUNDOFF {
                    SqpStop::Converged
                } else {
                    SqpStop::StepTooSmall
                },
            );
        }
        let (xt, ratio) = self.trial(&step.d, &merit);
        self.update_trust_region(xt, ratio, step_norm);
        self.record(k, max_violation(&self.lin.g), kkt.stationarity);
        (self.radius < crate::core::tolerance::STEP_NEGLIGIBLE).then_some(SqpStop::StepTooSmall)
    }

    /// Updates the Hessian model B: by BFGS after an accepted step, or by finite differences when the
    /// point or the multipliers changed since it was computed (kept where the model is undefined
    /// nearby).
    fn update_hessian(&mut self) {
        if self.settings.hessian == HessianModel::Bfgs {
            if let Some((xp, linp)) = self.previous.take() {
                let s = nalgebra::DVector::from_iterator(
                    self.n,
                    self.x.iter().zip(&xp).map(|(a, b)| a - b),
                );
                let y = lagrangian_gradient(&self.lin, &self.lambda)
                    - lagrangian_gradient(&linp, &self.lambda);
                let linear = self.problem.linear_variables();
                damped_bfgs(&mut self.b, &s, &y, &linear, self.bfgs_updates == 0);
                self.bfgs_updates += 1;
            }
            return;
        }
        let key: Vec<f64> = self.x.iter().chain(self.lambda.iter()).copied().collect();
        if self.hessian_at.as_deref() != Some(key.as_slice()) {
            if let Some((h, e)) = lagrangian_hessian(
                self.problem,
                &self.x,
                &self.lambda,
                self.settings.fd_step,
                &self.lo,
                &self.hi,
            ) {
                self.b = h;
                self.evaluations += e;
                self.hessian_at = Some(key);
            }
        }
    }

    /// Records iteration `k` with the current objective, radius and evaluation count.
    fn record(&mut self, k: usize, infeasibility: f64, stationarity: f64) {
        self.history.push(SqpIterate {
            iteration: k,
            objective: self.lin.f,
            infeasibility,
            radius: self.radius,
            stationarity,
            evaluations: self.evaluations,
        });
    }

    /// The result at the current point after `iterations` iterations, stopped by `stop`.
    fn finish(self, stop: SqpStop, iterations: usize) -> SqpResult {
        let kkt = self.kkt();
        SqpResult {
            objective: self.lin.f,
            infeasibility: kkt.infeasibility,
            constraints: self.lin.g,
            multipliers: self.lambda,
            stationarity: kkt.stationarity,
            complementarity: kkt.complementarity,
            x: self.x,
            stop,
            iterations,
            evaluations: self.evaluations,
            history: self.history,
        }
    }
}
