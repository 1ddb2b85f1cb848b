//! The knee cam's optimization (`OptimizeSpec::joint` = knee, `gaitcam optimize --joint knee`): the one
//! optimizer on the knee cam's problem, checked against the knee cam's own synthesis, trajectories and
//! strength checks.

use super::*;
use crate::core::legs::{Joint, Leg};
use crate::design::DesignVariable;
use crate::stages::analysis::Analysis;
use crate::stages::cam::knee_tests::{forward_solve_error_rad, knee_design};
use crate::stages::cam::stride_fractions;
use crate::stages::cam::{run_cam_stage, CamSettings};
use crate::stages::trajectory::knee_trajectories;
use serde::Serialize;
use std::sync::Arc;

fn quiet() -> Arc<dyn Fn(Progress) + Send + Sync> {
    Arc::new(|_| {})
}

fn json<T: Serialize>(v: &T) -> String {
    serde_json::to_string(v).unwrap()
}

/// The knee problem is the knee cam's: its settings are `CamSettings::knee`'s, its samples are the knee
/// trajectories' jets at the knee cam's own stride fractions, bit for bit, under each leg's knee moment;
/// its bounds are the default rule about the knee cam's lengths, and its least r2 is the knee cams'
/// shaft radius + hub wall + knee roller radius + clearance (their strength checks).
#[test]
fn the_knee_problem_reads_the_knee_cam_its_trajectories_and_its_checks() {
    let d = knee_design(&[]).unwrap();
    let a = Analysis::full(&d).unwrap();
    let spec = OptimizeSpec::for_joint(&d, Joint::Knee).unwrap();
    assert_eq!(spec.joint, Joint::Knee);
    let knee = CamSettings::knee(&d).unwrap();
    let k = &d.knee_cam.as_ref().unwrap().geometry;
    assert_eq!(spec.variables.len(), 3, "the default r1, r3, r4");
    for b in &spec.variables {
        let v = match b.variable {
            DesignVariable::R1 => k.linkage.r1_m,
            DesignVariable::R3 => k.linkage.r3_m,
            DesignVariable::R4 => k.linkage.r4_m,
            other => panic!("unexpected variable {other:?}"),
        };
        assert_eq!((b.lower, b.upper), (0.6 * v, 1.6 * v), "{:?}", b.variable);
    }
    let (limits, notes) = limits_of(&d, &a, Joint::Knee);
    assert!(
        notes.iter().any(|n| n.contains("knee moment from")),
        "{notes:?}"
    );
    let drive = a.drive.as_ref().unwrap();
    let r2 = limits::least_r2_by_hand(&d, drive.knee.values(), k.roller_diameter_m);
    let least = limits.r2_min_m.unwrap();
    assert!((least - r2).abs() < 1e-15, "{least} vs {r2}");
    let knee_loads = a.knee.as_ref().unwrap().loads.as_ref().unwrap();
    let hip_loads = a.loads.loads().unwrap();
    for leg in Leg::BOTH {
        let h = knee_loads.of(leg);
        let name = leg.name();
        assert_eq!(json(&limits.moments[leg]), json(&h.moment), "{name}");
        assert!(h.moment.peak_n_m() != hip_loads.of(leg).moment.peak_n_m());
    }
    let traj = joint::trajectories(&a, Joint::Knee).unwrap();
    let (p, _) = build_problem(&d, &spec, &limits, traj).unwrap();
    assert_eq!(json(&p.base), json(&knee));
    let fit = knee_trajectories(&d).unwrap();
    let ts: Vec<f64> = stride_fractions(&knee)
        .into_iter()
        .filter(|&t| t < 1.0)
        .collect();
    assert_eq!(p.samples.legs.len(), 2);
    for (ls, leg) in p.samples.legs.iter().zip([Leg::Right, Leg::Left]) {
        assert_eq!(ls.leg, leg);
        let got: Vec<f64> = ls.points.iter().map(|pt| pt.t).collect();
        assert_eq!(got, ts);
        for pt in &ls.points {
            assert_eq!(pt.hip_rad, fit.leg(leg).theta4(pt.t), "{leg:?} at {}", pt.t);
        }
    }
    // The hip's problem is untouched by the knee cam.
    let hip = OptimizeSpec::for_joint(&d, Joint::Hip).unwrap();
    assert_eq!(json(&hip), json(&OptimizeSpec::from_design(&d)));
}

/// The knee optimum is a KKT point that satisfies every knee constraint, and the Newton synthesis of the
/// optimized knee cam (an independent path: not the optimizer's closed form) passes every kinematic
/// check, keeps r2 above the least r2 and, through the forward solve, gives back the knee fit to 1e-9
/// rad. The written design changes `[knee-cam]` alone: its hip cam's settings are the starting design's,
/// bit for bit, its knee cam's are the optimum's (to the file's rounding), and its re-check runs the knee
/// cams' rows.
#[test]
fn the_knee_optimum_meets_every_knee_constraint_at_a_kkt_point() {
    let d = knee_design(&[]).unwrap();
    let a = Analysis::full(&d).unwrap();
    let spec = OptimizeSpec::for_joint(&d, Joint::Knee).unwrap();
    let (limits, _) = limits_of(&d, &a, Joint::Knee);
    let traj = joint::trajectories(&a, Joint::Knee).unwrap();
    let o = optimize(&d, traj, &spec, &limits, quiet()).unwrap();
    assert!(matches!(o.result, Status::Optimal), "{:?}", o.result);
    assert!(o.kkt_stationarity < 1e-6, "{}", o.kkt_stationarity);
    assert!(o.kkt_infeasibility < 1e-8, "{}", o.kkt_infeasibility);
    assert!(o.kkt_complementarity < 1e-6, "{}", o.kkt_complementarity);
    assert!(o.optimum.feasible);
    assert!(o.optimum.constraints.iter().all(|c| c.satisfied));
    for g in [
        Group::PressureAngle,
        Group::LeastRadius,
        Group::ContactStress,
    ] {
        assert!(
            o.optimum.constraints.iter().any(|c| c.group == g),
            "{g:?} is a constraint"
        );
    }
    assert_eq!(o.settings.joint, Joint::Knee);
    if o.start.feasible {
        assert!(o.optimum.objective_scaled <= o.start.objective_scaled + 1e-12);
    }
    let worst = forward_solve_error_rad(&o.settings, traj, true);
    assert!(worst < 1e-9, "worst {worst:e} rad");
    let stage = run_cam_stage(&o.settings, traj, &Leg::BOTH).unwrap();
    for cam in &stage.legs {
        assert!(cam.r2_min_m >= limits.r2_min_m.unwrap(), "{:?}", cam.leg);
    }

    let optimized = roller::optimize_design(&d, &a, &spec, quiet()).unwrap();
    assert_eq!(json(&optimized.outcome.settings), json(&o.settings));
    assert!(optimized.notes.iter().any(|n| n == roller::HIP_CAMS_KEPT));
    assert!(!optimized.notes.iter().any(|n| n == roller::KNEE_CAMS_KEPT));
    let source = crate::design::DesignSource {
        name: "knee_release.toml".into(),
        base_dir: ".".into(),
        text: include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/designs/knee_release.toml"
        ))
        .into(),
    };
    let (text, full) = recheck::write_and_recheck(&d, &a, &source, &[], &optimized).unwrap();
    let written = crate::design::load_design(
        &crate::design::DesignSource {
            text,
            ..source.clone()
        },
        &[],
    )
    .unwrap();
    assert_eq!(
        json(&CamSettings::from_design(&written)),
        json(&CamSettings::from_design(&d))
    );
    let w = CamSettings::knee(&written).unwrap();
    for b in &spec.variables {
        let (got, want) = (b.variable.get(&w), b.variable.get(&o.settings));
        assert!((got - want).abs() <= 1e-9 * want.abs(), "{:?}", b.variable);
    }
    // The re-check ran every check of both cams; a failure it reports is a check of either.
    let rows = Analysis::full(&written).unwrap().checks();
    let left_knee = crate::core::check::CheckOwner::cam(Leg::Left, Joint::Knee);
    assert!(rows.iter().any(|r| r.key.owner == left_knee));
    assert_eq!(full.passes, rows.iter().all(|r| r.check.pass));
}

/// A design without a `[knee-cam]` has no knee problem: the specification and the optimizer say so by
/// name, never fall back to the hip cam.
#[test]
fn a_hip_only_design_has_no_knee_problem() {
    let d = crate::design::load_design(&crate::design::DesignSource::builtin(), &[]).unwrap();
    let e = OptimizeSpec::for_joint(&d, Joint::Knee).unwrap_err();
    assert!(e.to_string().contains("[knee-cam]"), "{e}");
    let a = Analysis::full(&d).unwrap();
    let mut spec = OptimizeSpec::from_design(&d);
    spec.joint = Joint::Knee;
    let e = roller::optimize_design(&d, &a, &spec, quiet()).unwrap_err();
    assert!(e.to_string().contains("[knee-cam]"), "{e}");
    assert!(joint::trajectories(&a, Joint::Knee).is_err());
}

/// Bounds the file gives (`[optimize.bounds]`) are the hip cam's absolute values: they bound the hip
/// cam's r1, while the knee cam's r1 keeps the default rule about its own length, and the knee
/// optimization's notes name the bounds it did not apply.
#[test]
fn given_bounds_bound_the_hip_cam_alone() {
    let d = knee_design(&[r#"optimize.bounds.r1=["5 in", "9 in"]"#]).unwrap();
    let inch = crate::core::units::INCH_M;
    let r1 = |s: &OptimizeSpec| {
        let b = s
            .variables
            .iter()
            .find(|b| b.variable == DesignVariable::R1)
            .unwrap();
        (b.lower, b.upper)
    };
    let hip = OptimizeSpec::for_joint(&d, Joint::Hip).unwrap();
    let (lo, hi) = r1(&hip);
    assert!((lo - 5.0 * inch).abs() < 1e-15 && (hi - 9.0 * inch).abs() < 1e-15);
    let knee = OptimizeSpec::for_joint(&d, Joint::Knee).unwrap();
    let k = d.knee_cam.as_ref().unwrap().geometry.linkage.r1_m;
    assert_eq!(r1(&knee), (0.6 * k, 1.6 * k));
    assert_eq!(OptimizeSpec::hip_bounds_given(&d), vec![DesignVariable::R1]);
    let a = Analysis::full(&d).unwrap();
    let o = roller::optimize_design(&d, &a, &knee, quiet()).unwrap();
    assert!(
        o.notes
            .iter()
            .any(|n| n.starts_with("[optimize.bounds] of r1 are the hip cam's")),
        "{:?}",
        o.notes
    );
    let plain = knee_design(&[]).unwrap();
    assert!(OptimizeSpec::hip_bounds_given(&plain).is_empty());
}
