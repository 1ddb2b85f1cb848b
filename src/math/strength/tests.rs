//! Whole-module tests: virtual work on independent mechanism states, the reference design's results,
//! the JSON contract and the strict exit code.
//!
//! The mechanism states are built here from the kinematics module's closed form (`SliderCrank::loop_jet`),
//! never from the force code under test.

use std::f64::consts::{PI, TAU};

use super::*;
use crate::core::loads::{
    parse_hip_moment_csv, JointMoment, LoadHistory, LoadSource, MomentSample,
};
use crate::core::tolerance;
use crate::io::catalog::rollers::FollowerCatalog;
use crate::math::kinematics::{Branch, SliderCrank};

const IN: f64 = crate::core::units::INCH_M;

/// A periodic hip-angle series theta4(t) = sum (a_k cos 2 pi k t + b_k sin 2 pi k t) + mean, t the stride
/// fraction, with its first three derivatives in t.
#[derive(Clone)]
pub(crate) struct Series {
    mean: f64,
    terms: Vec<(f64, f64, f64)>,
}

impl Series {
    fn jet(&self, t: f64) -> [f64; 4] {
        let mut j = [self.mean, 0.0, 0.0, 0.0];
        for &(k, a, b) in &self.terms {
            let w = TAU * k;
            let (s, c) = (w * t).sin_cos();
            j[0] += a * c + b * s;
            j[1] += w * (-a * s + b * c);
            j[2] += -w * w * (a * c + b * s);
            j[3] += w * w * w * (a * s - b * c);
        }
        j
    }
}

/// The study's hip series for the reference design (brief secs. 2, 3): Winter's 51 hip samples negated,
/// shifted by 25 samples (opposite leg), c_k = (2/N) DFT_k with N = 51, mean = Re(c_0)/2, a_k = Re(c_k),
/// b_k = -Im(c_k), harmonics {1, 2, 3, 5, 8, 10}; theta4 = -(series) in radians.
pub(crate) fn reference_theta4() -> Series {
    let text = include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/data/winter_natural_cadence_angles.csv"
    ));
    let hip: Vec<f64> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("cycle_percent"))
        .map(|l| l.split(',').nth(1).unwrap().trim().parse::<f64>().unwrap())
        .collect();
    assert_eq!(hip.len(), 51);
    let n = hip.len();
    let x: Vec<f64> = (0..n).map(|i| -hip[(i + 25) % n]).collect();
    let dft = |k: usize| -> (f64, f64) {
        let (mut re, mut im) = (0.0, 0.0);
        for (i, v) in x.iter().enumerate() {
            let ang = -TAU * (k * i) as f64 / n as f64;
            re += v * ang.cos();
            im += v * ang.sin();
        }
        (2.0 * re / n as f64, 2.0 * im / n as f64)
    };
    let deg = PI / 180.0;
    let mean = -dft(0).0 / 2.0 * deg;
    let terms = [1usize, 2, 3, 5, 8, 10]
        .iter()
        .map(|&k| {
            let (re, im) = dft(k);
            (k as f64, -re * deg, im * deg)
        })
        .collect();
    Series { mean, terms }
}

/// Mechanism states from the closed form: theta4(t), r2, theta3 and their t-derivatives from `loop_jet`,
/// time derivatives for the stride period, omega = -2 pi / T (the study's cam angle phi = theta2 + 2 pi t),
/// and the pitch curvature of the polar curve r(phi) with r' = r2_t / (2 pi), r'' = r2_tt / (2 pi)^2.
pub(crate) fn states_from_closed_form(
    sc: &SliderCrank,
    theta4: &Series,
    period_s: f64,
    samples: usize,
) -> Vec<DriveState> {
    (0..=samples)
        .map(|i| {
            let t = i as f64 / samples as f64;
            let th = theta4.jet(t);
            let jet = sc.loop_jet(th).expect("reference mechanism assembles");
            let r = jet.r2_m[0];
            let r1 = jet.r2_m[1] / TAU;
            let r2 = jet.r2_m[2] / (TAU * TAU);
            let kappa = (r * r + 2.0 * r1 * r1 - r * r2) / (r * r + r1 * r1).powf(1.5);
            DriveState {
                stride_fraction: t,
                time_s: t * period_s,
                r2_m: r,
                dr2_dt_m_s: jet.r2_m[1] / period_s,
                theta2_rad: sc.theta2_rad,
                theta3_rad: jet.theta3_rad[0],
                theta4_rad: th[0],
                dtheta4_dt_rad_s: th[1] / period_s,
                cam_speed_rad_s: -TAU / period_s,
                pitch_curvature_per_m: kappa,
                linkage_inertia_moment_n_m: 0.0,
            }
        })
        .collect()
}

pub(crate) fn reference_linkage() -> SliderCrank {
    SliderCrank {
        r1_m: 5.0 * IN,
        r3_m: 3.7 * IN,
        r4_m: 2.6 * IN,
        theta1_rad: -90f64.to_radians(),
        theta2_rad: -90f64.to_radians(),
        guide_offset_m: 0.0,
        branch: Branch::Outward,
    }
}

/// The reference design's strength input with the defaults proposed for the design file (docs/strength.md).
pub(crate) fn reference_input() -> StrengthInput {
    let catalog = FollowerCatalog::from_toml_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/designs/catalogs/rollers.toml"
    )))
    .unwrap();
    let worm = WormGeometry {
        designation: "stock worm set, ratio 20, 1.625 in centre distance".into(),
        wheel_teeth: 20,
        starts: 1,
        wheel_pitch_diameter_m: 2.0 * IN,
        worm_pitch_diameter_m: 1.25 * IN,
        normal_pressure_angle_rad: 14.5f64.to_radians(),
        friction_coefficient: 0.1,
        center_distance_m: Some(1.625 * IN),
        face_width_m: None,
        wheel_material: WheelMaterial::Bronze,
        bending_stress_factor_pa: None,
        catalog_output_torque_n_m: Some(470.0 * crate::core::units::N_M_PER_LBF_IN),
        catalog_speed_rad_s: Some(100.0 * TAU / 60.0),
    };
    StrengthInput {
        stride_period_s: 1.1,
        hip_linkage: HipLinkage {
            crank_length_m: 2.6 * IN,
            guide_offset_m: 0.0,
        },
        loads: LoadHistory {
            source: LoadSource::LoadCaseEnvelope,
            moment: JointMoment::Envelope { peak_n_m: 77.5 },
            follower_force_peak_n: Some(7245.0),
            power_peak_w: None,
            ground_force_peak_n: 1000.0,
        },
        cam_material: Material {
            name: "AISI 8620 carburised, case 58 HRC".into(),
            youngs_modulus_pa: 207e9,
            poisson: 0.292,
            hardness_hrc: Some(58.0),
            yield_strength_pa: None,
            ultimate_strength_pa: None,
            endurance_limit_pa: None,
            allowable_contact_stress_pa: None,
        },
        follower: FollowerSpec {
            designation: None,
            roller_diameter_m: 0.6 * IN,
            roller_width_m: None,
            roller_material: Material::bearing_steel(),
            safety_factor: 2.0,
            required_life_h: None,
        },
        catalog,
        shaft: ShaftSpec {
            material: Material {
                name: "AISI 1045 cold drawn".into(),
                youngs_modulus_pa: 207e9,
                poisson: 0.292,
                hardness_hrc: None,
                yield_strength_pa: Some(530e6),
                ultimate_strength_pa: Some(630e6),
                endurance_limit_pa: Some(230e6),
                allowable_contact_stress_pa: None,
            },
            supports: ShaftSupports::Between {
                span_m: 0.05,
                cam_position_m: 0.025,
            },
            safety_factor: 2.0,
            bending_stress_concentration: shaft::KEYSEAT_KF,
            torsion_stress_concentration: shaft::KEYSEAT_KFS,
            hub_wall_m: 0.003,
            clearance_m: 0.001,
            diameter_m: None,
        },
        hip_reducer: None,
        hip_motor: None,
        hip_gearmotor: None,
        shared_shaft: SharedShaft::default(),
        foot_release: Some(FootReleaseInput {
            geometry: FootReleaseGeometry::from_stroke(0.030, 0.100).unwrap(),
            test_ground_force_n: 2200.0,
            wheel_running_torque_peak_n_m: 10.5,
            release_fraction: 0.36,
            worm,
            motor: study_step_motor(),
            motor_safety_factor: 1.5,
            worm_overload_safety_factor: 2.0,
            positions: 121,
        }),
    }
}

/// The study's step motor from the built-in motor catalog (80 oz*in, a lower bound).
fn study_step_motor() -> crate::math::strength::StepMotor {
    crate::io::catalog::motors::MotorCatalog::from_toml_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/designs/catalogs/motors.toml"
    )))
    .unwrap()
    .step_motor("AM23-150-2")
    .map(crate::math::strength::StepMotor::from)
    .unwrap()
}

fn power_scale(states: &[DriveState], moment: &JointMoment) -> f64 {
    let w_max = states
        .iter()
        .map(|s| s.dtheta4_dt_rad_s.abs())
        .fold(0.0, f64::max);
    moment.peak_n_m() * w_max
}

/// Virtual work, T omega = M dtheta4/dt at every phase, to `tolerance::RELATIVE` of the cycle's power scale
/// |M|max |dtheta4/dt|max, on states from the closed form of an independent mechanism with a guide offset
/// and a signed hip-moment curve sampled at the same stride fractions.
#[test]
fn virtual_work_on_an_offset_mechanism_with_a_moment_curve() {
    let sc = SliderCrank {
        r1_m: 0.12,
        r3_m: 0.09,
        r4_m: 0.06,
        theta1_rad: -80f64.to_radians(),
        theta2_rad: -95f64.to_radians(),
        guide_offset_m: 0.006,
        branch: Branch::Outward,
    };
    let theta4 = Series {
        mean: 0.1,
        terms: vec![(1.0, 0.25, -0.2), (2.0, 0.04, 0.03), (3.0, -0.01, 0.015)],
    };
    let states = states_from_closed_form(&sc, &theta4, 1.3, 200);
    let samples: Vec<MomentSample> = states
        .iter()
        .map(|s| MomentSample {
            stride_fraction: s.stride_fraction,
            moment_n_m: 40.0 * (TAU * s.stride_fraction + 0.3).sin() + 12.0,
        })
        .collect();
    let load = JointMoment::Curve {
        samples: samples.clone(),
    };
    let link = HipLinkage {
        crank_length_m: sc.r4_m,
        guide_offset_m: sc.guide_offset_m,
    };
    let phases = load_path::hip_drive_loads(&states, &link, &load).unwrap();
    let scale = power_scale(&states, &load);
    let mut both_flanks = (false, false);
    for ((p, s), m) in phases.iter().zip(&states).zip(&samples) {
        // At a sample the interpolated moment is the sample's, to round-off.
        assert!((p.hip_moment_n_m - m.moment_n_m).abs() <= tolerance::RELATIVE * 52.0);
        let lhs = p.cam_torque_n_m * s.cam_speed_rad_s;
        let rhs = p.hip_moment_n_m * s.dtheta4_dt_rad_s;
        assert!(
            (lhs - rhs).abs() <= tolerance::RELATIVE * scale,
            "t = {}: {lhs} vs {rhs}",
            s.stride_fraction
        );
        // The offset follower's pressure angle, tan(alpha) = (dr2/dphi - e) / r2 (Norton, Design of
        // Machinery, ch. 8; as in `cam::geometry`).
        let dr2_dphi = s.dr2_dt_m_s / (-s.cam_speed_rad_s);
        let alpha = (dr2_dphi - sc.guide_offset_m).atan2(s.r2_m);
        assert!(
            (p.pressure_angle_rad - alpha).abs() < 1e-12,
            "t = {}",
            s.stride_fraction
        );
        if p.normal_force_n > 0.0 {
            both_flanks.0 = true;
        } else {
            both_flanks.1 = true;
        }
    }
    assert!(
        both_flanks.0 && both_flanks.1,
        "a signed moment curve loads both flanks"
    );
}

/// The same on the reference mechanism (101 samples, study conventions) under the 77.5 N*m envelope; and
/// the pressure angle from the force code matches tan(alpha) = (dr2/dphi) / r2 from the closed form.
#[test]
fn virtual_work_and_pressure_angle_on_the_reference_mechanism() {
    let sc = reference_linkage();
    let states = states_from_closed_form(&sc, &reference_theta4(), 1.1, 100);
    let load = JointMoment::Envelope { peak_n_m: 77.5 };
    let link = HipLinkage {
        crank_length_m: sc.r4_m,
        guide_offset_m: 0.0,
    };
    let phases = load_path::hip_drive_loads(&states, &link, &load).unwrap();
    let scale = power_scale(&states, &load);
    for (p, s) in phases.iter().zip(&states) {
        let rhs = 77.5 * s.dtheta4_dt_rad_s;
        assert!((p.cam_torque_n_m * s.cam_speed_rad_s - rhs).abs() <= tolerance::RELATIVE * scale);
        let dr2_dphi = s.dr2_dt_m_s / (-s.cam_speed_rad_s);
        assert!((p.pressure_angle_rad - (dr2_dphi / s.r2_m).atan()).abs() < 1e-12);
    }
}

/// The reference design end to end: every check of issue 5 is reported, with the numbers pinned from the
/// brief (worm set) and from the independent hand calculations in the part modules.
#[test]
fn reference_design_reports_every_check() {
    let input = reference_input();
    let states = states_from_closed_form(&reference_linkage(), &reference_theta4(), 1.1, 100);
    let report = check_strength(&input, &states).unwrap();
    let ids: Vec<&str> = report.checks.iter().map(|c| c.id.as_str()).collect();
    for id in [
        "follower.selection",
        "follower.diameter",
        "contact.inner_flank",
        "contact.outer_flank",
        "contact.simulated_force",
        "shaft.diameter",
        "shaft.r2_min",
        "worm.foot_release.self_locking",
        "worm.foot_release.momentary_overload",
        "worm.foot_release.catalog_rating",
        "motor.foot_release.starting_torque",
    ] {
        assert!(ids.contains(&id), "missing check {id}; have {ids:?}");
    }
    let skipped: Vec<&str> = report.not_evaluated.iter().map(|n| n.id.as_str()).collect();
    for id in [
        "worm.foot_release.agma_running",
        "motor.hip",
        "follower.capacity",
        "motor.foot_release.pull_out_torque",
        "motor.foot_release.step_rate",
    ] {
        assert!(
            skipped.contains(&id),
            "expected {id} not evaluated; have {skipped:?}"
        );
    }
    let agma = report
        .not_evaluated
        .iter()
        .find(|n| n.id == "worm.foot_release.agma_running")
        .unwrap();
    assert!(
        agma.reason.contains("outside this method's range"),
        "{}",
        agma.reason
    );

    // Worm gear, brief sec. 5.
    let w = &report.worm_gears["foot_release"];
    assert!((w.lead_angle_deg - 4.573_921_259_900_861).abs() < 1e-12);
    assert!(w.self_locking);
    assert!((w.momentary_overload_capacity_lbf_in.unwrap() - 923.442).abs() < 1e-3);
    assert!((w.momentary_overload_capacity_n_m.unwrap() - 104.335).abs() < 1e-3);
    // The demand from the default crank-slider, comparable to the study's 40.8 N*m (361 lbf*in).
    assert!(
        (w.demand_n_m / 40.8 - 1.0).abs() < 0.10,
        "demand {}",
        w.demand_n_m
    );
    assert!(
        (w.safety_factor.unwrap() - w.momentary_overload_capacity_n_m.unwrap() / w.demand_n_m)
            .abs()
            < 1e-12
    );

    // Regression pins of the reference load path (77.5 N*m envelope, study's hip series), recorded in
    // docs/strength.md; they move only if the mechanism states or the statics change.
    let h = &report.hip_drive;
    assert!(
        (h.coupler_force_peak_n.value - 2023.41).abs() < 0.01,
        "{:?}",
        h.coupler_force_peak_n
    );
    assert!(
        (h.normal_force_peak_n.value - 1464.64).abs() < 0.01,
        "{:?}",
        h.normal_force_peak_n
    );
    assert!(
        (h.cam_torque_peak_n_m.value - 36.362).abs() < 1e-3,
        "{:?}",
        h.cam_torque_peak_n_m
    );
    // The shaft is bent by the follower's design force, the load case's 7245 N (shaft_tests below).
    assert!(
        (report.shaft.least_diameter_m - 0.026_729).abs() < 1e-6,
        "{}",
        report.shaft.least_diameter_m
    );
    assert!((report.r2_lower_bound_m() - 0.025_620).abs() < 1e-9);
    // Envelope statement.
    assert!(report.hip_drive.envelope);
    assert!(report
        .hip_drive
        .load_basis
        .contains("applied at every phase"));
    // r2 lower bound is reported and positive.
    assert!(report.r2_lower_bound_m() > 0.5 * input.follower.roller_diameter_m);
    // The design's 0.6 in roller is smaller than the smallest catalog roller carrying 7245 N x 2.
    assert!(!report.check("follower.diameter").unwrap().pass);
    assert_eq!(report.strict_exit_code(), 1);
}

/// The JSON contract of issue 5, item 6.
#[test]
fn reference_json_fields() {
    let states = states_from_closed_form(&reference_linkage(), &reference_theta4(), 1.1, 100);
    let report = check_strength(&reference_input(), &states).unwrap();
    let json = serde_json::to_value(&report).unwrap();
    let w = &json["worm_gears"]["foot_release"];
    for key in [
        "lead_angle_deg",
        "self_locking",
        "momentary_overload_capacity_n_m",
        "demand_n_m",
        "safety_factor",
    ] {
        assert!(
            !w[key].is_null(),
            "worm_gears.foot_release.{key} missing: {w}"
        );
    }
    let c = &json["checks"][0];
    for key in [
        "id",
        "value",
        "limit",
        "unit",
        "margin",
        "safety_factor",
        "pass",
        "method",
        "location",
    ] {
        assert!(c.get(key).is_some(), "check field {key} missing: {c}");
    }
    // Every check is in the JSON (the report is an output: nothing reads it back).
    assert_eq!(
        json["checks"].as_array().unwrap().len(),
        report.checks.len()
    );
}

/// A design whose every check passes exits 0 under --strict; one failing check makes it 1.
#[test]
fn strict_exit_code_follows_the_checks() {
    let mut input = reference_input();
    input.foot_release = None;
    input.loads.follower_force_peak_n = None;
    input.loads.moment = JointMoment::Envelope { peak_n_m: 0.5 };
    input.follower.roller_diameter_m = 0.016;
    let states = states_from_closed_form(&reference_linkage(), &reference_theta4(), 1.1, 100);
    let report = check_strength(&input, &states).unwrap();
    let failing: Vec<&str> = report.failures().map(|c| c.id.as_str()).collect();
    assert!(failing.is_empty(), "{failing:?}");
    assert_eq!(report.strict_exit_code(), 0);
    input.shaft.diameter_m = Some(0.001);
    let report = check_strength(&input, &states).unwrap();
    assert!(!report.check("shaft.diameter").unwrap().pass);
    assert_eq!(report.strict_exit_code(), 1);
}

/// Bad input is an error naming the field; a bad state names its index.
#[test]
fn bad_input_is_an_error() {
    let states = states_from_closed_form(&reference_linkage(), &reference_theta4(), 1.1, 10);
    let mut input = reference_input();
    input.shaft.safety_factor = -1.0;
    let e = check_strength(&input, &states).unwrap_err();
    assert!(e.to_string().starts_with("shaft.safety_factor"), "{e}");
    let mut bad = states.clone();
    bad[3].r2_m = f64::NAN;
    let e = check_strength(&reference_input(), &bad).unwrap_err();
    assert!(matches!(e, StrengthError::State { index: 3, .. }), "{e}");
}

/// The foot-release demand: the peak of F |drho/dtheta| over the stroke, found on a dense grid here from
/// the crank-slider formula written out again (a = 20 sqrt 2 - 10 mm, b = 50 mm, F = 2200 N):
/// 42.868 N*m at 72 deg, 5 % above the study's 40.8 N*m for its own (unstated) geometry.
#[test]
fn reference_foot_release_demand() {
    let states = states_from_closed_form(&reference_linkage(), &reference_theta4(), 1.1, 20);
    let report = check_strength(&reference_input(), &states).unwrap();
    let f = report.foot_release.as_ref().unwrap();
    let (a, b) = (0.020 * 2f64.sqrt() - 0.010, 0.050);
    let lever = |t: f64| {
        a * t.sin() + a * a * t.sin() * t.cos() / (b * b - a * a * t.sin() * t.sin()).sqrt()
    };
    let dense = (0..=120_000)
        .map(|k| lever(DEFAULT_SWEEP * k as f64 / 120_000.0))
        .fold(0.0, f64::max)
        * 2200.0;
    let peak = f.wheel_torque_peak_n_m.unwrap().value;
    assert!((dense - 42.868).abs() < 1e-3, "{dense}");
    assert!(
        peak <= dense && dense - peak < 1e-3,
        "grid peak {peak} vs dense {dense}"
    );
    assert!((f.retracted_crank_angle_rad.unwrap() - DEFAULT_SWEEP).abs() < 1e-9);
    // Starting the running 10.5 N*m at the breakaway 0.1: 10.5 / (20 * 0.432860) = 1.21286 N*m, x SF 1.5
    // = 1.81929 N*m against the AM23-150-2's 80 oz*in (a lower bound).
    let cases = f.operating.as_ref().unwrap();
    assert!((cases.starting.worm_torque_n_m - 10.5 / (20.0 * 0.432_860_113_952_757)).abs() < 1e-9);
    let motor = report.check("motor.foot_release.starting_torque").unwrap();
    assert!(
        !motor.pass && (motor.safety_factor.unwrap() - 0.5649241 / (1.5 * 1.2128628)).abs() < 1e-6
    );
    // Running at the peak worm speed: below the starting torque (operating.rs has the hand calculation).
    assert!(f.worm_torque_running_n_m.unwrap() < 0.7 * cases.starting.worm_torque_n_m);
}

const DEFAULT_SWEEP: f64 = foot_release::DEFAULT_SWEEP_RAD;

/// A hip reducer and a DC motor: the motor phases follow P_motor = |P_cam| / eta_f under an envelope, the
/// JSON gets worm_gears.hip, and the motor checks appear.
#[test]
fn hip_reducer_and_motor_path() {
    let mut input = reference_input();
    input.hip_reducer = Some(WormGeometry {
        designation: "assumed hip set".into(),
        wheel_teeth: 40,
        starts: 2,
        wheel_pitch_diameter_m: 0.08,
        worm_pitch_diameter_m: 0.025,
        normal_pressure_angle_rad: 20f64.to_radians(),
        friction_coefficient: 0.05,
        center_distance_m: None,
        face_width_m: Some(0.015),
        wheel_material: WheelMaterial::CentrifugallyCastBronze,
        bending_stress_factor_pa: None,
        catalog_output_torque_n_m: None,
        catalog_speed_rad_s: None,
    });
    input.hip_motor = Some(Motor {
        model: "assumed DC motor".into(),
        kind: MotorKind::Dc,
        rated_torque_n_m: 0.5,
        peak_torque_n_m: Some(2.0),
        max_speed_rad_s: Some(400.0),
        rated_power_w: Some(300.0),
    });
    let states = states_from_closed_form(&reference_linkage(), &reference_theta4(), 1.1, 100);
    let report = check_strength(&input, &states).unwrap();
    let worm = input.hip_reducer.as_ref().unwrap();
    let eta = worm.forward_efficiency();
    for (m, p) in report
        .hip_drive
        .motor_phases
        .iter()
        .zip(&report.hip_drive.phases)
    {
        assert!((m.power_w - p.cam_power_w.abs() / eta).abs() < 1e-9);
        assert!((m.speed_rad_s - 20.0 * TAU / 1.1).abs() < 1e-9);
    }
    for id in [
        "motor.hip.rms_torque",
        "motor.hip.torque",
        "motor.hip.speed",
        "motor.hip.power",
        "worm.hip.momentary_overload",
    ] {
        assert!(report.check(id).is_some(), "missing {id}");
    }
    assert!(report.worm_gears.contains_key("hip"));
    // The hip set's AGMA proportions: C = 52.5 mm = 2.067 in, C^0.875 = 1.887: d must lie in 0.629 .. 1.179 in;
    // d = 0.984 in is inside, so the AGMA rating is evaluated.
    assert!(
        report.check("worm.hip.agma_running").is_some(),
        "{:?}",
        report.worm_gears["hip"].agma_outside_range
    );
}

/// A hip-moment curve read from CSV runs through the whole check and loads only the flank it pushes on.
#[test]
fn moment_curve_from_csv_through_the_whole_check() {
    let mut csv = String::from("stride_fraction,hip_moment_n_m\n");
    for i in 0..50 {
        let t = i as f64 / 50.0;
        csv.push_str(&format!("{t},{}\n", 77.5 * (TAU * t).sin()));
    }
    let mut input = reference_input();
    input.loads.moment = JointMoment::Curve {
        samples: parse_hip_moment_csv(&csv).unwrap(),
    };
    let states = states_from_closed_form(&reference_linkage(), &reference_theta4(), 1.1, 100);
    let report = check_strength(&input, &states).unwrap();
    assert!(!report.hip_drive.envelope);
    for c in &report.contact.phases {
        let p = report
            .hip_drive
            .phases
            .iter()
            .find(|p| p.stride_fraction == c.stride_fraction)
            .unwrap();
        assert_eq!(c.flank == Flank::Inner, p.normal_force_n > 0.0);
    }
}

/// Prints the reference results for docs/strength.md (`cargo test reference_summary -- --ignored --nocapture`).
#[test]
#[ignore]
fn reference_summary() {
    let states = states_from_closed_form(&reference_linkage(), &reference_theta4(), 1.1, 100);
    let report = check_strength(&reference_input(), &states).unwrap();
    let h = &report.hip_drive;
    println!("hip: coupler {:?}\nnormal {:?}\nside {:?}\nalpha {:?} ({:.2} deg)\ncam torque {:?}\ncam power {:?}",
        h.coupler_force_peak_n, h.normal_force_peak_n, h.side_force_peak_n, h.pressure_angle_peak_rad,
        h.pressure_angle_peak_rad.value.to_degrees(), h.cam_torque_peak_n_m, h.cam_power_peak_w);
    let r2: Vec<f64> = states.iter().map(|s| s.r2_m).collect();
    println!(
        "r2 min {:.5} max {:.5}",
        r2.iter().cloned().fold(f64::INFINITY, f64::min),
        r2.iter().cloned().fold(0.0, f64::max)
    );
    println!("shaft {:#?}", report.shaft);
    println!(
        "follower selected {:?}; in use {:?}; life {:?}",
        report.follower.selection.selected(),
        report.follower.in_use,
        report.follower.rating_life
    );
    println!(
        "contact width {} ({}), allowable {:?} ({})",
        report.contact.roller_width_m,
        report.contact.roller_width_source,
        report.contact.allowable_pa,
        report.contact.allowable_source
    );
    println!(
        "inner {:?}\nouter {:?}",
        report.contact.inner_flank, report.contact.outer_flank
    );
    let f = report.foot_release.as_ref().unwrap();
    println!("foot release geometry {:?}\ntheta_r {:?} deg {:?}\npeak {:?}\nrelease {:?}\nworm speed {:?} ({:?} rpm)\nworm torque running {}\npower env {:?}",
        f.geometry, f.retracted_crank_angle_rad, f.retracted_crank_angle_rad.map(f64::to_degrees), f.wheel_torque_peak_n_m, f.release,
        f.worm_speed_peak_rad_s, f.worm_speed_peak_rad_s.map(|w| w * 60.0 / TAU), f.worm_torque_running_n_m.unwrap_or(f64::NAN), f.worm_power_envelope_w);
    println!("worm {:#?}", report.worm_gears["foot_release"]);
    for c in &report.checks {
        println!("{}: {} [{}] {:?}", c.id, c.description, c.method, c.note);
        println!(
            "{:40} value {:>14.6e} limit {:>14.6e} {:5} margin {:>8.3?} sf {:?} pass {} at {:?}",
            c.id,
            c.value,
            c.limit,
            c.unit,
            c.margin,
            c.safety_factor.map(|s| (s * 1000.0).round() / 1000.0),
            c.pass,
            c.location
        );
    }
    for n in &report.not_evaluated {
        println!("NOT {:40} {}", n.id, n.reason);
    }
}

/// Issue 14, item 7: one load per part. The shaft is bent by the force the follower is selected for (the
/// load case's 7245 N, not the load path's 1465 N), and without a diameter in the design the smallest
/// preferred size that passes is selected.
mod shaft_tests {
    use super::*;
    use crate::math::strength::shaft::DiameterSource;

    /// Hand calculation (docs/strength.md, 4) of the reference shaft under the stated 7245 N: lever
    /// a (L - a) / L = 25 * 25 / 50 mm = 12.5 mm, M = 7245 * 0.0125 = 90.5625 N*m, T = 36.362 N*m (the
    /// envelope's peak cam torque: T_a = 36.362, T_m = 0). DE-Goodman, K_f 2.14, K_fs 3.0, S_e 230 MPa,
    /// n = 2: sqrt(4 (2.14 * 90.5625)^2 + 3 (3.0 * 36.362)^2) = sqrt(150239.6 + 35699.3) = 431.206;
    /// d^3 = 16 * 2 / pi * 431.206 / 230e6 = 1.90967e-5 m^3, d = 26.729 mm. Static (S_y 530 MPa):
    /// sqrt(4 * 90.5625^2 + 3 * 36.362^2) = 191.76, d^3 = 32 * 191.76 / (pi 530e6), d = 15.446 mm.
    /// Selected: 28 mm (the preferred sizes run 25, 28); r2_min = 14 + 3 + 7.62 + 1 = 25.62 mm.
    #[test]
    fn the_shaft_is_bent_by_the_stated_follower_force() {
        let input = reference_input();
        let states = states_from_closed_form(&reference_linkage(), &reference_theta4(), 1.1, 100);
        let report = check_strength(&input, &states).unwrap();
        let sh = &report.shaft;
        assert_eq!(sh.bending_force_peak_n, 7245.0);
        assert_eq!(
            sh.bending_force_peak_n,
            report.follower.selection.design_force_n
        );
        assert!(sh.bending_force_basis.contains("simulated 7245 N"));
        assert!((sh.bending_peak_n_m - 90.5625).abs() < 1e-9);
        assert!(
            (sh.static_diameter_m - 0.015_446).abs() < 1e-6,
            "{}",
            sh.static_diameter_m
        );
        assert!((sh.fatigue_diameter_m.unwrap() - 0.026_729).abs() < 1e-6);
        assert_eq!(sh.diameter_source, DiameterSource::Selected);
        assert_eq!(sh.diameter_used_m, 0.028);
        let c = report.check("shaft.diameter").unwrap();
        assert!(c.pass && c.value == 0.028 && c.limit == sh.least_diameter_m);
        assert!(
            c.description.starts_with("selected, not given"),
            "{}",
            c.description
        );
        assert!((sh.r2_lower_bound_m - (0.014 + 0.003 + 0.3 * IN + 0.001)).abs() < 1e-15);
    }

    /// The selected size is the smallest that passes: given as the design's diameter, the next smaller
    /// preferred size (25 mm) fails the same check and the selected one (28 mm) passes it.
    #[test]
    fn the_selected_size_is_the_smallest_that_passes() {
        let states = states_from_closed_form(&reference_linkage(), &reference_theta4(), 1.1, 100);
        let selected = check_strength(&reference_input(), &states).unwrap().shaft;
        let smaller =
            crate::math::strength::shaft_sizes::next_smaller_preferred_m(selected.diameter_used_m)
                .unwrap();
        assert_eq!(smaller, 0.025);
        for (d, passes) in [(smaller, false), (selected.diameter_used_m, true)] {
            let mut input = reference_input();
            input.shaft.diameter_m = Some(d);
            let r = check_strength(&input, &states).unwrap();
            assert_eq!(r.shaft.diameter_source, DiameterSource::Given);
            assert_eq!(r.check("shaft.diameter").unwrap().pass, passes, "{d}");
        }
    }

    /// Without a stated follower force every part reads the load path: the shaft's bending force is the
    /// follower's design force, the load path's peak normal force (1464.64 N).
    #[test]
    fn without_a_stated_force_the_shaft_reads_the_load_path() {
        let mut input = reference_input();
        input.loads.follower_force_peak_n = None;
        let states = states_from_closed_form(&reference_linkage(), &reference_theta4(), 1.1, 100);
        let r = check_strength(&input, &states).unwrap();
        assert!((r.shaft.bending_force_peak_n - 1464.64).abs() < 0.01);
        assert_eq!(
            r.shaft.bending_force_peak_n,
            r.follower.selection.design_force_n
        );
        assert_eq!(
            r.shaft.bending_force_peak_n,
            r.hip_drive.normal_force_peak_n.value
        );
    }

    /// A shaft no preferred size can carry: the largest size fails against the least, which the r2
    /// bound then uses.
    #[test]
    fn no_preferred_size_large_enough_fails() {
        let mut input = reference_input();
        input.loads.follower_force_peak_n = Some(5e6);
        let states = states_from_closed_form(&reference_linkage(), &reference_theta4(), 1.1, 100);
        let r = check_strength(&input, &states).unwrap();
        assert_eq!(r.shaft.diameter_source, DiameterSource::Least);
        assert_eq!(r.shaft.diameter_used_m, r.shaft.least_diameter_m);
        let c = r.check("shaft.diameter").unwrap();
        assert!(!c.pass && c.value == 0.095, "{c:?}");
    }
}
