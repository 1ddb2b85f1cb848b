//! `gaitcam study`: the forward solve of a given cam (round trips), the step-length study of brief
//! section 6 and the four-bar drive comparison.

use crate::common::*;
use gaitcam::core::legs::Leg;
use gaitcam::design::{load_design, Design, DesignSource};
use gaitcam::math::kinematics::{
    design_crank_branch, CamGuide, CamProfile, ForwardProblem, FourBar, FourBarBranch,
};
use gaitcam::stages::cam::{stride_fractions, synthesize_cam, CamSettings};
use gaitcam::stages::trajectory::hip_trajectories;
use gaitcam::study::{cam_leg_profile, fit_phase, CrankDirection, FourBarDrive, FourBarTarget};
use serde_json::Value;

/// The round trip synthesize -> forward solve must return theta4 to this, in radians (issue 3, item 3).
const ROUND_TRIP_RAD: f64 = 1e-9;

fn design(name: &str) -> Design {
    load_design(
        &DesignSource::from_path(&repo().join("designs").join(name)).unwrap(),
        &[],
    )
    .unwrap()
}

fn json(run: &Run) -> Value {
    serde_json::from_str(&run.stdout)
        .unwrap_or_else(|e| panic!("{e}: {}\n{}", run.stdout, run.stderr))
}

#[test]
fn synthesize_then_forward_solve_returns_theta4_at_the_samples() {
    let d = design("reference_exact.toml");
    let traj = hip_trajectories(&d).unwrap();
    let settings = CamSettings::from_design(&d);
    let link = settings.linkage;
    let ts = stride_fractions(&settings);
    for leg in Leg::BOTH {
        let cam = synthesize_cam(&settings, traj.leg(leg)).unwrap();
        // Export r2 through the profile's table and read it back, as a user would.
        let table = cam_leg_profile(&cam).unwrap().to_csv(link.theta2_rad);
        let profile = CamProfile::from_csv(&table, link.theta2_rad).unwrap();
        let branch =
            design_crank_branch(&link, settings.theta4_jet(traj.leg(leg), 0.0)[0]).unwrap();
        let problem =
            ForwardProblem::new(&profile, CamGuide::of(&link), link, branch, settings.newton)
                .unwrap();
        let curve = problem.solve(&ts).unwrap();
        assert_eq!(curve.samples.len(), ts.len());
        for (s, p) in curve.samples.iter().zip(&cam.points) {
            // The crank angle: hip flexion + crank offset.
            let want = settings.theta4_jet(traj.leg(leg), s.stride_fraction)[0];
            assert!(
                (s.theta4_rad - want).abs() < ROUND_TRIP_RAD,
                "{leg:?} t = {}: {} vs {want}",
                s.stride_fraction,
                s.theta4_rad
            );
            assert!((s.theta4_rad - p.theta4_rad).abs() < ROUND_TRIP_RAD);
            assert!(
                (s.r2_m - p.r2_m).abs() < 1e-15,
                "r2 at a sample is the sample"
            );
        }
    }
}

#[test]
fn cam_table_from_gaitcam_cam_round_trips_through_study_forward() {
    for (leg, design_file) in [
        ("right", "reference_exact.toml"),
        ("left", "reference_exact.toml"),
        ("right", "thesis_foot_release.toml"),
    ] {
        let path = format!("designs/{design_file}");
        let cam = gaitcam(&["cam", &path, "--leg", leg, "--format", "csv"]);
        assert!(cam.stdout.starts_with("stride_fraction,"), "{}", cam.stderr);
        let (_dir, csv) = temp_file("cam.csv", &cam.stdout);
        let run = gaitcam(&[
            "study",
            "forward",
            &path,
            "--cam",
            csv.to_str().unwrap(),
            "--leg",
            leg,
            "--format",
            "json",
        ]);
        assert_eq!(run.code, 0, "{}", run.stderr);
        let j = json(&run);
        let dev = j["report"]["max_deviation_from_design_rad"]
            .as_f64()
            .unwrap();
        assert!(
            dev < ROUND_TRIP_RAD,
            "{leg} leg of {design_file}: {dev} rad"
        );
        assert!(j["report"]["hip_range_deg"].as_f64().unwrap() > 30.0);
    }
}

#[test]
fn constructed_cam_table_in_millimetres_round_trips() {
    // A table written by hand: header with units, r2 in mm, the closing 360 deg row repeated.
    let d = design("reference_exact.toml");
    let traj = hip_trajectories(&d).unwrap();
    let settings = CamSettings::from_design(&d);
    let cam = synthesize_cam(&settings, &traj.given).unwrap();
    let mut text = String::from("# hand-made\ncam angle (deg), r2 (mm)\n");
    let rows: Vec<_> = cam.points.iter().chain(cam.points.first()).collect();
    for (i, p) in rows.iter().enumerate() {
        let phi = p.cam_angle_rad.to_degrees() + if i == cam.points.len() { 360.0 } else { 0.0 };
        text.push_str(&format!("{phi}, {}\n", 1e3 * p.r2_m));
    }
    let (_dir, csv) = temp_file("hand.csv", &text);
    let run = gaitcam(&[
        "study",
        "forward",
        "designs/reference_exact.toml",
        "--cam",
        csv.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(
        json(&run)["report"]["max_deviation_from_design_rad"]
            .as_f64()
            .unwrap()
            < ROUND_TRIP_RAD
    );
}

#[test]
fn step_length_study_of_r4_reproduces_the_design_and_the_study_findings() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("step.svg");
    let run = gaitcam(&[
        "study",
        "step-length",
        "designs/thesis_foot_release.toml",
        "--link",
        "r4",
        "--offsets=-5mm,-2mm,0mm,2mm,5mm",
        "--format",
        "json",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let plot = std::fs::read_to_string(&svg).unwrap();
    assert!(plot.starts_with("<svg"));
    // The zero offset is the design's own (dashed) curve: it was drawn twice, as "design" and "+0.0 mm".
    assert!(!plot.contains("+0.0 mm"), "the design's curve drawn twice");
    assert!(plot.contains("r4 +5.0 mm") && plot.contains("design"));
    let j = json(&run);
    let variants = j["variants"].as_array().unwrap();
    assert_eq!(variants.len(), 5);
    let design_step = j["design_step_length_m"].as_f64().unwrap();
    let f = |v: &Value, leg: usize, key: &str| {
        v["legs"][leg][key]
            .as_f64()
            .unwrap_or_else(|| panic!("{key}"))
    };
    let zero = &variants[2];
    assert_eq!(zero["offset_m"].as_f64(), Some(0.0));
    for leg in 0..2 {
        assert!(f(zero, leg, "max_deviation_from_design_rad") < ROUND_TRIP_RAD);
        let d = &j["design_legs"][leg];
        assert!(
            (f(zero, leg, "hip_at_heel_strike_deg")
                - d["hip_at_heel_strike_deg"].as_f64().unwrap())
            .abs()
                < 1e-7
        );
        assert!(
            (f(zero, leg, "hip_at_toe_off_deg") - d["hip_at_toe_off_deg"].as_f64().unwrap()).abs()
                < 1e-7
        );
    }
    for key in ["step_length_raw_m", "step_length_aligned_m"] {
        assert!(
            (zero[key].as_f64().unwrap() - design_step).abs() < 1e-9,
            "{key}"
        );
    }
    // Brief section 6: shortening r4 moves the raw curve down; aligned at the start it gives a larger
    // range and a longer step; lengthening the opposite. Checked as monotone over -5, -2, 0, +2, +5 mm.
    let mean_hip = |v: &Value| {
        let c = v["legs"][0]["curve"].as_array().unwrap();
        c.iter()
            .map(|p| p["hip_deg"].as_f64().unwrap())
            .sum::<f64>()
            / c.len() as f64
    };
    for w in variants.windows(2) {
        let (shorter, longer) = (&w[0], &w[1]);
        assert!(
            mean_hip(shorter) < mean_hip(longer),
            "raw curve moves down with a shorter r4"
        );
        assert!(f(shorter, 0, "hip_at_heel_strike_deg") < f(longer, 0, "hip_at_heel_strike_deg"));
        for leg in 0..2 {
            assert!(
                f(shorter, leg, "hip_range_deg") > f(longer, leg, "hip_range_deg"),
                "range grows with a shorter r4"
            );
        }
        let step = |v: &Value| v["step_length_aligned_m"].as_f64().unwrap();
        assert!(
            step(shorter) > step(longer),
            "aligned step grows with a shorter r4"
        );
        assert!(shorter["step_length_raw_m"].as_f64() > longer["step_length_raw_m"].as_f64());
    }
}

#[test]
fn crank_offset_is_taken_off_the_crank_angle() {
    // theta4 = hip + crank offset: the study reports hip angles, the same with or without an offset.
    let study = |set: &[&str]| {
        let mut args = vec!["study", "step-length", "--offsets=0mm", "--format", "json"];
        args.extend_from_slice(set);
        let run = gaitcam(&args);
        assert_eq!(run.code, 0, "{}", run.stderr);
        json(&run)
    };
    let plain = study(&[]);
    let offset = study(&["--set", "hip-cam.crank-offset=10 deg"]);
    let hs = |j: &Value| {
        j["variants"][0]["legs"][0]["hip_at_heel_strike_deg"]
            .as_f64()
            .unwrap()
    };
    assert!(
        (hs(&plain) - hs(&offset)).abs() < 1e-7,
        "{} vs {}",
        hs(&plain),
        hs(&offset)
    );
    assert!(
        offset["variants"][0]["legs"][0]["max_deviation_from_design_rad"]
            .as_f64()
            .unwrap()
            < ROUND_TRIP_RAD
    );
    let step = |j: &Value| j["variants"][0]["step_length_raw_m"].as_f64().unwrap();
    assert!((step(&plain) - step(&offset)).abs() < 1e-9);
}

#[test]
fn step_length_text_and_csv() {
    let run = gaitcam(&["study", "step-length", "--offsets=-2mm,2mm"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(
        run.stdout
            .contains("step-length study of thesis_foot_release: r4"),
        "{}",
        run.stdout
    );
    assert!(run.stdout.contains("-2.0 mm") && run.stdout.contains("+2.0 mm"));
    let csv = gaitcam(&[
        "study",
        "step-length",
        "--link",
        "hip-y",
        "--offsets=1mm",
        "--format",
        "csv",
    ]);
    assert_eq!(csv.code, 0, "{}", csv.stderr);
    assert!(csv.stdout.starts_with(
        "offset_m,value_m,leg,stride_fraction,hip_deg,hip_aligned_deg,hip_design_deg\n"
    ));
    // 101 closed samples per leg.
    assert_eq!(csv.stdout.lines().count(), 1 + 2 * 101);
}

#[test]
fn impossible_variant_exits_1_naming_no_assembly_and_the_stride_fraction() {
    let run = gaitcam(&[
        "study",
        "step-length",
        "designs/thesis_foot_release.toml",
        "--link",
        "r4",
        "--offsets=0mm,100mm",
    ]);
    assert_eq!(run.code, 1, "{}\n{}", run.stdout, run.stderr);
    assert!(
        run.stderr
            .contains("r4 +100.0 mm: left leg: no assembly at stride fraction 0.2500"),
        "{}",
        run.stderr
    );
    assert!(
        run.stderr
            .contains("right leg: no assembly at stride fraction 0.0000"),
        "{}",
        run.stderr
    );
    let j = json(&gaitcam(&[
        "study",
        "step-length",
        "--offsets=100mm",
        "--format",
        "json",
    ]));
    let v = &j["variants"][0];
    assert_eq!(v["solved"], Value::Bool(false));
    assert!(
        v["failures"][0]["diagnostic"]["failure"]["condition"]["no-assembly"]["dyad-too-close"]
            .is_object(),
        "{v}"
    );
    assert_eq!(v["step_length_raw_m"], Value::Null);
}

#[test]
fn newton_failure_exits_1_with_the_reason() {
    let cam = gaitcam(&[
        "cam",
        "designs/reference_exact.toml",
        "--leg",
        "right",
        "--format",
        "csv",
    ]);
    let (_dir, csv) = temp_file("cam.csv", &cam.stdout);
    let run = gaitcam(&[
        "study",
        "forward",
        "designs/reference_exact.toml",
        "--cam",
        csv.to_str().unwrap(),
        "--set",
        "solver.max-iterations=1",
    ]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    assert!(
        run.stderr
            .contains("Newton failed at stride fraction 0.0028"),
        "{}",
        run.stderr
    );
    assert!(run.stderr.contains("no convergence"), "{}", run.stderr);
}

#[test]
fn bad_input_exits_2() {
    for args in [
        vec!["study", "step-length", "--offsets=5"],
        vec!["study", "step-length", "--offsets=5 N"],
        vec!["study", "step-length", "--link", "r2"],
        vec!["study", "step-length", "--toe-off", "1.5"],
        vec!["study", "step-length", "--offsets=-200mm"],
        vec!["study", "forward", "--cam", "no/such/file.csv"],
        vec![
            "study", "four-bar", "--a1", "100mm", "--a2", "25mm", "--a3", "90mm", "--a4", "-60mm",
        ],
        vec![
            "study", "four-bar", "--a1", "100", "--a2", "25mm", "--a3", "90mm", "--a4", "60mm",
        ],
    ] {
        let run = gaitcam(&args);
        assert_eq!(run.code, 2, "{args:?}: {}", run.stderr);
        assert!(run.stderr.contains("error"), "{args:?}");
    }
    let (_dir, csv) = temp_file("bad.csv", "cam_angle_deg,r2_m\n0,0.05\n10,0.05\n30,0.05\n");
    let run = gaitcam(&["study", "forward", "--cam", csv.to_str().unwrap()]);
    assert_eq!(run.code, 2);
    assert!(
        run.stderr.contains("not on the uniform grid"),
        "{}",
        run.stderr
    );
}

/// A crank-rocker hip drive: 100, 25, 90, 60 mm (Grashof, crank shortest).
fn crank_rocker(phase: f64, offset: f64) -> FourBarDrive {
    FourBarDrive {
        four_bar: FourBar {
            a1_m: 0.100,
            a2_m: 0.025,
            a3_m: 0.090,
            a4_m: 0.060,
            branch: FourBarBranch::Open,
        },
        crank_phase_rad: phase,
        crank_direction: CrankDirection::Ccw,
        rocker_offset_rad: offset,
        negate_rocker: false,
    }
}

#[test]
fn four_bar_drive_against_its_own_rocker_curve_has_zero_error() {
    let d = design("reference_exact.toml");
    let ts = stride_fractions(&CamSettings::from_design(&d));
    let drive = crank_rocker(-2.2, 1.95);
    let hip: Vec<f64> = ts.iter().map(|&t| drive.pose(t).unwrap().1).collect();
    let target = FourBarTarget::new(ts, hip).unwrap();
    let c = drive.compare(&target).unwrap();
    assert!(
        c.rms_error_deg < 1e-12 && c.max_abs_error_deg < 1e-12,
        "{c:?}"
    );
    let fitted = fit_phase(&crank_rocker(0.0, 0.0), &target).unwrap();
    assert!(
        (fitted.crank_phase_rad + 2.2).abs() < 1e-6
            && (fitted.rocker_offset_rad - 1.95).abs() < 1e-6,
        "{fitted:?}"
    );
}

#[test]
fn four_bar_command_compares_with_the_design_and_fits_the_phase() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("fb.svg");
    let args = [
        "study",
        "four-bar",
        "designs/reference_exact.toml",
        "--a1",
        "100mm",
        "--a2",
        "25mm",
        "--a3",
        "90mm",
        "--a4",
        "60mm",
    ];
    let plain = json(&gaitcam(&[&args[..], &["--format", "json"]].concat()));
    let fitted_run = gaitcam(
        &[
            &args[..],
            &[
                "--fit-phase",
                "--format",
                "json",
                "--plot",
                svg.to_str().unwrap(),
            ],
        ]
        .concat(),
    );
    assert_eq!(fitted_run.code, 0, "{}", fitted_run.stderr);
    let fitted = json(&fitted_run);
    assert!(svg.exists());
    let c = &fitted["comparison"];
    assert_eq!(c["grashof"], "crank-rocker");
    assert_eq!(c["samples"].as_array().unwrap().len(), 360);
    let rms = |j: &Value| j["comparison"]["rms_error_deg"].as_f64().unwrap();
    assert!(
        rms(&fitted) < rms(&plain),
        "the fit improves on phase 0, offset 0"
    );
    assert!(
        c["mean_error_deg"].as_f64().unwrap().abs() < 1e-9,
        "least-squares offset: no bias"
    );
    // A linkage whose input cannot turn a full revolution: exit 1 with the reason and where.
    let run = gaitcam(&[
        "study", "four-bar", "--a1", "100mm", "--a2", "80mm", "--a3", "60mm", "--a4", "70mm",
    ]);
    assert_eq!(run.code, 1);
    assert!(
        run.stderr.contains("triple-rocker")
            && run.stderr.contains("no assembly at stride fraction"),
        "{}",
        run.stderr
    );
}
