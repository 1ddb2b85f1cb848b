//! Issue 25, items 6 and 7: the optimizer's feasibility is that of the checks (every check the
//! re-check applies is a constraint, or the point is re-checked), and its words agree with its numbers.

use crate::common::*;
use serde_json::Value;

fn json_of(r: &Run) -> Value {
    serde_json::from_str(&r.stdout).unwrap_or_else(|e| panic!("{e}: {}", r.stdout))
}

/// Item 6: `gaitcam run --set 'hip-cam.r4="2.6 mm"'` reported "5 designs, 5 feasible" at 112 to 301 kN
/// of follower force (the design's own 0.6 in roller is not in the catalog, and its capacity was not
/// constrained). Every point the front calls feasible now passes the full re-check of its design
/// (`gaitcam check --strict` on the design written with its link lengths), but for the checks the
/// starting design fails with the same value; and its force is within what a catalog follower carries.
#[test]
fn every_reported_pareto_point_passes_the_recheck() {
    let (_dir, out, r) = run_in_temp(&["--set", "hip-cam.r4=\"2.6 mm\""]);
    assert!(r.code <= 1, "{}", r.stderr);
    assert!(!r.stdout.contains("5 designs, 5 feasible"), "{}", r.stdout);
    let front = out.join("optimize_pareto.json");
    if front.exists() {
        let v: Value = serde_json::from_str(&std::fs::read_to_string(front).unwrap()).unwrap();
        for p in v.as_array().unwrap() {
            if p["feasible"] == true {
                let rc = &p["recheck"];
                assert!(rc["infeasible"].is_null(), "{p}");
                for f in rc["failures"].as_array().unwrap() {
                    assert_eq!(f["unchanged_from_start"], true, "{p}");
                }
                assert!(p["follower_force_n"].as_f64().unwrap() < 1e5, "{p}");
            }
        }
    }
    // The reason is told: the stated roller's force limit (the largest catalog capacity over the
    // safety factor) is a constraint, and the optimizer finds no design within the bounds that keeps it.
    let opt = std::fs::read_to_string(out.join("optimize.json")).unwrap();
    assert!(opt.contains("the limit of follower.selection"), "{opt}");
}

/// Item 6: the front `gaitcam run` draws and the front of `gaitcam optimize --pareto 5` are the same
/// (one library function, `optimize::pareto::pareto_of`): the same points, the same re-check.
#[test]
fn the_run_and_optimize_draw_the_same_pareto_front() {
    let (_dir, out, run) = run_in_temp(&["designs/reference_exact.toml"]);
    assert!(run.code <= 1, "{}", run.stderr);
    let from_run: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("optimize_pareto.json")).unwrap())
            .unwrap();
    let opt = gaitcam(&[
        "optimize",
        "designs/reference_exact.toml",
        "--pareto",
        "5",
        "--format",
        "json",
        "--quiet",
    ]);
    assert!(opt.code <= 1, "{}", opt.stderr);
    assert_eq!(json_of(&opt), from_run);
    let points = from_run.as_array().unwrap();
    assert_eq!(points.len(), 5);
    assert!(
        points.iter().all(|p| p["recheck"].is_object()),
        "{from_run}"
    );
}

/// Item 7: `optimize designs/reference_exact.toml --objective pressure-angle` printed "a larger
/// objective is the price of meeting every limit" beside a fall of 73.55 %. The words follow the sign:
/// a fall is "improved" (every objective is minimised), and the sentence on the infeasible start says
/// the optimum meets every limit with a smaller objective.
#[test]
fn the_summary_says_improved_when_the_objective_fell() {
    for args in [
        &[
            "optimize",
            "designs/reference_exact.toml",
            "--objective",
            "pressure-angle",
        ][..],
        &["optimize", "designs/knee_release.toml", "--joint", "knee"][..],
    ] {
        let r = gaitcam(&[args, &["--quiet"]].concat());
        assert!(r.code <= 1, "{args:?}: {}", r.stderr);
        let line = r
            .stdout
            .lines()
            .find(|l| l.contains("change of the objective:"))
            .unwrap_or_else(|| panic!("{args:?}: {}", r.stdout));
        let percent: f64 = line
            .split(':')
            .nth(1)
            .unwrap()
            .trim()
            .split(' ')
            .next()
            .unwrap()
            .parse()
            .unwrap();
        let word = if percent <= -0.005 {
            ", improved"
        } else if percent >= 0.005 {
            ", worse"
        } else {
            ", unchanged"
        };
        assert!(line.ends_with(word), "{args:?}: {line}");
        if percent < 0.0 {
            assert!(
                !r.stdout.contains("a larger objective is the price"),
                "{args:?}: {}",
                r.stdout
            );
        }
    }
    // The run's summary line of the same optimization says it too.
    let (_dir, _out, run) = run_in_temp(&["designs/reference_exact.toml"]);
    let line = run
        .stdout
        .lines()
        .find(|l| l.starts_with("optimizer ("))
        .unwrap_or_else(|| panic!("{}", run.stdout));
    assert!(
        line.contains(", improved") || line.contains(", worse") || line.contains(", unchanged"),
        "{line}"
    );
}

/// Item 7: no figure is printed for a cam that cannot be made. With a crank of 2.6 mm the closed form
/// assembles but the synthesis leaves the assembly branch: the start's cam size is "no cam" with the
/// reason, not the closed form's figure, and no change of the objective is claimed against it.
#[test]
fn a_cam_that_cannot_be_made_has_no_figure() {
    let r = gaitcam(&["optimize", "--quiet", "--set", "hip-cam.r4=\"2.6 mm\""]);
    assert!(r.code <= 1, "{}", r.stderr);
    assert!(
        r.stdout
            .contains("the starting design's cams cannot be made (the linkage "),
        "{}",
        r.stdout
    );
    let row = r
        .stdout
        .lines()
        .find(|l| l.trim_start().starts_with("cam-size "))
        .unwrap_or_else(|| panic!("{}", r.stdout));
    assert!(row.split_whitespace().nth(1) == Some("no"), "{row}");
    assert!(
        !r.stdout.contains("change of the objective"),
        "{}",
        r.stdout
    );
}
