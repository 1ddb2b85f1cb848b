//! The optimizer's report: the starting and the optimized design side by side (every objective term and
//! every constraint group), which constraints are active, the KKT residuals, the seed and evaluations,
//! and the convergence history.

use super::evaluate::Group;
use super::problem::CamProblem;
use super::variables::VariableAccess;
use super::{OptimizeError, OptimizeSpec};
use crate::design::Design;
use crate::design::ObjectiveTerm;
use crate::solve::global::GlobalPhase;
use crate::solve::problem::GlobalProblem;
use crate::solve::sqp::{SqpResult, SqpStop};
use crate::stages::cam::CamSettings;
use serde::Serialize;

/// A variable's value.
#[derive(Debug, Clone, Serialize)]
pub struct VariableValue {
    /// Design-file key under the optimized cam's section (`[hip-cam]` or `[knee-cam]`).
    pub name: &'static str,
    /// Value, SI.
    pub value_si: f64,
    /// SI unit.
    pub unit: &'static str,
    /// Lower bound, SI.
    pub lower_si: f64,
    /// Upper bound, SI.
    pub upper_si: f64,
    /// True when at a bound.
    pub at_bound: bool,
}

/// An objective term's value.
#[derive(Debug, Clone, Serialize)]
pub struct TermValue {
    /// The term.
    pub term: ObjectiveTerm,
    /// Its peak over the cycle, SI; left out of the JSON when it overflowed (not evaluated).
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub value_si: f64,
    /// SI unit.
    pub unit: &'static str,
}

/// A constraint group at a point.
#[derive(Debug, Clone, Serialize)]
pub struct GroupValue {
    /// The group.
    pub group: Group,
    /// Largest scaled constraint value max_i g_i (<= 0 satisfied); left out of the JSON when not
    /// evaluated (a linkage that does not assemble has no value: `assembles` is false).
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub worst_g: f64,
    /// Where (stride fraction); left out of the JSON when not evaluated.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub at_stride_fraction: f64,
    /// Satisfied.
    pub satisfied: bool,
    /// Active: on its limit (|worst_g| within `tolerance::CONSTRAINT_ACTIVE`).
    pub active: bool,
}

/// One design point.
#[derive(Debug, Clone, Serialize)]
pub struct CandidateReport {
    /// Variables.
    pub variables: Vec<VariableValue>,
    /// True when the linkage assembles over the whole cycle.
    pub assembles: bool,
    /// Objective terms.
    pub objective_terms: Vec<TermValue>,
    /// Weighted scaled objective (1 = the starting design when it assembles); left out of the JSON when
    /// the linkage does not assemble (`assembles` is false) and it could not be evaluated.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub objective_scaled: f64,
    /// Constraint groups.
    pub constraints: Vec<GroupValue>,
    /// Every constraint satisfied.
    pub feasible: bool,
}

/// How the run ended.
#[derive(Debug, Clone, Serialize)]
#[serde(tag = "status", rename_all = "kebab-case")]
pub enum Status {
    /// A feasible KKT point was found.
    Optimal,
    /// Feasible, but the local phase stopped before the KKT tolerance.
    FeasibleNotConverged {
        /// Why it stopped.
        stop: SqpStop,
    },
    /// No feasible design was found: the least infeasible point and its most violated constraint.
    Infeasible {
        /// The most violated constraint group.
        most_violated: Group,
        /// Its scaled violation; left out of the JSON when not evaluated (the least infeasible point
        /// does not assemble: `most_violated` is `assembly`).
        #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
        violation: f64,
        /// Where; left out of the JSON when not evaluated.
        #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
        at_stride_fraction: f64,
    },
}

/// One row of the convergence history.
#[derive(Debug, Clone, Serialize)]
pub struct HistoryRow {
    /// "global" or "local".
    pub phase: &'static str,
    /// Iteration.
    pub iteration: usize,
    /// Scaled objective (global: penalty cost); left out of the JSON (an empty CSV cell) when not
    /// evaluated (an iterate that does not assemble).
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub objective: f64,
    /// Largest constraint violation (global: not tracked, 0); left out when not evaluated.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub infeasibility: f64,
    /// Model evaluations spent when this row was reached, counted from the start of the optimization
    /// (the same counter as the outcome's `evaluations`).
    pub evaluations: usize,
}

/// Everything the optimizer found.
#[derive(Debug, Clone, Serialize)]
pub struct OptimizeOutcome {
    /// How it ended.
    pub result: Status,
    /// Seed of the global phase.
    pub seed: u64,
    /// Problem evaluations in all.
    pub evaluations: usize,
    /// Of which in the global phase.
    pub global_evaluations: usize,
    /// The starting design.
    pub start: CandidateReport,
    /// The optimized design.
    pub optimum: CandidateReport,
    /// KKT stationarity residual at the optimum (scaled units). The KKT residuals and the objective's
    /// change are left out of the JSON when not evaluated (no local run: the start does not assemble).
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub kkt_stationarity: f64,
    /// KKT feasibility residual max(0, g).
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub kkt_infeasibility: f64,
    /// KKT complementarity max |lambda g|.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub kkt_complementarity: f64,
    /// Why the local phase stopped.
    pub local_stop: Option<SqpStop>,
    /// Local iterations.
    pub local_iterations: usize,
    /// Relative change of the scaled objective (negative: better).
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub objective_change: f64,
    /// The history.
    pub history: Vec<HistoryRow>,
    /// The optimized settings.
    #[serde(skip)]
    pub settings: CamSettings,
    /// Closed-form pose (r2 m, theta3 rad) of the optimized linkage at t = 0, Newton's first guess for it.
    pub first_pose: Option<(f64, f64)>,
    /// Specification used.
    pub spec: OptimizeSpec,
}

pub(super) fn candidate(problem: &CamProblem, xi: &[f64]) -> CandidateReport {
    let s = problem.settings(xi);
    let variables = problem
        .vars
        .iter()
        .map(|b| {
            let v = b.variable.get(&s);
            let tol = crate::core::tolerance::BOUND_ACTIVE * (b.upper - b.lower);
            VariableValue {
                name: b.variable.key(),
                value_si: v,
                unit: if b.variable.is_length() { "m" } else { "rad" },
                lower_si: b.lower,
                upper_si: b.upper,
                at_bound: v <= b.lower + tol || v >= b.upper - tol,
            }
        })
        .collect();
    match problem.evaluate_design(xi) {
        Err(_) => CandidateReport {
            variables,
            assembles: false,
            objective_terms: Vec::new(),
            objective_scaled: f64::NAN,
            constraints: vec![GroupValue {
                group: Group::Assembly,
                worst_g: f64::INFINITY,
                at_stride_fraction: f64::NAN,
                satisfied: false,
                active: false,
            }],
            feasible: false,
        },
        Ok(ev) => {
            let mut constraints = Vec::new();
            for grp in Group::ALL {
                let mut worst: Option<(f64, f64)> = None;
                for ((g, gg), t) in ev.g.iter().zip(&ev.groups).zip(&ev.at) {
                    if *gg == grp && worst.is_none_or(|w| *g > w.0) {
                        worst = Some((*g, *t));
                    }
                }
                if let Some((g, t)) = worst {
                    constraints.push(GroupValue {
                        group: grp,
                        worst_g: g,
                        at_stride_fraction: t,
                        satisfied: g <= crate::core::tolerance::CONSTRAINT_SATISFIED,
                        active: g.abs() <= crate::core::tolerance::CONSTRAINT_ACTIVE,
                    });
                }
            }
            let feasible = constraints.iter().all(|c| c.satisfied);
            CandidateReport {
                variables,
                assembles: true,
                objective_terms: problem
                    .terms
                    .iter()
                    .enumerate()
                    .map(|(j, (t, _))| TermValue {
                        term: *t,
                        value_si: ev.peak(j),
                        unit: t.unit(),
                    })
                    .collect(),
                objective_scaled: problem.objective(&ev),
                constraints,
                feasible,
            }
        }
    }
}

/// Assembles the outcome from the phases (`swarm`: the global phase, either method; `runs`: the local
/// runs, best first, with the evaluations before each; `evaluations`: all of them).
pub(super) fn build(
    problem: &CamProblem,
    _design: &Design,
    spec: &OptimizeSpec,
    xi0: &[f64],
    swarm: &GlobalPhase,
    runs: Vec<(usize, usize, SqpResult)>,
    evaluations: usize,
) -> Result<OptimizeOutcome, OptimizeError> {
    let global_evaluations = swarm.evaluations;
    let n = problem.vars.len();
    let start = candidate(problem, xi0);
    let best = runs.first().map(|(_, _, r)| r);
    let best_offset = runs.first().map_or(0, |(_, before, _)| *before);
    let xi_opt: Vec<f64> = best
        .map(|r| r.x[..n].to_vec())
        .unwrap_or_else(|| swarm.best.clone());
    let optimum = candidate(problem, &xi_opt);
    let mut history: Vec<HistoryRow> = swarm
        .history
        .iter()
        .map(|h| HistoryRow {
            phase: "global",
            iteration: h.iteration as usize,
            objective: h.best_cost,
            infeasibility: 0.0,
            evaluations: h.evaluations,
        })
        .collect();
    // A global phase that recorded no iterate but spent evaluations is one row at its end. One that
    // spent none (a continuation from a neighbouring optimum with no other start: the chosen run is the
    // only one) has no row: "iteration 40, 0 evaluations" would report a search that never ran.
    if history.is_empty() && global_evaluations > 0 {
        history.push(HistoryRow {
            phase: "global",
            iteration: spec.iterations as usize,
            objective: if swarm.best_cost.is_finite() {
                swarm.best_cost
            } else {
                problem.penalty_cost(xi0)
            },
            infeasibility: 0.0,
            evaluations: global_evaluations,
        });
    }
    if let Some(r) = best {
        history.extend(r.history.iter().map(|h| HistoryRow {
            phase: "local",
            iteration: h.iteration,
            objective: h.objective,
            infeasibility: h.infeasibility,
            evaluations: best_offset + h.evaluations,
        }));
    }
    let result = if optimum.feasible {
        match best.map(|r| r.stop) {
            Some(SqpStop::Converged) => Status::Optimal,
            Some(stop) => Status::FeasibleNotConverged { stop },
            None => Status::FeasibleNotConverged {
                stop: SqpStop::UndefinedStart,
            },
        }
    } else {
        let worst = optimum
            .constraints
            .iter()
            .max_by(|a, b| a.worst_g.total_cmp(&b.worst_g))
            .cloned()
            .unwrap_or(GroupValue {
                group: Group::Assembly,
                worst_g: f64::INFINITY,
                at_stride_fraction: f64::NAN,
                satisfied: false,
                active: false,
            });
        Status::Infeasible {
            most_violated: worst.group,
            violation: worst.worst_g,
            at_stride_fraction: worst.at_stride_fraction,
        }
    };
    let objective_change = if start.assembles {
        optimum.objective_scaled / start.objective_scaled - 1.0
    } else {
        f64::NAN
    };
    Ok(OptimizeOutcome {
        result,
        seed: spec.seed,
        evaluations,
        global_evaluations,
        kkt_stationarity: best.map_or(f64::NAN, |r| r.stationarity),
        kkt_infeasibility: best.map_or(f64::NAN, |r| r.infeasibility),
        kkt_complementarity: best.map_or(f64::NAN, |r| r.complementarity),
        local_stop: best.map(|r| r.stop),
        local_iterations: best.map_or(0, |r| r.iterations),
        objective_change,
        history,
        settings: problem.settings(&xi_opt),
        first_pose: {
            let s = problem.settings(&xi_opt);
            problem
                .samples
                .legs
                .first()
                .and_then(|l| l.points.iter().find(|p| p.t == 0.0))
                .and_then(|p| {
                    s.linkage
                        .closed_form(p.hip_rad[0] + s.crank_offset_rad)
                        .ok()
                })
                .map(|p| (p.r2_m, p.theta3_rad))
        },
        spec: spec.clone(),
        start,
        optimum,
    })
}

/// The convergence history as CSV: `phase,iteration,evaluations,objective_scaled,infeasibility`
/// (global rows: the global phase's best penalty cost, which equals the scaled objective at a feasible
/// point).
pub fn history_csv(o: &OptimizeOutcome) -> String {
    let mut s = String::from("phase,iteration,evaluations,objective_scaled,infeasibility\n");
    // A figure that was not evaluated is an empty cell, never NaN.
    let cell = |v: f64| {
        if v.is_finite() {
            v.to_string()
        } else {
            String::new()
        }
    };
    for h in &o.history {
        s.push_str(&format!(
            "{},{},{},{},{}\n",
            h.phase,
            h.iteration,
            h.evaluations,
            cell(h.objective),
            cell(h.infeasibility)
        ));
    }
    s
}

/// The convergence of both phases against the model evaluations spent (the counter the console and
/// `evaluations` report): the global phase's best penalty cost above, the SQP iterates' scaled objective and
/// largest constraint violation below.
pub fn history_charts(o: &OptimizeOutcome, design: &str) -> Vec<crate::io::plot::Chart> {
    use crate::io::plot::{Chart, Series};
    let rows = |phase: &str, f: fn(&HistoryRow) -> f64| -> Vec<(f64, f64)> {
        o.history
            .iter()
            .filter(|h| h.phase == phase)
            .map(|h| (h.evaluations as f64, f(h)))
            .collect()
    };
    let x_label = format!(
        "model evaluations ({} in all: {} global, {} local)",
        o.evaluations,
        o.global_evaluations,
        o.evaluations - o.global_evaluations.min(o.evaluations)
    );
    vec![
        Chart {
            title: format!(
                "{design}: optimizer convergence, global phase ({}, seed {})",
                match o.spec.global {
                    crate::design::GlobalMethod::Multistart => "multi-start SQP",
                    crate::design::GlobalMethod::Swarm => "particle swarm",
                    crate::design::GlobalMethod::Neighbours => "SQP from a neighbouring optimum",
                },
                o.seed
            ),
            x_label: x_label.clone(),
            y_label: "best penalty cost (1 = starting design)".into(),
            series: vec![
                Series::line("best cost so far", rows("global", |h| h.objective)),
                Series::points(
                    match o.spec.global {
                        crate::design::GlobalMethod::Multistart
                        | crate::design::GlobalMethod::Neighbours => "after each other start",
                        crate::design::GlobalMethod::Swarm => "after each swarm iteration",
                    },
                    rows("global", |h| h.objective),
                ),
            ],
            equal_aspect: false,
        },
        Chart {
            title: format!(
                "{design}: optimizer convergence, local phase (SQP, {} iterations)",
                o.local_iterations
            ),
            x_label,
            y_label: "scaled objective; largest violation".into(),
            series: vec![
                Series::line("objective", rows("local", |h| h.objective)),
                Series::points("objective at each iterate", rows("local", |h| h.objective)),
                Series::dashed(
                    "largest constraint violation",
                    rows("local", |h| h.infeasibility),
                )
                .warning(),
            ],
            equal_aspect: false,
        },
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::{load_design, DesignSource};
    use crate::stages::analysis::Analysis;

    /// The convergence chart draws both phases against the evaluation counter the console reports.
    #[test]
    fn the_convergence_chart_has_both_phases_and_the_console_count() {
        let d = load_design(&DesignSource::builtin(), &[]).unwrap();
        let a = Analysis::full(&d).unwrap();
        let spec = crate::optimize::OptimizeSpec::from_design(&d);
        let (limits, _) = crate::optimize::limits_from_checks(&d, &a);
        let o = crate::optimize::optimize(
            &d,
            &a.trajectories,
            &spec,
            &limits,
            std::sync::Arc::new(|_| {}),
        )
        .unwrap();
        let charts = history_charts(&o, &d.name);
        assert_eq!(charts.len(), 2);
        for c in &charts {
            assert!(
                c.x_label.contains(&format!("{} in all", o.evaluations)),
                "{}",
                c.x_label
            );
            assert!(c.series.iter().all(|s| !s.points.is_empty()), "{}", c.title);
        }
        let last = charts[1].series[0].points.last().unwrap().0;
        assert!(last <= o.evaluations as f64 && last > o.global_evaluations as f64);
    }
}
