//! `gaitcam check`: the strength report's contract, exit 1 on any failed check, and --strict.

use crate::common::*;

#[test]
fn json_has_the_worm_gear_contract() {
    let r = gaitcam(&[
        "check",
        "designs/thesis_foot_release.toml",
        "--format",
        "json",
    ]);
    assert_eq!(
        r.code, 1,
        "a failing check exits 1, as in cam and optimize: {}",
        r.stderr
    );
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    let w = &v["worm_gears"]["foot_release"];
    for k in [
        "lead_angle_deg",
        "self_locking",
        "momentary_overload_capacity_n_m",
        "demand_n_m",
        "safety_factor",
    ] {
        assert!(w.get(k).is_some(), "worm_gears.foot_release.{k} missing");
    }
    // Brief section 5: lead angle atan((pi * 2 in / 20) / (pi * 1.25 in)) = atan(0.08) = 4.574 deg.
    assert!((w["lead_angle_deg"].as_f64().unwrap() - 0.08f64.atan().to_degrees()).abs() < 1e-9);
    assert_eq!(w["self_locking"], true);
    // Stokes (1992): T = 4 S_bw l_r D_f m cos(lambda) = 4 x 10000 x 0.3686 p x 2 x (p / pi) x cos(lambda)
    // lbf*in with p = pi/10 in: 923.5 lbf*in = 104.33 N*m.
    let p = std::f64::consts::PI / 10.0;
    let t_lbf_in =
        4.0 * 10000.0 * 0.3686 * p * 2.0 * (p / std::f64::consts::PI) * 0.08f64.atan().cos();
    let cap = w["momentary_overload_capacity_n_m"].as_f64().unwrap();
    assert!(
        (cap - t_lbf_in * 4.4482216152605 * 0.0254).abs() < 1e-6,
        "{cap} vs {t_lbf_in} lbf*in"
    );
    for leg in ["left", "right"] {
        let checks = v["legs"][leg]["checks"].as_array().unwrap();
        assert!(checks.len() >= 8);
        for c in checks {
            for k in [
                "id", "value", "limit", "unit", "margin", "pass", "method", "location",
            ] {
                assert!(c.get(k).is_some(), "{leg}: check missing {k}: {c}");
            }
        }
    }
}

#[test]
fn a_failed_check_exits_1_with_or_without_strict() {
    for strict in [&[][..], &["--strict"][..]] {
        let mut args = vec!["check", "designs/thesis_foot_release.toml"];
        args.extend_from_slice(strict);
        let r = gaitcam(&args);
        assert_eq!(r.code, 1, "{strict:?}: {}", r.stderr);
        assert!(
            r.stdout.contains("motor.foot_release.starting_torque") && r.stdout.contains("FAIL"),
            "{}",
            r.stdout
        );
    }
}

/// The exit-code rule of the checking commands, side by side on one design whose checks fail.
#[test]
fn cam_check_and_export_follow_one_exit_code_rule() {
    let design = "designs/thesis_foot_release.toml";
    assert_eq!(gaitcam(&["cam", design, "--quiet"]).code, 1);
    assert_eq!(gaitcam(&["check", design, "--quiet"]).code, 1);
    // A roller so large that the inner flank has a cusp: export cannot draw it (exit 1, not 2).
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("drawings");
    let r = gaitcam(&[
        "export",
        design,
        "--quiet",
        "--out",
        out.to_str().unwrap(),
        "--set",
        "hip-cam.roller-diameter=2 in",
    ]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(
        r.stderr.contains("drawings NOT MADE") && r.stderr.contains("undercut"),
        "{}",
        r.stderr
    );
    assert!(files_in(&out).is_empty());
}

/// Regression (issue 14): with a worm that does not self-lock (`friction-coefficient = 0.024`), the torque
/// to hold the 2200 N test load is its own check with its own text, and the running and starting torques
/// stay what they are: less friction never shows more driving torque. Hand figures: holding
/// 42.87 x eta_b 0.688764 / 20 = 1.4764 N*m; starting 10.5 / (20 x 0.761920) = 0.68905 N*m; running at the
/// sliding speed's friction 0.0235, 0.6856 N*m (src/math/strength/operating.rs).
#[test]
fn holding_torque_is_not_reported_as_running_torque() {
    let run = |f: &str| {
        let r = gaitcam(&[
            "check",
            "designs/thesis_foot_release.toml",
            "--set",
            &format!("foot-release.worm.friction-coefficient={f}"),
            "--format",
            "json",
        ]);
        // The reference design's checks fail (its step motor, roller, ...): check exits 1 and still reports.
        assert_eq!(r.code, 1, "{}", r.stderr);
        serde_json::from_str::<serde_json::Value>(&r.stdout).unwrap()
    };
    let low = run("0.024");
    let right = &low["legs"]["right"];
    let check = |v: &serde_json::Value, id: &str| {
        v["checks"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["id"] == id)
            .cloned()
    };
    let hold = check(right, "motor.foot_release.holding_torque").expect("holding check");
    assert!(hold["description"].as_str().unwrap().starts_with("holding"));
    assert!(
        (hold["value"].as_f64().unwrap() - 1.5 * 1.4764).abs() < 1e-3,
        "{hold}"
    );
    let start = check(right, "motor.foot_release.starting_torque").unwrap();
    assert!(
        (start["value"].as_f64().unwrap() - 1.5 * 0.68905).abs() < 1e-4,
        "{start}"
    );
    let f = &right["foot_release"];
    assert!((f["worm_torque_running_n_m"].as_f64().unwrap() - 0.6856).abs() < 1e-3);
    assert!((f["holding_worm_torque_n_m"].as_f64().unwrap() - 1.4764).abs() < 1e-3);
    // The design's friction (0.1, self-locking): no holding check, and more starting torque.
    let high = run("0.1");
    assert!(check(&high["legs"]["right"], "motor.foot_release.holding_torque").is_none());
    let start_high = check(&high["legs"]["right"], "motor.foot_release.starting_torque").unwrap();
    assert!(start_high["value"].as_f64().unwrap() > start["value"].as_f64().unwrap());
}

/// `gaitcam check` names the smallest adequate catalog part for each failed drive check, and a catalog
/// gearmotor where the design names no hip motor (its checks replace "not evaluated"). The simulated
/// loads of the foot-release PGO (cam torque 143 N*m) need the 400 W gearmotor; the study's 77.5 N*m
/// envelope (36 N*m) the 200 W one.
#[test]
fn check_names_catalog_parts() {
    let stated = gaitcam(&[
        "check",
        "designs/thesis_foot_release.toml",
        "--set",
        "load-case.use=override",
    ]);
    assert!(
        stated.stdout.contains("hip-motor: smallest adequate catalog part: brushless 200 W + planetary 50:1 (representative)"),
        "{}",
        stated.stdout
    );
    let r = gaitcam(&["check", "designs/thesis_foot_release.toml"]);
    assert_eq!(r.code, 1, "the reference design fails checks: {}", r.stderr);
    assert!(
        r.stdout.contains("hip-motor: smallest adequate catalog part: brushless 400 W + planetary 50:1 (representative)")
            && r.stdout.contains("assumed: every figure"),
        "{}",
        r.stdout
    );
    assert!(r
        .stdout
        .contains("foot-release-motor: no catalog part is adequate"));
    assert!(r.stdout.contains("motor.hip.rms_torque"));
    assert!(!r.stdout.contains("not evaluated: motor.hip"));
    // A motor the catalog does not have is an error naming the field and the catalog's models.
    let bad = gaitcam(&[
        "check",
        "designs/thesis_foot_release.toml",
        "--set",
        "foot-release.motor=\"AM99\"",
    ]);
    assert_eq!(bad.code, 2);
    assert!(
        bad.stderr.contains("foot-release.motor") && bad.stderr.contains("AM23-150-2"),
        "{}",
        bad.stderr
    );
}
