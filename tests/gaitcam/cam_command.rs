//! `gaitcam cam`: formats, plots, and infeasible designs.

use crate::common::*;

#[test]
fn json_has_the_contract_fields_for_both_legs() {
    let r = gaitcam(&[
        "cam",
        "designs/thesis_foot_release.toml",
        "--format",
        "json",
    ]);
    assert_eq!(r.code, 1, "the study's cam fails two checks: {}", r.stderr);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    let legs = v["legs"].as_array().unwrap();
    assert_eq!(legs.len(), 2);
    for l in legs {
        for k in [
            "r2_min_m",
            "r2_max_m",
            "cam_outer_radius_m",
            "pressure_angle_max_deg",
            "pitch_radius_of_curvature_min_m",
            "transmission_angle_min_deg",
            "transmission_angle_max_deg",
            "newton_iterations_max",
            "checks",
            "points",
        ] {
            assert!(l.get(k).is_some(), "missing {k}");
        }
        let p = &l["points"][0];
        for k in [
            "stride_fraction",
            "cam_angle_deg",
            "r2_m",
            "theta3_deg",
            "theta4_deg",
            "pressure_angle_deg",
            "radius_of_curvature_m",
        ] {
            assert!(p.get(k).is_some(), "points[0] missing {k}");
        }
        assert_eq!(l["points"].as_array().unwrap().len(), 101);
        assert!(l["checks"]
            .as_array()
            .unwrap()
            .iter()
            .all(|c| c.get("pass").is_some() && c.get("margin").is_some()));
    }
}

#[test]
fn one_leg_csv_and_plots() {
    let dir = tempfile::tempdir().unwrap();
    let r = gaitcam(&[
        "cam",
        "designs/reference_exact.toml",
        "--leg",
        "left",
        "--samples",
        "90",
        "--format",
        "csv",
        "--plot",
        dir.path().to_str().unwrap(),
    ]);
    assert!(r.code <= 1, "{}", r.stderr);
    let lines: Vec<&str> = r.stdout.lines().collect();
    assert!(lines[0].starts_with("stride_fraction,time_s,cam_angle_deg,r2_m"));
    assert_eq!(lines.len(), 91);
    for f in [
        "cam_profile_left.svg",
        "cam_r2_left.svg",
        "cam_pressure_angle_left.svg",
        "cam_svaj_left.svg",
        "cam_transmission_angle_left.svg",
    ] {
        let text = std::fs::read_to_string(dir.path().join(f)).unwrap();
        assert!(text.starts_with("<svg"), "{f}");
    }
}

#[test]
fn impossible_geometry_exits_1_with_the_reason() {
    let r = gaitcam(&[
        "cam",
        "designs/thesis_foot_release.toml",
        "--set",
        "hip-cam.r3=1 in",
    ]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(
        r.stderr.contains("infeasible design")
            && r.stderr.contains("no assembly")
            && r.stderr.contains("r3 is 39.5 mm short"),
        "{}",
        r.stderr
    );
}

#[test]
fn newton_failure_exits_1_with_the_reason() {
    let r = gaitcam(&[
        "cam",
        "designs/thesis_foot_release.toml",
        "--set",
        "solver.max-iterations=1",
        "--format",
        "json",
    ]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(v["feasible"], false);
    assert!(
        v["reason"]
            .as_str()
            .unwrap()
            .contains("stride fraction 0.0000"),
        "{}",
        v["reason"]
    );
    assert!(r.stderr.to_lowercase().contains("converge"), "{}", r.stderr);
}

/// Issue 11 item 12: the built-in (study's) design's data are its left hip; the right leg's heel strike
/// is 26/51 of a stride later, and each leg's report says where its own heel strike is.
#[test]
fn each_leg_reports_its_own_heel_strike_the_data_leg_left() {
    let r = gaitcam(&["cam"]);
    // The study's design fails a check (exit 1); the report is printed all the same.
    assert_eq!(r.code, 1, "{}", r.stderr);
    let line = |leg: &str| {
        r.stdout
            .lines()
            .find(|l| l.starts_with(&format!("{leg} leg hip cam")))
            .unwrap_or_else(|| panic!("no {leg} leg in\n{}", r.stdout))
            .to_string()
    };
    assert!(
        line("left").contains("heel strike at t = 0.000"),
        "{}",
        line("left")
    );
    assert!(
        line("right").contains("heel strike at t = 0.510"),
        "{}",
        line("right")
    );
    assert!(
        r.stdout.contains("right cam vs left cam turned"),
        "{}",
        r.stdout
    );
}

/// Issue 11 item 13: text tables in one display unit per quantity kind, CSV with a fixed precision.
#[test]
fn tables_show_people_units_and_csv_a_fixed_precision() {
    let text = gaitcam(&["cam", "--leg", "left"]).stdout;
    assert!(text.contains("pitch_curvature.convex"), "{text}");
    for bad in ["0.000000", "e8", "e9", " Pa ", " rad "] {
        assert!(!text.contains(bad), "{bad:?} in\n{text}");
    }
    let row = |id: &str| {
        text.lines()
            .find(|l| l.trim_start().starts_with(id))
            .unwrap()
            .to_string()
    };
    assert!(
        row("undercut.inner").contains(" 0  count"),
        "{}",
        row("undercut.inner")
    );
    assert!(
        row("pitch_curvature.convex").contains(" mm "),
        "{}",
        row("pitch_curvature.convex")
    );
    // The study's load case on a massless linkage: the figures of docs/strength.md, section 8.
    let check = gaitcam(&[
        "check",
        "--set",
        "load-case.use=override",
        "--set",
        "hip-cam.links.density=0 kg/m^3",
        "--set",
        "hip-cam.links.follower-mass=0 kg",
    ])
    .stdout;
    assert!(
        check.contains("874.5") && check.contains(" MPa "),
        "{check}"
    );
    assert!(
        check.contains("14.490") && check.contains(" kN "),
        "{check}"
    );
    let csv = gaitcam(&["cam", "--leg", "left", "--format", "csv"]).stdout;
    for line in csv.lines().skip(1) {
        for cell in line.split(',') {
            assert_eq!(
                cell.split_once('.').map_or(0, |(_, d)| d.len()),
                12,
                "{cell}"
            );
        }
    }
    assert!(csv.contains(",-86.400000000000,"), "the second cam angle");
}
