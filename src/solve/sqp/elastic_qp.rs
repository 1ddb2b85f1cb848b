//! The elastic QP subproblem (module `subproblem`) with clarabel: when the linearised constraints have
//! no common point within the trust region, or paying for slack is cheaper than a multiplier above nu.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus};
use nalgebra::DVector;

use super::subproblem::{QpModel, QpStep, StepBox};

/// Rows the step violates that join the working set per round, the most violated first.
const QP_ROWS_ADDED: usize = 8;

/// The elastic subproblem with clarabel, on a working set: first the rows within
/// `tolerance::QP_WORKING_SET_MARGIN` of their limit, then again with the left-out rows that the step
/// violates most (g_i + J_i d > `tolerance::QP_TOLERANCE`; `QP_ROWS_ADDED` a round) added, until the
/// step violates none. The subproblem is convex, so its solution on a working set that the step
/// satisfies outside the set is the solution with every row (a left-out row's slack is zero there and
/// its multiplier zero): the same step, from QPs of tens of rows instead of thousands.
pub(super) fn elastic_subproblem(
    model: &QpModel,
    box_: &StepBox,
    candidates: &[usize],
) -> Option<QpStep> {
    let lin = model;
    let mut in_set = vec![false; lin.g.len()];
    let mut working: Vec<usize> = Vec::new();
    for &i in candidates {
        if lin.g[i] >= -crate::core::tolerance::QP_WORKING_SET_MARGIN {
            in_set[i] = true;
            working.push(i);
        }
    }
    loop {
        let step = subproblem_on(model, box_, &working)?;
        let mut violated: Vec<(f64, usize)> = candidates
            .iter()
            .filter(|&&i| !in_set[i])
            .map(|&i| (lin.g[i] + lin.jac.row(i).transpose().dot(&step.d), i))
            .filter(|(v, _)| *v > crate::core::tolerance::QP_TOLERANCE)
            .collect();
        if violated.is_empty() {
            return Some(step);
        }
        // The most violated rows first: neighbouring samples of one rule are violated together, and
        // the worst of them usually holds the others once it is in the set.
        violated.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
        for &(_, i) in violated.iter().take(QP_ROWS_ADDED) {
            in_set[i] = true;
            working.push(i);
        }
        working.sort_unstable();
    }
}

/// The elastic subproblem on the rows `kept` (module doc), with clarabel.
fn subproblem_on(model: &QpModel, box_: &StepBox, kept: &[usize]) -> Option<QpStep> {
    let (lin, b, nu) = (model, model.b, model.nu);
    let n = lin.grad.len();
    let m = kept.len();
    let nv = n + m;
    // P: B in the upper-left block (upper triangle only).
    let mut p_trip = Triplets::default();
    for c in 0..n {
        for r in 0..=c {
            if b[(r, c)] != 0.0 {
                p_trip.push(r, c, b[(r, c)]);
            }
        }
    }
    let mut q = vec![0.0; nv];
    q[..n].copy_from_slice(lin.grad.as_slice());
    q[n..].iter_mut().for_each(|v| *v = nu);
    // Rows: J d - s <= -g (m); -s <= 0 (m); d <= u (n); -d <= l (n).
    let mut a_trip = Triplets::default();
    let mut rhs = Vec::with_capacity(2 * m + 2 * n);
    for (i, &row) in kept.iter().enumerate() {
        for j in 0..n {
            let v = lin.jac[(row, j)];
            if v != 0.0 {
                a_trip.push(i, j, v);
            }
        }
        a_trip.push(i, n + i, -1.0);
        rhs.push(-lin.g[row]);
    }
    for i in 0..m {
        a_trip.push(m + i, n + i, -1.0);
        rhs.push(0.0);
    }
    for j in 0..n {
        a_trip.push(2 * m + 2 * j, j, 1.0);
        rhs.push(box_.upper[j]);
        a_trip.push(2 * m + 2 * j + 1, j, -1.0);
        rhs.push(-box_.lower[j]);
    }
    let rows = rhs.len();
    let pm = p_trip.into_csc(nv, nv);
    let am = a_trip.into_csc(rows, nv);
    let cones = [NonnegativeConeT(rows)];
    let tol = crate::core::tolerance::QP_TOLERANCE;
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
    Some(QpStep {
        d,
        lambda,
        slack,
        active: Vec::new(),
    })
}

/// The (row, column, value) entries of a sparse matrix, each position at most once.
#[derive(Default)]
struct Triplets {
    rows: Vec<usize>,
    cols: Vec<usize>,
    values: Vec<f64>,
}

impl Triplets {
    /// Adds the entry `value` at (`row`, `col`).
    fn push(&mut self, row: usize, col: usize, value: f64) {
        self.rows.push(row);
        self.cols.push(col);
        self.values.push(value);
    }

    /// The `rows` x `cols` compressed-column matrix (clarabel's constructor sorts the entries by column,
    /// then row).
    fn into_csc(self, rows: usize, cols: usize) -> CscMatrix<f64> {
        CscMatrix::new_from_triplets(rows, cols, self.rows, self.cols, self.values)
    }
}
