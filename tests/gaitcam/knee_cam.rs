//! The knee cam (issue 17): `gaitcam cam`, `export` and `run` on the knee-release and foot-knee-release
//! designs synthesize, check, report and draw both cams of both legs.

use crate::common::*;
use std::process::Command;

const KNEE_RELEASE: &str = "designs/knee_release.toml";
const FOOT_KNEE_RELEASE: &str = "designs/foot_knee_release.toml";

/// `gaitcam cam --format json` names both joints: the hip's report with `joint: "hip"` and the knee's
/// inside it with `joint: "knee"` and its drive, each with both legs and every check; both shipped
/// variant designs pass every kinematic check (exit 0).
#[test]
fn cam_json_names_both_joints_of_both_legs() {
    for design in [KNEE_RELEASE, FOOT_KNEE_RELEASE] {
        let r = gaitcam(&["cam", design, "--format", "json"]);
        assert_eq!(r.code, 0, "{design}: {}", r.stderr);
        let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
        assert_eq!(v["joint"], "hip");
        let knee = &v["knee_cam"];
        assert_eq!(knee["joint"], "knee");
        assert_eq!(knee["drive"]["ratio"], 1.0);
        for report in [&v, knee] {
            let legs: Vec<&str> = report["legs"]
                .as_array()
                .unwrap()
                .iter()
                .map(|l| l["leg"].as_str().unwrap())
                .collect();
            assert_eq!(legs, ["right", "left"]);
            for l in report["legs"].as_array().unwrap() {
                assert_eq!(l["all_checks_pass"], true, "{design}");
                let ids: Vec<&str> = l["checks"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|c| c["id"].as_str().unwrap())
                    .collect();
                for id in ["pressure_angle", "undercut.inner", "transmission_angle.min"] {
                    assert!(ids.contains(&id), "{id} in {ids:?}");
                }
            }
            assert_eq!(report["leg_comparison"]["same_profile_turned_half"], true);
        }
        // The knee cam follows the knee: its crank angle is knee flexion (Winter: 3.97 deg at the data
        // leg's heel strike; the 7-harmonic fit is 0.73 deg below it there) plus the -15 deg crank offset;
        // the hip's is hip flexion (19.33 deg).
        let theta4 =
            |r: &serde_json::Value| r["legs"][1]["points"][0]["theta4_deg"].as_f64().unwrap();
        assert!(
            (theta4(knee) - (3.97 - 15.0)).abs() < 1.0,
            "{}",
            theta4(knee)
        );
        assert!((theta4(&v) - 19.33).abs() < 0.5, "{}", theta4(&v));
    }
}

/// The text report lists both joints' cams, and a knee check that fails makes the command exit 1 with the
/// knee cam's failure in the JSON, while the hip cam still passes.
#[test]
fn a_failing_knee_check_exits_1() {
    let r = gaitcam(&["cam", KNEE_RELEASE]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    for head in [
        "right leg hip cam",
        "left leg hip cam",
        "right leg knee cam",
        "left leg knee cam",
    ] {
        assert!(r.stdout.contains(head), "{head}: {}", r.stdout);
    }
    let strict = gaitcam(&[
        "cam",
        KNEE_RELEASE,
        "--format",
        "json",
        "--set",
        "knee-cam.limits.pressure-angle-max=20 deg",
    ]);
    assert_eq!(strict.code, 1, "{}", strict.stderr);
    let v: serde_json::Value = serde_json::from_str(&strict.stdout).unwrap();
    assert_eq!(v["legs"][0]["all_checks_pass"], true);
    assert_eq!(v["knee_cam"]["legs"][0]["all_checks_pass"], false);
    // A knee linkage that does not assemble is an infeasible knee cam: exit 1, the reason in the JSON.
    let apart = gaitcam(&[
        "cam",
        KNEE_RELEASE,
        "--format",
        "json",
        "--set",
        "knee-cam.r3=1 in",
    ]);
    assert_eq!(apart.code, 1, "{}", apart.stderr);
    let v: serde_json::Value = serde_json::from_str(&apart.stdout).unwrap();
    assert_eq!(v["knee_cam"]["feasible"], false);
    assert_eq!(v["knee_cam"]["joint"], "knee");
    // Bad input in the knee section is exit 2, named by its field path.
    let bad = gaitcam(&["cam", KNEE_RELEASE, "--set", "knee-cam.drive.ratio=2"]);
    assert_eq!(bad.code, 2);
    assert!(
        bad.stderr.contains("knee-cam.drive.ratio"),
        "{}",
        bad.stderr
    );
}

/// `gaitcam export` draws the knee cams beside the hip cams, files named after the joint, and the knee
/// DXF files pass the ezdxf checker (with the exact flank points of their CSV files beside them).
#[test]
fn export_draws_both_joints_and_ezdxf_reads_the_knee_cams() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("cams");
    let r = gaitcam(&["export", KNEE_RELEASE, "--out", out.to_str().unwrap()]);
    // Both joints' cams fail their follower (and the hip cam its contact stress): drawn, marked, exit 1.
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(
        r.stderr
            .contains("right leg knee cam drawn marked NOT FOR MANUFACTURE"),
        "{}",
        r.stderr
    );
    for joint in ["hip", "knee"] {
        for leg in ["right", "left"] {
            for ext in [".dxf", ".svg", "_points.csv"] {
                let f = out.join(format!("{joint}_cam_{leg}_mm{ext}"));
                assert!(f.is_file(), "{}", f.display());
            }
        }
    }
    assert!(
        r.stdout.contains("right leg knee cam inner flank:"),
        "{}",
        r.stdout
    );
    let svg = std::fs::read_to_string(out.join("knee_cam_left_mm.svg")).unwrap();
    assert!(svg.contains("KNEE CAM - LEFT LEG"), "title block");
    let python_ok = Command::new("python3")
        .args(["-c", "import ezdxf"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !python_ok {
        missing("python3 with ezdxf (`python3 -m pip install ezdxf`)");
    }
    let knee: Vec<_> = ["right", "left"]
        .iter()
        .map(|leg| out.join(format!("knee_cam_{leg}_mm.dxf")))
        .collect();
    let check = Command::new("python3")
        .arg(repo().join("tests/interop/check_dxf.py"))
        .args(&knee)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&check.stdout);
    assert!(check.status.success(), "{stdout}");
    assert!(stdout.contains("2 of 2 DXF files pass"), "{stdout}");
}

/// `gaitcam run` on a knee design writes the knee cam's files beside the hip's: its points and charts,
/// its report inside cam.json, its drawings.
#[test]
fn run_writes_the_knee_cam_files() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let r = gaitcam(&["run", KNEE_RELEASE, "--out", out.to_str().unwrap()]);
    assert!(r.code == 0 || r.code == 1, "{}", r.stderr);
    for f in [
        "cam_points_right.csv",
        "knee_cam_points_right.csv",
        "knee_cam_points_left.csv",
        "knee_cam_profile_left.svg",
        "knee_cam_pressure_angle_right.svg",
        "drawings/hip_cam_right_mm.dxf",
        "drawings/knee_cam_right_mm.dxf",
        "drawings/knee_cam_left_mm.dxf",
    ] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let csv = std::fs::read_to_string(out.join("knee_cam_points_right.csv")).unwrap();
    assert!(csv.lines().next().unwrap().contains("knee_velocity_rad_s"));
    let cam: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("cam.json")).unwrap()).unwrap();
    assert_eq!(cam["knee_cam"]["joint"], "knee");
    assert!(r.stdout.contains("knee cam, left leg:"), "{}", r.stdout);
    // The knee cams' strength checks are in strength.json and the summary.
    let strength: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("strength.json")).unwrap()).unwrap();
    assert!(strength["knee"]["left"]["checks"]
        .as_array()
        .is_some_and(|c| !c.is_empty()));
    assert!(r.stdout.contains("strength, left knee:"), "{}", r.stdout);
    // The hip cam's summary under its rows' label (issue 26: it was "left leg", the rows' "left").
    assert!(r.stdout.contains("strength, left:"), "{}", r.stdout);
    // The optimizer says it kept the knee cams.
    let opt: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("optimize.json")).unwrap()).unwrap();
    let notes = opt["notes"].as_array().unwrap();
    assert!(
        notes
            .iter()
            .any(|n| n.as_str().unwrap().contains("knee cams are kept")),
        "{notes:?}"
    );
}

/// `gaitcam check` on a knee design checks both cams of both legs: the JSON's `knee` table holds each
/// knee cam's follower, contact and shaft checks under the walk's knee moment (its load source names the
/// knee), the hip's drive reports the shared shaft's torque, the text has a block per knee cam, and the
/// knee design's failing follower diameter exits 1; the hip-only reference design has no `knee` table.
#[test]
fn check_runs_the_knee_cams_strength_checks() {
    let r = gaitcam(&["check", KNEE_RELEASE, "--format", "json"]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    for leg in ["right", "left"] {
        let knee = &v["knee"][leg];
        let ids: Vec<&str> = knee["checks"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["id"].as_str().unwrap())
            .collect();
        for id in [
            "follower.selection",
            "contact.inner_flank",
            "contact.outer_flank",
            "shaft.diameter",
        ] {
            assert!(ids.contains(&id), "{id} in {ids:?}");
        }
        assert!(ids.iter().all(|id| !id.starts_with("motor.")), "{ids:?}");
        let basis = knee["hip_drive"]["load_basis"].as_str().unwrap();
        assert!(
            basis.contains(&format!("{leg} knee joint moment")),
            "{basis}"
        );
        assert!(v["loads"]["knee_sources"][leg].is_string());
        let shared = &v["legs"][leg]["hip_drive"]["shared_shaft"];
        assert_eq!(shared["drive_checked_here"], true);
        assert!(
            shared["shaft_torque_peak_n_m"]["value"].as_f64().unwrap()
                > v["legs"][leg]["hip_drive"]["cam_torque_peak_n_m"]["value"]
                    .as_f64()
                    .unwrap()
        );
    }
    let t = gaitcam(&["check", KNEE_RELEASE]);
    assert_eq!(t.code, 1);
    for block in [
        "right knee: strength and drive checks",
        "left knee: strength and drive checks",
    ] {
        assert!(t.stdout.contains(block), "{block}");
    }
    assert!(t.stdout.contains("knee drive: coupler force"));
    assert!(t.stdout.contains("shared shaft: with the left knee cam"));
    let h = gaitcam(&["check", "designs/reference_exact.toml", "--format", "json"]);
    let v: serde_json::Value = serde_json::from_str(&h.stdout).unwrap();
    assert!(v.get("knee").is_none());
    assert!(v["legs"]["right"]["hip_drive"]
        .get("shared_shaft")
        .is_none());
}

/// A load case that overrides the walk on a knee design without a knee moment is bad input naming the
/// field (exit 2); with `knee-moment-peak` the knee cams are checked under it, said to be assumed.
#[test]
fn an_overriding_load_case_needs_the_knee_moment() {
    let r = gaitcam(&[
        "check",
        FOOT_KNEE_RELEASE,
        "--set",
        "load-case.use=override",
    ]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains("load-case.knee-moment-peak"),
        "{}",
        r.stderr
    );
    let r = gaitcam(&[
        "check",
        FOOT_KNEE_RELEASE,
        "--set",
        "load-case.use=override",
        "--set",
        "load-case.knee-moment-peak=40 N*m",
        "--format",
        "json",
    ]);
    assert!(r.code == 0 || r.code == 1, "{}", r.stderr);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    let source = v["loads"]["knee_sources"]["right"].as_str().unwrap();
    assert!(source.contains("assumed"), "{source}");
    assert_eq!(v["knee"]["right"]["hip_drive"]["hip_moment_peak_n_m"], 40.0);
}

/// `gaitcam check` counts the knee cams' kinematic checks, and knee cams that cannot be made (a coupler
/// too short to close the loop) are an outcome it names, exit 1, not a silent hip-only check.
#[test]
fn check_names_knee_cams_that_fail_or_cannot_be_made() {
    let r = gaitcam(&["check", KNEE_RELEASE, "--set", "knee-cam.r3=0.5 in"]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(
        r.stderr.contains("knee cam: infeasible design"),
        "{}",
        r.stderr
    );
    let r = gaitcam(&[
        "check",
        KNEE_RELEASE,
        "--set",
        "knee-cam.roller-diameter=3 in",
    ]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(r.stdout.contains("kinematic checks FAIL"), "{}", r.stdout);
}
