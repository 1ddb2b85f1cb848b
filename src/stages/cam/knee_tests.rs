//! The knee cam (`[knee-cam]`): synthesized by the hip's code path from the knee fit, checked against the
//! forward solve, the knee data, the drive phase's rotation and the design file's rules.

use super::*;
use crate::core::legs::Joint;
use crate::core::legs::Leg;
use crate::design::Design;
use crate::design::{load_design, DesignSource};
use crate::math::kinematics::{wrap_angle_rad, ForwardGuess};
use crate::stages::trajectory::{hip_trajectories, knee_trajectories};

pub(crate) fn knee_design(overrides: &[&str]) -> Result<Design, crate::design::DesignError> {
    let src = DesignSource {
        name: "knee_release.toml".into(),
        base_dir: ".".into(),
        text: include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/designs/knee_release.toml"
        ))
        .into(),
    };
    let o: Vec<_> = overrides.iter().map(|s| s.parse().unwrap()).collect();
    load_design(&src, &o)
}

/// Issue 17's done-when: the knee cam's follower positions, fed to the forward solve of the loop (circle
/// intersection and Newton, `kinematics::slider_crank::forward`), give back theta4 = knee flexion + crank
/// offset of the knee fit at every sample of both legs to 1e-9 rad. The reference is the fitted knee
/// series evaluated directly (degrees to radians), not the synthesis' own jet.
#[test]
fn knee_cam_reproduces_the_knee_fit_through_the_forward_solve() {
    let d = knee_design(&[]).unwrap();
    let s = CamSettings::knee(&d).unwrap();
    assert_eq!(s.joint, Joint::Knee);
    let traj = knee_trajectories(&d).unwrap();
    let worst = forward_solve_error_rad(&s, &traj, true);
    assert!(worst < 1e-9, "worst {worst:e} rad");
}

/// The largest error, over every sample of both legs, of theta4 from the forward solve of the knee cam
/// of `s` (synthesized on `traj`, the knee trajectories) against the fitted knee series plus the crank
/// offset of `s`, rad; the closed form of the forward solve is checked at each sample to 1e-9 rad too.
/// `passes`: the cams must pass every kinematic check.
pub(crate) fn forward_solve_error_rad(
    s: &CamSettings,
    traj: &crate::stages::trajectory::JointTrajectories,
    passes: bool,
) -> f64 {
    let stage = run_cam_stage(s, traj, &Leg::BOTH).unwrap();
    assert!(
        !passes || stage.all_pass(),
        "the knee cams pass their checks"
    );
    let mut worst = 0.0f64;
    for cam in &stage.legs {
        assert_eq!(cam.joint, Joint::Knee);
        let leg = traj.leg(cam.leg);
        let knee_rad =
            |t: f64| leg.sign * leg.fit.series.value(t).to_radians() + s.crank_offset_rad;
        let first = &cam.points[0];
        let pose = s.linkage.closed_form(first.theta4_rad).unwrap();
        let branch = s.linkage.crank_branch(&pose);
        let r2: Vec<f64> = cam.points.iter().map(|p| p.r2_m).collect();
        let guess = ForwardGuess {
            theta3_rad: first.theta3_rad + 0.05,
            theta4_rad: first.theta4_rad - 0.05,
        };
        let forward = s
            .linkage
            .forward_cycle(&r2, guess, branch, &s.newton)
            .unwrap();
        for (f, p) in forward.iter().zip(&cam.points) {
            let e = wrap_angle_rad(f.theta4_rad - knee_rad(p.stride_fraction)).abs();
            worst = worst.max(e);
            let closed = s.linkage.forward_closed_form(p.r2_m, branch).unwrap();
            assert!(wrap_angle_rad(closed.theta4_rad - knee_rad(p.stride_fraction)).abs() < 1e-9);
        }
    }
    worst
}

/// The knee cam's source is the knee column, not the hip's: at heel strike Winter's knee is flexed
/// 3.97 deg and the hip 19.33 deg (the table's first row); the fit lies within its own largest error.
#[test]
fn knee_cam_follows_the_knee_data_flexion_positive() {
    let d = knee_design(&[]).unwrap();
    let knee = knee_trajectories(&d).unwrap();
    let hip = hip_trajectories(&d).unwrap();
    let given = &knee.given;
    assert!((given.hip_deg(0.0) - 3.97).abs() <= given.fit.report.max_error + 1e-9);
    assert!((hip.given.hip_deg(0.0) - 19.33).abs() <= hip.given.fit.report.max_error + 1e-9);
    // Flexion positive: the swing-phase peak of about 65 deg, the straight knee near zero.
    let s = CamSettings::knee(&d).unwrap();
    let cam = synthesize_cam(&s, given).unwrap();
    let flexion: Vec<f64> = cam
        .points
        .iter()
        .map(|p| (p.theta4_rad - s.crank_offset_rad).to_degrees())
        .collect();
    let max = flexion.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let min = flexion.iter().cloned().fold(f64::INFINITY, f64::min);
    assert!(
        (60.0..70.0).contains(&max) && (-2.0..3.0).contains(&min),
        "{min} .. {max}"
    );
}

/// The drive phase turns the knee cam's frame: every sample's pitch and flank points are those of the
/// cam without phase rotated by the phase about the cam centre, its cam angles are larger by it, and
/// nothing else changes (r2, pressure and transmission angles, curvature).
#[test]
fn drive_phase_turns_the_knee_cam_profile() {
    let plain = knee_design(&[]).unwrap();
    let phased = knee_design(&["knee-cam.drive.phase=30 deg"]).unwrap();
    let traj = knee_trajectories(&plain).unwrap();
    let (s0, s1) = (
        CamSettings::knee(&plain).unwrap(),
        CamSettings::knee(&phased).unwrap(),
    );
    let (a, b) = (
        synthesize_cam(&s0, &traj.given).unwrap(),
        synthesize_cam(&s1, &traj.given).unwrap(),
    );
    let (sp, cp) = 30f64.to_radians().sin_cos();
    let turn = |p: [f64; 2]| [cp * p[0] - sp * p[1], sp * p[0] + cp * p[1]];
    let near = |x: [f64; 2], y: [f64; 2]| (x[0] - y[0]).hypot(x[1] - y[1]) < 1e-12;
    for (p, q) in a.points.iter().zip(&b.points) {
        assert!(near(turn(p.pitch_m), q.pitch_m));
        assert!(near(turn(p.inner_flank_m), q.inner_flank_m));
        assert!(near(turn(p.outer_flank_m), q.outer_flank_m));
        assert!((q.cam_angle_rad - p.cam_angle_rad - 30f64.to_radians()).abs() < 1e-12);
        assert_eq!(p.r2_m, q.r2_m);
        assert_eq!(p.pressure_angle_rad, q.pressure_angle_rad);
        assert_eq!(p.transmission_angle_rad, q.transmission_angle_rad);
        assert!((p.pitch_curvature_per_m - q.pitch_curvature_per_m).abs() < 1e-9);
    }
    assert_eq!(
        a.checks.iter().map(|c| c.pass).collect::<Vec<_>>(),
        b.checks.iter().map(|c| c.pass).collect::<Vec<_>>()
    );
}

/// `[knee-cam]` is read by the hip's reader: its linkage keys, `[knee-cam.limits]` defaulting to
/// `[limits]`, and `[knee-cam.drive]`; bad values are refused by their field paths, and a design
/// without the section has no knee cam.
#[test]
fn knee_cam_section_is_read_by_field_path() {
    let d = knee_design(&["limits.pressure-angle-max=25 deg"]).unwrap();
    let k = d.knee_cam.as_ref().unwrap();
    assert!((k.limits.pressure_angle_max_rad - 25f64.to_radians()).abs() < 1e-15);
    assert!((k.geometry.linkage.r4_m - 1.25 * crate::core::units::INCH_M).abs() < 1e-15);
    let own = knee_design(&[
        "limits.pressure-angle-max=25 deg",
        "knee-cam.limits={pressure-angle-max = \"28 deg\"}",
    ])
    .unwrap();
    let own = own.knee_cam.unwrap();
    assert!((own.limits.pressure_angle_max_rad - 28f64.to_radians()).abs() < 1e-15);
    assert!((own.limits.transmission_angle_min_rad - 40f64.to_radians()).abs() < 1e-15);
    for (set, path) in [
        ("knee-cam.r3=-3.5 in", "knee-cam.r3"),
        ("knee-cam.drive.ratio=2", "knee-cam.drive.ratio"),
        ("knee-cam.drive.phase=3 mm", "knee-cam.drive.phase"),
        ("knee-cam.follower=\"x\"", "knee-cam.follower"),
        (
            "knee-cam.limits={flank-curvature-ratio-min = 0.5}",
            "knee-cam.limits.flank-curvature-ratio-min",
        ),
    ] {
        let e = knee_design(&[set]).unwrap_err();
        assert!(
            e.problems.iter().any(|p| p.path == path),
            "{set}: {:?}",
            e.problems
        );
    }
    let hip_only = load_design(&DesignSource::builtin(), &[]).unwrap();
    assert!(hip_only.knee_cam.is_none() && CamSettings::knee(&hip_only).is_none());
    let json = serde_json::to_value(&hip_only).unwrap();
    assert!(json.get("knee_cam").is_none());
}

/// The hip cam of a design with a knee cam is the one the same design gives without it: the knee cam
/// changes no hip figure.
#[test]
fn the_knee_cam_leaves_the_hip_cam_alone() {
    let with = knee_design(&[]).unwrap();
    let mut without = with.clone();
    without.knee_cam = None;
    let traj = hip_trajectories(&with).unwrap();
    let a = run_cam_stage(&CamSettings::from_design(&with), &traj, &Leg::BOTH).unwrap();
    let b = run_cam_stage(&CamSettings::from_design(&without), &traj, &Leg::BOTH).unwrap();
    assert_eq!(
        serde_json::to_string(&a.report("x")).unwrap(),
        serde_json::to_string(&b.report("x")).unwrap()
    );
    assert_eq!(a.legs[0].joint, Joint::Hip);
}
