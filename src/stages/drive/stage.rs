//! The drive stage: a design's cams turned into the strength module's states and input, both legs'
//! strength and drive checks.

use crate::core::legs::{Joint, Leg, LegMap};
use crate::core::loads::{LegLoads, LoadHistory};
use crate::design::Design;
use crate::math::strength::load_path::hip_drive_loads;
use crate::math::strength::{
    check_strength, DriveState, FollowerSpec, FootReleaseInput, HipLinkage, OtherCams, SharedShaft,
    StrengthError, StrengthInput, StrengthReport,
};
use crate::stages::cam::{CamLeg, CamSettings, CamStage};
use serde::Serialize;
use std::collections::BTreeMap;
use std::f64::consts::TAU;

/// The mechanism state of every sample of a leg's cam (conventions: `strength::load_path`), with the
/// linkage's inertia moment at the hip (`SliderCrank::inertia_moment_n_m`; 0 where the loop is at a
/// singularity, which the cam checks report).
pub fn drive_states(cam: &CamLeg, settings: &CamSettings) -> Vec<DriveState> {
    let omega = -TAU / settings.stride_period_s; // the cam turns clockwise, one revolution per stride
    let mut out: Vec<DriveState> = cam
        .points
        .iter()
        .map(|p| DriveState {
            linkage_inertia_moment_n_m: settings
                .linkage
                .inertia_moment_n_m(
                    &settings.link_bars,
                    p.theta4_rad,
                    p.hip_velocity_rad_s,
                    p.hip_acceleration_rad_s2,
                )
                .unwrap_or(0.0),
            stride_fraction: p.stride_fraction,
            time_s: p.time_s,
            r2_m: p.r2_m,
            dr2_dt_m_s: p.follower_time_derivatives[0],
            theta2_rad: settings.linkage.theta2_rad,
            theta3_rad: p.theta3_rad,
            theta4_rad: p.theta4_rad,
            dtheta4_dt_rad_s: p.hip_velocity_rad_s,
            cam_speed_rad_s: omega,
            pitch_curvature_per_m: p.pitch_curvature_per_m,
        })
        .collect();
    // A closed sampling repeats t = 0 at t = 1: one state per phase.
    if out.len() > 1 && out.last().map(|s| s.stride_fraction) == Some(1.0) {
        out.pop();
    }
    out
}

/// The strength module's input for a design's cam of `settings.joint` under `loads` (with the linkage of
/// `settings`, so that an optimizer's candidate is checked with its own crank length and guide offset).
///
/// A knee cam rides on the hip cam's shaft: it has the hip cam's cam and roller materials, follower safety
/// factor and shaft, its roller is the catalog's entry of its own diameter (width from the catalog), and
/// its drive (motor, reducer, gearmotor) is checked with the hip cam's, which carries both cams' torque.
/// The foot release is the hip cam's input only, so that its checks appear once per leg.
pub fn strength_input(d: &Design, settings: &CamSettings, loads: LoadHistory) -> StrengthInput {
    let c = &d.hip_cam;
    let hip = settings.joint == Joint::Hip;
    StrengthInput {
        stride_period_s: d.gait.stride_period_s,
        hip_linkage: HipLinkage {
            crank_length_m: settings.linkage.r4_m,
            guide_offset_m: settings.linkage.guide_offset_m,
        },
        loads,
        cam_material: c.cam_material.clone(),
        follower: FollowerSpec {
            designation: c.follower.clone().filter(|_| hip),
            roller_diameter_m: 2.0 * settings.roller_radius_m,
            roller_width_m: c.roller_width_m.filter(|_| hip),
            roller_material: c.roller_material.clone(),
            safety_factor: c.follower_safety_factor,
            required_life_h: None,
        },
        catalog: d.catalog.clone(),
        shaft: c.shaft.clone(),
        hip_reducer: c.reducer.clone().filter(|_| hip),
        hip_motor: c.motor.clone().filter(|_| hip),
        hip_gearmotor: c.gearmotor.clone().filter(|_| hip),
        foot_release: foot_release_input(d).filter(|_| hip),
        shared_shaft: SharedShaft {
            other_cams: None,
            checks_drive: hip,
        },
    }
}

/// The strength module's input for the design's foot-release drive, if it has one.
pub fn foot_release_input(d: &Design) -> Option<FootReleaseInput> {
    d.foot_release.as_ref().map(|f| FootReleaseInput {
        geometry: f.geometry,
        test_ground_force_n: f.test_ground_force_n,
        wheel_running_torque_peak_n_m: f.wheel_running_torque_peak_n_m,
        release_fraction: f.release_fraction,
        worm: f.worm.clone(),
        motor: f.motor.clone(),
        motor_safety_factor: f.motor_safety_factor,
        worm_overload_safety_factor: f.worm_overload_safety_factor,
        positions: crate::core::tolerance::FOOT_RELEASE_POSITIONS,
    })
}

/// The strength checks of both legs.
#[derive(Debug, Clone, Serialize)]
pub struct DriveStage {
    /// Design name.
    pub design: String,
    /// True when every check of every leg passes.
    pub all_pass: bool,
    /// Per leg.
    pub legs: LegMap<StrengthReport>,
    /// Per leg, the knee cam's checks (a design with a `[knee-cam]`): its follower, contact and shaft
    /// under the knee moment, its drive carried by the hip cam's (left out of the JSON otherwise).
    #[serde(skip_serializing_if = "LegMap::is_empty")]
    pub knee: LegMap<StrengthReport>,
    /// The worm gears (the first leg's report in the JSON's order, the left's; the foot release does not
    /// depend on the leg).
    pub worm_gears: BTreeMap<String, crate::math::strength::WormGearReport>,
    /// For every drive part that fails its checks (or that the design does not name), the smallest
    /// adequate catalog part (module `parts`).
    pub parts: Vec<super::parts::PartChoice>,
    /// Where the loads came from, and what the design's load case says beside them.
    pub loads: LoadReport,
}

/// Where each leg's loads came from, the checks of a stated load case and the notes beside them.
#[derive(Debug, Clone, Default, Serialize)]
pub struct LoadReport {
    /// Per leg: the source of its loads, in words.
    pub sources: LegMap<String>,
    /// Per leg: the source of its knee cam's loads, in words (left out of the JSON without knee cams).
    #[serde(skip_serializing_if = "LegMap::is_empty")]
    pub knee_sources: LegMap<String>,
    /// Checks of the loads themselves (a load case's power against its moment), counted in `all_pass`.
    pub checks: Vec<crate::core::check::Check>,
    /// What the design's load case says beside the loads the checks read.
    pub notes: Vec<String>,
}

impl DriveStage {
    /// The report of one leg.
    pub fn leg(&self, leg: Leg) -> Option<&StrengthReport> {
        self.legs.get(leg)
    }

    /// The strength reports of the cams of `joint`, by leg: the hip cams' or the knee cams'.
    pub fn reports(&self, joint: Joint) -> &LegMap<StrengthReport> {
        match joint {
            Joint::Hip => &self.legs,
            Joint::Knee => &self.knee,
        }
    }
}

/// The cam's bore: the design's shaft diameter when it names one, otherwise the largest of the legs'
/// shaft diameters as the strength checks selected them (the smallest preferred size that passes,
/// `strength::shaft_sizes`; the least diameter when no preferred size does), the knee cams' included:
/// they ride on the same shaft.
pub fn bore_diameter_m(d: &Design, stage: &DriveStage) -> f64 {
    d.hip_cam.shaft.diameter_m.unwrap_or_else(|| {
        stage
            .legs
            .values()
            .chain(stage.knee.values())
            .map(|r| r.shaft.diameter_used_m)
            .fold(0.0, f64::max)
    })
}

/// A design's knee cams and their loads, for the drive checks (`[knee-cam]`).
#[derive(Debug, Clone, Copy)]
pub struct KneeDrive<'a> {
    /// The knee cams.
    pub cams: &'a CamStage,
    /// The knee moments, per leg.
    pub loads: &'a LegLoads,
}

/// Runs the strength checks on every synthesized leg, each under its own loads; with knee cams, each
/// knee cam's too, under its knee moment, and each leg's shaft and drive under the sum of its hip and
/// knee cams' torques (`strength::shared_shaft`).
pub fn run_drive_checks(
    d: &Design,
    cams: &CamStage,
    loads: &LegLoads,
    knee: Option<KneeDrive>,
) -> Result<DriveStage, StrengthError> {
    let mut legs = LegMap::new();
    let mut knees = LegMap::new();
    let mut sources = LegMap::new();
    let mut knee_sources = LegMap::new();
    for cam in &cams.legs {
        let history = loads.of(cam.leg);
        sources.insert(cam.leg, history.source.to_string());
        let mut input = strength_input(d, &cams.settings, history.clone());
        let states = drive_states(cam, &cams.settings);
        let knee_cam = knee.and_then(|k| {
            let c = k.cams.legs.iter().find(|c| c.leg == cam.leg)?;
            Some((k, c))
        });
        if let Some((k, knee_cam)) = knee_cam {
            let knee_history = k.loads.of(cam.leg);
            knee_sources.insert(cam.leg, knee_history.source.to_string());
            let mut knee_input = strength_input(d, &k.cams.settings, knee_history.clone());
            let knee_states = drive_states(knee_cam, &k.cams.settings);
            let on_shaft = |input: &StrengthInput, states: &[DriveState], name: String| {
                hip_drive_loads(states, &input.hip_linkage, &input.loads.moment)
                    .map(|p| OtherCams::from_phases(name, &p, input.loads.moment.is_envelope()))
            };
            let leg = cam.leg.name();
            input.shared_shaft.other_cams = Some(on_shaft(
                &knee_input,
                &knee_states,
                format!("the {leg} knee cam"),
            )?);
            knee_input.shared_shaft.other_cams =
                Some(on_shaft(&input, &states, format!("the {leg} hip cam"))?);
            knees.insert(cam.leg, check_strength(&knee_input, &knee_states)?);
        }
        legs.insert(cam.leg, check_strength(&input, &states)?);
    }
    let worm_gears = legs
        .iter_in(Leg::BY_NAME)
        .next()
        .map(|(_, r)| r.worm_gears.clone())
        .unwrap_or_default();
    let reports: Vec<&StrengthReport> = legs.iter_in(Leg::BY_NAME).map(|(_, r)| r).collect();
    let parts = super::parts::parts_for_report(d, &reports)?;
    catalog_hip_motor(d, &parts, &mut legs);
    let all_pass = legs.values().chain(knees.values()).all(|r| r.all_pass);
    Ok(DriveStage {
        design: d.name.clone(),
        all_pass,
        legs,
        knee: knees,
        worm_gears,
        parts,
        loads: LoadReport {
            sources,
            knee_sources,
            ..LoadReport::default()
        },
    })
}

impl DriveStage {
    /// Adds the checks and notes of the design's load case (`analysis::loads`).
    pub fn with_load_checks(
        mut self,
        checks: Vec<crate::core::check::Check>,
        notes: Vec<String>,
    ) -> Self {
        self.all_pass &= checks.iter().all(|c| c.pass);
        self.loads.checks = checks;
        self.loads.notes = notes;
        self
    }
}

/// Where the design names no hip motor, the checks of the catalog's smallest adequate gearmotor take the
/// place of "not evaluated".
fn catalog_hip_motor(
    d: &Design,
    parts: &[super::parts::PartChoice],
    legs: &mut LegMap<StrengthReport>,
) {
    if d.hip_cam.gearmotor.is_some() || d.hip_cam.motor.is_some() {
        return;
    }
    let Some(g) = parts
        .iter()
        .find(|p| p.role == super::parts::PartRole::HipMotor)
        .and_then(|p| p.smallest_adequate.as_deref())
        .and_then(|n| d.motor_catalog.gearmotor(n))
    else {
        return;
    };
    for r in legs.values_mut() {
        let list = crate::math::strength::hip_motor::check_gearmotor(
            g,
            &r.hip_drive.demand,
            "the design names no hip motor: the motor catalog's smallest adequate gearmotor",
        );
        r.not_evaluated.retain(|n| n.id != "motor.hip");
        r.checks.extend(list.checks);
        r.all_pass = r.checks.iter().all(|c| c.pass);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::{load_design, DesignSource};
    use crate::stages::cam::run_cam_stage;
    use crate::stages::trajectory::hip_trajectories;

    /// Virtual work on the synthesized reference cams under the simulated loads: the cam torque the
    /// strength module computes through the linkage (coupler force, cam normal force, its moment about
    /// O) equals the virtual-work torque M(t) dtheta4/dt / omega of the walking dynamics' hip moment at
    /// every phase, to 1e-9 relative, on both legs; the load case's envelope likewise.
    #[test]
    fn virtual_work_holds_on_the_synthesized_cams() {
        for overrides in [
            vec![],
            vec!["hip-cam.guide-offset=5 mm".parse().unwrap()],
            vec!["load-case.use=override".parse().unwrap()],
        ] {
            let d = load_design(&DesignSource::builtin(), &overrides).unwrap();
            let a = crate::stages::analysis::Analysis::full(&d).unwrap();
            let stage = a.drive.as_ref().unwrap();
            let loads = a.loads.loads().unwrap();
            let cams = a.feasible_cams().unwrap();
            for cam in &cams.legs {
                let r = stage.leg(cam.leg).unwrap();
                let history = loads.of(cam.leg);
                assert_eq!(
                    history.source.is_load_case(),
                    overrides.len() == 1 && d.load_override().is_some()
                );
                let states = drive_states(cam, &cams.settings);
                assert!(r.hip_drive.phases.len() >= 100);
                for (ph, st) in r.hip_drive.phases.iter().zip(&states) {
                    let m = crate::math::strength::load_path::drive_moment_n_m(
                        &history.moment,
                        st.stride_fraction,
                        st.linkage_inertia_moment_n_m,
                    );
                    let virtual_work = m * st.dtheta4_dt_rad_s / st.cam_speed_rad_s;
                    let scale = virtual_work.abs().max(1.0);
                    assert!(
                        (ph.cam_torque_n_m - virtual_work).abs() <= 1e-9 * scale,
                        "{:?} t = {}: {} vs {virtual_work}",
                        cam.leg,
                        ph.stride_fraction,
                        ph.cam_torque_n_m
                    );
                }
                for ph in &r.hip_drive.phases {
                    let scale = ph.hip_power_w.abs().max(1.0);
                    assert!(
                        (ph.cam_power_w - ph.hip_power_w).abs() <= 1e-9 * scale,
                        "t = {}: {} vs {}",
                        ph.stride_fraction,
                        ph.cam_power_w,
                        ph.hip_power_w
                    );
                }
            }
        }
    }

    /// Issue 26: `gaitcam check`'s text called a hip cam's checks "left leg" where the check rows, the
    /// report's table and the re-check (the goldens' `leg`) call them "left"; a knee cam's were "left
    /// knee" in both. One label now, the rows' (`CheckOwner::label`).
    #[test]
    fn the_strength_text_labels_a_cam_as_its_rows_do() {
        let d = load_design(&DesignSource::builtin(), &[]).unwrap();
        let a = crate::stages::analysis::Analysis::full(&d).unwrap();
        let t = crate::render::text::drive::drive_text(a.drive.as_ref().unwrap(), true);
        for leg in Leg::BOTH {
            let label = crate::core::check::CheckOwner::cam(leg, Joint::Hip).label();
            let heading = format!("{label}: strength and drive checks");
            assert!(t.lines().any(|l| l.starts_with(&heading)), "{heading}\n{t}");
        }
        assert!(!t.contains("leg: strength and drive checks"), "{t}");
    }

    /// The closed sampling's repeated t = 1 sample is dropped.
    #[test]
    fn one_state_per_phase() {
        let d = load_design(&DesignSource::builtin(), &[]).unwrap();
        let s = CamSettings::from_design(&d);
        let cams = run_cam_stage(&s, &hip_trajectories(&d).unwrap(), &[Leg::Right]).unwrap();
        let states = drive_states(&cams.legs[0], &s);
        assert_eq!(states.len(), 100);
        assert!(states.iter().all(|x| x.stride_fraction < 1.0));
    }
}
