//! The variants and release-timing studies for people.

use crate::math::dynamics::settings::Variant;
use crate::stages::walk::variants::{walking_energy_w_per_kg, ReleaseRow, VariantRow};

/// The variants side by side for people: one row each, the energy of walking, the ranking by power
/// ratio.
pub fn variants_text(rows: &[VariantRow]) -> String {
    let mut t = String::from(
        "variant             walks  power ratio  distance  mean power  peak GRF  stance  step   stride  hip |M| peak  hip |M| mean  hip |P| peak  clearance  scuffs  standing posture\n                           W/m (0-2 s)  m (0-2 s)  W          N         %       mm     mm      N*m           N*m           W             mm                 (largest angle)\n",
    );
    for r in rows {
        let p = &r.standing_posture;
        let standing = format!(
            "{} at {:.1} % ({:.1} deg)",
            if p.exists { "yes" } else { "no" },
            100.0 * p.stride_fraction,
            p.largest_angle_deg
        );
        t.push_str(&format!(
            "{:<19} {:<6} {:>11} {:>9} {:>11} {:>9} {:>7} {:>6} {:>7} {:>13} {:>13} {:>13} {:>10} {:>7}  {standing}\n",
            r.variant,
            if r.diverged.is_some() { "no" } else { "yes" },
            opt(r.power_ratio_w_per_m, 1.0, 1),
            opt(r.study_window_distance_m, 1.0, 3),
            opt(r.mean_mechanical_power_w, 1.0, 1),
            opt(r.peak_vertical_force_n, 1.0, 0),
            opt(r.stance_percent, 1.0, 1),
            opt(r.step_length_m, 1e3, 0),
            opt(r.stride_length_m, 1e3, 0),
            opt(r.hip_moment_peak_n_m, 1.0, 1),
            opt(r.hip_moment_mean_abs_n_m, 1.0, 1),
            opt(r.hip_power_peak_w, 1.0, 1),
            opt(r.min_swing_clearance_m, 1e3, 1),
            r.scuffs,
        ));
    }
    for r in rows.iter().filter(|r| r.diverged.is_some()) {
        t.push_str(&format!(
            "{}: {}\n",
            r.variant,
            r.diverged.as_deref().unwrap_or("")
        ));
    }
    if let Some(n) = rows
        .iter()
        .find(|r| r.variant == "normal" && r.diverged.is_none())
    {
        let w = walking_energy_w_per_kg(n.walking_speed_m_per_s);
        t.push_str(&format!(
            "\nenergy: natural walking at the simulated {:.3} m/s costs {:.2} W/kg metabolic (brief section 9: E0 / (1 - V/Vu)^2), {:.2} J/(kg*m); a reciprocating-orthosis user walks a third as fast at four times the energy per metre ({:.2} J/(kg*m))\n",
            n.walking_speed_m_per_s,
            w,
            w / n.walking_speed_m_per_s,
            4.0 * w / n.walking_speed_m_per_s
        ));
        for r in rows.iter().filter(|r| r.diverged.is_none()) {
            t.push_str(&format!(
                "  {:<19} mechanical cost of transport {:.2} J/(kg*m)\n",
                r.variant, r.mechanical_cost_of_transport_j_per_kg_m
            ));
        }
    }
    let ranked = {
        let mut v: Vec<&VariantRow> = rows
            .iter()
            .filter(|r| r.diverged.is_none() && r.power_ratio_w_per_m.is_finite())
            .collect();
        v.sort_by(|a, b| a.power_ratio_w_per_m.total_cmp(&b.power_ratio_w_per_m));
        v.iter().map(|r| r.variant).collect::<Vec<_>>().join(" < ")
    };
    t.push_str(&format!(
        "\nranking by power ratio (lower is better): {ranked}\nthe study chose foot release as the best trade-off: the knee-coupled variants have no standing posture and need computer control of the knee\n"
    ));
    t
}

/// A release-timing sweep for people: one row per start and duration (`stroke_m`: the release's stroke).
pub fn release_text(
    design_name: &str,
    variant: Variant,
    stroke_m: f64,
    rows: &[ReleaseRow],
) -> String {
    let mut t = format!(
        "{}: release timing of the {} PGO (stroke {:.1} mm)\nstart  duration  clearance mm  scuffs  largest scuff N  peak GRF N  step mm  power ratio W/m  outcome\n",
        design_name,
        variant.name(),
        1e3 * stroke_m
    );
    for r in rows {
        t.push_str(&format!(
            "{:>5.2}  {:>8.2}  {:>12}  {:>6}  {:>15}  {:>10}  {:>7}  {:>15}  {}\n",
            r.start_fraction,
            r.duration_fraction,
            opt(r.min_swing_clearance_m, 1e3, 1),
            r.scuffs,
            opt(r.scuff_peak_force_n, 1.0, 0),
            opt(r.peak_vertical_force_n, 1.0, 0),
            opt(r.step_length_m, 1e3, 0),
            opt(r.power_ratio_w_per_m, 1.0, 1),
            r.outcome.clone().unwrap_or_else(|| walked_outcome(r))
        ));
    }
    t
}

/// A release timing that walked, in words: "walks" forward, "steps backward" when the step (shown in whole
/// millimetres) is negative, and whether the swing clears the ground.
fn walked_outcome(r: &ReleaseRow) -> String {
    let gait = if (1e3 * r.step_length_m).round() < 0.0 {
        "steps backward"
    } else {
        "walks"
    };
    let swing = if r.scuffs == 0 {
        "clears the ground"
    } else {
        "scuffs in swing"
    };
    format!("{gait}, {swing}")
}

/// A scaled value with `decimals` decimals, or "-" when it is not finite; a value that rounds to zero
/// prints without a sign (the current PGO's step of -0.00001 m is "0", not "-0").
fn opt(v: f64, scale: f64, decimals: usize) -> String {
    if !v.is_finite() {
        return "-".into();
    }
    let text = format!("{:.*}", decimals, scale * v);
    let unsigned = text.trim_start_matches('-');
    if unsigned.bytes().all(|b| b == b'0' || b == b'.') {
        unsigned.to_string()
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(step_length_m: f64, scuffs: usize) -> ReleaseRow {
        ReleaseRow {
            start_fraction: 0.6,
            duration_fraction: 0.2,
            outcome: None,
            min_swing_clearance_m: 0.01,
            scuffs,
            scuff_peak_force_n: 0.0,
            peak_vertical_force_n: 800.0,
            step_length_m,
            power_ratio_w_per_m: 1.0,
        }
    }

    /// Issue 25 item 12: a timing whose step lands behind the other foot was reported as "walks".
    #[test]
    fn a_backward_step_is_not_called_walking() {
        assert_eq!(
            walked_outcome(&row(-0.12, 0)),
            "steps backward, clears the ground"
        );
        assert_eq!(walked_outcome(&row(0.35, 2)), "walks, scuffs in swing");
        // A step that shows as 0 mm (the current PGO's -0.00001 m) is not backward.
        assert_eq!(walked_outcome(&row(-1e-5, 0)), "walks, clears the ground");
        let text = release_text("d", Variant::FootRelease, 0.03, &[row(-0.12, 0)]);
        assert!(text.contains("steps backward"), "{text}");
    }
}
