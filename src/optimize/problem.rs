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

use super::evaluate::{evaluate, Evaluation, LoadLimits, NoAssembly};
use super::sqp::SmoothProblem;
use super::variables::{apply, Bounded};
use super::Term;
use crate::cam::CamSettings;
use crate::trajectory::LegTrajectory;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The optimization problem of one design.
pub struct CamProblem<'a> {
    /// Settings of the starting design.
    pub base: CamSettings,
    /// The bounded variables.
    pub vars: Vec<Bounded>,
    /// Both legs.
    pub legs: Vec<&'a LegTrajectory>,
    /// Stride fractions evaluated.
    pub ts: Vec<f64>,
    /// Load and strength limits.
    pub limits: LoadLimits,
    /// Objective terms and weights.
    pub terms: Vec<(Term, f64)>,
    /// Scale of each term (its value at the start, or a typical size), SI.
    pub scales: Vec<f64>,
    /// Evaluations so far.
    pub evaluations: std::sync::Arc<AtomicUsize>,
}

impl CamProblem<'_> {
    /// The settings of a normalised point.
    pub fn settings(&self, xi: &[f64]) -> CamSettings {
        apply(&self.base, &self.vars, &xi[..self.vars.len()])
    }

    /// Evaluates the design part of a point.
    pub fn evaluate_design(&self, xi: &[f64]) -> Result<Evaluation, NoAssembly> {
        self.evaluations.fetch_add(1, Ordering::Relaxed);
        let terms: Vec<Term> = self.terms.iter().map(|(t, _)| *t).collect();
        evaluate(
            &self.settings(xi),
            &self.legs,
            &self.ts,
            &self.limits,
            &terms,
        )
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

impl SmoothProblem for CamProblem<'_> {
    fn dimension(&self) -> usize {
        self.vars.len() + self.terms.len()
    }

    fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        let n = self.vars.len();
        let mut lo = vec![0.0; n];
        let mut hi = vec![1.0; n];
        for _ in &self.terms {
            lo.push(0.0);
            hi.push(crate::tolerance::EPIGRAPH_MAX);
        }
        (lo, hi)
    }

    fn linear_variables(&self) -> Vec<bool> {
        // The epigraph variables enter the objective and the constraints linearly.
        (0..self.dimension())
            .map(|j| j >= self.vars.len())
            .collect()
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
                .map(|v| v + crate::tolerance::CONSTRAINT_BACKOFF)
                .collect();
        for j in 0..self.terms.len() {
            g.extend(ev.terms[j].iter().map(|v| v / self.scales[j] - x[n + j]));
        }
        Some((f, g))
    }
}
