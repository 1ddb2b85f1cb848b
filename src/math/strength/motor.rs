//! Motors behind worm reducers: the demand at the motor shaft and the checks against the motor's ratings.
//!
//! Through a worm reducer of ratio i, forward efficiency eta_f and back-driving efficiency eta_b, with the
//! wheel delivering the power P_wheel = T_wheel omega_wheel to the load:
//!
//! ```text
//!     P_wheel >= 0 (motor drives):           P_motor = P_wheel / eta_f
//!     P_wheel <  0 (load drives the wheel):  P_motor = P_wheel eta_b   (>= 0 when self-locking: the motor
//!                                                                        must still push the worm round)
//!     omega_motor = i |omega_wheel|,  T_motor = P_motor / omega_motor
//! ```
//!
//! (Shigley, MED, worm-gearing force analysis, ch. 13; efficiencies as in `worm`.) A step motor is checked
//! on its peak torque against its rated (holding) torque and on its peak speed; its pull-out torque falls
//! with speed, which a single rating cannot show, so the check notes it. A DC motor is checked on its RMS torque over the cycle
//! against the rated (continuous) torque, its peak torque against the peak rating if given, its speed and
//! its power.

use serde::Serialize;

use super::check::{Check, CheckList, Location};
use super::error::{positive, positive_opt, StrengthError};
use super::worm::WormGeometry;

/// The kind of motor.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum MotorKind {
    /// Step motor, open loop.
    Step,
    /// DC (brushed or brushless) motor.
    Dc,
}

/// A motor's ratings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Motor {
    /// Model name.
    pub model: String,
    /// Step or DC.
    pub kind: MotorKind,
    /// Rated torque, in N*m: holding torque of a step motor, continuous torque of a DC motor.
    pub rated_torque_n_m: f64,
    /// Peak (intermittent) torque, in N*m. Default: none.
    pub peak_torque_n_m: Option<f64>,
    /// Highest usable speed, in rad/s. Default: none (speed not checked).
    pub max_speed_rad_s: Option<f64>,
    /// Rated output power, in W. Default: none (power not checked).
    pub rated_power_w: Option<f64>,
}

impl Motor {
    /// Checks the fields.
    pub fn validate(&self, field: &str) -> Result<(), StrengthError> {
        positive(&format!("{field}.rated_torque_n_m"), self.rated_torque_n_m)?;
        positive_opt(&format!("{field}.peak_torque_n_m"), self.peak_torque_n_m)?;
        positive_opt(&format!("{field}.max_speed_rad_s"), self.max_speed_rad_s)?;
        positive_opt(&format!("{field}.rated_power_w"), self.rated_power_w)
    }
}

/// The motor side of a worm reducer at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MotorPoint {
    /// Motor torque, in N*m (> 0: the motor drives).
    pub torque_n_m: f64,
    /// Motor speed, in rad/s.
    pub speed_rad_s: f64,
    /// Motor power, in W.
    pub power_w: f64,
}

/// The motor side of `worm` when its wheel delivers `wheel_power_w` at `wheel_speed_rad_s` (module doc).
pub fn through_reducer(
    worm: &WormGeometry,
    wheel_power_w: f64,
    wheel_speed_rad_s: f64,
) -> MotorPoint {
    let power = if wheel_power_w >= 0.0 {
        wheel_power_w / worm.forward_efficiency()
    } else {
        wheel_power_w * worm.back_driving_efficiency()
    };
    let speed = worm.ratio() * wheel_speed_rad_s.abs();
    MotorPoint {
        torque_n_m: if speed > 0.0 { power / speed } else { 0.0 },
        speed_rad_s: speed,
        power_w: power,
    }
}

/// What a motor must deliver, with where each peak occurs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MotorDemand {
    /// Peak |torque|, in N*m.
    pub torque_peak_n_m: f64,
    /// Where the torque peaks.
    pub torque_peak_location: Location,
    /// RMS torque over the cycle, in N*m (`None` when only a peak is known).
    pub torque_rms_n_m: Option<f64>,
    /// Peak speed, in rad/s.
    pub speed_peak_rad_s: f64,
    /// Where the speed peaks.
    pub speed_peak_location: Location,
    /// Peak power, in W.
    pub power_peak_w: f64,
    /// Where the power peaks.
    pub power_peak_location: Location,
    /// How the demand was found (envelope or curve), for the report.
    pub basis: String,
}

/// The checks of `motor` against `demand`; ids start with `motor.<name>`.
pub fn check_motor(name: &str, motor: &Motor, demand: &MotorDemand) -> CheckList {
    let mut out = CheckList::default();
    let id = |s: &str| format!("motor.{name}.{s}");
    match motor.kind {
        MotorKind::Step => out.push(
            Check::at_most(id("torque"), demand.torque_peak_n_m, motor.rated_torque_n_m, "N*m")
                .describe(format!("peak torque at the worm of {name} against the rated torque of {}", motor.model))
                .method("T_motor = P_motor / (i |omega_wheel|), P_motor = P_wheel / eta_f (motor driving)")
                .at(demand.torque_peak_location)
                .note(format!("{}; a step motor's pull-out torque falls with speed: compare with its curve at {:.0} rpm", demand.basis, demand.speed_peak_rad_s * 60.0 / std::f64::consts::TAU)),
        ),
        MotorKind::Dc => {
            match demand.torque_rms_n_m {
                Some(rms) => out.push(
                    Check::at_most(id("rms_torque"), rms, motor.rated_torque_n_m, "N*m")
                        .describe(format!("RMS torque over the cycle against the continuous rating of {}", motor.model))
                        .method("T_rms = sqrt(sum w_k T_k^2), time weights w_k over one stride")
                        .at(Location::WholeCycle)
                        .note(demand.basis.clone()),
                ),
                None => out.skip(id("rms_torque"), "only a peak load is known: no RMS torque"),
            }
            let peak_limit = motor.peak_torque_n_m.unwrap_or(motor.rated_torque_n_m);
            let mut c = Check::at_most(id("torque"), demand.torque_peak_n_m, peak_limit, "N*m")
                .describe(format!("peak torque against the peak rating of {}", motor.model))
                .method("T_motor = P_motor / (i |omega_wheel|), through the worm efficiencies")
                .at(demand.torque_peak_location)
                .note(demand.basis.clone());
            if motor.peak_torque_n_m.is_none() {
                c = c.note("no peak rating given: compared with the continuous rating");
            }
            out.push(c);
        }
    }
    match motor.max_speed_rad_s {
        Some(max) => out.push(
            Check::at_most(id("speed"), demand.speed_peak_rad_s, max, "rad/s")
                .describe(format!(
                    "peak motor speed against the highest usable speed of {}",
                    motor.model
                ))
                .method("omega_motor = i |omega_wheel|")
                .at(demand.speed_peak_location),
        ),
        None => out.skip(
            id("speed"),
            format!("no maximum speed given for {}", motor.model),
        ),
    }
    match motor.rated_power_w {
        Some(p) => out.push(
            Check::at_most(id("power"), demand.power_peak_w, p, "W")
                .describe(format!(
                    "peak motor power against the rated power of {}",
                    motor.model
                ))
                .method("P_motor = P_wheel / eta_f, or P_wheel eta_b when the load drives")
                .at(demand.power_peak_location)
                .note(demand.basis.clone()),
        ),
        None => out.skip(
            id("power"),
            format!("no rated power given for {}", motor.model),
        ),
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::units::INCH_M;
    use crate::math::strength::worm::WheelMaterial;

    fn set() -> WormGeometry {
        WormGeometry {
            designation: String::new(),
            wheel_teeth: 20,
            starts: 1,
            wheel_pitch_diameter_m: 2.0 * INCH_M,
            worm_pitch_diameter_m: 1.25 * INCH_M,
            normal_pressure_angle_rad: 14.5f64.to_radians(),
            friction_coefficient: 0.1,
            center_distance_m: None,
            face_width_m: None,
            wheel_material: WheelMaterial::Bronze,
            bending_stress_factor_pa: None,
            catalog_output_torque_n_m: None,
            catalog_speed_rad_s: None,
        }
    }

    /// Wheel delivering 10 N*m at 10 rad/s (100 W): motor 200 rad/s, 100 / 0.432860 = 231.02 W,
    /// 1.1551 N*m. The load driving (-100 W): self-locking, eta_b = -0.288739, so the motor still puts in
    /// 28.874 W (0.14437 N*m).
    #[test]
    fn through_the_reference_worm() {
        let w = set();
        let drive = through_reducer(&w, 100.0, -10.0);
        assert!((drive.speed_rad_s - 200.0).abs() < 1e-12);
        assert!((drive.power_w - 100.0 / w.forward_efficiency()).abs() < 1e-12);
        assert!(
            (drive.torque_n_m - 1.1551).abs() < 1e-4,
            "{}",
            drive.torque_n_m
        );
        let overhaul = through_reducer(&w, -100.0, 10.0);
        assert!(
            (overhaul.power_w - 28.8739).abs() < 1e-3,
            "{}",
            overhaul.power_w
        );
        assert!(overhaul.torque_n_m > 0.0);
    }

    #[test]
    fn step_motor_checks_and_skips() {
        let m = Motor {
            model: "AM23-150-2".into(),
            kind: MotorKind::Step,
            rated_torque_n_m: 0.565,
            peak_torque_n_m: None,
            max_speed_rad_s: None,
            rated_power_w: None,
        };
        let d = MotorDemand {
            torque_peak_n_m: 1.2,
            torque_peak_location: Location::Static,
            torque_rms_n_m: None,
            speed_peak_rad_s: 250.0,
            speed_peak_location: Location::Static,
            power_peak_w: 300.0,
            power_peak_location: Location::Static,
            basis: "envelope".into(),
        };
        let out = check_motor("foot_release", &m, &d);
        assert_eq!(out.checks.len(), 1);
        assert_eq!(out.checks[0].id, "motor.foot_release.torque");
        assert!(!out.checks[0].pass);
        assert_eq!(out.not_evaluated.len(), 2);
    }
}
