//! A trust-region SQP method (Sl1QP, Fletcher, *Practical Methods of Optimization*, ch. 12.4) for
//! smooth problems
//!
//! ```text
//! minimise f(x)  subject to  g_i(x) <= 0,  lo <= x <= hi
//! ```
//!
//! Each iteration solves the quadratic subproblem (by Goldfarb and Idnani's dual active-set method, or
//! clarabel for the elastic case: `subproblem`):
//!
//! ```text
//! minimise  grad f' d + 1/2 d' B d + nu sum s_i
//! subject to g + J d <= s,  s >= 0,  |d|_inf <= Delta,  lo <= x + d <= hi
//! ```
//!
//! (elastic slacks s keep it feasible when the linearised constraints are not), accepts the step when the
//! exact penalty phi(x) = f + nu sum max(0, g_i) decreases by more than a tenth of the predicted decrease
//! (`SqpSettings::accept_ratio`), adapts the trust radius Delta, and takes B from the damped BFGS
//! update of the Lagrangian's Hessian (or by finite differences, convexified), with the subproblem's
//! multipliers. Gradients are the problem's exact ones where it has them, else central finite
//! differences, evaluated in parallel. The result carries the KKT residuals: stationarity
//! |grad f + J' lambda| (projected on the bounds), feasibility max(0, g) and complementarity
//! max |lambda_i g_i|.
//!
//! `solve` runs the iterations of `Sqp`, each in named steps: the Hessian model at a new point or new
//! multipliers (`linearization`), the subproblem with the penalty weight raised while it pays for slack
//! at a feasible point (`subproblem`), the KKT test (`kkt`), then the step: predicted decrease, trial
//! point with a second-order correction, acceptance and the trust radius (`trust_region`). The
//! constants of the trust region and of the penalty are `SqpSettings` fields (`settings`).

mod dual_qp;
mod elastic_qp;
mod kkt;
mod linearization;
mod settings;
mod subproblem;
mod trust_region;

#[cfg(test)]
mod tests;

pub use settings::{HessianModel, SqpSettings, SqpSettingsError};

use nalgebra::DMatrix;

use kkt::max_violation;
use linearization::{
    damped_bfgs, lagrangian_gradient, lagrangian_hessian, linearize, Linearization,
};

/// A smooth constrained problem. `evaluate` returns `None` where the model is undefined (for a linkage:
/// it does not assemble); the method then shrinks its step.
pub trait SmoothProblem: Sync {
    /// Number of variables.
    fn dimension(&self) -> usize;
    /// Lower and upper bounds of the variables.
    fn bounds(&self) -> (Vec<f64>, Vec<f64>);
    /// Objective and constraint values g (feasible where every g_i <= 0).
    fn evaluate(&self, x: &[f64]) -> Option<(f64, Vec<f64>)>;
    /// Variables in which the objective and every constraint are linear (their Hessian rows are zero and
    /// need no finite differences). Default: none.
    fn linear_variables(&self) -> Vec<bool> {
        vec![false; self.dimension()]
    }
    /// Whether `first_order` gives the exact first derivatives (one evaluation a linearisation instead
    /// of 1 + 2n by central differences). Default: no.
    fn has_derivatives(&self) -> bool {
        false
    }
    /// The values at `x` with their exact first derivatives (`None` where the model is undefined);
    /// called only when `has_derivatives`.
    fn first_order(&self, _x: &[f64]) -> Option<FirstOrder> {
        None
    }
}

/// A problem's values at one point with their exact first derivatives.
#[derive(Debug, Clone)]
pub struct FirstOrder {
    /// Objective value f.
    pub f: f64,
    /// Constraint values g.
    pub g: Vec<f64>,
    /// Gradient of f.
    pub grad: nalgebra::DVector<f64>,
    /// Jacobian of g (one row per constraint).
    pub jac: DMatrix<f64>,
}

/// Why the SQP method stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum SqpStop {
    /// The KKT conditions hold within tolerance.
    Converged,
    /// The trust region shrank below round-off without progress.
    StepTooSmall,
    /// The iteration cap was reached.
    MaxIterations,
    /// The model is undefined at the start point.
    UndefinedStart,
    /// The quadratic subproblem could not be solved.
    SubproblemFailed,
}

/// One iteration's record.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SqpIterate {
    /// Iteration number.
    pub iteration: usize,
    /// Objective value.
    pub objective: f64,
    /// Largest constraint violation max(0, g).
    pub infeasibility: f64,
    /// Trust radius after the iteration.
    pub radius: f64,
    /// Stationarity residual.
    pub stationarity: f64,
    /// Problem evaluations of this run so far.
    pub evaluations: usize,
}

/// The SQP result.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SqpResult {
    /// The final point.
    pub x: Vec<f64>,
    /// Objective there.
    pub objective: f64,
    /// Constraint values there.
    #[serde(skip)]
    pub constraints: Vec<f64>,
    /// Multipliers of the constraints.
    #[serde(skip)]
    pub multipliers: Vec<f64>,
    /// |grad f + J' lambda|_inf, projected on the bounds.
    pub stationarity: f64,
    /// max(0, g_i).
    pub infeasibility: f64,
    /// max |lambda_i g_i|.
    pub complementarity: f64,
    /// Why it stopped.
    pub stop: SqpStop,
    /// Iterations taken.
    pub iterations: usize,
    /// Problem evaluations used.
    pub evaluations: usize,
    /// The history.
    pub history: Vec<SqpIterate>,
}

impl SqpResult {
    /// The result when the model is undefined at the (clamped) start point `x`, after one evaluation.
    fn undefined_start(x: Vec<f64>) -> Self {
        SqpResult {
            x,
            objective: f64::NAN,
            constraints: Vec::new(),
            multipliers: Vec::new(),
            stationarity: f64::NAN,
            infeasibility: f64::NAN,
            complementarity: f64::NAN,
            stop: SqpStop::UndefinedStart,
            iterations: 0,
            evaluations: 1,
            history: Vec::new(),
        }
    }
}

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
struct Sqp<'a, P> {
    problem: &'a P,
    settings: &'a SqpSettings,
    /// Number of variables.
    n: usize,
    /// Lower bounds of the variables.
    lo: Vec<f64>,
    /// Upper bounds of the variables.
    hi: Vec<f64>,
    /// The current point.
    x: Vec<f64>,
    /// The linearisation at `x`.
    lin: Linearization,
    /// The Hessian model B.
    b: DMatrix<f64>,
    /// The point and multipliers (concatenated) B was computed at (finite-difference model).
    hessian_at: Option<Vec<f64>>,
    /// The previous point and its linearisation, after a step was accepted (BFGS model).
    previous: Option<(Vec<f64>, Linearization)>,
    /// BFGS updates made so far.
    bfgs_updates: usize,
    /// Linearisations of this iteration's trial points (problems with exact derivatives: the trial's
    /// evaluation gives its linearisation, so an accepted step costs no further evaluation).
    trial_linearizations: Vec<(Vec<f64>, Linearization)>,
    /// Trust radius Delta (infinity norm).
    radius: f64,
    /// Penalty weight nu.
    nu: f64,
    /// Multiplier estimates of the constraints.
    lambda: Vec<f64>,
    /// The last subproblem's active set, where the next one's starts.
    active_hint: Vec<usize>,
    /// Problem evaluations so far.
    evaluations: usize,
    /// One record per iteration.
    history: Vec<SqpIterate>,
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
