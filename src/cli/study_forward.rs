//! `gaitcam study forward`: an imported cam forward-solved with the design's linkage
//! (`gaitcam::jobs::study::forward`).

use super::study_choices::{JointChoice, LegChoice};
use super::{load, Format, Outcome};
use crate::cli::printer::Printer;
use clap::Args;
use gaitcam::design::Override;
use gaitcam::jobs::study::forward::{forward, Forward, ForwardRequest};
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct ForwardArgs {
    /// The design the cam was made for (TOML); without it, the built-in reference design. `--set`
    /// changes the linkage the cam now drives, not the design the cam was made for.
    design: Option<PathBuf>,
    /// The cam table: CSV with columns cam_angle_deg and r2_m (or r2_mm, r2_in), cam angle
    /// phi = theta2 + 360 deg * t as `gaitcam cam --format csv` writes it.
    #[arg(long)]
    cam: PathBuf,
    /// The leg the cam was made for (its heel strike, crank branch and design curve); default: the
    /// design's data leg (`gait.data-leg`).
    #[arg(long, value_enum)]
    leg: Option<LegChoice>,
    /// The joint the cam drives: hip, or knee (the `[knee-cam]` linkage, the knee fit as design curve).
    #[arg(long, value_enum, default_value = "hip")]
    joint: JointChoice,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
}

pub fn run(args: &ForwardArgs, set: &[Override], printer: &Printer) -> anyhow::Result<Outcome> {
    let base = load(args.design.as_deref(), &[])?;
    let changed = if set.is_empty() {
        base.clone()
    } else {
        load(args.design.as_deref(), set)?
    };
    let request = ForwardRequest {
        cam: args.cam.clone(),
        leg: args.leg.map(Into::into),
        joint: args.joint.into(),
    };
    match forward(&base, &changed, &request)? {
        Forward::NoBranch { message } => {
            printer.error(&message);
            Ok(Outcome::CheckFailed)
        }
        Forward::Stopped { stopped, message } => {
            if args.format == Format::Json {
                printer.json_sorted("the forward solve", &stopped)?;
            }
            printer.error(&message);
            Ok(Outcome::CheckFailed)
        }
        Forward::Solved(solved) => {
            match args.format {
                Format::Json => printer.json_sorted("the forward solve", &solved)?,
                Format::Csv => printer.csv("the forward solve", &solved.csv())?,
                Format::Text => printer.result(&solved.text()),
            }
            Ok(Outcome::Ok)
        }
    }
}
