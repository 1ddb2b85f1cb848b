//! The knee cams' strength and drive checks (`[knee-cam]`): the knee follower's force against virtual
//! work and the engine's knee power, the shared shaft against the sum of both joints' powers, the load
//! case's knee moment, and the hip's checks with and without the knee cam.

use super::*;
use crate::core::legs::{Joint, Leg};
use crate::design::Design;
use crate::design::{load_design, DesignSource};
use crate::math::strength::load_path::{drive_moment_n_m, normal_force_magnitude_n};
use crate::stages::analysis::Analysis;

fn design(text: &str, overrides: &[&str]) -> Result<Design, crate::design::DesignError> {
    let src = DesignSource {
        name: "knee_release.toml".into(),
        base_dir: ".".into(),
        text: text.into(),
    };
    let o: Vec<_> = overrides.iter().map(|s| s.parse().unwrap()).collect();
    load_design(&src, &o)
}

const KNEE_RELEASE: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/designs/knee_release.toml"
));
const FOOT_KNEE_RELEASE: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/designs/foot_knee_release.toml"
));

/// Massless links: the moment at each joint is the leg's alone, so the powers compare exactly.
const MASSLESS: [&str; 4] = [
    "hip-cam.links.density=0 kg/m^3",
    "hip-cam.links.follower-mass=0 kg",
    "knee-cam.links.density=0 kg/m^3",
    "knee-cam.links.follower-mass=0 kg",
];

/// Virtual work on the knee cams of the knee-release design under the walk's knee moments, both legs, at
/// every phase, to 1e-9 relative: (1) the power the cam's normal force delivers to the follower along the
/// guide, N cos(alpha) dr2/dt (the roller moves along the guide; the normal is perpendicular to its
/// motion relative to the cam), equals the knee's M dtheta4/dt; (2) the cam torque's power T omega equals
/// it too. Then, independently of the cam: M dtheta4/dt with the knee cam's own trajectory equals the
/// walking engine's knee power at its samples of the last stride (the knee moment's sign and the legs'
/// order agree with the engine's), to 1e-6 relative.
#[test]
fn the_knee_follower_force_does_the_knee_moments_work() {
    let d = design(KNEE_RELEASE, &[]).unwrap();
    let a = Analysis::full(&d).unwrap();
    let knee = a.knee.as_ref().unwrap();
    let cams = knee.cams.as_ref().unwrap();
    let loads = knee.loads.as_ref().unwrap();
    let stage = a.drive.as_ref().unwrap();
    assert_eq!(stage.knee.len(), 2);
    for cam in &cams.legs {
        let r = &stage.knee[cam.leg];
        let history = loads.of(cam.leg);
        assert_eq!(history.source.joint(), Joint::Knee);
        let states = drive_states(cam, &cams.settings);
        assert_eq!(r.hip_drive.phases.len(), states.len());
        let mut largest = 0.0f64;
        for (ph, st) in r.hip_drive.phases.iter().zip(&states) {
            let m = drive_moment_n_m(
                &history.moment,
                st.stride_fraction,
                st.linkage_inertia_moment_n_m,
            );
            let knee_power = m * st.dtheta4_dt_rad_s;
            let scale = knee_power.abs().max(1.0);
            let follower_power = ph.normal_force_n * ph.pressure_angle_rad.cos() * st.dr2_dt_m_s;
            assert!(
                (follower_power - knee_power).abs() <= 1e-9 * scale,
                "{:?} t = {}: {follower_power} vs {knee_power}",
                cam.leg,
                st.stride_fraction
            );
            let cam_power = ph.cam_torque_n_m * st.cam_speed_rad_s;
            assert!((cam_power - knee_power).abs() <= 1e-9 * scale);
            largest = largest.max(ph.normal_force_n.abs());
        }
        assert_eq!(r.hip_drive.normal_force_peak_n.value, largest);
        assert!(largest > 1000.0, "{largest}");
    }
    // The knee moment's power on the knee cam's trajectory is the engine's knee power.
    let walk = a.loads.walk().unwrap();
    let period = d.gait.stride_period_s;
    let from = (walk.settings.strides - 1) as f64 * period;
    for (l, leg) in walk.model.leg_order.into_iter().enumerate() {
        let traj = knee.trajectories.leg(leg);
        let moment = &loads.of(leg).moment;
        let mut compared = 0;
        for s in walk
            .samples
            .iter()
            .filter(|s| s.t_s >= from - 1e-9 && s.t_s < from + period - 1e-9)
        {
            let t = (s.t_s - from) / period;
            let power = moment.moment_at_n_m(t) * traj.theta4(t)[1] / period;
            let engine = s.legs[l].powers_w[1];
            assert!(
                (power - engine).abs() <= 1e-6 * engine.abs().max(1.0),
                "{} t = {t}: {power} vs {engine}",
                leg.name()
            );
            compared += 1;
        }
        assert!(compared >= 500);
    }
}

/// The knee cam turns on its leg's hip cam shaft: at every phase the shaft's torque the hip cam's checks
/// read is the sum of both joints' virtual-work torques, (M_hip dtheta_hip/dt + M_knee dtheta_knee/dt) /
/// omega, computed from the loads and the trajectories alone (no linkage), to 1e-9 relative; the drive's
/// demand and the shaft's torsion see its peak; the knee cam's report says its drive is the hip cam's.
#[test]
fn the_shared_shaft_carries_both_cams_torques() {
    let d = design(KNEE_RELEASE, &MASSLESS).unwrap();
    let a = Analysis::full(&d).unwrap();
    let stage = a.drive.as_ref().unwrap();
    let knee = a.knee.as_ref().unwrap();
    let period = d.gait.stride_period_s;
    let omega = -std::f64::consts::TAU / period;
    for leg in Leg::BOTH {
        let hip = stage.leg(leg).unwrap();
        let (m_hip, m_knee) = (
            &a.loads.loads().unwrap().of(leg).moment,
            &knee.loads.as_ref().unwrap().of(leg).moment,
        );
        let mut peak = 0.0f64;
        let mut peak_power = 0.0f64;
        for ph in &hip.hip_drive.phases {
            let t = ph.stride_fraction;
            let power = m_hip.moment_at_n_m(t) * a.trajectories.leg(leg).theta4(t)[1] / period
                + m_knee.moment_at_n_m(t) * knee.trajectories.leg(leg).theta4(t)[1] / period;
            peak = peak.max((power / omega).abs());
            peak_power = peak_power.max(power.abs());
        }
        let shared = hip.hip_drive.shared_shaft.as_ref().unwrap();
        assert!(shared.drive_checked_here);
        let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * y.abs().max(1.0);
        assert!(
            close(shared.shaft_torque_peak_n_m.value, peak),
            "{leg:?}: {} vs {peak}",
            shared.shaft_torque_peak_n_m.value
        );
        assert!(close(shared.shaft_power_peak_w.value, peak_power));
        assert!(close(hip.hip_drive.demand.torque_peak_n_m, peak));
        assert!(close(hip.shaft.torque_peak_n_m, peak));
        // More than either cam alone.
        assert!(peak > hip.hip_drive.cam_torque_peak_n_m.value);
        let k = &stage.knee[leg];
        let ks = k.hip_drive.shared_shaft.as_ref().unwrap();
        assert!(!ks.drive_checked_here);
        assert!(close(ks.shaft_torque_peak_n_m.value, peak));
        // The knee cam's checks hold no drive part of their own (no motor, no foot release).
        assert!(k.checks.iter().all(|c| !c.id.starts_with("motor.")
            && !c.id.starts_with("worm.")
            && !c.id.starts_with("foot_release")));
        assert!(k.not_evaluated.iter().all(|n| !n.id.starts_with("motor.")));
    }
}

/// Without its `[knee-cam]` the knee-release design's hip checks that do not read the shaft's torque
/// (follower, both flanks' contact) keep their values, its shaft carries less torque, and its drive
/// stage holds no knee report; the hip-only built-in design has no shared shaft.
#[test]
fn the_knee_cam_changes_only_the_hips_shaft_and_drive() {
    let start = KNEE_RELEASE.find("\n[knee-cam]\n").unwrap();
    let end = KNEE_RELEASE.find("\n[limits]\n").unwrap();
    let hip_only = format!("{}{}", &KNEE_RELEASE[..start], &KNEE_RELEASE[end..]);
    let with = Analysis::full(&design(KNEE_RELEASE, &[]).unwrap()).unwrap();
    let without = Analysis::full(&design(&hip_only, &[]).unwrap()).unwrap();
    let (w, wo) = (
        with.drive.as_ref().unwrap(),
        without.drive.as_ref().unwrap(),
    );
    assert!(wo.knee.is_empty() && w.knee.len() == 2);
    for leg in Leg::BOTH {
        let (a, b) = (w.leg(leg).unwrap(), wo.leg(leg).unwrap());
        assert!(b.hip_drive.shared_shaft.is_none());
        let own = |id: &str| id.starts_with("follower.") || id.starts_with("contact.");
        let mut compared = 0;
        for c in b.checks.iter().filter(|c| own(&c.id)) {
            let other = a.checks.iter().find(|x| x.id == c.id).unwrap();
            assert_eq!((c.value, c.limit), (other.value, other.limit), "{}", c.id);
            compared += 1;
        }
        assert!(compared >= 4, "{compared}");
        assert_eq!(a.hip_drive.phases, b.hip_drive.phases);
        assert!(a.shaft.torque_peak_n_m > b.shaft.torque_peak_n_m);
        assert_eq!(
            b.shaft.torque_peak_n_m,
            b.hip_drive.cam_torque_peak_n_m.value
        );
    }
    let builtin = Analysis::full(&load_design(&DesignSource::builtin(), &[]).unwrap()).unwrap();
    let b = builtin.drive.as_ref().unwrap();
    assert!(b.knee.is_empty() && b.loads.knee_sources.is_empty());
    assert!(b.legs.values().all(|r| r.hip_drive.shared_shaft.is_none()));
}

/// A load case that overrides the walk must state the knee's moment (`load-case.knee-moment-peak`, named
/// in the error); with it, the knee cams read it as an envelope, say it is assumed, and their follower
/// force is the closed form |M| |cos(theta3 - theta2)| / (r4 |sin(theta3 - theta4)| cos(alpha)) at its
/// largest over the phases (massless links).
#[test]
fn an_overriding_load_case_states_the_knee_moment() {
    let e = design(FOOT_KNEE_RELEASE, &["load-case.use=override"]).unwrap_err();
    assert!(e.to_string().contains("load-case.knee-moment-peak"), "{e}");
    let mut o = vec![
        "load-case.use=override",
        "load-case.knee-moment-peak=40 N*m",
    ];
    o.extend(MASSLESS);
    let d = design(FOOT_KNEE_RELEASE, &o).unwrap();
    let a = Analysis::full(&d).unwrap();
    let stage = a.drive.as_ref().unwrap();
    let knee = a.knee.as_ref().unwrap();
    let cams = knee.cams.as_ref().unwrap();
    for cam in &cams.legs {
        let r = &stage.knee[cam.leg];
        assert!(stage.loads.knee_sources[cam.leg].contains("assumed"));
        assert_eq!(r.hip_drive.hip_moment_peak_n_m, 40.0);
        let states = drive_states(cam, &cams.settings);
        let closed_form = states
            .iter()
            .zip(&r.hip_drive.phases)
            .map(|(s, ph)| {
                normal_force_magnitude_n(
                    40.0,
                    cams.settings.linkage.r4_m,
                    s.theta2_rad,
                    s.theta3_rad,
                    s.theta4_rad,
                    ph.pressure_angle_rad,
                )
            })
            .fold(0.0, f64::max);
        let got = r.hip_drive.normal_force_peak_n.value;
        assert!(
            (got - closed_form).abs() <= 1e-9 * closed_form,
            "{got} vs {closed_form}"
        );
    }
    // The load case's knee moment without a knee cam has nothing to load.
    let e = load_design(
        &DesignSource::builtin(),
        &["load-case.knee-moment-peak=40 N*m".parse().unwrap()],
    )
    .unwrap_err();
    assert!(e.to_string().contains("load-case.knee-moment-peak"), "{e}");
}

/// A load case kept to compare states its knee moment beside the walk's: a note, no check reads it.
#[test]
fn a_compared_knee_moment_is_noted_against_the_walks() {
    let d = design(FOOT_KNEE_RELEASE, &["load-case.knee-moment-peak=40 N*m"]).unwrap();
    let a = Analysis::full(&d).unwrap();
    let peak = a
        .knee
        .as_ref()
        .and_then(|k| k.loads.as_ref())
        .unwrap()
        .iter()
        .map(|(_, h)| h.moment.peak_n_m())
        .fold(0.0, f64::max);
    assert!(peak > 40.0);
    let note = format!("stated against simulated: peak knee moment 40.0 vs {peak:.1} N*m");
    assert!(a.load_notes.contains(&note), "{:?}", a.load_notes);
    let stage = a.drive.as_ref().unwrap();
    assert!(stage.loads.notes.contains(&note));
    assert!(stage
        .knee
        .values()
        .all(|r| r.hip_drive.hip_moment_peak_n_m <= peak));
    assert!(stage
        .loads
        .knee_sources
        .values()
        .all(|s| s.contains("walking dynamics")));
}
