//! One analysis of a design, computed once and passed down: its trajectories, its loads, its cams (or
//! why they cannot be made) and the strength and drive checks of both legs.
//!
//! Every command that needs more than the design reads an [`Analysis`]: `gaitcam run` (the pipeline),
//! `cam`, `check`, `export`, the step-length and forward studies, the optimizer's starting point (its
//! strength limits, its roller selection, its drive parts) and the optimizer's re-check, which compares
//! the optimized design's checks with the starting design's. Each stage has one implementation with its
//! own inputs (`trajectory::hip_trajectories`, `cam::run_cam_stage`, `drive::run_drive_checks`); this
//! module only runs them in data-flow order, once:
//!
//! ```text
//! Design --hip_trajectories--> HipTrajectories
//! HipTrajectories + CamSettings --run_cam_stage--> CamStage | Infeasible (an outcome, not an error)
//! Design --LoadStage::of--> the PGO's walk and its LegLoads (or the load-case override, or "does not walk")
//! LoadStage --knee_loads--> the knee moments of a design's knee cams (KneeCams.loads)
//! Design + CamStage + LegLoads [+ KneeDrive] --run_drive_checks--> DriveStage (per leg: Strength report;
//!                                             per knee cam: its report, the shaft carrying both torques)
//! ```

pub mod knee;
pub mod loads;

pub use knee::KneeCams;
pub use loads::LoadStage;

use crate::core::check::Check;
use crate::core::legs::Joint;
use crate::core::legs::Leg;
use crate::design::Design;
use crate::stages::cam::{run_cam_stage, CamSettings, CamStage, Infeasible};
use crate::stages::drive::{run_drive_checks, DriveStage, KneeDrive};
use crate::stages::trajectory::{hip_trajectories, HipTrajectories};

/// How much of the chain to run: which legs' cams, and whether to run the strength checks after them.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Scope {
    /// The legs whose cams are synthesized, in this order.
    pub legs: Vec<Leg>,
    /// Run the strength and drive checks on the cams (when they can be made).
    pub strength: bool,
    /// With the strength checks, run the load case's own checks too (its stated power against its
    /// moment on the trajectory): no change of the cams alters them.
    pub load_case: bool,
}

impl Scope {
    /// Both legs, every check: what `run`, `check`, `export` and the optimizer need.
    pub fn full() -> Self {
        Scope {
            legs: Leg::BOTH.to_vec(),
            strength: true,
            load_case: true,
        }
    }

    /// Both legs and their strength and drive checks, without the load case's own checks: the
    /// analysis of a design that differs from an analysed one only in its cams (the optimizer's limits
    /// for a candidate roller).
    pub fn cams_and_strength() -> Self {
        Scope {
            load_case: false,
            ..Self::full()
        }
    }

    /// The cams of `legs` and their kinematic checks only (`gaitcam cam --leg`).
    pub fn cams(legs: &[Leg]) -> Self {
        Scope {
            legs: legs.to_vec(),
            strength: false,
            load_case: false,
        }
    }
}

/// Why an analysis could not be made: bad input (exit 2), never a failing check or an infeasible design.
#[derive(Debug, thiserror::Error)]
pub enum AnalysisError {
    /// The gait data could not be fitted.
    #[error(transparent)]
    Gait(#[from] crate::math::gait::GaitError),
    /// The strength checks could not run (bad input).
    #[error(transparent)]
    Strength(#[from] crate::math::strength::StrengthError),
    /// The walking model could not be built (bad input).
    #[error("walking dynamics: {0}")]
    Dynamics(#[from] crate::math::dynamics::DynamicsError),
}

/// One design analysed: every stage's result, computed once.
#[derive(Debug, Clone)]
pub struct Analysis {
    /// The design's name.
    pub design_name: String,
    /// Both legs' hip trajectories.
    pub trajectories: HipTrajectories,
    /// The loads the strength checks read, and the walk they came from (not run without strength
    /// checks).
    pub loads: LoadStage,
    /// What the design's load case says beside the loads the checks read (consistency, comparison).
    pub load_notes: Vec<String>,
    /// The cam settings of the design (linkage, roller, sampling, limits).
    pub cam_settings: CamSettings,
    /// The cams of the scope's legs, or why they cannot be made.
    pub cams: Result<CamStage, Infeasible>,
    /// The knee cams of the scope's legs, when the design has a `[knee-cam]`.
    pub knee: Option<KneeCams>,
    /// The strength and drive checks, when the scope asks for them and the cams could be made.
    pub drive: Option<DriveStage>,
}

/// One row of every check of an analysis: (leg, "kinematic" or "strength", the check).
pub type CheckRow = (String, &'static str, Check);

impl Analysis {
    /// Analyses `design` as far as `scope` says.
    pub fn of(design: &Design, scope: &Scope) -> Result<Self, AnalysisError> {
        let trajectories = hip_trajectories(design)?;
        let loads = if scope.strength {
            LoadStage::of(design, &trajectories)?
        } else {
            LoadStage::NotRun
        };
        Self::with_loads(design, scope, trajectories, loads)
    }

    /// Analyses `design` as far as `scope` says with its trajectories and loads given: those of another
    /// design whose gait and walk are the same (the optimizer's roller candidates: the walking model
    /// reads no cam, roller or follower field).
    pub fn with_loads(
        design: &Design,
        scope: &Scope,
        trajectories: HipTrajectories,
        loads: LoadStage,
    ) -> Result<Self, AnalysisError> {
        let cam_settings = CamSettings::from_design(design);
        let cams = run_cam_stage(&cam_settings, &trajectories, &scope.legs);
        let mut knee = KneeCams::of(design, &scope.legs)?;
        if let Some(k) = &mut knee {
            k.loads = loads.knee_loads(design);
        }
        // The knee cams' drive checks, when they could be made and have loads.
        let knee_drive = knee.as_ref().and_then(|k| {
            Some(KneeDrive {
                cams: k.cams.as_ref().ok()?,
                loads: k.loads.as_ref()?,
            })
        });
        let (mut load_checks, load_notes) =
            match (&design.load_case, scope.strength && scope.load_case) {
                (Some(lc), true) => loads::load_case_checks(
                    lc,
                    &trajectories,
                    design.gait.stride_period_s,
                    loads.walk().and(loads.loads()),
                ),
                _ => (Vec::new(), Vec::new()),
            };
        let mut load_notes = load_notes;
        load_notes.extend(loads::knee_compare_note(
            design,
            &loads,
            knee.as_ref().and_then(|k| k.loads.as_ref()),
        ));
        load_checks.extend(loads::release_test_force_check(design, &loads));
        let drive = match (&cams, loads.loads()) {
            (Ok(stage), Some(leg_loads)) => Some(
                run_drive_checks(design, stage, leg_loads, knee_drive)?
                    .with_load_checks(load_checks, load_notes.clone()),
            ),
            _ => None,
        };
        Ok(Analysis {
            design_name: design.name.clone(),
            trajectories,
            loads,
            load_notes,
            cam_settings,
            cams,
            knee,
            drive,
        })
    }

    /// Both legs and every check ([`Scope::full`]).
    pub fn full(design: &Design) -> Result<Self, AnalysisError> {
        Self::of(design, &Scope::full())
    }

    /// The cams, when they could be made.
    pub fn feasible_cams(&self) -> Option<&CamStage> {
        self.cams.as_ref().ok()
    }

    /// True when the cams could be made, every kinematic check passes and (when run) every strength
    /// and drive check passes.
    pub fn all_pass(&self) -> bool {
        self.feasible_cams().is_some_and(CamStage::all_pass)
            && self.knee.as_ref().is_none_or(KneeCams::all_pass)
            && self.drive.as_ref().is_none_or(|d| d.all_pass)
            && self.loads.walking_check().is_none()
    }

    /// Every check, kinematic (the hip cams', then the knee cams' as "<leg> knee") then strength (the hip
    /// cams' by leg, then the knee cams' as "<leg> knee"); `Err` with the reason when the cams cannot be made.
    pub fn check_rows(&self) -> Result<Vec<CheckRow>, String> {
        self.cams.as_ref().map_err(|e| e.to_string())?;
        if let Some(knee) = &self.knee {
            knee.cams.as_ref().map_err(|e| format!("knee cam: {e}"))?;
        }
        Ok(self
            .owned_rows()
            .into_iter()
            .map(|(owner, kind, c)| (owner.label(), kind, c))
            .collect())
    }

    /// The rows of [`Self::check_rows`], each with the cam it belongs to (or the design as a whole), in the
    /// same order; the rows of a cam stage that cannot be made are absent instead of an error.
    pub fn owned_rows(&self) -> Vec<(RowOwner, &'static str, Check)> {
        let mut rows = Vec::new();
        let stages = std::iter::once(self.cams.as_ref().ok())
            .chain(self.knee.as_ref().map(|k| k.cams.as_ref().ok()))
            .flatten();
        for stage in stages {
            for leg in &stage.legs {
                let owner = RowOwner::Cam(leg.joint, leg.leg);
                rows.extend(leg.checks.iter().map(|c| (owner, "kinematic", c.clone())));
            }
        }
        if let Some(c) = self.loads.walking_check() {
            rows.push((RowOwner::Design, "strength", c));
        }
        if let Some(drive) = &self.drive {
            rows.extend(
                drive
                    .loads
                    .checks
                    .iter()
                    .map(|c| (RowOwner::Design, "strength", c.clone())),
            );
            for (joint, reports) in [(Joint::Hip, &drive.legs), (Joint::Knee, &drive.knee)] {
                for (leg, r) in reports {
                    let owner = Leg::BOTH
                        .into_iter()
                        .find(|l| l.name() == *leg)
                        .map_or(RowOwner::Design, |l| RowOwner::Cam(joint, l));
                    rows.extend(r.checks.iter().map(|c| (owner, "strength", c.clone())));
                }
            }
        }
        rows
    }
}

/// Whose a check row is: one cam's (a joint's cam on one leg: its kinematic checks and its strength
/// report's) or the design's as a whole (its walk, its load case).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RowOwner {
    /// The cam of this joint on this leg.
    Cam(Joint, Leg),
    /// The design as a whole.
    Design,
}

impl RowOwner {
    /// The row's leg column: "right", "right knee" (a knee cam's), "both" (the design's).
    pub fn label(self) -> String {
        match self {
            RowOwner::Cam(Joint::Hip, leg) => leg.name().to_string(),
            RowOwner::Cam(joint, leg) => format!("{} {}", leg.name(), joint.name()),
            RowOwner::Design => "both".to_string(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::{load_design, DesignSource};

    #[test]
    fn the_scope_decides_what_runs() {
        let d = load_design(&DesignSource::builtin(), &[]).unwrap();
        let before = crate::stages::cam::legs_synthesized_on_this_thread();
        let right = Analysis::of(&d, &Scope::cams(&[Leg::Right])).unwrap();
        assert_eq!(
            crate::stages::cam::legs_synthesized_on_this_thread() - before,
            1
        );
        assert!(right.drive.is_none());
        assert_eq!(right.feasible_cams().unwrap().legs.len(), 1);
        let full = Analysis::full(&d).unwrap();
        assert_eq!(full.feasible_cams().unwrap().legs.len(), 2);
        let drive = full.drive.as_ref().unwrap();
        assert_eq!(drive.legs.len(), 2);
        // The rows are the cams' checks and the strength checks, nothing dropped.
        let rows = full.check_rows().unwrap();
        let kinematic: usize = full
            .feasible_cams()
            .unwrap()
            .legs
            .iter()
            .map(|l| l.checks.len())
            .sum();
        let strength: usize = drive.legs.values().map(|r| r.checks.len()).sum();
        assert_eq!(rows.len(), kinematic + strength + drive.loads.checks.len());
        assert_eq!(
            full.all_pass(),
            full.feasible_cams().unwrap().all_pass() && drive.all_pass
        );
    }

    #[test]
    fn an_infeasible_design_is_an_outcome() {
        // A coupler far too short for the loop to close.
        let d = load_design(
            &DesignSource::builtin(),
            &["hip-cam.r3=1 in".parse().unwrap()],
        )
        .unwrap();
        let a = Analysis::full(&d).unwrap();
        assert!(a.cams.is_err() && a.drive.is_none() && !a.all_pass());
        assert!(a.check_rows().is_err());
    }

    /// Swapping the simulated loads for the design's load case (`use = "override"`) changes the checks
    /// that read loads (follower, contact, shaft, hip motor, the load case's own, the footplate's test
    /// load against the walk's ground force) and no other: every
    /// kinematic check and the foot-release drive's checks (sized from the design's release fields) keep
    /// their values.
    #[test]
    fn swapping_the_load_source_changes_exactly_the_load_checks() {
        let simulated =
            Analysis::full(&load_design(&DesignSource::builtin(), &[]).unwrap()).unwrap();
        let stated = Analysis::full(
            &load_design(
                &DesignSource::builtin(),
                &["load-case.use=override".parse().unwrap()],
            )
            .unwrap(),
        )
        .unwrap();
        assert!(matches!(simulated.loads, LoadStage::Simulated { .. }));
        assert!(matches!(stated.loads, LoadStage::Stated(_)));
        let reads_loads = |id: &str| {
            [
                "follower.",
                "contact.",
                "shaft.",
                "motor.hip.",
                "worm.hip.",
                "load_case.",
                "foot_release.test_force",
            ]
            .iter()
            .any(|p| id.starts_with(p))
        };
        let by_key = |a: &Analysis| -> std::collections::BTreeMap<(String, String), Check> {
            a.check_rows()
                .unwrap()
                .into_iter()
                .map(|(leg, _, c)| ((leg, c.id.clone()), c))
                .collect()
        };
        let (a, b) = (by_key(&simulated), by_key(&stated));
        let mut changed = 0;
        for k in a.keys().chain(b.keys()) {
            let same = match (a.get(k), b.get(k)) {
                (Some(x), Some(y)) => x.value == y.value && x.limit == y.limit,
                _ => false,
            };
            if reads_loads(&k.1) {
                changed += usize::from(!same);
            } else {
                assert!(same, "{k:?}: {:?} vs {:?}", a.get(k), b.get(k));
            }
        }
        // Follower selection, both flanks' contact, the shaft, the hip motor and the load case's power
        // check, on both legs: most load checks change.
        assert!(changed >= 10, "{changed}");
        // The load case that overrides is checked for its power; the one kept to compare is noted.
        let power = b
            .get(&("both".to_string(), "load_case.power".to_string()))
            .unwrap();
        assert!(
            !power.pass && (power.value - 486.8).abs() < 1e-9,
            "{power:?}"
        );
        assert!(simulated
            .load_notes
            .iter()
            .any(|n| n.contains("cannot come from its hip moment")));
    }

    /// The load case's achievable power (2000 phases of the trajectory) bounds the strength checks'
    /// envelope power at the cam's 100 phases (a subset of them) from above, and exceeds it by under 1 %.
    #[test]
    fn the_load_case_power_bound_agrees_with_the_strength_checks() {
        let d = load_design(
            &DesignSource::builtin(),
            &[
                "load-case.use=override".parse().unwrap(),
                "hip-cam.links.density=0 kg/m^3".parse().unwrap(),
                "hip-cam.links.follower-mass=0 kg".parse().unwrap(),
            ],
        )
        .unwrap();
        let a = Analysis::full(&d).unwrap();
        let reach = loads::achievable_power_w(
            d.load_case.as_ref().unwrap(),
            &a.trajectories,
            d.gait.stride_period_s,
        );
        let strength = a
            .drive
            .as_ref()
            .unwrap()
            .legs
            .values()
            .map(|r| r.hip_drive.cam_power_peak_w.value)
            .fold(0.0, f64::max);
        assert!(
            reach >= strength * (1.0 - 1e-12) && reach < 1.01 * strength,
            "{reach} vs {strength}"
        );
    }
}
