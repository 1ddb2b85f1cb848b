//! `gaitcam cam DESIGN`: the hip cam of each leg with every kinematic check, and the knee cam of each leg
//! when the design has a `[knee-cam]` (`gaitcam::jobs::cam`).

use super::{load_with_source, Format, Outcome};
use crate::cli::printer::Printer;
use clap::{Args, ValueEnum};
use gaitcam::core::legs::Leg;
use gaitcam::design::Override;
use gaitcam::jobs::cam::{cam, Cams};
use gaitcam::render::text::cam::report_text;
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
    /// Write SVG plots (profile, r2, pressure angle, transmission angle, SVAJ) as this folder, replaced
    /// whole (a folder holding files of your own is refused).
    #[arg(long)]
    plot: Option<PathBuf>,
}

pub fn run(args: &CamArgs, set: &[Override], printer: &Printer) -> anyhow::Result<Outcome> {
    let mut set = set.to_vec();
    if let Some(n) = args.samples {
        let value = n.to_string();
        set.push(Override::from_option(
            format!("--samples {n}"),
            "hip-cam.samples",
            value,
        ));
    }
    let (design, source) = load_with_source(args.design.as_deref(), &set)?;
    let legs: Vec<Leg> = match args.leg {
        LegChoice::Left => vec![Leg::Left],
        LegChoice::Right => vec![Leg::Right],
        LegChoice::Both => Leg::BOTH.to_vec(),
    };
    let made = cam(&design, &source, &legs, args.plot.as_deref())?;
    let (report, points_csv, plots, passes) = match made {
        Cams::Infeasible { report, message } => {
            if args.format == Format::Json {
                printer.json("the cam report", &report)?;
            }
            printer.error(&message);
            return Ok(Outcome::CheckFailed);
        }
        Cams::Made {
            report,
            points_csv,
            plots,
            passes,
        } => (report, points_csv, plots, passes),
    };
    match args.format {
        Format::Json => printer.json("the cam report", &report)?,
        Format::Csv => {
            for table in &points_csv {
                printer.csv("the cam points", table)?;
            }
        }
        Format::Text => printer.result(&report_text(&report)),
    }
    if let Some((dir, n)) = plots {
        printer.note(&format!("{n} plots written to {}", dir.display()));
    }
    Ok(Outcome::of(passes))
}
