//! A user's small annoyances (issue 25 item 12): messages that blame the wrong option, repeat themselves,
//! echo 300 digits or give the wrong first error; help texts that omit what an option accepts.

use crate::common::*;

#[test]
fn the_samples_error_blames_samples_not_set() {
    let o = gaitcam(&["cam", "designs/reference_exact.toml", "--samples", "0"]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert!(o.stderr.contains("hip-cam.samples"), "{}", o.stderr);
    assert!(o.stderr.contains("(from --samples 0)"), "{}", o.stderr);
    assert!(!o.stderr.contains("--set"), "{}", o.stderr);
}

#[test]
fn fit_with_a_mistyped_joint_names_the_joint() {
    let o = gaitcam(&["fit", "--joint", "hipp"]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    let first = o.stderr.lines().next().unwrap_or("");
    assert!(
        first.contains("unknown joint \"hipp\", did you mean \"hip\"?"),
        "{}",
        o.stderr
    );
    assert!(!o.stderr.contains("harmonic"), "{}", o.stderr);
}

#[test]
fn known_keys_are_listed_once_each() {
    for set in [
        "foot-release.motor.modle=\"x\"",
        "hip-cam.safety-factor=2",
        "foot-release.colour=1",
    ] {
        let o = gaitcam(&["validate", "designs/reference_exact.toml", "--set", set]);
        assert_eq!(o.code, 2, "{set}: {}", o.stderr);
        let known = o
            .stderr
            .split("known keys here: ")
            .nth(1)
            .and_then(|rest| rest.split(" (from").next())
            .unwrap_or_else(|| panic!("{set}: {}", o.stderr));
        let keys: Vec<&str> = known.split(", ").collect();
        let mut distinct = keys.clone();
        distinct.sort_unstable();
        distinct.dedup();
        assert_eq!(keys.len(), distinct.len(), "{set}: {known}");
    }
}

#[test]
fn a_value_of_300_digits_is_echoed_with_a_few() {
    for set in [
        "gait.toe-off=1e300",
        "hip-cam.cam-material.poisson=1e300",
        "foot-release.release-fraction=-1e300",
    ] {
        let o = gaitcam(&["validate", "designs/reference_exact.toml", "--set", set]);
        assert_eq!(o.code, 2, "{set}: {}", o.stderr);
        let longest = o
            .stderr
            .split(|c: char| !c.is_ascii_digit())
            .map(str::len)
            .max()
            .unwrap_or(0);
        assert!(
            longest <= 17,
            "{set}: a number of {longest} digits in\n{}",
            o.stderr
        );
        assert!(o.stderr.contains("e300"), "{set}: {}", o.stderr);
    }
}

#[test]
fn help_lists_the_variants_variables_and_subcommands_accepted() {
    let o = gaitcam(&["simulate", "--help"]);
    for v in [
        "normal",
        "foot-release",
        "knee-release",
        "foot-knee-release",
        "current-pgo",
    ] {
        assert!(
            o.stdout.contains(v),
            "simulate --help omits {v}:\n{}",
            o.stdout
        );
    }
    let o = gaitcam(&["optimize", "--help"]);
    for v in [
        "r1",
        "guide-offset",
        "crank-offset",
        "roller",
        "foot-release-motor",
        "worm-set",
        "hip-motor",
        "cam-size",
        "follower-force",
        "pressure-angle",
    ] {
        assert!(
            o.stdout.contains(v),
            "optimize --help omits {v}:\n{}",
            o.stdout
        );
    }
    let o = gaitcam(&["--help"]);
    for s in [
        "step-length",
        "forward",
        "four-bar",
        "variants",
        "release",
        "tolerance",
    ] {
        assert!(
            o.stdout.contains(s),
            "--help omits study {s}:\n{}",
            o.stdout
        );
    }
    // What the help lists is what the command takes.
    let o = gaitcam(&[
        "optimize",
        "designs/reference_exact.toml",
        "--variables",
        "r1,rollr",
    ]);
    assert_eq!(o.code, 2);
    assert!(
        o.stderr.contains("rollr") && o.stderr.contains("roller"),
        "{}",
        o.stderr
    );
}
