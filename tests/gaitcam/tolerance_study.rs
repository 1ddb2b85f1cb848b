//! `gaitcam study tolerance`: bad tolerances exit 2 naming the field, the same seed gives the same
//! bytes whatever the thread count, and the outputs carry their units.

use crate::common::*;
use serde_json::Value;
use std::process::Command;

/// Runs the binary with RAYON_NUM_THREADS set.
fn with_threads(threads: &str, args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_gaitcam"))
        .args(args)
        .current_dir(repo())
        .env("RAYON_NUM_THREADS", threads)
        .output()
        .expect("gaitcam runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).to_string(),
    )
}

#[test]
fn bad_tolerances_exit_2_naming_the_field() {
    for (set, field, says) in [
        (
            "tolerances.r3=-0.1 mm",
            "tolerances.r3",
            "must be a length in 0 mm .. 1 mm",
        ),
        (
            "tolerances.profile-normal=2 mm",
            "tolerances.profile-normal",
            "got \"2 mm\"",
        ),
        (
            "tolerances.roller-diameter=0.01",
            "tolerances.roller-diameter",
            "has no unit",
        ),
        (
            "tolerances.guide-clearance=0.02 s",
            "tolerances.guide-clearance",
            "length",
        ),
        ("tolerances.r5=0.01 mm", "tolerances.r5", "unknown"),
    ] {
        let run = gaitcam(&["study", "tolerance", "--samples", "10", "--set", set]);
        assert_eq!(run.code, 2, "{set}: {}", run.stderr);
        assert!(run.stderr.contains(field), "{set}: {}", run.stderr);
        assert!(run.stderr.contains(says), "{set}: {}", run.stderr);
    }
    let run = gaitcam(&["study", "tolerance", "--samples", "0"]);
    assert_eq!(run.code, 2, "{}", run.stderr);
    assert!(
        run.stderr.contains("--samples: must be 1 to 100000, got 0"),
        "{}",
        run.stderr
    );
}

/// `study tolerance` with 400 samples, a seed and a format.
fn study_args<'a>(seed: &'a str, format: &'a str) -> [&'a str; 8] {
    [
        "study",
        "tolerance",
        "--samples",
        "400",
        "--seed",
        seed,
        "--format",
        format,
    ]
}

#[test]
fn same_seed_same_bytes_with_one_or_two_threads() {
    let (code1, one) = with_threads("1", &study_args("9", "json"));
    let (code2, two) = with_threads("2", &study_args("9", "json"));
    assert_eq!((code1, code2), (0, 0));
    assert_eq!(one, two);
    let csv = study_args("9", "csv");
    assert_eq!(with_threads("1", &csv).1, with_threads("2", &csv).1);
    let (_, other_seed) = with_threads("2", &study_args("10", "json"));
    assert_ne!(one, other_seed);

    let v: Value = serde_json::from_str(&one).unwrap();
    assert_eq!(v["seed"], 9);
    assert_eq!(v["samples"], 400);
    assert_eq!(v["solved_samples"], 400);
    for key in [
        "hip_error_peak_deg",
        "pressure_angle_peak_deg",
        "step_length_m",
        "backlash_deg",
    ] {
        let q = &v[key];
        assert!(
            q["p5"].as_f64().unwrap() <= q["p50"].as_f64().unwrap(),
            "{key}"
        );
        assert!(
            q["p95"].as_f64().unwrap() <= q["p99"].as_f64().unwrap(),
            "{key}"
        );
    }
    assert!(v["tolerances"][0]["tolerance_m"].as_f64().unwrap() > 0.0);
    assert_eq!(v["tolerances"][0]["assumed"], true);
    assert_eq!(v["sensitivity"][0]["rank"], 1);
    assert_eq!(
        v["band"].as_array().unwrap().len(),
        v["stride_points"].as_u64().unwrap() as usize
    );
}

#[test]
fn text_csv_and_svgs_name_their_units() {
    let dir = tempfile::tempdir().unwrap();
    let band = dir.path().join("band.svg");
    let hist = dir.path().join("hist.svg");
    let run = gaitcam(&[
        "study",
        "tolerance",
        "--samples",
        "100",
        "--set",
        "tolerances.r4=0.02 mm",
        "--plot",
        band.to_str().unwrap(),
        "--histogram",
        hist.to_str().unwrap(),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(run.stdout.contains("seed 1"), "{}", run.stdout);
    assert!(
        run.stdout.contains("r4                 0.0200 mm\n"),
        "{}",
        run.stdout
    );
    assert!(
        run.stdout
            .contains("r3                 0.0500 mm (assumed default)"),
        "{}",
        run.stdout
    );
    assert!(run.stdout.contains("tighten first: "), "{}", run.stdout);
    for f in [&band, &hist] {
        let svg = std::fs::read_to_string(f).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.contains("(deg)"),
            "{}",
            f.display()
        );
    }
    let csv = gaitcam(&["study", "tolerance", "--samples", "5", "--format", "csv"]);
    assert_eq!(csv.code, 0);
    let mut lines = csv.stdout.lines();
    assert!(lines
        .next()
        .unwrap()
        .starts_with("sample,r1_mm,r3_mm,r4_mm,hip_pivot_x_mm"));
    assert_eq!(lines.count(), 5);
}
