//! `gaitcam run`: the main job on the built-in and shipped designs.

use crate::common::*;

#[test]
fn run_without_a_file_uses_the_reference_design() {
    let dir = tempfile::tempdir().unwrap();
    let r = gaitcam_in(dir.path(), &["run", "--quiet"]);
    // The study's cam exceeds the 30 deg pressure-angle and 40 deg transmission-angle limits: it runs
    // (all files written), lists the failed checks and exits 0; --strict makes that exit 1.
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(
        r.stdout
            .contains("FAILED: pressure_angle, transmission_angle.min")
            && r.stdout.contains("some checks FAILED (listed above)"),
        "{}",
        r.stdout
    );
    let out = dir.path().join("outputs/thesis_foot_release");
    for f in [
        "design.json",
        "hip_fit.json",
        "hip_fit_right.csv",
        "hip_fit_left.csv",
        "hip_trajectory.svg",
        "cam.json",
        "cam_points_left.csv",
        "cam_profile_right.svg",
        "cam_svaj_left.svg",
        // Issue 15: the optimizer's Pareto front and the step-length study.
        "optimize_pareto.json",
        "optimize_pareto.svg",
        "step_length.json",
        "step_length.svg",
    ] {
        assert!(out.join(f).is_file(), "{f} missing; stdout: {}", r.stdout);
    }
    for line in [
        "Pareto front (cam size against peak follower force",
        "step-length study (r4 changed by 5 variants",
    ] {
        assert!(r.stdout.contains(line), "{line}: {}", r.stdout);
    }
    assert!(r.stderr.is_empty(), "--quiet prints no notes: {}", r.stderr);
}

#[test]
fn same_input_same_bytes() {
    let a = tempfile::tempdir().unwrap();
    let b = tempfile::tempdir().unwrap();
    for d in [&a, &b] {
        let r = gaitcam(&[
            "run",
            "designs/reference_exact.toml",
            "--out",
            d.path().to_str().unwrap(),
            "--quiet",
        ]);
        assert!(r.code <= 1, "{}", r.stderr);
    }
    let fa = files_in(a.path());
    assert!(!fa.is_empty());
    for f in fa {
        let g = b.path().join(f.strip_prefix(a.path()).unwrap());
        assert_eq!(
            std::fs::read(&f).unwrap(),
            std::fs::read(&g).unwrap(),
            "{} differs",
            f.display()
        );
    }
}

#[test]
fn strict_run_exits_1_on_a_failed_check_and_any_run_on_no_cam() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    let out = out.to_str().unwrap();
    let strict = gaitcam(&["run", "--quiet", "--strict", "--out", out]);
    assert_eq!(strict.code, 1, "{}", strict.stderr);
    let no_cam = gaitcam(&["run", "--quiet", "--out", out, "--set", "hip-cam.r3=1 in"]);
    assert_eq!(no_cam.code, 1, "{}", no_cam.stderr);
    assert!(
        no_cam.stdout.contains("FAILED: no cam can be made: "),
        "{}",
        no_cam.stdout
    );
    // A study that cannot be made is a listed note, not an error: the run still writes its report.
    assert!(
        no_cam
            .stdout
            .contains("step-length study: NOT MADE: the design's cams cannot be made"),
        "{}",
        no_cam.stdout
    );
    let report = std::fs::read_to_string(std::path::Path::new(out).join("report.html")).unwrap();
    assert!(
        report.contains("step-length study NOT MADE"),
        "listed in the report's verdict"
    );
}
