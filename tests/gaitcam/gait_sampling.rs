//! Gait data mean what they say: whether the last row repeats the first (closed sampling) is read from
//! `cycle_percent`, not assumed; uneven or partial strides are refused; a column named `hip` can be
//! chosen.

use crate::common::*;
use std::path::{Path, PathBuf};

/// Winter's table (closed: 51 rows, 0 % .. 100 %) and its first 50 rows (open: 0 % .. 98 %).
fn winter_tables(dir: &Path) -> (PathBuf, PathBuf) {
    let text =
        std::fs::read_to_string(repo().join("data/winter_natural_cadence_angles.csv")).unwrap();
    let closed = dir.join("closed.csv");
    std::fs::write(&closed, &text).unwrap();
    let mut lines: Vec<&str> = text.lines().collect();
    assert!(lines.last().unwrap().starts_with("100,"));
    lines.pop();
    let open = dir.join("open.csv");
    std::fs::write(&open, lines.join("\n") + "\n").unwrap();
    (closed, open)
}

fn fit_json(args: &[&str]) -> serde_json::Value {
    let mut all = vec!["fit", "--format", "json"];
    all.extend_from_slice(args);
    let r = gaitcam(&all);
    assert_eq!(r.code, 0, "{args:?}: {}", r.stderr);
    serde_json::from_str(&r.stdout).unwrap()
}

/// The open table is the closed one without its repeated row: both give the same 50-sample fit (the
/// exact convention dropped a real sample of the open table before).
#[test]
fn open_and_closed_tables_of_one_stride_give_the_same_fit() {
    let dir = tempfile::tempdir().unwrap();
    let (closed, open) = winter_tables(dir.path());
    let a = fit_json(&["--data", closed.to_str().unwrap()]);
    let b = fit_json(&["--data", open.to_str().unwrap()]);
    assert_eq!(a["samples"], 50);
    assert_eq!(b["samples"], 50);
    assert_eq!(a["terms"], b["terms"]);
    assert_eq!(a["mean_deg"], b["mean_deg"]);
    // The new names say what the conventions do; the old ones stay.
    let c = fit_json(&["--data", closed.to_str().unwrap(), "--period", "closed"]);
    assert_eq!(c["terms"], a["terms"]);
    let o = fit_json(&["--period", "open"]);
    assert_eq!(o["samples"], 51, "the study's convention on Winter's table");
    let r = gaitcam(&["fit", "--data", open.to_str().unwrap(), "--period", "exact"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("open (no row repeats the first)"),
        "{}",
        r.stderr
    );
}

#[test]
fn a_design_reads_the_sampling_from_its_data() {
    let dir = tempfile::tempdir().unwrap();
    let (_, open) = winter_tables(dir.path());
    let with = |period: &str| {
        let text = thesis_with(
            "data = \"winter\"",
            &format!("data = \"{}\"", open.display()),
        );
        let text = if period.is_empty() {
            text.replace("period = \"thesis\"", "")
        } else {
            text.replace("period = \"thesis\"", period)
        };
        let path = dir.path().join("d.toml");
        std::fs::write(&path, text).unwrap();
        gaitcam(&["validate", path.to_str().unwrap(), "--format", "json"])
    };
    let detected = with("");
    assert_eq!(detected.code, 0, "{}", detected.stderr);
    let v: serde_json::Value = serde_json::from_str(&detected.stdout).unwrap();
    assert_eq!(
        v["design"]["gait"]["period"], "thesis",
        "open sampling: every row"
    );
    let refused = with("period = \"exact\"");
    assert_eq!(refused.code, 2);
    assert!(
        refused
            .stderr
            .contains("gait.period: \"exact\" drops the last row"),
        "{}",
        refused.stderr
    );
}

#[test]
fn uneven_cycle_percent_is_refused_at_the_data_field() {
    let dir = tempfile::tempdir().unwrap();
    let mut csv = String::from("cycle_percent,hip_deg\n");
    for (i, p) in [0, 10, 20, 40, 50, 60, 70, 80, 90, 100].iter().enumerate() {
        csv.push_str(&format!("{p},{}\n", i as f64));
    }
    std::fs::write(dir.path().join("gap.csv"), csv).unwrap();
    let design = dir.path().join("d.toml");
    std::fs::write(
        &design,
        thesis_with("data = \"winter\"", "data = \"gap.csv\""),
    )
    .unwrap();
    let r = gaitcam(&["validate", design.to_str().unwrap()]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr
            .contains("gait.data: gait data column cycle_percent: must increase in equal steps"),
        "{}",
        r.stderr
    );
}

#[test]
fn a_column_named_hip_is_chosen_by_joint_hip() {
    let dir = tempfile::tempdir().unwrap();
    let mut csv = String::from("hip,hip_deg\n");
    for i in 0..20 {
        let t = i as f64 / 20.0;
        csv.push_str(&format!("{},{}\n", (std::f64::consts::TAU * t).sin(), 5.0));
    }
    let path = dir.path().join("h.csv");
    std::fs::write(&path, csv).unwrap();
    let v = fit_json(&[
        "--data",
        path.to_str().unwrap(),
        "--joint",
        "hip",
        "--harmonics",
        "1",
    ]);
    assert!(
        v["terms"][0]["amplitude_deg"].as_f64().unwrap() > 0.9,
        "{v}"
    );
}
