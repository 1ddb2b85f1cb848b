//! The operating cases of a self-locking worm drive, each with its own friction coefficient.
//!
//! - **Running**: the wheel carries its peak running torque T_run while the worm turns at the peak speed of
//!   the release motion. The friction is the one at that sliding speed V_s = omega_w (d/2) / cos(lambda):
//!   the AGMA curve (`worm::agma_friction_coefficient`, Shigley sec. 15-8), never more than the set's
//!   breakaway coefficient f_s. T_worm = T_run / (i eta_f(f_run)).
//! - **Starting**: the same wheel torque from rest, with the breakaway (static) coefficient f_s, the
//!   design's `friction-coefficient`. T_worm = T_run / (i eta_f(f_s)). The design gives only the peak
//!   running torque, so starting against it is an upper bound.
//! - **Holding**: the test ground force held at the worst position of the stroke. A set that self-locks
//!   (tan(lambda) < f_s, brief sec. 5) needs no motor torque; one that does not needs
//!   T_worm = T_hold max(eta_b(f_s), 0) / i, a check of its own against the motor's holding torque.
//!
//! Efficiencies as in `worm` (Shigley, worm-gearing force analysis): eta_f falls as f rises, so the
//! running case (lower friction) never needs more worm torque than the starting case.

use serde::Serialize;

use super::worm::{
    agma_friction_coefficient, back_driving_efficiency, forward_efficiency, WormGeometry,
};
use crate::core::units::M_S_PER_FT_MIN;

/// A driving case (running or starting).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DrivingCase {
    /// Friction coefficient of this case.
    pub friction_coefficient: f64,
    /// Where the friction coefficient comes from, in words.
    pub friction_basis: String,
    /// Sliding speed at the worm's pitch diameter, in m/s.
    pub sliding_speed_m_s: f64,
    /// Worm speed, in rad/s.
    pub worm_speed_rad_s: f64,
    /// Forward efficiency (worm driving) at this friction.
    pub forward_efficiency: f64,
    /// Wheel torque, in N*m.
    pub wheel_torque_n_m: f64,
    /// Worm (motor) torque T_wheel / (i eta_f), in N*m.
    pub worm_torque_n_m: f64,
}

/// The holding case.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HoldingCase {
    /// tan(lambda) < f_s.
    pub self_locking: bool,
    /// Breakaway friction coefficient f_s.
    pub friction_coefficient: f64,
    /// Back-driving efficiency at f_s (<= 0: the wheel cannot turn the worm).
    pub back_driving_efficiency: f64,
    /// Wheel torque held, in N*m.
    pub wheel_torque_n_m: f64,
    /// Worm torque needed to hold it: 0 when self-locking, else T_hold max(eta_b, 0) / i, in N*m.
    pub worm_torque_n_m: f64,
}

/// The three operating cases of a worm drive.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OperatingCases {
    /// Running at the peak worm speed.
    pub running: DrivingCase,
    /// Starting from rest.
    pub starting: DrivingCase,
    /// Holding the test load.
    pub holding: HoldingCase,
}

/// The running friction coefficient at `worm_speed_rad_s`: the AGMA curve at the sliding speed, capped by
/// the set's breakaway coefficient; with where it comes from.
pub fn running_friction(worm: &WormGeometry, worm_speed_rad_s: f64) -> (f64, String) {
    let v = worm.sliding_speed_m_s(worm_speed_rad_s);
    let agma = agma_friction_coefficient(v / M_S_PER_FT_MIN);
    if agma < worm.friction_coefficient {
        (
            agma,
            format!("AGMA 6034-B92 curve at V_s = {v:.2} m/s (Shigley sec. 15-8)"),
        )
    } else {
        (
            worm.friction_coefficient,
            format!(
                "the set's breakaway coefficient (the AGMA curve gives {agma:.4} at V_s = {v:.2} m/s; \
                 running friction is taken no higher than breakaway)"
            ),
        )
    }
}

fn driving(
    worm: &WormGeometry,
    f: f64,
    basis: String,
    worm_speed_rad_s: f64,
    wheel_torque_n_m: f64,
) -> DrivingCase {
    let eta = forward_efficiency(worm.lead_angle_rad(), worm.normal_pressure_angle_rad, f);
    DrivingCase {
        friction_coefficient: f,
        friction_basis: basis,
        sliding_speed_m_s: worm.sliding_speed_m_s(worm_speed_rad_s),
        worm_speed_rad_s,
        forward_efficiency: eta,
        wheel_torque_n_m,
        worm_torque_n_m: wheel_torque_n_m / (worm.ratio() * eta),
    }
}

/// The operating cases of `worm` (module doc) for the peak running wheel torque, the peak worm speed of
/// the release motion and the wheel torque held under the test load.
pub fn operating_cases(
    worm: &WormGeometry,
    running_wheel_torque_n_m: f64,
    worm_speed_peak_rad_s: f64,
    holding_wheel_torque_n_m: f64,
) -> OperatingCases {
    let (f_run, basis) = running_friction(worm, worm_speed_peak_rad_s);
    let f_s = worm.friction_coefficient;
    let eta_b = back_driving_efficiency(worm.lead_angle_rad(), worm.normal_pressure_angle_rad, f_s);
    let self_locking = worm.self_locking();
    OperatingCases {
        running: driving(
            worm,
            f_run,
            basis,
            worm_speed_peak_rad_s,
            running_wheel_torque_n_m,
        ),
        starting: driving(
            worm,
            f_s,
            "the set's breakaway coefficient (design friction-coefficient)".into(),
            0.0,
            running_wheel_torque_n_m,
        ),
        holding: HoldingCase {
            self_locking,
            friction_coefficient: f_s,
            back_driving_efficiency: eta_b,
            wheel_torque_n_m: holding_wheel_torque_n_m,
            worm_torque_n_m: if self_locking {
                0.0
            } else {
                holding_wheel_torque_n_m * eta_b.max(0.0) / worm.ratio()
            },
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::strength::worm::tests::reference_set;

    /// Running at the reference release's peak worm speed 246.3 rad/s (2352 rpm; docs/strength.md sec. 8).
    /// Hand calculation: V_s = 246.3 x 0.015875 m / cos(4.5739 deg) = 3.9225 m/s = 772.15 ft/min;
    /// f = 0.103 exp(-0.110 x 772.15^0.45) + 0.012 = 0.02350;
    /// eta_f = (0.968148 - 0.02350 x 0.08) / (0.968148 + 0.02350 / 0.08) = 0.76570;
    /// worm torque 10.5 / (20 x 0.76570) = 0.6856 N*m (the "about 0.024, 77 % and about 0.7 N*m").
    #[test]
    fn running_efficiency_at_the_computed_sliding_speed() {
        let w = reference_set();
        let c = operating_cases(&w, 10.5, 246.3, 42.87);
        let r = &c.running;
        assert!(
            (r.sliding_speed_m_s - 3.9225).abs() < 1e-3,
            "{}",
            r.sliding_speed_m_s
        );
        assert!(
            (r.friction_coefficient - 0.02350).abs() < 1e-5,
            "{}",
            r.friction_coefficient
        );
        assert!(
            (r.forward_efficiency - 0.7657).abs() < 1e-4,
            "{}",
            r.forward_efficiency
        );
        assert!(
            (r.worm_torque_n_m - 0.6856).abs() < 1e-4,
            "{}",
            r.worm_torque_n_m
        );
        // Starting: the breakaway 0.1, eta 0.432860, 10.5 / (20 x 0.432860) = 1.21286 N*m.
        assert!((c.starting.worm_torque_n_m - 1.212_86).abs() < 1e-5);
        // Self-locked: no holding torque.
        assert!(c.holding.self_locking && c.holding.worm_torque_n_m == 0.0);
    }

    /// Not self-locking (f = 0.024 < tan(lambda) = 0.08): holding 42.87 N*m needs
    /// eta_b = (0.968148 - 0.024 / 0.08) / (0.968148 + 0.024 x 0.08) = 0.668148 / 0.970068 = 0.688764,
    /// 42.87 x 0.688764 / 20 = 1.47637 N*m, its own case; running stays at the running torque
    /// (f = min(0.024, 0.02350) = 0.02350, 0.6856 N*m), below the holding torque.
    #[test]
    fn holding_is_its_own_case_when_the_set_does_not_self_lock() {
        let mut w = reference_set();
        w.friction_coefficient = 0.024;
        let c = operating_cases(&w, 10.5, 246.3, 42.87);
        assert!(!c.holding.self_locking);
        assert!((c.holding.back_driving_efficiency - 0.688_764).abs() < 1e-6);
        assert!((c.holding.worm_torque_n_m - 1.476_37).abs() < 1e-5);
        assert!((c.running.worm_torque_n_m - 0.6856).abs() < 1e-4);
        assert!(c.running.worm_torque_n_m < c.holding.worm_torque_n_m);
        // Starting at the breakaway 0.024: eta = (0.968148 - 0.00192) / (0.968148 + 0.3) = 0.761920.
        assert!((c.starting.forward_efficiency - 0.761_920).abs() < 1e-6);
    }

    /// The study's motor figures are the wheel torques over the ratio (brief sec. 5): with no friction,
    /// 9.68 / 20 = 0.484 N*m and 10.5 / 20 = 0.525 N*m, in every driving case.
    #[test]
    fn frictionless_reproduces_the_study() {
        let mut w = reference_set();
        w.friction_coefficient = 0.0;
        for (wheel, study) in [(9.68, 0.484), (10.5, 0.525)] {
            let c = operating_cases(&w, wheel, 246.3, 42.87);
            assert!((c.running.worm_torque_n_m - study).abs() < 1e-12);
            assert!((c.starting.worm_torque_n_m - study).abs() < 1e-12);
        }
    }

    /// Friction only ever lowers efficiency, forward and back-driving, at any lead and pressure angle.
    #[test]
    fn friction_only_lowers_efficiency() {
        for lead_deg in [1.0, 4.57, 10.0, 25.0, 40.0] {
            for phi_deg in [14.5, 20.0, 25.0] {
                let (l, p) = (f64::to_radians(lead_deg), f64::to_radians(phi_deg));
                let mut last = (1.0 + 1e-15, 1.0 + 1e-15);
                for k in 0..=60 {
                    let f = 0.005 * k as f64;
                    let now = (
                        forward_efficiency(l, p, f),
                        back_driving_efficiency(l, p, f),
                    );
                    assert!(now.0 < last.0 && now.1 < last.1, "lead {lead_deg}, f {f}");
                    assert!(now.0 <= 1.0);
                    last = now;
                }
            }
        }
        // And the running case never needs more than the starting case.
        let w = reference_set();
        for speed in [1.0, 10.0, 100.0, 1000.0] {
            let c = operating_cases(&w, 10.5, speed, 0.0);
            assert!(c.running.worm_torque_n_m <= c.starting.worm_torque_n_m);
        }
    }
}
