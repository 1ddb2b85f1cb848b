//! Benchmark of the link-length optimizer (GitHub issues 6 and 16): the whole `optimize` call on the
//! built-in reference design (`designs/thesis_foot_release.toml`, its `[optimize]` settings with its own
//! roller: r1, r3, r4 within 0.6x..1.6x, objective cam-size, seed 7), i.e. the global phase (by default
//! the multi-start: the SQP method from the starting design and 8 Halton points, in parallel), then the
//! report. The strength limits (`limits_from_checks`) are computed once, outside the timed call.
//!
//! Besides criterion's time per call the file prints, once:
//! - the evaluation counts of the call (`evaluations`, `global_evaluations`);
//! - where the time goes: the call's phases timed through its progress callback (median of 7 calls);
//! - the SQP method from the starting design alone (the independent scipy SLSQP run of
//!   `benches/optimize_scipy.py` starts there too): its point, evaluations and stop reason, on the
//!   problem `optimize::build_problem` builds; benchmarked separately as `sqp_from_start`.
//!
//! - `reference_seed7_roller_choice`: the whole work of `gaitcam optimize` on the reference design, whose
//!   `[optimize]` section puts the roller among the variables (`optimize::roller::optimize_design`).
//! - `pareto_front_20`: a Pareto front of 20 designs (`optimize::pareto::pareto_front`).
//!
//! Run: `cargo bench --bench optimize` (about 40 s once built). Results: `docs/performance.md`, "Optimizer".

use std::hint::black_box;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use criterion::{criterion_group, criterion_main, Criterion, SamplingMode};
use gaitcam::design::{load_design, Design, DesignSource};
use gaitcam::optimize::pareto::pareto_front;
use gaitcam::optimize::problem::CamProblem;
use gaitcam::optimize::roller::optimize_design;
use gaitcam::optimize::{
    build_problem, limits_from_checks, optimize, LoadLimits, OptimizeSpec, Progress,
};
use gaitcam::solve::sqp::{self, SqpResult, SqpSettings};
use gaitcam::stages::analysis::Analysis;
use gaitcam::stages::trajectory::HipTrajectories;

/// The seed of issue 6 (also the design's default).
const SEED: u64 = 7;

/// The built-in reference design, its optimizer specification with seed 7, its analysis (cams and
/// strength checks, computed once as `gaitcam optimize` does) and the strength limits. The loads are
/// the design's load case (`load-case.use=override`: the study's 77.5 N*m envelope and 7245 N), the
/// problem `benches/optimize_scipy.py` writes again, so the two stay comparable.
fn setup() -> (Design, OptimizeSpec, Analysis, LoadLimits) {
    let set = ["load-case.use=override".parse().expect("an override")];
    let design = load_design(&DesignSource::builtin(), &set).expect("the built-in design loads");
    let mut spec = OptimizeSpec::from_design(&design);
    spec.seed = SEED;
    let analysis = Analysis::full(&design).expect("the built-in design analyses");
    let (limits, _notes) = limits_from_checks(&design, &analysis);
    (design, spec, analysis, limits)
}

fn no_progress() -> Arc<dyn Fn(Progress) + Send + Sync> {
    Arc::new(|_| {})
}

/// The SQP method alone from the starting design (lifted to its epigraph point, as `optimize` does).
fn sqp_from_start(problem: &CamProblem, xi0: &[f64]) -> SqpResult {
    let ev = problem
        .evaluate_design(xi0)
        .expect("the starting design assembles");
    sqp::solve(problem, &problem.lift(xi0, &ev), &SqpSettings::default())
}

/// Prints the evaluation counts, the phase times and the SQP-from-start result once.
fn report(design: &Design, traj: &HipTrajectories, spec: &OptimizeSpec, limits: &LoadLimits) {
    let o = optimize(design, traj, spec, limits, no_progress()).expect("optimize runs");
    let value = |v: &gaitcam::optimize::outcome::VariableValue| {
        format!("{} {:.9} mm", v.name, 1e3 * v.value_si)
    };
    let vars: Vec<String> = o.optimum.variables.iter().map(value).collect();
    println!(
        "optimize (seed {}): {} evaluations ({} in the global phase, {} in the SQP runs), \
         status {:?}, local stop {:?} after {} iterations",
        o.seed,
        o.evaluations,
        o.global_evaluations,
        o.evaluations - o.global_evaluations,
        o.result,
        o.local_stop,
        o.local_iterations
    );
    println!(
        "  optimum {}; cam outer radius {:.9} mm; KKT stationarity {:.1e}, infeasibility {:.1e}",
        vars.join(", "),
        1e3 * o.optimum.objective_terms[0].value_si,
        o.kkt_stationarity,
        o.kkt_infeasibility
    );

    // Phases through the progress callback: the global phase ends at its last report, the chosen
    // start's run at the local report (for the multi-start both come from the same parallel runs).
    let mut splits: Vec<[f64; 2]> = Vec::new();
    for _ in 0..7 {
        let marks: Arc<Mutex<Vec<(bool, Instant)>>> = Arc::default();
        let m = marks.clone();
        let progress: Arc<dyn Fn(Progress) + Send + Sync> = Arc::new(move |p| {
            let local = matches!(p, Progress::Local { .. });
            m.lock().unwrap().push((local, Instant::now()));
        });
        let t0 = Instant::now();
        optimize(design, traj, spec, limits, progress).expect("optimize runs");
        let total = t0.elapsed().as_secs_f64();
        let marks = marks.lock().unwrap();
        let global_end = marks.iter().rfind(|(l, _)| !l).expect("global phase ran").1;
        splits.push([total, (global_end - t0).as_secs_f64()]);
    }
    let median = |k: usize| {
        let mut v: Vec<f64> = splits.iter().map(|s| s[k]).collect();
        v.sort_by(f64::total_cmp);
        1e3 * v[v.len() / 2]
    };
    println!(
        "  phases (median of 7 calls): total {:.1} ms, of which setup and the global phase {:.1} ms ({:?})",
        median(0),
        median(1),
        spec.global
    );

    let (p, xi0) = build_problem(design, spec, limits, traj).expect("the hip cam's problem");
    let r = sqp_from_start(&p, &xi0);
    let s = p.settings(&r.x);
    let objective = p.evaluate_design(&r.x).expect("assembles").peak(0);
    // Accepted steps that left the trust radius as it was (0.1 < actual / predicted <= 0.75, or a step
    // inside the region): the slow part of the run.
    let crawl = r
        .history
        .windows(2)
        .filter(|w| w[1].radius == w[0].radius && w[1].objective < w[0].objective)
        .count();
    println!(
        "sqp from the starting design alone: {:?} after {} iterations, {} evaluations ({:.0} per iteration, \
         {} iterations decreased the objective at an unchanged trust radius); r1 {:.9} mm, r3 {:.9} mm, \
         r4 {:.9} mm; cam outer radius {:.9} mm; stationarity {:.1e}, infeasibility {:.1e}",
        r.stop,
        r.iterations,
        r.evaluations,
        r.evaluations as f64 / r.iterations as f64,
        crawl,
        1e3 * s.linkage.r1_m,
        1e3 * s.linkage.r3_m,
        1e3 * s.linkage.r4_m,
        1e3 * objective,
        r.stationarity,
        r.infeasibility
    );
}

fn bench_optimize(c: &mut Criterion) {
    let (design, spec, analysis, limits) = setup();
    let traj = &analysis.trajectories;
    report(&design, traj, &spec, &limits);
    let mut group = c.benchmark_group("optimize");
    // Calls of a few hundred milliseconds: the same number of calls in every sample.
    group.sampling_mode(SamplingMode::Flat);
    group.bench_function("reference_seed7", |b| {
        b.iter(|| optimize(black_box(&design), traj, &spec, &limits, no_progress()).expect("runs"))
    });
    let (p, xi0) = build_problem(&design, &spec, &limits, traj).expect("the hip cam's problem");
    group.bench_function("sqp_from_start", |b| {
        b.iter(|| sqp_from_start(black_box(&p), &xi0))
    });
    // The whole `gaitcam optimize` of the reference design: the roller chosen from the catalog, i.e. the
    // optimization above once for every adequate, undominated roller (in parallel), then the best.
    let choice = optimize_design(&design, &analysis, &spec, no_progress()).expect("runs");
    println!(
        "optimize_design (roller among the variables): {} candidate rollers optimized, {} evaluations in all, chosen {}",
        choice.rollers.iter().filter(|t| t.dominated_by.is_none()).count(),
        choice.evaluations,
        choice.rollers.iter().find(|t| t.chosen).map_or("-", |t| t.designation.as_str())
    );
    group.bench_function("reference_seed7_roller_choice", |b| {
        b.iter(|| {
            optimize_design(black_box(&design), &analysis, &spec, no_progress()).expect("runs")
        })
    });
    // A Pareto front of 20 designs (cam size against peak follower force, epsilon-constraint): 20
    // optimizations, the interior 18 in parallel.
    group.bench_function("pareto_front_20", |b| {
        b.iter(|| pareto_front(black_box(&design), traj, &spec, &limits, 20).expect("runs"))
    });
    group.finish();
}

/// Calls take a few hundred milliseconds: criterion's least sample count, on 2 shared cores.
fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_secs(2))
        .measurement_time(Duration::from_secs(10))
        .sample_size(10)
}

criterion_group! {
    name = benches;
    config = config();
    targets = bench_optimize
}
criterion_main!(benches);
