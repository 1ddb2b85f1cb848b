//! Issue 25, item 8: the verdict of a run whose cams cannot be made is one headline that names the
//! cause, with the detail once below it (report.html's verdict box and the run's summary).

use crate::common::*;

#[test]
fn an_infeasible_run_has_one_headline_naming_the_cause() {
    let (_dir, out, r) = run_in_temp(&["--set", "hip-cam.r3=\"1 in\""]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    let headline = r
        .stdout
        .lines()
        .last()
        .unwrap_or_else(|| panic!("{}", r.stdout));
    assert!(
        headline.starts_with("FAILED: no cam can be made: the linkage does not assemble at ")
            && headline.ends_with(" leg)"),
        "{headline}"
    );
    // The detail (the synthesis diagnostic) once in the summary, on the stage's own line.
    let detail = "synthesis failed at sample";
    assert_eq!(r.stdout.matches(detail).count(), 1, "{}", r.stdout);

    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    let start = html.find("<div class=\"verdict").unwrap();
    let verdict = &html[start..start + html[start..].find("</div>").unwrap()];
    assert!(
        verdict.contains(&format!("<p class=\"big\">{headline}</p>")),
        "{verdict}"
    );
    assert!(!verdict.contains("0 checks failed"), "{verdict}");
    assert_eq!(verdict.matches(detail).count(), 1, "{verdict}");
}
