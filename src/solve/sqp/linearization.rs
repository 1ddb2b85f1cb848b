//! The SQP method's local models: the problem's values with their gradient and Jacobian, exact where
//! the problem gives them and by central differences otherwise (`linearize`), and the Hessian of the
//! Lagrangian, by differences of its gradient and convexified (`lagrangian_hessian`) or by the damped
//! BFGS update (`damped_bfgs`).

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
    if p.has_derivatives() {
        let fo = p.first_order(x)?;
        let lin = Linearization {
            f: fo.f,
            g: fo.g,
            grad: fo.grad,
            jac: fo.jac,
        };
        return Some((lin, 1));
    }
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
        let step = crate::core::tolerance::HESSIAN_STEP_RELATIVE * (1.0 + x[j].abs());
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
        .map(|v| v.max(crate::core::tolerance::HESSIAN_EIGEN_MIN * top));
    let b = &eig.eigenvectors * DMatrix::from_diagonal(&clipped) * eig.eigenvectors.transpose();
    Some((b, evals))
}

/// The gradient of the Lagrangian f + lambda' g at a linearisation: grad f + sum lambda_i J_i over the
/// rows with a multiplier (the few active ones of thousands).
pub(super) fn lagrangian_gradient(lin: &Linearization, lambda: &[f64]) -> DVector<f64> {
    let mut r = lin.grad.clone();
    for (i, &l) in lambda.iter().enumerate() {
        if l != 0.0 {
            for (j, rj) in r.iter_mut().enumerate() {
                *rj += l * lin.jac[(i, j)];
            }
        }
    }
    r
}

/// Powell's damped BFGS update of the Hessian model `b` of the Lagrangian (Nocedal & Wright,
/// *Numerical Optimization*, procedure 18.2) on the variables that are not linear (`linear[j]` false;
/// the rows and columns of the linear ones stay zero), for the step `s` and the change `y` of the
/// Lagrangian's gradient (both at the new multipliers). With theta = 1 where s'y >= 0.2 s'Bs and
/// theta = 0.8 s'Bs / (s'Bs - s'y) otherwise, r = theta y + (1 - theta) B s and
/// B+ = B - B s s' B / s'Bs + r r' / s'r, which stays positive definite (s'r >= 0.2 s'Bs > 0). The
/// first update (`first`) replaces B by (y'y / s'y) I before updating, where s'y > 0 (N&W, eq. 6.20).
/// A step of no length leaves B as it is.
pub(super) fn damped_bfgs(
    b: &mut DMatrix<f64>,
    s: &DVector<f64>,
    y: &DVector<f64>,
    linear: &[bool],
    first: bool,
) {
    let idx: Vec<usize> = (0..s.len()).filter(|&j| !linear[j]).collect();
    let k = idx.len();
    let sn = DVector::from_iterator(k, idx.iter().map(|&j| s[j]));
    let yn = DVector::from_iterator(k, idx.iter().map(|&j| y[j]));
    let mut bn = DMatrix::from_fn(k, k, |r, c| b[(idx[r], idx[c])]);
    let sy = sn.dot(&yn);
    if first && sy > 0.0 {
        bn = DMatrix::identity(k, k) * (yn.dot(&yn) / sy);
    }
    let bs = &bn * &sn;
    let sbs = sn.dot(&bs);
    if sbs.is_nan() || sbs <= 0.0 || !sbs.is_finite() {
        return;
    }
    let sy = sn.dot(&yn);
    let theta = if sy >= 0.2 * sbs {
        1.0
    } else {
        0.8 * sbs / (sbs - sy)
    };
    let r = &yn * theta + &bs * (1.0 - theta);
    let sr = sn.dot(&r);
    bn = bn - &bs * bs.transpose() / sbs + &r * r.transpose() / sr;
    for (a, &ja) in idx.iter().enumerate() {
        for (c, &jc) in idx.iter().enumerate() {
            b[(ja, jc)] = 0.5 * (bn[(a, c)] + bn[(c, a)]);
        }
    }
}
