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

/// Budgets inside the documented ranges stay inside the machine: a million samples needed 17 GB in
/// `run`, 1e9 swarm evaluations or a Pareto front of 1e9 designs were accepted.
#[test]
fn resource_budgets_are_capped_with_a_clear_refusal() {
    let design = "designs/thesis_foot_release.toml";
    refused(
        &["validate", design, "--set", "hip-cam.samples=1000000"],
        &["hip-cam.samples: must be in 8..=100000"],
    );
    assert_eq!(
        gaitcam(&["validate", design, "--set", "hip-cam.samples=100000"]).code,
        0
    );
    refused(
        &[
            "validate",
            design,
            "--set",
            "optimize.particles=10000",
            "--set",
            "optimize.iterations=100000",
        ],
        &["optimize.iterations: particles x iterations is 1000000000 evaluations"],
    );
    refused(
        &["optimize", design, "--pareto", "1000000000"],
        &["--pareto: needs 2 to 100 designs"],
    );
}
