//! `gaitcam study four-bar`: a four-bar hip drive against the design's hip trajectory
//! (`gaitcam::jobs::study::four_bar`).

use super::failure::context;
use super::study_choices::LegChoice;
use super::{load, Format, Outcome};
use crate::cli::printer::Printer;
use clap::{Args, ValueEnum};
use gaitcam::core::units::{parse_si, Dimension};
use gaitcam::design::Override;
use gaitcam::jobs::study::four_bar::{four_bar, FourBar as Compared, FourBarRequest};
use gaitcam::math::kinematics::{FourBar, FourBarBranch};
use gaitcam::study::{CrankDirection, FourBarDrive};
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct FourBarArgs {
    /// The design whose hip trajectory is the target (TOML); without it, the built-in reference design.
    design: Option<PathBuf>,
    /// Ground link O2 O4, a length with unit.
    #[arg(long, allow_hyphen_values = true)]
    a1: String,
    /// Input crank O2 A.
    #[arg(long, allow_hyphen_values = true)]
    a2: String,
    /// Coupler AB.
    #[arg(long, allow_hyphen_values = true)]
    a3: String,
    /// Output rocker O4 B (fixed to the leg).
    #[arg(long, allow_hyphen_values = true)]
    a4: String,
    /// Assembly branch.
    #[arg(long, value_enum, default_value = "open")]
    branch: BranchChoice,
    /// Crank angle at heel strike, an angle with unit.
    #[arg(long, allow_hyphen_values = true, default_value = "0 deg")]
    crank_phase: String,
    /// Sense of the crank's rotation, one revolution per stride.
    #[arg(long, value_enum, default_value = "ccw")]
    crank_direction: DirectionChoice,
    /// Rocker angle at zero hip angle, an angle with unit.
    #[arg(long, allow_hyphen_values = true, default_value = "0 deg")]
    rocker_offset: String,
    /// The hip turns against the rocker: hip = -(rocker - offset).
    #[arg(long)]
    negate_rocker: bool,
    /// Fit the crank phase and rocker offset by least squares (the values given are ignored).
    #[arg(long)]
    fit_phase: bool,
    /// The leg whose trajectory is the target; default: the design's data leg (`gait.data-leg`).
    #[arg(long, value_enum)]
    leg: Option<LegChoice>,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    /// Write the drive against the target to this SVG file.
    #[arg(long)]
    plot: Option<PathBuf>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum BranchChoice {
    Open,
    Crossed,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum DirectionChoice {
    Ccw,
    Cw,
}

pub fn run(args: &FourBarArgs, set: &[Override], printer: &Printer) -> anyhow::Result<Outcome> {
    let length = |name: &str, text: &str| {
        parse_si(text, Dimension::Length).map_err(|e| context(format!("--{name}"), e))
    };
    let angle = |name: &str, text: &str| {
        parse_si(text, Dimension::Angle).map_err(|e| context(format!("--{name}"), e))
    };
    let four_bar_links = FourBar {
        a1_m: length("a1", &args.a1)?,
        a2_m: length("a2", &args.a2)?,
        a3_m: length("a3", &args.a3)?,
        a4_m: length("a4", &args.a4)?,
        branch: match args.branch {
            BranchChoice::Open => FourBarBranch::Open,
            BranchChoice::Crossed => FourBarBranch::Crossed,
        },
    };
    four_bar_links.validate()?;
    let drive = FourBarDrive {
        four_bar: four_bar_links,
        crank_phase_rad: angle("crank-phase", &args.crank_phase)?,
        crank_direction: match args.crank_direction {
            DirectionChoice::Ccw => CrankDirection::Ccw,
            DirectionChoice::Cw => CrankDirection::Cw,
        },
        rocker_offset_rad: angle("rocker-offset", &args.rocker_offset)?,
        negate_rocker: args.negate_rocker,
    };
    let design = load(args.design.as_deref(), set)?;
    let request = FourBarRequest {
        drive,
        fit_phase: args.fit_phase,
        leg: args.leg.map(Into::into),
        plot: args.plot.clone(),
    };
    let compared = match four_bar(&design, &request)? {
        Compared::Stopped { stopped, message } => {
            if args.format == Format::Json {
                printer.json_sorted("the four-bar drive", &stopped)?;
            }
            printer.error(&message);
            return Ok(Outcome::CheckFailed);
        }
        Compared::Compared(c) => c,
    };
    match args.format {
        Format::Json => printer.json_sorted("the four-bar drive", &compared)?,
        Format::Csv => printer.csv("the four-bar drive", &compared.csv())?,
        Format::Text => printer.result(&compared.text()),
    }
    if let Some(path) = &compared.plot {
        printer.note(&format!("plot written to {}", path.display()));
    }
    Ok(Outcome::Ok)
}
