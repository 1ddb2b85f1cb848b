//! The JSON contract of `gaitcam cam`: per leg, the figures an engineer reads and every check.

use super::{CamLeg, FlankDefect, Infeasible, LegComparison};
use crate::core::check::Check;
use crate::core::legs::Joint;
use crate::core::legs::Leg;
use crate::design::CamDrive;
use serde::Serialize;

/// One sample, for JSON and CSV.
#[derive(Debug, Clone, Serialize)]
pub struct PointSummary {
    /// Stride fraction t.
    pub stride_fraction: f64,
    /// Cam angle phi = theta2 + 2 pi t, deg.
    pub cam_angle_deg: f64,
    /// Follower position, m.
    pub r2_m: f64,
    /// Coupler angle, deg.
    pub theta3_deg: f64,
    /// Hip flexion angle, deg.
    pub theta4_deg: f64,
    /// Pressure angle, deg.
    pub pressure_angle_deg: f64,
    /// Signed radius of curvature of the pitch curve, m (positive convex).
    pub radius_of_curvature_m: f64,
    /// Transmission angle, deg.
    pub transmission_angle_deg: f64,
    /// Follower velocity, m/s.
    pub follower_velocity_m_s: f64,
    /// Follower acceleration, m/s^2.
    pub follower_acceleration_m_s2: f64,
    /// Follower jerk, m/s^3.
    pub follower_jerk_m_s3: f64,
    /// Pitch point x, y in the cam frame, m.
    pub pitch_x_m: f64,
    /// Pitch point y, m.
    pub pitch_y_m: f64,
}

/// One leg's cam for JSON.
#[derive(Debug, Clone, Serialize)]
pub struct CamLegSummary {
    /// The leg.
    pub leg: Leg,
    /// Samples.
    pub samples: usize,
    /// Smallest r2 (prime circle radius), m.
    pub r2_min_m: f64,
    /// Largest r2, m.
    pub r2_max_m: f64,
    /// Roller radius, m.
    pub roller_radius_m: f64,
    /// Base circle radius (smallest inner flank radius), m.
    pub base_circle_radius_m: f64,
    /// Largest outer flank radius, m.
    pub groove_outer_radius_m: f64,
    /// Cam blank radius, m.
    pub cam_outer_radius_m: f64,
    /// Largest |pressure angle|, deg.
    pub pressure_angle_max_deg: f64,
    /// Smallest |radius of curvature| of the pitch curve, m.
    pub pitch_radius_of_curvature_min_m: f64,
    /// Smallest transmission angle, deg.
    pub transmission_angle_min_deg: f64,
    /// Largest transmission angle, deg.
    pub transmission_angle_max_deg: f64,
    /// Largest Newton iteration count at a sample.
    pub newton_iterations_max: u32,
    /// Largest |follower velocity|, m/s.
    pub follower_velocity_max_m_s: f64,
    /// Largest |follower acceleration|, m/s^2.
    pub follower_acceleration_max_m_s2: f64,
    /// Largest |follower jerk|, m/s^3.
    pub follower_jerk_max_m_s3: f64,
    /// Direction of rotation of the cam (viewed with angles counter-clockwise positive).
    pub rotation: &'static str,
    /// Cam angle of the t = 0 mark (the data leg's heel strike, the keyway's line) in the cam frame, deg.
    pub zero_mark_cam_angle_deg: f64,
    /// Stride fraction of this leg's own heel strike.
    pub heel_strike_fraction: f64,
    /// Cam angle of this leg's heel strike in the cam frame (the nearest sample), deg.
    pub heel_strike_cam_angle_deg: f64,
    /// True when every check passes.
    pub all_checks_pass: bool,
    /// Every check.
    pub checks: Vec<Check>,
    /// Undercuts and self-intersections.
    pub flank_defects: Vec<FlankDefect>,
    /// The samples.
    pub points: Vec<PointSummary>,
}

fn max_abs(it: impl Iterator<Item = f64>) -> f64 {
    it.map(f64::abs).fold(0.0, f64::max)
}

impl CamLegSummary {
    /// Summarises a synthesized leg.
    pub fn new(cam: &CamLeg, roller_radius_m: f64) -> Self {
        let pts = &cam.points;
        CamLegSummary {
            leg: cam.leg,
            samples: pts.len(),
            r2_min_m: cam.r2_min_m,
            r2_max_m: cam.r2_max_m,
            roller_radius_m,
            base_circle_radius_m: cam.base_circle_radius_m,
            groove_outer_radius_m: cam.groove_outer_radius_m,
            cam_outer_radius_m: cam.cam_outer_radius_m,
            pressure_angle_max_deg: max_abs(pts.iter().map(|p| p.pressure_angle_rad)).to_degrees(),
            pitch_radius_of_curvature_min_m: pts
                .iter()
                .map(|p| p.pitch_radius_of_curvature_m.abs())
                .fold(f64::INFINITY, f64::min),
            transmission_angle_min_deg: pts
                .iter()
                .map(|p| p.transmission_angle_rad)
                .fold(f64::INFINITY, f64::min)
                .to_degrees(),
            transmission_angle_max_deg: pts
                .iter()
                .map(|p| p.transmission_angle_rad)
                .fold(f64::NEG_INFINITY, f64::max)
                .to_degrees(),
            newton_iterations_max: pts.iter().map(|p| p.newton_iterations).max().unwrap_or(0),
            follower_velocity_max_m_s: max_abs(pts.iter().map(|p| p.follower_time_derivatives[0])),
            follower_acceleration_max_m_s2: max_abs(
                pts.iter().map(|p| p.follower_time_derivatives[1]),
            ),
            follower_jerk_max_m_s3: max_abs(pts.iter().map(|p| p.follower_time_derivatives[2])),
            rotation: "clockwise, one revolution per stride",
            zero_mark_cam_angle_deg: pts.first().map_or(0.0, |p| p.cam_angle_rad.to_degrees()),
            heel_strike_fraction: cam.heel_strike_fraction,
            heel_strike_cam_angle_deg: cam
                .heel_strike_point()
                .map_or(0.0, |p| p.cam_angle_rad.to_degrees()),
            all_checks_pass: cam.all_pass(),
            checks: cam.checks.clone(),
            flank_defects: cam.flank_defects.clone(),
            points: pts
                .iter()
                .map(|p| PointSummary {
                    stride_fraction: p.stride_fraction,
                    cam_angle_deg: p.cam_angle_rad.to_degrees(),
                    r2_m: p.r2_m,
                    theta3_deg: p.theta3_rad.to_degrees(),
                    theta4_deg: p.theta4_rad.to_degrees(),
                    pressure_angle_deg: p.pressure_angle_rad.to_degrees(),
                    radius_of_curvature_m: p.pitch_radius_of_curvature_m,
                    transmission_angle_deg: p.transmission_angle_rad.to_degrees(),
                    follower_velocity_m_s: p.follower_time_derivatives[0],
                    follower_acceleration_m_s2: p.follower_time_derivatives[1],
                    follower_jerk_m_s3: p.follower_time_derivatives[2],
                    pitch_x_m: p.pitch_m[0],
                    pitch_y_m: p.pitch_m[1],
                })
                .collect(),
        }
    }
}

/// The whole `gaitcam cam` report of one joint's cams.
#[derive(Debug, Clone, Serialize)]
pub struct CamReport {
    /// Design name.
    pub design: String,
    /// The joint, named when the design has cams of more than one joint (a `[knee-cam]`); absent for a
    /// hip-only design, whose report is the hip's as it always was.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub joint: Option<Joint>,
    /// Per leg.
    pub legs: Vec<CamLegSummary>,
    /// Left cam against the right cam turned by half a revolution (when both legs were synthesized).
    pub leg_comparison: Option<LegComparison>,
    /// How this cam is driven from the hip cam's shaft (the knee cam's `[knee-cam.drive]`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub drive: Option<CamDrive>,
    /// The knee cams of the same legs, when the design has a `[knee-cam]` (in the hip's report).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub knee_cam: Option<KneeCamReport>,
}

/// The knee cams in the `gaitcam cam` report: synthesized and checked, or why they cannot be made.
#[derive(Debug, Clone, Serialize)]
#[serde(untagged)]
pub enum KneeCamReport {
    /// The knee cams (`joint: "knee"`).
    Feasible(Box<CamReport>),
    /// `{design, joint, feasible: false, reason, diagnostic}`.
    Infeasible(InfeasibleReport),
}

/// The report of cams that cannot be synthesized: the design, `feasible: false`, the reason in words and
/// the diagnostic. Typed (not built as a `serde_json::Value`) so that every number in the diagnostic
/// reaches the guard on non-finite numbers ([`crate::io::output::finite`]); its fields in alphabetical order,
/// as the JSON has always listed them.
#[derive(Debug, Clone, Serialize)]
pub struct InfeasibleReport {
    /// The design's name.
    pub design: String,
    /// Why, with the numbers.
    pub diagnostic: Infeasible,
    /// How this cam is driven (a knee cam's report).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub drive: Option<CamDrive>,
    /// Always false.
    pub feasible: bool,
    /// The joint (a knee cam's report).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub joint: Option<Joint>,
    /// Why, in words.
    pub reason: String,
}

impl CamReport {
    /// The hip's report with the knee's inside it, both naming their joint (a design with a
    /// `[knee-cam]`); the knee's report comes from its own cam stage, or its infeasibility.
    pub fn with_knee(mut self, knee: Result<CamReport, &Infeasible>, drive: CamDrive) -> Self {
        self.joint = Some(Joint::Hip);
        self.knee_cam = Some(match knee {
            Ok(mut k) => {
                k.joint = Some(Joint::Knee);
                k.drive = Some(drive);
                KneeCamReport::Feasible(Box::new(k))
            }
            Err(infeasible) => {
                let mut v = infeasible_report(&self.design, infeasible);
                v.joint = Some(Joint::Knee);
                v.drive = Some(drive);
                KneeCamReport::Infeasible(v)
            }
        });
        self
    }
}

/// The `gaitcam cam` report of a design whose cams cannot be synthesized (`cam.json` of `gaitcam run`,
/// `gaitcam cam --format json`): the design, `feasible: false`, the reason in words and the diagnostic.
pub fn infeasible_report(design_name: &str, infeasible: &Infeasible) -> InfeasibleReport {
    InfeasibleReport {
        design: design_name.to_string(),
        diagnostic: infeasible.clone(),
        drive: None,
        feasible: false,
        joint: None,
        reason: infeasible.to_string(),
    }
}
