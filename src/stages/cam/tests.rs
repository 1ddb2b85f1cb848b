//! Cam synthesis against independent computations: finite differences of the pitch curve's geometry,
//! distances measured on a densely sampled curve, and the closed form.

use super::*;
use crate::core::legs::Leg;
use crate::design::Design;
use crate::design::{load_design, DesignSource};
use crate::stages::trajectory::hip_trajectories;
use nalgebra::Vector2;
use std::f64::consts::TAU;

fn design(name: &str, overrides: &[&str]) -> Design {
    let text = match name {
        "thesis" => include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/designs/thesis_foot_release.toml"
        )),
        _ => include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/designs/reference_exact.toml"
        )),
    };
    let src = DesignSource {
        name: format!("{name}.toml"),
        base_dir: ".".into(),
        text: text.into(),
    };
    let o: Vec<_> = overrides.iter().map(|s| s.parse().unwrap()).collect();
    load_design(&src, &o).unwrap()
}

fn v(p: [f64; 2]) -> Vector2<f64> {
    Vector2::new(p[0], p[1])
}

/// The pressure angle from the formula equals the angle between the follower's direction of motion and
/// the pitch curve's normal, both measured on the curve itself: the tangent by central differences of
/// pitch points, the guide direction rotated into the cam frame.
#[test]
fn pressure_angle_matches_the_pitch_curve_geometry() {
    for (name, offset) in [("exact", "0 mm"), ("exact", "6 mm"), ("thesis", "-4 mm")] {
        let d = design(name, &[&format!("hip-cam.guide-offset={offset}")]);
        let s = CamSettings::from_design(&d);
        let traj = hip_trajectories(&d).unwrap();
        let cam = synthesize_cam(&s, &traj.given).unwrap();
        let h = 1e-6;
        let theta2 = s.linkage.theta2_rad;
        for p in cam.points.iter().step_by(7) {
            let t = p.stride_fraction;
            let a = v(point_at(&s, &traj.given, t + h).unwrap().pitch_m);
            let b = v(point_at(&s, &traj.given, t - h).unwrap().pitch_m);
            let tangent = a - b;
            let angle = theta2 + TAU * t;
            let (u, n) = (
                Vector2::new(angle.cos(), angle.sin()),
                Vector2::new(-angle.sin(), angle.cos()),
            );
            let alpha_geometry = tangent.dot(&u).atan2(tangent.dot(&n));
            assert!(
                (alpha_geometry - p.pressure_angle_rad).abs() < 1e-7,
                "{name}, e = {offset}, t = {t}: {alpha_geometry} vs {}",
                p.pressure_angle_rad
            );
        }
    }
}

/// Each flank point lies exactly one roller radius from the pitch curve, measured against a polyline of
/// 20000 exact pitch points, and its offset is normal to the curve.
#[test]
fn flanks_stay_one_roller_radius_from_the_pitch_curve() {
    let d = design("exact", &[]);
    let s = CamSettings::from_design(&d);
    let traj = hip_trajectories(&d).unwrap();
    let cam = synthesize_cam(&s, &traj.opposite).unwrap();
    let dense: Vec<Vector2<f64>> = (0..20000)
        .map(|i| {
            v(point_at(&s, &traj.opposite, i as f64 / 20000.0)
                .unwrap()
                .pitch_m)
        })
        .collect();
    let dist = |q: Vector2<f64>| {
        (0..dense.len())
            .map(|i| {
                let (a, b) = (dense[i], dense[(i + 1) % dense.len()]);
                let ab = b - a;
                let k = ((q - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
                (a + ab * k - q).norm()
            })
            .fold(f64::INFINITY, f64::min)
    };
    let rho_f = s.roller_radius_m;
    for p in cam.points.iter().step_by(11) {
        for flank in [p.inner_flank_m, p.outer_flank_m] {
            let e = (dist(v(flank)) - rho_f).abs();
            assert!(e < 1e-8, "t = {}: distance off by {e} m", p.stride_fraction);
            // Normal to the curve: the offset is perpendicular to the central-difference tangent.
            let t = p.stride_fraction;
            let tangent = v(point_at(&s, &traj.opposite, t + 1e-6).unwrap().pitch_m)
                - v(point_at(&s, &traj.opposite, t - 1e-6).unwrap().pitch_m);
            let offset = v(flank) - v(p.pitch_m);
            assert!((offset.norm() - rho_f).abs() < 1e-15);
            assert!(offset.dot(&tangent).abs() / tangent.norm() < 1e-9);
        }
    }
}

/// The analytic curvature equals the curvature of the circle through three nearby pitch points.
#[test]
fn curvature_matches_three_point_circles() {
    let d = design("thesis", &[]);
    let s = CamSettings::from_design(&d);
    let traj = hip_trajectories(&d).unwrap();
    let cam = synthesize_cam(&s, &traj.given).unwrap();
    let h = 1e-4;
    for p in cam.points.iter().step_by(5) {
        let t = p.stride_fraction;
        let (a, b, c) = (
            v(point_at(&s, &traj.given, t - h).unwrap().pitch_m),
            v(p.pitch_m),
            v(point_at(&s, &traj.given, t + h).unwrap().pitch_m),
        );
        let cross = (b - a)[0] * (c - a)[1] - (b - a)[1] * (c - a)[0];
        let kappa = 2.0 * cross / ((b - a).norm() * (c - b).norm() * (c - a).norm());
        assert!(
            (kappa - p.pitch_curvature_per_m).abs() < 1e-5 * p.pitch_curvature_per_m.abs().max(1.0),
            "t = {t}: {kappa} vs {}",
            p.pitch_curvature_per_m
        );
    }
}

/// Follower velocity, acceleration and jerk against central differences of r2 in time.
#[test]
fn follower_motion_matches_finite_differences() {
    let d = design("exact", &[]);
    let s = CamSettings::from_design(&d);
    let traj = hip_trajectories(&d).unwrap();
    let period = s.stride_period_s;
    let r2 = |t: f64| point_at(&s, &traj.given, t).unwrap().r2_m;
    let vel = |t: f64| {
        point_at(&s, &traj.given, t)
            .unwrap()
            .follower_time_derivatives
    };
    let h = 1e-4; // stride fraction
    for i in 0..20 {
        let t = i as f64 / 20.0;
        let fd_v = (r2(t + h) - r2(t - h)) / (2.0 * h * period);
        let fd_a = (vel(t + h)[0] - vel(t - h)[0]) / (2.0 * h * period);
        let fd_j = (vel(t + h)[1] - vel(t - h)[1]) / (2.0 * h * period);
        let [v0, a0, j0] = vel(t);
        assert!((fd_v - v0).abs() < 1e-6, "v at {t}");
        assert!(
            (fd_a - a0).abs() < 1e-4 * a0.abs().max(1.0),
            "a at {t}: {fd_a} vs {a0}"
        );
        assert!(
            (fd_j - j0).abs() < 1e-4 * j0.abs().max(1.0),
            "j at {t}: {fd_j} vs {j0}"
        );
    }
}

/// Newton at every sample agrees with the closed form of the design's branch.
#[test]
fn newton_agrees_with_the_closed_form_at_every_sample() {
    let d = design("thesis", &[]);
    let s = CamSettings::from_design(&d);
    let traj = hip_trajectories(&d).unwrap();
    let cam = synthesize_cam(&s, &traj.given).unwrap();
    for p in &cam.points {
        let exact = s.linkage.closed_form(p.theta4_rad).unwrap();
        assert!(
            (p.r2_m - exact.r2_m).abs() < 1e-12,
            "t = {}",
            p.stride_fraction
        );
    }
}

/// With an exact half-stride phase shift the left cam is the right cam turned by half a revolution.
#[test]
fn exact_opposite_leg_gives_one_profile_turned_half() {
    let d = design("exact", &[]);
    let s = CamSettings::from_design(&d);
    let traj = hip_trajectories(&d).unwrap();
    let stage = run_cam_stage(&s, &traj, &Leg::BOTH).unwrap();
    let c = stage.comparison.unwrap();
    assert!(
        c.same_profile_turned_half && c.max_difference_m < 1e-12,
        "{c:?}"
    );
    // The study's 25-of-51 shift is 25/51 of a stride: its two cams differ.
    let d = design("thesis", &[]);
    let stage = run_cam_stage(
        &CamSettings::from_design(&d),
        &hip_trajectories(&d).unwrap(),
        &Leg::BOTH,
    )
    .unwrap();
    assert!(!stage.comparison.unwrap().same_profile_turned_half);
}

/// A roller larger than the convex radius of curvature undercuts the inner flank: reported with its
/// location, and the flank crosses itself.
#[test]
fn an_oversized_roller_undercuts_and_is_reported() {
    let d = design("exact", &["hip-cam.roller-diameter=2 in"]);
    let s = CamSettings::from_design(&d);
    let traj = hip_trajectories(&d).unwrap();
    let cam = synthesize_cam(&s, &traj.given).unwrap();
    let failed: Vec<&str> = cam
        .checks
        .iter()
        .filter(|c| !c.pass)
        .map(|c| c.id.as_str())
        .collect();
    assert!(failed.contains(&"undercut.inner"), "{failed:?}");
    assert!(failed.contains(&"pitch_curvature.convex"), "{failed:?}");
    assert!(cam.flank_defects.iter().any(|d| matches!(
        d,
        FlankDefect::Undercut {
            flank: checks::Flank::Inner,
            ..
        }
    )));
    assert!(cam
        .flank_defects
        .iter()
        .any(|d| matches!(d, FlankDefect::SelfIntersection { .. })));
}

/// Impossible geometry and Newton failure are outcomes with their diagnostics.
#[test]
fn infeasible_designs_say_why() {
    let d = design("thesis", &["hip-cam.r3=1 in"]);
    let traj = hip_trajectories(&d).unwrap();
    let e = synthesize_cam(&CamSettings::from_design(&d), &traj.given).unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("no assembly") && msg.contains("stride fraction 0.0000"),
        "{msg}"
    );
    let d = design("thesis", &["solver.max-iterations=1"]);
    let e = synthesize_cam(&CamSettings::from_design(&d), &traj.given).unwrap_err();
    assert!(e.to_string().to_lowercase().contains("converge"), "{e}");
}

/// Issue 25 item 5: the transmission angle's limit is a band, and the thesis design breaks its lower
/// end (35.45 deg against 40): the worst point marked is the minimum, not the largest |y| among the
/// violating samples (which was 39.79 deg, the violating sample nearest the limit).
#[test]
fn the_transmission_angle_chart_marks_the_minimum() {
    let d = design("thesis", &[]);
    let s = CamSettings::from_design(&d);
    let lower = s.limits.transmission_angle_min_rad.to_degrees();
    let traj = hip_trajectories(&d).unwrap();
    for leg in [Leg::Left, Leg::Right] {
        let cam = synthesize_cam(&s, traj.leg(leg)).unwrap();
        let charts = crate::render::charts::cam::cam_charts("t", &s, &cam, 0.62).unwrap();
        let ta = &charts
            .iter()
            .find(|(n, _)| *n == format!("cam_transmission_angle_{}.svg", leg.name()))
            .unwrap()
            .1;
        let min = cam
            .points
            .iter()
            .map(|p| p.transmission_angle_rad.to_degrees())
            .fold(f64::INFINITY, f64::min);
        assert!(min < lower, "{min} (the test needs a violation)");
        assert!(
            ta.contains(&format!("minimum {min:.2} deg at")),
            "{} leg: {min:.2}",
            leg.name()
        );
        assert!(ta.contains(&format!("below the {lower:.0} deg limit")));
        assert!(!ta.contains("peak "));
    }
}

/// The worst point against each kind of limit: a lower limit's is the minimum, an upper limit's the
/// maximum, a band's whichever end is broken farther, a magnitude's the largest |y|.
#[test]
fn the_worst_point_is_taken_against_each_limit() {
    use crate::render::charts::cam::{worst_point, Limit};
    let curve = [
        (0.0, 35.0),
        (1.0, 39.0),
        (2.0, 90.0),
        (3.0, 150.0),
        (4.0, 141.0),
    ];
    let y = |limit| worst_point(&curve, limit).unwrap().1;
    assert_eq!(y(Limit::Band(40.0, f64::INFINITY)), 35.0);
    assert_eq!(y(Limit::Band(f64::NEG_INFINITY, 140.0)), 150.0);
    // 5 below 40 against 10 above 140: the upper end is broken farther.
    assert_eq!(y(Limit::Band(40.0, 140.0)), 150.0);
    assert_eq!(y(Limit::Band(40.0, 160.0)), 35.0);
    // Within the band, the point nearest an end (150 is 10 from 160; 35 is 5 from 30).
    assert_eq!(y(Limit::Band(30.0, 160.0)), 35.0);
    let signed = [(0.0, 10.0), (1.0, -34.0), (2.0, 31.0)];
    assert_eq!(
        worst_point(&signed, Limit::Magnitude(30.0)).unwrap().1,
        -34.0
    );
    assert_eq!(worst_point(&[], Limit::Magnitude(30.0)), None);
}

/// Issue 11 item 15: the limits in the warning colour, the stretch beyond them and its peak marked, and
/// each leg's own heel strike and toe-off on the angle charts; a chart within its limits has no
/// violation series.
#[test]
fn angle_charts_mark_the_violation_its_peak_and_the_gait_events() {
    let d = design("thesis", &[]);
    let s = CamSettings::from_design(&d);
    let traj = hip_trajectories(&d).unwrap();
    let cam = synthesize_cam(&s, traj.leg(Leg::Right)).unwrap();
    let charts = crate::render::charts::cam::cam_charts("t", &s, &cam, 0.62).unwrap();
    let svg = |name: &str| {
        charts
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, svg)| svg.clone())
            .unwrap()
    };
    let pa = svg("cam_pressure_angle_right.svg");
    let warning = format!(
        "stroke=\"#{:02X}{:02X}{:02X}\"",
        crate::io::plot::WARNING.0,
        crate::io::plot::WARNING.1,
        crate::io::plot::WARNING.2
    );
    assert!(pa.contains(&warning));
    assert!(pa.contains("beyond the limit"));
    let peak = cam
        .points
        .iter()
        .map(|p| p.pressure_angle_rad.to_degrees())
        .fold(0.0, |a: f64, b| if b.abs() > a.abs() { b } else { a });
    assert!(
        pa.contains(&format!("largest |value| {peak:.2} deg")),
        "{peak}"
    );
    // The right leg strikes at 26/51 of the stride, toes off 62 % later.
    assert!(pa.contains("right heel strike (183.6 deg from t = 0; cam angle 93.6 deg)"));
    assert!(pa.contains("right toe-off (46.7 deg from t = 0)"));
    assert!(svg("cam_transmission_angle_right.svg").contains("beyond the limit"));
    // Loosened limits: nothing beyond them.
    let loose = design("thesis", &["limits.pressure-angle-max=\"60 deg\""]);
    let s = CamSettings::from_design(&loose);
    let cam = synthesize_cam(&s, hip_trajectories(&loose).unwrap().leg(Leg::Right)).unwrap();
    let charts = crate::render::charts::cam::cam_charts("t", &s, &cam, 0.62).unwrap();
    let pa = &charts
        .iter()
        .find(|(n, _)| n == "cam_pressure_angle_right.svg")
        .unwrap()
        .1;
    assert!(!pa.contains("beyond the limit"));
}
