//! Options that would do nothing are refused (exit 2, naming the option), not silently ignored.

use crate::common::*;

/// Exit 2 and every fragment in stderr.
fn refused(args: &[&str], fragments: &[&str]) {
    let r = gaitcam(args);
    assert_eq!(r.code, 2, "{args:?}: {}", r.stderr);
    for f in fragments {
        assert!(
            r.stderr.contains(f),
            "{args:?}: expected {f:?} in:\n{}",
            r.stderr
        );
    }
    assert!(r.stdout.is_empty(), "{args:?}: {}", r.stdout);
}

#[test]
fn csv_where_a_command_has_no_table_is_refused() {
    let design = "designs/thesis_foot_release.toml";
    refused(
        &["validate", design, "--format", "csv"],
        &["invalid value 'csv'", "--format"],
    );
    refused(
        &["check", design, "--format", "csv"],
        &["invalid value 'csv'", "--format"],
    );
    refused(
        &["optimize", design, "--format", "csv"],
        &["--format csv: only the Pareto front"],
    );
    // The formats that exist still work.
    assert_eq!(gaitcam(&["validate", design, "--format", "json"]).code, 0);
}

#[test]
fn set_on_fit_is_refused_even_for_a_known_field() {
    for set in ["hip-cam.r4=2.7 in", "no.such.key=1"] {
        refused(&["fit", "--set", set], &["--set: fit reads no design file"]);
    }
}

#[test]
fn fit_phase_shift_outside_a_stride_is_refused() {
    for bad in ["1", "-0.25", "1.5", "NaN", "inf"] {
        refused(
            &["fit", &format!("--phase-shift={bad}")],
            &["--phase-shift: must be a stride fraction in [0, 1)"],
        );
    }
    assert_eq!(gaitcam(&["fit", "--phase-shift", "0.5", "--quiet"]).code, 0);
}

#[test]
fn optimize_options_without_the_option_they_modify_are_refused() {
    refused(&["optimize", "--plot", "front.svg"], &["--pareto"]);
    refused(&["optimize", "--force"], &["--write"]);
    refused(
        &["optimize", "--pareto", "3", "--write", "x.toml"],
        &["cannot be used with"],
    );
}
