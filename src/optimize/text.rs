//! The optimizer's results for people (text) and its JSON report.

use super::pareto::ParetoPoint;
use super::recheck::Recheck;
use super::roller::{Optimized, RollerTrial};
use super::{OptimizeOutcome, Status, Term};

/// The optimizer's JSON report (`optimize.json` of `gaitcam run`; with the drive parts,
/// `gaitcam optimize --format json`): the joint whose cam was optimized (`"hip"` or `"knee"`), notes,
/// candidate rollers, evaluations, outcome and full re-check.
pub fn optimize_json<'a>(
    optimized: &'a Optimized,
    full: &'a Recheck,
    with_parts: bool,
) -> OptimizeJson<'a> {
    OptimizeJson {
        evaluations_all_rollers: optimized.evaluations,
        joint: optimized.outcome.spec.joint,
        notes: &optimized.notes,
        outcome: &optimized.outcome,
        parts: with_parts.then_some(&optimized.parts),
        recheck: full,
        rollers: &optimized.rollers,
    }
}

/// The optimizer's JSON report ([`optimize_json`]). Typed, so that every number in it reaches the guard
/// on non-finite numbers ([`crate::output::finite`]); its fields in alphabetical order, as the JSON has
/// always listed them.
#[derive(Debug, serde::Serialize)]
pub struct OptimizeJson<'a> {
    /// Problem evaluations over all candidate rollers.
    pub evaluations_all_rollers: usize,
    /// The joint whose cam was optimized.
    pub joint: crate::design::Joint,
    /// Notes.
    pub notes: &'a [String],
    /// The outcome for the chosen roller.
    pub outcome: &'a OptimizeOutcome,
    /// The drive parts chosen (`gaitcam optimize` only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub parts: Option<&'a Vec<crate::drive::parts::PartChoice>>,
    /// The full re-check of the optimized design.
    pub recheck: &'a Recheck,
    /// Every candidate roller.
    pub rollers: &'a [RollerTrial],
}

/// The optimizer's report for people: objective and variables, the result, the candidate rollers and
/// drive parts, start against optimum, the constraints and the full re-check.
pub fn optimize_text(o: &OptimizeOutcome, optimized: &Optimized, full: &Recheck) -> String {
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
    // Which cam, where the design has two (a hip-only design's report reads as it always did).
    let cam = match (o.spec.joint, optimized.design.knee_cam.is_some()) {
        (crate::design::Joint::Knee, _) => " the knee cam (the hip cam held)",
        (crate::design::Joint::Hip, true) => " the hip cam (the knee cam held)",
        (crate::design::Joint::Hip, false) => "",
    };
    t.push_str(&format!(
        "optimize{cam}: minimise {} over {} (seed {}, {}, {} in the global phase)\n",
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
    for n in &optimized.notes {
        if let Some(line) = n.strip_prefix(super::limits::LOAD_NOTE) {
            t.push_str(&format!("loads: {line}\n"));
        }
    }
    t.push_str(&match &o.result {
        Status::Optimal => format!(
            "result: optimal (KKT point: stationarity {:.2e}, infeasibility {:.2e}, complementarity {:.2e}, {} local iterations)\n",
            o.kkt_stationarity, o.kkt_infeasibility, o.kkt_complementarity, o.local_iterations
        ),
        Status::FeasibleNotConverged { stop } => format!("result: feasible, local phase stopped ({stop:?}) before the KKT tolerance (stationarity {:.2e})\n", o.kkt_stationarity),
        Status::Infeasible { most_violated, violation, at_stride_fraction } if !violation.is_finite() || !at_stride_fraction.is_finite() => format!(
            "result: NO FEASIBLE DESIGN within the bounds; the least infeasible point violates {most_violated} (by an amount not evaluated: its linkage does not assemble)\n"
        ),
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
        t.push_str(&super::drive_parts::parts_summary(&optimized.parts));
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
            .map(|x| crate::report::signed_g(x.worst_g))
            .unwrap_or_else(|| "-".into());
        t.push_str(&format!(
            "  {:<24} {:>12} {:>12}   {}{}\n",
            c.group.to_string(),
            a,
            crate::report::signed_g(c.worst_g),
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

/// A Pareto front for people: per design the force limit, cam size, peak follower force and variables.
pub fn pareto_text(front: &[ParetoPoint], design_name: &str, seed: u64) -> String {
    let mut t = format!(
        "Pareto front of {}: cam outer radius against peak follower force (seed {})\n",
        design_name, seed
    );
    t.push_str(&format!(
        "  {:>16} {:>18} {:>18}  {}\n",
        "force limit (N)", "cam radius (mm)", "peak force (N)", "variables"
    ));
    for p in front {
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

/// A value in its display unit, four significant digits.
fn show(v: f64, unit: &str) -> String {
    crate::units::display_si(v, unit, 4)
}
