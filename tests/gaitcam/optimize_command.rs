//! `gaitcam optimize`: the optimized design is feasible when checked again, reproducible, and an
//! infeasible problem says what limits it.

use crate::common::*;

/// `gaitcam optimize designs/thesis_foot_release.toml --seed 7 --write OUT` with the roller, the worm set and
/// the hip gearmotor chosen from their catalogs. The written design passes every kinematic check and every
/// strength check but the foot-release step motor's: no catalog step motor carries the release (starting
/// 1.21 N*m x SF 1.5 against the AM23-150-2's 0.565 N*m; at 7842 steps/s every catalog motor's pull-out
/// torque is short), and the report says so. With a motor of the design's own figures that carry the
/// starting torque, `gaitcam check --strict` passes.
#[test]
fn optimized_reference_design_passes_every_check_it_can_change() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("opt.toml");
    let r = gaitcam(&[
        "optimize",
        "designs/thesis_foot_release.toml",
        "--seed",
        "7",
        "--write",
        out.to_str().unwrap(),
        "--format",
        "json",
    ]);
    // Exit 1: the optimized design still fails a check (the step motor).
    assert_eq!(r.code, 1, "{}", r.stderr);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    let o = &v["outcome"];
    assert_eq!(o["result"]["status"], "optimal", "{}", o["result"]);
    assert!(o["kkt_stationarity"].as_f64().unwrap() < 1e-6);
    assert!(o["kkt_infeasibility"].as_f64().unwrap() < 1e-8);
    // The study's 0.6 in roller is below the least diameter of the catalog roller its load needs: the
    // start is infeasible.
    assert_eq!(o["start"]["feasible"], false);
    let chosen: Vec<&serde_json::Value> = v["rollers"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|t| t["chosen"] == true)
        .collect();
    assert_eq!(chosen.len(), 1);
    assert_eq!(
        chosen[0]["designation"],
        "IKO CF 16 WBUU/SG (cylindrical, assumed)"
    );
    // No feasible candidate roller gives a smaller cam than the chosen one.
    let best = chosen[0]["objective_si"][0].as_f64().unwrap();
    for t in v["rollers"].as_array().unwrap() {
        if t["feasible"] == true {
            assert!(t["objective_si"][0].as_f64().unwrap() >= best, "{t}");
        }
    }
    let opt = o["optimum"]["objective_terms"][0]["value_si"]
        .as_f64()
        .unwrap();
    assert!((opt - best).abs() < 1e-12);
    // The re-check: only the step motor fails, with the starting design's value.
    let failures = v["recheck"]["failures"].as_array().unwrap();
    assert!(!failures.is_empty());
    for f in failures {
        assert_eq!(
            f["check"]["id"], "motor.foot_release.starting_torque",
            "{f}"
        );
        assert_eq!(f["unchanged_from_start"], true, "{f}");
    }
    // The parts: which catalog each came from and which figures are assumed.
    let parts = v["parts"].as_array().unwrap();
    let part = |role: &str| parts.iter().find(|p| p["role"] == role).unwrap();
    assert_eq!(
        part("worm-set")["smallest_adequate"],
        "stock worm set, ratio 20, 1.625 in centre distance"
    );
    assert!(part("worm-set")["catalog"]
        .as_str()
        .unwrap()
        .contains("worm_sets.toml"));
    assert!(part("foot-release-motor")["smallest_adequate"].is_null());
    // The simulated loads of the foot-release PGO (143 N*m at the cam) need the 400 W gearmotor.
    let hip = part("hip-motor");
    assert_eq!(
        hip["smallest_adequate"],
        "brushless 400 W + planetary 50:1 (representative)"
    );
    assert_eq!(hip["assumed"][0], "every figure");
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(text.contains("motor = \"brushless 400 W + planetary 50:1 (representative)\""));
    // The written design loads and its cams pass every kinematic check (Newton synthesis, not the closed form).
    let c = gaitcam(&["cam", out.to_str().unwrap(), "--format", "json"]);
    assert_eq!(c.code, 0, "{}", c.stderr);
    let cv: serde_json::Value = serde_json::from_str(&c.stdout).unwrap();
    let radius = cv["legs"][0]["cam_outer_radius_m"].as_f64().unwrap();
    assert!(
        (radius - opt).abs() < 1e-4,
        "cam outer radius {radius} vs optimizer {opt}"
    );
    // gaitcam check --strict: the step motor alone fails; with one that starts the load, everything passes.
    let s = gaitcam(&[
        "check",
        out.to_str().unwrap(),
        "--strict",
        "--format",
        "json",
    ]);
    assert_eq!(s.code, 1, "{}", s.stderr);
    let sv: serde_json::Value = serde_json::from_str(&s.stdout).unwrap();
    for leg in ["left", "right"] {
        for c in sv["legs"][leg]["checks"].as_array().unwrap() {
            if c["pass"] == false {
                assert_eq!(c["id"], "motor.foot_release.starting_torque", "{c}");
            }
        }
    }
    let strong = |strict: &[&str]| {
        let mut args = vec![
            "check",
            out.to_str().unwrap(),
            "--set",
            "foot-release.motor={model = \"own\", rated-torque = \"2 N*m\"}",
        ];
        args.extend_from_slice(strict);
        gaitcam(&args)
    };
    let all_pass = strong(&[]);
    assert_eq!(all_pass.code, 0, "{}{}", all_pass.stdout, all_pass.stderr);
    // --strict also fails on the checks that could not be evaluated (the own motor has no pull-out curve).
    let strict = strong(&["--strict"]);
    assert_eq!(strict.code, 1, "{}{}", strict.stdout, strict.stderr);
    assert!(strict.stdout.contains("not evaluated"), "{}", strict.stdout);
}

/// Without the roller among the variables the linkage is optimized for the design's own roller; the
/// roller-size failure is then reported as not the optimizer's to change.
#[test]
fn without_the_roller_variable_the_roller_failure_is_reported_unchanged() {
    let r = gaitcam(&[
        "optimize",
        "designs/thesis_foot_release.toml",
        "--variables",
        "r1,r3,r4",
        "--format",
        "json",
    ]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert!(v["rollers"].as_array().unwrap().is_empty());
    let ids: Vec<&str> = v["recheck"]["failures"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| {
            assert_eq!(f["unchanged_from_start"], true, "{f}");
            f["check"]["id"].as_str().unwrap()
        })
        .collect();
    assert!(ids.contains(&"follower.diameter"), "{ids:?}");
    // The contact limit is a constraint of the optimizer: the optimized linkage meets it with the same roller.
    assert!(!ids.contains(&"contact.simulated_force"), "{ids:?}");
}

/// The same seed gives the same bytes, also with the candidate rollers optimized in parallel.
#[test]
fn same_seed_same_bytes() {
    for design in [
        "designs/reference_exact.toml",
        "designs/thesis_foot_release.toml",
    ] {
        let run = |dir: &std::path::Path| {
            let out = dir.join("o.toml");
            let r = gaitcam(&[
                "optimize",
                design,
                "--seed",
                "3",
                "--format",
                "json",
                "--write",
                out.to_str().unwrap(),
            ]);
            assert!(r.code <= 1, "{}", r.stderr);
            (r.stdout, std::fs::read(out).unwrap())
        };
        let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
        assert_eq!(run(a.path()), run(b.path()), "{design}");
    }
}

#[test]
fn no_worse_than_a_feasible_start() {
    // With relaxed limits (and a load the 0.6 in roller's contact carries) the starting design is feasible:
    // the optimum may not be worse.
    let r = gaitcam(&[
        "optimize",
        "designs/reference_exact.toml",
        "--set",
        "limits.pressure-angle-max=40 deg",
        "--set",
        "limits.transmission-angle-min=30 deg",
        "--set",
        "load-case.use=override",
        "--set",
        "load-case.follower-force-peak=5000 N",
        "--format",
        "json",
    ]);
    assert!(r.code <= 1, "{}", r.stderr);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(v["outcome"]["start"]["feasible"], true);
    assert!(v["outcome"]["objective_change"].as_f64().unwrap() <= 1e-12);
}

#[test]
fn an_infeasible_problem_names_the_most_violated_constraint() {
    let r = gaitcam(&[
        "optimize",
        "designs/thesis_foot_release.toml",
        "--set",
        "limits.pressure-angle-max=5 deg",
        "--quiet",
    ]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(
        r.stdout.contains("NO FEASIBLE DESIGN") && r.stdout.contains("violates pressure_angle"),
        "{}",
        r.stdout
    );
    // A starting design that does not even assemble (r3 far too short; the bounds follow it): the
    // rollers are chosen for the load case's force alone, and the diagnostic still comes.
    let r = gaitcam(&[
        "optimize",
        "--set",
        "hip-cam.r3=1 in",
        "--set",
        "load-case.use=override",
        "--quiet",
    ]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(
        r.stdout.contains("NO FEASIBLE DESIGN") && r.stdout.contains("(infeasible)  <- chosen"),
        "{}",
        r.stdout
    );
    // Under the simulated loads there is no follower force without a linkage that assembles: the
    // design's own roller is kept, and the report says why.
    let r = gaitcam(&["optimize", "--set", "hip-cam.r3=1 in", "--format", "json"]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(
        r.stdout
            .contains("no stated follower force to choose a roller for"),
        "{}",
        r.stdout
    );
}

#[test]
fn pareto_front_trades_cam_size_for_follower_force() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("front.svg");
    let r = gaitcam(&[
        "optimize",
        "designs/thesis_foot_release.toml",
        "--pareto",
        "3",
        "--format",
        "json",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    let front = v.as_array().unwrap();
    assert_eq!(front.len(), 3);
    for w in front.windows(2) {
        // Along the front the force falls and the cam grows.
        assert!(
            w[1]["follower_force_n"].as_f64().unwrap() < w[0]["follower_force_n"].as_f64().unwrap()
        );
        assert!(w[1]["cam_size_m"].as_f64().unwrap() > w[0]["cam_size_m"].as_f64().unwrap());
    }
    assert!(std::fs::read_to_string(svg)
        .unwrap()
        .contains("peak follower force (N)"));
}

/// A design with a relative path (its own roller catalog) written to another folder still loads: the
/// writer makes the path resolve from the new file.
#[test]
fn written_design_loads_from_another_folder() {
    let src = tempfile::tempdir().unwrap();
    std::fs::copy(
        repo().join("designs/catalogs/rollers.toml"),
        src.path().join("my_rollers.toml"),
    )
    .unwrap();
    let design = src.path().join("d.toml");
    std::fs::write(
        &design,
        format!(
            "{}\n[strength]\ncatalog = \"my_rollers.toml\"\n",
            thesis_text()
        ),
    )
    .unwrap();
    let elsewhere = tempfile::tempdir().unwrap();
    let out = elsewhere.path().join("opt.toml");
    let r = gaitcam(&[
        "optimize",
        design.to_str().unwrap(),
        "--quiet",
        "--write",
        out.to_str().unwrap(),
    ]);
    assert!(r.code <= 1, "{}", r.stderr);
    let v = gaitcam(&["validate", out.to_str().unwrap()]);
    assert_eq!(v.code, 0, "{}", v.stderr);
    assert!(std::fs::read_to_string(&out)
        .unwrap()
        .contains("my_rollers.toml"));
}

/// "motor-torque" is refused as an objective, and rightly: the peak cam torque of the strength checks
/// (vector statics) is the same for two different linkages, as virtual work says (T = M dtheta4/dphi),
/// once the linkage is massless; its own inertia moves it by about 1e-5.
#[test]
fn motor_torque_is_not_an_objective_of_the_linkage() {
    let r = gaitcam(&["optimize", "--objective", "motor-torque", "--quiet"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("optimize.objective") && r.stderr.contains("T = M dtheta4/dphi"),
        "{}",
        r.stderr
    );
    let peak = |set: &[&str]| {
        let mut args = vec!["check", "--format", "json"];
        for s in set {
            args.extend(["--set", s]);
        }
        let c = gaitcam(&args);
        let v: serde_json::Value = serde_json::from_str(&c.stdout).unwrap();
        v["legs"]["right"]["hip_drive"]["cam_torque_peak_n_m"]["value"]
            .as_f64()
            .unwrap()
    };
    let massless = [
        "hip-cam.links.density=0 kg/m^3",
        "hip-cam.links.follower-mass=0 kg",
    ];
    let other = [
        "hip-cam.r4=2.9 in",
        "hip-cam.r1=5.3 in",
        "hip-cam.guide-offset=4 mm",
    ];
    let a = peak(&massless);
    let b = peak(&[&massless[..], &other[..]].concat());
    assert!((a - b).abs() <= 1e-9 * a, "{a} vs {b}");
    let with_mass = peak(&other);
    assert!(
        (with_mass - b).abs() > 1e-9 * a && (with_mass - b).abs() < 1e-3 * a,
        "{with_mass} vs {b}"
    );
}

/// No catalog roller carries the load: the design's own roller is kept, the report says why, and the
/// re-check names the failing follower check (exit 1, not a crash or a bad-input exit).
#[test]
fn no_adequate_roller_is_reported_not_fatal() {
    let r = gaitcam(&[
        "optimize",
        "--set",
        "load-case.use=override",
        "--set",
        "load-case.follower-force-peak=30000 N",
        "--format",
        "json",
    ]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    let notes = v["notes"].to_string();
    assert!(
        notes.contains("no catalog follower carries 30000 N"),
        "{notes}"
    );
    assert!(v["recheck"]["failures"]
        .as_array()
        .unwrap()
        .iter()
        .any(|f| f["check"]["id"] == "follower.selection"));
}

/// theta2 = 0 deg validates, but the optimizer wrote `first-guess-r2 = "-62.2 mm"`, which its own
/// loader refuses: optimize and run ended in exit 2. The guess is no longer written; the written file
/// loads, and both commands end in 0 or 1.
#[test]
fn what_the_optimizer_writes_loads_and_a_valid_design_never_exits_2() {
    let dir = tempfile::tempdir().unwrap();
    let written = dir.path().join("opt.toml");
    let design = "designs/thesis_foot_release.toml";
    let set = "hip-cam.theta2=0 deg";
    assert_eq!(gaitcam(&["validate", design, "--set", set]).code, 0);
    let r = gaitcam(&[
        "optimize",
        design,
        "--quiet",
        "--set",
        set,
        "--write",
        written.to_str().unwrap(),
    ]);
    assert!(r.code <= 1, "{}", r.stderr);
    let v = gaitcam(&["validate", written.to_str().unwrap()]);
    assert_eq!(v.code, 0, "{}", v.stderr);
    let out = dir.path().join("run");
    let r = gaitcam(&[
        "run",
        design,
        "--quiet",
        "--out",
        out.to_str().unwrap(),
        "--set",
        set,
    ]);
    assert!(r.code <= 1, "{}", r.stderr);
    assert!(out.join("thesis_foot_release_optimized.toml").is_file());
}

/// The convergence history has both phases, each row with the evaluations spent so far on the counter
/// the console reports: increasing, the swarm's rows first, none past the total.
#[test]
fn the_history_counts_evaluations_as_the_console_does() {
    let r = gaitcam(&[
        "optimize",
        "designs/reference_exact.toml",
        "--format",
        "json",
        "--quiet",
    ]);
    assert!(r.code <= 1, "{}", r.stderr);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    let o = &v["outcome"];
    let total = o["evaluations"].as_u64().unwrap();
    let global = o["global_evaluations"].as_u64().unwrap();
    let rows = o["history"].as_array().unwrap();
    let phase = |p: &str| rows.iter().filter(|h| h["phase"] == p).count();
    assert!(phase("global") >= 2 && phase("local") >= 1, "{rows:?}");
    let counts: Vec<u64> = rows
        .iter()
        .map(|h| h["evaluations"].as_u64().unwrap())
        .collect();
    assert!(counts.windows(2).all(|w| w[0] <= w[1]), "{counts:?}");
    let last_global = rows.iter().rfind(|h| h["phase"] == "global").unwrap();
    assert_eq!(last_global["evaluations"].as_u64().unwrap(), global);
    assert!(*counts.last().unwrap() <= total, "{counts:?} vs {total}");
    // The text says the same total.
    let t = gaitcam(&["optimize", "designs/reference_exact.toml", "--quiet"]);
    assert!(
        t.stdout.contains(&format!("{total} evaluations")),
        "{}",
        t.stdout
    );
}

/// Issue 25 item 12: the thesis design's roller choice continues from a neighbouring optimum with no
/// other start, so its global phase spent no evaluation; its history had a row "global,40,0" (iteration
/// 40 of a search that never ran).
#[test]
fn a_global_phase_that_never_ran_has_no_history_row() {
    let r = gaitcam(&[
        "optimize",
        "designs/thesis_foot_release.toml",
        "--format",
        "json",
        "--quiet",
    ]);
    assert!(r.code <= 1, "{}", r.stderr);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    let o = &v["outcome"];
    let rows = o["history"].as_array().unwrap();
    assert!(rows.iter().any(|h| h["phase"] == "local"), "{rows:?}");
    for h in rows.iter().filter(|h| h["phase"] == "global") {
        assert!(h["evaluations"].as_u64().unwrap() > 0, "{h}");
    }
    if o["global_evaluations"].as_u64() == Some(0) {
        assert!(rows.iter().all(|h| h["phase"] != "global"), "{rows:?}");
    }
}
