//! The hip drive's part of the strength checks: the load path's peaks over the cycle (coupler force,
//! cam normal force, guide side load, cam torque and power) and the drive behind the cam shaft (a motor
//! through the hip reducer, the reducer's worm set, or a gearmotor on the shaft).

use std::collections::BTreeMap;

use serde::Serialize;

use super::check::{CheckList, Location};
use super::hip_motor::{self, HipDemand};
use super::load_path::PhaseLoads;
use super::motor::{self, MotorDemand, MotorPoint};
use super::report::WormGearReport;
use super::worm::{check_worm, WormDemand};
use super::StrengthInput;
use crate::core::loads::{JointMoment, LoadHistory};

/// A peak value and where it occurs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Peak {
    /// The value (unit in the field name that holds it).
    pub value: f64,
    /// Where it occurs.
    pub location: Location,
}

/// The hip drive's load path over the cycle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HipDriveReport {
    /// True when only a peak hip moment was given and applied at every phase.
    pub envelope: bool,
    /// How the loads were applied, in words (printed with the report).
    pub load_basis: String,
    /// Largest |hip moment| of the load, in N*m.
    pub hip_moment_peak_n_m: f64,
    /// Largest |moment of the linkage's own inertia| at the hip, in N*m (added to the load at every
    /// phase).
    pub linkage_inertia_moment_peak_n_m: Peak,
    /// Largest |coupler force|, in N.
    pub coupler_force_peak_n: Peak,
    /// Largest |normal force| of the cam on the roller, in N.
    pub normal_force_peak_n: Peak,
    /// Largest |guide side force|, in N.
    pub side_force_peak_n: Peak,
    /// Largest |pressure angle|, in rad.
    pub pressure_angle_peak_rad: Peak,
    /// Largest |cam shaft torque|, in N*m.
    pub cam_torque_peak_n_m: Peak,
    /// Largest |cam power| (= |hip power|), in W.
    pub cam_power_peak_w: Peak,
    /// Motor demand through the hip reducer, if one is given.
    pub motor: Option<MotorDemand>,
    /// What the cam shaft asks of a gearmotor on it: peak and RMS torque, speed, powers (the shaft's:
    /// with the other cams' torque when cams share it).
    pub demand: HipDemand,
    /// The shaft's torque beside this cam's, when other cams share its shaft (left out of the JSON
    /// otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shared_shaft: Option<super::shared_shaft::SharedShaftReport>,
    /// The loads at every phase.
    pub phases: Vec<PhaseLoads>,
    /// The motor side at every phase (empty without a hip reducer).
    pub motor_phases: Vec<MotorPoint>,
}

pub(super) fn peak_by(phases: &[PhaseLoads], value: impl Fn(&PhaseLoads) -> f64) -> Peak {
    let best = phases
        .iter()
        .max_by(|a, b| value(a).abs().total_cmp(&value(b).abs()))
        .expect("at least two phases (validated)");
    Peak {
        value: value(best).abs(),
        location: Location::stride(best.stride_fraction, best.time_s),
    }
}

fn load_basis(loads: &LoadHistory) -> String {
    let joint = loads.source.joint().name();
    let how = match &loads.moment {
        JointMoment::Envelope { peak_n_m } => format!(
            "{joint} moment envelope: |M| = {peak_n_m} N*m applied at every phase (no {joint}-moment curve given); \
             forces, torques and powers are upper bounds, both groove flanks are checked at every phase"
        ),
        JointMoment::Curve { samples } => format!("{joint}-moment curve of {} samples, linear between samples", samples.len()),
    };
    format!("loads from {}; {how}", loads.source)
}

/// The hip drive's load path over the cycle and its checks (motor through the hip reducer, the reducer's
/// worm set, a gearmotor on the cam shaft), with the worm set's report when there is a hip reducer.
///
/// `phases` are this cam's loads, `shaft_phases` the shaft's (this cam's torque plus the other cams' on
/// it, `shared_shaft`): the drive behind the shaft reads the shaft's, and is checked only where the
/// input says this cam's checks include it.
pub fn check_hip_drive(
    input: &StrengthInput,
    phases: &[PhaseLoads],
    shaft_phases: &[PhaseLoads],
    weights: &[f64],
) -> (HipDriveReport, CheckList, BTreeMap<String, WormGearReport>) {
    let mut list = CheckList::default();
    let mut worm_gears = BTreeMap::new();
    let envelope = input.loads.moment.is_envelope();
    let basis = load_basis(&input.loads);
    let cam_torque = peak_by(phases, |p| p.cam_torque_n_m);
    let shaft_torque = peak_by(shaft_phases, |p| p.cam_torque_n_m);
    let mut motor_phases = Vec::new();
    let mut motor = None;
    let checks_drive = input.shared_shaft.checks_drive;
    match &input.hip_reducer {
        _ if !checks_drive => {}
        Some(worm) => {
            motor_phases = shaft_phases
                .iter()
                .map(|p| {
                    let power = if envelope { p.cam_power_w.abs() } else { p.cam_power_w };
                    motor::through_reducer(worm, power, p.cam_speed_rad_s)
                })
                .collect::<Vec<MotorPoint>>();
            let at = |k: usize| Location::stride(shaft_phases[k].stride_fraction, shaft_phases[k].time_s);
            let argmax = |f: &dyn Fn(&MotorPoint) -> f64| {
                (0..motor_phases.len()).max_by(|&a, &b| f(&motor_phases[a]).total_cmp(&f(&motor_phases[b]))).unwrap_or(0)
            };
            let kt = argmax(&|m| m.torque_n_m.abs());
            let ks = argmax(&|m| m.speed_rad_s);
            let kp = argmax(&|m| m.power_w);
            let rms = motor_phases.iter().zip(weights).map(|(m, w)| w * m.torque_n_m * m.torque_n_m).sum::<f64>().sqrt();
            let demand = MotorDemand {
                torque_peak_n_m: motor_phases[kt].torque_n_m.abs(),
                torque_peak_location: at(kt),
                torque_rms_n_m: Some(rms),
                speed_peak_rad_s: motor_phases[ks].speed_rad_s,
                speed_peak_location: at(ks),
                power_peak_w: motor_phases[kp].power_w,
                power_peak_location: at(kp),
                basis: basis.clone(),
            };
            match &input.hip_motor {
                Some(m) => list.append(motor::check_motor("hip", m, &demand)),
                None => list.skip("motor.hip", "no hip motor given: the demand at the worm is reported, not checked"),
            }
            let (report, checks) = check_worm(
                "hip",
                worm,
                &WormDemand {
                    holding_torque_n_m: shaft_torque.value,
                    holding_location: shaft_torque.location,
                    holding_basis: "peak cam shaft torque over the cycle".into(),
                    running_torque_n_m: shaft_torque.value,
                    worm_speed_peak_rad_s: demand.speed_peak_rad_s,
                    self_locking_required: false,
                    overload_safety_factor: 1.0,
                },
            );
            list.append(checks);
            worm_gears.insert("hip".to_string(), report);
            motor = Some(demand);
        }
        None if input.hip_gearmotor.is_some() => {}
        None if input.hip_motor.is_some() => list.skip(
            "motor.hip",
            "a hip motor behind a reducer is given but no hip reducer: motor torque and power not computed",
        ),
        None => list.skip(
            "motor.hip",
            "no hip motor given: motor torque and power not computed (the cam shaft torque and power are reported)",
        ),
    }
    let demand = hip_motor::hip_demand(shaft_phases, weights, &basis);
    if let (Some(g), true) = (&input.hip_gearmotor, checks_drive) {
        list.append(hip_motor::check_gearmotor(
            g,
            &demand,
            "named by the design",
        ));
    }
    let report = HipDriveReport {
        envelope,
        load_basis: basis,
        hip_moment_peak_n_m: input.loads.moment.peak_n_m(),
        linkage_inertia_moment_peak_n_m: peak_by(phases, |p| p.linkage_inertia_moment_n_m),
        coupler_force_peak_n: peak_by(phases, |p| p.coupler_force_n),
        normal_force_peak_n: peak_by(phases, |p| p.normal_force_n),
        side_force_peak_n: peak_by(phases, |p| p.side_force_n),
        pressure_angle_peak_rad: peak_by(phases, |p| p.pressure_angle_rad),
        cam_torque_peak_n_m: cam_torque,
        cam_power_peak_w: peak_by(phases, |p| p.cam_power_w),
        motor,
        demand,
        shared_shaft: super::shared_shaft::shared_shaft_report(
            phases,
            shaft_phases,
            &input.shared_shaft,
        ),
        phases: phases.to_vec(),
        motor_phases,
    };
    (report, list, worm_gears)
}
