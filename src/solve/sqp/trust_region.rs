//! The SQP method's step: the predicted decrease of the exact penalty phi(x) = f + nu sum max(0, g_i)
//! along the subproblem's step, the trial point with Fletcher's second-order correction, and the
//! acceptance test with the update of the trust radius.

use nalgebra::DVector;

use super::kkt::violation;
use super::linearization::linearize;
use super::method::Sqp;
use super::SmoothProblem;

/// The penalty function at the current point and the decrease its model predicts along a step.
#[derive(Debug, Clone, Copy)]
pub(super) struct MeritModel {
    /// phi(x) = f + nu sum max(0, g_i).
    pub(super) phi: f64,
    /// phi(x) - m(d), with the model m(d) = f + grad f' d + 1/2 d' B d + nu sum max(0, g_i + J_i d).
    pub(super) predicted: f64,
}

impl MeritModel {
    /// The predicted decrease is at round-off level of phi: nothing left to gain.
    pub(super) fn negligible(&self) -> bool {
        self.predicted
            <= crate::core::tolerance::PREDICTED_DECREASE_NEGLIGIBLE * (1.0 + self.phi.abs())
    }
}

impl<P: SmoothProblem> Sqp<'_, P> {
    /// phi at the current point and the predicted decrease of its model along `d`.
    pub(super) fn merit_model(&self, d: &DVector<f64>) -> MeritModel {
        let lin = &self.lin;
        let jd = &lin.jac * d;
        let lin_g: Vec<f64> = lin.g.iter().zip(jd.iter()).map(|(g, v)| g + v).collect();
        let model =
            lin.grad.dot(d) + 0.5 * (d.transpose() * &self.b * d)[0] + self.nu * violation(&lin_g);
        let penalty = self.nu * violation(&lin.g);
        MeritModel {
            phi: lin.f + penalty,
            predicted: penalty - model,
        }
    }

    /// f and g at a trial point (one evaluation); for a problem with exact derivatives its
    /// linearisation, kept for `update_trust_region`.
    fn evaluate_trial(&mut self, x: &[f64]) -> Option<(f64, Vec<f64>)> {
        self.evaluations += 1;
        if !self.problem.has_derivatives() {
            return self.problem.evaluate(x);
        }
        let (lin, _) = linearize(self.problem, x, self.settings.fd_step, &self.lo, &self.hi)?;
        let values = (lin.f, lin.g.clone());
        self.trial_linearizations.push((x.to_vec(), lin));
        Some(values)
    }

    /// x + d clamped to the bounds.
    fn clamped_step(&self, d: &DVector<f64>) -> Vec<f64> {
        (0..self.n)
            .map(|j| (self.x[j] + d[j]).clamp(self.lo[j], self.hi[j]))
            .collect()
    }

    /// The trial point x + d (within the bounds) and the ratio of phi's actual to predicted decrease
    /// there (-1 where the model is undefined or nothing is predicted); replaced by the second-order
    /// correction when the ratio is at most `correction_ratio` and the correction's ratio is larger.
    pub(super) fn trial(&mut self, d: &DVector<f64>, merit: &MeritModel) -> (Vec<f64>, f64) {
        let xt = self.clamped_step(d);
        self.trial_linearizations.clear();
        let trial = self.evaluate_trial(&xt);
        let pred = merit.predicted;
        let ratio = match &trial {
            Some((ft, gt)) if pred > 0.0 => (merit.phi - (ft + self.nu * violation(gt))) / pred,
            _ => -1.0,
        };
        if ratio <= self.settings.correction_ratio && pred > 0.0 {
            if let Some((_, gt)) = &trial {
                if let Some((xs, r)) = self.second_order_correction(d, gt, merit) {
                    if r > ratio {
                        return (xs, r);
                    }
                }
            }
        }
        (xt, ratio)
    }

    /// Second-order correction (Fletcher's Sl1QP; Nocedal & Wright, sec. 15.5) against the Maratos
    /// effect: along a curved active constraint the step leaves a violation of second order that the
    /// merit function punishes, so the trust region cannot grow. The subproblem is solved again with
    /// the constraints shifted by what the linearisation missed, g(x + d) - J d (`g_trial` = g(x + d)),
    /// which moves the step back onto the curved constraints. Returns the corrected point and its ratio.
    fn second_order_correction(
        &mut self,
        d: &DVector<f64>,
        g_trial: &[f64],
        merit: &MeritModel,
    ) -> Option<(Vec<f64>, f64)> {
        let jd = &self.lin.jac * d;
        let shifted: Vec<f64> = g_trial.iter().zip(jd.iter()).map(|(g, v)| g - v).collect();
        let step = self.subproblem_at(&shifted)?;
        let xs = self.clamped_step(&step.d);
        let (fs, gs) = self.evaluate_trial(&xs)?;
        let ratio = (merit.phi - (fs + self.nu * violation(&gs))) / merit.predicted;
        Some((xs, ratio))
    }

    /// Accepts the trial point `xt` when its `ratio` exceeds `accept_ratio` and the model is defined
    /// there (linearising it), and updates the trust radius: a step of infinity norm `step_norm` that
    /// reaches the trust region and predicts well (`grow_ratio`) grows it by `radius_grow`, up to
    /// `max_radius`; a rejected step shrinks it to `radius_shrink` times the smaller of the step and the
    /// radius, an undefined model at an accepted point by `radius_shrink`.
    pub(super) fn update_trust_region(&mut self, xt: Vec<f64>, ratio: f64, step_norm: f64) {
        let s = self.settings;
        if ratio > s.accept_ratio {
            let kept = self
                .trial_linearizations
                .iter()
                .position(|(x, _)| *x == xt)
                .map(|i| self.trial_linearizations.swap_remove(i).1);
            let new_lin = kept.or_else(|| {
                let (lin, e) = linearize(self.problem, &xt, s.fd_step, &self.lo, &self.hi)?;
                self.evaluations += e;
                Some(lin)
            });
            if let Some(new_lin) = new_lin {
                let old_x = std::mem::replace(&mut self.x, xt);
                let old_lin = std::mem::replace(&mut self.lin, new_lin);
                self.previous = Some((old_x, old_lin));
                if ratio > s.grow_ratio && step_norm >= s.boundary_fraction * self.radius {
                    self.radius = (s.radius_grow * self.radius).min(s.max_radius);
                }
            } else {
                self.radius *= s.radius_shrink;
            }
        } else {
            self.radius = s.radius_shrink * step_norm.min(self.radius);
        }
    }
}
