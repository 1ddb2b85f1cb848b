//! The foot-release drive: a self-locking worm turns a crank; a connecting rod moves the lower footplate
//! (the slider) along the leg to shorten it during swing.
//!
//! # Kinematics (crank-slider)
//!
//! The crank pivot is fixed in the upper plate; x is measured from it along the slider axis towards the
//! ground. Crank radius a, rod length b, the slider axis offset e from the pivot. At crank angle theta
//! (from the slider axis) the slider pin sits at
//!
//! ```text
//!     x(theta) = a cos(theta) + sqrt(b^2 - (a sin(theta) - e)^2)
//!     dx/dtheta = -a sin(theta) - a cos(theta) (a sin(theta) - e) / sqrt(b^2 - (a sin(theta) - e)^2)
//! ```
//!
//! (Norton, Design of Machinery, ch. 4, slider-crank position analysis). The plate is extended at
//! theta_e (default 0: the dead centre, where the stance load passes through the crank pivot and the wheel
//! carries no torque) and retracted by rho(theta) = x(theta_e) - x(theta); the crank turns from theta_e
//! until rho = stroke.
//!
//! # Wheel torque under a ground force
//!
//! A ground force F pushing the plate towards the pivot must be held by the wheel with, by virtual work,
//! |T_wheel(theta)| = F |drho/dtheta| at every position of the stroke (massless, frictionless links). The
//! study loaded the plate with twice the design ground force, 2200 N, and found 40.8 N*m (brief sec. 5).
//!
//! # Release motion
//!
//! The plate retracts in the first half of the release interval tau_h = release_fraction T_stride / 2 and
//! extends in the second half. gaitcam assumes a harmonic retraction rho(tau) = (S/2)(1 - cos(pi tau/tau_h)),
//! whose peak speed pi S / (2 tau_h) is 0.238 m/s for the reference (S = 30 mm, 36 % of 1.1 s), close to the
//! study's 0.24 m/s. The crank speed is d(theta)/dt = (drho/dt) / (drho/dtheta); the worm turns i times
//! faster.
//!
//! # Default geometry
//!
//! [`FootReleaseGeometry::from_stroke`]: no offset, extended at the dead centre, rod length half the plate
//! stack (50 mm of 100 mm: crank and rod fit inside the stack), and the crank radius that retracts the
//! stroke in a third of a turn (120 deg). A full half-turn (dead centre to dead centre, a = S/2) would need
//! less torque but leaves no travel margin and stops the plate at a second toggle; 120 deg keeps the
//! retracted position away from it. For the reference (S = 30 mm, stack 100 mm): a = 20 sqrt(2) - 10 =
//! 18.28 mm.

use serde::Serialize;

use super::error::{finite, non_negative, positive, StrengthError};
use super::step_motor::StepMotor;
use super::worm::WormGeometry;
use crate::core::tolerance;

/// The default crank sweep from extended to retracted, a third of a turn, in rad.
pub const DEFAULT_SWEEP_RAD: f64 = 2.0 * std::f64::consts::PI / 3.0;

/// The foot-release crank-slider.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FootReleaseGeometry {
    /// Crank radius a, in m.
    pub crank_radius_m: f64,
    /// Connecting rod length b, in m (b > a + |e|).
    pub rod_length_m: f64,
    /// Offset e of the slider axis from the crank pivot, in m. Default 0.
    pub offset_m: f64,
    /// Crank angle theta_e at the extended position, in rad. Default 0 (the dead centre for e = 0).
    pub extended_crank_angle_rad: f64,
    /// Retraction stroke S, in m (brief: 30 mm).
    pub stroke_m: f64,
    /// Height of the plate stack, in m (brief: 100 mm).
    pub plate_stack_m: f64,
}

impl FootReleaseGeometry {
    /// The default geometry for a stroke and plate stack (module doc): e = 0, theta_e = 0, b = stack / 2,
    /// a such that rho(120 deg) = stroke, by bisection.
    pub fn from_stroke(stroke_m: f64, plate_stack_m: f64) -> Result<Self, StrengthError> {
        positive("foot_release.stroke_m", stroke_m)?;
        positive("foot_release.plate_stack_m", plate_stack_m)?;
        let b = 0.5 * plate_stack_m;
        let make = |a: f64| Self {
            crank_radius_m: a,
            rod_length_m: b,
            offset_m: 0.0,
            extended_crank_angle_rad: 0.0,
            stroke_m,
            plate_stack_m,
        };
        let (mut lo, mut hi) = (0.0, b);
        // rho(120 deg) at a = b is 1.5 b + b - b/2 = 2 b = stack: the stroke must be shorter than the stack.
        if stroke_m >= plate_stack_m {
            return Err(StrengthError::input(
                "foot_release.stroke_m",
                format!("the stroke {stroke_m} m must be shorter than the plate stack {plate_stack_m} m"),
            ));
        }
        // The bracket's width relative to its size as well: at a stack of 1e24 mm the spacing of f64
        // values near b exceeds the absolute tolerance, and the loop never ended (issue 25, item 14).
        let width = |hi: f64| tolerance::BISECTION_LENGTH_M.max(4.0 * f64::EPSILON * hi);
        let mut steps = 0;
        while hi - lo > width(hi) && steps < tolerance::BISECTION_MAX_STEPS {
            steps += 1;
            let mid = 0.5 * (lo + hi);
            if make(mid).retraction_m(DEFAULT_SWEEP_RAD) < stroke_m {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Ok(make(0.5 * (lo + hi)))
    }

    /// Checks the fields.
    pub fn validate(&self) -> Result<(), StrengthError> {
        positive("foot_release.geometry.crank_radius_m", self.crank_radius_m)?;
        positive("foot_release.geometry.rod_length_m", self.rod_length_m)?;
        finite("foot_release.geometry.offset_m", self.offset_m)?;
        finite(
            "foot_release.geometry.extended_crank_angle_rad",
            self.extended_crank_angle_rad,
        )?;
        positive("foot_release.geometry.stroke_m", self.stroke_m)?;
        positive("foot_release.geometry.plate_stack_m", self.plate_stack_m)?;
        if self.rod_length_m <= self.crank_radius_m + self.offset_m.abs() {
            return Err(StrengthError::input(
                "foot_release.geometry.rod_length_m",
                format!(
                    "must exceed crank radius + |offset| = {} m so the slider assembles at every crank angle",
                    self.crank_radius_m + self.offset_m.abs()
                ),
            ));
        }
        if self.stroke_m >= self.plate_stack_m {
            return Err(StrengthError::input(
                "foot_release.geometry.stroke_m",
                "must be shorter than the plate stack",
            ));
        }
        Ok(())
    }

    fn root(&self, theta: f64) -> f64 {
        let y = self.crank_radius_m * theta.sin() - self.offset_m;
        (self.rod_length_m * self.rod_length_m - y * y).sqrt()
    }

    /// Slider position x(theta) from the crank pivot along the axis, in m.
    pub fn slider_position_m(&self, theta_rad: f64) -> f64 {
        self.crank_radius_m * theta_rad.cos() + self.root(theta_rad)
    }

    /// dx/dtheta, in m/rad.
    pub fn dx_dtheta_m(&self, theta_rad: f64) -> f64 {
        let a = self.crank_radius_m;
        let y = a * theta_rad.sin() - self.offset_m;
        -a * theta_rad.sin() - a * theta_rad.cos() * y / self.root(theta_rad)
    }

    /// Retraction rho(theta) = x(theta_e) - x(theta), in m.
    pub fn retraction_m(&self, theta_rad: f64) -> f64 {
        self.slider_position_m(self.extended_crank_angle_rad) - self.slider_position_m(theta_rad)
    }

    /// drho/dtheta = -dx/dtheta, in m/rad (the wheel torque per newton of ground force).
    pub fn drho_dtheta_m(&self, theta_rad: f64) -> f64 {
        -self.dx_dtheta_m(theta_rad)
    }

    /// The crank angle at retraction `rho_m` on [theta_e, theta_r], where rho increases: Newton's
    /// method on rho(theta) - rho_m with rho' = `drho_dtheta_m`, kept inside a bracket that every
    /// evaluation narrows, and a bisection step wherever Newton's would leave it (at the dead centre
    /// theta_e rho' is zero). It stops when a step is below `tolerance::CRANK_ANGLE_RAD`, or the
    /// bracket narrower than that.
    fn angle_at_retraction(&self, rho_m: f64, theta_r: f64) -> f64 {
        let (mut lo, mut hi) = (self.extended_crank_angle_rad, theta_r);
        // rho(theta) = x(theta_e) - x(theta) (`retraction_m`), with x(theta_e) once.
        let extended_m = self.slider_position_m(self.extended_crank_angle_rad);
        let mut theta = 0.5 * (lo + hi);
        while hi - lo > tolerance::CRANK_ANGLE_RAD {
            let excess = extended_m - self.slider_position_m(theta) - rho_m;
            if excess < 0.0 {
                lo = theta;
            } else {
                hi = theta;
            }
            let slope = self.drho_dtheta_m(theta);
            let newton = theta - excess / slope;
            let next = if slope > 0.0 && newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
            if (next - theta).abs() <= tolerance::CRANK_ANGLE_RAD {
                return next;
            }
            theta = next;
        }
        0.5 * (lo + hi)
    }

    /// The crank angle theta_r where the retraction reaches the stroke, turning from theta_e by at most half
    /// a turn; `Err(largest retraction reached)` when the stroke is out of reach or the retraction does not
    /// increase all the way (the extended position is not a dead centre).
    pub fn retracted_crank_angle_rad(&self, samples: usize) -> Result<f64, f64> {
        let start = self.extended_crank_angle_rad;
        let far = start + std::f64::consts::PI;
        let n = samples.max(2);
        let mut best: f64 = 0.0;
        let mut previous = 0.0;
        for k in 1..=n {
            let theta = start + (far - start) * k as f64 / n as f64;
            let rho = self.retraction_m(theta);
            if rho < previous {
                return Err(best);
            }
            best = best.max(rho);
            // A stroke of exactly 2a (dead centre to dead centre) is reached to round-off.
            if rho >= self.stroke_m - tolerance::LENGTH_M {
                return Ok(self.angle_at_retraction(self.stroke_m, theta));
            }
            previous = rho;
        }
        Err(best)
    }
}

/// The foot-release drive as the strength checks need it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FootReleaseInput {
    /// The crank-slider.
    pub geometry: FootReleaseGeometry,
    /// Ground force on the plate held in every position (self-locked check), in N. The lead's default:
    /// twice the design ground force, as the study did (2200 N).
    pub test_ground_force_n: f64,
    /// Peak running torque on the wheel during the release motion (simulation), in N*m.
    pub wheel_running_torque_peak_n_m: f64,
    /// Fraction of the stride the release motion (retract and extend) takes.
    pub release_fraction: f64,
    /// The worm set (must be self-locking).
    pub worm: WormGeometry,
    /// The step motor on the worm.
    pub motor: StepMotor,
    /// Safety factor on the step motor's torques (default 1.5, `step_motor`).
    pub motor_safety_factor: f64,
    /// Required safety factor of the worm wheel's momentary overload capacity over the held torque.
    pub worm_overload_safety_factor: f64,
    /// Positions along the stroke for the torque curve. Default 121.
    pub positions: usize,
}

impl FootReleaseInput {
    /// Checks the fields.
    pub fn validate(&self) -> Result<(), StrengthError> {
        self.geometry.validate()?;
        positive("foot_release.test_ground_force_n", self.test_ground_force_n)?;
        non_negative(
            "foot_release.wheel_running_torque_peak_n_m",
            self.wheel_running_torque_peak_n_m,
        )?;
        if !(self.release_fraction > 0.0 && self.release_fraction < 1.0) {
            return Err(StrengthError::input(
                "foot_release.release_fraction",
                format!("must lie in (0, 1), got {}", self.release_fraction),
            ));
        }
        self.worm.validate("foot_release.worm")?;
        self.motor.validate("foot_release.motor")?;
        positive("foot_release.motor_safety_factor", self.motor_safety_factor)?;
        positive(
            "foot_release.worm_overload_safety_factor",
            self.worm_overload_safety_factor,
        )?;
        if self.positions < 2 {
            return Err(StrengthError::input(
                "foot_release.positions",
                "needs at least 2",
            ));
        }
        Ok(())
    }
}

/// One position of the stroke.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StrokePoint {
    /// Crank angle, in rad.
    pub crank_angle_rad: f64,
    /// Retraction, in m.
    pub retraction_m: f64,
    /// Wheel torque holding the test ground force, F |drho/dtheta|, in N*m.
    pub wheel_torque_n_m: f64,
}

/// The release motion's speeds.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ReleaseMotion {
    /// Time of the retraction (half the release interval), in s.
    pub retraction_time_s: f64,
    /// Peak plate speed, pi S / (2 tau_h), in m/s.
    pub plate_speed_peak_m_s: f64,
    /// Peak crank (wheel) speed, in rad/s.
    pub crank_speed_peak_rad_s: f64,
    /// When the crank speed peaks, from the start of the retraction, in s.
    pub crank_speed_peak_time_s: f64,
    /// Retraction at that time, in m.
    pub crank_speed_peak_retraction_m: f64,
}

/// Wheel torque over the stroke under `force_n` at `positions` crank angles from theta_e to theta_r.
pub fn wheel_torque_curve(
    g: &FootReleaseGeometry,
    theta_r: f64,
    force_n: f64,
    positions: usize,
) -> Vec<StrokePoint> {
    let n = positions.max(2);
    (0..n)
        .map(|k| {
            let theta = g.extended_crank_angle_rad
                + (theta_r - g.extended_crank_angle_rad) * k as f64 / (n - 1) as f64;
            StrokePoint {
                crank_angle_rad: theta,
                retraction_m: g.retraction_m(theta),
                wheel_torque_n_m: force_n * g.drho_dtheta_m(theta).abs(),
            }
        })
        .collect()
}

/// The harmonic release motion (module doc), sampled at `samples` mid-interval times.
pub fn release_motion(
    g: &FootReleaseGeometry,
    theta_r: f64,
    retraction_time_s: f64,
    samples: usize,
) -> ReleaseMotion {
    let pi = std::f64::consts::PI;
    let s = g.stroke_m;
    let m = samples.max(2);
    let mut peak = (0.0, 0.0, 0.0);
    for j in 0..m {
        let tau = (j as f64 + 0.5) / m as f64 * retraction_time_s;
        let phase = pi * tau / retraction_time_s;
        let rho = 0.5 * s * (1.0 - phase.cos());
        let rho_dot = 0.5 * s * pi / retraction_time_s * phase.sin();
        let theta = g.angle_at_retraction(rho, theta_r);
        let omega = rho_dot / g.drho_dtheta_m(theta);
        if omega.abs() > peak.0 {
            peak = (omega.abs(), tau, rho);
        }
    }
    ReleaseMotion {
        retraction_time_s,
        plate_speed_peak_m_s: pi * s / (2.0 * retraction_time_s),
        crank_speed_peak_rad_s: peak.0,
        crank_speed_peak_time_s: peak.1,
        crank_speed_peak_retraction_m: peak.2,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn inline(a: f64, b: f64) -> FootReleaseGeometry {
        FootReleaseGeometry {
            crank_radius_m: a,
            rod_length_m: b,
            offset_m: 0.0,
            extended_crank_angle_rad: 0.0,
            stroke_m: 0.03,
            plate_stack_m: 0.1,
        }
    }

    /// Hand values (Norton, Design of Machinery, ch. 4): a = 15 mm, b = 50 mm at 90 deg:
    /// x = sqrt(2500 - 225) = 47.697 mm, dx/dtheta = -15 mm; rho = 65 - 47.697 = 17.303 mm. Derivative against central differences.
    #[test]
    fn crank_slider_position_and_derivative() {
        let g = inline(0.015, 0.05);
        g.validate().unwrap();
        let q = std::f64::consts::FRAC_PI_2;
        assert!((g.slider_position_m(q) - 0.047_697).abs() < 1e-6);
        assert!((g.dx_dtheta_m(q) + 0.015).abs() < 1e-15);
        assert!((g.retraction_m(q) - 0.017_303).abs() < 1e-6);
        let mut off = g;
        off.offset_m = 0.004;
        for &t in &[0.1, 0.7, 1.3, 2.0, 2.9] {
            let h = 1e-6;
            let fd = (off.slider_position_m(t + h) - off.slider_position_m(t - h)) / (2.0 * h);
            assert!(
                (fd - off.dx_dtheta_m(t)).abs() < 1e-9,
                "theta {t}: {fd} vs {}",
                off.dx_dtheta_m(t)
            );
        }
    }

    /// Dead centre to dead centre (a = S / 2 = 15 mm) reaches the 30 mm stroke at exactly 180 deg.
    #[test]
    fn half_turn_reaches_twice_the_crank() {
        let g = inline(0.015, 0.05);
        let theta = g.retracted_crank_angle_rad(720).unwrap();
        assert!((theta - std::f64::consts::PI).abs() < 1e-5, "{theta}");
        let short = inline(0.01, 0.05);
        let reached = short.retracted_crank_angle_rad(720).unwrap_err();
        assert!((reached - 0.02).abs() < 1e-9);
    }

    /// The default: b = 50 mm and a with rho(120 deg) = 30 mm (in mm):
    /// 1.5 a + 50 - sqrt(2500 - 0.75 a^2) = 30, squared: a^2 + 20 a - 700 = 0, a = 20 sqrt(2) - 10 = 18.2843.
    #[test]
    fn default_geometry_from_stroke() {
        let g = FootReleaseGeometry::from_stroke(0.03, 0.1).unwrap();
        assert_eq!(g.rod_length_m, 0.05);
        assert!((g.retraction_m(DEFAULT_SWEEP_RAD) - 0.03).abs() < 1e-11);
        let a = g.crank_radius_m * 1000.0;
        assert!((1.5 * a + 50.0 - (2500.0 - 0.75 * a * a).sqrt() - 30.0).abs() < 1e-8);
        assert!((a - (20.0 * 2f64.sqrt() - 10.0)).abs() < 1e-8, "{a}");
        let theta = g.retracted_crank_angle_rad(720).unwrap();
        assert!((theta - DEFAULT_SWEEP_RAD).abs() < 1e-9);
        assert!(FootReleaseGeometry::from_stroke(0.2, 0.1).is_err());
    }

    /// Issue 25, item 14: a plate stack of 1e24 mm or more looped forever (the bracket's absolute 1e-12 m
    /// is below the spacing of f64 values at that scale). The bisection ends, at the scale's own
    /// precision, for any size.
    #[test]
    fn a_huge_plate_stack_validates_or_refuses_in_bounded_time() {
        for stack_m in [1e21, 1e35, 1e100] {
            let stroke_m = 0.3 * stack_m;
            let g = FootReleaseGeometry::from_stroke(stroke_m, stack_m).unwrap();
            let rho = g.retraction_m(DEFAULT_SWEEP_RAD);
            assert!(
                (rho - stroke_m).abs() <= 1e-12 * stroke_m,
                "{stack_m}: {rho}"
            );
        }
    }

    /// Virtual work: the wheel torque integrated over the stroke is the work of the force, F S.
    #[test]
    fn torque_curve_does_the_force_s_work() {
        let g = FootReleaseGeometry::from_stroke(0.03, 0.1).unwrap();
        let theta_r = g.retracted_crank_angle_rad(720).unwrap();
        let curve = wheel_torque_curve(&g, theta_r, 2200.0, 2001);
        let mut work = 0.0;
        for w in curve.windows(2) {
            work += 0.5
                * (w[0].wheel_torque_n_m + w[1].wheel_torque_n_m)
                * (w[1].crank_angle_rad - w[0].crank_angle_rad);
        }
        assert!((work / (2200.0 * 0.03) - 1.0).abs() < 1e-6, "{work}");
        assert_eq!(curve[0].wheel_torque_n_m, 0.0);
    }

    /// The crank angle at a retraction closes rho(theta) = rho to round-off, inside [theta_e, theta_r],
    /// for offset and in-line crank-sliders, at the ends of the stroke and between.
    #[test]
    fn the_angle_at_a_retraction_closes_it() {
        let mut off = inline(0.015, 0.05);
        off.offset_m = 0.004;
        // The extended dead centre: crank and rod in line, (a + b) sin theta_e = e.
        off.extended_crank_angle_rad = (off.offset_m / 0.065).asin();
        for g in [inline(0.015, 0.05), inline(0.02, 0.09), off] {
            let theta_r = g.retracted_crank_angle_rad(720).unwrap();
            assert!((g.retraction_m(theta_r) - g.stroke_m).abs() < 1e-13);
            for k in 0..=50 {
                let rho = g.stroke_m * k as f64 / 50.0;
                let theta = g.angle_at_retraction(rho, theta_r);
                assert!(theta >= g.extended_crank_angle_rad && theta <= theta_r);
                assert!(
                    (g.retraction_m(theta) - rho).abs() < 1e-13,
                    "rho {rho}: {} at {theta}",
                    g.retraction_m(theta)
                );
            }
        }
    }

    /// Harmonic retraction of 30 mm in 0.198 s: peak plate speed pi 0.03 / (2 0.198) = 0.23800 m/s. With a
    /// half-turn crank and an infinitely long rod the crank would turn uniformly at pi / 0.198 = 15.867 rad/s;
    /// with b = 50 mm it is close to that.
    #[test]
    fn release_motion_speeds() {
        let g = inline(0.015, 0.05);
        let theta_r = g.retracted_crank_angle_rad(720).unwrap();
        let m = release_motion(&g, theta_r, 0.198, 400);
        assert!((m.plate_speed_peak_m_s - 0.238).abs() < 1e-5);
        let uniform = std::f64::consts::PI / 0.198;
        assert!(
            (m.crank_speed_peak_rad_s / uniform - 1.0).abs() < 0.35,
            "{}",
            m.crank_speed_peak_rad_s
        );
    }
}
