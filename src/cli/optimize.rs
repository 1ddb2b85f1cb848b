//! `gaitcam optimize DESIGN [--joint hip|knee]`: choose the link lengths of the hip cam or the knee cam
//! (`gaitcam::jobs::optimize`; the progress bar in `optimize_progress`).

use super::failure::message;
use super::{load_with_source, Format, Outcome};
use crate::cli::printer::Printer;
use clap::{Args, ValueEnum};
use gaitcam::core::legs::Joint;
use gaitcam::design::{DesignVariable, Override};
use gaitcam::jobs::optimize::{optimize, pareto, Start};
use gaitcam::optimize::pareto::pareto_csv;
use gaitcam::render::text::optimize::{optimize_text, pareto_text};
use gaitcam::stages::drive::parts::PartRole;
use std::path::PathBuf;

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum JointArg {
    /// The hip cam (`[hip-cam]`).
    Hip,
    /// The knee cam (`[knee-cam]`, the knee-release variants).
    Knee,
}

impl From<JointArg> for Joint {
    fn from(j: JointArg) -> Self {
        match j {
            JointArg::Hip => Joint::Hip,
            JointArg::Knee => Joint::Knee,
        }
    }
}

/// Every name `--variables` takes: the design variables, `roller` and the drive parts.
fn variable_names() -> Vec<&'static str> {
    let mut names: Vec<&'static str> = DesignVariable::ALL.map(DesignVariable::key).to_vec();
    names.push("roller");
    names.extend(PartRole::ALL.map(PartRole::key));
    names
}

#[derive(Debug, Args)]
pub struct OptimizeArgs {
    /// The design file (TOML); without it, the built-in reference design.
    design: Option<PathBuf>,
    /// The cam to optimize: hip ([hip-cam]) or knee ([knee-cam]); the other cam is held as it is.
    #[arg(long, value_enum, default_value = "hip")]
    joint: JointArg,
    /// Objective: cam-size, follower-force or pressure-angle (overrides the design's optimize.objective).
    #[arg(long)]
    objective: Option<String>,
    /// Seed of the global phase (overrides optimize.seed).
    #[arg(long)]
    seed: Option<u64>,
    /// Variables, comma-separated (overrides optimize.variables), e.g. --variables r1,r3,r4,roller: the
    /// [hip-cam] lengths, the roller from its catalog, the drive parts from theirs (docs/optimize.md).
    #[arg(long, value_delimiter = ',', value_parser = clap::builder::PossibleValuesParser::new(variable_names()))]
    variables: Option<Vec<String>>,
    /// Output format (csv: only for the Pareto front).
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
    /// Write the optimized design file here.
    #[arg(long, conflicts_with = "pareto")]
    write: Option<PathBuf>,
    /// Overwrite an existing --write file.
    #[arg(long, requires = "write")]
    force: bool,
    /// Instead: a Pareto front of cam size against peak follower force with this many designs.
    #[arg(long, value_name = "N")]
    pareto: Option<usize>,
    /// With --pareto: draw the front to this SVG file.
    #[arg(long, requires = "pareto")]
    plot: Option<PathBuf>,
}

pub fn run(
    args: &OptimizeArgs,
    set: &[Override],
    printer: &Printer,
    quiet: bool,
) -> anyhow::Result<Outcome> {
    let mut set = set.to_vec();
    if let Some(seed) = args.seed {
        let value = seed.to_string();
        set.push(Override::from_option(
            format!("--seed {seed}"),
            "optimize.seed",
            value,
        ));
    }
    if let Some(v) = &args.variables {
        let list: Vec<String> = v.iter().map(|x| format!("\"{}\"", x.trim())).collect();
        set.push(Override::from_option(
            format!("--variables {}", v.join(",")),
            "optimize.variables",
            format!("[{}]", list.join(", ")),
        ));
    }
    if let Some(o) = &args.objective {
        let value = format!("\"{o}\"");
        set.push(Override::from_option(
            format!("--objective {o}"),
            "optimize.objective",
            value,
        ));
    }
    if args.format == Format::Csv && args.pareto.is_none() {
        return Err(message(
            "--format csv: only the Pareto front (--pareto N) has a table form; use text or json",
        ));
    }
    let (design, source) = load_with_source(args.design.as_deref(), &set)?;
    let start = Start::of(design, args.joint.into())?;
    let name = &start.design.name;
    if let Some(n) = args.pareto {
        let front = pareto(&start, n, args.plot.as_deref())?;
        for note in &front.notes {
            printer.note(note);
        }
        if let Some(path) = &front.plot {
            printer.note(&format!("Pareto front drawn to {}", path.display()));
        }
        match args.format {
            Format::Json => printer.json("the Pareto front", &front.points)?,
            Format::Csv => printer.csv("the Pareto front", &pareto_csv(&front.points))?,
            Format::Text => printer.result(&pareto_text(&front.points, name, start.spec.seed)),
        }
        return Ok(Outcome::of(front.all_feasible()));
    }
    let bar = super::optimize_progress::Bar::new(!quiet, &start.spec);
    let write = args.write.as_deref().map(|p| (p, args.force));
    let done = optimize(&start, &source, &set, write, bar.callback());
    bar.finish();
    let done = done?;
    for n in &done.optimized.notes {
        printer.note(&format!("note: {n}"));
    }
    if let Some(path) = &done.written_to {
        printer.note(&format!("optimized design written to {}", path.display()));
    }
    match args.format {
        Format::Json => printer.json("the optimizer's report", &done.report())?,
        _ => printer.result(&optimize_text(
            &done.optimized.outcome,
            &done.optimized,
            &done.recheck,
        )),
    }
    Ok(Outcome::of(done.passes()))
}
