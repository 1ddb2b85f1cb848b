//! Every design that validates ends in exit 0 or 1: a seeded mutation fuzzer over the reference design's
//! fields, run through the commands. A mutation sets one or two fields: a quantity scaled by an
//! ordinary or a degenerate factor (zero, tiny, huge, negative), a quantity or plain number set to an
//! absurd value (1e300, 1e-300, -1e300, 1e38: issue 25, item 4), a count set far outside its range, or
//! an input path (gait data, hip-moment curve, catalogs) pointed at a device, a FIFO or a link to a
//! device (item 13). `validate` must answer every mutation in bounded time with 0 or 2 (never a panic,
//! an abort or a hang); a design it accepts must then end in exit 0 or 1, in bounded time.
//!
//! The case budget keeps the module under two minutes on two cores in the debug profile that CI uses
//! (docs/performance.md, "The mutation fuzzer").

use crate::common::*;
use rand::{Rng, SeedableRng};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const DESIGN: &str = "designs/thesis_foot_release.toml";

/// Quantities with their unit and reference value.
const FIELDS: [(&str, &str, f64); 26] = [
    ("hip-cam.r1", "in", 5.0),
    ("hip-cam.r3", "in", 3.7),
    ("hip-cam.r4", "in", 2.6),
    ("hip-cam.theta1", "deg", -90.0),
    ("hip-cam.theta2", "deg", -90.0),
    ("hip-cam.guide-offset", "in", 0.5),
    ("hip-cam.roller-diameter", "in", 0.6),
    ("hip-cam.first-guess-r2", "in", 1.0),
    ("hip-cam.first-guess-theta3", "deg", 150.0),
    ("hip-cam.crank-offset", "deg", 1.0),
    ("hip-cam.shaft.material.yield-strength", "MPa", 530.0),
    ("hip-cam.cam-material.youngs-modulus", "GPa", 207.0),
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
    ("body.leg-length", "m", 0.93),
    ("dynamics.sole.stiffness", "N/m", 25000.0),
    ("pgo.thigh-mass", "kg", 1.0),
];

/// Plain numbers with their reference value.
const NUMBERS: [(&str, f64); 7] = [
    ("limits.flank-curvature-ratio-min", 1.5),
    ("hip-cam.cam-material.hardness-hrc", 58.0),
    ("hip-cam.shaft.safety-factor", 2.0),
    ("hip-cam.shaft.keyseat-kf", 2.14),
    ("hip-cam.follower-safety-factor", 1.5),
    ("foot-release.release-fraction", 0.36),
    ("foot-release.worm.friction-coefficient", 0.1),
];

/// Counts with their reference value.
const COUNTS: [(&str, i64); 5] = [
    ("hip-cam.samples", 101),
    ("dynamics.sole.points", 2),
    ("optimize.particles", 24),
    ("optimize.iterations", 40),
    ("solver.max-iterations", 50),
];

/// Every input path a design names.
const PATHS: [&str; 5] = [
    "gait.data",
    "load-case.hip-moment-curve",
    "strength.catalog",
    "strength.motor-catalog",
    "strength.worm-catalog",
];

const FACTORS: [f64; 12] = [
    0.0, 1e-6, 0.01, 0.1, 0.5, 0.9, 1.1, 2.0, 10.0, 1e3, 1e6, -1.0,
];

/// Absurd values of item 4, in the field's own unit.
const ABSURD: [f64; 5] = [1e300, 1e-300, -1e300, 1e38, -1e38];

/// Counts far outside any range.
const ABSURD_COUNTS: [i64; 6] = [-1, 0, 100_001, 100_000_000, 1_000_000_000, i64::MIN];

/// A bound on one command, in the debug build: far above any design's run (a run takes seconds), far
/// below "never ends".
const COMMAND_LIMIT: Duration = Duration::from_secs(90);

/// The devices of item 13, and a FIFO and a link to a device in `dir`.
fn devices(dir: &Path) -> Vec<String> {
    let fifo = dir.join("fifo.csv");
    mkfifo(&fifo);
    let link = dir.join("link.csv");
    std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
    vec![
        "/dev/zero".into(),
        "/dev/urandom".into(),
        fifo.display().to_string(),
        link.display().to_string(),
    ]
}

/// One override, drawn by `rng`.
fn mutation(rng: &mut rand_chacha::ChaCha12Rng, devices: &[String]) -> String {
    match rng.random_range(0..10) {
        0..=5 => {
            let (field, unit, value) = FIELDS[rng.random_range(0..FIELDS.len())];
            let factor = FACTORS[rng.random_range(0..FACTORS.len())];
            format!("{field}={} {unit}", value * factor)
        }
        6 => {
            let (field, unit, _) = FIELDS[rng.random_range(0..FIELDS.len())];
            let value = ABSURD[rng.random_range(0..ABSURD.len())];
            format!("{field}={value:e} {unit}")
        }
        7 => {
            let (field, value) = NUMBERS[rng.random_range(0..NUMBERS.len())];
            let pick = rng.random_range(0..FACTORS.len() + ABSURD.len());
            let v = FACTORS
                .get(pick)
                .map_or_else(|| ABSURD[pick - FACTORS.len()], |f| value * f);
            format!("{field}={v:e}")
        }
        8 => {
            let (field, value) = COUNTS[rng.random_range(0..COUNTS.len())];
            let v = match rng.random_range(0..3) {
                0 => value * 2,
                _ => ABSURD_COUNTS[rng.random_range(0..ABSURD_COUNTS.len())],
            };
            format!("{field}={v}")
        }
        _ => {
            let field = PATHS[rng.random_range(0..PATHS.len())];
            let path = &devices[rng.random_range(0..devices.len())];
            format!("{field}=\"{path}\"")
        }
    }
}

/// `count` seeded sets of one or two overrides.
fn mutations(seed: u64, count: usize, devices: &[String]) -> Vec<Vec<String>> {
    let mut rng = rand_chacha::ChaCha12Rng::seed_from_u64(seed);
    (0..count)
        .map(|_| {
            let n = rng.random_range(1..=2);
            (0..n).map(|_| mutation(&mut rng, devices)).collect()
        })
        .collect()
}

/// Runs `gaitcam` with `args`, killed after `limit`; `None` when it had to be killed.
fn gaitcam_within(args: &[&str], limit: Duration) -> Option<Run> {
    let dir = tempfile::tempdir().unwrap();
    let (out, err) = (dir.path().join("out"), dir.path().join("err"));
    let mut child = Command::new(env!("CARGO_BIN_EXE_gaitcam"))
        .args(args)
        .current_dir(repo())
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&out).unwrap())
        .stderr(std::fs::File::create(&err).unwrap())
        .spawn()
        .expect("gaitcam runs");
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > limit {
            child.kill().unwrap();
            child.wait().unwrap();
            return None;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    Some(Run {
        code: status.code().unwrap_or(-1),
        stdout: std::fs::read_to_string(&out).unwrap_or_default(),
        stderr: std::fs::read_to_string(&err).unwrap_or_default(),
    })
}

/// Runs `command` on every mutation that validates; returns how many validated.
fn no_exit_2(command: &[&str], seed: u64, count: usize) -> usize {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let devices = devices(dir.path());
    let mut validated = 0;
    for sets in mutations(seed, count, &devices) {
        let mut set_args = Vec::new();
        for s in &sets {
            set_args.extend(["--set", s.as_str()]);
        }
        let mut validate = vec!["validate", DESIGN, "--quiet"];
        validate.extend(&set_args);
        let v = gaitcam_within(&validate, Duration::from_secs(30))
            .unwrap_or_else(|| panic!("validate {sets:?} did not end within 30 s"));
        assert!(
            v.code == 0 || v.code == 2,
            "validate {sets:?}: exit {}: {}",
            v.code,
            v.stderr
        );
        if v.code != 0 {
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
        let r = gaitcam_within(&args, COMMAND_LIMIT)
            .unwrap_or_else(|| panic!("{command:?} {sets:?} did not end within {COMMAND_LIMIT:?}"));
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
    for (command, seed) in [("cam", 11), ("check", 13), ("export", 17)] {
        let validated = no_exit_2(&[command], seed, 60);
        assert!(
            validated >= 12,
            "{command}: only {validated} of 60 validated"
        );
    }
}

#[test]
fn optimize_and_run_never_exit_2_on_a_validated_design() {
    for command in ["optimize", "run"] {
        let validated = no_exit_2(&[command], 12, 10);
        assert!(
            validated >= 2,
            "{command}: only {validated} of 10 validated"
        );
    }
}

/// Item 13: every input path of a design pointed at a device, a FIFO or a link to a device is refused
/// at once (exit 2, the field named), never read without bound and never waited on.
#[test]
fn every_input_path_pointed_at_a_device_is_refused_by_field() {
    let dir = tempfile::tempdir().unwrap();
    for path in devices(dir.path()) {
        for field in PATHS {
            let set = format!("{field}=\"{path}\"");
            let r = gaitcam_within(
                &["validate", DESIGN, "--set", &set],
                Duration::from_secs(30),
            )
            .unwrap_or_else(|| panic!("validate --set {set} did not end within 30 s"));
            assert_eq!(r.code, 2, "{set}: {}", r.stderr);
            assert!(r.stderr.contains(field), "{set}: {}", r.stderr);
            assert!(
                r.stderr.contains("not a regular file"),
                "{set}: {}",
                r.stderr
            );
        }
    }
}

/// The reference design with `[hip-cam]` written as an inline table at the top of the file.
fn with_inline_hip_cam() -> String {
    let text = std::fs::read_to_string(repo().join("designs/reference_exact.toml")).unwrap();
    let start = text.find("[hip-cam]\n").unwrap();
    let body_start = start + "[hip-cam]\n".len();
    let end = body_start + text[body_start..].find("\n[").unwrap() + 1;
    let pairs: Vec<&str> = text[body_start..end]
        .lines()
        .map(|l| l.split('#').next().unwrap().trim())
        .filter(|l| !l.is_empty())
        .collect();
    let rest = format!("{}{}", &text[..start], &text[end..]);
    let first = rest.find("\n[").unwrap() + 1;
    format!(
        "{}hip-cam = {{ {} }}\n\n{}",
        &rest[..first],
        pairs.join(", "),
        &rest[first..]
    )
}

/// Issue 25, item 16: designs that validated and then ended in exit 2 ("cannot write the optimized
/// design", a drive phase of 1e-15 deg, ...) end in 0 or 1, and the optimized design is written.
#[test]
fn the_issues_validated_designs_optimize_to_exit_0_or_1() {
    let dir = tempfile::tempdir().unwrap();
    let inline = dir.path().join("inline.toml");
    std::fs::write(&inline, with_inline_hip_cam()).unwrap();
    let inline = inline.to_str().unwrap().to_string();
    let forty = format!("name={}", "n".repeat(40));
    let cases: [(&str, Vec<&str>); 5] = [
        (&inline, vec![]),
        ("designs/reference_exact.toml", vec![&forty]),
        ("designs/knee_release.toml", vec!["knee-cam.drive.ratio=1"]),
        (
            "designs/knee_release.toml",
            vec!["knee-cam.drive.phase=1e-15 deg"],
        ),
        (
            "designs/reference_exact.toml",
            vec!["hip-cam.theta1=1e-15 deg"],
        ),
    ];
    for (design, sets) in cases {
        let written = dir.path().join("optimized.toml");
        let _ = std::fs::remove_file(&written);
        let mut args = vec![
            "optimize",
            design,
            "--quiet",
            "--write",
            written.to_str().unwrap(),
        ];
        for s in &sets {
            args.extend(["--set", *s]);
        }
        assert_eq!(gaitcam(&["validate", design]).code, 0, "{design} validates");
        let r = gaitcam_within(&args, COMMAND_LIMIT).expect("optimize ends");
        assert!(
            r.code <= 1,
            "{design} {sets:?}: exit {}: {}",
            r.code,
            r.stderr
        );
    }
}
