//! `gaitcam study forward`: an imported cam table (cam angle and r2) forward-solved with the design's
//! linkage, changed or not, against the design curve of the leg it was made for (`study::forward`).

use super::failure::{joint_settings, StudyJobError};
use crate::core::legs::{Joint, Leg};
use crate::design::Design;
use crate::io::output::check_json;
use crate::math::kinematics::design_crank_branch;
use crate::math::kinematics::CamGuide;
use crate::math::kinematics::CamProfile;
use crate::math::kinematics::ForwardProblem;
use crate::math::kinematics::ForwardStop;
use crate::math::kinematics::SliderCrank;
use crate::render::text::study::forward_csv;
use crate::render::text::study::forward_text;
use crate::stages::cam::stride_fractions;
use crate::stages::trajectory::{hip_trajectories, knee_trajectories};
use crate::study::{joint_named, ForwardReport};
use serde::Serialize;
use std::path::PathBuf;

/// What to solve.
#[derive(Debug, Clone)]
pub struct ForwardRequest {
    /// The cam table (CSV of `cam_angle_deg` and `r2_m`, `r2_mm` or `r2_in`).
    pub cam: PathBuf,
    /// The leg the cam was made for, when not the design's data leg (`gait.data-leg`).
    pub leg: Option<Leg>,
    /// The joint the cam drives.
    pub joint: Joint,
}

/// A forward solve that stopped, as `--format json` prints it.
#[derive(Debug, Serialize)]
pub struct ForwardStopped {
    /// The design the cam was made for.
    pub design: String,
    /// Where and why it stopped.
    pub diagnostic: ForwardStop,
    /// The leg.
    pub leg: Leg,
    /// Why, in words.
    pub reason: String,
    /// Always false.
    pub solved: bool,
}

/// A solved forward problem, as `--format json` prints it.
#[derive(Debug, Serialize)]
pub struct ForwardSolved {
    /// The cam table.
    pub cam_file: String,
    /// The design the cam was made for.
    pub design: String,
    /// The joint, when not the hip.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub joint: Option<Joint>,
    /// The leg.
    pub leg: Leg,
    /// The linkage the cam drives.
    pub linkage: SliderCrank,
    /// The report, its fields named after the joint (`joint_named`).
    pub report: serde_json::Value,
    /// The cam table's samples per revolution.
    pub samples_per_revolution: usize,
    /// Always true.
    pub solved: bool,
    /// The report itself.
    #[serde(skip)]
    pub typed: ForwardReport,
}

impl ForwardSolved {
    /// The report for people.
    pub fn text(&self) -> String {
        let joint = self.joint.unwrap_or(Joint::Hip);
        forward_text(
            &self.cam_file,
            joint,
            self.leg,
            self.samples_per_revolution,
            &self.linkage,
            &self.typed,
        )
    }

    /// The curve, one row per sample.
    pub fn csv(&self) -> String {
        forward_csv(self.joint.unwrap_or(Joint::Hip), &self.typed)
    }
}

/// How a forward solve ended.
#[derive(Debug)]
pub enum Forward {
    /// The design's own linkage does not assemble at heel strike (exit 1).
    NoBranch {
        /// Why, in one line.
        message: String,
    },
    /// The solve stopped (exit 1).
    Stopped {
        /// The diagnostic.
        stopped: ForwardStopped,
        /// Why, in one line.
        message: String,
    },
    /// Solved.
    Solved(Box<ForwardSolved>),
}

/// The cam of `request`, made for `base`, driving the linkage of `changed` (`base` with the changes).
pub fn forward(
    base: &Design,
    changed: &Design,
    request: &ForwardRequest,
) -> Result<Forward, StudyJobError> {
    let path = &request.cam;
    let text = crate::io::input::read_text(path).map_err(|source| StudyJobError::CamRead {
        path: path.clone(),
        source,
    })?;
    let joint = request.joint;
    let base_settings = joint_settings(base, joint)?;
    let base_link = base_settings.linkage;
    let profile =
        CamProfile::from_csv(&text, base_settings.zero_mark_cam_angle_rad()).map_err(|source| {
            StudyJobError::Profile {
                path: path.clone(),
                source,
            }
        })?;
    let traj = match joint {
        Joint::Hip => hip_trajectories(base)?,
        Joint::Knee => knee_trajectories(base)?,
    };
    let leg = request.leg.unwrap_or(base.gait.data_leg);
    let leg_traj = traj.leg(leg);
    let branch = match design_crank_branch(&base_link, base_settings.theta4_jet(leg_traj, 0.0)[0]) {
        Ok(b) => b,
        Err(e) => {
            let message = format!("the design's linkage does not assemble at heel strike: {e}");
            return Ok(Forward::NoBranch { message });
        }
    };
    let cam_settings = joint_settings(changed, joint)?;
    let problem = ForwardProblem::new(
        &profile,
        CamGuide::of(&base_link),
        cam_settings.linkage,
        branch,
        cam_settings.newton,
    )?;
    let ts = stride_fractions(&cam_settings);
    let curve = match problem.solve(&ts) {
        Ok(c) => c,
        Err(stop) => {
            return Ok(Forward::Stopped {
                message: format!("{leg} leg cam {}: {stop}", path.display()),
                stopped: ForwardStopped {
                    design: base.name.clone(),
                    diagnostic: stop,
                    leg,
                    reason: stop.to_string(),
                    solved: false,
                },
            })
        }
    };
    let design_curve: Vec<f64> = ts.iter().map(|&t| leg_traj.theta4(t)[0]).collect();
    let report = ForwardReport::new(&curve, &design_curve, cam_settings.crank_offset_rad);
    // The typed report first: a JSON value would turn a non-finite number into null.
    check_json("the forward solve", &report)?;
    Ok(Forward::Solved(Box::new(ForwardSolved {
        cam_file: path.display().to_string(),
        design: base.name.clone(),
        joint: (joint != Joint::Hip).then_some(joint),
        leg,
        linkage: cam_settings.linkage,
        report: joint_named(serde_json::to_value(&report)?, joint),
        samples_per_revolution: profile.len(),
        solved: true,
        typed: report,
    })))
}
