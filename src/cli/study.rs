//! `gaitcam study ...`: what a design does when something changes (`gaitcam::jobs::study`).
//!
//! - `step-length`: keep the cams, change one link length or pivot coordinate by a list of offsets,
//!   forward-solve both legs, report hip figures and the kinematic step length (brief section 6).
//! - `forward`: forward-solve an imported cam table with the design's linkage (changed by `--set`).
//! - `four-bar`: a four-bar hip drive against the design's hip trajectory.
//! - `variants`, `release`: the PGO variants walked, the release timing swept (`study_variants`).
//! - `tolerance`: manufacturing tolerances in a Monte Carlo of the as-built machine (`study_tolerance`).
//!
//! Exit codes: 0 solved; 1 a variant or drive cannot assemble or converge, or the design's cams cannot
//! be synthesized (the diagnostic names the reason and the stride fraction); 2 bad input.

use super::failure::context;
use super::study_choices::JointChoice;
use super::{load, Format, Outcome};
use crate::cli::printer::Printer;
use clap::{Args, Subcommand};
use gaitcam::core::units::{parse_si, Dimension};
use gaitcam::design::Override;
use gaitcam::jobs::study::step_length::{
    step_length, StepLengthRequest, DEFAULT_OFFSETS_TEXT, DEFAULT_VARIABLE_TEXT,
};
use gaitcam::render::text::study::step_length_csv;
use gaitcam::render::text::study::step_length_text;
use gaitcam::study::StudyVariable;
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct StudyArgs {
    #[command(subcommand)]
    command: StudyCommand,
}

#[derive(Debug, Subcommand)]
enum StudyCommand {
    /// Step length for changed link lengths or pivot positions, the cams kept (brief section 6).
    StepLength(StepLengthArgs),
    /// Forward-solve an imported cam (CSV of cam angle and r2) with the design's linkage.
    Forward(super::study_forward::ForwardArgs),
    /// Compare a four-bar hip drive (the older prototype's) with the design's hip trajectory.
    FourBar(super::study_four_bar::FourBarArgs),
    /// Walk the study's PGO variants side by side: power ratio, forces, timing, hip loads, clearance.
    Variants(super::study_variants::VariantsArgs),
    /// Sweep the foot release's start and duration: clearance, scuffs, ground force, power ratio.
    Release(super::study_variants::ReleaseArgs),
    /// Manufacturing tolerances: Monte Carlo of the as-built machine, worst case, sensitivity.
    Tolerance(super::study_tolerance::ToleranceArgs),
}

#[derive(Debug, Args)]
pub struct StepLengthArgs {
    /// The design file (TOML); without it, the built-in reference design.
    design: Option<PathBuf>,
    /// What to change: r1, r3, r4, hip-x, hip-y or guide-offset (e); with `--joint knee` the knee
    /// linkage's (hip-x and hip-y then move the knee pivot).
    #[arg(long, visible_alias = "variable", default_value = DEFAULT_VARIABLE_TEXT)]
    link: StudyVariable,
    /// Offsets from the design's value, lengths with units, comma-separated.
    #[arg(
        long,
        allow_hyphen_values = true,
        default_value = DEFAULT_OFFSETS_TEXT
    )]
    offsets: String,
    /// The joint whose linkage is changed: hip, or knee (a design with a `[knee-cam]`).
    #[arg(long, value_enum, default_value = "hip")]
    joint: JointChoice,
    /// Toe-off as a fraction of the stride after heel strike (default: the design's gait.toe-off).
    #[arg(long)]
    toe_off: Option<f64>,
    /// Output format (csv: the curves, one row per variant, leg and sample).
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    /// Write the curves, raw and aligned, to this SVG file.
    #[arg(long)]
    plot: Option<PathBuf>,
}

/// Runs a study command.
pub fn run(args: &StudyArgs, set: &[Override], printer: &Printer) -> anyhow::Result<Outcome> {
    match &args.command {
        StudyCommand::StepLength(a) => run_step_length(a, set, printer),
        StudyCommand::Forward(a) => super::study_forward::run(a, set, printer),
        StudyCommand::FourBar(a) => super::study_four_bar::run(a, set, printer),
        StudyCommand::Variants(a) => super::study_variants::run(a, set, printer),
        StudyCommand::Release(a) => super::study_variants::run_release(a, set, printer),
        StudyCommand::Tolerance(a) => super::study_tolerance::run(a, set, printer),
    }
}

/// "-5mm,-2mm,0mm" -> metres.
fn parse_offsets(text: &str) -> anyhow::Result<Vec<f64>> {
    text.split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| parse_si(s, Dimension::Length).map_err(|e| context("--offsets", e)))
        .collect()
}

fn run_step_length(
    args: &StepLengthArgs,
    set: &[Override],
    printer: &Printer,
) -> anyhow::Result<Outcome> {
    let offsets_m = parse_offsets(&args.offsets)?;
    let design = load(args.design.as_deref(), set)?;
    let request = StepLengthRequest {
        variable: args.link,
        offsets_m,
        joint: args.joint.into(),
        toe_off_fraction: args.toe_off,
        plot: args.plot.clone(),
    };
    let made = match step_length(&design, &request)? {
        Ok(m) => m,
        Err(no_cams) => {
            printer.error(&no_cams.message);
            return Ok(Outcome::CheckFailed);
        }
    };
    let study = &made.study;
    match args.format {
        Format::Json => printer.json("the step-length study", study)?,
        Format::Csv => printer.csv("the step-length study", &step_length_csv(study))?,
        Format::Text => printer.result(&step_length_text(study)),
    }
    if let Some(path) = &made.plot {
        printer.note(&format!("plot written to {}", path.display()));
    }
    for line in &made.problems {
        printer.error(line);
    }
    Ok(Outcome::of(study.all_solved()))
}
