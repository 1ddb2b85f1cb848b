//! The SQP method's local models: the problem's values with their finite-difference gradient and
//! Jacobian (`linearize`), and the convexified Hessian of the Lagrangian (`lagrangian_hessian`).

use nalgebra::{DMatrix, DVector};
use rayon::prelude::*;

use super::SmoothProblem;

/// The problem at one point: objective f and constraints g with the gradient of f and the Jacobian of g.
#[derive(Clone)]
pub(super) struct Linearization {
    /// Objective value f.
    pub(super) f: f64,
    /// Constraint values g.
    pub(super) g: Vec<f64>,
    /// Gradient of f.
    pub(super) grad: DVector<f64>,
    /// Jacobian of g (one row per constraint).
    pub(super) jac: DMatrix<f64>,
}

/// f and g at `x` with their derivatives by finite differences of relative step `h`, and the number of
/// problem evaluations that took; `None` where the model is undefined.
pub(super) fn linearize<P: SmoothProblem>(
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

/// The Hessian of the Lagrangian f + lambda' g by central differences of its gradient, symmetrised and
/// made positive definite (eigenvalues clipped below at `tolerance::HESSIAN_EIGEN_MIN` times the largest)
/// so that the subproblem is convex. With few variables this costs 2n linearisations and gives the
/// method its fast local convergence, where a quasi-Newton update converges slowly along curved
/// constraints.
pub(super) fn lagrangian_hessian<P: SmoothProblem>(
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
