//! The hip drive's gearmotor on the cam shaft: peak torque at speed, RMS torque over the stride (thermal),
//! peak and mean power.
//!
//! At every phase k the cam shaft carries T_k at the cam speed omega (one revolution per stride):
//!
//! ```text
//!     T_peak = max |T_k|                   against the gearmotor's peak output torque T_p i eta
//!     T_rms  = sqrt(sum w_k T_k^2)         against its continuous output torque T_c i eta (thermal)
//!     omega  = 2 pi / T_stride             against its highest output speed omega_max / i
//!     P_peak = max |T_k omega|,  P_mean = sum w_k |T_k omega|   (P_mean against the rated power x eta)
//! ```
//!
//! w_k are the time weights of the phases (`load_path::cycle_weights`). With a hip-moment curve the T_k
//! are the load path's signed torques; with only a peak hip moment (an envelope applied at every phase)
//! they are upper bounds and so are T_rms and P_mean: the report says which.

use serde::Serialize;

use super::check::{Check, CheckList, Location};
use super::load_path::PhaseLoads;
use crate::io::catalog::motors::Gearmotor;

/// What the cam shaft asks of the hip gearmotor.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HipDemand {
    /// Peak |cam torque|, in N*m.
    pub torque_peak_n_m: f64,
    /// Where it peaks.
    pub torque_peak_location: Location,
    /// RMS cam torque over the stride, in N*m.
    pub torque_rms_n_m: f64,
    /// Cam speed, in rad/s.
    pub speed_rad_s: f64,
    /// Peak |power|, in W.
    pub power_peak_w: f64,
    /// Mean |power| over the stride, in W.
    pub power_mean_w: f64,
    /// How the torques were found.
    pub basis: String,
}

/// The demand of the load path's phases with their time weights (module doc).
pub fn hip_demand(phases: &[PhaseLoads], weights: &[f64], basis: &str) -> HipDemand {
    let top = phases
        .iter()
        .max_by(|a, b| a.cam_torque_n_m.abs().total_cmp(&b.cam_torque_n_m.abs()))
        .expect("at least two phases (validated)");
    let speed = phases
        .iter()
        .map(|p| p.cam_speed_rad_s.abs())
        .fold(0.0, f64::max);
    let rms = phases
        .iter()
        .zip(weights)
        .map(|(p, w)| w * p.cam_torque_n_m * p.cam_torque_n_m)
        .sum::<f64>()
        .sqrt();
    let mean = phases
        .iter()
        .zip(weights)
        .map(|(p, w)| w * p.cam_power_w.abs())
        .sum();
    HipDemand {
        torque_peak_n_m: top.cam_torque_n_m.abs(),
        torque_peak_location: Location::stride(top.stride_fraction, top.time_s),
        torque_rms_n_m: rms,
        speed_rad_s: speed,
        power_peak_w: phases
            .iter()
            .map(|p| p.cam_power_w.abs())
            .fold(0.0, f64::max),
        power_mean_w: mean,
        basis: basis.to_string(),
    }
}

/// Continuous torque at the gearhead's output, T_c i eta, in N*m.
pub fn output_continuous_torque_n_m(g: &Gearmotor) -> f64 {
    g.continuous_torque_n_m * g.gear_ratio * g.gear_efficiency
}

/// Peak torque at the gearhead's output, T_p i eta, in N*m.
pub fn output_peak_torque_n_m(g: &Gearmotor) -> f64 {
    g.peak_torque_n_m * g.gear_ratio * g.gear_efficiency
}

/// Highest output speed, omega_max / i, in rad/s.
pub fn output_max_speed_rad_s(g: &Gearmotor) -> f64 {
    g.max_speed_rad_s / g.gear_ratio
}

/// Rated power at the output, P eta, in W.
pub fn output_rated_power_w(g: &Gearmotor) -> f64 {
    g.rated_power_w * g.gear_efficiency
}

/// The gearmotor's checks against the demand; ids start with `motor.hip`. `origin` says how the part was
/// chosen (named by the design, or the catalog's smallest adequate one).
pub fn check_gearmotor(g: &Gearmotor, d: &HipDemand, origin: &str) -> CheckList {
    let mut out = CheckList::default();
    let figures = format!(
        "{origin}; figures of {}: {}{}",
        g.model,
        g.source,
        if g.assumed.is_empty() {
            String::new()
        } else {
            format!("; assumed: {}", g.assumed.join(", "))
        }
    );
    let gear = format!(
        "gearhead {}:1 at efficiency {}",
        g.gear_ratio, g.gear_efficiency
    );
    out.push(
        Check::at_most(
            "motor.hip.peak_torque",
            d.torque_peak_n_m,
            output_peak_torque_n_m(g),
            "N*m",
        )
        .describe(format!(
            "peak cam torque at {:.1} rpm against the peak output torque of {} ({gear})",
            d.speed_rad_s * 60.0 / std::f64::consts::TAU,
            g.model
        ))
        .method("T_peak = max |T_k| <= T_p i eta")
        .at(d.torque_peak_location)
        .note(d.basis.clone())
        .note(figures.clone()),
    );
    out.push(
        Check::at_most(
            "motor.hip.rms_torque",
            d.torque_rms_n_m,
            output_continuous_torque_n_m(g),
            "N*m",
        )
        .describe(format!(
            "RMS cam torque over the stride (thermal) against the continuous output torque of {} ({gear})",
            g.model
        ))
        .method("T_rms = sqrt(sum w_k T_k^2) <= T_c i eta")
        .at(Location::WholeCycle)
        .note(d.basis.clone())
        .note(figures.clone()),
    );
    out.push(
        Check::at_most(
            "motor.hip.speed",
            d.speed_rad_s,
            output_max_speed_rad_s(g),
            "rad/s",
        )
        .describe(format!(
            "cam speed against the highest output speed of {}",
            g.model
        ))
        .method("omega = 2 pi / T_stride <= omega_max / i")
        .at(Location::WholeCycle)
        .note(figures.clone()),
    );
    out.push(
        Check::at_most(
            "motor.hip.mean_power",
            d.power_mean_w,
            output_rated_power_w(g),
            "W",
        )
        .describe(format!(
            "mean cam power over the stride (peak {:.1} W) against the rated output power of {}",
            d.power_peak_w, g.model
        ))
        .method("P_mean = sum w_k |T_k omega| <= P_rated eta")
        .at(Location::WholeCycle)
        .note(d.basis.clone())
        .note(figures),
    );
    for c in &mut out.checks {
        c.assumed = g.assumed.clone();
    }
    out
}

/// The first gearmotor of `list` (smallest first) that passes every check.
pub fn smallest_gearmotor<'a>(list: &'a [Gearmotor], d: &HipDemand) -> Option<&'a Gearmotor> {
    list.iter()
        .find(|g| check_gearmotor(g, d, "").checks.iter().all(|c| c.pass))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn phase(t: f64, torque: f64) -> PhaseLoads {
        let omega = -std::f64::consts::TAU;
        PhaseLoads {
            stride_fraction: t,
            time_s: t,
            cam_torque_n_m: torque,
            cam_speed_rad_s: omega,
            cam_power_w: torque * omega,
            ..PhaseLoads::default()
        }
    }

    /// Hand calculation: four equal-weight phases with torques 10, -20, 0, 20 N*m at 2 pi rad/s:
    /// T_rms = sqrt((100 + 400 + 0 + 400) / 4) = 15 N*m; peak 20 N*m; P_peak = 20 x 2 pi = 125.66 W;
    /// P_mean = (10 + 20 + 0 + 20) x 2 pi / 4 = 78.54 W.
    #[test]
    fn rms_torque_and_powers_by_hand() {
        let phases: Vec<PhaseLoads> = [10.0, -20.0, 0.0, 20.0]
            .iter()
            .enumerate()
            .map(|(k, &t)| phase(k as f64 / 4.0, t))
            .collect();
        let d = hip_demand(&phases, &[0.25; 4], "test");
        assert!((d.torque_rms_n_m - 15.0).abs() < 1e-12);
        assert!((d.torque_peak_n_m - 20.0).abs() < 1e-12);
        assert!((d.power_peak_w - 40.0 * std::f64::consts::PI).abs() < 1e-9);
        assert!((d.power_mean_w - 12.5 * std::f64::consts::TAU).abs() < 1e-9);
        let g = Gearmotor {
            model: "g".into(),
            source: "s".into(),
            assumed: vec![],
            continuous_torque_n_m: 0.4,
            peak_torque_n_m: 1.0,
            max_speed_rad_s: 330.0,
            rated_power_w: 100.0,
            gear_ratio: 50.0,
            gear_efficiency: 0.8,
        };
        // Output: continuous 16 N*m >= 15, peak 40 >= 20, 6.6 rad/s >= 2 pi, 80 W >= 78.54 W.
        let checks = check_gearmotor(&g, &d, "named by the design");
        assert!(checks.checks.iter().all(|c| c.pass), "{:?}", checks.checks);
        let mut weak = g.clone();
        weak.continuous_torque_n_m = 0.3;
        assert!(smallest_gearmotor(&[weak.clone(), g.clone()], &d) == Some(&g));
        assert!(smallest_gearmotor(&[weak], &d).is_none());
    }
}
