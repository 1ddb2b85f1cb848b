//! The forward study of a synthesized cam: the cam as the profile the forward solve reads
//! (`cam_leg_profile`), and the report of `gaitcam study forward` (`ForwardReport`), a forward-solved
//! hip curve (`math::kinematics::ForwardCurve`) against the design's.
//!
//! The solve itself, the cam known and the linkage possibly changed, is kinematics:
//! `math::kinematics::cam_forward` (the roller's contact with the groove, then the loop forward) on a
//! `math::kinematics::CamProfile`.

use std::f64::consts::TAU;

use serde::Serialize;

use crate::math::kinematics::{CamProfile, CrankBranch, ForwardCurve, ProfileError};
use crate::stages::cam::CamLeg;

/// The profile of a synthesized cam: psi_k = 2 pi t_k at its stride fractions, r2 from Newton.
pub fn cam_leg_profile(cam: &CamLeg) -> Result<CamProfile, ProfileError> {
    let psi: Vec<f64> = cam.points.iter().map(|p| TAU * p.stride_fraction).collect();
    let r2: Vec<f64> = cam.points.iter().map(|p| p.r2_m).collect();
    CamProfile::from_samples(&psi, &r2)
}

/// One sample of a forward report.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ForwardPoint {
    /// Stride fraction t.
    pub stride_fraction: f64,
    /// Cam-frame angle psi of the contact, from the heel-strike mark, in degrees.
    pub cam_angle_from_mark_deg: f64,
    /// Follower position r2 along the guide, in metres.
    pub r2_m: f64,
    /// Coupler angle theta3, in degrees.
    pub theta3_deg: f64,
    /// Crank angle theta4, in degrees.
    pub theta4_deg: f64,
    /// Hip flexion angle theta4 - crank offset, in degrees (the knee's for a knee cam: JSON `knee_deg`
    /// through `study::joint_named`).
    pub hip_deg: f64,
    /// The design's hip flexion angle, in degrees (the knee's for a knee cam).
    pub hip_design_deg: f64,
}

/// A forward-solved hip curve against the design's (the JSON contract of `gaitcam study forward`). A
/// knee cam's curve is the same report of knee angles, its JSON names saying `knee` (`study::joint_named`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ForwardReport {
    /// The crank branch solved on.
    pub crank_branch: CrankBranch,
    /// Smallest hip angle over the samples, in degrees.
    pub hip_min_deg: f64,
    /// Largest hip angle over the samples, in degrees.
    pub hip_max_deg: f64,
    /// hip_max - hip_min, in degrees.
    pub hip_range_deg: f64,
    /// Largest |hip - hip_design| over the samples, in radians.
    pub max_deviation_from_design_rad: f64,
    /// Stride fraction of that deviation.
    pub max_deviation_at_stride_fraction: f64,
    /// Most Newton steps at a sample.
    pub newton_iterations_max: u32,
    /// The curve.
    pub curve: Vec<ForwardPoint>,
}

impl ForwardReport {
    /// The report of `curve` against the design's hip flexion angles at the same samples, in radians;
    /// the curve's hip angle is theta4 - `crank_offset_rad` (`hip-cam.crank-offset` of the linkage solved).
    pub fn new(curve: &ForwardCurve, design_hip_rad: &[f64], crank_offset_rad: f64) -> Self {
        let hip: Vec<f64> = curve
            .samples
            .iter()
            .map(|s| s.theta4_rad - crank_offset_rad)
            .collect();
        let (lo, hi) = hip
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &h| {
                (lo.min(h), hi.max(h))
            });
        let (mut dev, mut dev_at) = (0.0, 0.0);
        for ((s, h), d) in curve.samples.iter().zip(&hip).zip(design_hip_rad) {
            if (h - d).abs() > dev {
                dev = (h - d).abs();
                dev_at = s.stride_fraction;
            }
        }
        ForwardReport {
            crank_branch: curve.branch,
            hip_min_deg: lo.to_degrees(),
            hip_max_deg: hi.to_degrees(),
            hip_range_deg: (hi - lo).to_degrees(),
            max_deviation_from_design_rad: dev,
            max_deviation_at_stride_fraction: dev_at,
            newton_iterations_max: curve
                .samples
                .iter()
                .map(|s| s.newton_iterations)
                .max()
                .unwrap_or(0),
            curve: curve
                .samples
                .iter()
                .zip(&hip)
                .zip(design_hip_rad)
                .map(|((s, h), d)| ForwardPoint {
                    stride_fraction: s.stride_fraction,
                    cam_angle_from_mark_deg: s.cam_angle_rad.to_degrees(),
                    r2_m: s.r2_m,
                    theta3_deg: s.theta3_rad.to_degrees(),
                    theta4_deg: s.theta4_rad.to_degrees(),
                    hip_deg: h.to_degrees(),
                    hip_design_deg: d.to_degrees(),
                })
                .collect(),
        }
    }
}
