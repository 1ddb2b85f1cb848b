//! Issue 26: the Pareto front is built once (`jobs::optimize::pareto_front`), for `gaitcam run` and
//! `gaitcam optimize --pareto`, from the limits the optimizer honoured.

use crate::common::*;
use serde_json::Value;

/// The case the issue names: a stated roller that is not in the catalog and not a variable (the
/// reference design's 0.6 in roller) on a crank too short for any cam, where the front was once called
/// feasible at 112 to 301 kN of follower force. The run's `optimize_pareto.json` and the front of
/// `gaitcam optimize --pareto 5` on the same design hold the same points with the same values, and no
/// point either calls feasible carries more force than a catalog follower.
#[test]
fn the_run_and_optimize_fronts_agree_for_a_stated_roller_not_in_the_catalog() {
    let set = ["--set", "hip-cam.r4=\"2.6 mm\""];
    let design = "designs/reference_exact.toml";
    let (_dir, out, run) = run_in_temp(&[design, set[0], set[1]]);
    assert!(run.code <= 1, "{}", run.stderr);
    let opt = gaitcam(&[
        "optimize", design, set[0], set[1], "--pareto", "5", "--format", "json", "--quiet",
    ]);
    assert!(opt.code <= 1, "{}", opt.stderr);
    let from_optimize: Value = serde_json::from_str(&opt.stdout).unwrap();
    let points = from_optimize.as_array().unwrap();
    assert_eq!(points.len(), 5, "{from_optimize}");
    let file = out.join("optimize_pareto.json");
    if file.exists() {
        let from_run: Value =
            serde_json::from_str(&std::fs::read_to_string(file).unwrap()).unwrap();
        let run_points = from_run.as_array().unwrap();
        assert_eq!(run_points.len(), points.len());
        for (a, b) in run_points.iter().zip(points) {
            for key in [
                "force_limit_n",
                "cam_size_m",
                "follower_force_n",
                "variables",
                "feasible",
            ] {
                assert_eq!(a[key], b[key], "{key}: {a} vs {b}");
            }
        }
    } else {
        // The run draws no front from an optimizer that found no feasible design; say why.
        assert!(
            run.stdout.contains("Pareto front: NOT MADE"),
            "{}",
            run.stdout
        );
    }
    for p in points.iter().filter(|p| p["feasible"] == true) {
        assert!(p["follower_force_n"].as_f64().unwrap() < 1e5, "{p}");
    }
}
