//! The tolerance study for people (text) and per sample (CSV).

use crate::study::tolerance::as_built::Feature;
use crate::study::tolerance::statistics::Quantiles;
use crate::study::tolerance::study::ToleranceStudy;

/// One quantile row: name, unit, min, 5, 50, 95, 99 %, max, mean.
fn quantile_row(name: &str, unit: &str, q: &Quantiles, scale: f64, decimals: usize) -> String {
    let cell = |v: f64| format!("{:>10.*}", decimals, v * scale);
    format!(
        "{:<28} {:<5} {} {} {} {} {} {} {}\n",
        name,
        unit,
        cell(q.min),
        cell(q.p5),
        cell(q.p50),
        cell(q.p95),
        cell(q.p99),
        cell(q.max),
        cell(q.mean)
    )
}

/// The study as text: tolerances, nominal, quantiles, worst case and the ranking.
pub fn tolerance_text(s: &ToleranceStudy) -> String {
    let mut t = format!(
        "tolerance study of {}: {} leg, {} samples, seed {}, {} stride points\n",
        s.design, s.leg, s.samples, s.seed, s.stride_points
    );
    t.push_str(&format!("deviations: {}\n", s.distribution));
    t.push_str("tolerances (+- unless noted):\n");
    for r in &s.tolerances {
        let note = if r.key == "guide-clearance" {
            " largest diametral clearance"
        } else {
            ""
        };
        let assumed = if r.assumed { " (assumed default)" } else { "" };
        t.push_str(&format!(
            "  {:<16} {:>8.4} mm{note}{assumed}\n",
            r.key,
            1e3 * r.tolerance_m
        ));
    }
    let n = &s.nominal;
    t.push_str(&format!(
        "nominal: hip {:.3} .. {:.3} deg, peak pressure angle {:.3} deg, step length {:.4} m, \
         forward solve vs design {:.2e} deg\n",
        n.hip_min_deg,
        n.hip_max_deg,
        n.pressure_angle_peak_deg,
        n.step_length_m,
        n.deviation_from_design_deg
    ));
    t.push_str(&format!(
        "samples solved {}, failed {}{}\n",
        s.solved_samples,
        s.failed_samples,
        s.first_failure
            .as_ref()
            .map(|f| format!(" (first: {f})"))
            .unwrap_or_default()
    ));
    t.push_str(&format!(
        "{:<28} {:<5} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10}\n",
        "per sample", "unit", "min", "5 %", "50 %", "95 %", "99 %", "max", "mean"
    ));
    t.push_str(&quantile_row(
        "peak |hip error|",
        "deg",
        &s.hip_error_peak_deg,
        1.0,
        4,
    ));
    t.push_str(&quantile_row(
        "peak |pressure angle|",
        "deg",
        &s.pressure_angle_peak_deg,
        1.0,
        3,
    ));
    t.push_str(&quantile_row("step length", "m", &s.step_length_m, 1.0, 5));
    t.push_str(&quantile_row(
        "step length - nominal",
        "mm",
        &s.step_length_error_m,
        1e3,
        3,
    ));
    t.push_str(&quantile_row(
        "backlash at the hip",
        "deg",
        &s.backlash_deg,
        1.0,
        4,
    ));
    t.push_str(&format!(
        "pressure angle over the {:.1} deg limit in {} of {} samples; backlash {:.4} deg per mm of guide clearance\n",
        s.pressure_angle_limit_deg,
        s.samples_over_pressure_angle_limit,
        s.solved_samples,
        s.backlash_per_clearance_deg_per_mm
    ));
    let w = &s.worst_case;
    let corner: Vec<String> = w
        .worst_corner
        .deviations_m
        .iter()
        .map(|(f, d)| format!("{} {:+.4} mm", f.key(), 1e3 * d))
        .collect();
    t.push_str(&format!(
        "worst case ({} corners per leg, {} failed): peak |hip error| {:.4} deg (first order {:.4} deg), \
         peak pressure angle {:.3} deg, step length {:.5} .. {:.5} m, backlash {:.4} deg\n",
        w.corners,
        w.failed_corners,
        w.hip_error_peak_deg,
        w.linear_hip_error_peak_deg,
        w.pressure_angle_peak_deg,
        w.step_length_min_m,
        w.step_length_max_m,
        w.backlash_deg
    ));
    t.push_str(&format!("worst corner: {}\n", corner.join(", ")));
    t.push_str(&format!("sensitivity ({}):\n", s.sensitivity_method));
    t.push_str(&format!(
        "{:>4} {:<16} {:<24} {:>9} {:>12} {:>8} {:>12} {:>12}\n",
        "rank", "tolerance", "", "+- (mm)", "deg/mm", "at t", "hip (deg)", "FD deg/mm"
    ));
    for r in &s.sensitivity {
        t.push_str(&format!(
            "{:>4} {:<16} {:<24} {:>9.4} {:>12.4} {:>8.3} {:>12.5} {:>12.4}\n",
            r.rank,
            r.feature.key(),
            r.description,
            1e3 * r.tolerance_m,
            r.peak_deg_per_mm,
            r.at_stride_fraction,
            r.contribution_deg,
            r.finite_difference_peak_deg_per_mm
        ));
    }
    if let Some(first) = s.sensitivity.first() {
        t.push_str(&format!(
            "tighten first: {} ({}), {:.5} deg of hip error at its tolerance\n",
            first.feature.key(),
            first.description,
            first.contribution_deg
        ));
    }
    t
}

/// One row per sample: the draws of the studied leg (mm), the clearance, the figures or the reason.
pub fn tolerance_csv(s: &ToleranceStudy) -> String {
    let mut out = String::from("sample");
    for f in Feature::ALL {
        out.push_str(&format!(",{}_mm", f.key().replace('-', "_")));
    }
    out.push_str(
        ",guide_clearance_mm,hip_error_peak_deg,hip_error_peak_at,pressure_angle_peak_deg,\
         step_length_m,backlash_deg,failure\n",
    );
    for r in &s.sample_rows {
        out.push_str(&r.index.to_string());
        for d in r.draws.leg(s.leg) {
            out.push_str(&format!(",{:.9}", 1e3 * d));
        }
        out.push_str(&format!(",{:.9}", 1e3 * r.draws.guide_clearance_m));
        match &r.figures {
            Ok(f) => out.push_str(&format!(
                ",{:.9},{:.6},{:.9},{:.9},{:.9},\n",
                f.hip_error_peak_rad.to_degrees(),
                f.hip_error_peak_at,
                f.pressure_angle_peak_rad.to_degrees(),
                f.step_length_m,
                f.backlash_rad.to_degrees()
            )),
            Err(stop) => out.push_str(&format!(
                ",,,,,,\"{}\"\n",
                stop.to_string().replace('"', "'")
            )),
        }
    }
    out
}
