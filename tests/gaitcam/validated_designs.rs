//! Every design that validates ends in exit 0 or 1: a seeded mutation fuzzer over the reference design's
//! fields (zero, tiny, huge, negative and ordinary factors, one to three fields at a time), run through
//! the commands. A design that `validate` refuses is skipped; one it accepts must never end in exit 2.

use crate::common::*;
use rand::{Rng, SeedableRng};

const DESIGN: &str = "designs/thesis_foot_release.toml";

/// Fields with their unit and reference value.
const FIELDS: [(&str, &str, f64); 20] = [
    ("hip-cam.r1", "in", 5.0),
    ("hip-cam.r3", "in", 3.7),
    ("hip-cam.r4", "in", 2.6),
    ("hip-cam.theta1", "deg", -90.0),
    ("hip-cam.theta2", "deg", -90.0),
    ("hip-cam.guide-offset", "in", 0.5),
    ("hip-cam.roller-diameter", "in", 0.6),
    ("hip-cam.first-guess-r2", "in", 1.0),
    ("hip-cam.first-guess-theta3", "deg", 150.0),
    ("limits.pressure-angle-max", "deg", 30.0),
    ("limits.transmission-angle-min", "deg", 40.0),
    ("load-case.follower-force-peak", "N", 7245.0),
    ("load-case.hip-moment-peak", "N*m", 77.5),
    ("load-case.ground-force-peak", "N", 1100.0),
    ("foot-release.stroke", "mm", 30.0),
    ("foot-release.plate-stack", "mm", 100.0),
    ("foot-release.worm.center-distance", "in", 1.625),
    ("foot-release.worm.pressure-angle", "deg", 14.5),
    ("foot-release.motor.rated-torque", "oz*in", 80.0),
    ("gait.stride-period", "s", 1.1),
];

const FACTORS: [f64; 12] = [
    0.0, 1e-6, 0.01, 0.1, 0.5, 0.9, 1.1, 2.0, 10.0, 1e3, 1e6, -1.0,
];

/// `count` seeded sets of overrides.
fn mutations(seed: u64, count: usize) -> Vec<Vec<String>> {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    (0..count)
        .map(|_| {
            let n = rng.random_range(1..=3);
            (0..n)
                .map(|_| {
                    let (field, unit, value) = FIELDS[rng.random_range(0..FIELDS.len())];
                    let factor = FACTORS[rng.random_range(0..FACTORS.len())];
                    format!("{field}={} {unit}", value * factor)
                })
                .collect()
        })
        .collect()
}

/// Runs `command` on every mutation that validates; returns how many validated.
fn no_exit_2(command: &[&str], seed: u64, count: usize) -> usize {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let mut validated = 0;
    for sets in mutations(seed, count) {
        let mut set_args = Vec::new();
        for s in &sets {
            set_args.extend(["--set", s.as_str()]);
        }
        let mut validate = vec!["validate", DESIGN, "--quiet"];
        validate.extend(&set_args);
        if gaitcam(&validate).code != 0 {
            continue;
        }
        validated += 1;
        let mut args = command.to_vec();
        args.extend([DESIGN, "--quiet"]);
        args.extend(&set_args);
        if matches!(command[0], "export" | "run") {
            args.extend(["--out", out.to_str().unwrap()]);
        }
        if command[0] == "export" {
            args.push("--force");
        }
        let r = gaitcam(&args);
        assert!(
            r.code <= 1,
            "{command:?} {sets:?}: exit {}: {}",
            r.code,
            r.stderr
        );
    }
    validated
}

#[test]
fn cam_check_and_export_never_exit_2_on_a_validated_design() {
    for command in ["cam", "check", "export"] {
        let validated = no_exit_2(&[command], 11, 60);
        assert!(
            validated >= 20,
            "{command}: only {validated} of 60 validated"
        );
    }
}

#[test]
fn optimize_and_run_never_exit_2_on_a_validated_design() {
    for command in ["optimize", "run"] {
        let validated = no_exit_2(&[command], 12, 8);
        assert!(validated >= 2, "{command}: only {validated} of 8 validated");
    }
}
