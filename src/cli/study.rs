//! `gaitcam study ...`: what a design does when something changes.
//!
//! - `step-length`: keep the cams, change one link length or pivot coordinate by a list of offsets,
//!   forward-solve both legs, report hip figures and the kinematic step length (brief section 6).
//! - `forward`: forward-solve an imported cam table with the design's linkage (changed by `--set`).
//! - `four-bar`: a four-bar hip drive against the design's hip trajectory.
//! - `tolerance`: manufacturing tolerances in a Monte Carlo of the as-built machine (`study_tolerance`).
//!
//! Exit codes: 0 solved; 1 a variant or drive cannot assemble or converge, or the design's cams cannot
//! be synthesized (the diagnostic names the reason and the stride fraction); 2 bad input.

use super::{load, Failure, Format, Outcome};
use crate::cli::printer::Printer;
use clap::{Args, Subcommand, ValueEnum};
use gaitcam::core::legs::Joint;
use gaitcam::core::legs::Leg;
use gaitcam::core::tolerance;
use gaitcam::core::units::{parse_si, Dimension};
use gaitcam::design::{Design, Override};
use gaitcam::io::output::check_json;
use gaitcam::io::output::write_atomic;
use gaitcam::math::kinematics::{
    design_crank_branch, CamGuide, CamProfile, ForwardProblem, FourBar, FourBarBranch,
};
use gaitcam::render::charts::study::four_bar_svg;
use gaitcam::render::charts::study::step_length_svg;
use gaitcam::render::text::study::forward_csv;
use gaitcam::render::text::study::forward_text;
use gaitcam::render::text::study::four_bar_csv;
use gaitcam::render::text::study::four_bar_text;
use gaitcam::render::text::study::serde_name;
use gaitcam::render::text::study::step_length_csv;
use gaitcam::render::text::study::step_length_text;
use gaitcam::stages::analysis::{Analysis, Scope};
use gaitcam::stages::cam::{stride_fractions, CamSettings, CamStage};
use gaitcam::stages::trajectory::{hip_trajectories, knee_trajectories, JointTrajectories};
use gaitcam::study::{
    fit_phase, joint_named, step_length_study, CrankDirection, ForwardReport, FourBarDrive,
    FourBarTarget, JointCams, StepLengthSettings, StudyVariable,
};
use std::path::{Path, PathBuf};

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
    Forward(ForwardArgs),
    /// Compare a four-bar hip drive (the older prototype's) with the design's hip trajectory.
    FourBar(FourBarArgs),
    /// Walk the study's PGO variants side by side: power ratio, forces, timing, hip loads, clearance.
    Variants(super::study_variants::VariantsArgs),
    /// Sweep the foot release's start and duration: clearance, scuffs, ground force, power ratio.
    Release(super::study_variants::ReleaseArgs),
    /// Manufacturing tolerances: Monte Carlo of the as-built machine, worst case, sensitivity.
    Tolerance(super::study_tolerance::ToleranceArgs),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum LegChoice {
    Right,
    Left,
}

impl LegChoice {
    /// The chosen leg, or the design's data leg when none was chosen.
    fn or_data_leg(choice: Option<Self>, design: &Design) -> Leg {
        match choice {
            Some(Self::Right) => Leg::Right,
            Some(Self::Left) => Leg::Left,
            None => design.gait.data_leg,
        }
    }
}

#[derive(Debug, Args)]
pub struct StepLengthArgs {
    /// The design file (TOML); without it, the built-in reference design.
    design: Option<PathBuf>,
    /// What to change: r1, r3, r4, hip-x, hip-y or guide-offset (e); with `--joint knee` the knee
    /// linkage's (hip-x and hip-y then move the knee pivot).
    #[arg(long, visible_alias = "variable", default_value = "r4")]
    link: StudyVariable,
    /// Offsets from the design's value, lengths with units, comma-separated.
    #[arg(
        long,
        allow_hyphen_values = true,
        default_value = "-5mm,-2mm,0mm,2mm,5mm"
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

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum JointChoice {
    Hip,
    Knee,
}

impl JointChoice {
    fn joint(self) -> Joint {
        match self {
            Self::Hip => Joint::Hip,
            Self::Knee => Joint::Knee,
        }
    }

    /// The joint's cam settings of a design, or exit 2 naming `[knee-cam]` when the design has none.
    fn settings(self, design: &Design) -> Result<CamSettings, Failure> {
        match self {
            Self::Hip => Ok(CamSettings::from_design(design)),
            Self::Knee => CamSettings::knee(design).ok_or_else(|| {
                Failure::message(format!(
                    "--joint knee: the design {} has no [knee-cam] section",
                    design.name
                ))
            }),
        }
    }

    /// The joint's trajectories of a design.
    fn trajectories(self, design: &Design) -> Result<JointTrajectories, Failure> {
        Ok(match self {
            Self::Hip => hip_trajectories(design)?,
            Self::Knee => knee_trajectories(design)?,
        })
    }
}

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

/// Runs a study command.
pub fn run(args: &StudyArgs, set: &[Override], printer: &Printer) -> Result<Outcome, Failure> {
    match &args.command {
        StudyCommand::StepLength(a) => run_step_length(a, set, printer),
        StudyCommand::Forward(a) => run_forward(a, set, printer),
        StudyCommand::FourBar(a) => run_four_bar(a, set, printer),
        StudyCommand::Variants(a) => super::study_variants::run(a, set, printer),
        StudyCommand::Release(a) => super::study_variants::run_release(a, set, printer),
        StudyCommand::Tolerance(a) => super::study_tolerance::run(a, set, printer),
    }
}

/// "-5mm,-2mm,0mm" -> metres.
fn parse_offsets(text: &str) -> Result<Vec<f64>, Failure> {
    text.split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| parse_si(s, Dimension::Length).map_err(|e| Failure::context("--offsets", e)))
        .collect()
}

fn write_plot(path: &Path, svg: &str, printer: &Printer) -> Result<(), Failure> {
    write_atomic(path, svg.as_bytes(), true)?;
    printer.note(&format!("plot written to {}", path.display()));
    Ok(())
}

/// The analysis's cams, or `None` after saying why they cannot be synthesized (exit 1).
pub(super) fn synthesized_cams<'a>(
    analysis: &'a Analysis,
    printer: &Printer,
) -> Option<&'a CamStage> {
    match &analysis.cams {
        Ok(s) => Some(s),
        Err(infeasible) => {
            printer.error(&format!(
                "the design's cams cannot be synthesized: {infeasible}"
            ));
            None
        }
    }
}

fn run_step_length(
    args: &StepLengthArgs,
    set: &[Override],
    printer: &Printer,
) -> Result<Outcome, Failure> {
    let offsets_m = parse_offsets(&args.offsets)?;
    let design = load(args.design.as_deref(), set)?;
    let settings = StepLengthSettings {
        variable: args.link,
        offsets_m,
        toe_off_fraction: args.toe_off.unwrap_or(design.gait.toe_off_fraction),
        joint: args.joint.joint(),
    };
    settings.validate()?;
    if args.joint == JointChoice::Knee {
        args.joint.settings(&design)?;
    }
    let analysis = Analysis::of(&design, &Scope::cams(&Leg::BOTH))?;
    let traj = &analysis.trajectories;
    let Some(stage) = synthesized_cams(&analysis, printer) else {
        return Ok(Outcome::CheckFailed);
    };
    let hip_settings = CamSettings::from_design(&design);
    let missing = || Failure::message("internal error: the cam stage did not synthesize both legs");
    let hip = JointCams::of(&hip_settings, traj, stage).ok_or_else(missing)?;
    let knee = match &analysis.knee {
        Some(k) => match &k.cams {
            Ok(knee_stage) => {
                Some(JointCams::of(&k.settings, &k.trajectories, knee_stage).ok_or_else(missing)?)
            }
            Err(infeasible) => {
                printer.error(&format!(
                    "the design's knee cams cannot be synthesized: {infeasible}"
                ));
                return Ok(Outcome::CheckFailed);
            }
        },
        None => None,
    };
    let study = step_length_study(&design, hip, knee, &settings)?;
    match args.format {
        Format::Json => printer.json("the step-length study", &study)?,
        Format::Csv => printer.csv("the step-length study", &step_length_csv(&study))?,
        Format::Text => printer.result(&step_length_text(&study)),
    }
    if let Some(path) = &args.plot {
        write_plot(path, &step_length_svg(&study)?, printer)?;
    }
    for v in &study.variants {
        let knee_failures = v.knee.iter().flat_map(|k| &k.failures);
        for (f, joint) in v
            .failures
            .iter()
            .map(|f| (f, "leg"))
            .chain(knee_failures.map(|f| (f, "knee")))
        {
            printer.error(&format!(
                "{} {:+.1} mm: {} {joint}: {}",
                study.variable,
                1e3 * v.offset_m,
                f.leg,
                f.reason
            ));
        }
    }
    Ok(if study.all_solved() {
        Outcome::Ok
    } else {
        Outcome::CheckFailed
    })
}

fn run_forward(
    args: &ForwardArgs,
    set: &[Override],
    printer: &Printer,
) -> Result<Outcome, Failure> {
    let base = load(args.design.as_deref(), &[])?;
    let changed = if set.is_empty() {
        base.clone()
    } else {
        load(args.design.as_deref(), set)?
    };
    let text = gaitcam::io::input::read_text(&args.cam).map_err(|e| {
        Failure::context(format!("--cam: cannot read \"{}\"", args.cam.display()), e)
    })?;
    let joint = args.joint.joint();
    let base_settings = args.joint.settings(&base)?;
    let base_link = base_settings.linkage;
    let profile = CamProfile::from_csv(&text, base_settings.zero_mark_cam_angle_rad())
        .map_err(|e| Failure::context(args.cam.display(), e))?;
    let traj = args.joint.trajectories(&base)?;
    let leg = LegChoice::or_data_leg(args.leg, &base);
    let leg_traj = traj.leg(leg);
    let branch = match design_crank_branch(&base_link, base_settings.theta4_jet(leg_traj, 0.0)[0]) {
        Ok(b) => b,
        Err(e) => {
            printer.error(&format!(
                "the design's linkage does not assemble at heel strike: {e}"
            ));
            return Ok(Outcome::CheckFailed);
        }
    };
    let cam_settings = args.joint.settings(&changed)?;
    let problem = ForwardProblem::new(
        &profile,
        CamGuide::of(&base_link),
        cam_settings.linkage,
        branch,
        cam_settings.newton,
    )?;
    let ts = stride_fractions(&cam_settings);
    let curve = match problem.solve(&ts) {
        Ok(c) => c,
        Err(stop) => {
            if args.format == Format::Json {
                // The typed part first: `json!` would turn a non-finite number into null.
                check_json("the forward solve", &stop)?;
                let json = serde_json::json!({"design": base.name, "leg": leg, "solved": false, "reason": stop.to_string(), "diagnostic": stop});
                printer.json("the forward solve", &json)?;
            }
            printer.error(&format!("{leg} leg cam {}: {stop}", args.cam.display()));
            return Ok(Outcome::CheckFailed);
        }
    };
    let design_curve: Vec<f64> = ts.iter().map(|&t| leg_traj.theta4(t)[0]).collect();
    let report = ForwardReport::new(&curve, &design_curve, cam_settings.crank_offset_rad);
    match args.format {
        Format::Json => {
            check_json("the forward solve", &report)?;
            let mut json = serde_json::json!({
                "design": base.name,
                "cam_file": args.cam.display().to_string(),
                "leg": leg,
                "samples_per_revolution": profile.len(),
                "linkage": cam_settings.linkage,
                "solved": true,
                "report": joint_named(serde_json::to_value(&report)?, joint),
            });
            if joint != Joint::Hip {
                json["joint"] = serde_json::to_value(joint)?;
            }
            printer.json("the forward solve", &json)?;
        }
        Format::Csv => printer.csv("the forward solve", &forward_csv(joint, &report))?,
        Format::Text => printer.result(&forward_text(
            &args.cam.display().to_string(),
            joint,
            leg,
            profile.len(),
            &cam_settings.linkage,
            &report,
        )),
    }
    Ok(Outcome::Ok)
}

fn run_four_bar(
    args: &FourBarArgs,
    set: &[Override],
    printer: &Printer,
) -> Result<Outcome, Failure> {
    let length = |name: &str, text: &str| {
        parse_si(text, Dimension::Length).map_err(|e| Failure::context(format!("--{name}"), e))
    };
    let angle = |name: &str, text: &str| {
        parse_si(text, Dimension::Angle).map_err(|e| Failure::context(format!("--{name}"), e))
    };
    let four_bar = FourBar {
        a1_m: length("a1", &args.a1)?,
        a2_m: length("a2", &args.a2)?,
        a3_m: length("a3", &args.a3)?,
        a4_m: length("a4", &args.a4)?,
        branch: match args.branch {
            BranchChoice::Open => FourBarBranch::Open,
            BranchChoice::Crossed => FourBarBranch::Crossed,
        },
    };
    four_bar.validate()?;
    let mut drive = FourBarDrive {
        four_bar,
        crank_phase_rad: angle("crank-phase", &args.crank_phase)?,
        crank_direction: match args.crank_direction {
            DirectionChoice::Ccw => CrankDirection::Ccw,
            DirectionChoice::Cw => CrankDirection::Cw,
        },
        rocker_offset_rad: angle("rocker-offset", &args.rocker_offset)?,
        negate_rocker: args.negate_rocker,
    };
    let design = load(args.design.as_deref(), set)?;
    let traj = hip_trajectories(&design)?;
    let mut ts = stride_fractions(&CamSettings::from_design(&design));
    // A closed sampling repeats t = 0 at t = 1: count it once.
    if ts.len() > 1 && (ts[ts.len() - 1] - 1.0).abs() <= tolerance::STRIDE_FRACTION {
        ts.pop();
    }
    let leg = LegChoice::or_data_leg(args.leg, &design);
    let target = FourBarTarget::from_trajectory(traj.leg(leg), &ts)?;
    let result = if args.fit_phase {
        fit_phase(&drive, &target).and_then(|d| d.compare(&target))
    } else {
        drive.compare(&target)
    };
    let cmp = match result {
        Ok(c) => c,
        Err(stop) => {
            if args.format == Format::Json {
                check_json("the four-bar drive", &stop)?;
                let json = serde_json::json!({"design": design.name, "leg": leg, "solved": false, "grashof": four_bar.grashof(), "reason": stop.to_string(), "diagnostic": stop});
                printer.json("the four-bar drive", &json)?;
            }
            printer.error(&format!(
                "four-bar drive (Grashof class {}): {stop}",
                serde_name(&four_bar.grashof())
            ));
            return Ok(Outcome::CheckFailed);
        }
    };
    drive = cmp.drive;
    match args.format {
        Format::Json => {
            check_json("the four-bar drive", &cmp)?;
            let json = serde_json::json!({"design": design.name, "leg": leg, "solved": true, "fitted": args.fit_phase, "comparison": cmp});
            printer.json("the four-bar drive", &json)?;
        }
        Format::Csv => printer.csv("the four-bar drive", &four_bar_csv(&cmp))?,
        Format::Text => printer.result(&four_bar_text(
            &design.name,
            leg,
            &drive,
            &cmp,
            args.fit_phase,
        )),
    }
    if let Some(path) = &args.plot {
        write_plot(path, &four_bar_svg(&design.name, &cmp)?, printer)?;
    }
    Ok(Outcome::Ok)
}
