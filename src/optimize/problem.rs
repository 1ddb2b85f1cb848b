//! The cam design problem in the form the SQP method solves: normalised design variables xi in [0, 1]
//! and one epigraph variable zeta_j per objective term, so that a peak ("the largest outer radius over the
//! cycle") becomes smooth constraints:
//!
//! ```text
//! minimise sum_j w_j zeta_j   subject to   v_ij / scale_j - zeta_j <= 0 for every sample i,  g(xi) + b <= 0
//! ```
//!
//! with the back-off b = `tolerance::CONSTRAINT_BACKOFF`, so that an active constraint ends just inside
//! its limit.

use super::evaluate::{
    evaluate, evaluate_candidate, Candidate, Evaluation, LoadLimits, NoAssembly,
};
use super::samples::Samples;
use super::variables::{apply, Bounded, VariableAccess};
use crate::core::scalar::Real;
use crate::core::scalar::{gradient, seeded, Dual};
use crate::design::ObjectiveTerm;
use crate::solve::sqp::{FirstOrder, SmoothProblem};
use crate::stages::cam::CamSettings;
use nalgebra::{DMatrix, DVector};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The optimization problem of one design.
pub struct CamProblem {
    /// Settings of the starting design.
    pub base: CamSettings,
    /// The bounded variables.
    pub vars: Vec<Bounded>,
    /// Both legs' samples (stride fractions, hip jets, loads).
    pub samples: Samples,
    /// Load and strength limits.
    pub limits: LoadLimits,
    /// Objective terms and weights.
    pub terms: Vec<(ObjectiveTerm, f64)>,
    /// Scale of each term (its value at the start, or a typical size), SI.
    pub scales: Vec<f64>,
    /// Evaluations so far.
    pub evaluations: std::sync::Arc<AtomicUsize>,
}

impl CamProblem {
    /// The settings of a normalised point.
    pub fn settings(&self, xi: &[f64]) -> CamSettings {
        apply(&self.base, &self.vars, &xi[..self.vars.len()])
    }

    /// Evaluates the design part of a point.
    pub fn evaluate_design(&self, xi: &[f64]) -> Result<Evaluation, NoAssembly> {
        self.evaluations.fetch_add(1, Ordering::Relaxed);
        let terms: Vec<ObjectiveTerm> = self.terms.iter().map(|(t, _)| *t).collect();
        evaluate(&self.settings(xi), &self.samples, &self.limits, &terms)
    }

    /// Weighted scaled objective of an evaluation (the peaks, as the epigraph variables will be).
    pub fn objective(&self, ev: &Evaluation) -> f64 {
        self.terms
            .iter()
            .enumerate()
            .map(|(j, (_, w))| w * ev.peak(j) / self.scales[j])
            .sum()
    }

    /// The full point for the SQP method: design variables, then the epigraph variables at their peaks.
    pub fn lift(&self, xi: &[f64], ev: &Evaluation) -> Vec<f64> {
        let mut x = xi[..self.vars.len()].to_vec();
        for j in 0..self.terms.len() {
            x.push(ev.peak(j) / self.scales[j]);
        }
        x
    }
}

/// The most design variables the exact derivatives are compiled for (every `Variable`).
const MAX_VARIABLES: usize = 5;

impl CamProblem {
    /// The values and exact first derivatives at x for N design variables (module doc): the rows in
    /// dual numbers whose derivative parts are d/dxi_k (each variable seeded with its slope
    /// upper - lower), the epigraph rows v / scale_j - zeta_j with -1 in zeta_j's column.
    fn first_order_in<const N: usize>(&self, x: &[f64]) -> Option<FirstOrder> {
        let n = self.vars.len();
        debug_assert_eq!(n, N);
        self.evaluations.fetch_add(1, Ordering::Relaxed);
        let settings = self.settings(x);
        let base = Candidate::of(&settings);
        let mut cand: Candidate<Dual<N>> = Candidate {
            linkage: base.linkage.lift(),
            crank_offset_rad: Real::constant(base.crank_offset_rad),
        };
        for (k, b) in self.vars.iter().enumerate() {
            let v = b.variable.get(&settings);
            b.variable
                .set_in(&mut cand, seeded(v, k, b.upper - b.lower));
        }
        let terms: Vec<ObjectiveTerm> = self.terms.iter().map(|(t, _)| *t).collect();
        let ev = evaluate_candidate(&settings, &cand, &self.samples, &self.limits, &terms).ok()?;
        let dim = self.dimension();
        let rows = ev.g.len() + ev.terms.iter().map(Vec::len).sum::<usize>();
        let mut g = Vec::with_capacity(rows);
        let mut jac = DMatrix::zeros(rows, dim);
        let mut put = |v: &Dual<N>, scale: f64, zeta: Option<(usize, f64)>| {
            let i = g.len();
            let d = gradient(v);
            for k in 0..n {
                jac[(i, k)] = d[k] / scale;
            }
            match zeta {
                Some((j, z)) => {
                    jac[(i, n + j)] = -1.0;
                    g.push(v.value() / scale - z);
                }
                None => g.push(v.value() + crate::core::tolerance::CONSTRAINT_BACKOFF),
            }
        };
        for v in &ev.g {
            put(v, 1.0, None);
        }
        for (j, values) in ev.terms.iter().enumerate() {
            for v in values {
                put(v, self.scales[j], Some((j, x[n + j])));
            }
        }
        let mut grad = DVector::zeros(dim);
        let mut f = 0.0;
        for (j, (_, w)) in self.terms.iter().enumerate() {
            grad[n + j] = *w;
            f += w * x[n + j];
        }
        Some(FirstOrder { f, g, grad, jac })
    }
}

impl SmoothProblem for CamProblem {
    fn dimension(&self) -> usize {
        self.vars.len() + self.terms.len()
    }

    fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        let n = self.vars.len();
        let mut lo = vec![0.0; n];
        let mut hi = vec![1.0; n];
        for _ in &self.terms {
            lo.push(0.0);
            hi.push(crate::core::tolerance::EPIGRAPH_MAX);
        }
        (lo, hi)
    }

    fn linear_variables(&self) -> Vec<bool> {
        // The epigraph variables enter the objective and the constraints linearly.
        (0..self.dimension())
            .map(|j| j >= self.vars.len())
            .collect()
    }

    fn has_derivatives(&self) -> bool {
        (1..=MAX_VARIABLES).contains(&self.vars.len())
    }

    fn first_order(&self, x: &[f64]) -> Option<FirstOrder> {
        match self.vars.len() {
            1 => self.first_order_in::<1>(x),
            2 => self.first_order_in::<2>(x),
            3 => self.first_order_in::<3>(x),
            4 => self.first_order_in::<4>(x),
            5 => self.first_order_in::<5>(x),
            _ => None,
        }
    }

    fn evaluate(&self, x: &[f64]) -> Option<(f64, Vec<f64>)> {
        let n = self.vars.len();
        let ev = self.evaluate_design(x).ok()?;
        let f = self
            .terms
            .iter()
            .enumerate()
            .map(|(j, (_, w))| w * x[n + j])
            .sum();
        let mut g: Vec<f64> =
            ev.g.iter()
                .map(|v| v + crate::core::tolerance::CONSTRAINT_BACKOFF)
                .collect();
        for j in 0..self.terms.len() {
            g.extend(ev.terms[j].iter().map(|v| v / self.scales[j] - x[n + j]));
        }
        Some((f, g))
    }
}
