//! `gaitcam cam DESIGN`: the hip cam of each leg with every kinematic check.

use super::{load, Failure, Format, Outcome};
use crate::cli::printer::Printer;
use clap::{Args, ValueEnum};
use gaitcam::analysis::{Analysis, Scope};
use gaitcam::cam::{cam_charts, points_csv, CamLegSummary};
use gaitcam::design::Override;
use gaitcam::output::write_atomic;
use gaitcam::trajectory::Leg;
use std::path::PathBuf;

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum LegChoice {
    Left,
    Right,
    Both,
}

#[derive(Debug, Args)]
pub struct CamArgs {
    /// The design file (TOML); without it, the built-in reference design.
    design: Option<PathBuf>,
    /// Which leg's cam.
    #[arg(long, value_enum, default_value = "both")]
    leg: LegChoice,
    /// Samples per stride (overrides hip-cam.samples).
    #[arg(long)]
    samples: Option<usize>,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    /// Write SVG plots (profile, r2, pressure angle, transmission angle, SVAJ) to this folder.
    #[arg(long)]
    plot: Option<PathBuf>,
}

pub fn run(args: &CamArgs, set: &[Override], printer: &Printer) -> Result<Outcome, Failure> {
    let mut set = set.to_vec();
    if let Some(n) = args.samples {
        set.push(Override {
            path: "hip-cam.samples".into(),
            value: n.to_string(),
        });
    }
    let design = load(args.design.as_deref(), &set)?;
    let legs: Vec<Leg> = match args.leg {
        LegChoice::Left => vec![Leg::Left],
        LegChoice::Right => vec![Leg::Right],
        LegChoice::Both => Leg::BOTH.to_vec(),
    };
    let analysis = Analysis::of(&design, &Scope::cams(&legs))?;
    let settings = &analysis.cam_settings;
    let stage = match &analysis.cams {
        Ok(s) => s,
        Err(infeasible) => {
            if args.format == Format::Json {
                printer.result(&serde_json::to_string_pretty(&serde_json::json!({"design": design.name, "feasible": false, "reason": infeasible.to_string(), "diagnostic": infeasible}))?);
            }
            printer.error(&format!("infeasible design: {infeasible}"));
            return Ok(Outcome::CheckFailed);
        }
    };
    let mut charts = Vec::new();
    if args.plot.is_some() {
        for leg in &stage.legs {
            charts.extend(cam_charts(
                &design.name,
                &settings,
                leg,
                design.gait.toe_off_fraction,
            )?);
        }
    }
    let report = stage.report(&design.name);
    match args.format {
        Format::Json => printer.result(&serde_json::to_string_pretty(&report)?),
        Format::Csv => {
            for leg in &stage.legs {
                printer.result(&points_csv(leg));
            }
        }
        Format::Text => {
            let mut text = String::new();
            for l in &report.legs {
                text.push_str(&leg_text(l));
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
            printer.result(&text);
        }
    }
    if let Some(dir) = &args.plot {
        for (name, svg) in &charts {
            write_atomic(&dir.join(name), svg.as_bytes(), true)?;
        }
        printer.note(&format!(
            "{} plots written to {}",
            charts.len(),
            dir.display()
        ));
    }
    Ok(if stage.all_pass() {
        Outcome::Ok
    } else {
        Outcome::CheckFailed
    })
}

/// A leg's figures and checks as a text table.
pub fn leg_text(l: &CamLegSummary) -> String {
    let mut t = format!(
        "{} leg hip cam ({} samples, turns {}; t = 0 at cam angle {:.1} deg, heel strike at t = {:.3}, cam angle {:.1} deg)\n  r2 {:.3} .. {:.3} mm, roller radius {:.3} mm, base circle {:.3} mm, groove outer radius {:.3} mm, cam outer radius {:.3} mm\n  |pressure angle| max {:.2} deg, pitch radius of curvature min {:.3} mm, transmission angle {:.2} .. {:.2} deg, Newton iterations max {}\n  follower |v| max {:.4} m/s, |a| max {:.3} m/s^2, |jerk| max {:.2} m/s^3\n",
        l.leg.name(),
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
    t.push_str(&super::printer::check_table(&l.checks));
    t
}
