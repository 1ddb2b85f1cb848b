//! The tolerance study on the built-in design: zero tolerances, one tolerance against the linearized
//! loop, reproducibility over seeds and thread counts, and the corners bounding the samples.

use super::as_built::{loop_sensitivity_rad_per_m, AsBuilt, Feature, FEATURES};
use super::study::{tolerance_study, ToleranceSettings, ToleranceStudy};
use crate::core::legs::Leg;
use crate::design::{load_design, Design, DesignSource, Override, TOLERANCE_KEYS};
use crate::stages::analysis::{Analysis, Scope};

/// The built-in design with `[tolerances]` set: (key, value with unit), every other key at 0 mm when
/// `others_zero`.
fn design_with(set: &[(&str, &str)], others_zero: bool) -> Design {
    let mut overrides: Vec<Override> = Vec::new();
    if others_zero {
        for (key, _) in TOLERANCE_KEYS {
            overrides.push(format!("tolerances.{key}=0 mm").parse().unwrap());
        }
    }
    for (key, value) in set {
        overrides.push(format!("tolerances.{key}={value}").parse().unwrap());
    }
    load_design(&DesignSource::builtin(), &overrides).unwrap()
}

fn study(design: &Design, samples: usize, seed: u64) -> ToleranceStudy {
    let a = Analysis::of(design, &Scope::cams(&Leg::BOTH)).unwrap();
    let cams = a.cams.as_ref().unwrap();
    let settings = ToleranceSettings {
        samples,
        seed,
        leg: design.gait.data_leg,
    };
    tolerance_study(
        design,
        &a.trajectories,
        [cams.leg(Leg::Right).unwrap(), cams.leg(Leg::Left).unwrap()],
        &settings,
    )
    .unwrap()
}

#[test]
fn zero_tolerances_give_zero_error_exactly() {
    let d = design_with(&[], true);
    let s = study(&d, 50, 3);
    assert_eq!(s.solved_samples, 50);
    for r in &s.sample_rows {
        let f = r.figures.as_ref().unwrap();
        assert_eq!(f.hip_error_peak_rad, 0.0);
        assert_eq!(f.backlash_rad, 0.0);
        assert_eq!(f.step_length_m, s.nominal.step_length_m);
    }
    assert_eq!(s.hip_error_peak_deg.max, 0.0);
    assert_eq!(s.step_length_error_m.max, 0.0);
    assert_eq!(s.step_length_error_m.min, 0.0);
    assert_eq!(s.worst_case.corners, 1);
    assert_eq!(s.worst_case.hip_error_peak_deg, 0.0);
    for b in &s.band {
        assert_eq!(b.hip_max_deg, b.hip_nominal_deg);
        assert_eq!(b.hip_min_deg, b.hip_nominal_deg);
    }
    assert!(s.sensitivity.iter().all(|r| r.contribution_deg == 0.0));
}

/// One link length toleranced by 10 um: each sample's peak error is |delta r4| times the linearized
/// loop's peak sensitivity, to 1e-3 relative (the second-order term is about delta / r4 = 1.5e-4 of
/// the first).
#[test]
fn one_link_tolerance_matches_the_linearized_loop() {
    let d = design_with(&[("r4", "0.01 mm")], true);
    let s = study(&d, 200, 11);
    let r4 = s
        .sensitivity
        .iter()
        .find(|r| r.feature == Feature::R4)
        .unwrap();
    assert_eq!(r4.rank, 1);
    let per_m = r4.peak_deg_per_mm.to_radians() * 1e3;
    for r in &s.sample_rows {
        let dev = r.draws.leg(s.leg)[Feature::R4 as usize];
        let f = r.figures.as_ref().unwrap();
        let linear = dev.abs() * per_m;
        assert!(
            (f.hip_error_peak_rad - linear).abs() <= 1e-3 * linear,
            "sample {}: {} rad vs linear {linear} rad",
            r.index,
            f.hip_error_peak_rad
        );
    }
}

/// The closed form of the linearized loop against central differences of the exact model, every
/// feature, at every stride fraction: 1e-6 relative to the peak.
#[test]
fn linearized_loop_matches_finite_differences_for_every_feature() {
    let d = design_with(&[], false);
    let s = study(&d, 1, 1);
    for r in &s.sensitivity {
        let rel =
            (r.finite_difference_peak_deg_per_mm - r.peak_deg_per_mm).abs() / r.peak_deg_per_mm;
        assert!(rel < 1e-6, "{:?}: {rel:e}", r.feature);
    }
    // And pointwise, at a pose, for one feature, by hand: d theta4 / d r3 = 1 / (r4 sin(theta3 - theta4)).
    let link = d.hip_cam.linkage();
    let a = Analysis::of(&d, &Scope::cams(&[Leg::Right])).unwrap();
    let cam = a.cams.as_ref().unwrap().leg(Leg::Right).unwrap();
    let lc = super::LegCam {
        profile: crate::study::cam_leg_profile(cam).unwrap(),
        design_offset_m: link.guide_offset_m,
        branch: crate::math::kinematics::design_crank_branch(&link, cam.points[0].theta4_rad)
            .unwrap(),
        newton: crate::math::kinematics::NewtonSettings::default(),
    };
    let pose = lc
        .pose(&AsBuilt::new(&link, &[0.0; FEATURES]), 0.3)
        .unwrap();
    let by_hand = 1.0 / (link.r4_m * (pose.theta3_rad - pose.theta4_rad).sin());
    assert_eq!(
        loop_sensitivity_rad_per_m(&link, &pose, Feature::R3),
        by_hand
    );
}

#[test]
fn same_seed_same_bytes_and_any_thread_count_the_same_result() {
    let d = design_with(&[], false);
    let in_pool = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| study(&d, 300, 42))
    };
    let one = in_pool(1);
    let two = in_pool(2);
    assert_eq!(one, two);
    let json = |s: &ToleranceStudy| serde_json::to_string(s).unwrap();
    assert_eq!(json(&one), json(&in_pool(3)));
    assert_eq!(
        crate::render::text::tolerance::tolerance_csv(&one),
        crate::render::text::tolerance::tolerance_csv(&two)
    );
    assert_ne!(json(&one), json(&study(&d, 300, 43)));
}

/// Uniform deviations inside the box: the corners' envelope holds every sample at every stride
/// fraction, and the worst corner's peak is above every sample's.
#[test]
fn worst_case_corners_bound_the_monte_carlo() {
    let d = design_with(&[], false);
    let s = study(&d, 2000, 5);
    assert_eq!(s.worst_case.corners, 1 << FEATURES);
    assert!(s.hip_error_peak_deg.max <= s.worst_case.hip_error_peak_deg);
    for b in &s.band {
        assert!(b.hip_max_deg <= b.hip_corner_max_deg, "{b:?}");
        assert!(b.hip_min_deg >= b.hip_corner_min_deg, "{b:?}");
    }
    assert!(s.step_length_m.max <= s.worst_case.step_length_max_m);
    assert!(s.step_length_m.min >= s.worst_case.step_length_min_m);
    assert!(s.pressure_angle_peak_deg.max <= s.worst_case.pressure_angle_peak_deg);
    assert!(s.backlash_deg.max <= s.worst_case.backlash_deg);
    // The first-order worst case agrees with the corners to 1 % (the response is nearly linear).
    let lin = s.worst_case.linear_hip_error_peak_deg;
    assert!((lin - s.worst_case.hip_error_peak_deg).abs() < 0.01 * lin);
}
