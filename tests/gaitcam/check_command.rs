//! `gaitcam check`: the strength report's contract and --strict.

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
        r.code, 0,
        "without --strict a failing check still exits 0: {}",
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
fn strict_exits_1_when_a_check_fails() {
    let r = gaitcam(&["check", "designs/thesis_foot_release.toml", "--strict"]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(
        r.stdout.contains("motor.foot_release.starting_torque") && r.stdout.contains("FAIL"),
        "{}",
        r.stdout
    );
}
