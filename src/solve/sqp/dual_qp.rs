//! Goldfarb and Idnani's dual active-set method for strictly convex quadratic programs (D. Goldfarb,
//! A. Idnani, "A numerically stable dual method for solving strictly convex quadratic programs",
//! *Mathematical Programming* 27, 1983, 1-33):
//!
//! ```text
//! minimise 1/2 x' G x + a' x   subject to   A x <= c,   lower <= x <= upper,   G positive definite
//! ```
//!
//! Each row and each bound is a constraint n' x >= b in the method's form (n = -A_i, b = -c_i for a
//! row; n = -e_j, b = -upper_j and n = e_j, b = lower_j for the bounds).
//!
//! It starts at the unconstrained minimum x = -G^-1 a, which is dual feasible, and adds the most
//! violated constraint p one at a time. With N the normals of the active set and G = L L', it keeps
//! J = L^-T Q with J' N = [R; 0] (R upper triangular, Q orthogonal): then z = J2 J2' n_p is the primal
//! step (it keeps the active constraints and raises n_p' x) and r = R^-1 J1' n_p the change of the
//! active multipliers per unit of p's multiplier. A full step t2 = -s_p / z' n_p makes p active; a
//! shorter step t1 = min u_j / r_j (r_j > 0) first drops the active constraint whose multiplier reaches
//! zero. No step at all (z = 0 and no r_j > 0) proves the constraints inconsistent. Adding and dropping
//! update J and R by Givens rotations, so an iteration costs O(n^2) besides one product N x over every
//! row to find the next violated one: the SQP subproblem's thousands of sampled rows cost little, and
//! only the few that bind enter the active set.

use nalgebra::{DMatrix, DVector};

/// The solution of a QP: the point and one multiplier per row of A (zero off the active set).
#[derive(Debug, Clone)]
pub(super) struct DualQpSolution {
    /// The minimiser x.
    pub(super) x: DVector<f64>,
    /// Multiplier u_i >= 0 of each row of A.
    pub(super) multipliers: Vec<f64>,
    /// The active set at the solution (constraint indices: rows, then each variable's upper and lower
    /// bound), in the order added.
    pub(super) active: Vec<usize>,
}

/// The constraints A x <= c, lower <= x <= upper.
pub(super) struct Constraints<'a> {
    /// A, one row per constraint.
    pub(super) a: &'a DMatrix<f64>,
    /// c.
    pub(super) c: &'a [f64],
    /// Lower bounds of x.
    pub(super) lower: &'a [f64],
    /// Upper bounds of x.
    pub(super) upper: &'a [f64],
}

impl Constraints<'_> {
    /// The number of constraints: rows, then the upper and the lower bound of each variable.
    fn len(&self) -> usize {
        self.c.len() + 2 * self.lower.len()
    }

    /// Constraint k in the method's form n' x >= b.
    fn normal(&self, k: usize) -> (DVector<f64>, f64) {
        let (m, n) = (self.c.len(), self.lower.len());
        if k < m {
            (-self.a.row(k).transpose(), -self.c[k])
        } else {
            let j = (k - m) / 2;
            let mut e = DVector::zeros(n);
            if (k - m) % 2 == 0 {
                e[j] = -1.0;
                (e, -self.upper[j])
            } else {
                e[j] = 1.0;
                (e, self.lower[j])
            }
        }
    }

    /// How far constraint k is exceeded at x, and its bound.
    fn excess(&self, k: usize, x: &DVector<f64>) -> (f64, f64) {
        let m = self.c.len();
        if k < m {
            (self.a.row(k).transpose().dot(x) - self.c[k], self.c[k])
        } else {
            let j = (k - m) / 2;
            if (k - m) % 2 == 0 {
                (x[j] - self.upper[j], self.upper[j])
            } else {
                (self.lower[j] - x[j], self.lower[j])
            }
        }
    }

    /// The next constraint to add at `x`: the first of `hint` that is violated (by more than `tol`
    /// (1 + |bound|)) and not active, else the one violated most, if any.
    fn next_violated(
        &self,
        x: &DVector<f64>,
        active: &[bool],
        tol: f64,
        hint: &[usize],
    ) -> Option<usize> {
        let from_hint = hint.iter().copied().find(|&k| {
            k < self.len() && !active[k] && {
                let (excess, bound) = self.excess(k, x);
                excess > tol * (1.0 + bound.abs())
            }
        });
        from_hint.or_else(|| self.most_violated(x, active, tol))
    }

    /// The constraint violated most at `x`, if any, off the active set `active`: the largest
    /// violation above `tol` (1 + |bound|).
    fn most_violated(&self, x: &DVector<f64>, active: &[bool], tol: f64) -> Option<usize> {
        let m = self.c.len();
        let mut worst: Option<(usize, f64)> = None;
        let mut consider = |k: usize, excess: f64, bound: f64| {
            if excess > tol * (1.0 + bound.abs())
                && worst.is_none_or(|(_, w)| excess > w)
                && !active[k]
            {
                worst = Some((k, excess));
            }
        };
        let values = self.a * x;
        for (i, (&v, &ci)) in values.iter().zip(self.c).enumerate() {
            consider(i, v - ci, ci);
        }
        for j in 0..self.lower.len() {
            consider(m + 2 * j, x[j] - self.upper[j], self.upper[j]);
            consider(m + 2 * j + 1, self.lower[j] - x[j], self.lower[j]);
        }
        worst.map(|(k, _)| k)
    }
}

/// Why the method did not return a solution.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum DualQpFailure {
    /// G is not (numerically) positive definite.
    NotPositiveDefinite,
    /// The constraints have no common point.
    Infeasible,
    /// More steps than the cap (round-off cycling).
    IterationLimit,
}

/// Solves the QP in the module doc; a constraint counts as violated when it is exceeded by more than
/// `tol` (1 + |its bound|). The violated constraints of `hint` (a neighbouring QP's active set) are
/// added first: any violated constraint may be, and a good guess spares the scans of every row.
pub(super) fn solve_dual_qp(
    g: &DMatrix<f64>,
    a: &DVector<f64>,
    cons: &Constraints,
    tol: f64,
    hint: &[usize],
) -> Result<DualQpSolution, DualQpFailure> {
    let n = a.len();
    let m = cons.len();
    let chol = g
        .clone()
        .cholesky()
        .ok_or(DualQpFailure::NotPositiveDefinite)?;
    let mut j = chol
        .l()
        .transpose()
        .solve_upper_triangular(&DMatrix::identity(n, n))
        .ok_or(DualQpFailure::NotPositiveDefinite)?;
    let mut x = -chol.solve(a);
    let mut set = ActiveSet {
        rows: Vec::new(),
        u: Vec::new(),
        r: DMatrix::zeros(n, n),
    };
    let mut active = vec![false; m];
    let mut steps = 0;
    let max_steps = 8 * (n + m) + 32;
    while let Some(p) = cons.next_violated(&x, &active, tol, hint) {
        let (np, bp) = cons.normal(p);
        let mut up = 0.0;
        loop {
            steps += 1;
            if steps > max_steps {
                return Err(DualQpFailure::IterationLimit);
            }
            let q = set.rows.len();
            let d = j.transpose() * &np;
            let mut z = DVector::zeros(n);
            for c in q..n {
                z.axpy(d[c], &j.column(c), 1.0);
            }
            let r = set.dual_direction(&d);
            // Partial step: the active constraint whose multiplier reaches zero first.
            let mut drop: Option<(usize, f64)> = None;
            for (k, (&rk, &uk)) in r.iter().zip(&set.u).enumerate() {
                if rk > 0.0 && drop.is_none_or(|(_, t)| uk / rk < t) {
                    drop = Some((k, uk / rk));
                }
            }
            let t1 = drop.map_or(f64::INFINITY, |(_, t)| t);
            // Full step: n_p' x reaches b_p (none when n_p depends on the active normals).
            let zn = z.dot(&np);
            let t2 = if zn > 1e-14 * d.norm_squared() {
                -(np.dot(&x) - bp) / zn
            } else {
                f64::INFINITY
            };
            let t = t1.min(t2);
            if !t.is_finite() {
                return Err(DualQpFailure::Infeasible);
            }
            if t2.is_finite() {
                x.axpy(t, &z, 1.0);
            }
            for (uk, rk) in set.u.iter_mut().zip(&r) {
                *uk -= t * rk;
            }
            up += t;
            if t2.is_finite() && t >= t2 {
                set.add(&mut j, d, p, up);
                active[p] = true;
                break;
            }
            let (k, _) = drop.expect("a finite partial step names the constraint it drops");
            active[set.rows[k]] = false;
            set.drop(&mut j, k);
        }
    }
    let rows = cons.c.len();
    let mut multipliers = vec![0.0; rows];
    for (&k, &u) in set.rows.iter().zip(&set.u) {
        if k < rows {
            multipliers[k] = u.max(0.0);
        }
    }
    Ok(DualQpSolution {
        x,
        multipliers,
        active: set.rows,
    })
}

/// The active constraints: their rows, multipliers and the triangular factor R of J' N.
struct ActiveSet {
    rows: Vec<usize>,
    u: Vec<f64>,
    r: DMatrix<f64>,
}

impl ActiveSet {
    /// r = R^-1 d1, the first q entries of `d` = J' n_p.
    fn dual_direction(&self, d: &DVector<f64>) -> Vec<f64> {
        let q = self.rows.len();
        let mut r = vec![0.0; q];
        for i in (0..q).rev() {
            let mut s = d[i];
            for (k, rk) in r.iter().enumerate().skip(i + 1) {
                s -= self.r[(i, k)] * rk;
            }
            r[i] = s / self.r[(i, i)];
        }
        r
    }

    /// Makes row `p` active with multiplier `u`: rotates d = J' n_p so that its entries below q vanish
    /// (rotating J's columns alike), then d's first q + 1 entries are R's new column.
    fn add(&mut self, j: &mut DMatrix<f64>, mut d: DVector<f64>, p: usize, u: f64) {
        let q = self.rows.len();
        for c in (q + 1..d.len()).rev() {
            if let Some((cos, sin)) = givens(d[c - 1], d[c]) {
                d[c - 1] = cos * d[c - 1] + sin * d[c];
                d[c] = 0.0;
                rotate_columns(j, c - 1, c, cos, sin);
            }
        }
        for i in 0..=q {
            self.r[(i, q)] = d[i];
        }
        self.rows.push(p);
        self.u.push(u);
    }

    /// Drops the `k`-th active constraint: removes its column of R and restores R's triangle by
    /// rotating neighbouring rows (and J's columns alike).
    fn drop(&mut self, j: &mut DMatrix<f64>, k: usize) {
        let q = self.rows.len();
        self.rows.remove(k);
        self.u.remove(k);
        for c in k..q - 1 {
            for i in 0..q {
                self.r[(i, c)] = self.r[(i, c + 1)];
            }
        }
        for i in 0..q {
            self.r[(i, q - 1)] = 0.0;
        }
        for c in k..q - 1 {
            if let Some((cos, sin)) = givens(self.r[(c, c)], self.r[(c + 1, c)]) {
                for col in c..q - 1 {
                    let (top, bottom) = (self.r[(c, col)], self.r[(c + 1, col)]);
                    self.r[(c, col)] = cos * top + sin * bottom;
                    self.r[(c + 1, col)] = -sin * top + cos * bottom;
                }
                self.r[(c + 1, c)] = 0.0;
                rotate_columns(j, c, c + 1, cos, sin);
            }
        }
    }
}

/// The rotation (cos, sin) taking (x, y) to (hypot(x, y), 0); none when y is already zero.
fn givens(x: f64, y: f64) -> Option<(f64, f64)> {
    if y == 0.0 {
        return None;
    }
    let h = x.hypot(y);
    Some((x / h, y / h))
}

/// Columns (a, b) of `j` become (cos a + sin b, -sin a + cos b).
fn rotate_columns(j: &mut DMatrix<f64>, a: usize, b: usize, cos: f64, sin: f64) {
    for i in 0..j.nrows() {
        let (ja, jb) = (j[(i, a)], j[(i, b)]);
        j[(i, a)] = cos * ja + sin * jb;
        j[(i, b)] = -sin * ja + cos * jb;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solve(
        g: &DMatrix<f64>,
        a: &DVector<f64>,
        am: &DMatrix<f64>,
        c: &[f64],
        bounds: (&[f64], &[f64]),
    ) -> Result<DualQpSolution, DualQpFailure> {
        solve_hinted(g, a, am, c, bounds, &[])
    }

    fn solve_hinted(
        g: &DMatrix<f64>,
        a: &DVector<f64>,
        am: &DMatrix<f64>,
        c: &[f64],
        bounds: (&[f64], &[f64]),
        hint: &[usize],
    ) -> Result<DualQpSolution, DualQpFailure> {
        let cons = Constraints {
            a: am,
            c,
            lower: bounds.0,
            upper: bounds.1,
        };
        solve_dual_qp(g, a, &cons, 1e-13, hint)
    }

    /// The KKT conditions of a solution: feasibility, u >= 0, complementarity, and stationarity
    /// G x + a + A' u + mu = 0 where mu_j, what is left of the residual, is a bound's multiplier: zero
    /// off the bounds, positive only at the upper bound and negative only at the lower; each to
    /// `eps`.
    fn assert_kkt(
        g: &DMatrix<f64>,
        a: &DVector<f64>,
        am: &DMatrix<f64>,
        c: &[f64],
        (lo, hi): (&[f64], &[f64]),
        s: &DualQpSolution,
        eps: f64,
    ) {
        let u = DVector::from_column_slice(&s.multipliers);
        let mu = -(g * &s.x + a + am.transpose() * &u);
        let excess = am * &s.x - DVector::from_column_slice(c);
        for i in 0..c.len() {
            assert!(excess[i] < eps, "row {i} violated by {}", excess[i]);
            assert!(u[i] >= 0.0 && (u[i] * excess[i]).abs() < eps, "row {i}");
        }
        for j in 0..lo.len() {
            assert!(s.x[j] >= lo[j] - eps && s.x[j] <= hi[j] + eps, "bound {j}");
            let gap = if mu[j] > 0.0 {
                hi[j] - s.x[j]
            } else {
                s.x[j] - lo[j]
            };
            assert!(
                (mu[j] * gap).abs() < eps,
                "bound {j}: mu {} gap {gap}",
                mu[j]
            );
        }
    }

    const FREE: f64 = f64::INFINITY;

    /// quadprog's example: min 1/2 (x^2 + y^2) + x, x + 2y >= 1: x = (-0.6, 0.8) by hand (the
    /// constraint is active; stationarity x + 1 = u, y = 2u gives u = 0.4).
    #[test]
    fn the_textbook_example_by_hand() {
        let g = DMatrix::identity(2, 2);
        let a = DVector::from_column_slice(&[1.0, 0.0]);
        let am = DMatrix::from_row_slice(1, 2, &[-1.0, -2.0]);
        let s = solve(&g, &a, &am, &[-1.0], (&[-FREE; 2], &[FREE; 2])).unwrap();
        assert!((s.x[0] + 0.6).abs() < 1e-15 && (s.x[1] - 0.8).abs() < 1e-15);
        assert!((s.multipliers[0] - 0.4).abs() < 1e-15);
    }

    /// min (x - 2)^2 + (y - 1)^2 with x + y <= 2 and 0 <= x, y <= 3: the unconstrained minimum (2, 1)
    /// violates only x + y <= 2, and the optimum is (1.5, 0.5) by hand with that row's multiplier 1
    /// (stationarity 2 (x - 2) = -u). With x <= 1 as well the optimum is (1, 1), on the row with a zero
    /// multiplier (2 (y - 1) = -u at y = 1) and on x's bound with mu = 2 (2 (1 - 2) = -mu).
    #[test]
    fn a_small_polytope_by_hand_and_by_kkt() {
        let g = DMatrix::identity(2, 2) * 2.0;
        let a = DVector::from_column_slice(&[-4.0, -2.0]);
        let am = DMatrix::from_row_slice(1, 2, &[1.0, 1.0]);
        let bounds: (&[f64], &[f64]) = (&[0.0, 0.0], &[3.0, 3.0]);
        let s = solve(&g, &a, &am, &[2.0], bounds).unwrap();
        assert!((s.x[0] - 1.5).abs() < 1e-14 && (s.x[1] - 0.5).abs() < 1e-14);
        assert!((s.multipliers[0] - 1.0).abs() < 1e-14);
        assert_kkt(&g, &a, &am, &[2.0], bounds, &s, 1e-12);
        let tight: (&[f64], &[f64]) = (&[0.0, 0.0], &[1.0, 3.0]);
        let s = solve(&g, &a, &am, &[2.0], tight).unwrap();
        assert!((s.x[0] - 1.0).abs() < 1e-14 && (s.x[1] - 1.0).abs() < 1e-14);
        assert!(s.multipliers[0].abs() < 1e-14);
        assert_kkt(&g, &a, &am, &[2.0], tight, &s, 1e-12);
        // x's upper bound is active (index: the row, then x's upper bound).
        assert_eq!(s.active, vec![1]);
    }

    /// Inconsistent constraints (x >= 1 and x <= 0) are reported, not solved; so is a G that is not
    /// positive definite.
    #[test]
    fn inconsistent_constraints_are_infeasible() {
        let g = DMatrix::identity(1, 1);
        let a = DVector::zeros(1);
        let am = DMatrix::from_row_slice(1, 1, &[-1.0]);
        let r = solve(&g, &a, &am, &[-1.0], (&[-FREE], &[0.0]));
        assert_eq!(r.unwrap_err(), DualQpFailure::Infeasible);
        let singular = DMatrix::zeros(1, 1);
        assert_eq!(
            solve(&singular, &a, &am, &[-1.0], (&[-FREE], &[0.0])).unwrap_err(),
            DualQpFailure::NotPositiveDefinite
        );
    }

    /// Random strictly convex QPs with many rows and a box (some rows repeated, so that dependent
    /// normals occur): every solution satisfies the KKT conditions, no feasible point sampled near it
    /// has a lower objective, and a hint (random constraints, most of them not active at the solution,
    /// which must then be dropped on the way) gives the same solution.
    #[test]
    fn random_qps_satisfy_kkt_and_are_minimal() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for case in 0..300 {
            let n = 1 + case % 6;
            let m = 3 + (case * 7) % 40;
            let f = DMatrix::from_fn(n, n, |_, _| next());
            let g = &f * f.transpose() + DMatrix::identity(n, n) * 0.1;
            let a = DVector::from_fn(n, |_, _| 3.0 * next());
            let mut am = DMatrix::from_fn(m, n, |_, _| next());
            if m > 4 {
                let row = am.row(0).clone_owned();
                am.set_row(m - 1, &row);
            }
            // Feasible: every row and bound holds at a point x0 with some room.
            let x0 = DVector::from_fn(n, |_, _| next());
            let c: Vec<f64> = (0..m)
                .map(|i| (am.row(i) * &x0)[0] + 0.5 * next().abs())
                .collect();
            let lo: Vec<f64> = x0.iter().map(|v| v - 0.2 - next().abs()).collect();
            let hi: Vec<f64> = x0.iter().map(|v| v + 0.2 + next().abs()).collect();
            let s = solve(&g, &a, &am, &c, (&lo, &hi)).unwrap();
            assert_kkt(&g, &a, &am, &c, (&lo, &hi), &s, 1e-9);
            let hint: Vec<usize> = (0..m + 2 * n).filter(|_| next() > 0.3).collect();
            let h = solve_hinted(&g, &a, &am, &c, (&lo, &hi), &hint).unwrap();
            assert!((&h.x - &s.x).amax() < 1e-9, "case {case}");
            let obj = |x: &DVector<f64>| 0.5 * x.dot(&(&g * x)) + a.dot(x);
            let best = obj(&s.x);
            for _ in 0..50 {
                let y = &s.x + DVector::from_fn(n, |_, _| 0.1 * next());
                let feasible = (0..m).all(|i| (am.row(i) * &y)[0] <= c[i])
                    && (0..n).all(|j| y[j] >= lo[j] && y[j] <= hi[j]);
                assert!(!feasible || obj(&y) >= best - 1e-12, "case {case}");
            }
        }
    }
}
