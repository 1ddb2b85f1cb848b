//! `gaitcam optimize DESIGN`: choose the link lengths.

use super::{load, Failure, Format, Outcome};
use crate::cli::printer::Printer;
use clap::Args;
use gaitcam::design::{DesignSource, Override};
use gaitcam::optimize::recheck::{write_and_recheck, Recheck};
use gaitcam::optimize::roller::{optimize_design, Optimized, RollerTrial};
use gaitcam::optimize::write::relocate_paths;
use gaitcam::optimize::{
    limits_from_checks, OptimizeOutcome, OptimizeSpec, Progress, Status, Term,
};
use gaitcam::output::write_atomic;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::Arc;

#[derive(Debug, Args)]
pub struct OptimizeArgs {
    /// The design file (TOML); without it, the built-in reference design.
    design: Option<PathBuf>,
    /// Objective: cam-size, follower-force or pressure-angle (overrides the design's [optimize]).
    #[arg(long)]
    objective: Option<String>,
    /// Seed of the global phase (overrides optimize.seed).
    #[arg(long)]
    seed: Option<u64>,
    /// Variables, comma-separated: r1, r3, r4, guide-offset, crank-offset, roller (overrides
    /// optimize.variables), e.g. --variables r1,r3,r4,roller
    #[arg(long, value_delimiter = ',')]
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
        set.push(Override {
            path: "optimize.seed".into(),
            value: seed.to_string(),
        });
    }
    if let Some(v) = &args.variables {
        let list: Vec<String> = v.iter().map(|x| format!("\"{}\"", x.trim())).collect();
        set.push(Override {
            path: "optimize.variables".into(),
            value: format!("[{}]", list.join(", ")),
        });
    }
    if let Some(o) = &args.objective {
        set.push(Override {
            path: "optimize.objective".into(),
            value: format!("\"{o}\""),
        });
    }
    if args.format == Format::Csv && args.pareto.is_none() {
        return Err(Failure(
            "--format csv: only the Pareto front (--pareto N) has a table form; use text or json"
                .into(),
        ));
    }
    let design = load(args.design.as_deref(), &set)?;
    // The starting design analysed once: its cams and strength checks give the optimizer's limits, its
    // roller selection, its drive parts and the re-check's comparison.
    let start = gaitcam::analysis::Analysis::full(&design)?;
    let spec = OptimizeSpec::from_design(&design);
    if let Some(n) = args.pareto {
        // Each point of the front is a whole optimization: 1e9 was accepted before.
        if !(2..=MAX_PARETO_POINTS).contains(&n) {
            return Err(Failure(format!(
                "--pareto: needs 2 to {MAX_PARETO_POINTS} designs (each one a whole optimization), got {n}"
            )));
        }
        // With the roller among the variables, the front is drawn for the roller the optimizer chooses
        // (the roller is not varied along the front).
        let front_design = if spec.choose_roller {
            let chosen = optimize_design(&design, &start, &spec, Arc::new(|_| {}))?;
            if let Some(r) = chosen.rollers.iter().find(|r| r.chosen) {
                printer.note(&format!(
                    "note: the front is drawn for the roller the optimizer chooses, {} ({:.1} mm)",
                    r.designation,
                    1e3 * r.roller_diameter_m
                ));
            }
            chosen.design
        } else {
            design.clone()
        };
        let front_start = if spec.choose_roller {
            gaitcam::analysis::Analysis::full(&front_design)?
        } else {
            start.clone()
        };
        let (limits, notes) = limits_from_checks(&front_design, &front_start);
        for n in &notes {
            printer.note(&format!("note: {n}"));
        }
        let front = gaitcam::optimize::pareto::pareto_front(
            &front_design,
            &front_start.trajectories,
            &spec,
            &limits,
            n,
        )?;
        if let Some(path) = &args.plot {
            let svg = gaitcam::plot::render_svg(&gaitcam::optimize::pareto::pareto_chart(
                &front,
                &design.name,
            ))?;
            write_atomic(path, svg.as_bytes(), true)?;
            printer.note(&format!("Pareto front drawn to {}", path.display()));
        }
        match args.format {
            Format::Json => printer.result(&serde_json::to_string_pretty(&front)?),
            Format::Csv => printer.result(&gaitcam::optimize::pareto::pareto_csv(&front)),
            Format::Text => {
                let mut t = format!(
                    "Pareto front of {}: cam outer radius against peak follower force (seed {})\n",
                    design.name, spec.seed
                );
                t.push_str(&format!(
                    "  {:>16} {:>18} {:>18}  {}\n",
                    "force limit (N)", "cam radius (mm)", "peak force (N)", "variables"
                ));
                for p in &front {
                    let vars: Vec<String> = p
                        .variables
                        .iter()
                        .map(|(k, v)| format!("{k} {:.3} mm", 1e3 * v))
                        .collect();
                    t.push_str(&format!(
                        "  {:>16.1} {:>18.4} {:>18.1}  {}{}\n",
                        p.force_limit_n,
                        1e3 * p.cam_size_m,
                        p.follower_force_n,
                        vars.join(", "),
                        if p.feasible { "" } else { "  (infeasible)" }
                    ));
                }
                printer.result(&t);
            }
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
                    best_cost,
                    ..
                } => {
                    b.set_position(iteration);
                    b.set_message(format!("best penalty cost {best_cost:.5}"));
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
        Format::Json => printer.result(&serde_json::to_string_pretty(&serde_json::json!({
            "notes": optimized.notes,
            "rollers": optimized.rollers,
            "parts": optimized.parts,
            "evaluations_all_rollers": optimized.evaluations,
            "outcome": outcome,
            "recheck": full,
        }))?),
        _ => printer.result(&text(outcome, &optimized, &full)),
    }
    Ok(match outcome.result {
        Status::Infeasible { .. } => Outcome::CheckFailed,
        _ if !full.passes => Outcome::CheckFailed,
        _ => Outcome::Ok,
    })
}

fn show(v: f64, unit: &str) -> String {
    gaitcam::units::display_si(v, unit, 4)
}

/// The report for people.
pub fn text(o: &OptimizeOutcome, optimized: &Optimized, full: &Recheck) -> String {
    let rollers = &optimized.rollers;
    let mut t = String::new();
    let terms: Vec<String> = o
        .spec
        .terms
        .iter()
        .map(|(term, w)| {
            if o.spec.terms.len() == 1 {
                term.key().to_string()
            } else {
                format!("{w} x {}", term.key())
            }
        })
        .collect();
    t.push_str(&format!(
        "optimize: minimise {} over {} (seed {}, {}, {} in the global phase)\n",
        terms.join(" + "),
        o.spec
            .variables
            .iter()
            .map(|b| b.variable.key())
            .chain((!rollers.is_empty()).then_some("roller"))
            .collect::<Vec<_>>()
            .join(", "),
        o.seed,
        if rollers.is_empty() {
            format!("{} evaluations", o.evaluations)
        } else {
            format!(
                "{} evaluations over the rollers, {} for the chosen one",
                optimized.evaluations, o.evaluations
            )
        },
        o.global_evaluations
    ));
    t.push_str(&match &o.result {
        Status::Optimal => format!(
            "result: optimal (KKT point: stationarity {:.2e}, infeasibility {:.2e}, complementarity {:.2e}, {} local iterations)\n",
            o.kkt_stationarity, o.kkt_infeasibility, o.kkt_complementarity, o.local_iterations
        ),
        Status::FeasibleNotConverged { stop } => format!("result: feasible, local phase stopped ({stop:?}) before the KKT tolerance (stationarity {:.2e})\n", o.kkt_stationarity),
        Status::Infeasible { most_violated, violation, at_stride_fraction } => format!(
            "result: NO FEASIBLE DESIGN within the bounds; least infeasible point violates {most_violated} by {:.3} % of its limit at {:.1} % of the stride\n",
            100.0 * violation,
            100.0 * at_stride_fraction
        ),
    });
    if !rollers.is_empty() {
        t.push_str(&roller_table(o, rollers));
    }
    if !optimized.parts.is_empty() {
        t.push_str("\n  drive parts (smallest adequate catalog entry; the link lengths do not change them):\n");
        t.push_str(&gaitcam::optimize::drive_parts::parts_summary(
            &optimized.parts,
        ));
    }
    t.push_str(&format!(
        "\n  {:<16} {:>16} {:>16}   bounds\n",
        "variable", "start", "optimum"
    ));
    for (a, b) in o.start.variables.iter().zip(&o.optimum.variables) {
        t.push_str(&format!(
            "  {:<16} {:>16} {:>16}   {} .. {}{}\n",
            a.name,
            show(a.value_si, a.unit),
            show(b.value_si, b.unit),
            show(b.lower_si, b.unit),
            show(b.upper_si, b.unit),
            if b.at_bound { "  (at bound)" } else { "" }
        ));
    }
    t.push_str(&format!(
        "\n  {:<16} {:>16} {:>16}\n",
        "objective", "start", "optimum"
    ));
    for term in Term::ALL {
        let a = o.start.objective_terms.iter().find(|x| x.term == term);
        let b = o.optimum.objective_terms.iter().find(|x| x.term == term);
        if let (Some(a), Some(b)) = (a, b) {
            t.push_str(&format!(
                "  {:<16} {:>16} {:>16}\n",
                term.key(),
                show(a.value_si, a.unit),
                show(b.value_si, b.unit)
            ));
        }
    }
    if !o.objective_change.is_nan() {
        t.push_str(&format!(
            "  change of the objective: {:+.2} %\n",
            100.0 * o.objective_change
        ));
    }
    if o.start.assembles && !o.start.feasible {
        let violated: Vec<String> = o
            .start
            .constraints
            .iter()
            .filter(|c| !c.satisfied)
            .map(|c| c.group.to_string())
            .collect();
        t.push_str(&format!(
            "  the starting design is infeasible (violates {}): a larger objective is the price of meeting every limit\n",
            violated.join(", ")
        ));
    }
    if let Some(r) = rollers.iter().find(|r| r.chosen) {
        t.push_str(&format!(
            "  roller: {:.2} mm at the start, {} ({:.1} mm) at the optimum\n",
            1e3 * optimized.start_roller_diameter_m,
            r.designation,
            1e3 * r.roller_diameter_m
        ));
    }
    t.push_str(&format!(
        "\n  {:<24} {:>12} {:>12}   (scaled: g <= 0 is satisfied, 0 is on the limit)\n",
        "constraint", "start", "optimum"
    ));
    for c in &o.optimum.constraints {
        let a = o
            .start
            .constraints
            .iter()
            .find(|x| x.group == c.group)
            .map(|x| format!("{:+.4}", x.worst_g))
            .unwrap_or_else(|| "-".into());
        t.push_str(&format!(
            "  {:<24} {:>12} {:>+12.4}   {}{}\n",
            c.group.to_string(),
            a,
            c.worst_g,
            if c.satisfied { "ok" } else { "VIOLATED" },
            if c.active {
                ", active (limits the design)"
            } else {
                ""
            }
        ));
    }
    t.push_str(&recheck_text(full));
    t
}

/// The candidate rollers: diameter, capacity, and the optimum each gave.
fn roller_table(o: &OptimizeOutcome, rollers: &[RollerTrial]) -> String {
    let mut t = format!(
        "\n  {:<42} {:>9} {:>8} {:>11}   {}\n",
        "roller (catalog)", "diameter", "width", "capacity", "optimum"
    );
    for r in rollers {
        let result = match (&r.dominated_by, r.feasible) {
            (Some(by), _) => format!("not optimized: dominated by {by}"),
            (None, Some(f)) => {
                let terms: Vec<String> = o
                    .spec
                    .terms
                    .iter()
                    .zip(&r.objective_si)
                    .map(|((term, _), v)| format!("{} {}", term.key(), show(*v, term.unit())))
                    .collect();
                format!(
                    "{}{}",
                    terms.join(", "),
                    if f { "" } else { "  (infeasible)" }
                )
            }
            (None, None) => "-".into(),
        };
        t.push_str(&format!(
            "  {:<42} {:>6.1} mm {:>5.1} mm {:>9.0} N   {}{}{}\n",
            r.designation,
            1e3 * r.roller_diameter_m,
            1e3 * r.roller_width_m,
            r.capacity_n,
            result,
            if r.chosen { "  <- chosen" } else { "" },
            if r.assumed {
                " (catalog figures assumed)"
            } else {
                ""
            }
        ));
    }
    t
}

/// The full re-check, failures grouped by check over the legs.
fn recheck_text(full: &Recheck) -> String {
    if let Some(e) = &full.infeasible {
        return format!(
            "\nfull re-check of the optimized design: the cams cannot be synthesized: {e}\n"
        );
    }
    if full.passes {
        return "\nfull re-check of the optimized design (every check of gaitcam cam and gaitcam check --strict): all pass\n".into();
    }
    let mut t = String::from(
        "\nfull re-check of the optimized design (every check of gaitcam cam and gaitcam check --strict): FAILS\n",
    );
    let mut seen: Vec<&str> = Vec::new();
    for f in &full.failures {
        if seen.contains(&f.check.id.as_str()) {
            continue;
        }
        seen.push(&f.check.id);
        let legs: Vec<&str> = full
            .failures
            .iter()
            .filter(|g| g.check.id == f.check.id)
            .map(|g| g.leg.as_str())
            .collect();
        let c = &f.check;
        t.push_str(&format!(
            "  {} ({} check, {}): {} against the limit {}{}\n",
            c.id,
            f.kind,
            legs.join(" and "),
            show(c.value, &c.unit),
            show(c.limit, &c.unit),
            if f.unchanged_from_start {
                "; the starting design fails it with the same value: it does not depend on the optimizer's variables"
            } else {
                ""
            }
        ));
    }
    t
}
