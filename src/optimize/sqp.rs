//! A trust-region SQP method (Sl1QP, Fletcher, *Practical Methods of Optimization*, ch. 12.4) for
//! smooth problems
//!
//! ```text
//! minimise f(x)  subject to  g_i(x) <= 0,  lo <= x <= hi
//! ```
//!
//! Each iteration solves the quadratic subproblem with clarabel:
//!
//! ```text
//! minimise  grad f' d + 1/2 d' B d + nu sum s_i
//! subject to g + J d <= s,  s >= 0,  |d|_inf <= Delta,  lo <= x + d <= hi
//! ```
//!
//! (elastic slacks s keep it feasible when the linearised constraints are not), accepts the step when the
//! exact penalty phi(x) = f + nu sum max(0, g_i) decreases by at least a tenth of the predicted decrease,
//! adapts the trust radius Delta, and takes B as the Hessian of the Lagrangian by finite differences
//! (convexified), with the subproblem's multipliers. Gradients are central finite differences, evaluated in parallel. The result
//! carries the KKT residuals: stationarity |grad f + J' lambda| (projected on the bounds), feasibility
//! max(0, g) and complementarity max |lambda_i g_i|.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus};
use nalgebra::{DMatrix, DVector};
use rayon::prelude::*;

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
}

/// Settings of the SQP method.
#[derive(Debug, Clone)]
pub struct SqpSettings {
    /// Iteration cap.
    pub max_iterations: usize,
    /// Stationarity tolerance (objective units per variable unit).
    pub stationarity_tol: f64,
    /// Feasibility tolerance (constraint units).
    pub feasibility_tol: f64,
    /// Finite-difference step (variable units).
    pub fd_step: f64,
    /// Initial trust radius (variable units, infinity norm).
    pub initial_radius: f64,
}

impl Default for SqpSettings {
    fn default() -> Self {
        SqpSettings {
            max_iterations: 200,
            stationarity_tol: crate::tolerance::KKT_STATIONARITY,
            feasibility_tol: crate::tolerance::KKT_FEASIBILITY,
            fd_step: crate::tolerance::FD_STEP_RELATIVE,
            initial_radius: 0.1,
        }
    }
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

#[derive(Clone)]
struct Linearization {
    f: f64,
    g: Vec<f64>,
    grad: DVector<f64>,
    jac: DMatrix<f64>,
}

fn linearize<P: SmoothProblem>(
    p: &P,
    x: &[f64],
    h: f64,
    lo: &[f64],
    hi: &[f64],
) -> Option<(Linearization, usize)> {
    let (f, g) = p.evaluate(x)?;
    let n = x.len();
    let m = g.len();
    // Central differences where both sides are inside the bounds, one-sided at a bound.
    let cols: Vec<Option<(f64, Vec<f64>)>> = (0..n)
        .into_par_iter()
        .map(|j| {
            // Central differences, also across a bound (the model is defined a step beyond it); one-sided
            // inside the bounds only where the model is not.
            let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
            let step = h * (1.0 + x[j].abs());
            xp[j] = x[j] + step;
            xm[j] = x[j] - step;
            let (up, dn, (fp, gp), (fm, gm)) = match (p.evaluate(&xp), p.evaluate(&xm)) {
                (Some(a), Some(b)) => (xp[j], xm[j], a, b),
                _ => {
                    xp[j] = (x[j] + step).min(hi[j]);
                    xm[j] = (x[j] - step).max(lo[j]);
                    (xp[j], xm[j], p.evaluate(&xp)?, p.evaluate(&xm)?)
                }
            };
            let d = up - dn;
            let col: Vec<f64> = gp.iter().zip(&gm).map(|(a, b)| (a - b) / d).collect();
            Some(((fp - fm) / d, col))
        })
        .collect();
    let mut grad = DVector::zeros(n);
    let mut jac = DMatrix::zeros(m, n);
    for (j, c) in cols.into_iter().enumerate() {
        let (df, col) = c?;
        grad[j] = df;
        for i in 0..m {
            jac[(i, j)] = col[i];
        }
    }
    Some((Linearization { f, g, grad, jac }, 1 + 2 * n))
}

fn violation(g: &[f64]) -> f64 {
    g.iter().map(|v| v.max(0.0)).sum()
}

fn max_violation(g: &[f64]) -> f64 {
    g.iter().fold(0.0f64, |a, v| a.max(*v))
}

/// Solves the elastic QP subproblem; returns the step d and the constraint multipliers.
#[allow(clippy::too_many_arguments)]
fn subproblem(
    lin: &Linearization,
    b: &DMatrix<f64>,
    nu: f64,
    radius: f64,
    x: &[f64],
    lo: &[f64],
    hi: &[f64],
) -> Option<(DVector<f64>, Vec<f64>, f64)> {
    let n = x.len();
    // Rows that cannot become active within the trust region are left out: |J_i d| <= |J_i|_1 radius.
    let kept: Vec<usize> = (0..lin.g.len())
        .filter(|&i| lin.g[i] + lin.jac.row(i).iter().map(|v| v.abs()).sum::<f64>() * radius >= 0.0)
        .collect();
    let m = kept.len();
    let nv = n + m;
    // P: B in the upper-left block (upper triangle only).
    let mut p_trip = Vec::new();
    for c in 0..n {
        for r in 0..=c {
            if b[(r, c)] != 0.0 {
                p_trip.push((r, c, b[(r, c)]));
            }
        }
    }
    let mut q = vec![0.0; nv];
    q[..n].copy_from_slice(lin.grad.as_slice());
    q[n..].iter_mut().for_each(|v| *v = nu);
    // Rows: J d - s <= -g (m); -s <= 0 (m); d <= u (n); -d <= l (n).
    let mut a_trip = Vec::new();
    let mut rhs = Vec::with_capacity(2 * m + 2 * n);
    for (i, &row) in kept.iter().enumerate() {
        for j in 0..n {
            let v = lin.jac[(row, j)];
            if v != 0.0 {
                a_trip.push((i, j, v));
            }
        }
        a_trip.push((i, n + i, -1.0));
        rhs.push(-lin.g[row]);
    }
    for i in 0..m {
        a_trip.push((m + i, n + i, -1.0));
        rhs.push(0.0);
    }
    for j in 0..n {
        a_trip.push((2 * m + 2 * j, j, 1.0));
        rhs.push(radius.min(hi[j] - x[j]).max(0.0));
        a_trip.push((2 * m + 2 * j + 1, j, -1.0));
        rhs.push(radius.min(x[j] - lo[j]).max(0.0));
    }
    let rows = rhs.len();
    let pm = csc(nv, nv, p_trip);
    let am = csc(rows, nv, a_trip);
    let cones = [NonnegativeConeT(rows)];
    let tol = crate::tolerance::QP_TOLERANCE;
    let settings = DefaultSettings {
        verbose: false,
        tol_gap_abs: tol,
        tol_gap_rel: tol,
        tol_feas: tol,
        tol_ktratio: tol,
        ..DefaultSettings::default()
    };
    let mut solver = DefaultSolver::new(&pm, &q, &am, &rhs, &cones, settings).ok()?;
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => {}
        _ => return None,
    }
    let d = DVector::from_column_slice(&solver.solution.x[..n]);
    let mut lambda = vec![0.0; lin.g.len()];
    for (i, &row) in kept.iter().enumerate() {
        lambda[row] = solver.solution.z[i];
    }
    let slack = solver.solution.x[n..].iter().fold(0.0f64, |a, v| a.max(*v));
    Some((d, lambda, slack))
}

/// A compressed-column matrix from (row, column, value) triplets.
fn csc(rows: usize, cols: usize, mut trip: Vec<(usize, usize, f64)>) -> CscMatrix<f64> {
    trip.sort_by_key(|a| (a.1, a.0));
    let mut colptr = vec![0usize; cols + 1];
    let mut rowval = Vec::with_capacity(trip.len());
    let mut nzval = Vec::with_capacity(trip.len());
    for &(r, c, v) in &trip {
        colptr[c + 1] += 1;
        rowval.push(r);
        nzval.push(v);
    }
    for c in 0..cols {
        colptr[c + 1] += colptr[c];
    }
    CscMatrix::new(rows, cols, colptr, rowval, nzval)
}

/// The Hessian of the Lagrangian f + lambda' g by central differences of its gradient, symmetrised and
/// made positive definite (eigenvalues clipped below at `tolerance::HESSIAN_EIGEN_MIN` times the largest)
/// so that the subproblem is convex. With few variables this costs 2n linearisations and gives the
/// method its fast local convergence, where a quasi-Newton update converges slowly along curved
/// constraints.
fn lagrangian_hessian<P: SmoothProblem>(
    p: &P,
    x: &[f64],
    lambda: &[f64],
    h: f64,
    lo: &[f64],
    hi: &[f64],
) -> Option<(DMatrix<f64>, usize)> {
    let linear = p.linear_variables();
    let n = x.len();
    let lam = DVector::from_column_slice(lambda);
    let mut hess = DMatrix::zeros(n, n);
    let mut evals = 0;
    for j in 0..n {
        if linear[j] {
            continue;
        }
        let step = crate::tolerance::HESSIAN_STEP_RELATIVE * (1.0 + x[j].abs());
        let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
        xp[j] = x[j] + step;
        xm[j] = x[j] - step;
        let (lp, ep) = linearize(p, &xp, h, lo, hi)?;
        let (lm, em) = linearize(p, &xm, h, lo, hi)?;
        evals += ep + em;
        let gp = &lp.grad + lp.jac.transpose() * &lam;
        let gm = &lm.grad + lm.jac.transpose() * &lam;
        let col = (gp - gm) / (xp[j] - xm[j]);
        hess.set_column(j, &col);
    }
    let sym = (&hess + hess.transpose()) * 0.5;
    let eig = sym.symmetric_eigen();
    let top = eig.eigenvalues.amax().max(1.0);
    let clipped = eig
        .eigenvalues
        .map(|v| v.max(crate::tolerance::HESSIAN_EIGEN_MIN * top));
    let b = &eig.eigenvectors * DMatrix::from_diagonal(&clipped) * eig.eigenvectors.transpose();
    Some((b, evals))
}

/// Complementarity max |lambda_i g_i|.
fn complementarity(lambda: &[f64], g: &[f64]) -> f64 {
    lambda
        .iter()
        .zip(g)
        .map(|(l, g)| (l * g).abs())
        .fold(0.0, f64::max)
}

/// Stationarity of the Lagrangian projected on the bounds.
fn stationarity(lin: &Linearization, lambda: &[f64], x: &[f64], lo: &[f64], hi: &[f64]) -> f64 {
    let lam = DVector::from_column_slice(lambda);
    let r = &lin.grad + lin.jac.transpose() * lam;
    let mut worst = 0.0f64;
    for j in 0..x.len() {
        let at_lo = x[j] <= lo[j] + crate::tolerance::BOUND_ACTIVE;
        let at_hi = x[j] >= hi[j] - crate::tolerance::BOUND_ACTIVE;
        let v = if (at_lo && r[j] > 0.0) || (at_hi && r[j] < 0.0) {
            0.0
        } else {
            r[j].abs()
        };
        worst = worst.max(v);
    }
    worst
}

/// Runs the SQP method from `x0`.
pub fn solve<P: SmoothProblem>(problem: &P, x0: &[f64], settings: &SqpSettings) -> SqpResult {
    let (lo, hi) = problem.bounds();
    let n = problem.dimension();
    let mut x: Vec<f64> = x0
        .iter()
        .zip(lo.iter().zip(&hi))
        .map(|(v, (a, b))| v.clamp(*a, *b))
        .collect();
    let mut evaluations = 0;
    let fail = |x: Vec<f64>, stop, evaluations| SqpResult {
        x,
        objective: f64::NAN,
        constraints: Vec::new(),
        multipliers: Vec::new(),
        stationarity: f64::NAN,
        infeasibility: f64::NAN,
        complementarity: f64::NAN,
        stop,
        iterations: 0,
        evaluations,
        history: Vec::new(),
    };
    let Some((mut lin, e)) = linearize(problem, &x, settings.fd_step, &lo, &hi) else {
        return fail(x, SqpStop::UndefinedStart, 1);
    };
    evaluations += e;
    let mut b = DMatrix::<f64>::identity(n, n);
    let mut radius = settings.initial_radius;
    let mut nu = 10.0;
    let mut lambda = vec![0.0; lin.g.len()];
    let mut history = Vec::new();
    let mut hessian_at: Option<Vec<f64>> = None;
    let mut stop = SqpStop::MaxIterations;
    let mut iterations = 0;
    for k in 0..settings.max_iterations {
        iterations = k + 1;
        // The Hessian is recomputed when the point or the multipliers changed.
        let key: Vec<f64> = x.iter().chain(lambda.iter()).copied().collect();
        if hessian_at.as_deref() != Some(key.as_slice()) {
            if let Some((h, e)) =
                lagrangian_hessian(problem, &x, &lambda, settings.fd_step, &lo, &hi)
            {
                b = h;
                evaluations += e;
                hessian_at = Some(key);
            }
        }
        let Some((mut d, mut lam, mut slack)) = subproblem(&lin, &b, nu, radius, &x, &lo, &hi)
        else {
            stop = SqpStop::SubproblemFailed;
            break;
        };
        // The elastic slacks may only absorb linearisations that cannot be satisfied: when the point is
        // feasible and the subproblem still pays for slack, the penalty is too small.
        while slack > crate::tolerance::KKT_FEASIBILITY
            && max_violation(&lin.g) <= settings.feasibility_tol
            && nu < crate::tolerance::PENALTY_MAX
        {
            nu *= 10.0;
            match subproblem(&lin, &b, nu, radius, &x, &lo, &hi) {
                Some(s) => (d, lam, slack) = s,
                None => break,
            }
        }
        let lam_max = lam.iter().fold(0.0f64, |a, v| a.max(*v));
        let dnorm = d.amax();
        // The subproblem's multipliers estimate the Lagrange multipliers, also when the trust region
        // bounds the step (its bounds carry their own multipliers): keeping an older estimate instead lets
        // the Lagrangian Hessian miss the curvature of constraints that became active since, and the
        // trust region then cannot grow along them.
        lambda = lam.clone();
        let stat = stationarity(&lin, &lambda, &x, &lo, &hi);
        let infeas = max_violation(&lin.g);
        // The multipliers belong to the linearisation at x + d: at a KKT point of x itself the rows they
        // weigh are on their limits at x (complementarity), not only after the step.
        let comp = complementarity(&lambda, &lin.g);
        if lam_max > 0.5 * nu {
            nu = 2.0 * lam_max;
        }
        if infeas <= settings.feasibility_tol
            && ((stat <= settings.stationarity_tol && comp <= settings.stationarity_tol)
                || dnorm <= crate::tolerance::STEP_NEGLIGIBLE)
        {
            history.push(SqpIterate {
                iteration: k,
                objective: lin.f,
                infeasibility: infeas,
                radius,
                stationarity: stat,
                evaluations,
            });
            stop = SqpStop::Converged;
            break;
        }
        // Predicted decrease of the penalty model.
        let lin_g: Vec<f64> = (0..lin.g.len())
            .map(|i| lin.g[i] + (lin.jac.row(i) * &d)[0])
            .collect();
        let model = lin.grad.dot(&d) + 0.5 * (d.transpose() * &b * &d)[0] + nu * violation(&lin_g);
        let pred = nu * violation(&lin.g) - model;
        let phi_scale = 1.0 + (lin.f + nu * violation(&lin.g)).abs();
        if infeas <= settings.feasibility_tol
            && pred <= crate::tolerance::PREDICTED_DECREASE_NEGLIGIBLE * phi_scale
        {
            // Nothing left to gain at round-off level: a KKT point of the subproblem.
            history.push(SqpIterate {
                iteration: k,
                objective: lin.f,
                infeasibility: infeas,
                radius,
                stationarity: stat,
                evaluations,
            });
            stop = if stat <= crate::tolerance::KKT_STATIONARITY_ROUNDOFF {
                SqpStop::Converged
            } else {
                SqpStop::StepTooSmall
            };
            break;
        }
        let mut xt: Vec<f64> = (0..n).map(|j| (x[j] + d[j]).clamp(lo[j], hi[j])).collect();
        let trial = problem.evaluate(&xt);
        evaluations += 1;
        let phi0 = lin.f + nu * violation(&lin.g);
        let mut ratio = match &trial {
            Some((ft, gt)) if pred > 0.0 => (phi0 - (ft + nu * violation(gt))) / pred,
            _ => -1.0,
        };
        // Second-order correction (Fletcher's Sl1QP; Nocedal & Wright, sec. 15.5) against the Maratos
        // effect: along a curved active constraint the step leaves a violation of second order that the
        // merit function punishes, so the trust region cannot grow. The subproblem is solved again with
        // the constraints shifted by what the linearisation missed, g(x + d) - J d, which moves the step
        // back onto the curved constraints; the corrected step is kept when it predicts better.
        if ratio <= 0.75 && pred > 0.0 {
            if let Some((_, gt)) = &trial {
                let mut shifted = lin.clone();
                for (i, s) in shifted.g.iter_mut().enumerate() {
                    *s = gt[i] - (lin.jac.row(i) * &d)[0];
                }
                if let Some((ds, _, _)) = subproblem(&shifted, &b, nu, radius, &x, &lo, &hi) {
                    let xs: Vec<f64> = (0..n).map(|j| (x[j] + ds[j]).clamp(lo[j], hi[j])).collect();
                    evaluations += 1;
                    if let Some((fs, gs)) = problem.evaluate(&xs) {
                        let r = (phi0 - (fs + nu * violation(&gs))) / pred;
                        if r > ratio {
                            ratio = r;
                            xt = xs;
                        }
                    }
                }
            }
        }
        if ratio > 0.1 {
            if let Some((new_lin, e)) = linearize(problem, &xt, settings.fd_step, &lo, &hi) {
                evaluations += e;
                x = xt;
                lin = new_lin;
                // Steps that reach the trust region and predict well let it grow.
                if ratio > 0.75 && dnorm >= 0.99 * radius {
                    radius = (2.0 * radius).min(1.0);
                }
            } else {
                radius *= 0.25;
            }
        } else {
            radius = 0.25 * dnorm.min(radius);
        }
        history.push(SqpIterate {
            iteration: k,
            objective: lin.f,
            infeasibility: max_violation(&lin.g),
            radius,
            stationarity: stat,
            evaluations,
        });
        if radius < crate::tolerance::STEP_NEGLIGIBLE {
            stop = SqpStop::StepTooSmall;
            break;
        }
    }
    let stat = stationarity(&lin, &lambda, &x, &lo, &hi);
    let comp = complementarity(&lambda, &lin.g);
    SqpResult {
        objective: lin.f,
        infeasibility: max_violation(&lin.g),
        constraints: lin.g.clone(),
        multipliers: lambda,
        stationarity: stat,
        complementarity: comp,
        x,
        stop,
        iterations,
        evaluations,
        history,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Powell's example of the Maratos effect (Nocedal & Wright, Example 15.4): min 2 (x^2 + y^2 - 1) - x
    /// on the unit circle (two inequalities), optimum (1, 0), multiplier of the circle 3/2. Started on the
    /// circle far from the optimum, steps along the circle leave a second-order violation that the merit
    /// function punishes; a bound (y >= -0.2, active nowhere near the optimum) is there so that the
    /// correction has bounds to respect.
    struct Maratos;
    impl SmoothProblem for Maratos {
        fn dimension(&self) -> usize {
            2
        }
        fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
            (vec![-2.0, -0.2], vec![2.0, 2.0])
        }
        fn evaluate(&self, x: &[f64]) -> Option<(f64, Vec<f64>)> {
            let c = x[0] * x[0] + x[1] * x[1] - 1.0;
            Some((2.0 * c - x[0], vec![c, -c]))
        }
    }

    /// The second-order correction lets the trust region grow along the circle: the optimum is reached
    /// in few iterations (without the correction the radius stays small and the run takes many times more).
    #[test]
    fn maratos_example_converges_quickly() {
        let t = 2.0f64;
        let r = solve(&Maratos, &[t.cos(), t.sin()], &SqpSettings::default());
        assert_eq!(r.stop, SqpStop::Converged, "{r:?}");
        assert!(
            (r.x[0] - 1.0).abs() < 1e-6 && r.x[1].abs() < 1e-6,
            "{:?}",
            r.x
        );
        assert!(r.iterations <= 25, "{} iterations", r.iterations);
    }

    /// min x + y s.t. x^2 + y^2 <= 1: optimum (-1/sqrt 2, -1/sqrt 2), multiplier 1/sqrt 2.
    struct Disc;
    impl SmoothProblem for Disc {
        fn dimension(&self) -> usize {
            2
        }
        fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
            (vec![-3.0; 2], vec![3.0; 2])
        }
        fn evaluate(&self, x: &[f64]) -> Option<(f64, Vec<f64>)> {
            Some((x[0] + x[1], vec![x[0] * x[0] + x[1] * x[1] - 1.0]))
        }
    }

    #[test]
    fn linear_objective_on_a_disc() {
        let r = solve(&Disc, &[2.0, 0.5], &SqpSettings::default());
        assert_eq!(r.stop, SqpStop::Converged, "{r:?}");
        let s = -std::f64::consts::FRAC_1_SQRT_2;
        assert!(
            (r.x[0] - s).abs() < 1e-6 && (r.x[1] - s).abs() < 1e-6,
            "{:?}",
            r.x
        );
        assert!((r.multipliers[0] + s).abs() < 1e-5, "{:?}", r.multipliers);
    }

    /// Rosenbrock on the unit disc (Wolfram/Mathworks test problem): optimum near (0.7864, 0.6177).
    struct RosenDisc;
    impl SmoothProblem for RosenDisc {
        fn dimension(&self) -> usize {
            2
        }
        fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
            (vec![-2.0; 2], vec![2.0; 2])
        }
        fn evaluate(&self, x: &[f64]) -> Option<(f64, Vec<f64>)> {
            let f = 100.0 * (x[1] - x[0] * x[0]).powi(2) + (1.0 - x[0]).powi(2);
            Some((f, vec![x[0] * x[0] + x[1] * x[1] - 1.0]))
        }
    }

    #[test]
    fn rosenbrock_on_the_disc() {
        let r = solve(&RosenDisc, &[-1.0, 0.0], &SqpSettings::default());
        assert_eq!(
            r.stop,
            SqpStop::Converged,
            "{:?} at {:?}, stat {} infeas {} iters {}",
            r.stop,
            r.x,
            r.stationarity,
            r.infeasibility,
            r.iterations
        );
        // KKT point by hand: on the circle x^2 + y^2 = 1, grad f parallel to -(x, y).
        let (x, y) = (r.x[0], r.x[1]);
        assert!((x * x + y * y - 1.0).abs() < 1e-8);
        let gx = -400.0 * x * (y - x * x) - 2.0 * (1.0 - x);
        let gy = 200.0 * (y - x * x);
        assert!(
            (gx * y - gy * x).abs() < 1e-5,
            "gradient not normal to the circle"
        );
        assert!(
            (x - 0.786_415).abs() < 1e-5 && (y - 0.617_698).abs() < 1e-5,
            "{x} {y}"
        );
    }

    /// A bound-constrained quadratic: min (x - 2)^2 + (y + 1)^2 on [0, 1]^2 -> (1, 0).
    struct Boxed;
    impl SmoothProblem for Boxed {
        fn dimension(&self) -> usize {
            2
        }
        fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
            (vec![0.0; 2], vec![1.0; 2])
        }
        fn evaluate(&self, x: &[f64]) -> Option<(f64, Vec<f64>)> {
            Some(((x[0] - 2.0).powi(2) + (x[1] + 1.0).powi(2), vec![]))
        }
    }

    #[test]
    fn bounds_are_respected_and_active() {
        let r = solve(&Boxed, &[0.5, 0.5], &SqpSettings::default());
        assert_eq!(r.stop, SqpStop::Converged);
        assert!(
            (r.x[0] - 1.0).abs() < 1e-9 && r.x[1].abs() < 1e-9,
            "{:?}",
            r.x
        );
    }

    /// An infeasible problem ends at the least infeasible point: x >= 2 and x <= 1.
    struct Infeasible;
    impl SmoothProblem for Infeasible {
        fn dimension(&self) -> usize {
            1
        }
        fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
            (vec![-5.0], vec![5.0])
        }
        fn evaluate(&self, x: &[f64]) -> Option<(f64, Vec<f64>)> {
            Some((x[0] * x[0], vec![2.0 - x[0], x[0] - 1.0]))
        }
    }

    #[test]
    fn an_infeasible_problem_is_not_converged() {
        let r = solve(&Infeasible, &[0.0], &SqpSettings::default());
        assert_ne!(r.stop, SqpStop::Converged);
        assert!(r.infeasibility >= 0.5 - 1e-6, "{r:?}");
    }
}
