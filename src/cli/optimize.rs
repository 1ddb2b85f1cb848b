//! `gaitcam optimize DESIGN [--joint hip|knee]`: choose the link lengths of the hip cam or the knee cam.

use super::{load, Failure, Format, Outcome};
use crate::cli::printer::Printer;
use clap::{Args, ValueEnum};
use gaitcam::core::legs::Joint;
use gaitcam::design::{DesignSource, DesignVariable, Override};
use gaitcam::io::output::write_atomic;
use gaitcam::optimize::recheck::write_and_recheck;
use gaitcam::optimize::roller::optimize_design;
use gaitcam::optimize::text::{optimize_json, optimize_text, pareto_text};
use gaitcam::optimize::write::relocate_paths;
use gaitcam::optimize::{OptimizeSpec, Progress, Status};
use gaitcam::stages::drive::parts::PartRole;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::Arc;

/// The joint whose cam is optimized.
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

/// The most designs of a Pareto front.
const MAX_PARETO_POINTS: usize = 100;

pub fn run(
    args: &OptimizeArgs,
    set: &[Override],
    printer: &Printer,
    quiet: bool,
) -> Result<Outcome, Failure> {
    let mut set = set.to_vec();
    if let Some(seed) = args.seed {
        set.push(Override::from_option(
            format!("--seed {seed}"),
            "optimize.seed",
            seed.to_string(),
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
        set.push(Override::from_option(
            format!("--objective {o}"),
            "optimize.objective",
            format!("\"{o}\""),
        ));
    }
    if args.format == Format::Csv && args.pareto.is_none() {
        return Err(Failure::message(
            "--format csv: only the Pareto front (--pareto N) has a table form; use text or json",
        ));
    }
    let design = load(args.design.as_deref(), &set)?;
    let joint: Joint = args.joint.into();
    if joint == Joint::Knee && design.knee_cam.is_none() {
        return Err(Failure::message(format!(
            "--joint knee: design \"{}\" has no [knee-cam] section, so there is no knee cam to optimize (the knee-release variants have one, e.g. designs/knee_release.toml)",
            design.name
        )));
    }
    // The starting design analysed once: its cams and strength checks give the optimizer's limits, its
    // roller selection, its drive parts and the re-check's comparison.
    let start = gaitcam::stages::analysis::Analysis::full(&design)?;
    let spec = OptimizeSpec::for_joint(&design, joint)?;
    if let Some(n) = args.pareto {
        // Each point of the front is a whole optimization: 1e9 was accepted before.
        if !(2..=MAX_PARETO_POINTS).contains(&n) {
            return Err(Failure::message(format!(
                "--pareto: needs 2 to {MAX_PARETO_POINTS} designs (each one a whole optimization), got {n}"
            )));
        }
        // The front of the optimizer's design (with the roller among the variables, the roller it
        // chooses: the roller is not varied along the front) under the limits it honoured, every point
        // re-checked: the front `gaitcam run` draws (`pareto_of`).
        let optimized = optimize_design(&design, &start, &spec, Arc::new(|_| {}))?;
        if let Some(r) = optimized.rollers.iter().find(|r| r.chosen) {
            printer.note(&format!(
                "note: the front is drawn for the roller the optimizer chooses, {} ({:.1} mm)",
                r.designation,
                1e3 * r.roller_diameter_m
            ));
        }
        for n in &optimized.notes {
            printer.note(&format!("note: {n}"));
        }
        if joint == Joint::Knee {
            printer.note("note: the front of the knee cam (the hip cam held)");
        }
        let front = gaitcam::optimize::pareto::pareto_of(&optimized, &start, &spec, n)?;
        if let Some(path) = &args.plot {
            let svg = gaitcam::io::plot::render_svg(&gaitcam::optimize::pareto::pareto_chart(
                &front,
                &design.name,
            ))?;
            write_atomic(path, svg.as_bytes(), true)?;
            printer.note(&format!("Pareto front drawn to {}", path.display()));
        }
        match args.format {
            Format::Json => printer.json("the Pareto front", &front)?,
            Format::Csv => printer.csv(
                "the Pareto front",
                &gaitcam::optimize::pareto::pareto_csv(&front),
            )?,
            Format::Text => printer.result(&pareto_text(&front, &design.name, spec.seed)),
        }
        return Ok(if front.iter().all(|p| p.feasible) {
            Outcome::Ok
        } else {
            Outcome::CheckFailed
        });
    }
    let bar = (!quiet && std::io::stderr().is_terminal()).then(|| {
        let b = indicatif::ProgressBar::new(if spec.choose_roller {
            0
        } else {
            spec.iterations
        });
        b.set_style(
            indicatif::ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} {msg}")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b.set_prefix(if spec.choose_roller {
            "rollers"
        } else {
            "global search"
        });
        b
    });
    let bar2 = bar.clone();
    let progress: Arc<dyn Fn(Progress) + Send + Sync> = Arc::new(move |p| {
        if let Some(b) = &bar2 {
            match p {
                Progress::Global {
                    iteration,
                    of,
                    best_cost,
                } => {
                    b.set_length(of);
                    b.set_position(iteration);
                    b.set_message(format!("last cost {best_cost:.5}"));
                }
                Progress::Local { start } => {
                    b.set_message(format!("local refinement from start {start} done"))
                }
                Progress::Roller { done, of } => {
                    b.set_length(of as u64);
                    b.set_position(done as u64);
                    b.set_message("candidate rollers optimized");
                }
            }
        }
    });
    let optimized = optimize_design(&design, &start, &spec, progress)?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    for n in &optimized.notes {
        printer.note(&format!("note: {n}"));
    }
    let outcome = &optimized.outcome;
    let source = match &args.design {
        Some(p) => DesignSource::from_path(p)?,
        None => DesignSource::builtin(),
    };
    let (written, full) = write_and_recheck(&design, &start, &source, &set, &optimized)?;
    if let Some(path) = &args.write {
        let text = relocate_paths(&written, &source.base_dir, path)?;
        write_atomic(path, text.as_bytes(), args.force)?;
        printer.note(&format!("optimized design written to {}", path.display()));
    }
    match args.format {
        Format::Json => printer.json(
            "the optimizer's report",
            &optimize_json(&optimized, &full, true),
        )?,
        _ => printer.result(&optimize_text(outcome, &optimized, &full)),
    }
    Ok(match outcome.result {
        Status::Infeasible { .. } => Outcome::CheckFailed,
        _ if !full.passes => Outcome::CheckFailed,
        _ => Outcome::Ok,
    })
}
