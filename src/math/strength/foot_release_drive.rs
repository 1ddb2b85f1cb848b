//! The foot-release drive's checks: the crank-slider's wheel torque under the test load, the release
//! motion, the worm set in its operating cases (module `operating`) and the step motor (module
//! `step_motor`).

use std::collections::BTreeMap;

use super::check::{Check, CheckList, Location};
use super::foot_release::{self, FootReleaseInput};
use super::operating::operating_cases;
use super::report::{FootReleaseReport, Peak, WormGearReport};
use super::step_motor::{check_step_motor, step_demand};
use super::worm::{check_worm, WormDemand};

/// Samples of the release motion for its peak crank speed.
const RELEASE_SAMPLES: usize = 400;

/// The foot-release drive's strength and drive checks (self-locked test load, release motion, worm set,
/// step motor in its operating cases), with the worm set's report.
pub fn check_foot_release(
    f: &FootReleaseInput,
    stride_period_s: f64,
) -> (
    FootReleaseReport,
    CheckList,
    BTreeMap<String, WormGearReport>,
) {
    let mut list = CheckList::default();
    let mut worm_gears = BTreeMap::new();
    let g = &f.geometry;
    let worm = &f.worm;
    let mut report = FootReleaseReport {
        geometry: *g,
        retracted_crank_angle_rad: None,
        test_ground_force_n: f.test_ground_force_n,
        wheel_torque_peak_n_m: None,
        wheel_torque_curve: Vec::new(),
        release: None,
        worm_speed_peak_rad_s: None,
        worm_torque_running_n_m: None,
        worm_power_envelope_w: None,
        holding_worm_torque_n_m: None,
        operating: None,
        step: None,
        motor: f.motor.clone(),
    };
    let theta_r = match g.retracted_crank_angle_rad(720) {
        Ok(t) => t,
        Err(reached) => {
            list.push(
                Check::at_least("foot_release.stroke", reached, g.stroke_m, "m")
                    .describe("largest monotonic retraction of the crank-slider against the stroke")
                    .method("rho(theta) = x(theta_e) - x(theta), crank turning at most half a turn from theta_e")
                    .at(Location::Static),
            );
            for id in ["worm.foot_release", "motor.foot_release"] {
                list.skip(id, "the crank-slider does not reach the stroke");
            }
            return (report, list, worm_gears);
        }
    };
    report.retracted_crank_angle_rad = Some(theta_r);
    let curve = foot_release::wheel_torque_curve(g, theta_r, f.test_ground_force_n, f.positions);
    let top = *curve
        .iter()
        .max_by(|a, b| a.wheel_torque_n_m.total_cmp(&b.wheel_torque_n_m))
        .expect("positions >= 2");
    let top_location = Location::CrankAngle {
        crank_angle_rad: top.crank_angle_rad,
        retraction_m: top.retraction_m,
    };
    let retraction_time = 0.5 * f.release_fraction * stride_period_s;
    let motion = foot_release::release_motion(g, theta_r, retraction_time, RELEASE_SAMPLES);
    let worm_speed = worm.ratio() * motion.crank_speed_peak_rad_s;
    let cases = operating_cases(
        worm,
        f.wheel_running_torque_peak_n_m,
        worm_speed,
        top.wheel_torque_n_m,
    );
    let (worm_report, checks) = check_worm(
        "foot_release",
        worm,
        &WormDemand {
            holding_torque_n_m: top.wheel_torque_n_m,
            holding_location: top_location,
            holding_basis: format!(
                "holding {:.0} N on the plate at the worst position of the stroke",
                f.test_ground_force_n
            ),
            running_torque_n_m: f.wheel_running_torque_peak_n_m,
            worm_speed_peak_rad_s: worm_speed,
            self_locking_required: true,
            overload_safety_factor: f.worm_overload_safety_factor,
        },
    );
    list.append(checks);
    worm_gears.insert("foot_release".to_string(), worm_report);
    let step = step_demand(
        &f.motor,
        worm,
        theta_r - g.extended_crank_angle_rad,
        retraction_time,
        motion.crank_speed_peak_rad_s,
        f.motor_safety_factor,
    );
    list.append(check_step_motor("foot_release", &f.motor, &cases, &step));
    report.wheel_torque_peak_n_m = Some(Peak {
        value: top.wheel_torque_n_m,
        location: top_location,
    });
    report.wheel_torque_curve = curve;
    report.release = Some(motion);
    report.worm_speed_peak_rad_s = Some(worm_speed);
    report.worm_torque_running_n_m = Some(cases.running.worm_torque_n_m);
    report.worm_power_envelope_w = Some(cases.running.worm_torque_n_m * worm_speed);
    report.holding_worm_torque_n_m = Some(cases.holding.worm_torque_n_m);
    report.operating = Some(cases);
    report.step = Some(step);
    (report, list, worm_gears)
}

/// The foot-release drive's checks alone (for rating catalog parts): its report and check list.
pub fn foot_release_checks(
    f: &FootReleaseInput,
    stride_period_s: f64,
) -> Result<(FootReleaseReport, CheckList), super::StrengthError> {
    f.validate()?;
    let (report, list, _) = check_foot_release(f, stride_period_s);
    Ok((report, list))
}
