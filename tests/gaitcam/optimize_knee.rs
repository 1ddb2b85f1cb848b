//! `gaitcam optimize --joint knee` (issue 17, item 3): the knee cam of a knee-release design optimized,
//! written, loaded and checked again, the hip cam's section and figures left as they were; refused with
//! exit 2, naming `[knee-cam]`, on a design that has no knee cam.

use crate::common::*;
use serde_json::Value;

const KNEE_RELEASE: &str = "designs/knee_release.toml";

/// The lines of one `[section]` of a design file (its header to the line before the next header).
fn section_text(text: &str, header: &str) -> String {
    let mut lines = text.lines().skip_while(|l| l.trim() != header);
    let mut out: Vec<&str> = lines.next().into_iter().collect();
    out.extend(lines.take_while(|l| !l.trim_start().starts_with('[')));
    assert!(!out.is_empty(), "{header} in the file");
    out.join("\n")
}

fn cam_json(design: &str) -> Value {
    let r = gaitcam(&["cam", design, "--format", "json"]);
    assert!(r.code <= 1, "{}", r.stderr);
    serde_json::from_str(&r.stdout).unwrap()
}

/// The knee optimization of the knee-release design: the JSON names the joint, the notes say the hip cam
/// was held, the exit code is 1 exactly when no feasible design was found or the re-check fails; the
/// written file loads, its `[hip-cam]` section is the original's line for line, its `[knee-cam]` holds
/// the optimum, `gaitcam cam` finds the hip cams of the original and the knee cams of the optimum, and
/// `gaitcam check` runs on it with the knee cams' rows; the Pareto front of `--joint knee` starts at
/// the knee optimum.
#[test]
fn knee_optimization_writes_the_knee_cam_alone() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("knee_opt.toml");
    let out_s = out.to_str().unwrap();
    let r = gaitcam(&[
        "optimize",
        KNEE_RELEASE,
        "--joint",
        "knee",
        "--format",
        "json",
        "--quiet",
        "--write",
        out_s,
    ]);
    assert!(r.code == 0 || r.code == 1, "{}", r.stderr);
    let v: Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(v["joint"], "knee");
    assert_eq!(v["outcome"]["spec"]["joint"], "knee");
    let infeasible = v["outcome"]["result"]["status"] == "infeasible";
    let fails = v["recheck"]["passes"] == false;
    assert_eq!(r.code == 1, infeasible || fails, "{}", r.stdout);
    let notes: Vec<&str> = v["notes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap())
        .collect();
    assert!(
        notes.iter().any(|n| n.contains("hip cams are kept")),
        "{notes:?}"
    );
    assert!(
        !notes.iter().any(|n| n.contains("knee cams are kept")),
        "{notes:?}"
    );
    assert!(
        notes.iter().any(|n| n.contains("knee moment from")),
        "{notes:?}"
    );

    let original = std::fs::read_to_string(repo().join(KNEE_RELEASE)).unwrap();
    let written = std::fs::read_to_string(&out).unwrap();
    assert_eq!(
        section_text(&written, "[hip-cam]"),
        section_text(&original, "[hip-cam]")
    );
    assert_ne!(
        section_text(&written, "[knee-cam]"),
        section_text(&original, "[knee-cam]")
    );
    assert!(written.contains("knee-cam.r1"), "{}", &written[..200]);
    let val = gaitcam(&["validate", out_s, "--format", "json"]);
    assert_eq!(val.code, 0, "{}", val.stderr);
    let resolved: Value = serde_json::from_str(&val.stdout).unwrap();
    let knee = &resolved["design"]["knee_cam"]["geometry"];
    for opt in v["outcome"]["optimum"]["variables"].as_array().unwrap() {
        let key = format!("{}_m", opt["name"].as_str().unwrap());
        let (got, want) = (
            knee[key.as_str()].as_f64().unwrap(),
            opt["value_si"].as_f64().unwrap(),
        );
        assert!(
            (got - want).abs() <= 1e-9 * want.abs(),
            "{key}: {got} vs {want}"
        );
    }

    // The hip cams of the written design are the original's; the knee cams are new.
    let (before, after) = (cam_json(KNEE_RELEASE), cam_json(out_s));
    assert_eq!(after["legs"], before["legs"]);
    assert_ne!(after["knee_cam"]["legs"], before["knee_cam"]["legs"]);
    let check = gaitcam(&["check", out_s]);
    assert!(check.code <= 1, "{}", check.stderr);
    assert!(check.stdout.contains("left knee"), "{}", check.stdout);

    // The Pareto front of the knee cam: its smallest-cam end is the knee optimum.
    let front = gaitcam(&[
        "optimize",
        KNEE_RELEASE,
        "--joint",
        "knee",
        "--pareto",
        "3",
        "--format",
        "json",
        "--quiet",
    ]);
    assert!(front.code <= 1, "{}", front.stderr);
    let points: Value = serde_json::from_str(&front.stdout).unwrap();
    let (end, optimum) = (
        points[0]["cam_size_m"].as_f64().unwrap(),
        v["outcome"]["optimum"]["objective_terms"][0]["value_si"]
            .as_f64()
            .unwrap(),
    );
    assert!(
        (end - optimum).abs() <= 1e-8 * optimum,
        "{end} vs {optimum}"
    );

    // The text says which cam was optimized.
    let text = gaitcam(&["optimize", KNEE_RELEASE, "--joint", "knee", "--quiet"]);
    assert_eq!(text.code, r.code, "{}", text.stderr);
    assert!(
        text.stdout.starts_with(
            "optimize the knee cam (the hip cam held): minimise cam-size over r1, r3, r4"
        ),
        "{}",
        text.stdout
    );
}

/// `--joint knee` where there is no knee cam is bad input (exit 2), named by the missing section; the
/// hip (the default) on a knee design says it held the knee cams.
#[test]
fn knee_joint_without_a_knee_cam_is_refused_naming_the_section() {
    for args in [
        &["optimize", "--joint", "knee", "--quiet"][..],
        &[
            "optimize",
            "designs/reference_exact.toml",
            "--joint",
            "knee",
        ][..],
    ] {
        let r = gaitcam(args);
        assert_eq!(r.code, 2, "{args:?}: {}", r.stderr);
        assert!(r.stderr.contains("[knee-cam]"), "{}", r.stderr);
        assert!(r.stdout.is_empty());
    }
    let bad = gaitcam(&["optimize", KNEE_RELEASE, "--joint", "ankle"]);
    assert_eq!(bad.code, 2, "{}", bad.stderr);
    let hip = gaitcam(&["optimize", KNEE_RELEASE, "--format", "json", "--quiet"]);
    assert!(hip.code <= 1, "{}", hip.stderr);
    let v: Value = serde_json::from_str(&hip.stdout).unwrap();
    assert_eq!(v["joint"], "hip");
    assert!(v["notes"]
        .as_array()
        .unwrap()
        .iter()
        .any(|n| n.as_str().unwrap().contains("knee cams are kept")));
}

/// With the roller among the variables, `--joint knee` chooses the knee cam's roller: the candidates are
/// the catalog entries the knee cam's checks would rate (the first of each diameter, as a knee cam names
/// no follower), the written `[knee-cam] roller-diameter` is the chosen one's, and `[hip-cam]` keeps its
/// own roller. (The foot-knee-release design under its load case with an assumed 40 N*m knee moment: the
/// walk's knee moment is more than any catalog roller carries.)
#[test]
fn knee_roller_choice_chooses_the_knee_cams_roller() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("knee_roller.toml");
    let design = "designs/foot_knee_release.toml";
    let r = gaitcam(&[
        "optimize",
        design,
        "--set",
        "load-case.use=override",
        "--set",
        "load-case.knee-moment-peak=\"40 N*m\"",
        "--joint",
        "knee",
        "--variables",
        "r1,r3,r4,roller",
        "--format",
        "json",
        "--quiet",
        "--write",
        out.to_str().unwrap(),
    ]);
    assert!(r.code <= 1, "{}", r.stderr);
    let v: Value = serde_json::from_str(&r.stdout).unwrap();
    let rollers = v["rollers"].as_array().unwrap();
    assert!(rollers.len() >= 2, "{rollers:?}");
    let mut diameters: Vec<f64> = rollers
        .iter()
        .map(|t| t["roller_diameter_m"].as_f64().unwrap())
        .collect();
    diameters.sort_by(f64::total_cmp);
    diameters.dedup();
    assert_eq!(diameters.len(), rollers.len(), "one candidate per diameter");
    let chosen = rollers.iter().find(|t| t["chosen"] == true).unwrap();
    let mm = 1e3 * chosen["roller_diameter_m"].as_f64().unwrap();
    let original = std::fs::read_to_string(repo().join(design)).unwrap();
    let written = std::fs::read_to_string(&out).unwrap();
    let knee = section_text(&written, "[knee-cam]");
    assert!(
        knee.contains(&format!("roller-diameter = \"{mm:.3} mm\"")),
        "{knee}"
    );
    assert_eq!(
        section_text(&written, "[hip-cam]"),
        section_text(&original, "[hip-cam]")
    );
    let check = gaitcam(&["check", out.to_str().unwrap(), "--format", "json"]);
    assert!(check.code <= 1, "{}", check.stderr);
    let c: Value = serde_json::from_str(&check.stdout).unwrap();
    for leg in ["left", "right"] {
        let knee_roller = c["knee"][leg]["follower"]["roller_diameter_m"].as_f64();
        assert_eq!(knee_roller, chosen["roller_diameter_m"].as_f64(), "{leg}");
        assert_eq!(c["knee"][leg]["follower"]["in_use"], chosen["designation"]);
    }
}
