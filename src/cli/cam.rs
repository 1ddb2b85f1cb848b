//! `gaitcam cam DESIGN`: the hip cam of each leg with every kinematic check, and the knee cam of each leg
//! when the design has a `[knee-cam]`.

use super::{Failure, Format, Outcome};
use crate::cli::printer::Printer;
use clap::{Args, ValueEnum};
use gaitcam::core::legs::Leg;
use gaitcam::design::{load_design, DesignSource, Override};
use gaitcam::io::output::{check_replaceable, refuse_inputs_inside, replace_folder, OutputFile};
use gaitcam::render::charts::cam::cam_charts;
use gaitcam::render::text::cam::report_text;
use gaitcam::stages::analysis::{Analysis, Scope};
use gaitcam::stages::cam::{infeasible_report, points_csv};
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

pub fn run(args: &CamArgs, set: &[Override], printer: &Printer) -> Result<Outcome, Failure> {
    let mut set = set.to_vec();
    if let Some(n) = args.samples {
        set.push(Override::from_option(
            format!("--samples {n}"),
            "hip-cam.samples",
            n.to_string(),
        ));
    }
    let source = match args.design.as_deref() {
        Some(p) => DesignSource::from_path(p)?,
        None => DesignSource::builtin(),
    };
    let design = load_design(&source, &set)?;
    if let Some(dir) = &args.plot {
        refuse_inputs_inside(dir, &design.input_files(&source))?;
        check_replaceable(dir)?;
    }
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
                printer.json(
                    "the cam report",
                    &infeasible_report(&design.name, infeasible),
                )?;
            }
            printer.error(&format!("infeasible design: {infeasible}"));
            return Ok(Outcome::CheckFailed);
        }
    };
    // The stages drawn and listed: the hip's, then the knee's when it could be made.
    let knee_stage = analysis.knee.as_ref().and_then(|k| k.cams.as_ref().ok());
    let stages: Vec<_> = std::iter::once((settings, stage))
        .chain(
            analysis
                .knee
                .as_ref()
                .zip(knee_stage)
                .map(|(k, s)| (&k.settings, s)),
        )
        .collect();
    let mut charts = Vec::new();
    if args.plot.is_some() {
        for (settings, stage) in &stages {
            for leg in &stage.legs {
                charts.extend(
                    cam_charts(&design.name, settings, leg, design.gait.toe_off_fraction)?
                        .into_iter()
                        .map(|(name, svg)| OutputFile {
                            name,
                            bytes: svg.into_bytes(),
                        }),
                );
            }
        }
    }
    let mut report = stage.report(&design.name);
    if let Some(knee) = &analysis.knee {
        report = knee.joined_report(report);
    }
    match args.format {
        Format::Json => printer.json("the cam report", &report)?,
        Format::Csv => {
            for (_, stage) in &stages {
                for leg in &stage.legs {
                    printer.csv("the cam points", &points_csv(leg))?;
                }
            }
        }
        Format::Text => printer.result(&report_text(&report)),
    }
    if let Some(dir) = &args.plot {
        let about = format!(
            "gaitcam cam --plot, design {}, hash {}",
            design.name, design.content_hash
        );
        replace_folder(dir, &charts, &about)?;
        printer.note(&format!(
            "{} plots written to {}",
            charts.len(),
            dir.display()
        ));
    }
    Ok(if analysis.all_pass() {
        Outcome::Ok
    } else {
        Outcome::CheckFailed
    })
}
