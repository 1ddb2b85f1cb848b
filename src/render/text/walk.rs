//! The run rendered for people and programs: `dynamics.json` (units in the field names), the time series
//! CSV (one row per output sample, fixed precision) and the text table with the study's and the measured
//! figures beside gaitcam's.

use crate::core::legs::Leg;
use crate::math::dynamics::figures::{Contact, Figures, JointFigures};
use crate::math::dynamics::settings::{ContactPoint, FrictionLaw};
use crate::math::dynamics::{FrictionRun, Simulation, StudyWindow};
use serde::Serialize;
use std::fmt::Write;

/// One figure beside the study's simulation and the measured value (brief section 7).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// What.
    pub quantity: &'static str,
    /// Unit of the three values.
    pub unit: &'static str,
    /// gaitcam's value; `None` when the walk could not give it (the reason in the figures'
    /// `not_evaluated`), and then left out of the JSON.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gaitcam: Option<f64>,
    /// The study's simulated value, where it gives one.
    pub study_simulated: Option<f64>,
    /// The measured or literature value, where there is one.
    pub measured: Option<f64>,
    /// Where the measured value comes from.
    pub measured_source: &'static str,
}

/// The comparison table of a run: for normal walking the brief's section 7 figures; for the foot-release
/// PGO the study's hip loads (section 4, full design model); the other variants have no published figures.
pub fn comparisons(
    f: &Figures,
    w: &StudyWindow,
    variant: crate::math::dynamics::settings::Variant,
) -> Vec<Comparison> {
    use crate::math::dynamics::settings::Variant;
    if variant != Variant::Normal {
        let study = |x: f64| (variant == Variant::FootRelease).then_some(x);
        let row = |quantity, unit, gaitcam: f64, s: Option<f64>| Comparison {
            quantity,
            unit,
            gaitcam: Some(gaitcam),
            study_simulated: s,
            measured: None,
            measured_source: "",
        };
        return vec![
            row(
                "peak vertical ground force",
                "N",
                f.peak_vertical_force_n,
                None,
            ),
            row("stance", "% of stride", f.stance_percent, None),
            row(
                "peak propulsive force",
                "N",
                f.peak_propulsive_force_n,
                None,
            ),
            row("peak braking force", "N", f.peak_braking_force_n, None),
            row(
                "simulated step length at heel strike",
                "m",
                f.step_length_m,
                None,
            ),
            Comparison {
                gaitcam: f.stride_length_m,
                ..row("simulated stride length", "m", 0.0, None)
            },
            row("walking speed", "m/s", f.walking_speed_m_per_s, None),
            row("maximum penetration", "mm", 1e3 * f.max_penetration_m, None),
            row("peak hip moment", "N*m", f.hip_moment_peak_n_m, study(77.5)),
            row(
                "mean mechanical power",
                "W",
                f.mean_mechanical_power_w,
                None,
            ),
            row(
                "power ratio, 0 to 2 s from rest",
                "W/m",
                w.power_ratio_w_per_m,
                None,
            ),
        ];
    }
    let row = |quantity, unit, gaitcam: f64, study, measured, src| Comparison {
        quantity,
        unit,
        gaitcam: Some(gaitcam),
        study_simulated: study,
        measured,
        measured_source: src,
    };
    vec![
        row(
            "peak vertical ground force",
            "N",
            f.peak_vertical_force_n,
            Some(849.5),
            Some(795.27),
            "Winter's data scaled to 73.5 kg",
        ),
        row(
            "stance",
            "% of stride",
            f.stance_percent,
            Some(60.0),
            Some(64.0),
            "Winter",
        ),
        row(
            "peak propulsive force",
            "N",
            f.peak_propulsive_force_n,
            Some(187.0),
            Some(161.0),
            "Winter",
        ),
        row(
            "peak braking force",
            "N",
            f.peak_braking_force_n,
            None,
            None,
            "",
        ),
        row(
            "double support",
            "% of stride",
            f.double_support_percent,
            None,
            None,
            "",
        ),
        row(
            "simulated step length at heel strike",
            "m",
            f.step_length_m,
            Some(0.4673),
            None,
            "",
        ),
        Comparison {
            gaitcam: f.stride_length_m,
            ..row("simulated stride length", "m", 0.0, Some(1.0429), None, "")
        },
        row(
            "walking speed",
            "m/s",
            f.walking_speed_m_per_s,
            None,
            Some(1.325),
            "Winter's subject (1.62 m, 1.14 s strides)",
        ),
        row(
            "maximum penetration",
            "mm",
            1e3 * f.max_penetration_m,
            Some(43.0),
            None,
            "",
        ),
        row(
            "centre of mass rise and fall",
            "mm",
            1e3 * f.com_rise_and_fall_m,
            Some(21.9),
            Some(50.0),
            "literature, about",
        ),
        row(
            "mean mechanical power",
            "W",
            f.mean_mechanical_power_w,
            None,
            Some(77.5),
            "a quarter of 310 W metabolic at 82 m/min",
        ),
        row(
            "vertical force RMS vs Winter",
            "body weights",
            f.vertical_force_rms_vs_winter_bw,
            None,
            None,
            "",
        ),
        row(
            "power ratio, 0 to 2 s from rest",
            "W/m",
            w.power_ratio_w_per_m,
            None,
            None,
            "",
        ),
    ]
}

/// `dynamics.json`.
#[derive(Debug, Serialize)]
pub struct DynamicsJson<'a> {
    /// Design name.
    pub design: &'a str,
    /// The walking variant.
    pub variant: &'static str,
    /// "semi-implicit" or "radau".
    pub integrator: crate::math::dynamics::settings::Integrator,
    /// Fixed step used, s.
    pub step_s: Option<f64>,
    /// Steps taken.
    pub steps: usize,
    /// Strides simulated (the first discarded).
    pub strides: usize,
    /// Stride period, s.
    pub stride_period_s: f64,
    /// The friction law.
    pub friction: FrictionLaw,
    /// The scaled body.
    pub body: &'a crate::math::dynamics::body::Body,
    /// The body model's leg: hip joint to sole, leg straight, without the footplate (Hanavan segments
    /// scaled to the stature), m. Not the design's `body.leg-length` (the kinematic step length's L).
    pub leg_length_m: f64,
    /// The body model's leg standing on the orthosis' footplate stack: hip joint to the bottom of the
    /// stack, m (PGO variants only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub leg_length_on_footplate_m: Option<f64>,
    /// Sole inclination used, deg (toe up positive).
    pub sole_inclination_deg: f64,
    /// Whether it was chosen to make the foot flat at mid-stance.
    pub sole_inclination_auto: bool,
    /// The contact points.
    pub contact_points: &'a [ContactPoint],
    /// The figures.
    pub figures: &'a Figures,
    /// The study's window from rest.
    pub study_window: &'a StudyWindow,
    /// The walk with each friction law.
    pub friction_laws: &'a [FrictionRun],
    /// gaitcam beside the study and the measurements.
    pub comparison: Vec<Comparison>,
    /// Every stance.
    pub stances: &'a [Contact],
    /// Every scuff.
    pub scuffs: &'a [Contact],
    /// Joint moments and powers.
    pub joints: &'a [JointFigures],
    /// Notes on the inputs.
    pub notes: &'a [String],
}

/// The JSON value of a run.
pub fn json<'a>(design: &'a str, sim: &'a Simulation) -> DynamicsJson<'a> {
    DynamicsJson {
        design: if design.is_empty() { "design" } else { design },
        variant: sim.model.variant.name(),
        integrator: sim.settings.integrator,
        step_s: sim.step_s,
        steps: sim.steps,
        strides: sim.settings.strides,
        stride_period_s: sim.model.stride_s,
        friction: sim.model.friction,
        body: &sim.model.body,
        leg_length_m: sim.model.body.leg_length_m(),
        leg_length_on_footplate_m: sim
            .model
            .orthosis
            .map(|o| sim.model.body.leg_length_m() + o.plate_stack_m),
        sole_inclination_deg: sim.model.inclination_rad.to_degrees(),
        sole_inclination_auto: sim.model.sole.inclination_rad.is_none(),
        contact_points: &sim.model.sole.points,
        figures: &sim.figures,
        study_window: &sim.study_window,
        friction_laws: &sim.friction_runs,
        comparison: comparisons(&sim.figures, &sim.study_window, sim.model.variant),
        stances: &sim.stances,
        scuffs: &sim.scuffs,
        joints: &sim.joints,
        notes: &sim.notes,
    }
}

/// The time series, one row per output sample.
pub fn csv(sim: &Simulation) -> String {
    let mut out =
        String::from("t_s,stride,hip_x_m,hip_y_m,hip_vx_m_per_s,hip_vy_m_per_s,com_x_m,com_y_m");
    for leg in sim.model.leg_order.map(Leg::name) {
        let _ = write!(
            out,
            ",{leg}_fx_n,{leg}_fy_n,{leg}_cop_x_m,{leg}_penetration_m"
        );
    }
    for leg in sim.model.leg_order.map(Leg::name) {
        for j in crate::math::dynamics::figures::JOINTS {
            let _ = write!(out, ",{leg}_{j}_deg");
        }
        for j in crate::math::dynamics::figures::JOINTS {
            let _ = write!(out, ",{leg}_{j}_moment_n_m");
        }
        for j in crate::math::dynamics::figures::JOINTS {
            let _ = write!(out, ",{leg}_{j}_power_w");
        }
    }
    out.push_str(",balance_torque_n_m\n");
    // Fixed decimals from the rounded integer: a value that rounds to zero is "0.0000", never "-0.0000".
    let f = crate::core::units::decimal::fixed;
    for s in &sim.samples {
        let stride = (s.t_s / sim.model.stride_s + 1e-9).floor() as usize + 1;
        let _ = write!(out, "{},{stride}", f(s.t_s, 4));
        for v in [
            s.hip.x_m,
            s.hip.y_m,
            s.hip.vx_m_per_s,
            s.hip.vy_m_per_s,
            s.com_m.x,
            s.com_m.y,
        ] {
            let _ = write!(out, ",{}", f(v, 6));
        }
        for l in &s.legs {
            let cop = l.cop_x_m.map(|x| f(x, 6)).unwrap_or_default();
            let _ = write!(
                out,
                ",{},{},{cop},{}",
                f(l.ground_force_n.x, 3),
                f(l.ground_force_n.y, 3),
                f(l.penetration_m, 6)
            );
        }
        for (l, pose) in s.legs.iter().zip(&s.poses) {
            let j = &pose.joints;
            for a in [j.hip, j.knee, j.ankle] {
                let _ = write!(out, ",{}", f(a.value_rad.to_degrees(), 4));
            }
            for m in l.moments_n_m {
                let _ = write!(out, ",{}", f(m, 4));
            }
            for p in l.powers_w {
                let _ = write!(out, ",{}", f(p, 4));
            }
        }
        let _ = writeln!(out, ",{}", f(s.balance_torque_n_m, 4));
    }
    out
}

fn opt(v: Option<f64>, decimals: usize) -> String {
    v.map(|x| format!("{x:.decimals$}"))
        .unwrap_or_else(|| "-".into())
}

/// The text report.
pub fn text(design: &str, sim: &Simulation) -> String {
    let f = &sim.figures;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "walking dynamics, {design}: {}, {} strides of {:.3} s (first discarded), {} friction, {} integration ({} steps{})",
        match sim.model.variant {
            crate::math::dynamics::settings::Variant::Normal => "normal walking".to_string(),
            crate::math::dynamics::settings::Variant::CurrentPgo => "the current PGO (four-bar hip, knee cam, one leg at a time; orthosis masses, plate stack and four-bar from the design; assumed unless given)".to_string(),
            v => format!("the {} PGO (orthosis masses, plate stack and release from the design; masses assumed unless given)", v.name()),
        },
        sim.settings.strides,
        sim.model.stride_s,
        sim.model.friction.name(),
        match sim.settings.integrator {
            crate::math::dynamics::settings::Integrator::SemiImplicit => "semi-implicit",
            crate::math::dynamics::settings::Integrator::Radau => "Radau IIA",
        },
        sim.steps,
        sim.step_s.map(|h| format!(" of {:.3} ms", 1e3 * h)).unwrap_or_default()
    );
    let b = &sim.model.body;
    let _ = writeln!(
        out,
        "body {:.1} kg, {:.3} m; body model's leg, hip joint to sole {:.1} mm{}; sole: {} points from {:.1} mm behind to {:.1} mm ahead of the ankle, inclined {}{}",
        b.mass_kg,
        b.stature_m,
        1e3 * b.leg_length_m(),
        sim.model.orthosis.map_or(String::new(), |o| format!(
            " ({:.1} mm to the bottom of the {:.1} mm footplate stack)",
            1e3 * (b.leg_length_m() + o.plate_stack_m),
            1e3 * o.plate_stack_m
        )),
        sim.model.points(),
        1e3 * -sim.model.sole.points.first().map(|p| p.along_sole_m).unwrap_or(0.0),
        1e3 * sim.model.sole.points.last().map(|p| p.along_sole_m).unwrap_or(0.0),
        inclination_text(sim.model.inclination_rad),
        if sim.model.sole.inclination_rad.is_none() { " (flat at mid-stance)" } else { "" }
    );
    let _ = writeln!(
        out,
        "\n{:<37} {:>13} {:>12} {:>12}  unit",
        "figure", "gaitcam", "study (sim)", "measured"
    );
    for c in comparisons(f, &sim.study_window, sim.model.variant) {
        let dec = if c.unit == "m" || c.unit == "body weights" || c.unit == "m/s" {
            4
        } else {
            1
        };
        let _ = writeln!(
            out,
            "{:<37} {:>13} {:>12} {:>12}  {}{}",
            c.quantity,
            c.gaitcam
                .map_or("not evaluated".to_string(), |v| format!("{v:.dec$}")),
            opt(c.study_simulated, dec),
            opt(c.measured, dec),
            c.unit,
            if c.measured_source.is_empty() {
                String::new()
            } else {
                format!(" (measured: {})", c.measured_source)
            }
        );
    }
    let _ = writeln!(
        out,
        "\nheel strike at {:.1} % and toe-off at {:.1} % of each leg's gait cycle; slip {:.1} mm per stance; {} scuffs in swing (largest {:.1} N)",
        100.0 * f.heel_strike_fraction,
        100.0 * f.toe_off_fraction,
        1e3 * f.slip_per_stance_m,
        f.scuffs,
        f.scuff_peak_force_n
    );
    for r in &sim.friction_runs {
        let _ = writeln!(
            out,
            "friction {:<15} slip {:6.1} mm per stance, peak braking {:6.1} N, propulsive {:6.1} N, vertical {:6.1} N",
            r.law,
            1e3 * r.slip_per_stance_m,
            r.peak_braking_force_n,
            r.peak_propulsive_force_n,
            r.peak_vertical_force_n
        );
    }
    let _ = writeln!(
        out,
        "balance torque peak {:.1} N*m (mean |.| {:.1}); study window {:.1} s from rest: {:.3} m walked, {:.1} W mean, power ratio {:.1} W/m",
        f.balance_torque_peak_n_m,
        f.balance_torque_mean_abs_n_m,
        sim.study_window.duration_s,
        sim.study_window.distance_m,
        sim.study_window.mean_power_w,
        sim.study_window.power_ratio_w_per_m
    );
    for n in &f.not_evaluated {
        let _ = writeln!(out, "{}: {}", n.figure, n.reason);
    }
    for n in &sim.notes {
        let _ = writeln!(out, "note: {n}");
    }
    let _ = writeln!(
        out,
        "\n{:<6} {:<6} {:>14} {:>14} {:>12} {:>12}",
        "leg", "joint", "|M| peak N*m", "|M| mean N*m", "|P| peak W", "P mean W"
    );
    for j in &sim.joints {
        let _ = writeln!(
            out,
            "{:<6} {:<6} {:>14.1} {:>14.1} {:>12.1} {:>12.1}",
            j.leg.name(),
            j.joint,
            j.moment_peak_n_m,
            j.moment_mean_abs_n_m,
            j.power_peak_w,
            j.power_mean_w
        );
    }
    out
}

/// The sole's inclination in words: "1.99 deg toe down" for -1.99 deg (toe up is positive), "0.00 deg"
/// when it rounds to zero (never a signed zero).
fn inclination_text(inclination_rad: f64) -> String {
    let deg = inclination_rad.to_degrees();
    let shown = format!("{:.2}", deg.abs());
    if shown == "0.00" {
        "0.00 deg".into()
    } else if deg > 0.0 {
        format!("{shown} deg toe up")
    } else {
        format!("{shown} deg toe down")
    }
}

/// Every file of a run: `dynamics.json`, `dynamics.csv` and the charts, as (name, bytes).
pub fn files(
    design: &str,
    sim: &Simulation,
) -> Result<Vec<(String, Vec<u8>)>, crate::io::plot::PlotError> {
    let mut json_text = serde_json::to_string_pretty(&json(design, sim)).unwrap_or_default();
    json_text.push('\n');
    let mut out = vec![
        ("dynamics.json".to_string(), json_text.into_bytes()),
        ("dynamics.csv".to_string(), csv(sim).into_bytes()),
    ];
    for (name, svg) in crate::render::charts::walk::charts(design, sim)? {
        out.push((name, svg.into_bytes()));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::inclination_text;

    #[test]
    fn a_sole_inclined_toe_down_reads_toe_down_without_a_sign() {
        assert_eq!(
            inclination_text((-1.99f64).to_radians()),
            "1.99 deg toe down"
        );
        assert_eq!(inclination_text(2.5f64.to_radians()), "2.50 deg toe up");
        assert_eq!(inclination_text(-1e-9), "0.00 deg");
    }
}
