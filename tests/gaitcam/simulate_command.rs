//! `gaitcam simulate`: the walking dynamics as a user runs it: figures beside the study's, formats, files,
//! bad input and a walk that diverges.

use crate::common::*;

fn exact_with(from: &str, to: &str) -> String {
    let text = std::fs::read_to_string(repo().join("designs/reference_exact.toml")).unwrap();
    assert_eq!(text.matches(from).count(), 1, "{from:?} must occur once");
    text.replace(from, to)
}

#[test]
fn builtin_design_prints_the_figures_beside_the_studys_and_winters() {
    let r = gaitcam(&["simulate"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    for needle in [
        "study (sim)",
        "measured",
        "peak vertical ground force",
        "849.5",
        "795.3",
        "step length at heel strike",
        "0.4673",
        "stride length",
        "1.0429",
        "power ratio",
        "friction lugre",
        "hip",
    ] {
        assert!(
            r.stdout.contains(needle),
            "missing {needle:?} in\n{}",
            r.stdout
        );
    }
}

#[test]
fn json_carries_units_in_every_figure_name_and_csv_one_row_per_sample() {
    let r = gaitcam(&[
        "simulate",
        "designs/reference_exact.toml",
        "--format",
        "json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    let f = v["figures"].as_object().unwrap();
    for (k, x) in f {
        assert!(
            [
                "_n",
                "_m",
                "_percent",
                "_fraction",
                "_w",
                "_n_m",
                "_m_per_s",
                "_bw",
                "scuffs"
            ]
            .iter()
            .any(|s| k.ends_with(s)),
            "figure {k} has no unit suffix"
        );
        assert!(x.as_f64().is_some_and(f64::is_finite), "{k} = {x}");
    }
    assert!(v["study_window"]["power_ratio_w_per_m"].as_f64().unwrap() > 0.0);
    let r = gaitcam(&[
        "simulate",
        "designs/reference_exact.toml",
        "--format",
        "csv",
        "--strides",
        "3",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let lines: Vec<&str> = r.stdout.lines().collect();
    assert!(lines[0].starts_with("t_s,stride,hip_x_m,hip_y_m"));
    assert!(lines[0].contains("right_hip_moment_n_m") && lines[0].ends_with("balance_torque_n_m"));
    // Issue 11 item 12: the walking model names its legs as the trajectories do, the data leg (the
    // study's left) first.
    assert!(lines[0].contains(",com_y_m,left_fx_n,"), "{}", lines[0]);
    // 3 strides of 1.1 s sampled every 2 ms, both ends included.
    assert_eq!(lines.len() - 1, 1651);
    let cols = lines[0].split(',').count();
    assert!(lines[1..].iter().all(|l| l.split(',').count() == cols));
}

#[test]
fn plot_writes_the_files_and_the_same_input_gives_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    for d in [&a, &b] {
        let r = gaitcam(&["simulate", "--quiet", "--plot", d.to_str().unwrap()]);
        assert_eq!(r.code, 0, "{}", r.stderr);
    }
    let mut names: Vec<String> = files_in(&a)
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().to_string())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            ".gaitcam-run",
            "com_path.svg",
            "contact_timeline.svg",
            "dynamics.csv",
            "dynamics.json",
            "grf_fore_aft.svg",
            "grf_vertical.svg",
            "joint_moments.svg",
            "joint_powers.svg",
            "stick_figure.svg"
        ]
    );
    for n in &names {
        assert_eq!(
            std::fs::read(a.join(n)).unwrap(),
            std::fs::read(b.join(n)).unwrap(),
            "{n} differs"
        );
    }
    let svg = std::fs::read_to_string(a.join("grf_vertical.svg")).unwrap();
    assert!(svg.contains("Winter (1991), measured"));
}

#[test]
fn bad_dynamics_fields_are_named_and_exit_2() {
    for (from, to, field) in [
        (
            "[limits]",
            "[dynamics.sole]\nstiffness = \"0 N/m\"\n\n[limits]",
            "dynamics.sole.stiffness",
        ),
        (
            "[limits]",
            "[dynamics.sole]\npoints = 0\n\n[limits]",
            "dynamics.sole.points",
        ),
        (
            "[limits]",
            "[dynamics.body]\nstature = \"0.9 m\"\n\n[limits]",
            "dynamics.body.stature",
        ),
        (
            "[limits]",
            "[dynamics]\nstep = \"5e-324 s\"\n\n[limits]",
            "dynamics.step",
        ),
        (
            "[limits]",
            "[dynamics.friction]\nlaw = \"glue\"\n\n[limits]",
            "dynamics.friction.law",
        ),
        (
            "[limits]",
            "[dynamics]\nstiffnes = 3\n\n[limits]",
            "dynamics.stiffnes",
        ),
        (
            "[limits]",
            "[dynamics.sole]\ndamping = [\"1 N*s/m\"]\n\n[limits]",
            "dynamics.sole.damping",
        ),
    ] {
        let (_d, path) = temp_file("bad.toml", &exact_with(from, to));
        let r = gaitcam(&["simulate", path.to_str().unwrap()]);
        assert_eq!(r.code, 2, "{field}: {}", r.stderr);
        assert!(
            r.stderr.contains(field),
            "{field} not named in: {}",
            r.stderr
        );
        assert!(r.stdout.is_empty());
    }
}

#[test]
fn a_body_that_falls_through_the_floor_exits_1_with_the_time_and_cause() {
    let (_d, path) = temp_file(
        "soft.toml",
        &exact_with(
            "[limits]",
            "[dynamics.sole]\nstiffness = \"50 N/m\"\ndamping = \"0 N*s/m\"\n\n[limits]",
        ),
    );
    let r = gaitcam(&["simulate", path.to_str().unwrap()]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(
        r.stderr.contains("fell through the floor") && r.stderr.contains("t = "),
        "{}",
        r.stderr
    );
}

#[test]
fn lugre_friction_and_the_radau_reference_run_from_the_design_file() {
    let (_d, path) = temp_file(
        "lugre.toml",
        &exact_with("[limits]", "[dynamics]\nintegrator = \"radau\"\nstrides = 3\n\n[dynamics.friction]\nlaw = \"lugre\"\n\n[limits]"),
    );
    let r = gaitcam(&["simulate", path.to_str().unwrap(), "--format", "json"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(v["friction"]["law"], "lugre");
    assert_eq!(v["integrator"], "radau");
    assert!(v["figures"]["peak_vertical_force_n"].as_f64().unwrap() > 500.0);
}

/// The independent peer (`benches/dynamics_peer.py`: numpy/scipy, LSODA) agrees with `gaitcam simulate` to
/// 1 % on every figure. A missing python3/numpy/scipy fails the test, saying what to install.
#[test]
fn python_peer_agrees_on_every_figure_to_one_percent() {
    let have = std::process::Command::new("python3")
        .args(["-c", "import numpy, scipy"])
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false);
    if !have {
        missing("python3 with numpy and scipy (`python3 -m pip install numpy scipy`)");
    }
    let r = gaitcam(&[
        "simulate",
        "designs/reference_exact.toml",
        "--format",
        "json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let (_d, path) = temp_file("dynamics.json", &r.stdout);
    let out = std::process::Command::new("python3")
        .arg(repo().join("benches/dynamics_peer.py"))
        .args(["--check", path.to_str().unwrap()])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{text}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(text.contains("0 outside tolerance"), "{text}");
}

#[test]
fn variants_are_walked_side_by_side_and_only_foot_release_has_a_standing_posture() {
    let dir = tempfile::tempdir().unwrap();
    let chart = dir.path().join("variants.svg");
    let r = gaitcam(&[
        "study",
        "variants",
        "--format",
        "json",
        "--plot",
        chart.to_str().unwrap(),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    let rows = v["variants"].as_array().unwrap();
    let names: Vec<&str> = rows
        .iter()
        .map(|r| r["variant"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        [
            "normal",
            "foot-release",
            "knee-release",
            "foot-knee-release",
            "current-pgo"
        ]
    );
    let standing = |n: &str| {
        rows.iter().find(|r| r["variant"] == n).unwrap()["standing_posture"]["exists"]
            .as_bool()
            .unwrap()
    };
    // Brief section 1: knee-coupled variants have no standing posture; foot release has one (about 7.8 deg).
    assert!(standing("foot-release"));
    assert!(!standing("knee-release") && !standing("foot-knee-release"));
    let fr = rows
        .iter()
        .find(|r| r["variant"] == "foot-release")
        .unwrap();
    assert!(
        fr["standing_posture"]["largest_angle_deg"]
            .as_f64()
            .unwrap()
            < 10.0
    );
    // The PGO adds its (assumed) masses: the ground carries more than the person alone.
    let normal = &rows[0];
    assert!(
        fr["peak_vertical_force_n"].as_f64().unwrap()
            > normal["peak_vertical_force_n"].as_f64().unwrap()
    );
    assert!(std::fs::read_to_string(&chart)
        .unwrap()
        .contains("power ratio"));
}

/// Brief section 1: the older prototype moved one leg at a time, "which gave short steps, no clearance
/// after toe-off and a large energy cost". The engine walks it and finds all three.
#[test]
fn current_pgo_walks_one_leg_at_a_time_with_short_steps_no_clearance_and_a_large_cost() {
    let r = gaitcam(&["study", "variants", "--format", "json"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    let row = |n: &str| {
        v["variants"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["variant"] == n)
            .unwrap()
            .clone()
    };
    let (pgo, fr) = (row("current-pgo"), row("foot-release"));
    assert!(pgo["diverged"].is_null(), "{pgo}");
    let f = |r: &serde_json::Value, k: &str| r[k].as_f64().unwrap();
    // At each switch-over both legs stand in the same (heel-strike) pose: no step between the feet.
    assert!(f(&pgo, "step_length_m").abs() < 0.01, "{pgo}");
    assert!(f(&pgo, "min_swing_clearance_m") < 0.0 && f(&fr, "min_swing_clearance_m") > 0.0);
    assert!(f(&pgo, "scuffs") > 0.0);
    assert!(f(&pgo, "power_ratio_w_per_m") > f(&fr, "power_ratio_w_per_m"));
    assert!(
        f(&pgo, "mechanical_cost_of_transport_j_per_kg_m")
            > f(&fr, "mechanical_cost_of_transport_j_per_kg_m")
    );
    let s = gaitcam(&["simulate", "--variant", "current-pgo", "--format", "json"]);
    assert_eq!(s.code, 0, "{}", s.stderr);
    let j: serde_json::Value = serde_json::from_str(&s.stdout).unwrap();
    assert_eq!(j["variant"], "current-pgo");
    // One cycle is two gait strides of the built-in design (1.1 s each).
    assert!((j["stride_period_s"].as_f64().unwrap() - 2.2).abs() < 1e-12);
    let notes = j["notes"].to_string();
    assert!(
        notes.contains("one leg at a time")
            && notes.contains("four-bar hip")
            && notes.contains("synthesized"),
        "{notes}"
    );
}

/// `simulate --variant current-pgo` with the four-bar's links (mm) and zero set.
fn current_pgo_with_links(links: [&str; 4]) -> Run {
    let keys = ["ground", "crank", "coupler", "rocker"];
    let sets: Vec<String> = keys
        .iter()
        .zip(links)
        .map(|(k, v)| format!("pgo.four-bar-{k}={v} mm"))
        .chain(["pgo.four-bar-zero=90 deg".to_string()])
        .collect();
    let mut args = vec!["simulate", "--variant", "current-pgo"];
    for s in &sets {
        args.extend(["--set", s.as_str()]);
    }
    gaitcam(&args)
}

#[test]
fn a_four_bar_whose_crank_cannot_turn_is_refused_naming_the_link() {
    for (links, field, why) in [
        // Non-Grashof: 100 + 80 > 60 + 70, the longest link named.
        (
            ["100", "80", "60", "70"],
            "pgo.four-bar-ground",
            "not Grashof",
        ),
        // Grashof, but the shortest link is the rocker, not the crank.
        (
            ["100", "40", "90", "25"],
            "pgo.four-bar-crank",
            "rocker is the shortest",
        ),
    ] {
        let r = current_pgo_with_links(links);
        assert_eq!(r.code, 2, "{}", r.stderr);
        assert!(
            r.stderr.contains(field) && r.stderr.contains(why),
            "{}",
            r.stderr
        );
    }
    // Given in part: the missing keys are named.
    let r = gaitcam(&["simulate", "--set", "pgo.four-bar-crank=20 mm"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("pgo.four-bar-ground") && r.stderr.contains("pgo.four-bar-zero"),
        "{}",
        r.stderr
    );
}

#[test]
fn foot_release_with_the_default_timing_clears_the_ground_in_swing() {
    let r = gaitcam(&["simulate", "--variant", "foot-release", "--format", "json"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(v["variant"], "foot-release");
    assert_eq!(v["figures"]["scuffs"], 0, "{}", v["scuffs"]);
}

#[test]
fn a_release_longer_than_the_swing_is_refused_by_field() {
    let (_d, path) = temp_file(
        "long.toml",
        &thesis_with("release-fraction = 0.36", "release-fraction = 0.5"),
    );
    let r = gaitcam(&[
        "simulate",
        path.to_str().unwrap(),
        "--variant",
        "foot-release",
    ]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("foot-release.release-fraction") && r.stderr.contains("swing"),
        "{}",
        r.stderr
    );
    let (_d, path) = temp_file(
        "start.toml",
        &thesis_with(
            "[foot-release]\n",
            "[pgo]\nrelease-start = 1.5\n\n[foot-release]\n",
        ),
    );
    let r = gaitcam(&["simulate", path.to_str().unwrap()]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("pgo.release-start"), "{}", r.stderr);
}

/// Brief section 8: a synthetic recording with a known answer, calibrated by 130 lbf.
#[test]
fn forceplate_calibrates_and_reports_the_release_dropping_below_the_preload() {
    let dir = tempfile::tempdir().unwrap();
    let head = "t_s,Z1,Z2,Z3,Z4,X12,X34,Y14,Y23\n";
    // Calibration: the four vertical channels sum to 2 V under 130 lbf (578.269 N): c = 289.134 N/V.
    std::fs::write(
        dir.path().join("cal.csv"),
        format!("{head}0,0.5,0.5,0.5,0.5,0,0,0,0\n0.1,0.5,0.5,0.5,0.5,0,0,0,0\n"),
    )
    .unwrap();
    // Preload 1 V (289.134 N) for a tenth of the samples, then the release lifts the plate to 0.2 V.
    let mut rec = String::from(head);
    for i in 0..20 {
        let z = if i < 4 { 0.25 } else { 0.05 };
        rec.push_str(&format!(
            "{},{z},{z},{z},{z},0.03,0.0,0.04,0.0\n",
            i as f64 * 0.01
        ));
    }
    std::fs::write(dir.path().join("rec.csv"), rec).unwrap();
    let r = gaitcam_in(
        dir.path(),
        &[
            "forceplate",
            "rec.csv",
            "--calibration-file",
            "cal.csv",
            "--calibration",
            "130 lbf",
            "--format",
            "csv",
        ],
    );
    assert_eq!(r.code, 0, "{}", r.stderr);
    let lines: Vec<&str> = r.stdout.lines().collect();
    assert_eq!(lines[0], "t_s,vertical_n,friction_n");
    // 289.134 N vertical; friction c x hypot(0.03, 0.04) = c x 0.05 = 14.457 N.
    assert_eq!(lines[1], "0.0000,289.134,14.457");
    assert_eq!(lines[20], "0.1900,57.827,14.457");
    let r = gaitcam_in(
        dir.path(),
        &[
            "forceplate",
            "rec.csv",
            "--calibration-file",
            "cal.csv",
            "--calibration",
            "130 lbf",
        ],
    );
    assert!(
        r.stdout
            .contains("below the threshold from t = 0.0400 s: the release made clearance"),
        "{}",
        r.stdout
    );
    let r = gaitcam_in(
        dir.path(),
        &[
            "forceplate",
            "rec.csv",
            "--calibration-file",
            "cal.csv",
            "--calibration",
            "130 in",
        ],
    );
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("--calibration"), "{}", r.stderr);
}

/// Issue 11 item 12: `gait.data-leg` names the legs of the walking model; the walk itself is the same.
#[test]
fn data_leg_renames_the_walking_models_legs_and_changes_no_number() {
    let run = |set: &[&str]| {
        let mut args = vec![
            "simulate",
            "designs/reference_exact.toml",
            "--format",
            "csv",
        ];
        args.extend_from_slice(set);
        let r = gaitcam(&args);
        assert_eq!(r.code, 0, "{}", r.stderr);
        r.stdout
    };
    let study = run(&[]);
    let swapped = run(&["--set", "gait.data-leg=\"right\""]);
    let (h1, rows1) = study.split_once('\n').unwrap();
    let (h2, rows2) = swapped.split_once('\n').unwrap();
    assert!(h1.contains(",com_y_m,left_fx_n,") && h2.contains(",com_y_m,right_fx_n,"));
    let renamed = h1
        .replace("left_", "LEG0_")
        .replace("right_", "left_")
        .replace("LEG0_", "right_");
    assert_eq!(renamed, h2);
    assert_eq!(rows1, rows2);
}

/// A PGO that does not walk gives no loads: `gaitcam check` says why and exits 1 (the design is valid),
/// and `gaitcam run` still writes its folder, listing the failed `dynamics.walks` check, and exits 1: the
/// design is infeasible, its drive cannot be sized (issue 25 item 18; it exited 0 before).
#[test]
fn a_pgo_that_does_not_walk_fails_its_checks_with_the_reason() {
    let (d, path) = temp_file(
        "soft.toml",
        &exact_with(
            "[limits]",
            "[dynamics.sole]\nstiffness = \"50 N/m\"\ndamping = \"0 N*s/m\"\n\n[limits]",
        ),
    );
    let r = gaitcam(&["check", path.to_str().unwrap()]);
    assert_eq!(r.code, 1, "{}{}", r.stdout, r.stderr);
    assert!(
        r.stderr.contains("foot-release PGO walks") && r.stderr.contains("fell through the floor"),
        "{}",
        r.stderr
    );
    let out = d.path().join("out");
    let run = gaitcam(&[
        "run",
        path.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    assert!(
        run.stdout
            .contains("loads: NONE: the foot-release PGO does not walk"),
        "{}",
        run.stdout
    );
    assert!(out.join("report.html").exists());
    let strict = gaitcam(&[
        "run",
        path.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
        "--strict",
    ]);
    assert_eq!(strict.code, 1, "{}", strict.stderr);
}

/// Issue 25 item 18: `simulate --strides 3` (the documented minimum) printed "stride length NaN" with
/// exit 0; the stride is "not evaluated, because ..." in the text, left out of the JSON, the reason given, and
/// no output carries NaN.
#[test]
fn a_walk_of_three_strides_reports_stride_length_not_evaluated() {
    let r = gaitcam(&["simulate", "designs/reference_exact.toml", "--strides", "3"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(!r.stdout.contains("NaN"), "{}", r.stdout);
    let line = r
        .stdout
        .lines()
        .find(|l| l.starts_with("simulated stride length"))
        .unwrap_or_else(|| panic!("{}", r.stdout));
    assert!(line.contains("not evaluated"), "{line}");
    assert!(r
        .stdout
        .contains("stride_length_m: not evaluated, because no foot made two stances"));
    let j = gaitcam(&[
        "simulate",
        "designs/reference_exact.toml",
        "--strides",
        "3",
        "--format",
        "json",
    ]);
    assert_eq!(j.code, 0, "{}", j.stderr);
    let v: serde_json::Value = serde_json::from_str(&j.stdout).unwrap();
    assert!(v["figures"]["stride_length_m"].is_null());
    assert_eq!(
        v["figures"]["not_evaluated"][0]["figure"],
        "stride_length_m"
    );
    let row = v["comparison"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["quantity"] == "simulated stride length")
        .unwrap();
    assert!(row["gaitcam"].is_null());
}

/// Issue 25 item 18: a release starting at 1 % of the cycle, a sole without damping (0 or 1 N*s/m) or
/// of 990 N/m makes a walk with no stance, whose figures were all NaN while `check` and `run` sized the
/// drive from its loads (a hip moment of 1553 N*m). Each is an infeasible design: exit 1 with the reason,
/// and no strength or drive check reads its loads.
#[test]
fn a_diverging_walk_is_infeasible_and_no_check_reads_its_loads() {
    for set in [
        "pgo.release-start=0.01",
        "dynamics.sole.damping=\"0 N*s/m\"",
        "dynamics.sole.damping=\"1 N*s/m\"",
        "dynamics.sole.stiffness=\"990 N/m\"",
    ] {
        let check = gaitcam(&["check", "designs/reference_exact.toml", "--set", set]);
        assert_eq!(check.code, 1, "{set}: {}{}", check.stdout, check.stderr);
        assert!(
            check.stderr.contains("the walk yields no stance")
                && check.stderr.contains("no strength or drive check was run"),
            "{set}: {}",
            check.stderr
        );
        assert!(!check.stdout.contains("N*m"), "{set}: {}", check.stdout);
        let sim = gaitcam(&[
            "simulate",
            "designs/reference_exact.toml",
            "--variant",
            "foot-release",
            "--set",
            set,
        ]);
        assert_eq!(sim.code, 1, "{set}: {}", sim.stderr);
        assert!(
            sim.stderr.contains("the PGO does not walk"),
            "{set}: {}",
            sim.stderr
        );
        assert!(!sim.stdout.contains("NaN"), "{set}: {}", sim.stdout);
    }
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let run = gaitcam(&[
        "run",
        "designs/reference_exact.toml",
        "--set",
        "pgo.release-start=0.01",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    assert!(
        run.stdout
            .contains("DOES NOT WALK: the walk yields no stance"),
        "{}",
        run.stdout
    );
    assert!(run.stdout.contains("loads: NONE"), "{}", run.stdout);
    assert!(!run.stdout.contains("peak hip moment"), "{}", run.stdout);
    // No strength.json: no check read the walk's loads.
    assert!(!out.join("strength.json").exists());
    assert!(!out.join("dynamics").exists());
    let report = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(report.contains("The PGO does not walk"));
    assert!(!report.contains("NaN"));
}

/// Issue 25 item 10: the output states the threshold and how it was set; `--clearance-drop` states the
/// drop; a calibration recording whose vertical channels sum negative is refused (exit 2).
#[test]
fn forceplate_states_its_threshold_and_refuses_a_negative_calibration() {
    let dir = tempfile::tempdir().unwrap();
    let head = "t_s,Z1,Z2,Z3,Z4,X12,X34,Y14,Y23\n";
    std::fs::write(
        dir.path().join("cal.csv"),
        format!("{head}0,0.5,0.5,0.5,0.5,0,0,0,0\n0.1,0.5,0.5,0.5,0.5,0,0,0,0\n"),
    )
    .unwrap();
    std::fs::write(
        dir.path().join("neg.csv"),
        format!("{head}0,-0.5,-0.5,-0.5,-0.5,0,0,0,0\n"),
    )
    .unwrap();
    // 1156.5 N with +-1 mV on every channel (+-1.16 N; the first 10 samples' standard deviation 1.22
    // N, the threshold about 7.3 N below the preload), and one dip of 20 N at t = 0.7 s.
    let mut rec = String::from(head);
    for i in 0..100 {
        let z = match i {
            70 => 1.0 - 5.0 / 289.134,
            _ => 1.0 + if i % 2 == 0 { 1e-3 } else { -1e-3 },
        };
        rec.push_str(&format!("{},{z},{z},{z},{z},0,0,0,0\n", i as f64 * 0.01));
    }
    std::fs::write(dir.path().join("rec.csv"), rec).unwrap();
    let run = |extra: &[&str]| {
        let mut args = vec![
            "forceplate",
            "rec.csv",
            "--calibration-file",
            "cal.csv",
            "--calibration",
            "130 lbf",
        ];
        args.extend_from_slice(extra);
        gaitcam_in(dir.path(), &args)
    };
    let r = run(&[]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stdout.contains("clearance threshold"), "{}", r.stdout);
    assert!(
        r.stdout.contains("6 standard deviations of its noise"),
        "{}",
        r.stdout
    );
    assert!(
        r.stdout
            .contains("from t = 0.7000 s: the release made clearance"),
        "{}",
        r.stdout
    );
    let r = run(&["--clearance-drop", "50 N"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stdout.contains("the stated drop, 50.0 N"), "{}", r.stdout);
    assert!(
        r.stdout.contains("never below the threshold: no clearance"),
        "{}",
        r.stdout
    );
    for bad in ["--clearance-drop=-5 N", "--clearance-drop=0 N"] {
        let r = run(&[bad]);
        assert_eq!(r.code, 2, "{bad}: {}", r.stderr);
        assert!(r.stderr.contains("--clearance-drop"), "{}", r.stderr);
    }
    let r = gaitcam_in(
        dir.path(),
        &[
            "forceplate",
            "rec.csv",
            "--calibration-file",
            "neg.csv",
            "--calibration",
            "130 lbf",
        ],
    );
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("negative"), "{}", r.stderr);
    let r = gaitcam_in(
        dir.path(),
        &[
            "forceplate",
            "rec.csv",
            "--calibration-file",
            "cal.csv",
            "--calibration=-130 lbf",
        ],
    );
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("--calibration"), "{}", r.stderr);
}
