//! Designed trajectories: `[gait.hip] key-points` in a design file and `gaitcam fit --key-points FILE`
//! (Bezier control points, resampled on 100 points, Fourier-fitted), bad key points refused by field.

use crate::common::*;

const DESIGN: &str = "designs/longer_step.toml";
const KEY_POINTS: &str = "designs/longer_step_hip_key_points.toml";

/// The example key points are Winter's fitted hip with 10 % more excursion, as 10 Hermite-Bezier
/// segments: the fit's first harmonic is 1.1 times Winter's (15.372 cos - 4.397 sin, `gaitcam fit`)
/// to the segments' approximation error, and the plot shows key points, curve and fit.
#[test]
fn fit_of_key_points_draws_points_curve_and_series() {
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("hip.svg");
    let r = gaitcam(&[
        "fit",
        "--key-points",
        KEY_POINTS,
        "--plot",
        plot.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let j: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(j["samples"], 100);
    let t1 = &j["terms"][0];
    assert!(
        (t1["cos_deg"].as_f64().unwrap() - 1.1 * 15.372).abs() < 0.02,
        "{t1}"
    );
    assert!(
        (t1["sin_deg"].as_f64().unwrap() + 1.1 * 4.397).abs() < 0.02,
        "{t1}"
    );
    let svg = std::fs::read_to_string(&plot).unwrap();
    for label in [
        "control polygon",
        "key points (on the curve)",
        "Bezier curve (10 segments)",
        "hip fit",
    ] {
        assert!(svg.contains(label), "{label} missing from the plot");
    }
}

/// `gaitcam run` takes the designed gait through every stage.
#[test]
fn a_design_with_key_points_runs_through_the_pipeline() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let r = gaitcam(&["run", DESIGN, "--out", out.to_str().unwrap(), "--quiet"]);
    assert_eq!(r.code, 0, "{}{}", r.stdout, r.stderr);
    let fit = std::fs::read_to_string(out.join("hip_fit.json")).unwrap();
    assert!(
        fit.contains("Bezier key points resampled on 100 points"),
        "{fit}"
    );
    assert!(out.join("report.html").is_file());
    assert!(out.join("drawings/hip_cam_right_mm.dxf").is_file());
}

/// Bad key points exit 2 and name the field (and the point at fault).
#[test]
fn bad_key_points_are_refused_by_field_path() {
    let text = std::fs::read_to_string(repo().join(DESIGN)).unwrap();
    let cases = [
        // Segment end points not increasing: point 3 (x = 0.1) moved before point 0.
        (
            "[0.1000, \"17.594 deg\"], [0.1333",
            "[0.0000, \"17.594 deg\"], [0.1333",
            "gait.hip.key-points[3]",
            "strictly increasing",
        ),
        // A length where an angle belongs.
        (
            "[0.0333, \"19.986 deg\"]",
            "[0.0333, \"19.986 mm\"]",
            "gait.hip.key-points[1]",
            "mm",
        ),
        // An angle without a unit.
        (
            "[0.0333, \"19.986 deg\"]",
            "[0.0333, 19.986]",
            "gait.hip.key-points[1]",
            "unit",
        ),
    ];
    for (from, to, field, says) in cases {
        assert_eq!(text.matches(from).count(), 1, "{from}");
        let (_dir, path) = temp_file("bad.toml", &text.replace(from, to));
        let r = gaitcam(&["validate", path.to_str().unwrap()]);
        assert_eq!(r.code, 2, "{to}: {}", r.stdout);
        assert!(
            r.stderr.contains(field) && r.stderr.contains(says),
            "{to}: {}",
            r.stderr
        );
    }
    // Too few: three points are no cubic segment.
    let (_dir, path) = temp_file(
        "few.toml",
        "key-points = [[0.0, \"1 deg\"], [0.5, \"2 deg\"], [1.0, \"1 deg\"]]\n",
    );
    let r = gaitcam(&["fit", "--key-points", path.to_str().unwrap()]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains("few.toml")
            && r.stderr.contains(
                "key-points: a cubic Bezier curve needs 3m+1 control points (4, 7, 10, ...), got 3"
            ),
        "{}",
        r.stderr
    );
    // Not closed: the stride must end where it starts.
    let (_dir, path) = temp_file(
        "open.toml",
        "key-points = [[0.0, \"1 deg\"], [0.3, \"2 deg\"], [0.6, \"2 deg\"], [1.0, \"3 deg\"]]\n",
    );
    let r = gaitcam(&["fit", "--key-points", path.to_str().unwrap()]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains("key-points[3]") && r.stderr.contains("end where it starts"),
        "{}",
        r.stderr
    );
    // A key-point joint cannot use the study's sample shift.
    let shifted = text.replace(
        "method = \"phase-shift\"     # exactly half a stride\nphase-shift = 0.5",
        "method = \"sample-shift\"\nshift-samples = 25",
    );
    assert_ne!(shifted, text);
    let (_dir, path) = temp_file("shift.toml", &shifted);
    let r = gaitcam(&["validate", path.to_str().unwrap()]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains("gait.opposite-leg.method"),
        "{}",
        r.stderr
    );
}
