//! The strength and drive checks for people.

use crate::core::check::{check_table_text, location_text, CheckOwner};
use crate::core::legs::{Joint, Leg};
use crate::math::strength::shaft::DiameterSource;
use crate::math::strength::StrengthReport;
use crate::stages::drive::DriveStage;

/// One cam's strength checks for people (`label` the rows' owner, "right" or "right knee"; `joint`
/// "hip" or "knee"):
/// its drive's load-path peaks, the shaft's torque when cams share it, the roller follower, the cam shaft
/// and the check table.
fn cam_text(t: &mut String, label: &str, joint: &str, r: &StrengthReport) {
    let h = &r.hip_drive;
    t.push_str(&format!(
        "{label}: strength and drive checks ({})\n  {joint} drive: coupler force {:.0} N at {}; cam normal force {:.0} N at {}; guide side load {:.0} N at {}; cam torque {:.2} N*m at {}; cam power {:.1} W; linkage inertia up to {:.3} N*m at {}\n",
        h.load_basis,
        h.coupler_force_peak_n.value,
        location_text(&h.coupler_force_peak_n.location),
        h.normal_force_peak_n.value,
        location_text(&h.normal_force_peak_n.location),
        h.side_force_peak_n.value,
        location_text(&h.side_force_peak_n.location),
        h.cam_torque_peak_n_m.value,
        location_text(&h.cam_torque_peak_n_m.location),
        h.cam_power_peak_w.value,
        h.linkage_inertia_moment_peak_n_m.value,
        location_text(&h.linkage_inertia_moment_peak_n_m.location),
    ));
    if let Some(sh) = &h.shared_shaft {
        t.push_str(&format!(
            "  shared shaft: with {} ({:.2} N*m at most); shaft torque {:.2} N*m at {}, shaft power {:.1} W; {}\n",
            sh.other_cams,
            sh.other_cams_torque_peak_n_m.value,
            sh.shaft_torque_peak_n_m.value,
            location_text(&sh.shaft_torque_peak_n_m.location),
            sh.shaft_power_peak_w.value,
            if sh.drive_checked_here {
                "the drive's checks read the shaft's torque"
            } else {
                "its drive is checked with the hip cam's"
            }
        ));
    }
    let sel = &r.follower.selection;
    match sel.selected.and_then(|i| sel.candidates.get(i)) {
        Some(c) => t.push_str(&format!(
            "  roller follower: needs {:.0} N (force {:.0} N x SF {}); smallest adequate: {} ({:.1} mm, capacity {:.0} N{})\n",
            sel.required_capacity_n,
            sel.design_force_n,
            sel.safety_factor,
            c.designation,
            1e3 * c.roller_diameter_m,
            c.capacity_n,
            if c.assumed { ", catalog entry marked assumed" } else { "" }
        )),
        None => t.push_str(&format!("  roller follower: no catalog entry carries {:.0} N\n", sel.required_capacity_n)),
    }
    let sh = &r.shaft;
    let diameter = match sh.diameter_source {
        DiameterSource::Given => format!("diameter {:.2} mm (given)", 1e3 * sh.diameter_used_m),
        DiameterSource::Selected => format!(
            "diameter {:.0} mm (selected, not given: the smallest preferred size that passes)",
            1e3 * sh.diameter_used_m
        ),
        DiameterSource::Least => "no preferred diameter large enough".to_string(),
    };
    t.push_str(&format!(
        "  cam shaft: {diameter}; bent by {:.0} N; least diameter {:.2} mm (static {:.2} mm); least cam-centre to roller-centre distance {:.2} mm\n",
        sh.bending_force_peak_n,
        1e3 * sh.least_diameter_m,
        1e3 * sh.static_diameter_m,
        1e3 * sh.r2_lower_bound_m
    ));
    t.push_str(&check_table_text(&r.checks));
    for n in &r.not_evaluated {
        t.push_str(&format!("  not evaluated: {}: {}\n", n.id, n.reason));
    }
    t.push('\n');
}

/// The strength and drive checks of both legs for people: per leg the hip-drive peaks, the roller
/// follower, the cam shaft and the check table, then the worm gears, the drive parts and a summary line
/// (`kinematics_pass`: whether every kinematic check of the cams passes).
pub fn drive_text(s: &DriveStage, kinematics_pass: bool) -> String {
    let mut t = String::new();
    for joint in [Joint::Hip, Joint::Knee] {
        for (leg, r) in s.reports(joint).iter_in(Leg::BY_NAME) {
            let owner = CheckOwner::cam(leg, joint).label();
            cam_text(&mut t, &owner, joint.name(), r);
        }
    }
    for (name, w) in &s.worm_gears {
        t.push_str(&format!(
            "worm gear {name}: lead angle {:.3} deg, self-locking {} (tan lambda {:.4} vs friction {}), efficiency forward {:.3}, back-driving {:.3}; momentary overload capacity {} vs demand {:.2} N*m ({:.1} lbf*in), safety factor {}\n",
            w.lead_angle_deg,
            if w.self_locking { "yes" } else { "NO" },
            w.tan_lead_angle,
            w.friction_coefficient,
            w.forward_efficiency,
            w.back_driving_efficiency,
            w.momentary_overload_capacity_n_m.map(|c| format!("{c:.2} N*m ({:.1} lbf*in)", w.momentary_overload_capacity_lbf_in.unwrap_or(f64::NAN))).unwrap_or_else(|| "-".into()),
            w.demand_n_m,
            w.demand_lbf_in,
            w.safety_factor.map(|s| format!("{s:.2}")).unwrap_or_else(|| "-".into()),
        ));
        for reason in &w.agma_outside_range {
            t.push_str(&format!(
                "  AGMA rating: outside this method's range: {reason}\n"
            ));
        }
    }
    t.push_str(&crate::stages::drive::parts::parts_text(s));
    if !s.loads.checks.is_empty() {
        t.push_str("\nthe design's load case\n");
        t.push_str(&check_table_text(&s.loads.checks));
    }
    for n in &s.loads.notes {
        t.push_str(&format!("load case: {n}\n"));
    }
    let failed: usize = s
        .legs
        .values()
        .chain(s.knee.values())
        .map(|r| r.checks.iter().filter(|c| !c.pass).count())
        .sum::<usize>()
        + s.loads.checks.iter().filter(|c| !c.pass).count();
    t.push_str(&format!(
        "\n{}: {failed} strength check(s) failed over both legs{}; kinematic checks {}\n",
        s.design,
        if s.knee.is_empty() {
            ""
        } else {
            " (hip and knee cams)"
        },
        if kinematics_pass {
            "pass"
        } else {
            "FAIL (see gaitcam cam)"
        }
    ));
    t
}
