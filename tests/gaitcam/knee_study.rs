//! `gaitcam study forward --joint knee` and `gaitcam study step-length` on the knee-release design
//! (issue 17, item 3): the knee cam kept, a knee-linkage length changed; the knee curve, its error
//! against the knee fit, and the knee-flexed step length.

use crate::common::*;
use serde_json::Value;

const KNEE_RELEASE: &str = "designs/knee_release.toml";

/// The forward solve of an unchanged linkage returns the fit to this, in radians (issue 17).
const ROUND_TRIP_RAD: f64 = 1e-9;

fn json(run: &Run) -> Value {
    serde_json::from_str(&run.stdout)
        .unwrap_or_else(|e| panic!("{e}: {}\n{}", run.stdout, run.stderr))
}

/// `gaitcam cam --leg L --format csv` of a knee design: the hip cam's table, then the knee cam's.
fn knee_cam_table(leg: &str) -> String {
    let cam = gaitcam(&["cam", KNEE_RELEASE, "--leg", leg, "--format", "csv"]);
    assert_eq!(cam.code, 0, "{}", cam.stderr);
    let second = cam.stdout[1..].find("stride_fraction,").unwrap() + 1;
    let knee = cam.stdout[second..].to_string();
    assert!(knee.contains("knee_velocity_rad_s"), "{}", &knee[..200]);
    knee
}

fn forward(csv: &str, leg: &str, extra: &[&str]) -> Run {
    let mut args = vec![
        "study",
        "forward",
        KNEE_RELEASE,
        "--cam",
        csv,
        "--leg",
        leg,
        "--joint",
        "knee",
    ];
    args.extend_from_slice(extra);
    gaitcam(&args)
}

#[test]
fn knee_cam_table_forward_solved_with_its_own_linkage_is_the_knee_fit() {
    for leg in ["right", "left"] {
        let (_dir, csv) = temp_file("knee.csv", &knee_cam_table(leg));
        let csv = csv.to_str().unwrap();
        let run = forward(csv, leg, &["--format", "json"]);
        assert_eq!(run.code, 0, "{}", run.stderr);
        let j = json(&run);
        assert_eq!(j["joint"], "knee");
        let r = &j["report"];
        assert!(
            r.get("hip_range_deg").is_none(),
            "knee figures are named knee"
        );
        let dev = r["max_deviation_from_design_rad"].as_f64().unwrap();
        assert!(dev < ROUND_TRIP_RAD, "{leg}: {dev} rad");
        // Winter's knee: 1.0 .. 64.7 deg over the stride (designs/knee_release.toml).
        let range = r["knee_range_deg"].as_f64().unwrap();
        assert!((60.0..66.0).contains(&range), "{range}");
        // The crank angle less the knee cam's crank offset (-15 deg) is the knee angle.
        let p = &r["curve"][10];
        let theta4 = p["theta4_deg"].as_f64().unwrap();
        assert!((p["knee_deg"].as_f64().unwrap() - (theta4 + 15.0)).abs() < 1e-9);
        let text = forward(csv, leg, &[]);
        assert_eq!(text.code, 0, "{}", text.stderr);
        assert!(
            text.stdout.starts_with(&format!("{leg} leg knee cam "))
                && text.stdout.contains("r4 31.750 mm")
                && text
                    .stdout
                    .contains("largest difference from the design's knee curve"),
            "{}",
            text.stdout
        );
        let table = forward(csv, leg, &["--format", "csv"]);
        assert!(table.stdout.starts_with(
            "stride_fraction,cam_angle_from_mark_deg,r2_m,theta3_deg,theta4_deg,knee_deg,knee_design_deg\n"
        ));
    }
}

#[test]
fn changed_knee_crank_changes_the_knee_curve() {
    let (_dir, csv) = temp_file("knee.csv", &knee_cam_table("left"));
    let csv = csv.to_str().unwrap();
    let range = |set: &[&str]| {
        let mut extra = vec!["--format", "json"];
        extra.extend_from_slice(set);
        let run = forward(csv, "left", &extra);
        assert_eq!(run.code, 0, "{}", run.stderr);
        let j = json(&run);
        (
            j["report"]["knee_range_deg"].as_f64().unwrap(),
            j["report"]["max_deviation_from_design_rad"]
                .as_f64()
                .unwrap(),
            j["linkage"]["r4_m"].as_f64().unwrap(),
        )
    };
    let (plain, _, r4) = range(&[]);
    let (shorter, dev, r4_short) = range(&["--set", "knee-cam.r4=1.2 in"]);
    assert!((r4 - r4_short - 0.05 * 0.0254).abs() < 1e-12);
    // A shorter crank turns farther for the same follower travel.
    assert!(shorter > plain, "{shorter} vs {plain}");
    assert!(dev > 1e-3);
    // The hip's linkage is not the knee's: changing it leaves the knee forward solve alone.
    let (same, dev, _) = range(&["--set", "hip-cam.r4=2.1 in"]);
    assert_eq!(same, plain);
    assert!(dev < ROUND_TRIP_RAD);
}

#[test]
fn knee_joint_on_a_hip_only_design_exits_2_naming_the_knee_cam() {
    // Refused before the table is read as a cam.
    let (_dir, csv) = temp_file("cam.csv", "cam_angle_deg,r2_m\n");
    let run = gaitcam(&[
        "study",
        "forward",
        "designs/reference_exact.toml",
        "--cam",
        csv.to_str().unwrap(),
        "--joint",
        "knee",
    ]);
    assert_eq!(run.code, 2, "{}", run.stderr);
    assert!(run.stderr.contains("[knee-cam]"), "{}", run.stderr);
    let run = gaitcam(&[
        "study",
        "step-length",
        "designs/reference_exact.toml",
        "--joint",
        "knee",
    ]);
    assert_eq!(run.code, 2, "{}", run.stderr);
    assert!(run.stderr.contains("[knee-cam]"), "{}", run.stderr);
}

#[test]
fn step_length_of_the_knee_crank_reports_the_knee_flexed_step() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("knee_steps.svg");
    let run = gaitcam(&[
        "study",
        "step-length",
        KNEE_RELEASE,
        "--joint",
        "knee",
        "--link",
        "r4",
        "--offsets=-3mm,0mm,3mm",
        "--format",
        "json",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let j = json(&run);
    assert_eq!(j["variable_description"], "knee crank length");
    let k = &j["knee"];
    assert_eq!(k["changed_joint"], "knee");
    let (leg, thigh) = (
        j["leg_length_m"].as_f64().unwrap(),
        k["thigh_length_m"].as_f64().unwrap(),
    );
    // The walking model's thigh: 15.1 in of the Hanavan table at its own 1.755 m stature.
    assert!((thigh - 15.1 * 0.0254).abs() < 1e-12, "{thigh}");
    assert!((k["below_knee_length_m"].as_f64().unwrap() - (leg - thigh)).abs() < 1e-15);
    let variants = j["variants"].as_array().unwrap();
    let flexed = |v: &Value| v["knee"]["step_length_knee_flexed_raw_m"].as_f64().unwrap();
    let design = k["design_step_length_knee_flexed_m"].as_f64().unwrap();
    assert!((flexed(&variants[1]) - design).abs() < 1e-9);
    for v in variants {
        // The hips are kept: the knee-locked step length is the design's.
        assert!(
            (v["step_length_raw_m"].as_f64().unwrap()
                - j["design_step_length_m"].as_f64().unwrap())
            .abs()
                < 1e-9
        );
        // Sole points by hand from the reported angles at the data leg's heel strike (t = 0).
        let rad = |x: &Value| x.as_f64().unwrap().to_radians();
        let hips = &v["legs"];
        let knees = &v["knee"]["legs"];
        let x = |hip: f64, knee: f64| thigh * hip.sin() + (leg - thigh) * (hip - knee).sin();
        let lead = x(
            rad(&hips[0]["hip_at_heel_strike_deg"]),
            rad(&knees[0]["knee_at_heel_strike_deg"]),
        );
        let trail = x(
            rad(&hips[1]["curve"][0]["hip_deg"]),
            rad(&knees[1]["curve"][0]["knee_deg"]),
        );
        assert!((flexed(v) - (lead - trail)).abs() < 1e-12);
    }
    assert!((flexed(&variants[0]) - flexed(&variants[2])).abs() > 1e-4);
    let plot = std::fs::read_to_string(&svg).unwrap();
    assert!(plot.contains("knee angle (deg)") && plot.contains("r4 +3.0 mm"));
    let text = gaitcam(&[
        "study",
        "step-length",
        KNEE_RELEASE,
        "--joint",
        "knee",
        "--offsets=-3mm,3mm",
    ]);
    assert_eq!(text.code, 0, "{}", text.stderr);
    assert!(
        text.stdout.contains("r4 (knee crank length) changed"),
        "{}",
        text.stdout
    );
    assert!(text.stdout.contains("knee-flexed step"), "{}", text.stdout);
    let csv = gaitcam(&[
        "study",
        "step-length",
        KNEE_RELEASE,
        "--offsets=1mm",
        "--format",
        "csv",
    ]);
    assert_eq!(csv.code, 0, "{}", csv.stderr);
    assert!(csv.stdout.starts_with(
        "offset_m,value_m,leg,stride_fraction,hip_deg,hip_aligned_deg,hip_design_deg,knee_deg,knee_aligned_deg,knee_design_deg\n"
    ));
    assert!(csv
        .stdout
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .all(|c| !c.is_empty()));
}
