//! One design analysed once: the chain of stages in data-flow order, and its check rows.

use super::knee::KneeCams;
use super::loads::LoadStage;
use crate::core::check::{CheckKey, CheckRow, NotEvaluated};
use crate::core::legs::{Joint, Leg};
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
                (Some(lc), true) => super::loads::load_case_checks(
                    lc,
                    &trajectories,
                    design.gait.stride_period_s,
                    loads.walk().and(loads.loads()),
                ),
                _ => (Vec::new(), Vec::new()),
            };
        let mut load_notes = load_notes;
        load_notes.extend(super::loads::knee_compare_note(
            design,
            &loads,
            knee.as_ref().and_then(|k| k.loads.as_ref()),
        ));
        load_checks.extend(super::loads::release_test_force_check(design, &loads));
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

    /// True when the cams (and the knee cams) could be made and every check of [`Self::checks`] passes:
    /// every kinematic check, and (when run) every strength and drive check and the walk's.
    pub fn all_pass(&self) -> bool {
        self.cams_not_made().is_none() && self.checks().iter().all(|r| r.check.pass)
    }

    /// Why the cams cannot be made (the hip cams', else "knee cam: " and the knee cams'), or `None` when
    /// they can: then [`Self::checks`] holds every check of the design.
    pub fn cams_not_made(&self) -> Option<String> {
        if let Err(e) = &self.cams {
            return Some(e.to_string());
        }
        match self.knee.as_ref().map(|k| &k.cams) {
            Some(Err(e)) => Some(format!("knee cam: {e}")),
            _ => None,
        }
    }

    /// Every check of the analysis, each under its key: the one enumeration that `check`, `run`, the
    /// report, the drawings' marks and the optimizer's re-check read. In this order: the kinematic checks
    /// of the hip cams, then of the knee cams, leg by leg as synthesized; the design's (its walk, its load
    /// case); then the strength checks of the hip cams, then of the knee cams, leg by leg in the order of
    /// `strength.json` ([`Leg::BY_NAME`]). The rows of cams that cannot be made are absent
    /// ([`Self::cams_not_made`] says why).
    pub fn checks(&self) -> Vec<CheckRow> {
        let mut rows = Vec::new();
        for stage in self.cam_stages() {
            for cam in &stage.legs {
                let key = CheckKey::kinematic(cam.leg, cam.joint);
                rows.extend(cam.checks.iter().map(|c| CheckRow::new(key, c.clone())));
            }
        }
        if let Some(c) = self.loads.walking_check() {
            rows.push(CheckRow::new(CheckKey::design(), c));
        }
        if let Some(drive) = &self.drive {
            let design = drive.loads.checks.iter();
            rows.extend(design.map(|c| CheckRow::new(CheckKey::design(), c.clone())));
            for joint in [Joint::Hip, Joint::Knee] {
                for (leg, r) in drive.reports(joint).iter_in(Leg::BY_NAME) {
                    let key = CheckKey::strength(leg, joint);
                    rows.extend(r.checks.iter().map(|c| CheckRow::new(key, c.clone())));
                }
            }
        }
        rows
    }

    /// The checks that could not be evaluated, each under the key its check would have had, in the order
    /// of the strength rows of [`Self::checks`].
    pub fn not_evaluated(&self) -> Vec<(CheckKey, &NotEvaluated)> {
        let Some(drive) = &self.drive else {
            return Vec::new();
        };
        let mut out = Vec::new();
        for joint in [Joint::Hip, Joint::Knee] {
            for (leg, r) in drive.reports(joint).iter_in(Leg::BY_NAME) {
                let key = CheckKey::strength(leg, joint);
                out.extend(r.not_evaluated.iter().map(|n| (key, n)));
            }
        }
        out
    }

    /// The cam stages that could be made: the hip cams', then the knee cams'.
    fn cam_stages(&self) -> impl Iterator<Item = &CamStage> + '_ {
        std::iter::once(self.cams.as_ref().ok())
            .chain(self.knee.as_ref().map(|k| k.cams.as_ref().ok()))
            .flatten()
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::core::check::Check;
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
        assert!(full.cams_not_made().is_none());
        let rows = full.checks();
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

    /// The built-in design and the knee-release design (hip and knee cams), analysed in full.
    pub(crate) fn hip_and_knee_analyses() -> Vec<Analysis> {
        let knee = DesignSource {
            name: "knee_release.toml".into(),
            base_dir: ".".into(),
            text: include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/designs/knee_release.toml"
            ))
            .into(),
        };
        [DesignSource::builtin(), knee]
            .iter()
            .map(|s| Analysis::full(&load_design(s, &[]).unwrap()).unwrap())
            .collect()
    }

    /// Issue 26: the check rows were enumerated four times (check, run, the report, the re-check) under
    /// tuple and string keys. `Analysis::checks` is the one enumeration: every row's key and id is its
    /// own, every check of every source is a row (the cams' kinematic checks, the walk's and load case's,
    /// every strength report's) under the key of its cam, and the labels are the goldens' ("right",
    /// "left knee", "both").
    #[test]
    fn every_check_row_has_its_own_key() {
        for a in hip_and_knee_analyses() {
            let rows = a.checks();
            let mut seen = std::collections::HashSet::new();
            for r in &rows {
                assert!(seen.insert((r.key, r.check.id.clone())), "{r:?} twice");
            }
            let drive = a.drive.as_ref().unwrap();
            for stage in a.cam_stages() {
                for cam in &stage.legs {
                    let key = CheckKey::kinematic(cam.leg, cam.joint);
                    let got: Vec<&str> = rows
                        .iter()
                        .filter(|r| r.key == key)
                        .map(|r| r.check.id.as_str())
                        .collect();
                    let want: Vec<&str> = cam.checks.iter().map(|c| c.id.as_str()).collect();
                    assert_eq!(got, want, "{key:?}");
                }
            }
            for joint in [Joint::Hip, Joint::Knee] {
                for (leg, r) in drive.reports(joint).iter() {
                    let key = CheckKey::strength(leg, joint);
                    let got = rows.iter().filter(|r| r.key == key).count();
                    assert_eq!(got, r.checks.len(), "{key:?}");
                }
            }
            let design = rows.iter().filter(|r| r.key == CheckKey::design()).count();
            assert_eq!(design, drive.loads.checks.len());
            let labels: std::collections::BTreeSet<String> =
                rows.iter().map(|r| r.key.owner.label()).collect();
            let want: &[&str] = if a.knee.is_some() {
                &["both", "left", "left knee", "right", "right knee"]
            } else {
                &["both", "left", "right"]
            };
            let design_rows = labels.contains("both");
            let labels: Vec<&str> = labels.iter().map(String::as_str).collect();
            let want: Vec<&str> = want
                .iter()
                .copied()
                .filter(|l| *l != "both" || design_rows)
                .collect();
            assert_eq!(labels, want);
            assert_eq!(a.all_pass(), rows.iter().all(|r| r.check.pass));
            let skipped: usize = drive
                .legs
                .values()
                .chain(drive.knee.values())
                .map(|r| r.not_evaluated.len())
                .sum();
            assert_eq!(a.not_evaluated().len(), skipped);
        }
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
        assert!(a.cams_not_made().is_some() && a.checks().is_empty());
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
        let by_key = |a: &Analysis| -> std::collections::HashMap<(CheckKey, String), Check> {
            a.checks()
                .into_iter()
                .map(|r| ((r.key, r.check.id.clone()), r.check))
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
            .get(&(CheckKey::design(), "load_case.power".to_string()))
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
        let reach = super::super::loads::achievable_power_w(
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
