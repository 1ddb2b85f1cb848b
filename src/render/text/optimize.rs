//! The optimizer's results for people (text) and its JSON report.

use crate::design::ObjectiveTerm;
use crate::optimize::pareto::ParetoPoint;
use crate::optimize::recheck::Recheck;
use crate::optimize::roller::{Optimized, RollerTrial};
use crate::optimize::{OptimizeOutcome, Status};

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
/// on non-finite numbers ([`crate::io::output::finite`]); its fields in alphabetical order, as the JSON has
/// always listed them.
#[derive(Debug, serde::Serialize)]
pub struct OptimizeJson<'a> {
    /// Problem evaluations over all candidate rollers.
    pub evaluations_all_rollers: usize,
    /// The joint whose cam was optimized.
    pub joint: crate::core::legs::Joint,
    /// Notes.
    pub notes: &'a [String],
    /// The outcome for the chosen roller.
    pub outcome: &'a OptimizeOutcome,
    /// The drive parts chosen (`gaitcam optimize` only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub parts: Option<&'a Vec<crate::stages::drive::parts::PartChoice>>,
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
        (crate::core::legs::Joint::Knee, _) => " the knee cam (the hip cam held)",
        (crate::core::legs::Joint::Hip, true) => " the hip cam (the knee cam held)",
        (crate::core::legs::Joint::Hip, false) => "",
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
        if let Some(line) = n.strip_prefix(crate::optimize::limits::LOAD_NOTE) {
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
        t.push_str(&crate::optimize::drive_parts::parts_summary(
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
    // A figure of a cam that cannot be made is not a value: "no cam", and why below the table.
    let start_made = optimized.start_not_made.is_none();
    let optimum_made = full.infeasible.is_none();
    let figure = |made: bool, v: f64, unit: &str| {
        if made {
            show(v, unit)
        } else {
            "no cam".to_string()
        }
    };
    for term in ObjectiveTerm::ALL {
        let a = o.start.objective_terms.iter().find(|x| x.term == term);
        let b = o.optimum.objective_terms.iter().find(|x| x.term == term);
        if let (Some(a), Some(b)) = (a, b) {
            t.push_str(&format!(
                "  {:<16} {:>16} {:>16}\n",
                term.key(),
                figure(start_made, a.value_si, a.unit),
                figure(optimum_made, b.value_si, b.unit)
            ));
        }
    }
    if let Some(why) = &optimized.start_not_made {
        t.push_str(&format!(
            "  the starting design's cams cannot be made ({why}): it has no figures to compare with\n"
        ));
    }
    if let Some(why) = &full.infeasible_cause {
        t.push_str(&format!(
            "  the optimized design's cams cannot be made in the full re-check ({why}): its figures are not given\n"
        ));
    }
    let change = ObjectiveChange::of(o, optimized, full);
    if let Some(words) = change.words() {
        t.push_str(&format!("  change of the objective: {words}\n"));
    }
    if o.start.assembles && !o.start.feasible && start_made {
        let violated: Vec<String> = o
            .start
            .constraints
            .iter()
            .filter(|c| !c.satisfied)
            .map(|c| c.group.to_string())
            .collect();
        let then = match (&o.result, change) {
            (Status::Infeasible { .. }, _) => {
                "no design within the bounds meets every limit either"
            }
            (_, ObjectiveChange::Worsened(_)) => {
                "a larger objective is the price of meeting every limit"
            }
            (_, ObjectiveChange::Improved(_)) => {
                "the optimum meets every limit with a smaller objective as well"
            }
            (_, ObjectiveChange::Unchanged(_)) => {
                "the optimum meets every limit at the same objective"
            }
            (_, ObjectiveChange::NotCompared) => "the optimum meets every limit",
        };
        t.push_str(&format!(
            "  the starting design is infeasible (violates {}): {then}\n",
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
            .map(|x| crate::core::units::decimal::signed_g(x.worst_g))
            .unwrap_or_else(|| "-".into());
        t.push_str(&format!(
            "  {:<24} {:>12} {:>12}   {}{}\n",
            c.group.to_string(),
            a,
            crate::core::units::decimal::signed_g(c.worst_g),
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

/// How the optimizer's objective moved from the start to the optimum, in words that agree with the
/// percentage printed beside them. Every objective term is minimised (cam size, follower force,
/// pressure angle), so a fall is an improvement for each. A change that prints as 0.00 % is
/// unchanged; a start or optimum whose cams cannot be made has no figure to compare.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ObjectiveChange {
    /// The objective fell by this relative amount (negative).
    Improved(f64),
    /// The objective rose by this relative amount (positive).
    Worsened(f64),
    /// Within the printed precision (|change| < 0.005 %).
    Unchanged(f64),
    /// No comparison: a cam that cannot be made, or no objective value.
    NotCompared,
}

impl ObjectiveChange {
    /// Half the last printed digit of a percentage with two decimals, as a relative change.
    const PRINTED_ZERO: f64 = 0.5e-4;

    /// The change of `o`'s objective, unless the start's or the optimum's cams cannot be made.
    pub fn of(o: &OptimizeOutcome, optimized: &Optimized, full: &Recheck) -> Self {
        let c = o.objective_change;
        if optimized.start_not_made.is_some() || full.infeasible.is_some() || !c.is_finite() {
            ObjectiveChange::NotCompared
        } else if c.abs() < Self::PRINTED_ZERO {
            ObjectiveChange::Unchanged(c)
        } else if c < 0.0 {
            ObjectiveChange::Improved(c)
        } else {
            ObjectiveChange::Worsened(c)
        }
    }

    /// "-73.55 %, improved", or `None` when nothing is compared.
    pub fn words(self) -> Option<String> {
        Some(match self {
            ObjectiveChange::Improved(c) => format!("{:+.2} %, improved", 100.0 * c),
            ObjectiveChange::Worsened(c) => format!("{:+.2} %, worse", 100.0 * c),
            ObjectiveChange::Unchanged(_) => "0.00 %, unchanged".to_string(),
            ObjectiveChange::NotCompared => return None,
        })
    }
}

/// The run's summary lines of the optimizer (`gaitcam run`): its objective from the start to the
/// optimum, in words that agree with the numbers ([`ObjectiveChange`]), no figure for a cam that cannot
/// be made (the reason instead), and the full re-check. `file` is the optimized design's file name.
pub fn optimize_summary(optimized: &Optimized, full: &Recheck, file: &str) -> Vec<String> {
    let outcome = &optimized.outcome;
    let show3 = |v: f64, unit: &str| crate::core::units::display_si(v, unit, 3);
    let keys = outcome
        .spec
        .terms
        .iter()
        .map(|(t, _)| t.key())
        .collect::<Vec<_>>()
        .join("+");
    let mut lines = Vec::new();
    if let Status::Infeasible {
        most_violated,
        violation,
        ..
    } = &outcome.result
    {
        lines.push(if violation.is_finite() {
            format!(
                "optimizer: no feasible design in the bounds; most violated {most_violated} by {:.2} % of its limit",
                100.0 * violation
            )
        } else {
            format!(
                "optimizer: no feasible design in the bounds; most violated {most_violated} (by an amount not evaluated: the linkage does not assemble)"
            )
        });
        return lines;
    }
    // Each term from the start to the optimum (a weighted objective's terms one by one), then the
    // change of the objective itself.
    let value = |c: &crate::optimize::CandidateReport, term: ObjectiveTerm| {
        c.objective_terms
            .iter()
            .find(|x| x.term == term)
            .map(|x| show3(x.value_si, x.unit))
    };
    let start_why = optimized
        .start_not_made
        .as_ref()
        .map(|why| format!("a start whose cams cannot be made ({why})"));
    let optimum_why = full
        .infeasible_cause
        .as_ref()
        .map(|why| format!("a design whose cams cannot be made ({why})"));
    let moves: Vec<String> = outcome
        .spec
        .terms
        .iter()
        .map(|(term, _)| {
            let a = start_why
                .clone()
                .or_else(|| value(&outcome.start, *term))
                .unwrap_or_else(|| "a start that does not assemble".into());
            let b = optimum_why
                .clone()
                .or_else(|| value(&outcome.optimum, *term))
                .unwrap_or_else(|| "no value".into());
            if outcome.spec.terms.len() == 1 {
                format!("{a} -> {b}")
            } else {
                format!("{} {a} -> {b}", term.key())
            }
        })
        .collect();
    let change = ObjectiveChange::of(outcome, optimized, full)
        .words()
        .map(|w| {
            if outcome.spec.terms.len() == 1 {
                format!(" ({w})")
            } else {
                format!("; weighted objective {w}")
            }
        })
        .unwrap_or_default();
    let roller = optimized
        .rollers
        .iter()
        .find(|r| r.chosen)
        .map(|r| format!(" with the roller {}", r.designation))
        .unwrap_or_default();
    lines.push(format!(
        "optimizer ({keys}): {}{change}{roller}, seed {}, {} evaluations; written {file}",
        moves.join(", "),
        outcome.seed,
        optimized.evaluations
    ));
    lines.push(if full.passes {
        "optimized design: every check passes".to_string()
    } else if let Some(e) = &full.infeasible {
        format!("optimized design: cams cannot be synthesized: {e}")
    } else {
        let mut ids: Vec<String> = Vec::new();
        for f in &full.failures {
            let label = format!(
                "{}{}",
                f.check.id,
                if f.unchanged_from_start {
                    " (same value as the starting design: does not depend on the optimizer's variables)"
                } else {
                    ""
                }
            );
            if !ids.contains(&label) {
                ids.push(label);
            }
        }
        format!("optimized design FAILS: {}", ids.join(", "))
    });
    lines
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
            match (p.feasible, p.meets_constraints, &p.recheck) {
                (true, _, _) => String::new(),
                (false, false, _) => "  (infeasible: breaks the optimizer's constraints)".into(),
                (false, true, Some(r)) => match &r.infeasible {
                    Some(_) => "  (infeasible: its cams cannot be made)".into(),
                    None => format!(
                        "  (infeasible: fails {})",
                        r.failures
                            .iter()
                            .filter(|f| !f.unchanged_from_start)
                            .map(|f| format!("{} ({})", f.id, f.leg))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                },
                (false, true, None) => "  (infeasible)".into(),
            }
        ));
    }
    if front.iter().any(|p| p.recheck.is_some()) {
        t.push_str(&format!(
            "  {} of {} feasible{}\n",
            front.iter().filter(|p| p.feasible).count(),
            front.len(),
            crate::optimize::pareto::recheck_words(front)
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
        let legs: Vec<String> = full
            .failures
            .iter()
            .filter(|g| g.check.id == f.check.id)
            .map(|g| g.key.owner.label())
            .collect();
        let c = &f.check;
        t.push_str(&format!(
            "  {} ({} check, {}): {} against the limit {}{}\n",
            c.id,
            f.key.kind.name(),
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
    crate::core::units::display_si(v, unit, 4)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::{load_design, DesignSource};
    use crate::stages::analysis::Analysis;

    /// The run's summary line gives no figure of a cam that cannot be made, at either end: the reason
    /// instead, and no change of the objective against it.
    #[test]
    fn the_summary_gives_no_figure_of_a_cam_that_cannot_be_made() {
        let d = load_design(&DesignSource::builtin(), &[]).unwrap();
        let start = Analysis::full(&d).unwrap();
        let spec = crate::optimize::OptimizeSpec::from_design(&d);
        let mut o = crate::optimize::roller::optimize_design(
            &d,
            &start,
            &spec,
            std::sync::Arc::new(|_| {}),
        )
        .unwrap();
        let mut full = crate::optimize::recheck::recheck(&start, &o.design);
        let line = |o: &Optimized, full: &Recheck| optimize_summary(o, full, "x.toml")[0].clone();
        let made = line(&o, &full);
        assert!(
            made.contains(" mm -> ") && (made.contains(", improved") || made.contains(", worse")),
            "{made}"
        );
        o.start_not_made =
            Some("the linkage does not assemble at 43 % of the stride (left leg)".into());
        let start_not_made = line(&o, &full);
        assert!(
            start_not_made
                .contains("a start whose cams cannot be made (the linkage does not assemble")
                && !start_not_made.contains(" mm -> ")
                && !start_not_made.contains("improved")
                && !start_not_made.contains("worse"),
            "{start_not_made}"
        );
        o.start_not_made = None;
        full.infeasible = Some("right leg: synthesis failed".into());
        full.infeasible_cause =
            Some("the linkage leaves its assembly branch at 0 % of the stride (right leg)".into());
        let optimum_not_made = line(&o, &full);
        assert!(
            optimum_not_made.contains("-> a design whose cams cannot be made (the linkage leaves")
                && !optimum_not_made.contains("improved")
                && !optimum_not_made.contains("worse"),
            "{optimum_not_made}"
        );
    }

    /// The words follow the sign of the printed change, at its printed precision: every objective is
    /// minimised, so a fall is an improvement.
    #[test]
    fn the_words_follow_the_sign_of_the_change() {
        let words = |c| {
            let change = if f64::is_finite(c) {
                if c.abs() < ObjectiveChange::PRINTED_ZERO {
                    ObjectiveChange::Unchanged(c)
                } else if c < 0.0 {
                    ObjectiveChange::Improved(c)
                } else {
                    ObjectiveChange::Worsened(c)
                }
            } else {
                ObjectiveChange::NotCompared
            };
            change.words()
        };
        assert_eq!(words(-0.7355).as_deref(), Some("-73.55 %, improved"));
        assert_eq!(words(0.0123).as_deref(), Some("+1.23 %, worse"));
        assert_eq!(words(-1e-7).as_deref(), Some("0.00 %, unchanged"));
        assert_eq!(words(4e-5).as_deref(), Some("0.00 %, unchanged"));
        assert_eq!(words(f64::NAN), None);
    }
}
