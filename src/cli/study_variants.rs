//! `gaitcam study variants [DESIGN]`: the study's PGO variants walked side by side.

use super::{load, Failure, Outcome};
use crate::cli::printer::Printer;
use clap::{Args, ValueEnum};
use gaitcam::design::Override;
use gaitcam::dynamics::variants::{compare, walking_energy_w_per_kg, VariantRow};
use gaitcam::output::write_atomic;
use gaitcam::plot::{render_svg, Chart, Series};
use std::path::PathBuf;

/// Output format of the comparison.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum VariantsFormat {
    /// A table.
    Text,
    /// JSON (unit-suffixed names).
    Json,
}

#[derive(Debug, Args)]
pub struct VariantsArgs {
    /// The design file (TOML); without it, the built-in reference design.
    design: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    format: VariantsFormat,
    /// Write a bar chart of the power ratio and the peak hip moment (SVG).
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
}

fn opt(v: f64, scale: f64, decimals: usize) -> String {
    if v.is_finite() {
        format!("{:.*}", decimals, scale * v)
    } else {
        "-".into()
    }
}

fn text(rows: &[VariantRow]) -> String {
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

pub fn run(args: &VariantsArgs, set: &[Override], printer: &Printer) -> Result<Outcome, Failure> {
    let design = load(args.design.as_deref(), set)?;
    printer.progress("walking every variant");
    let rows = compare(&design)?;
    if let Some(path) = &args.plot {
        let bars = |pick: &dyn Fn(&VariantRow) -> f64| -> Vec<(f64, f64)> {
            rows.iter()
                .enumerate()
                .filter(|(_, r)| pick(r).is_finite())
                .flat_map(|(i, r)| [(i as f64, 0.0), (i as f64, pick(r))])
                .collect()
        };
        let chart = Chart {
            title: format!(
                "{}: variants ({})",
                design.name,
                rows.iter()
                    .enumerate()
                    .map(|(i, r)| format!("{i} = {}", r.variant))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            x_label: "variant".into(),
            y_label: "power ratio (W/m), peak hip moment (N*m)".into(),
            series: vec![
                Series::segments(
                    "power ratio, 0 to 2 s from rest (W/m)",
                    bars(&|r| r.power_ratio_w_per_m),
                ),
                Series::segments(
                    "peak |hip moment| (N*m)",
                    bars(&|r| r.hip_moment_peak_n_m)
                        .into_iter()
                        .map(|(x, y)| (x + 0.15, y))
                        .collect(),
                ),
            ],
            equal_aspect: false,
        };
        write_atomic(path, render_svg(&chart)?.as_bytes(), true)?;
        printer.note(&format!("chart written to {}", path.display()));
    }
    match args.format {
        VariantsFormat::Text => printer.result(&text(&rows)),
        VariantsFormat::Json => printer.result(&serde_json::to_string_pretty(
            &serde_json::json!({"design": design.name, "variants": rows}),
        )?),
    }
    Ok(if rows.iter().any(|r| r.diverged.is_some()) {
        Outcome::CheckFailed
    } else {
        Outcome::Ok
    })
}

/// A releasing variant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ReleasingVariant {
    /// Knee locked, hip cam, foot release (the reference).
    FootRelease,
    /// Hip and knee cams and foot release.
    FootKneeRelease,
}

#[derive(Debug, Args)]
pub struct ReleaseArgs {
    /// The design file (TOML); without it, the built-in reference design.
    design: Option<PathBuf>,
    /// The variant walked.
    #[arg(long, value_enum, default_value = "foot-release")]
    variant: ReleasingVariant,
    /// Release starts, stride fractions of the leg's own cycle.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "0.35,0.4,0.45,0.5,0.55,0.6"
    )]
    starts: Vec<f64>,
    /// Release durations, stride fractions.
    #[arg(long, value_delimiter = ',', default_value = "0.3,0.36")]
    durations: Vec<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    format: VariantsFormat,
}

pub fn run_release(
    args: &ReleaseArgs,
    set: &[Override],
    printer: &Printer,
) -> Result<Outcome, Failure> {
    for (name, list) in [("--starts", &args.starts), ("--durations", &args.durations)] {
        if let Some(bad) = list.iter().find(|x| {
            !(x.is_finite() && **x >= 0.0 && **x < 1.0) || (name == "--durations" && **x <= 0.0)
        }) {
            return Err(Failure(format!(
                "{name}: every value must be a stride fraction in (0, 1), got {bad}"
            )));
        }
        if list.len() > 50 {
            return Err(Failure(format!(
                "{name}: at most 50 values, got {}",
                list.len()
            )));
        }
    }
    let design = load(args.design.as_deref(), set)?;
    let variant = match args.variant {
        ReleasingVariant::FootRelease => gaitcam::dynamics::settings::Variant::FootRelease,
        ReleasingVariant::FootKneeRelease => gaitcam::dynamics::settings::Variant::FootKneeRelease,
    };
    printer.progress("walking every release timing");
    let swing = 1.0 - design.gait.toe_off_fraction;
    let rows = gaitcam::dynamics::variants::release_sweep(
        &design,
        variant,
        &args.starts,
        &args.durations,
        swing,
    )?;
    match args.format {
        VariantsFormat::Json => printer.result(&serde_json::to_string_pretty(
            &serde_json::json!({"design": design.name, "variant": variant.name(), "timings": rows}),
        )?),
        VariantsFormat::Text => {
            let mut t = format!(
                "{}: release timing of the {} PGO (stroke {:.1} mm)\nstart  duration  clearance mm  scuffs  largest scuff N  peak GRF N  step mm  power ratio W/m  outcome\n",
                design.name,
                variant.name(),
                1e3 * design.dynamics.orthosis.stroke_m
            );
            for r in &rows {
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
                    r.outcome.as_deref().unwrap_or(if r.scuffs == 0 {
                        "walks, clears the ground"
                    } else {
                        "walks, scuffs in swing"
                    })
                ));
            }
            printer.result(&t);
        }
    }
    Ok(Outcome::Ok)
}
