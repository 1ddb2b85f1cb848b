//! Golden output: the reference designs' cam figures, strength checks and optimum, pinned. Refresh after
//! an intended change with
//! `GAITCAM_BLESS=1 cargo test golden`, then review the diff of `tests/golden/` like code.

use crate::common::*;
use serde_json::{json, Value};

fn figures(design: &str) -> Value {
    let r = gaitcam(&["cam", design, "--format", "json"]);
    assert!(r.code <= 1, "{}", r.stderr);
    let v: Value = serde_json::from_str(&r.stdout).unwrap();
    let keys = [
        "r2_min_m",
        "r2_max_m",
        "base_circle_radius_m",
        "groove_outer_radius_m",
        "cam_outer_radius_m",
        "pressure_angle_max_deg",
        "pitch_radius_of_curvature_min_m",
        "transmission_angle_min_deg",
        "transmission_angle_max_deg",
        "newton_iterations_max",
        "follower_velocity_max_m_s",
        "follower_acceleration_max_m_s2",
    ];
    let legs: Vec<Value> = v["legs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| {
            let mut m = serde_json::Map::new();
            m.insert("leg".into(), l["leg"].clone());
            for k in keys {
                m.insert(k.into(), l[k].clone());
            }
            let checks: Vec<Value> = l["checks"]
                .as_array()
                .unwrap()
                .iter()
                .map(|c| json!({"id": c["id"], "value": c["value"], "pass": c["pass"]}))
                .collect();
            m.insert("checks".into(), Value::Array(checks));
            Value::Object(m)
        })
        .collect();
    json!({"legs": legs, "leg_comparison": v["leg_comparison"]})
}

/// Numbers agree to 1e-9 relative (1e-15 absolute for values near zero); everything else exactly.
fn same(a: &Value, b: &Value, path: &str) {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!(
                (x - y).abs() <= 1e-9 * x.abs().max(y.abs()) + 1e-15,
                "{path}: {x} vs golden {y}"
            );
        }
        (Value::Object(x), Value::Object(y)) => {
            assert_eq!(x.len(), y.len(), "{path}: fields differ");
            for (k, xv) in x {
                same(xv, &y[k], &format!("{path}.{k}"));
            }
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{path}: lengths differ");
            for (i, (xv, yv)) in x.iter().zip(y).enumerate() {
                same(xv, yv, &format!("{path}[{i}]"));
            }
        }
        _ => assert_eq!(a, b, "{path}"),
    }
}

/// The strength and drive checks of `gaitcam check --format json`: every check's id, value, limit and
/// verdict, what could not be evaluated, the hip drive's peaks and the shaft's sizes, per leg.
fn strength_figures(design: &str) -> Value {
    let r = gaitcam(&["check", design, "--format", "json"]);
    assert!(r.code <= 1, "{}", r.stderr);
    let v: Value = serde_json::from_str(&r.stdout).unwrap();
    let mut legs = serde_json::Map::new();
    for (leg, l) in v["legs"].as_object().unwrap() {
        let checks: Vec<Value> = l["checks"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| json!({"id": c["id"], "value": c["value"], "limit": c["limit"], "unit": c["unit"], "pass": c["pass"]}))
            .collect();
        let skipped: Vec<Value> = l["not_evaluated"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["id"].clone())
            .collect();
        let h = &l["hip_drive"];
        let peak = |k: &str| h[k]["value"].clone();
        legs.insert(
            leg.clone(),
            json!({
                "all_pass": l["all_pass"],
                "checks": checks,
                "not_evaluated": skipped,
                "hip_drive": {
                    "load_basis": h["load_basis"],
                    "hip_moment_peak_n_m": h["hip_moment_peak_n_m"],
                    "coupler_force_peak_n": peak("coupler_force_peak_n"),
                    "normal_force_peak_n": peak("normal_force_peak_n"),
                    "side_force_peak_n": peak("side_force_peak_n"),
                    "cam_torque_peak_n_m": peak("cam_torque_peak_n_m"),
                    "cam_power_peak_w": peak("cam_power_peak_w"),
                },
                "shaft": {
                    "least_diameter_m": l["shaft"]["least_diameter_m"],
                    "static_diameter_m": l["shaft"]["static_diameter_m"],
                    "r2_lower_bound_m": l["shaft"]["r2_lower_bound_m"],
                },
            }),
        );
    }
    json!({"all_pass": v["all_pass"], "legs": legs})
}

/// The optimum of `gaitcam optimize --format json`: the result, the variables, objective terms and
/// constraints at the start and at the optimum, the evaluation counts, the chosen roller and the re-check.
fn optimum_figures(design: &str) -> Value {
    optimum_figures_of(&["optimize", design, "--format", "json", "--quiet"])
}

/// [`optimum_figures`] of the command `args` (e.g. with `--joint knee`).
fn optimum_figures_of(args: &[&str]) -> Value {
    let r = gaitcam(args);
    assert!(r.code <= 1, "{}", r.stderr);
    let v: Value = serde_json::from_str(&r.stdout).unwrap();
    let o = &v["outcome"];
    let candidate = |c: &Value| {
        json!({
            "variables": c["variables"],
            "objective_terms": c["objective_terms"],
            "objective_scaled": c["objective_scaled"],
            "constraints": c["constraints"],
            "feasible": c["feasible"],
        })
    };
    let chosen: Vec<Value> = v["rollers"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["chosen"] == true)
        .map(|r| r["designation"].clone())
        .collect();
    let failures: Vec<Value> = v["recheck"]["failures"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| json!({"leg": f["leg"], "id": f["check"]["id"], "unchanged_from_start": f["unchanged_from_start"]}))
        .collect();
    json!({
        "result": o["result"],
        "seed": o["seed"],
        "evaluations": o["evaluations"],
        "global_evaluations": o["global_evaluations"],
        "evaluations_all_rollers": v["evaluations_all_rollers"],
        "local_iterations": o["local_iterations"],
        "start": candidate(&o["start"]),
        "optimum": candidate(&o["optimum"]),
        "chosen_roller": chosen,
        "recheck": {"passes": v["recheck"]["passes"], "failures": failures},
    })
}

fn check_golden(design: &str, golden: &str) {
    compare_golden(figures(design), golden);
}

fn compare_golden(got: Value, golden: &str) {
    let path = repo().join("tests/golden").join(golden);
    if std::env::var_os("GAITCAM_BLESS").is_some() {
        std::fs::write(&path, serde_json::to_string_pretty(&got).unwrap() + "\n").unwrap();
        return;
    }
    let want: Value = serde_json::from_str(
        &std::fs::read_to_string(&path).expect("golden file; run with GAITCAM_BLESS=1"),
    )
    .unwrap();
    same(&got, &want, golden);
}

#[test]
fn golden_thesis_foot_release_cam() {
    check_golden(
        "designs/thesis_foot_release.toml",
        "thesis_foot_release_cam.json",
    );
}

#[test]
fn golden_reference_exact_cam() {
    check_golden("designs/reference_exact.toml", "reference_exact_cam.json");
}

#[test]
fn golden_thesis_foot_release_check() {
    compare_golden(
        strength_figures("designs/thesis_foot_release.toml"),
        "thesis_foot_release_check.json",
    );
}

#[test]
fn golden_reference_exact_check() {
    compare_golden(
        strength_figures("designs/reference_exact.toml"),
        "reference_exact_check.json",
    );
}

#[test]
fn golden_thesis_foot_release_optimize() {
    compare_golden(
        optimum_figures("designs/thesis_foot_release.toml"),
        "thesis_foot_release_optimize.json",
    );
}

#[test]
fn golden_reference_exact_optimize() {
    compare_golden(
        optimum_figures("designs/reference_exact.toml"),
        "reference_exact_optimize.json",
    );
}

/// The knee cam's optimum of the knee-release design (`--joint knee`, issue 17): pinned like the hip's.
#[test]
fn golden_knee_release_optimize_knee() {
    compare_golden(
        optimum_figures_of(&[
            "optimize",
            "designs/knee_release.toml",
            "--joint",
            "knee",
            "--format",
            "json",
            "--quiet",
        ]),
        "knee_release_optimize_knee.json",
    );
}
