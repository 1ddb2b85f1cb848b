//! The SQP method's quadratic subproblem and the penalty weight nu that prices its elastic slacks:
//!
//! ```text
//! minimise  grad f' d + 1/2 d' B d + nu sum s_i
//! subject to g + J d <= s,  s >= 0,  |d|_inf <= Delta,  lo <= x + d <= hi
//! ```
//!
//! It is first solved without slacks (s = 0) by Goldfarb and Idnani's dual active-set method
//! (`dual_qp`), dense in the few variables, over every row: the method only visits the rows its
//! iterates violate, first those active in the previous subproblem. When that QP is feasible and its
//! multipliers are at most nu, its solution satisfies the elastic QP's KKT conditions (s = 0,
//! 0 <= lambda_i <= nu), so it is the elastic QP's solution. Otherwise, where some rows are violated at
//! x, the same method solves the elastic QP with the slacks held proportional to those violations (one
//! variable, `relaxed_subproblem`); failing that (a multiplier above nu at a feasible point), the
//! elastic QP is solved with clarabel (`elastic_qp`).

use nalgebra::{DMatrix, DVector};

use super::dual_qp::{solve_dual_qp, Constraints};
use super::elastic_qp::elastic_subproblem;
use super::kkt::max_violation;
use super::method::Sqp;
use super::SmoothProblem;

/// A solution of the subproblem.
pub(super) struct QpStep {
    /// The step d.
    pub(super) d: DVector<f64>,
    /// Multipliers of the constraints (0 for the rows left out of the subproblem).
    pub(super) lambda: Vec<f64>,
    /// Largest elastic slack s_i.
    pub(super) slack: f64,
    /// The dual method's active set (rows, then bounds), in the order it was built; empty from the
    /// elastic QP.
    pub(super) active: Vec<usize>,
}

/// The subproblem's data: the objective gradient, the constraint values g and Jacobian J, the Hessian
/// model B and the penalty nu.
pub(super) struct QpModel<'a> {
    /// grad f.
    pub(super) grad: &'a DVector<f64>,
    /// g.
    pub(super) g: &'a [f64],
    /// J, one row per constraint.
    pub(super) jac: &'a DMatrix<f64>,
    /// B.
    pub(super) b: &'a DMatrix<f64>,
    /// nu.
    pub(super) nu: f64,
}

/// The step's bounds: l_j <= d_j <= u_j from the trust radius and the variable bounds.
pub(super) struct StepBox {
    pub(super) lower: Vec<f64>,
    pub(super) upper: Vec<f64>,
}

impl StepBox {
    /// The box of trust radius `radius` about `x` within the bounds `lo`, `hi`.
    pub(super) fn new(radius: f64, x: &[f64], lo: &[f64], hi: &[f64]) -> Self {
        StepBox {
            lower: (0..x.len())
                .map(|j| -radius.min(x[j] - lo[j]).max(0.0))
                .collect(),
            upper: (0..x.len())
                .map(|j| radius.min(hi[j] - x[j]).max(0.0))
                .collect(),
        }
    }
}

/// Solves the elastic QP subproblem of `model` within the trust radius `radius` about `x` (bounds
/// `lo`, `hi`): first the QP without slacks (`plain_subproblem`, its active set started from `hint`);
/// when its solution is not the elastic one, the relaxed QP (`relaxed_subproblem`); failing that, the
/// elastic QP (`elastic_qp`) on the rows that can become active within the trust region
/// (|J_i d| <= |J_i|_1 radius leaves the others out).
pub(super) fn subproblem(
    model: &QpModel,
    radius: f64,
    (x, lo, hi): (&[f64], &[f64], &[f64]),
    hint: &[usize],
) -> Option<QpStep> {
    let box_ = StepBox::new(radius, x, lo, hi);
    plain_subproblem(model, &box_, hint)
        .or_else(|| relaxed_subproblem(model, &box_, hint))
        .or_else(|| {
            let candidates: Vec<usize> = (0..model.g.len())
                .filter(|&i| {
                    model.g[i] + model.jac.row(i).iter().map(|v| v.abs()).sum::<f64>() * radius
                        >= 0.0
                })
                .collect();
            elastic_subproblem(model, &box_, &candidates)
        })
}

/// The subproblem without slacks by the dual active-set method: rows J d <= -g (every row: one
/// outside the trust region never binds, and the method only visits the violated ones, `hint`'s
/// first) and the step box (`strictly_convex_qp`). `None` when the rows have no common point, or when
/// a multiplier exceeds nu.
fn plain_subproblem(model: &QpModel, box_: &StepBox, hint: &[usize]) -> Option<QpStep> {
    let s = strictly_convex_qp(
        model.grad,
        model.g,
        model.jac,
        model.b,
        (&box_.lower, &box_.upper),
        hint,
    )?;
    if s.multipliers.iter().any(|&l| l > model.nu) {
        return None;
    }
    Some(QpStep {
        d: s.x,
        lambda: s.multipliers,
        slack: 0.0,
        active: s.active,
    })
}

/// When the linearised rows have no common point within the trust region: the elastic QP with each
/// slack held proportional to its row's violation at the current point, s_i = delta max(0, g_i), one
/// variable delta in [0, 1] priced at nu sum max(0, g_i) (so that delta = 1 costs what the exact
/// penalty charges for the violation now). The rows become g_i (1 - delta) + J_i d <= 0 for the
/// violated and g_i + J_i d <= 0 for the others, feasible at d = 0, delta = 1: one more variable for the
/// dual method instead of one slack per row (SLSQP's relaxation of an inconsistent linearisation,
/// Kraft 1988, in the l1 merit's price). `None` when nothing is violated or the method fails.
fn relaxed_subproblem(model: &QpModel, box_: &StepBox, hint: &[usize]) -> Option<QpStep> {
    let n = model.grad.len();
    let violation: f64 = model.g.iter().map(|v| v.max(0.0)).sum();
    if violation <= 0.0 || !violation.is_finite() {
        return None;
    }
    let m = model.g.len();
    let mut jac = DMatrix::zeros(m, n + 1);
    jac.view_mut((0, 0), (m, n)).copy_from(model.jac);
    for (i, &g) in model.g.iter().enumerate() {
        if g > 0.0 {
            jac[(i, n)] = -g;
        }
    }
    let mut grad = DVector::zeros(n + 1);
    grad.rows_mut(0, n).copy_from(model.grad);
    grad[n] = model.nu * violation;
    let mut b = DMatrix::zeros(n + 1, n + 1);
    b.view_mut((0, 0), (n, n)).copy_from(model.b);
    let mut lower = box_.lower.clone();
    lower.push(0.0);
    let mut upper = box_.upper.clone();
    upper.push(1.0);
    let s = strictly_convex_qp(&grad, model.g, &jac, &b, (&lower, &upper), hint)?;
    let delta = s.x[n];
    let worst = model.g.iter().fold(0.0f64, |a, &v| a.max(v));
    Some(QpStep {
        d: s.x.rows(0, n).into_owned(),
        lambda: s.multipliers,
        slack: delta * worst,
        active: s.active,
    })
}

/// min grad' d + 1/2 d' B d subject to g + J d <= 0 and lower <= d <= upper, by the dual active-set
/// method. B's zero rows (variables the problem is linear in) get the curvature
/// |grad_j| / (`tolerance::QP_LINEAR_REACH` width_j), so that the QP is strictly convex and the
/// unconstrained step in them stays within a few orders of the box: the constraints or the box then
/// pin those variables, and the curvature changes the model by at most 1 / (2 QP_LINEAR_REACH) of the
/// gradient's term.
fn strictly_convex_qp(
    grad: &DVector<f64>,
    g: &[f64],
    jac: &DMatrix<f64>,
    b: &DMatrix<f64>,
    (lower, upper): (&[f64], &[f64]),
    hint: &[usize],
) -> Option<super::dual_qp::DualQpSolution> {
    let n = grad.len();
    let mut h = b.clone();
    let scale = (0..n).map(|j| b[(j, j)].abs()).fold(1.0f64, f64::max);
    for j in 0..n {
        if (0..n).all(|c| b[(j, c)] == 0.0) {
            let width = (upper[j] - lower[j]).max(crate::core::tolerance::STEP_NEGLIGIBLE);
            let gj = grad[j].abs().max(f64::EPSILON * scale);
            h[(j, j)] = gj / (crate::core::tolerance::QP_LINEAR_REACH * width);
        }
    }
    let c: Vec<f64> = g.iter().map(|v| -v).collect();
    let cons = Constraints {
        a: jac,
        c: &c,
        lower,
        upper,
    };
    solve_dual_qp(&h, grad, &cons, crate::core::tolerance::QP_TOLERANCE, hint).ok()
}

impl<P: SmoothProblem> Sqp<'_, P> {
    /// The subproblem at the current point with constraint values `g` (the linearisation's, or shifted
    /// for the second-order correction), the current Hessian model, penalty and trust radius, its
    /// active set started from the last subproblem's.
    pub(super) fn subproblem_at(&self, g: &[f64]) -> Option<QpStep> {
        let model = QpModel {
            grad: &self.lin.grad,
            g,
            jac: &self.lin.jac,
            b: &self.b,
            nu: self.nu,
        };
        subproblem(
            &model,
            self.radius,
            (&self.x, &self.lo, &self.hi),
            &self.active_hint,
        )
    }

    /// The subproblem at the current linearisation, with nu raised (by `penalty_increase`, up to
    /// `max_penalty`) while the current point is feasible and the solution still uses slack.
    pub(super) fn qp_step(&mut self) -> Option<QpStep> {
        let settings = self.settings;
        let mut step = self.subproblem_at(&self.lin.g)?;
        // The elastic slacks may only absorb linearisations that cannot be satisfied: when the point is
        // feasible and the subproblem still pays for slack, the penalty is too small.
        while step.slack > crate::core::tolerance::KKT_FEASIBILITY
            && max_violation(&self.lin.g) <= settings.feasibility_tol
            && self.nu < settings.max_penalty
        {
            self.nu *= settings.penalty_increase;
            match self.subproblem_at(&self.lin.g) {
                Some(s) => step = s,
                None => break,
            }
        }
        if !step.active.is_empty() {
            self.active_hint.clone_from(&step.active);
        }
        Some(step)
    }

    /// Keeps nu above the multipliers: when the largest multiplier `lambda_max` exceeds
    /// nu / `penalty_margin`, nu becomes `penalty_margin` times it.
    pub(super) fn track_multipliers(&mut self, lambda_max: f64) {
        let margin = self.settings.penalty_margin;
        if lambda_max > self.nu / margin {
            self.nu = margin * lambda_max;
        }
    }
}
