//! What `gaitcam run` did, for people.

use super::RunReport;

/// A run for people: each stage's summary, the files written and, when something failed, what.
pub fn run_text(report: &RunReport) -> String {
    let mut text = String::new();
    for s in &report.stage_summaries {
        text.push_str(s);
        text.push('\n');
    }
    text.push_str(&format!(
        "{} files written to {}:",
        report.files.len(),
        report.out_dir.display()
    ));
    for f in &report.files {
        text.push_str(&format!("\n  {}", f.display()));
    }
    if !report.complete {
        // The cause in one line (the detail is the stage's line above, once).
        text.push('\n');
        text.push_str(&report.headline);
    } else if report.any_check_failed {
        text.push_str("\nsome checks FAILED (listed above); --strict makes that exit 1");
    }
    text
}
