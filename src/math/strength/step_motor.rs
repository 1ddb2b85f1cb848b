//! The foot release's step motor on the worm: steps, step rate, and torque at that rate.
//!
//! - **Steps for the stroke** (the study's open-loop control counts them): n = i theta_r / theta_step, the
//!   crank sweep theta_r turned by the worm i times, over the motor's step angle.
//! - **Step rate**: f_step = i omega_crank,peak / theta_step, from the release motion's peak crank speed.
//! - **Acceleration**: the release motion starts at the crank's dead centre, where the harmonic plate
//!   motion asks the crank for its full speed at once; a step motor must ramp. gaitcam takes the
//!   trapezoidal speed profile that reaches the release motion's peak speed omega_p and still covers the
//!   sweep theta_r in the retraction time tau_h: ramp time t_a = tau_h - theta_r / omega_p, acceleration
//!   alpha = omega_p / t_a (crank), i alpha at the worm.
//! - **Pull-out torque check**: SF (T_run + (J_rotor + J_worm) i alpha_crank) <= T_pull-out(f_step), the
//!   pull-out curve interpolated linearly in the step rate (a motor whose table ends below f_step does not
//!   reach the rate at all). T_run from the running case (module `operating`).
//! - **Starting**: SF T_start <= T_pull-out(0) (the holding torque when no curve is given).
//! - **Holding** (only for a set that does not self-lock): SF T_hold <= the motor's holding torque.
//!
//! Safety factor default 1.5: Oriental Motor's sizing rule for step motors asks for a torque margin of 1.5
//! to 2 on the pull-out torque ("Motor sizing calculations", technical reference); the lower end is used.
//! The worm's inertia, when not given, is a solid steel cylinder of the worm's pitch diameter d and a length
//! of the wheel's pitch diameter D (the threaded length spans about the wheel): J = pi rho d^4 D / 32,
//! rho = 7850 kg/m^3 (Shigley Table A-5), an estimate the report names.

use serde::Serialize;

use super::check::{Check, CheckList, Location};
use super::error::{positive, StrengthError};
use super::operating::OperatingCases;
use super::worm::WormGeometry;
use crate::io::catalog::motors::StepMotorEntry;

/// Default safety factor on the step motor's torque (module doc).
pub const STEP_MOTOR_SAFETY_FACTOR: f64 = 1.5;
/// Density of steel, kg/m^3 (Shigley, Table A-5).
pub const STEEL_DENSITY_KG_M3: f64 = 7850.0;

/// One point of a pull-out curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PullOutPoint {
    /// Full-step rate, in steps/s.
    pub step_rate_hz: f64,
    /// Pull-out torque at that rate, in N*m.
    pub torque_n_m: f64,
}

/// A step motor (catalog entry or the design's own figures), SI.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StepMotor {
    /// Model name.
    pub model: String,
    /// Where the figures come from.
    pub source: String,
    /// Which figures are assumed (empty: all published).
    pub assumed: Vec<String>,
    /// Holding torque, in N*m.
    pub holding_torque_n_m: f64,
    /// The holding torque is a lower bound ("above 80 oz*in"), not a rating.
    pub holding_torque_is_lower_bound: bool,
    /// Rotor inertia, in kg*m^2 (`None`: unknown).
    pub rotor_inertia_kg_m2: Option<f64>,
    /// Full step angle, in rad.
    pub step_angle_rad: f64,
    /// Pull-out torque against full-step rate, rates increasing (empty: unknown).
    pub pull_out: Vec<PullOutPoint>,
}

impl From<&StepMotorEntry> for StepMotor {
    /// A catalog step motor (`io::catalog::motors`): its pull-out curve as (rate, torque) points.
    fn from(e: &StepMotorEntry) -> Self {
        Self {
            model: e.model.clone(),
            source: e.source.clone(),
            assumed: e.assumed.clone(),
            holding_torque_n_m: e.holding_torque_n_m,
            holding_torque_is_lower_bound: e.holding_torque_is_lower_bound,
            rotor_inertia_kg_m2: e.rotor_inertia_kg_m2,
            step_angle_rad: e.step_angle_rad,
            pull_out: e
                .pull_out_steps_per_s
                .iter()
                .zip(&e.pull_out_torque_n_m)
                .map(|(&step_rate_hz, &torque_n_m)| PullOutPoint {
                    step_rate_hz,
                    torque_n_m,
                })
                .collect(),
        }
    }
}

impl StepMotor {
    /// Checks the fields (`field` prefixes the paths in errors).
    pub fn validate(&self, field: &str) -> Result<(), StrengthError> {
        positive(
            &format!("{field}.holding_torque_n_m"),
            self.holding_torque_n_m,
        )?;
        positive(&format!("{field}.step_angle_rad"), self.step_angle_rad)?;
        if let Some(j) = self.rotor_inertia_kg_m2 {
            positive(&format!("{field}.rotor_inertia_kg_m2"), j)?;
        }
        for w in self.pull_out.windows(2) {
            if w[1].step_rate_hz <= w[0].step_rate_hz {
                return Err(StrengthError::input(
                    format!("{field}.pull_out"),
                    "step rates must increase",
                ));
            }
        }
        for p in &self.pull_out {
            if !(p.step_rate_hz >= 0.0 && p.torque_n_m >= 0.0 && p.torque_n_m.is_finite()) {
                return Err(StrengthError::input(
                    format!("{field}.pull_out"),
                    format!("rates and torques must be >= 0, got {p:?}"),
                ));
            }
        }
        Ok(())
    }

    /// The highest step rate of the pull-out curve, in steps/s.
    pub fn max_step_rate_hz(&self) -> Option<f64> {
        self.pull_out.last().map(|p| p.step_rate_hz)
    }

    /// Pull-out torque at `rate_hz` by linear interpolation (the first value below the table); `None`
    /// without a curve or above its last rate.
    pub fn pull_out_at(&self, rate_hz: f64) -> Option<f64> {
        let first = self.pull_out.first()?;
        if rate_hz <= first.step_rate_hz {
            return Some(first.torque_n_m);
        }
        self.pull_out.windows(2).find_map(|w| {
            (rate_hz <= w[1].step_rate_hz).then(|| {
                let s = (rate_hz - w[0].step_rate_hz) / (w[1].step_rate_hz - w[0].step_rate_hz);
                w[0].torque_n_m + s * (w[1].torque_n_m - w[0].torque_n_m)
            })
        })
    }

    /// The torque available when starting: the curve's first value, else the holding torque.
    pub fn starting_torque_n_m(&self) -> f64 {
        self.pull_out
            .first()
            .map_or(self.holding_torque_n_m, |p| p.torque_n_m)
    }
}

/// What the release motion asks of the step motor.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StepDemand {
    /// Motor step angle, in rad.
    pub step_angle_rad: f64,
    /// Full steps from extended to retracted.
    pub steps_for_stroke: f64,
    /// Peak full-step rate, in steps/s.
    pub step_rate_peak_hz: f64,
    /// Ramp time of the trapezoidal profile, in s (`None`: the release motion cannot be ramped).
    pub ramp_time_s: Option<f64>,
    /// Worm angular acceleration, in rad/s^2.
    pub worm_acceleration_rad_s2: f64,
    /// Worm inertia used, in kg*m^2.
    pub worm_inertia_kg_m2: f64,
    /// How the worm inertia was found.
    pub worm_inertia_basis: String,
    /// Safety factor on the torques.
    pub safety_factor: f64,
}

/// The worm's inertia estimate (module doc), in kg*m^2.
pub fn worm_inertia_estimate_kg_m2(worm: &WormGeometry) -> f64 {
    std::f64::consts::PI / 32.0
        * STEEL_DENSITY_KG_M3
        * worm.worm_pitch_diameter_m.powi(4)
        * worm.wheel_pitch_diameter_m
}

/// Ramp time and acceleration of the trapezoidal profile with peak speed `peak_rad_s` covering
/// `sweep_rad` in `time_s` (module doc); `None` when the peak is not above the mean speed.
pub fn trapezoid(sweep_rad: f64, time_s: f64, peak_rad_s: f64) -> Option<(f64, f64)> {
    let ramp = time_s - sweep_rad / peak_rad_s;
    (ramp > 0.0 && peak_rad_s > 0.0).then(|| (ramp, peak_rad_s / ramp))
}

/// The step motor's demand for a crank sweep `sweep_rad` in `retraction_time_s` with the release
/// motion's peak crank speed.
pub fn step_demand(
    motor: &StepMotor,
    worm: &WormGeometry,
    sweep_rad: f64,
    retraction_time_s: f64,
    crank_speed_peak_rad_s: f64,
    safety_factor: f64,
) -> StepDemand {
    let i = worm.ratio();
    let ramp = trapezoid(sweep_rad, retraction_time_s, crank_speed_peak_rad_s);
    StepDemand {
        step_angle_rad: motor.step_angle_rad,
        steps_for_stroke: i * sweep_rad / motor.step_angle_rad,
        step_rate_peak_hz: i * crank_speed_peak_rad_s / motor.step_angle_rad,
        ramp_time_s: ramp.map(|r| r.0),
        worm_acceleration_rad_s2: ramp.map_or(f64::INFINITY, |r| i * r.1),
        worm_inertia_kg_m2: worm_inertia_estimate_kg_m2(worm),
        worm_inertia_basis: format!(
            "estimated: solid steel cylinder d = {:.2} mm, length D = {:.2} mm",
            1e3 * worm.worm_pitch_diameter_m,
            1e3 * worm.wheel_pitch_diameter_m
        ),
        safety_factor,
    }
}

/// The step motor's checks; ids start with `motor.<name>`.
pub fn check_step_motor(
    name: &str,
    motor: &StepMotor,
    cases: &OperatingCases,
    d: &StepDemand,
) -> CheckList {
    let mut out = CheckList::default();
    let id = |s: &str| format!("motor.{name}.{s}");
    let sf = d.safety_factor;
    let figures = if motor.assumed.is_empty() {
        format!("figures of {}: {}", motor.model, motor.source)
    } else {
        format!(
            "figures of {} ({}); assumed: {}",
            motor.model,
            motor.source,
            motor.assumed.join(", ")
        )
    };
    let bound = if motor.holding_torque_is_lower_bound {
        " (a lower bound, not a rating)"
    } else {
        ""
    };
    let st = &cases.starting;
    out.push(
        Check::at_most(id("starting_torque"), sf * st.worm_torque_n_m, motor.starting_torque_n_m(), "N*m")
            .describe(format!(
                "starting from rest: worm torque {:.3} N*m x SF {sf} for the running wheel torque {:.2} N*m at breakaway friction f = {:.3} (eta {:.3}), against {} of {}{bound}",
                st.worm_torque_n_m, st.wheel_torque_n_m, st.friction_coefficient, st.forward_efficiency,
                if motor.pull_out.is_empty() { "the holding torque" } else { "the pull-out torque at the lowest rate" },
                motor.model
            ))
            .method("T = T_wheel / (i eta_f(f_s)), eta_f = (cos phi_n - f tan lambda) / (cos phi_n + f cot lambda)")
            .at(Location::Static)
            .note(figures.clone()),
    );
    let rn = &cases.running;
    match (
        motor.pull_out_at(d.step_rate_peak_hz),
        motor.max_step_rate_hz(),
        motor.rotor_inertia_kg_m2,
    ) {
        (_, None, _) => {
            out.skip(
                id("step_rate"),
                format!(
                    "no pull-out curve for {}: whether it reaches {:.0} steps/s is unknown",
                    motor.model, d.step_rate_peak_hz
                ),
            );
            out.skip(
                id("pull_out_torque"),
                format!(
                    "no pull-out curve for {}: the torque at {:.0} steps/s is unknown",
                    motor.model, d.step_rate_peak_hz
                ),
            );
        }
        (torque, Some(max), rotor) => {
            out.push(
                Check::at_most(id("step_rate"), d.step_rate_peak_hz, max, "steps/s")
                    .describe(format!(
                        "peak step rate of the release ({:.0} full steps for the stroke) against the end of the pull-out curve of {}",
                        d.steps_for_stroke, motor.model
                    ))
                    .method("f_step = i omega_crank,peak / theta_step; n = i theta_r / theta_step")
                    .at(Location::Static)
                    .note(figures.clone()),
            );
            match (torque, rotor, d.ramp_time_s) {
                (None, _, _) => out.skip(
                    id("pull_out_torque"),
                    format!(
                        "{} does not reach {:.0} steps/s",
                        motor.model, d.step_rate_peak_hz
                    ),
                ),
                (_, None, _) => out.skip(
                    id("pull_out_torque"),
                    format!("rotor inertia of {} unknown", motor.model),
                ),
                (_, _, None) => out.skip(
                    id("pull_out_torque"),
                    "the release motion's peak crank speed is not above its mean: no ramp fits",
                ),
                (Some(limit), Some(j_r), Some(ramp)) => {
                    let inertia = (j_r + d.worm_inertia_kg_m2) * d.worm_acceleration_rad_s2;
                    let load = rn.worm_torque_n_m + inertia;
                    out.push(
                        Check::at_most(id("pull_out_torque"), sf * load, limit, "N*m")
                            .describe(format!(
                                "running at {:.0} steps/s: (worm torque {:.3} N*m at f = {:.4}, eta {:.3} + inertia ({:.3e} + {:.3e}) kg*m^2 x {:.0} rad/s^2 = {:.3} N*m) x SF {sf} against the pull-out torque of {}",
                                d.step_rate_peak_hz, rn.worm_torque_n_m, rn.friction_coefficient, rn.forward_efficiency,
                                j_r, d.worm_inertia_kg_m2, d.worm_acceleration_rad_s2, inertia, motor.model
                            ))
                            .method("SF (T_wheel / (i eta_f(f(V_s))) + (J_rotor + J_worm) alpha_worm) <= T_pull-out(f_step), linear in the step rate")
                            .at(Location::Static)
                            .note(format!("friction: {}; trapezoidal ramp {:.1} ms; worm inertia {}", rn.friction_basis, 1e3 * ramp, d.worm_inertia_basis))
                            .note(figures.clone()),
                    );
                }
            }
        }
    }
    let h = &cases.holding;
    if !h.self_locking {
        out.push(
            Check::at_most(id("holding_torque"), sf * h.worm_torque_n_m, motor.holding_torque_n_m, "N*m")
                .describe(format!(
                    "holding: the set does not self-lock (f = {:.3}): worm torque {:.3} N*m x SF {sf} to hold {:.2} N*m on the wheel (eta_b {:.3}) against the holding torque of {}{bound}",
                    h.friction_coefficient, h.worm_torque_n_m, h.wheel_torque_n_m, h.back_driving_efficiency, motor.model
                ))
                .method("T = T_hold max(eta_b(f_s), 0) / i, eta_b = (cos phi_n - f cot lambda) / (cos phi_n + f tan lambda)")
                .at(Location::Static)
                .note(figures),
        );
    }
    for c in &mut out.checks {
        c.assumed = motor.assumed.clone();
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn motor(pull_out: &[(f64, f64)]) -> StepMotor {
        StepMotor {
            model: "test".into(),
            source: "test".into(),
            assumed: vec![],
            holding_torque_n_m: 1.0,
            holding_torque_is_lower_bound: false,
            rotor_inertia_kg_m2: Some(1e-5),
            step_angle_rad: 1.8f64.to_radians(),
            pull_out: pull_out
                .iter()
                .map(|&(r, t)| PullOutPoint {
                    step_rate_hz: r,
                    torque_n_m: t,
                })
                .collect(),
        }
    }

    /// Linear interpolation by hand: between (1000, 0.9) and (3000, 0.5) at 2500 steps/s,
    /// 0.9 + (1500 / 2000) (0.5 - 0.9) = 0.6 N*m; the first value below the table; none above it.
    #[test]
    fn pull_out_interpolation() {
        let m = motor(&[(100.0, 1.0), (1000.0, 0.9), (3000.0, 0.5)]);
        m.validate("m").unwrap();
        assert!((m.pull_out_at(2500.0).unwrap() - 0.6).abs() < 1e-12);
        assert_eq!(m.pull_out_at(0.0), Some(1.0));
        assert_eq!(m.pull_out_at(3000.0), Some(0.5));
        assert_eq!(m.pull_out_at(3000.1), None);
        assert_eq!(motor(&[]).pull_out_at(10.0), None);
        assert!(motor(&[(10.0, 1.0), (5.0, 1.0)]).validate("m").is_err());
    }

    /// The reference release (docs/strength.md sec. 8): crank sweep 120 deg in 0.198 s, peak crank speed
    /// 12.32 rad/s, ratio 20, 1.8 deg steps. Steps: 20 x (2 pi / 3) / (pi / 100) = 1333.3; rate
    /// 20 x 12.32 / 0.0314159 = 7843.1 steps/s; ramp 0.198 - 2.0944 / 12.32 = 0.028 s, crank acceleration
    /// 12.32 / 0.028 = 440.0 rad/s^2, worm 8800 rad/s^2.
    #[test]
    fn step_count_rate_and_ramp() {
        let w = crate::math::strength::worm::tests::reference_set();
        let d = step_demand(
            &motor(&[]),
            &w,
            2.0 * std::f64::consts::PI / 3.0,
            0.198,
            12.32,
            1.5,
        );
        assert!((d.steps_for_stroke - 4000.0 / 3.0).abs() < 1e-9);
        assert!(
            (d.step_rate_peak_hz - 7843.1).abs() < 0.1,
            "{}",
            d.step_rate_peak_hz
        );
        let ramp = 0.198 - (2.0 * std::f64::consts::PI / 3.0) / 12.32;
        assert!((ramp - 0.028_000_4).abs() < 1e-6);
        assert!((d.ramp_time_s.unwrap() - ramp).abs() < 1e-9);
        assert!((d.worm_acceleration_rad_s2 - 20.0 * 12.32 / ramp).abs() < 1e-6);
        // J = pi/32 x 7850 x 0.03175^4 x 0.0508 = 3.9784e-5 kg*m^2.
        assert!(
            (d.worm_inertia_kg_m2 - 3.9784e-5).abs() < 1e-9,
            "{}",
            d.worm_inertia_kg_m2
        );
        assert_eq!(trapezoid(1.0, 0.1, 5.0), None);
    }
}
