//! Every class of bad design input: a clear message naming the field and value, exit 2, no panic and
//! no output file.

use crate::common::*;

/// Runs `gaitcam run` on a broken design into a fresh output folder and checks exit 2, the message
/// fragments, and that nothing was written.
fn rejects(text: &str, fragments: &[&str]) {
    let (dir, path) = temp_file("broken.toml", text);
    let out = dir.path().join("out");
    let r = gaitcam(&[
        "run",
        path.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(r.code, 2, "stderr: {}", r.stderr);
    for f in fragments {
        assert!(r.stderr.contains(f), "expected {f:?} in:\n{}", r.stderr);
    }
    assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
    assert!(
        files_in(&out).is_empty(),
        "no output may be written: {:?}",
        files_in(&out)
    );
    // validate says the same.
    let v = gaitcam(&["validate", path.to_str().unwrap()]);
    assert_eq!(v.code, 2, "{}", v.stderr);
}

#[test]
fn reference_designs_validate() {
    for f in [
        "designs/thesis_foot_release.toml",
        "designs/reference_exact.toml",
    ] {
        let r = gaitcam(&["validate", f]);
        assert_eq!(r.code, 0, "{f}: {}", r.stderr);
        assert!(r.stdout.contains("hip_cam.r1_m = 0.127"), "{}", r.stdout);
    }
}

#[test]
fn malformed_toml_gives_line_and_column() {
    let line = thesis_text()
        .lines()
        .position(|l| l.starts_with("r3 = "))
        .unwrap()
        + 1;
    let at = format!("line {line}, column 13");
    rejects(
        &thesis_with("r3 = \"3.7 in\"", "r3 = \"3.7 in"),
        &["malformed TOML", &at],
    );
}

#[test]
fn unknown_key_is_an_error() {
    rejects(
        &thesis_with("r3 = \"3.7 in\"", "r3 = \"3.7 in\"\nsafety-factr = 2"),
        &["hip-cam.safety-factr: unknown key"],
    );
    // A near miss of a known key names it.
    rejects(
        &thesis_with(
            "r3 = \"3.7 in\"",
            "r3 = \"3.7 in\"\nrollre-diameter = \"1 in\"",
        ),
        &["hip-cam.rollre-diameter: unknown key; did you mean \"roller-diameter\"?"],
    );
}

#[test]
fn missing_field_is_named() {
    rejects(
        &thesis_with("r4 = \"2.6 in\"\n", ""),
        &["hip-cam.r4: missing field"],
    );
}

#[test]
fn value_without_unit() {
    rejects(
        &thesis_with("r1 = \"5 in\"", "r1 = 5"),
        &["hip-cam.r1", "has no unit"],
    );
    rejects(
        &thesis_with("r1 = \"5 in\"", "r1 = \"5\""),
        &["hip-cam.r1", "has no unit"],
    );
}

#[test]
fn wrong_kind_of_unit() {
    rejects(
        &thesis_with("r1 = \"5 in\"", "r1 = \"5 N\""),
        &["hip-cam.r1", "\"5 N\" is a force, expected a length"],
    );
}

#[test]
fn zero_or_negative_length() {
    rejects(
        &thesis_with("r3 = \"3.7 in\"", "r3 = \"-3.7 in\""),
        &["hip-cam.r3: must be > 0, got \"-3.7 in\""],
    );
    rejects(
        &thesis_with("r4 = \"2.6 in\"", "r4 = \"0 mm\""),
        &["hip-cam.r4: must be > 0, got \"0 mm\""],
    );
}

#[test]
fn nan_and_infinity() {
    rejects(
        &thesis_with("r1 = \"5 in\"", "r1 = \"NaN in\""),
        &["hip-cam.r1", "not a finite number"],
    );
    rejects(
        &thesis_with(
            "flank-curvature-ratio-min = 1.5",
            "flank-curvature-ratio-min = inf",
        ),
        &["limits.flank-curvature-ratio-min", "finite"],
    );
}

#[test]
fn harmonic_at_or_above_half_the_samples() {
    rejects(
        &thesis_with("harmonics = [1, 2, 3, 5, 8, 10]", "harmonics = [1, 2, 26]"),
        &["gait.hip.harmonics: harmonic 26 is at or above N/2 = 25.5 for N = 51 samples"],
    );
}

#[test]
fn every_problem_is_reported_at_once() {
    let text = thesis_with("r1 = \"5 in\"", "r1 = \"5 N\"")
        .replace("r3 = \"3.7 in\"", "r3 = \"-1 in\"")
        .replace("samples = 101 ", "smples = 101 ");
    rejects(
        &text,
        &[
            "3 problems",
            "hip-cam.r1",
            "hip-cam.r3",
            "hip-cam.smples: unknown key",
        ],
    );
}

#[test]
fn missing_design_file() {
    let r = gaitcam(&["validate", "designs/no_such_design.toml"]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains("no_such_design.toml") && r.stderr.contains("cannot read"),
        "{}",
        r.stderr
    );
}

#[test]
fn bad_gait_data_files() {
    let cases: [(&str, &str); 4] = [
        ("", "empty"),
        ("cycle_percent,hip_deg\n0,1\n2,3,4\n", "line 3"),
        ("cycle_percent,hip_deg\n0,1\n2,abc\n", "abc"),
        ("cycle_percent,knee_deg\n0,1\n2,3\n4,5\n6,7\n", "hip_deg"),
    ];
    for (csv, fragment) in cases {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("data.csv"), csv).unwrap();
        let design = thesis_text().replace("data = \"winter\"", "data = \"data.csv\"");
        std::fs::write(dir.path().join("d.toml"), design).unwrap();
        let out = dir.path().join("out");
        let r = gaitcam(&[
            "run",
            dir.path().join("d.toml").to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(r.code, 2, "{csv:?}: {}", r.stderr);
        assert!(
            r.stderr.contains("gait.data") || r.stderr.contains("gait.hip.column"),
            "{csv:?}: {}",
            r.stderr
        );
        assert!(
            r.stderr.to_lowercase().contains(&fragment.to_lowercase()),
            "{csv:?}: expected {fragment:?} in {}",
            r.stderr
        );
        assert!(files_in(&out).is_empty());
    }
}

#[test]
fn set_overrides_a_field_and_is_validated() {
    let r = gaitcam(&[
        "validate",
        "designs/thesis_foot_release.toml",
        "--set",
        "hip-cam.r4=2.7 in",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(
        r.stdout
            .contains(&format!("hip_cam.r4_m = {}", 2.7 * 0.0254)),
        "{}",
        r.stdout
    );
    let r = gaitcam(&[
        "validate",
        "designs/thesis_foot_release.toml",
        "--set",
        "hip-cam.r4=2.7 N",
    ]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("hip-cam.r4"), "{}", r.stderr);
    let r = gaitcam(&[
        "validate",
        "designs/thesis_foot_release.toml",
        "--set",
        "hip-cam.r44=2 in",
    ]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains("hip-cam.r44: unknown key"),
        "{}",
        r.stderr
    );
}

#[test]
fn validate_json_reports_problems_by_path() {
    let (_dir, path) = temp_file("d.toml", &thesis_with("r1 = \"5 in\"", "r1 = \"5 N\""));
    let r = gaitcam(&["validate", path.to_str().unwrap(), "--format", "json"]);
    assert_eq!(r.code, 2);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(v["valid"], false);
    assert_eq!(v["error"]["problems"][0]["path"], "hip-cam.r1");
}

#[test]
fn named_follower_must_be_in_the_catalog_and_agree_with_the_diameter() {
    rejects(
        &thesis_with("roller-diameter = \"0.6 in\"", "follower = \"IKO CF 99\""),
        &[
            "hip-cam.follower",
            "\"IKO CF 99\" is not in the roller catalog",
            "IKO CF 16 WBUUR/SG",
        ],
    );
    rejects(
        &thesis_with(
            "roller-diameter = \"0.6 in\"",
            "roller-diameter = \"0.6 in\"\nfollower = \"IKO CF 16 WBUUR/SG\"",
        ),
        &[
            "hip-cam.roller-diameter",
            "15.240 mm disagrees with the follower",
            "35.000 mm",
        ],
    );
}

#[test]
fn roller_variable_needs_a_continuous_one() {
    rejects(
        &thesis_with(
            "variables = [\"r1\", \"r3\", \"r4\", \"roller\", \"foot-release-motor\", \"worm-set\", \"hip-motor\"]",
            "variables = [\"roller\", \"hip-motor\"]",
        ),
        &[
            "optimize.variables",
            "\"roller\" needs at least one continuous variable",
        ],
    );
}

/// `name = ".."` wrote 26 entries into the current folder (outputs/.. = .); a name too long for the
/// file system wrote 30 files and failed on the 31st. Both are refused at validation, by field path.
#[test]
fn names_that_leave_the_outputs_folder_or_exceed_the_file_name_limit_are_refused() {
    for bad in ["..", ".", ".hidden"] {
        rejects(
            &thesis_with(
                "name = \"thesis_foot_release\"",
                &format!("name = \"{bad}\""),
            ),
            &["name: must not start with \".\"", &format!("got \"{bad}\"")],
        );
    }
    // 255 bytes less the temporary folders' `.<name>.gaitcam-new-XXXXXX`, the optimized design's
    // `_optimized` and export's `-drawings`.
    let longest = "n".repeat(216);
    let (_dir, ok) = temp_file(
        "ok.toml",
        &thesis_with(
            "name = \"thesis_foot_release\"",
            &format!("name = \"{longest}\""),
        ),
    );
    let v = gaitcam(&["validate", ok.to_str().unwrap()]);
    assert_eq!(v.code, 0, "{}", v.stderr);
    rejects(
        &thesis_with(
            "name = \"thesis_foot_release\"",
            &format!("name = \"{longest}n\""),
        ),
        &["name: must be at most 216 bytes", "got 217 bytes"],
    );
}

/// A `--set` path of thousands of keys overflowed the stack (exit 134); a value with more TOML after
/// it was silently cut. Both are bad input now, exit 2.
#[test]
fn set_with_a_deep_path_or_trailing_toml_is_refused() {
    let deep = format!("{}b=1", "a.".repeat(5_000));
    let r = gaitcam(&[
        "validate",
        "designs/thesis_foot_release.toml",
        "--set",
        &deep,
    ]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("has 5001 keys"), "{}", r.stderr);
    let r = gaitcam(&[
        "validate",
        "designs/thesis_foot_release.toml",
        "--set",
        "hip-cam.r4=\"2.7 in\"\nr1 = \"5 in\"",
    ]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("hip-cam.r4") && r.stderr.contains("holds more TOML"),
        "{}",
        r.stderr
    );
}

/// Values that passed validation and then ended in exit 2: a subnormal stride period (a non-finite
/// state with no field path), a worm pressure angle of 89 deg (no range check). Refused at the field.
#[test]
fn ranges_are_checked_where_a_later_stage_would_fail() {
    for (from, to, fragment) in [
        (
            "stride-period = \"1.1 s\"",
            "stride-period = \"5e-324 s\"",
            "gait.stride-period: must be > 0 and not vanishingly small",
        ),
        (
            "stride-period = \"1.1 s\"",
            "stride-period = \"1e-9 s\"",
            "gait.stride-period: must be within 0.1 s .. 60 s",
        ),
        (
            "pressure-angle = \"14.5 deg\"",
            "pressure-angle = \"89 deg\"",
            "foot-release.worm.pressure-angle: must be within 0 deg .. 45 deg",
        ),
    ] {
        rejects(&thesis_with(from, to), &[fragment]);
    }
}

/// Issue 11 item 13: an offending value is quoted as a short excerpt with its length, and a value that
/// came from `--set` is blamed on `--set`.
#[test]
fn long_values_are_cut_and_set_values_blamed_on_set() {
    let long = "x".repeat(5000);
    let set = format!("hip-cam.r3=\"{long} mm\"");
    let r = gaitcam(&["validate", "designs/reference_exact.toml", "--set", &set]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.len() < 600,
        "{} bytes: {}",
        r.stderr.len(),
        r.stderr
    );
    assert!(r.stderr.contains("hip-cam.r3:"), "{}", r.stderr);
    assert!(r.stderr.contains("... (5003 characters)"), "{}", r.stderr);
    assert!(r.stderr.contains("(from --set hip-cam.r3="), "{}", r.stderr);
    // A problem of the file itself is not blamed on an unrelated --set.
    let text = thesis_with("r3 = \"3.7 in\"", "r3 = \"-1 mm\"");
    let (_dir, path) = temp_file("d.toml", &text);
    let r = gaitcam(&[
        "validate",
        path.to_str().unwrap(),
        "--set",
        "hip-cam.r4=\"2.6 in\"",
    ]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("hip-cam.r3:"), "{}", r.stderr);
    assert!(!r.stderr.contains("from --set"), "{}", r.stderr);
}

/// Issue 11 item 13: fields named as the user writes them, options as flags.
#[test]
fn fields_and_options_are_named_as_written() {
    let r = gaitcam(&[
        "validate",
        "designs/thesis_foot_release.toml",
        "--set",
        "foot-release.worm.pressure-angle=\"95 deg\"",
    ]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr
            .contains("foot-release.worm.pressure-angle: must be within"),
        "{}",
        r.stderr
    );
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("d");
    let r = gaitcam(&[
        "export",
        "--tolerance",
        "0 mm",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr
            .contains("--tolerance: must be between 0.0001 mm and 1.0000 mm, got 0.0000 mm"),
        "{}",
        r.stderr
    );
    assert!(!r.stderr.contains("chordal_tolerance_m"), "{}", r.stderr);
}

/// Issue 11 item 13: a loop that cannot close says which link to change and by how much.
#[test]
fn a_loop_that_cannot_close_names_the_link_and_the_margin() {
    let r = gaitcam(&[
        "cam",
        "designs/thesis_foot_release.toml",
        "--set",
        "hip-cam.r3=\"1 mm\"",
    ]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(r.stderr.contains("r3 is 63.9 mm short"), "{}", r.stderr);
    assert!(r.stderr.contains("lengthen r3"), "{}", r.stderr);
    assert!(!r.stderr.contains(" rad"), "{}", r.stderr);
}

/// The PGO whose walk gives the loads needs the data it walks with: a releasing variant without a
/// `[foot-release]` section (stroke, timing) is refused naming `pgo.variant`; without the line the
/// design is the knee-release PGO, and its checks say so.
#[test]
fn a_pgo_variant_needs_the_data_it_walks_with() {
    let text = thesis_text();
    let (start, end) = (
        text.find("[foot-release]").unwrap(),
        text.find("[optimize]").unwrap(),
    );
    let without = format!("{}{}", &text[..start], &text[end..]).replace(
        "variables = [\"r1\", \"r3\", \"r4\", \"roller\", \"foot-release-motor\", \"worm-set\", \"hip-motor\"]",
        "variables = [\"r1\", \"r3\", \"r4\"]",
    );
    rejects(
        &format!("{without}\n[pgo]\nvariant = \"foot-release\"\n"),
        &["pgo.variant", "[foot-release]"],
    );
    let (_dir, path) = temp_file("knee.toml", &without);
    let r = gaitcam(&["check", path.to_str().unwrap()]);
    assert!(r.code <= 1, "{}", r.stderr);
    assert!(
        r.stdout
            .contains("loads from the walking dynamics of the knee-release PGO"),
        "{}",
        r.stdout
    );
    // Normal walking is no PGO, and the current PGO drives its hip by a four-bar, not by a hip cam.
    for v in ["normal", "current-pgo"] {
        rejects(
            &format!("{without}\n[pgo]\nvariant = \"{v}\"\n"),
            &["pgo.variant"],
        );
    }
}

/// `validate` with `--set`s: exit and stderr.
fn validate_with(design: &str, sets: &[&str]) -> Run {
    let mut args = vec!["validate", design];
    for s in sets {
        args.extend(["--set", *s]);
    }
    gaitcam(&args)
}

/// Issue 25, item 4: `r1 = "1e300 in"` validated, and `run` then blamed Newton. Every physical field has
/// a plausible range for a wearable orthosis; the message names the field, the value and the range.
#[test]
fn r1_of_1e300_in_is_outside_the_plausible_range() {
    let r = validate_with(DESIGN, &["hip-cam.r1=1e300 in"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.contains(
            "hip-cam.r1: 1e300 in is outside the plausible range 1 mm to 2 m for a wearable orthosis"
        ),
        "{}",
        r.stderr
    );
    assert!(r.stderr.len() < 400, "{}", r.stderr);
    // In the file itself, the same.
    rejects(
        &thesis_with("r1 = \"5 in\"", "r1 = \"1e300 in\""),
        &["hip-cam.r1: 1e300 in is outside the plausible range 1 mm to 2 m"],
    );
}

const DESIGN: &str = "designs/thesis_foot_release.toml";

/// Issues 25, items 4, 15 and 16: values that validated and then ran without end or ended in exit 2
/// (a hardness of 36 123 HRC, safety factors of 0, strengths of 1e300, a roller of 900 in, a plate
/// stack of 1e38 mm, a follower force of 6e9 N, ...) are refused by field, with the range.
#[test]
fn absurd_values_are_validation_errors_naming_field_and_range() {
    for (set, fragment) in [
        ("hip-cam.guide-offset=1e300 in", "hip-cam.guide-offset: 1e300 in is outside the plausible range -2 m to 2 m"),
        ("hip-cam.roller-diameter=900 in", "hip-cam.roller-diameter: 900 in is outside the plausible range 1 mm to 100 mm"),
        ("hip-cam.r3=1e-300 in", "hip-cam.r3: 1e-300 in is outside the plausible range 1 mm to 2 m"),
        ("hip-cam.cam-material.hardness-hrc=36123", "hip-cam.cam-material.hardness-hrc: 36123 is outside the plausible range 0 to 75"),
        ("hip-cam.cam-material.hardness-hrc=-1", "hip-cam.cam-material.hardness-hrc: -1 is outside the plausible range 0 to 75"),
        ("hip-cam.shaft.safety-factor=0", "hip-cam.shaft.safety-factor: 0 is outside the plausible range 0.01 to 100"),
        ("hip-cam.follower-safety-factor=-2", "hip-cam.follower-safety-factor: -2 is outside"),
        ("hip-cam.shaft.keyseat-kf=0", "hip-cam.shaft.keyseat-kf: 0 is outside the plausible range 1 to 10"),
        ("hip-cam.shaft.material.yield-strength=1e300 MPa", "hip-cam.shaft.material.yield-strength: 1e300 MPa is outside the plausible range 1 MPa to 10 GPa"),
        ("hip-cam.cam-material.youngs-modulus=1e300 GPa", "hip-cam.cam-material.youngs-modulus: 1e300 GPa is outside"),
        ("foot-release.plate-stack=1e38 mm", "foot-release.plate-stack: 1e38 mm is outside the plausible range 1 mm to 500 mm"),
        ("foot-release.plate-stack=1e24 mm", "foot-release.plate-stack: 1e24 mm is outside"),
        ("load-case.follower-force-peak=6e9 N", "load-case.follower-force-peak: 6e9 N is outside the plausible range 0.001 N to 100 kN"),
        ("limits.flank-curvature-ratio-min=1e6", "is outside the plausible range 1 to 100 for a wearable orthosis (flank radius over roller radius)"),
        ("limits.transmission-angle-min=1.7e308 deg", "limits.transmission-angle-min: 1.7e308 deg is outside the plausible range 0.01 deg to 180 deg"),
        ("load-case.hip-moment-peak=1e100 N*m", "load-case.hip-moment-peak: 1e100 N*m is outside the plausible range 1e-6 N*m to 10000 N*m"),
        ("gait.stride-period=1e300 s", "gait.stride-period: 1e300 s is outside the plausible range 1e-9 s to 60 min"),
    ] {
        let r = validate_with(DESIGN, &[set]);
        assert_eq!(r.code, 2, "{set}: {}", r.stderr);
        assert!(r.stderr.contains(fragment), "{set}: expected {fragment:?} in\n{}", r.stderr);
        assert!(r.stderr.contains("(from --set"), "{set}: {}", r.stderr);
        for internal in ["hip_cam", "cam_material", "_hrc", "_pa", "_n_m", "plate_stack"] {
            assert!(!r.stderr.contains(internal), "{set}: an internal name in\n{}", r.stderr);
        }
    }
}

/// Issue 25, item 14: `dynamics.sole.points = -1` panicked ("capacity overflow", exit 101) and 1e8
/// allocated 5.5 GB before its range was checked; the range is checked first.
#[test]
fn negative_sole_points_are_a_validation_error_not_a_panic() {
    for points in ["-1", "100000000", "1000000000", "-9223372036854775808"] {
        let set = format!("dynamics.sole.points={points}");
        let r = validate_with(DESIGN, &[&set]);
        assert_eq!(r.code, 2, "{set}: {}", r.stderr);
        assert!(
            r.stderr.contains(&format!(
                "dynamics.sole.points: must be in 1..=50, got {points}"
            )),
            "{set}: {}",
            r.stderr
        );
    }
}

/// Issue 25, item 16: a design name of 226 to 235 bytes validated, and its optimized design
/// (`<name>_optimized`) then could not be written.
#[test]
fn a_name_whose_optimized_design_would_not_fit_is_refused() {
    let name = "n".repeat(217);
    let set = format!("name={name}");
    let r = validate_with(DESIGN, &[&set]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("name: must be at most 216 bytes"),
        "{}",
        r.stderr
    );
    assert!(r.stderr.contains("_optimized"), "{}", r.stderr);
}

/// Issue 26: the catalogs are read by serde with a unit-aware quantity (`io::catalog`). A design whose
/// roller catalog has a width in newtons is refused at `strength.catalog` with the file, the row, the
/// field and the value; a motor catalog with an unknown key names it.
#[test]
fn a_bad_catalog_row_is_named_by_file_row_field_and_value() {
    let rollers = std::fs::read_to_string(repo().join("designs/catalogs/rollers.toml")).unwrap();
    assert_eq!(rollers.matches("roller-width = \"9 mm\"").count(), 1);
    let (dir, path) = temp_file(
        "d.toml",
        &format!(
            "{}\n[strength]\ncatalog = \"bad_rollers.toml\"\nmotor-catalog = \"bad_motors.toml\"\n",
            thesis_text()
        ),
    );
    std::fs::write(
        dir.path().join("bad_rollers.toml"),
        rollers.replace("roller-width = \"9 mm\"", "roller-width = \"9 N\""),
    )
    .unwrap();
    let motors = std::fs::read_to_string(repo().join("designs/catalogs/motors.toml")).unwrap();
    std::fs::write(
        dir.path().join("bad_motors.toml"),
        motors.replacen(
            "holding-torque = \"80 oz*in\"",
            "holding-torque = \"80 oz*in\"\ncolour = \"red\"",
            1,
        ),
    )
    .unwrap();
    let r = gaitcam(&["validate", path.to_str().unwrap()]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    for f in [
        "strength.catalog",
        "bad_rollers.toml: roller catalog, follower[0] \"IKO CF 5 WBUUR/SG\", field `roller-width`: \"9 N\" is a force, expected a length",
        "strength.motor-catalog",
        "motor catalog, step-motor[0] \"AM23-150-2\", field `colour`: unknown field `colour`",
    ] {
        assert!(r.stderr.contains(f), "expected {f:?} in:\n{}", r.stderr);
    }
}
