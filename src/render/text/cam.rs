//! The `gaitcam cam` report for people.

use crate::core::check::check_table_text;
use crate::core::legs::Joint;
use crate::stages::cam::{CamLegSummary, CamReport, KneeCamReport};

/// The whole `gaitcam cam` report for people: each leg's figures and checks, then the comparison of the
/// legs' cams.
pub fn report_text(report: &CamReport) -> String {
    let mut text = String::new();
    let joint = report.joint.unwrap_or(Joint::Hip);
    for l in &report.legs {
        text.push_str(&leg_text(l, joint));
    }
    if let Some(c) = &report.leg_comparison {
        text.push_str(&format!(
            "{} cam vs {} cam turned by half a revolution: largest difference in r2 {:.4} mm at {:.1} % of the stride ({})\n",
            c.leg.name(),
            c.reference.name(),
            1e3 * c.max_difference_m,
            100.0 * c.at_stride_fraction,
            if c.same_profile_turned_half { "one profile serves both legs" } else { "two different profiles" }
        ));
    }
    if let Some(d) = &report.drive {
        text.push_str(&format!(
            "{} cams driven from the hip cam's shaft: ratio {}, phase {:.3} deg\n",
            joint.name(),
            d.ratio,
            d.phase_rad.to_degrees()
        ));
    }
    match &report.knee_cam {
        Some(KneeCamReport::Feasible(knee)) => text.push_str(&report_text(knee)),
        Some(KneeCamReport::Infeasible(v)) => {
            text.push_str(&format!("knee cams: INFEASIBLE: {}\n", v.reason))
        }
        None => {}
    }
    text
}

/// A leg's figures and checks as a text table.
pub fn leg_text(l: &CamLegSummary, joint: Joint) -> String {
    let mut t = format!(
        "{} leg {} cam ({} samples, turns {}; t = 0 at cam angle {:.1} deg, heel strike at t = {:.3}, cam angle {:.1} deg)\n  r2 {:.3} .. {:.3} mm, roller radius {:.3} mm, base circle {:.3} mm, groove outer radius {:.3} mm, cam outer radius {:.3} mm\n  |pressure angle| max {:.2} deg, pitch radius of curvature min {:.3} mm, transmission angle {:.2} .. {:.2} deg, Newton iterations max {}\n  follower |v| max {:.4} m/s, |a| max {:.3} m/s^2, |jerk| max {:.2} m/s^3\n",
        l.leg.name(),
        joint.name(),
        l.samples,
        l.rotation,
        l.zero_mark_cam_angle_deg,
        l.heel_strike_fraction,
        l.heel_strike_cam_angle_deg,
        1e3 * l.r2_min_m,
        1e3 * l.r2_max_m,
        1e3 * l.roller_radius_m,
        1e3 * l.base_circle_radius_m,
        1e3 * l.groove_outer_radius_m,
        1e3 * l.cam_outer_radius_m,
        l.pressure_angle_max_deg,
        1e3 * l.pitch_radius_of_curvature_min_m,
        l.transmission_angle_min_deg,
        l.transmission_angle_max_deg,
        l.newton_iterations_max,
        l.follower_velocity_max_m_s,
        l.follower_acceleration_max_m_s2,
        l.follower_jerk_max_m_s3,
    );
    t.push_str(&check_table_text(&l.checks));
    t
}
