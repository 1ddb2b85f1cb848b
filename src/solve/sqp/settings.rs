//! The SQP method's settings: iteration cap, KKT tolerances, finite-difference step, and the constants of
//! the trust region and of the exact penalty, with the check that they are usable.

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
    /// Largest trust radius (variable units, infinity norm). Default 1.
    pub max_radius: f64,
    /// Factor by which a successful step that reaches the trust region grows the radius (> 1). Default 2.
    pub radius_grow: f64,
    /// Factor by which a rejected step shrinks the radius, from the smaller of the step length and the
    /// radius (in (0, 1)); also applied to the radius when the model is undefined at an accepted point.
    /// Default 1/4.
    pub radius_shrink: f64,
    /// A step is accepted when the penalty function's actual decrease exceeds this fraction of the
    /// predicted decrease. Default 1/10.
    pub accept_ratio: f64,
    /// An accepted step whose ratio of actual to predicted decrease exceeds this, and that reaches the
    /// trust region, grows the radius. Default 3/4.
    pub grow_ratio: f64,
    /// A step reaches the trust region when its length is at least this fraction of the radius.
    /// Default 0.99.
    pub boundary_fraction: f64,
    /// A step whose ratio of actual to predicted decrease is at most this gets a second-order correction.
    /// Default 3/4.
    pub correction_ratio: f64,
    /// Initial weight nu of the constraint violation in the exact penalty function. Default 10.
    pub initial_penalty: f64,
    /// Factor by which nu grows while the subproblem pays for slack at a feasible point (> 1). Default 10.
    pub penalty_increase: f64,
    /// nu is kept above the largest multiplier times this (> 1): when a multiplier exceeds
    /// nu / `penalty_margin`, nu becomes `penalty_margin` times it. Default 2.
    pub penalty_margin: f64,
    /// nu is not increased for slack at a feasible point once it reaches this. Default
    /// `tolerance::PENALTY_MAX`.
    pub max_penalty: f64,
    /// The Hessian model of the Lagrangian. Default `HessianModel::Bfgs`.
    pub hessian: HessianModel,
}

/// How the SQP method models the Hessian of the Lagrangian.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum HessianModel {
    /// Powell's damped BFGS update from the identity, as SLSQP: no evaluations of its own.
    Bfgs,
    /// Central differences of the Lagrangian's gradient at every new point or new multipliers,
    /// symmetrised and convexified: 2 linearisations per nonlinear variable.
    FiniteDifferences,
}

impl Default for SqpSettings {
    fn default() -> Self {
        SqpSettings {
            max_iterations: 200,
            stationarity_tol: crate::core::tolerance::KKT_STATIONARITY,
            feasibility_tol: crate::core::tolerance::KKT_FEASIBILITY,
            fd_step: crate::core::tolerance::FD_STEP_RELATIVE,
            initial_radius: 0.1,
            max_radius: 1.0,
            radius_grow: 2.0,
            radius_shrink: 0.25,
            accept_ratio: 0.1,
            grow_ratio: 0.75,
            boundary_fraction: 0.99,
            correction_ratio: 0.75,
            initial_penalty: 10.0,
            penalty_increase: 10.0,
            penalty_margin: 2.0,
            max_penalty: crate::core::tolerance::PENALTY_MAX,
            hessian: HessianModel::Bfgs,
        }
    }
}

/// An unusable `SqpSettings` field.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum SqpSettingsError {
    /// `max_iterations` is zero.
    #[error("sqp.max_iterations: must be >= 1, got 0")]
    MaxIterations,
    /// A number outside its range (or not finite).
    #[error("sqp.{field}: must be {requirement}, got {value:e}")]
    OutOfRange {
        /// The field's name.
        field: &'static str,
        /// What the field must be.
        requirement: &'static str,
        /// Its value.
        value: f64,
    },
}

impl SqpSettings {
    /// Checks the settings: every number finite; `max_iterations` >= 1; the tolerances, the
    /// finite-difference step, the radii and the initial penalty > 0; initial radius <= largest radius;
    /// 0 < `radius_shrink` < 1 < `radius_grow`; 0 < `accept_ratio` <= `grow_ratio` < 1;
    /// 0 < `correction_ratio` < 1; 0 < `boundary_fraction` <= 1; `penalty_increase` and `penalty_margin`
    /// > 1; `max_penalty` >= `initial_penalty`.
    ///
    /// `solve` itself does not call this; call it where settings enter the program.
    pub fn validate(&self) -> Result<(), SqpSettingsError> {
        if self.max_iterations == 0 {
            return Err(SqpSettingsError::MaxIterations);
        }
        let checks: [(&'static str, f64, bool, &'static str); 15] = [
            (
                "stationarity_tol",
                self.stationarity_tol,
                self.stationarity_tol > 0.0,
                "> 0",
            ),
            (
                "feasibility_tol",
                self.feasibility_tol,
                self.feasibility_tol > 0.0,
                "> 0",
            ),
            ("fd_step", self.fd_step, self.fd_step > 0.0, "> 0"),
            ("max_radius", self.max_radius, self.max_radius > 0.0, "> 0"),
            (
                "initial_radius",
                self.initial_radius,
                self.initial_radius > 0.0 && self.initial_radius <= self.max_radius,
                "> 0 and <= max_radius",
            ),
            (
                "radius_grow",
                self.radius_grow,
                self.radius_grow > 1.0,
                "> 1",
            ),
            (
                "radius_shrink",
                self.radius_shrink,
                self.radius_shrink > 0.0 && self.radius_shrink < 1.0,
                "in (0, 1)",
            ),
            (
                "grow_ratio",
                self.grow_ratio,
                self.grow_ratio > 0.0 && self.grow_ratio < 1.0,
                "in (0, 1)",
            ),
            (
                "accept_ratio",
                self.accept_ratio,
                self.accept_ratio > 0.0 && self.accept_ratio <= self.grow_ratio,
                "> 0 and <= grow_ratio",
            ),
            (
                "correction_ratio",
                self.correction_ratio,
                self.correction_ratio > 0.0 && self.correction_ratio < 1.0,
                "in (0, 1)",
            ),
            (
                "boundary_fraction",
                self.boundary_fraction,
                self.boundary_fraction > 0.0 && self.boundary_fraction <= 1.0,
                "in (0, 1]",
            ),
            (
                "initial_penalty",
                self.initial_penalty,
                self.initial_penalty > 0.0,
                "> 0",
            ),
            (
                "penalty_increase",
                self.penalty_increase,
                self.penalty_increase > 1.0,
                "> 1",
            ),
            (
                "penalty_margin",
                self.penalty_margin,
                self.penalty_margin > 1.0,
                "> 1",
            ),
            (
                "max_penalty",
                self.max_penalty,
                self.max_penalty >= self.initial_penalty,
                ">= initial_penalty",
            ),
        ];
        for (field, value, in_range, requirement) in checks {
            if !(value.is_finite() && in_range) {
                return Err(SqpSettingsError::OutOfRange {
                    field,
                    requirement: if value.is_finite() {
                        requirement
                    } else {
                        "finite"
                    },
                    value,
                });
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_settings_are_valid() {
        assert_eq!(SqpSettings::default().validate(), Ok(()));
    }

    #[test]
    fn unusable_settings_name_their_field() {
        let zero_it = SqpSettings {
            max_iterations: 0,
            ..SqpSettings::default()
        };
        assert_eq!(zero_it.validate(), Err(SqpSettingsError::MaxIterations));
        // Each case spoils one field of the default settings.
        type Spoil = fn(&mut SqpSettings);
        let cases: [(&str, Spoil); 16] = [
            ("stationarity_tol", |s| s.stationarity_tol = 0.0),
            ("feasibility_tol", |s| s.feasibility_tol = -1e-9),
            ("fd_step", |s| s.fd_step = f64::NAN),
            ("max_radius", |s| s.max_radius = f64::INFINITY),
            ("initial_radius", |s| s.initial_radius = 2.0),
            ("initial_radius", |s| s.initial_radius = 0.0),
            ("radius_grow", |s| s.radius_grow = 1.0),
            ("radius_shrink", |s| s.radius_shrink = 1.0),
            ("grow_ratio", |s| s.grow_ratio = 1.0),
            ("accept_ratio", |s| s.accept_ratio = 0.8),
            ("correction_ratio", |s| s.correction_ratio = 0.0),
            ("boundary_fraction", |s| s.boundary_fraction = 1.5),
            ("initial_penalty", |s| s.initial_penalty = -10.0),
            ("penalty_increase", |s| s.penalty_increase = 0.5),
            ("penalty_margin", |s| s.penalty_margin = 1.0),
            ("max_penalty", |s| s.max_penalty = 1.0),
        ];
        for (name, spoil) in cases {
            let mut s = SqpSettings::default();
            spoil(&mut s);
            match s.validate() {
                Err(SqpSettingsError::OutOfRange { field, .. }) => assert_eq!(field, name),
                other => panic!("{name}: expected out of range, got {other:?}"),
            }
        }
        let nan = SqpSettings {
            fd_step: f64::NAN,
            ..SqpSettings::default()
        };
        assert_eq!(
            nan.validate().unwrap_err().to_string(),
            "sqp.fd_step: must be finite, got NaN"
        );
        let shrink = SqpSettings {
            radius_shrink: 1.5,
            ..SqpSettings::default()
        };
        assert_eq!(
            shrink.validate().unwrap_err().to_string(),
            "sqp.radius_shrink: must be in (0, 1), got 1.5e0"
        );
    }
}
