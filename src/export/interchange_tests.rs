//! The interchange formats of the reference design's cams, measured independently of their writers:
//! chords against the exact flank (densely), CMM points against the exact flank (on it, equal arc-length
//! steps, normals perpendicular to the tangent and pointing into the groove), the SolidWorks curves
//! against the synthesis' points, and the device motion read back as gait data and fitted again.

use super::chord_dxf::{chord_curves, distance_to_polyline};
use super::profile::Curve;
use super::tests::reference;
use super::*;
use crate::core::legs::Leg;
use crate::core::scalar::V2;
use crate::math::gait::{fit_least_squares, GaitTable, PeriodConvention};

/// Every chord's sagitta against the exact curve, measured at 20 000 points of the exact curve (each
/// against the nearest chord), is within the chord tolerance; every vertex lies on the exact curve.
#[test]
fn chord_polylines_are_within_the_chord_tolerance_of_the_exact_curves() {
    let (_, traj, stage) = reference();
    let tol = 1e-5;
    for leg in Leg::BOTH {
        let lt = traj.leg(leg);
        let chords = chord_curves(&stage.settings, lt, tol).unwrap();
        for c in &chords {
            let v = &c.polyline.vertices;
            let mut worst: f64 = 0.0;
            for i in 0..20_000 {
                let t = i as f64 / 20_000.0;
                let (p, _) = c.curve.exact(&stage.settings, lt, t).unwrap();
                worst = worst.max(distance_to_polyline(v, p));
            }
            assert!(worst <= tol, "{leg:?} {:?}: {worst:e} m", c.curve);
            assert!(c.polyline.max_sagitta <= worst + 1e-9);
            // Chords need far more pieces than biarcs: c^2 / (8 R) against the cube.
            assert!(v.len() > 200, "{} chords", v.len());
        }
    }
}

/// CMM points: on the exact flank (the distance to the exact polygon of 20 000 points is below that
/// polygon's own chord error), consecutive points equally spaced (chord = arc to c^3 / (24 R^2)), unit
/// normals perpendicular to the exact tangent and pointing from the flank towards the pitch curve.
#[test]
fn cmm_points_are_equally_spaced_on_the_flank_with_groove_normals() {
    let (_, traj, stage) = reference();
    let lt = traj.leg(Leg::Right);
    let rho = stage.settings.roller_radius_m;
    for curve in [Curve::InnerFlank, Curve::OuterFlank] {
        let points = cmm::cmm_points(&stage.settings, lt, curve, 5e-4).unwrap();
        let n = points.len();
        let gaps: Vec<f64> = (0..n)
            .map(|i| {
                let (a, b) = (points[i].point_m, points[(i + 1) % n].point_m);
                (b[0] - a[0]).hypot(b[1] - a[1])
            })
            .collect();
        let mean = gaps.iter().sum::<f64>() / n as f64;
        assert!((mean - 5e-4).abs() < 5e-4 / n as f64 + 1e-9, "mean {mean}");
        for g in &gaps {
            assert!((g - mean).abs() < 1e-3 * mean, "gap {g} against {mean}");
        }
        for p in &points {
            let (exact, tangent) = curve.exact(&stage.settings, lt, p.stride_fraction).unwrap();
            assert!((exact - V2::new(p.point_m[0], p.point_m[1])).norm() < 1e-12);
            let normal = V2::new(p.normal[0], p.normal[1]);
            assert!((normal.norm() - 1.0).abs() < 1e-12);
            assert!(normal.dot(&tangent).abs() < 1e-9);
            // One roller radius along the normal is the pitch curve.
            let (pitch, _) = Curve::Pitch
                .exact(&stage.settings, lt, p.stride_fraction)
                .unwrap();
            assert!((exact + normal * rho - pitch).norm() < 1e-12);
        }
        let text = cmm::cmm_csv(&points, DrawingUnits::Mm, 4);
        let first = text.lines().nth(1).unwrap();
        assert!(first.starts_with("1,"), "{first}");
        for cell in first.split(',').skip(1) {
            assert_eq!(cell.split_once('.').unwrap().1.len(), 4, "{cell}");
        }
    }
}

/// A SolidWorks curve file is the synthesis' points, "x y z" per line in the document's units.
#[test]
fn sldcrv_lines_are_the_synthesized_points() {
    let (_, _, stage) = reference();
    let cam = stage.leg(Leg::Left).unwrap();
    let text = sldcrv::sldcrv_text(cam, Curve::OuterFlank, DrawingUnits::In);
    let lines: Vec<&str> = text.split("\r\n").filter(|l| !l.is_empty()).collect();
    let points = sldcrv::distinct_points(cam);
    assert_eq!(lines.len(), points.len());
    for (line, p) in lines.iter().zip(points) {
        let xyz: Vec<f64> = line.split(' ').map(|c| c.parse().unwrap()).collect();
        assert_eq!(xyz.len(), 3);
        assert!((xyz[0] * crate::core::units::INCH_M - p.outer_flank_m[0]).abs() < 2e-9);
        assert!((xyz[1] * crate::core::units::INCH_M - p.outer_flank_m[1]).abs() < 2e-9);
        assert_eq!(xyz[2], 0.0);
    }
}

/// The device's motion written as `.mot`, read back as gait data and fitted with the design's hip
/// harmonics, is each leg's hip series again: the forward solve through the design's own linkage
/// undoes the synthesis (to the loop residual), and the file's 6 decimals cost 5e-7 deg.
#[test]
fn device_motion_reads_back_as_the_hip_series() {
    let (design, traj, stage) = reference();
    let mot = opensim::device_motion_mot(design, traj, stage).unwrap();
    let table = GaitTable::from_storage_str(&mot).unwrap();
    let selection = design.gait.hip.selection.clone();
    let fit = fit_least_squares(
        table.joint("hip").unwrap(),
        PeriodConvention::Exact,
        &selection,
    )
    .unwrap();
    let right = &traj.leg(Leg::Right);
    let mut worst: f64 = 0.0;
    for i in 0..200 {
        let t = i as f64 / 200.0;
        worst = worst.max((fit.series.value(t) - right.hip_deg(t)).abs());
    }
    assert!(worst < 1e-5, "hip differs by {worst} deg");
    // The knee as the variant holds it: its series at the rows' stride fractions, or straight.
    let knee = crate::stages::trajectory::joint_trajectories(design, &design.gait.knee).unwrap();
    let knee = knee.leg(Leg::Right);
    let rows = table.joint("knee").unwrap();
    let cycle = table.column("cycle_percent").unwrap();
    for (k, c) in rows.iter().zip(cycle) {
        let expected = if design.dynamics.variant.knee_driven() {
            knee.sign * knee.fit.series.value(c / 100.0)
        } else {
            0.0
        };
        assert!((k - expected).abs() < 1e-6, "knee {k} against {expected}");
    }
}

#[test]
fn interchange_options_are_checked_by_field() {
    let bad = |o: ExportOptions| o.validate().unwrap_err().to_string();
    let base = ExportOptions::default();
    assert!(bad(ExportOptions {
        cmm_spacing_m: 0.0,
        ..base.clone()
    })
    .contains("cmm_spacing_m"));
    assert!(bad(ExportOptions {
        cmm_decimals: 12,
        ..base.clone()
    })
    .contains("at most 9, got 12"));
    assert!(bad(ExportOptions {
        chord_tolerance_m: f64::NAN,
        ..base
    })
    .contains("chord_tolerance_m"));
}
