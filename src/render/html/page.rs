//! The report's page: what it is built from ([`ReportInput`]) and the embedded template that lays the
//! view out as HTML ([`report_html`]).

use super::ReportView;
use crate::design::Design;
use crate::io::output::OutputFile;
use crate::math::dynamics::Outcome;
use crate::optimize::pareto::ParetoPoint;
use crate::optimize::recheck::Recheck;
use crate::optimize::roller::Optimized;
use crate::stages::analysis::Analysis;
use crate::study::StepLengthStudy;

/// Why a study of the run was not made: the run's own error, shown by its message.
pub type WhyNotMade<'a> = &'a (dyn std::error::Error + Send + Sync);

/// The report's file name in a run folder.
pub const REPORT_FILE: &str = "report.html";

/// The template, embedded in the library.
const TEMPLATE: &str = include_str!("templates/report.html");

/// Everything a report is built from: the values the run's other files were written from.
#[derive(Debug, Clone, Copy)]
pub struct ReportInput<'a> {
    /// The checked design.
    pub design: &'a Design,
    /// Where the design came from (the design file's name as given, or "built-in").
    pub source_name: &'a str,
    /// The design's analysis: trajectories, cams (or why not), strength and drive checks.
    pub analysis: &'a Analysis,
    /// The walking dynamics' outcome, when the run has one.
    pub dynamics: Option<&'a Outcome>,
    /// The optimizer's result and the full re-check of the optimized design, when the optimizer ran.
    pub optimizer: Option<(&'a Optimized, &'a Recheck)>,
    /// The optimizer's Pareto front (`optimize_pareto.json`), or why it could not be made; `None` when
    /// the run did not ask for it.
    pub pareto: Option<Result<&'a [ParetoPoint], WhyNotMade<'a>>>,
    /// The step-length study (`step_length.json`), or why it could not be made; `None` when the run did
    /// not ask for it.
    pub step_length: Option<Result<&'a StepLengthStudy, WhyNotMade<'a>>>,
    /// Why the cam drawings could not be made, if so.
    pub drawings_error: Option<&'a str>,
    /// The files the run writes besides the report, in order (their SVG charts are embedded).
    pub files: &'a [OutputFile],
    /// One line per stage, as the console shows them.
    pub stage_summaries: &'a [String],
}

/// Why a report could not be rendered (a bug in the template or the view: exit code 2).
#[derive(Debug, thiserror::Error)]
#[error("internal error rendering {REPORT_FILE}: {0}")]
pub struct ReportError(String);

/// The report as HTML text.
pub fn report_html(input: &ReportInput) -> Result<String, ReportError> {
    render(&ReportView::new(input))
}

/// Renders a prepared view with the embedded template.
pub fn render(view: &ReportView) -> Result<String, ReportError> {
    let mut env = minijinja::Environment::new();
    env.set_undefined_behavior(minijinja::UndefinedBehavior::Strict);
    env.add_template(REPORT_FILE, TEMPLATE)
        .map_err(|e| ReportError(e.to_string()))?;
    let template = env
        .get_template(REPORT_FILE)
        .map_err(|e| ReportError(e.to_string()))?;
    let mut html = template
        .render(minijinja::value::Value::from(minijinja::value::Serde(view)))
        .map_err(|e| ReportError(format!("{e:#}")))?;
    if !html.ends_with('\n') {
        html.push('\n');
    }
    Ok(html)
}
