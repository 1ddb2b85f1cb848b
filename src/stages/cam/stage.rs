//! The cam stage of the pipeline: both legs (or one) synthesized and checked, and compared.

use super::{
    compare_legs, synthesize_cam, CamLeg, CamLegSummary, CamReport, CamSettings, Infeasible,
    LegComparison,
};
use crate::core::legs::Leg;
use crate::stages::trajectory::HipTrajectories;

/// The cam stage's result.
#[derive(Debug, Clone)]
pub struct CamStage {
    /// The settings used.
    pub settings: CamSettings,
    /// The synthesized legs, in the order asked.
    pub legs: Vec<CamLeg>,
    /// Left against right turned by half a revolution, when both were synthesized.
    pub comparison: Option<LegComparison>,
}

impl CamStage {
    /// True when every check of every leg passes.
    pub fn all_pass(&self) -> bool {
        self.legs.iter().all(CamLeg::all_pass)
    }

    /// The JSON report.
    pub fn report(&self, design_name: &str) -> CamReport {
        CamReport {
            design: design_name.to_string(),
            joint: None,
            drive: None,
            knee_cam: None,
            legs: self
                .legs
                .iter()
                .map(|l| CamLegSummary::new(l, self.settings.roller_radius_m))
                .collect(),
            leg_comparison: self.comparison.clone(),
        }
    }

    /// One leg, if synthesized.
    pub fn leg(&self, leg: Leg) -> Option<&CamLeg> {
        self.legs.iter().find(|l| l.leg == leg)
    }
}

/// Synthesizes the given legs' cams.
pub fn run_cam_stage(
    settings: &CamSettings,
    traj: &HipTrajectories,
    legs: &[Leg],
) -> Result<CamStage, Infeasible> {
    let mut out = Vec::new();
    for &leg in legs {
        SYNTHESES.with(|n| n.set(n.get() + 1));
        out.push(synthesize_cam(settings, traj.leg(leg))?);
    }
    let comparison = out
        .iter()
        .find(|l| l.leg == traj.opposite.leg)
        .filter(|_| legs.contains(&traj.data_leg))
        .map(|opposite| compare_legs(settings, &traj.given, opposite));
    Ok(CamStage {
        settings: settings.clone(),
        legs: out,
        comparison,
    })
}

thread_local! {
    static SYNTHESES: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

/// How many legs [`run_cam_stage`] has synthesized on this thread so far: instrumentation for the test
/// that one `gaitcam run` synthesizes the starting design's cams once (`analysis`).
pub fn legs_synthesized_on_this_thread() -> usize {
    SYNTHESES.with(|n| n.get())
}

/// Decimals of every number in [`points_csv`]: 12 (1 pm for lengths in metres, 1e-12 deg for angles),
/// enough for `study forward` to read the cam back to 1e-9 rad, and never `-86.39999999999999`.
pub const POINTS_CSV_DECIMALS: usize = 12;

/// CSV of one leg's samples with units in the header, every number with [`POINTS_CSV_DECIMALS`] decimals;
/// the joint's velocity and acceleration columns are named after the joint (`hip_velocity_rad_s`).
pub fn points_csv(cam: &CamLeg) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    let joint = cam.joint.name();
    let velocity = format!("{joint}_velocity_rad_s");
    let acceleration = format!("{joint}_acceleration_rad_s2");
    let _ = w.write_record([
        "stride_fraction",
        "time_s",
        "cam_angle_deg",
        "r2_m",
        "theta3_deg",
        "theta4_deg",
        "pressure_angle_deg",
        "pitch_radius_of_curvature_m",
        "transmission_angle_deg",
        "follower_velocity_m_s",
        "follower_acceleration_m_s2",
        "follower_jerk_m_s3",
        "dr2_dphi_m_per_rad",
        "d2r2_dphi2_m_per_rad2",
        "d3r2_dphi3_m_per_rad3",
        velocity.as_str(),
        acceleration.as_str(),
        "pitch_x_m",
        "pitch_y_m",
        "inner_flank_x_m",
        "inner_flank_y_m",
        "outer_flank_x_m",
        "outer_flank_y_m",
    ]);
    for p in &cam.points {
        let row = [
            p.stride_fraction,
            p.time_s,
            p.cam_angle_rad.to_degrees(),
            p.r2_m,
            p.theta3_rad.to_degrees(),
            p.theta4_rad.to_degrees(),
            p.pressure_angle_rad.to_degrees(),
            p.pitch_radius_of_curvature_m,
            p.transmission_angle_rad.to_degrees(),
            p.follower_time_derivatives[0],
            p.follower_time_derivatives[1],
            p.follower_time_derivatives[2],
            p.r2_phi_derivatives[0],
            p.r2_phi_derivatives[1],
            p.r2_phi_derivatives[2],
            p.hip_velocity_rad_s,
            p.hip_acceleration_rad_s2,
            p.pitch_m[0],
            p.pitch_m[1],
            p.inner_flank_m[0],
            p.inner_flank_m[1],
            p.outer_flank_m[0],
            p.outer_flank_m[1],
        ];
        let _ = w.write_record(row.iter().map(|v| format!("{v:.POINTS_CSV_DECIMALS$}")));
    }
    String::from_utf8(w.into_inner().unwrap_or_default()).unwrap_or_default()
}
