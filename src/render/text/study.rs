//! The studies for people (text) and as tables (CSV).

use crate::core::legs::Joint;
use crate::core::legs::Leg;
use crate::math::kinematics::SliderCrank;
use crate::study::{
    DriveComparison, ForwardReport, FourBarDrive, HipFigures, KneeStepLength, StepLengthStudy,
};

/// A step-length study for people: the design's figures, then one row per offset (or its failures).
pub fn step_length_text(s: &StepLengthStudy) -> String {
    let mut t = format!(
        "step-length study of {}: {} ({}) changed, design value {:.3} mm; cams kept; leg length L of the kinematic step length (body.leg-length) {:.3} m\n",
        s.design,
        s.variable,
        s.variable_description,
        1e3 * s.design_value_m,
        s.leg_length_m
    );
    let hs: Vec<String> = s
        .design_legs
        .iter()
        .map(|l| format!("{} {:.1} %", l.leg, 100.0 * l.heel_strike_fraction))
        .collect();
    t.push_str(&format!(
        "heel strike: {}; toe-off {:.0} % of the stride after heel strike; aligned: each leg's curve moved to the design's hip angle at its own heel strike\n",
        hs.join(", "),
        100.0 * s.toe_off_fraction
    ));
    let d = &s.design_legs;
    let (first, second) = match d.as_slice() {
        [a, b, ..] => (a.leg, b.leg),
        _ => return t,
    };
    let initial = |l: Leg| l.name()[..1].to_uppercase();
    let (a, b) = (initial(first), initial(second));
    t.push_str(&format!(
        "{:<12} {:>10} | {:^35} | {:^35} | {:^19}\n",
        "",
        "",
        format!("{} hip (deg)", first.name()),
        format!("{} hip (deg)", second.name()),
        "kinematic step (m)"
    ));
    t.push_str(&format!(
        "{:<12} {:>10} | {:>8} {:>8} {:>8} {:>8} | {:>8} {:>8} {:>8} {:>8} | {:>9} {:>9}\n",
        "offset",
        format!("{} (mm)", s.variable),
        format!("{a} range"),
        format!("{a} HS"),
        format!("{a} TO"),
        format!("{a} TO al"),
        format!("{b} range"),
        format!("{b} HS"),
        format!("{b} TO"),
        format!("{b} TO al"),
        "step raw",
        "aligned"
    ));
    t.push_str(&format!(
        "{:<12} {:>10.3} | {} {:>8.3} | {} {:>8.3} | {:>9.4} {:>9.4}\n",
        "design",
        1e3 * s.design_value_m,
        figures_cells(&d[0].figures),
        d[0].figures.hip_at_toe_off_deg,
        figures_cells(&d[1].figures),
        d[1].figures.hip_at_toe_off_deg,
        s.design_step_length_m,
        s.design_step_length_m
    ));
    for v in &s.variants {
        let label = format!("{:+.1} mm", 1e3 * v.offset_m);
        match (
            v.leg(first),
            v.leg(second),
            v.step_length_raw_m,
            v.step_length_aligned_m,
        ) {
            (Some(r), Some(l), Some(raw), Some(al)) => t.push_str(&format!(
                "{:<12} {:>10.3} | {} {:>8.3} | {} {:>8.3} | {:>9.4} {:>9.4}\n",
                label,
                1e3 * v.value_m,
                figures_cells(&r.figures),
                r.aligned_hip_at_toe_off_deg,
                figures_cells(&l.figures),
                l.aligned_hip_at_toe_off_deg,
                raw,
                al
            )),
            _ => {
                for f in &v.failures {
                    t.push_str(&format!(
                        "{:<12} {:>10.3} | {} leg: {}\n",
                        label,
                        1e3 * v.value_m,
                        f.leg,
                        f.reason
                    ));
                }
            }
        }
    }
    if let Some(k) = &s.knee {
        knee_step_length_text(&mut t, s, k);
    }
    t
}

/// The knee part of a step-length study: each knee's range and angle at heel strike, and the step
/// length with the knees flexed (docs/theory.md section 5).
fn knee_step_length_text(t: &mut String, s: &StepLengthStudy, k: &KneeStepLength) {
    t.push_str(&format!(
        "knees ({} linkage {}): thigh {:.4} m (the walking model's body), knee to sole {:.4} m (leg length less thigh); knee-flexed step length x_sole(lead) - x_sole(trail) at the {} leg's heel strike\n",
        k.changed_joint.name(),
        if k.changed_joint == Joint::Knee { "changed" } else { "kept" },
        k.thigh_length_m,
        k.below_knee_length_m,
        s.design_legs.first().map_or("data", |l| l.leg.name()),
    ));
    let d = &k.design_legs;
    let (first, second) = match d.as_slice() {
        [a, b, ..] => (a.leg, b.leg),
        _ => return,
    };
    t.push_str(&format!(
        "{:<12} {:>10} | {:^26} | {:^26} | {:^19}\n",
        "",
        "",
        format!("{} knee (deg)", first.name()),
        format!("{} knee (deg)", second.name()),
        "knee-flexed step (m)"
    ));
    t.push_str(&format!(
        "{:<12} {:>10} | {:>8} {:>8} {:>8} | {:>8} {:>8} {:>8} | {:>9} {:>9}\n",
        "offset",
        format!("{} (mm)", s.variable),
        "range",
        "HS",
        "TO",
        "range",
        "HS",
        "TO",
        "step raw",
        "aligned"
    ));
    t.push_str(&format!(
        "{:<12} {:>10.3} | {} | {} | {:>9.4} {:>9.4}\n",
        "design",
        1e3 * s.design_value_m,
        figures_cells(&d[0].figures),
        figures_cells(&d[1].figures),
        k.design_step_length_knee_flexed_m,
        k.design_step_length_knee_flexed_m
    ));
    for v in &s.variants {
        let Some(kv) = &v.knee else { continue };
        let label = format!("{:+.1} mm", 1e3 * v.offset_m);
        match (
            kv.leg(first),
            kv.leg(second),
            kv.step_length_knee_flexed_raw_m,
            kv.step_length_knee_flexed_aligned_m,
        ) {
            (Some(a), Some(b), Some(raw), Some(al)) => t.push_str(&format!(
                "{:<12} {:>10.3} | {} | {} | {:>9.4} {:>9.4}\n",
                label,
                1e3 * v.value_m,
                figures_cells(&a.figures),
                figures_cells(&b.figures),
                raw,
                al
            )),
            _ => {
                for f in &kv.failures {
                    t.push_str(&format!(
                        "{:<12} {:>10.3} | {} knee: {}\n",
                        label,
                        1e3 * v.value_m,
                        f.leg,
                        f.reason
                    ));
                }
                if kv.failures.is_empty() {
                    t.push_str(&format!(
                        "{:<12} {:>10.3} | the hips did not solve\n",
                        label,
                        1e3 * v.value_m
                    ));
                }
            }
        }
    }
}

/// A leg's hip range and hip angles at heel strike and toe-off, as table cells.
fn figures_cells(f: &HipFigures) -> String {
    format!(
        "{:>8.3} {:>8.3} {:>8.3}",
        f.hip_range_deg, f.hip_at_heel_strike_deg, f.hip_at_toe_off_deg
    )
}

/// A step-length study's curves as CSV: one row per variant, leg and sample. A design with a knee cam
/// has three more columns, the knee's curves at the same sample (empty where the knee cam's samples are
/// not the hip cam's).
pub fn step_length_csv(s: &StepLengthStudy) -> String {
    let mut t =
        String::from("offset_m,value_m,leg,stride_fraction,hip_deg,hip_aligned_deg,hip_design_deg");
    if s.knee.is_some() {
        t.push_str(",knee_deg,knee_aligned_deg,knee_design_deg");
    }
    t.push('\n');
    for v in &s.variants {
        for l in &v.legs {
            let knee = v.knee.as_ref().map(|k| k.leg(l.leg));
            for (i, p) in l.curve.iter().enumerate() {
                t.push_str(&format!(
                    "{},{},{},{},{},{},{}",
                    v.offset_m,
                    v.value_m,
                    l.leg,
                    p.stride_fraction,
                    p.hip_deg,
                    p.hip_aligned_deg,
                    p.hip_design_deg
                ));
                if let Some(knee) = knee {
                    match knee
                        .and_then(|k| k.curve.get(i))
                        .filter(|q| q.stride_fraction == p.stride_fraction)
                    {
                        Some(q) => t.push_str(&format!(
                            ",{},{},{}",
                            q.hip_deg, q.hip_aligned_deg, q.hip_design_deg
                        )),
                        None => t.push_str(",,,"),
                    }
                }
                t.push('\n');
            }
        }
    }
    t
}

/// A forward solve for people: the cam, the joint it drives, the linkage it drives (the changed design's
/// linkage of that joint), the joint's range and the largest difference from the design's curve.
pub fn forward_text(
    cam_file: &str,
    joint: Joint,
    leg: Leg,
    samples_per_revolution: usize,
    linkage: &SliderCrank,
    report: &ForwardReport,
) -> String {
    let name = joint.name();
    format!(
        "{leg} leg {}cam {} ({} samples per revolution) forward-solved with {} (crank branch {}):\n  {name} {:.3} .. {:.3} deg, range {:.3} deg; largest difference from the design's {name} curve {} at {:.1} % of the stride; Newton iterations max {}\n",
        if joint == Joint::Hip { "" } else { "knee " },
        cam_file,
        samples_per_revolution,
        linkage_text(linkage),
        report.crank_branch,
        report.hip_min_deg,
        report.hip_max_deg,
        report.hip_range_deg,
        crate::core::units::display_si(report.max_deviation_from_design_rad, "rad", 4),
        100.0 * report.max_deviation_at_stride_fraction,
        report.newton_iterations_max
    )
}

/// A cam's linkage in words: link lengths, angles and guide offset.
pub fn linkage_text(c: &SliderCrank) -> String {
    format!(
        "r1 {:.3} mm, r3 {:.3} mm, r4 {:.3} mm, theta1 {:.2} deg, theta2 {:.2} deg, e {:.3} mm",
        1e3 * c.r1_m,
        1e3 * c.r3_m,
        1e3 * c.r4_m,
        c.theta1_rad.to_degrees(),
        c.theta2_rad.to_degrees(),
        1e3 * c.guide_offset_m
    )
}

/// A four-bar drive against a leg's hip trajectory, for people (`fitted`: the phase and offset were
/// fitted).
pub fn four_bar_text(
    name: &str,
    leg: Leg,
    d: &FourBarDrive,
    c: &DriveComparison,
    fitted: bool,
) -> String {
    let f = &d.four_bar;
    format!(
        "four-bar hip drive against the {leg} leg of {name} ({} samples)\n  links a1 {:.3} mm, a2 {:.3} mm, a3 {:.3} mm, a4 {:.3} mm, {} branch, Grashof class {}\n  crank phase {:.3} deg{}, turning {}; rocker offset {:.3} deg{}{}\n  hip range {:.3} deg (target {:.3} deg); error mean {:.3} deg, rms {:.3} deg, max {:.3} deg at {:.1} % of the stride\n  transmission angle {:.2} .. {:.2} deg\n",
        c.samples.len(),
        1e3 * f.a1_m,
        1e3 * f.a2_m,
        1e3 * f.a3_m,
        1e3 * f.a4_m,
        f.branch,
        serde_name(&c.grashof),
        d.crank_phase_rad.to_degrees(),
        if fitted { " (fitted)" } else { "" },
        serde_name(&d.crank_direction),
        d.rocker_offset_rad.to_degrees(),
        if fitted { " (fitted)" } else { "" },
        if d.negate_rocker { ", hip = -(rocker - offset)" } else { "" },
        c.hip_range_deg,
        c.target_range_deg,
        c.mean_error_deg,
        c.rms_error_deg,
        c.max_abs_error_deg,
        100.0 * c.max_error_at_stride_fraction,
        c.transmission_angle_min_deg,
        c.transmission_angle_max_deg
    )
}

/// The JSON name of a unit enum ("crank-rocker", "ccw").
pub fn serde_name(v: &impl serde::Serialize) -> String {
    serde_json::to_value(v)
        .ok()
        .and_then(|j| j.as_str().map(str::to_string))
        .unwrap_or_default()
}

/// A forward solve's curve as CSV: one row per sample; the joint's angle columns are named after it
/// (`hip_deg`, `knee_deg`).
pub fn forward_csv(joint: Joint, report: &ForwardReport) -> String {
    let name = joint.name();
    csv_table(
        &format!("stride_fraction,cam_angle_from_mark_deg,r2_m,theta3_deg,theta4_deg,{name}_deg,{name}_design_deg"),
        report.curve.iter().map(|p| {
            [
                p.stride_fraction,
                p.cam_angle_from_mark_deg,
                p.r2_m,
                p.theta3_deg,
                p.theta4_deg,
                p.hip_deg,
                p.hip_design_deg,
            ]
        }),
    )
}

/// A four-bar drive's comparison as CSV: one row per sample.
pub fn four_bar_csv(c: &DriveComparison) -> String {
    csv_table(
        "stride_fraction,crank_angle_deg,rocker_angle_deg,hip_deg,target_deg,error_deg,transmission_angle_deg",
        c.samples.iter().map(|s| {
            [
                s.stride_fraction,
                s.crank_angle_deg,
                s.rocker_angle_deg,
                s.hip_deg,
                s.target_deg,
                s.error_deg,
                s.transmission_angle_deg,
            ]
        }),
    )
}

/// A CSV table: the header, then one line per row of numbers written as Rust writes an `f64` (`{}`).
fn csv_table<const N: usize>(header: &str, rows: impl Iterator<Item = [f64; N]>) -> String {
    let mut t = format!("{header}\n");
    for row in rows {
        let cells: Vec<String> = row.iter().map(f64::to_string).collect();
        t.push_str(&cells.join(","));
        t.push('\n');
    }
    t
}
