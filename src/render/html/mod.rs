//! The engineering report of a run (`report.html`): one self-contained HTML page (inline SVG and CSS, no
//! network, no script) that says what was designed, from what, what passes, what fails and by how much.
//!
//! The report reads the same values the run's JSON files serialise (`design.json`, `hip_fit.json`,
//! `dynamics/dynamics.json`, `cam.json`, `strength.json`, `optimize.json`, `optimize_pareto.json`,
//! `step_length.json`) and embeds the run's own SVG
//! charts byte for byte, so the report and the files cannot disagree. The page is laid out by a
//! minijinja template (`templates/report.html`, embedded at compile time: `page`); `view` turns the results
//! into the rows the template shows, every number in its display unit ([`crate::core::units::DisplayUnit`]).
//! Same input, same bytes: no dates, no absolute paths, no random ids.

mod hints;
mod page;
pub mod studies;
pub mod verdict;
mod view;

pub use hints::what_to_change;
pub use page::{render, report_html, ReportError, ReportInput, WhyNotMade, REPORT_FILE};
pub use view::{CheckLine, ReportView, StudyView};

#[cfg(test)]
mod tests;
