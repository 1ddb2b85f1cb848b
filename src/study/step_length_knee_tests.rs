//! The step-length study with the knee (issue 17, item 3): the knee-flexed step length against forward
//! kinematics written out here, its reduction to the knee-locked formula, the knee curves of an unchanged
//! and a changed knee linkage against the knee fit and the loop closed by hand, and the hip part of a
//! knee design's study against the same design without its knee cam.

use super::*;
use crate::design::{load_design, DesignSource};
use crate::stages::analysis::{Analysis, Scope};

/// The forward solve of an unchanged linkage returns the fit to this, in radians (issue 17).
const ROUND_TRIP_RAD: f64 = 1e-9;

fn knee_design() -> Design {
    let src = DesignSource {
        name: "knee_release.toml".into(),
        base_dir: ".".into(),
        text: include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/designs/knee_release.toml"
        ))
        .into(),
    };
    load_design(&src, &[]).unwrap()
}

/// The study of `design` with its analysis' hip and knee cams.
fn study(design: &Design, settings: &StepLengthSettings) -> StepLengthStudy {
    let a = Analysis::of(design, &Scope::cams(&Leg::BOTH)).unwrap();
    let hip_settings = CamSettings::from_design(design);
    let hip = JointCams::of(&hip_settings, &a.trajectories, a.cams.as_ref().unwrap()).unwrap();
    let knee = a
        .knee
        .as_ref()
        .map(|k| JointCams::of(&k.settings, &k.trajectories, k.cams.as_ref().unwrap()).unwrap());
    step_length_study(design, hip, knee, settings).unwrap()
}

/// The sole point's forward position written out: the thigh vector R(hip) (0, -l_t) and the shank's
/// R(hip - knee) (0, -(L - l_t)) (walking model: x forward, a segment at 0 pointing down).
fn sole_x_by_vectors(leg_m: f64, thigh_m: f64, hip: f64, knee: f64) -> f64 {
    let down = |angle: f64, length: f64| {
        let (s, c) = angle.sin_cos();
        // R(angle) (0, -length) = (length sin, -length cos).
        [c * 0.0 + s * length, s * 0.0 - c * length]
    };
    let thigh = down(hip, thigh_m);
    let shank = down(hip - knee, leg_m - thigh_m);
    thigh[0] + shank[0]
}

/// The knee-flexed raw step length of a variant by [`sole_x_by_vectors`] from the angles the study
/// reports at t = 0: the leading leg's at its heel strike, the trailing leg's first sample.
fn flexed_by_vectors(s: &StepLengthStudy, v: &StepLengthVariant) -> f64 {
    let k = s.knee.as_ref().unwrap();
    let kv = v.knee.as_ref().unwrap();
    let x = |hip: f64, knee: f64| {
        sole_x_by_vectors(
            s.leg_length_m,
            k.thigh_length_m,
            hip.to_radians(),
            knee.to_radians(),
        )
    };
    x(
        v.legs[0].figures.hip_at_heel_strike_deg,
        kv.legs[0].figures.hip_at_heel_strike_deg,
    ) - x(v.legs[1].curve[0].hip_deg, kv.legs[1].curve[0].hip_deg)
}

#[test]
fn knee_flexed_step_length_is_the_sole_points_distance() {
    let (leg, thigh) = (0.93, 0.3835);
    for (lead, trail) in [
        ((0.33, 0.07), (-0.12, 0.6)),
        ((0.1, 1.1), (-0.3, 0.0)),
        ((-0.05, 0.2), (0.25, 0.35)),
    ] {
        let want = sole_x_by_vectors(leg, thigh, lead.0, lead.1)
            - sole_x_by_vectors(leg, thigh, trail.0, trail.1);
        let got = knee_flexed_step_length_m(leg, thigh, lead, trail);
        assert!((got - want).abs() < 1e-15, "{got} vs {want}");
        let by_points = sole_point_x_m(leg, thigh, lead.0, lead.1)
            - sole_point_x_m(leg, thigh, trail.0, trail.1);
        assert!((got - by_points).abs() < 1e-15);
    }
    // A flexed leading knee pulls its sole back: shorter step than the locked leg's.
    let locked = kinematic_step_length_m(leg, 0.33, -0.12);
    assert!(knee_flexed_step_length_m(leg, thigh, (0.33, 0.2), (-0.12, 0.0)) < locked);
}

/// With both knees straight the knee-flexed step length is the knee-locked one, L (sin h_l - sin h_t),
/// to the last bit, for any thigh length.
#[test]
fn straight_knees_reduce_to_the_knee_locked_step_length() {
    for (leg, thigh, lead, trail) in [
        (0.93, 0.3835, 0.3372, -0.1271),
        (0.84, 0.42, 0.2, 0.2),
        (1.0, 0.0, -0.4, 0.1),
        (0.93, 0.93, 0.5, -0.5),
    ] {
        assert_eq!(
            knee_flexed_step_length_m(leg, thigh, (lead, 0.0), (trail, 0.0)),
            kinematic_step_length_m(leg, lead, trail),
            "L {leg}, thigh {thigh}"
        );
    }
}

/// The knee design's study of the hip's r4: the knee linkage kept, so every variant's knees are the knee
/// fit (forward solve of the design's knee cam to 1e-9 rad), the thigh is the walking model's, and
/// the knee-flexed step length is the formula's on the reported angles; with the knees taken straight
/// it is the knee-locked step length.
#[test]
fn unchanged_knee_linkage_reproduces_the_knee_fit() {
    let d = knee_design();
    let s = study(
        &d,
        &StepLengthSettings::new(StudyVariable::R4, vec![-0.002, 0.0, 0.002]),
    );
    let k = s.knee.as_ref().unwrap();
    assert_eq!(k.changed_joint, Joint::Hip);
    let body = hanavan_body(d.dynamics.body_mass_kg, d.dynamics.stature_m).unwrap();
    assert_eq!(k.thigh_length_m, body.thigh.length_m);
    // 15.1 in at the table's 1.755 m stature (data/hanavan_50th_percentile_male.csv).
    assert!(
        (k.thigh_length_m - 15.1 * crate::core::units::INCH_M * d.dynamics.stature_m / 1.755).abs()
            < 1e-12
    );
    assert_eq!(k.below_knee_length_m, s.leg_length_m - k.thigh_length_m);
    let knee = knee_trajectories_of(&d);
    for v in &s.variants {
        let kv = v.knee.as_ref().unwrap();
        assert!(kv.solved && v.solved);
        assert_eq!(kv.legs.len(), 2);
        for l in &kv.legs {
            assert!(
                l.max_deviation_from_design_rad < ROUND_TRIP_RAD,
                "{:?}",
                l.leg
            );
            let traj = knee.leg(l.leg);
            for p in &l.curve {
                // Against the knee fit evaluated directly (degrees), not the study's own design column.
                let fit_deg = traj.sign * traj.fit.series.value(p.stride_fraction);
                assert!((p.hip_deg - fit_deg).abs() < ROUND_TRIP_RAD.to_degrees());
            }
        }
        // The knee-flexed step length from the angles the study reports at t = 0.
        let want = flexed_by_vectors(&s, v);
        let got = kv.step_length_knee_flexed_raw_m.unwrap();
        assert!((got - want).abs() < 1e-12, "{got} vs {want}");
        // Straight knees: the knee-locked step length of the same hips.
        let (lead, trail) = (&v.legs[0], &v.legs[1]);
        let straight = knee_flexed_step_length_m(
            s.leg_length_m,
            k.thigh_length_m,
            (lead.figures.hip_at_heel_strike_deg.to_radians(), 0.0),
            (trail.curve[0].hip_deg.to_radians(), 0.0),
        );
        assert!((straight - v.step_length_raw_m.unwrap()).abs() < 1e-12);
    }
    // At the data leg's heel strike the trailing knee is flexed 14 deg (Winter's knee half a stride
    // after heel strike, pre-swing) and the leading one 3 deg: the trailing sole lies farther back than
    // a locked leg's, so the knee-flexed step is the longer.
    let (kl, kt) = (
        k.design_legs[0].figures.hip_at_heel_strike_deg,
        knee.leg(k.design_legs[1].leg).hip_deg(0.0),
    );
    assert!(kl < 5.0 && kt > 10.0, "{kl} {kt}");
    assert!(
        k.design_step_length_knee_flexed_m > s.design_step_length_m,
        "{} vs {}",
        k.design_step_length_knee_flexed_m,
        s.design_step_length_m
    );
}

fn knee_trajectories_of(d: &Design) -> crate::stages::trajectory::JointTrajectories {
    crate::stages::trajectory::knee_trajectories(d).unwrap()
}

/// A changed knee crank r4: the hips are the design's (their linkage kept), the knee curves move, each
/// sample closes the knee loop by hand (|B - A| = r3 with A on the guide at the cam's r2 and B on the
/// changed crank), and the knee-flexed step length follows the new knee angles.
#[test]
fn changed_knee_crank_moves_the_knee_curve_and_the_step_length() {
    let d = knee_design();
    let offsets = vec![-0.002, 0.0, 0.002];
    let mut settings = StepLengthSettings::new(StudyVariable::R4, offsets.clone());
    settings.joint = Joint::Knee;
    let s = study(&d, &settings);
    let k = s.knee.as_ref().unwrap();
    assert_eq!(k.changed_joint, Joint::Knee);
    assert_eq!(s.variable_description, "knee crank length");
    assert_eq!(
        StudyVariable::HipY.description_for(Joint::Knee),
        "knee pivot y"
    );
    assert_eq!(
        StudyVariable::R4.description_for(Joint::Hip),
        StudyVariable::R4.description()
    );
    let knee_settings = CamSettings::knee(&d).unwrap();
    assert_eq!(s.design_value_m, knee_settings.linkage.r4_m);
    let knee_cams =
        crate::stages::cam::run_cam_stage(&knee_settings, &knee_trajectories_of(&d), &Leg::BOTH)
            .unwrap();
    let zero = &s.variants[1];
    let flexed = |v: &StepLengthVariant| {
        v.knee
            .as_ref()
            .unwrap()
            .step_length_knee_flexed_raw_m
            .unwrap()
    };
    assert!((flexed(zero) - k.design_step_length_knee_flexed_m).abs() < 1e-9);
    for (v, offset) in s.variants.iter().zip(&offsets) {
        assert!(v.solved, "{v:?}");
        // The hip linkage is kept: the hips are the design's and the knee-locked step length too.
        assert_eq!(v.linkage, CamSettings::from_design(&d).linkage);
        assert!((v.step_length_raw_m.unwrap() - s.design_step_length_m).abs() < 1e-9);
        let kv = v.knee.as_ref().unwrap();
        assert!((kv.linkage.r4_m - knee_settings.linkage.r4_m - offset).abs() < 1e-15);
        assert_eq!(v.value_m, kv.linkage.r4_m);
        let l = &kv.linkage;
        for knee_leg in &kv.legs {
            let cam = knee_cams.leg(knee_leg.leg).unwrap();
            for (p, c) in knee_leg.curve.iter().zip(&cam.points).step_by(17) {
                let theta4 = p.hip_deg.to_radians() + knee_settings.crank_offset_rad;
                let a = [c.r2_m * l.theta2_rad.cos(), c.r2_m * l.theta2_rad.sin()];
                let b = [
                    l.r1_m * l.theta1_rad.cos() + l.r4_m * theta4.cos(),
                    l.r1_m * l.theta1_rad.sin() + l.r4_m * theta4.sin(),
                ];
                let coupler = (b[0] - a[0]).hypot(b[1] - a[1]);
                assert!((coupler - l.r3_m).abs() < 1e-9, "{coupler} vs {}", l.r3_m);
            }
            if *offset != 0.0 {
                assert!(
                    knee_leg.max_deviation_from_design_rad > 1e-3,
                    "the knee curve moves"
                );
            }
        }
        // The knee-flexed step length from the reported angles, by the vectors above.
        let want = flexed_by_vectors(&s, v);
        assert!((flexed(v) - want).abs() < 1e-12);
    }
    assert!(
        (flexed(&s.variants[0]) - flexed(&s.variants[2])).abs() > 1e-4,
        "a 4 mm change of the knee crank changes the step"
    );
}

/// The hip part of a knee design's study is the study of the same design without its knee cam, to the
/// byte: the knee only adds.
#[test]
fn the_knee_leaves_the_hip_study_alone() {
    let with = knee_design();
    let mut without = with.clone();
    without.knee_cam = None;
    let settings = StepLengthSettings::new(StudyVariable::R3, vec![-0.003, 0.003]);
    let a = study(&with, &settings);
    let b = study(&without, &settings);
    assert!(a.knee.is_some() && b.knee.is_none());
    let mut hip_only = a.clone();
    hip_only.knee = None;
    for v in &mut hip_only.variants {
        v.knee = None;
    }
    assert_eq!(
        serde_json::to_string(&hip_only).unwrap(),
        serde_json::to_string(&b).unwrap()
    );
    // The knee's JSON says knee, never hip.
    let json = serde_json::to_value(&a).unwrap();
    let knee = json["variants"][0]["knee"].to_string();
    assert!(knee.contains("knee_range_deg") && knee.contains("aligned_knee_at_toe_off_deg"));
    assert!(!knee.contains("hip_"), "{knee}");
    let mut knee_only = settings.clone();
    knee_only.joint = Joint::Knee;
    let a = Analysis::of(&without, &Scope::cams(&Leg::BOTH)).unwrap();
    let hs = CamSettings::from_design(&without);
    let hip = JointCams::of(&hs, &a.trajectories, a.cams.as_ref().unwrap()).unwrap();
    assert_eq!(
        step_length_study(&without, hip, None, &knee_only).unwrap_err(),
        StudyError::NoKneeCam
    );
}
