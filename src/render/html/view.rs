//! The rows the report template shows, built from a run's result values, every number in its display
//! unit (one unit per quantity kind, [`crate::core::units::DisplayUnit`]).

use super::{what_to_change, ReportInput};
use crate::core::check::{Check, CheckRow, Sense};
use crate::core::legs::Leg;
use crate::core::units::decimal::signed_g;
use crate::core::units::{display, DisplayUnit};
use crate::io::output::OutputFile;
use crate::math::dynamics::Outcome;
use crate::optimize::recheck::Recheck;
use crate::optimize::roller::Optimized;
use crate::optimize::{CandidateReport, Status};
use serde::Serialize;

/// Everything the template shows, in the report's order.
#[derive(Debug, Clone, Serialize)]
pub struct ReportView {
    /// Design name.
    pub design_name: String,
    /// The design's free text.
    pub description: String,
    /// The design's content hash (`design.content_hash`).
    pub content_hash: String,
    /// gaitcam's version.
    pub version: String,
    /// Where the design came from (file name as given, or "built-in").
    pub source_name: String,
    /// True when every check passes and every output was made.
    pub all_pass: bool,
    /// The verdict in one line: PASS, or FAILED with the cause ("no cam can be made: ...") or the
    /// number of failed checks and the outputs not made (`verdict`).
    pub headline: String,
    /// The outputs not made, each with its detail once: infeasible synthesis, drawings not made,
    /// dynamics diverged, studies not made.
    pub not_made: Vec<String>,
    /// Every failed check of the design, kinematic then strength.
    pub failed: Vec<CheckLine>,
    /// One line per stage, as on the console.
    pub stage_summaries: Vec<String>,
    /// `design.json` as written.
    pub design_json: String,
    /// The fit of each leg: (label, value) figures.
    pub fits: Vec<Figures>,
    /// The hip trajectory chart.
    pub hip_chart: Option<Chart>,
    /// The walking dynamics, when the run has them.
    pub dynamics: Option<DynamicsView>,
    /// Where the checks' loads came from, per leg, and what the design's load case says beside them
    /// (`analysis::loads::load_summary`, the console's lines).
    pub loads: Vec<String>,
    /// Per leg: the cam figures and charts.
    pub cams: Vec<Panel>,
    /// Per leg: the knee cam's figures and charts (a design with a `[knee-cam]`; empty otherwise).
    pub knee_cams: Vec<Panel>,
    /// Every check: kinematic and strength, both legs.
    pub checks: Vec<CheckLine>,
    /// Checks that could not be evaluated: (leg, id, reason).
    pub not_evaluated: Vec<[String; 3]>,
    /// The optimizer, when it ran.
    pub optimizer: Option<OptimizerView>,
    /// The optimizer's Pareto front, when the run asked for it.
    pub pareto: Option<StudyView>,
    /// The step-length study, when the run asked for it.
    pub step_length: Option<StudyView>,
    /// The drawing files (under `drawings/`).
    pub drawings: Vec<String>,
    /// Every file of the run folder, the report last.
    pub files: Vec<String>,
}

/// A titled list of (label, value with unit) figures.
#[derive(Debug, Clone, Serialize)]
pub struct Figures {
    /// Title.
    pub title: String,
    /// (label, value with its unit).
    pub rows: Vec<[String; 2]>,
}

/// A chart of the run, embedded as the SVG the run wrote.
#[derive(Debug, Clone, Serialize)]
pub struct Chart {
    /// The file it was written to.
    pub file: String,
    /// The SVG text.
    pub svg: String,
}

/// The walking dynamics: figures and charts, or why they diverged.
#[derive(Debug, Clone, Serialize)]
pub struct DynamicsView {
    /// Why the walk stopped early, if it did.
    pub diverged: Option<String>,
    /// Key figures; ground forces against Winter, contact timeline, joint moments.
    pub panel: Option<Panel>,
}

/// Figures and the charts they go with (the dynamics; one leg's cam).
#[derive(Debug, Clone, Serialize)]
pub struct Panel {
    /// Figures with units.
    pub figures: Figures,
    /// The charts.
    pub charts: Vec<Chart>,
}

/// One check as a table row, in display units.
#[derive(Debug, Clone, Serialize)]
pub struct CheckLine {
    /// Leg (`left`, `right`).
    pub leg: String,
    /// `kinematic` (cam.json) or `strength` (strength.json).
    pub kind: String,
    /// The check id.
    pub id: String,
    /// What is compared.
    pub description: String,
    /// The value in its display unit.
    pub value: String,
    /// The limit with its direction ("<= 30.00").
    pub limit: String,
    /// The display unit.
    pub unit: String,
    /// Margin, % of the limit.
    pub margin: String,
    /// Whether it passes.
    pub pass: bool,
    /// Formula or standard.
    pub method: String,
    /// The check's note (assumptions, envelopes).
    pub note: String,
    /// True when the check rests on assumed catalog figures (the check's `assumed` list, from the
    /// catalog entry's `assumed` field).
    pub assumed: bool,
    /// The assumed figures, in words ("; "-separated).
    pub assumed_figures: String,
    /// What to change, where obvious.
    pub hint: String,
}

impl CheckLine {
    /// One row of the analysis' checks (`Analysis::checks`).
    pub fn of_row(row: &CheckRow) -> Self {
        Self::new(&row.key.owner.label(), row.key.kind.name(), &row.check)
    }

    /// A check of `leg` from `kind` ("kinematic" or "strength").
    pub fn new(leg: &str, kind: &str, c: &Check) -> Self {
        let u = DisplayUnit::of(&c.unit);
        let note = c.note.clone().unwrap_or_default();
        CheckLine {
            leg: leg.to_string(),
            kind: kind.to_string(),
            id: c.id.clone(),
            description: c.description.clone(),
            value: u.table_number(c.value),
            limit: format!(
                "{} {}",
                match c.sense {
                    Sense::AtMost => "<=",
                    Sense::AtLeast => ">=",
                },
                u.table_number(c.limit)
            ),
            unit: u.unit.to_string(),
            margin: c
                .margin_percent()
                .map_or_else(|| "-".into(), |m| format!("{m:+.1} %")),
            pass: c.pass,
            method: c.method.clone(),
            assumed: !c.assumed.is_empty(),
            assumed_figures: c.assumed.join("; "),
            note,
            hint: what_to_change(&c.id).unwrap_or("").to_string(),
        }
    }
}

/// The optimizer: start against optimum.
#[derive(Debug, Clone, Serialize)]
pub struct OptimizerView {
    /// How it ended.
    pub status: String,
    /// Seed, evaluations, objective change.
    pub figures: Figures,
    /// (variable, unit, start, optimum, bounds, at bound).
    pub variables: Vec<[String; 6]>,
    /// (objective term, unit, start, optimum).
    pub objective: Vec<[String; 4]>,
    /// (constraint group, start worst g, optimum worst g, satisfied, active) at the optimum.
    pub constraints: Vec<[String; 5]>,
    /// The roller candidates: (designation, diameter, feasible, chosen, assumed).
    pub rollers: Vec<[String; 5]>,
    /// The optimizer's notes.
    pub notes: Vec<String>,
    /// The re-check of the optimized design.
    pub recheck: String,
}

/// A study of the run: its chart and table, or why it could not be made.
#[derive(Debug, Clone, Serialize)]
pub struct StudyView {
    /// Why the study could not be made (then nothing else is shown).
    pub not_made: Option<String>,
    /// (label, value with unit) figures above the table.
    pub figures: Vec<[String; 2]>,
    /// The table's column headings, units in brackets.
    pub header: Vec<String>,
    /// The table's rows, numbers in the headings' units.
    pub rows: Vec<Vec<String>>,
    /// The study's chart, as the run wrote it.
    pub chart: Option<Chart>,
    /// The study's JSON file.
    pub file: String,
}

pub(super) fn chart(files: &[OutputFile], name: &str) -> Option<Chart> {
    files.iter().find(|f| f.name == name).map(|f| Chart {
        file: f.name.clone(),
        svg: String::from_utf8_lossy(&f.bytes).into_owned(),
    })
}

pub(super) fn row(label: &str, value: String) -> [String; 2] {
    [label.to_string(), value]
}

/// (label, SI value, SI unit) rows, each value in its display unit.
fn shown(rows: &[(&str, f64, &str)]) -> Vec<[String; 2]> {
    rows.iter()
        .map(|&(label, v, unit)| row(label, display(v, unit)))
        .collect()
}

fn count(n: usize) -> String {
    format!("{n} count")
}

fn of_stride(percent: f64) -> String {
    format!("{percent:.1} % of the stride")
}

fn yes(b: bool) -> String {
    if b { "yes" } else { "no" }.to_string()
}

impl ReportView {
    /// The view of a run.
    pub fn new(input: &ReportInput) -> Self {
        let d = input.design;
        let a = input.analysis;
        // The outputs not made: (what, the detail once). The cause of cams that cannot be made is the
        // headline (`verdict`); the studies that need them say only that.
        let mut not_made: Vec<(&str, String)> = Vec::new();
        let mut cause = None;
        if let Err(e) = &a.cams {
            cause = Some(super::verdict::no_cam_headline("hip", e));
            not_made.push(("cams", format!("cam synthesis: {e}")));
        }
        if let Some(e) = input.drawings_error {
            not_made.push(("cam drawings", format!("cam drawings NOT MADE: {e}")));
        }
        let dynamics = input.dynamics.map(|o| dynamics_view(o, input.files));
        if let Some(Outcome::NotWalking(e)) = input.dynamics {
            not_made.push((
                "the walk (the PGO does not walk)",
                format!("walking dynamics: the PGO does not walk: {e}"),
            ));
        }
        if let Some(Err(e)) = input.pareto {
            not_made.push(("the Pareto front", format!("Pareto front NOT MADE: {e}")));
        }
        if let Some(Err(e)) = input.step_length {
            not_made.push((
                "the step-length study",
                format!("step-length study NOT MADE: {e}"),
            ));
        }
        if let Some(Err(e)) = a.knee.as_ref().map(|k| &k.cams) {
            cause.get_or_insert_with(|| super::verdict::no_cam_headline("knee", e));
            not_made.push(("knee cams", format!("knee cam synthesis: {e}")));
        }
        // The analysis' one enumeration of its checks: the rows `check`, `run`'s files and the re-check
        // read.
        let checks: Vec<CheckLine> = a.checks().iter().map(CheckLine::of_row).collect();
        let not_evaluated: Vec<[String; 3]> = a
            .not_evaluated()
            .into_iter()
            .map(|(key, n)| [key.owner.label(), n.id.clone(), n.reason.clone()])
            .collect();
        let failed: Vec<CheckLine> = checks.iter().filter(|c| !c.pass).cloned().collect();
        let mut files: Vec<String> = input.files.iter().map(|f| f.name.clone()).collect();
        files.push(super::REPORT_FILE.to_string());
        ReportView {
            design_name: d.name.clone(),
            description: d.description.clone(),
            content_hash: d.content_hash.clone(),
            version: env!("CARGO_PKG_VERSION").to_string(),
            source_name: input.source_name.to_string(),
            all_pass: failed.is_empty() && not_made.is_empty(),
            headline: cause.unwrap_or_else(|| {
                let what: Vec<&str> = not_made.iter().map(|(w, _)| *w).collect();
                super::verdict::checks_headline(failed.len(), &what)
            }),
            not_made: not_made.into_iter().map(|(_, line)| line).collect(),
            failed,
            stage_summaries: input.stage_summaries.to_vec(),
            design_json: chart(input.files, "design.json")
                .map(|c| c.svg)
                .unwrap_or_default(),
            fits: fit_figures(input),
            hip_chart: chart(input.files, "hip_trajectory.svg"),
            dynamics,
            loads: crate::stages::analysis::loads::load_summary(input.analysis),
            cams: input
                .analysis
                .cams
                .as_ref()
                .map(|stage| cam_views(input, stage, "cam.json"))
                .unwrap_or_default(),
            knee_cams: match input.analysis.knee.as_ref().map(|k| &k.cams) {
                Some(Ok(stage)) => cam_views(input, stage, "cam.json, knee_cam"),
                _ => Vec::new(),
            },
            checks,
            not_evaluated,
            optimizer: input.optimizer.map(|(o, r)| optimizer_view(o, r)),
            pareto: input
                .pareto
                .map(|p| super::studies::pareto_view(p, input.files)),
            step_length: input
                .step_length
                .map(|s| super::studies::step_length_view(s, input.files, walk_of(input.dynamics))),
            drawings: input
                .files
                .iter()
                .filter(|f| f.name.starts_with("drawings/"))
                .map(|f| f.name.clone())
                .collect(),
            files,
        }
    }
}

fn fit_figures(input: &ReportInput) -> Vec<Figures> {
    Leg::BOTH
        .iter()
        .map(|&leg| {
            let t = input.analysis.trajectories.leg(leg);
            let f = &t.fit;
            Figures {
                title: format!("{} leg", leg.name()),
                rows: vec![
                    row("harmonics", format!("{:?}", f.series.harmonics())),
                    row("period convention", f.convention.to_string()),
                    row("samples", count(f.samples)),
                    row("RMS error", format!("{:.4} deg", f.report.rms_error)),
                    row("largest error", format!("{:.4} deg", f.report.max_error)),
                    row("largest error at", of_stride(100.0 * f.report.max_error_at)),
                ],
            }
        })
        .collect()
}

/// The walk of the run's dynamics, when the PGO walked.
fn walk_of(dynamics: Option<&Outcome>) -> Option<&crate::math::dynamics::Simulation> {
    match dynamics {
        Some(Outcome::Walked(sim)) => Some(sim),
        _ => None,
    }
}

/// "why the stride is not twice the step": a stride is one heel's advance between its heel strikes, the
/// sum of the two steps of a stride only when no sole slides in stance (docs/report.md, "Figures with
/// two meanings").
pub(super) fn stride_against_steps(
    f: &crate::math::dynamics::figures::Figures,
) -> Option<[String; 2]> {
    let stride = f.stride_length_m?;
    Some(row(
        "why the stride is not twice the step",
        format!(
            "the stride ({}) is one heel's advance from one of its heel strikes to the next; the two steps of a stride (2 x {} = {}) add up to it only when no sole slides in stance, and these soles slide {} per stance (force-weighted)",
            display(stride, "m"),
            display(f.step_length_m, "m"),
            display(2.0 * f.step_length_m, "m"),
            display(f.slip_per_stance_m, "m"),
        ),
    ))
}

fn dynamics_view(outcome: &Outcome, files: &[OutputFile]) -> DynamicsView {
    match outcome {
        Outcome::NotWalking(e) => DynamicsView {
            diverged: Some(e.to_string()),
            panel: None,
        },
        Outcome::Walked(sim) => {
            let f = &sim.figures;
            let mut rows = shown(&[
                ("peak vertical ground force", f.peak_vertical_force_n, "N"),
                ("peak propulsive force", f.peak_propulsive_force_n, "N"),
                ("peak braking force", f.peak_braking_force_n, "N"),
            ]);
            rows.extend([
                row(
                    "vertical force against Winter (RMS)",
                    format!("{:.3} body weights", f.vertical_force_rms_vs_winter_bw),
                ),
                row("stance", of_stride(f.stance_percent)),
                row("double support", of_stride(f.double_support_percent)),
                row(
                    "walking speed",
                    format!("{:.3} m/s", f.walking_speed_m_per_s),
                ),
            ]);
            rows.extend(shown(&[(
                "simulated step length at heel strike (heel to heel)",
                f.step_length_m,
                "m",
            )]));
            rows.push(row(
                "simulated stride length (one heel, heel strike to heel strike)",
                f.stride_length_m
                    .map_or("not evaluated".to_string(), |v| display(v, "m")),
            ));
            rows.extend(stride_against_steps(f));
            rows.extend(shown(&[
                ("slip per stance", f.slip_per_stance_m, "m"),
                ("hip moment peak", f.hip_moment_peak_n_m, "N*m"),
                ("knee moment peak", f.knee_moment_peak_n_m, "N*m"),
                ("mean mechanical power", f.mean_mechanical_power_w, "W"),
            ]));
            rows.extend(
                f.not_evaluated
                    .iter()
                    .map(|n| row(n.figure, n.reason.clone())),
            );
            DynamicsView {
                diverged: None,
                panel: Some(Panel {
                    figures: Figures {
                        title: "key figures (dynamics/dynamics.json)".into(),
                        rows,
                    },
                    charts: [
                        "dynamics/grf_vertical.svg",
                        "dynamics/grf_fore_aft.svg",
                        "dynamics/contact_timeline.svg",
                        "dynamics/joint_moments.svg",
                    ]
                    .iter()
                    .filter_map(|n| chart(files, n))
                    .collect(),
                }),
            }
        }
    }
}

/// One joint's cam panels, leg by leg, from the report its `cam.json` entry serialises (`json`: where, in
/// words), with the charts the run wrote under the joint's file prefix.
fn cam_views(input: &ReportInput, stage: &crate::stages::cam::CamStage, json: &str) -> Vec<Panel> {
    let joint = stage.settings.joint;
    let report = stage.report(&input.design.name);
    report
        .legs
        .iter()
        .map(|s| {
            let leg = s.leg.name();
            let range = |a: f64, b: f64, unit: &str| {
                format!("{} .. {}", display(a, unit), display(b, unit))
            };
            let mut rows = vec![
                row(
                    "r2 (prime circle radius)",
                    range(s.r2_min_m, s.r2_max_m, "m"),
                ),
                row(
                    "transmission angle",
                    range(
                        s.transmission_angle_min_deg,
                        s.transmission_angle_max_deg,
                        "deg",
                    ),
                ),
            ];
            rows.extend(shown(&[
                ("roller radius", s.roller_radius_m, "m"),
                ("base circle radius", s.base_circle_radius_m, "m"),
                ("cam outer radius", s.cam_outer_radius_m, "m"),
                ("|pressure angle| max", s.pressure_angle_max_deg, "deg"),
                (
                    "least radius of curvature of the pitch curve",
                    s.pitch_radius_of_curvature_min_m,
                    "m",
                ),
            ]));
            rows.push(row("samples", count(s.samples)));
            let charts = [
                "profile",
                "r2",
                "pressure_angle",
                "transmission_angle",
                "svaj",
            ]
            .iter()
            .filter_map(|c| {
                chart(
                    input.files,
                    &format!("{}cam_{c}_{leg}.svg", joint.file_prefix()),
                )
            })
            .collect();
            let label = match joint {
                crate::core::legs::Joint::Hip => "leg",
                crate::core::legs::Joint::Knee => "knee",
            };
            Panel {
                figures: Figures {
                    title: format!("{leg} {label} ({json})"),
                    rows,
                },
                charts,
            }
        })
        .collect()
}

fn status(s: &Status) -> String {
    match s {
        Status::Optimal => "optimal: a feasible KKT point".into(),
        Status::FeasibleNotConverged { stop } => {
            format!("feasible, not converged to the KKT tolerance ({stop:?})")
        }
        Status::Infeasible {
            most_violated,
            violation,
            at_stride_fraction,
        } => format!(
            "INFEASIBLE: no feasible design in the bounds; most violated {most_violated} by {:.2} % of its limit at {:.1} % of the stride",
            100.0 * violation,
            100.0 * at_stride_fraction
        ),
    }
}

fn objective(c: &CandidateReport, term: usize) -> f64 {
    c.objective_terms.get(term).map_or(f64::NAN, |t| t.value_si)
}

fn optimizer_view(o: &Optimized, recheck: &Recheck) -> OptimizerView {
    let out = &o.outcome;
    let u = DisplayUnit::of;
    let variables = out
        .start
        .variables
        .iter()
        .zip(&out.optimum.variables)
        .map(|(s, e)| {
            let du = u(s.unit);
            [
                s.name.to_string(),
                du.unit.to_string(),
                du.number(s.value_si),
                du.number(e.value_si),
                format!("{} .. {}", du.number(e.lower_si), du.number(e.upper_si)),
                yes(e.at_bound),
            ]
        })
        .collect();
    let objective = out
        .optimum
        .objective_terms
        .iter()
        .enumerate()
        .map(|(i, t)| {
            let du = u(t.unit);
            [
                t.term.key().to_string(),
                du.unit.to_string(),
                du.number(objective(&out.start, i)),
                du.number(t.value_si),
            ]
        })
        .collect();
    let constraints = out
        .optimum
        .constraints
        .iter()
        .map(|g| {
            let start = out.start.constraints.iter().find(|s| s.group == g.group);
            [
                g.group.to_string(),
                start.map_or("-".into(), |s| signed_g(s.worst_g)),
                signed_g(g.worst_g),
                yes(g.satisfied),
                yes(g.active),
            ]
        })
        .collect();
    let rollers = o
        .rollers
        .iter()
        .map(|r| {
            [
                r.designation.clone(),
                display(r.roller_diameter_m, "m"),
                r.feasible.map_or("-".into(), yes),
                yes(r.chosen),
                yes(r.assumed),
            ]
        })
        .collect();
    let recheck = match (&recheck.infeasible, recheck.passes) {
        (Some(e), _) => format!("optimized design: cams cannot be synthesized: {e}"),
        (None, true) => "optimized design: every check passes".into(),
        (None, false) => {
            let mut ids: Vec<String> = Vec::new();
            for f in &recheck.failures {
                let label = format!(
                    "{}{}",
                    f.check.id,
                    if f.unchanged_from_start {
                        " (same value as the starting design)"
                    } else {
                        ""
                    }
                );
                if !ids.contains(&label) {
                    ids.push(label);
                }
            }
            format!("optimized design FAILS: {}", ids.join(", "))
        }
    };
    OptimizerView {
        status: status(&out.result),
        figures: Figures {
            title: "run (optimize.json)".into(),
            rows: vec![
                row("seed", out.seed.to_string()),
                row("evaluations (this roller)", count(out.evaluations)),
                row("evaluations (all rollers)", count(o.evaluations)),
                row(
                    "objective change",
                    format!("{:+.2} %", 100.0 * out.objective_change),
                ),
            ],
        },
        variables,
        objective,
        constraints,
        rollers,
        notes: o.notes.clone(),
        recheck,
    }
}
