//! The knee cams of a design with a `[knee-cam]` (the knee-release variants): the knee trajectories of both
//! legs, synthesized and checked by the same cam stage as the hip's (`cam::run_cam_stage`).

use crate::core::legs::Leg;
use crate::core::loads::LegLoads;
use crate::design::{CamDrive, Design};
use crate::math::gait::GaitError;
use crate::stages::cam::{run_cam_stage, CamReport, CamSettings, CamStage, Infeasible};
use crate::stages::trajectory::{knee_trajectories, JointTrajectories};

/// A design's knee cams: the knee trajectories, the knee cam's settings and its cam stage (or why the
/// cams cannot be made, an outcome).
#[derive(Debug, Clone)]
pub struct KneeCams {
    /// Both legs' knee trajectories (theta4 = knee flexion, rad).
    pub trajectories: JointTrajectories,
    /// The knee cam's settings (joint `knee`, its linkage, roller, limits and drive phase).
    pub settings: CamSettings,
    /// How the knee cam is driven from the hip cam's shaft.
    pub drive: CamDrive,
    /// The knee cams of the scope's legs, or why they cannot be made.
    pub cams: Result<CamStage, Infeasible>,
    /// The knee moments the knee cams' strength checks read (`LoadStage::knee_loads`); `None` when the
    /// scope runs no strength checks or there are no loads.
    pub loads: Option<LegLoads>,
}

impl KneeCams {
    /// The design's knee cams for `legs`, or `None` when the design has no `[knee-cam]`.
    pub fn of(design: &Design, legs: &[Leg]) -> Result<Option<Self>, GaitError> {
        let (Some(settings), Some(spec)) = (CamSettings::knee(design), &design.knee_cam) else {
            return Ok(None);
        };
        let trajectories = knee_trajectories(design)?;
        let cams = run_cam_stage(&settings, &trajectories, legs);
        Ok(Some(KneeCams {
            trajectories,
            settings,
            drive: spec.drive,
            cams,
            loads: None,
        }))
    }

    /// True when the knee cams could be made and every kinematic check passes.
    pub fn all_pass(&self) -> bool {
        self.cams.as_ref().is_ok_and(CamStage::all_pass)
    }

    /// The hip's `gaitcam cam` report with these knee cams' report inside it.
    pub fn joined_report(&self, hip: CamReport) -> CamReport {
        let knee = self.cams.as_ref().map(|s| s.report(&hip.design));
        hip.with_knee(knee, self.drive)
    }
}

#[cfg(test)]
mod tests {
    use crate::core::check::CheckKey;
    use crate::core::legs::{Joint, Leg};
    use crate::design::{load_design, DesignSource};
    use crate::stages::analysis::{Analysis, Scope};

    /// The knee cams run in the same analysis as the hip's, for the scope's legs, and their kinematic
    /// checks are rows of `Analysis::checks` owned by the knee cam, labelled "<leg> knee" (what `run`'s
    /// re-check of the optimized design reads); a hip-only design has none.
    #[test]
    fn the_analysis_carries_the_knee_cams_and_their_check_rows() {
        let src = DesignSource {
            name: "knee_release.toml".into(),
            base_dir: ".".into(),
            text: include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/designs/knee_release.toml"
            ))
            .into(),
        };
        let d = load_design(&src, &[]).unwrap();
        let a = Analysis::of(&d, &Scope::cams(&[Leg::Left])).unwrap();
        let knee = a.knee.as_ref().unwrap();
        let stage = knee.cams.as_ref().unwrap();
        assert_eq!(stage.legs.len(), 1);
        let rows = a.checks();
        let knee = CheckKey::kinematic(Leg::Left, Joint::Knee);
        let knee_rows = rows.iter().filter(|r| r.key == knee).count();
        assert_eq!(knee_rows, stage.legs[0].checks.len());
        assert_eq!(knee.owner.label(), "left knee");
        assert!(a.all_pass());
        let hip_only = load_design(&DesignSource::builtin(), &[]).unwrap();
        let h = Analysis::of(&hip_only, &Scope::cams(&[Leg::Left])).unwrap();
        assert!(h.knee.is_none());
        let left = CheckKey::kinematic(Leg::Left, Joint::Hip);
        assert!(h.checks().iter().all(|r| r.key == left));
    }
}
