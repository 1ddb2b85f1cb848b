//! Benchmarks of the hip cam (GitHub issue 3, item 10): one leg's `synthesize_cam` (Newton at every
//! sample, the closed-form cross-check, analytic derivatives, pitch curve, flanks, pressure and
//! transmission angles, SVAJ, every kinematic check including the flank self-intersection sweep) and,
//! separately, the Fourier fit of the hip data with the trajectory sampled at the same stride fractions.
//!
//! The design is the built-in reference design (`designs/thesis_foot_release.toml`) with
//! `hip-cam.samples` = 101 (its own closed sampling, t = i/100) and 3600 (`hip-cam.sampling` = periodic,
//! t = i/3600). Every benchmark sets `Throughput::Elements(samples)`, so criterion reports time per
//! sample (its "thrpt" line, in elements per second; ns per sample = 1e9 / thrpt).
//!
//! Run: `cargo bench --bench cam` (about a minute). Results and the comparison with the numpy closed
//! form (`benches/numpy_cam.py`): `docs/performance.md`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use gaitcam::design::{load_design, Design, DesignSource, Override};
use gaitcam::stages::cam::{stride_fractions, synthesize_cam, CamSettings};
use gaitcam::stages::trajectory::hip_trajectories;

/// The sample counts of issue 3: the study's 101 and a dense 3600 (one sample per 0.1 deg of cam).
const SAMPLES: [usize; 2] = [101, 3600];

/// The built-in reference design with `samples` synthesis samples; periodic sampling above the
/// study's 101 (at 101 the design's own closed sampling is kept).
fn design(samples: usize) -> Design {
    let mut overrides: Vec<Override> = vec![format!("hip-cam.samples={samples}").parse().unwrap()];
    if samples != 101 {
        overrides.push("hip-cam.sampling=periodic".parse().unwrap());
    }
    load_design(&DesignSource::builtin(), &overrides).expect("the built-in design loads")
}

/// `synthesize_cam` for the right leg: everything `gaitcam cam` computes for one leg but printing.
fn bench_synthesize_cam(c: &mut Criterion) {
    let mut group = c.benchmark_group("synthesize_cam");
    for n in SAMPLES {
        let design = design(n);
        let settings = CamSettings::from_design(&design);
        let traj = hip_trajectories(&design).expect("the built-in design fits");
        let leg = synthesize_cam(&settings, &traj.given).expect("the built-in design synthesizes");
        assert_eq!(leg.points.len(), n);
        group.throughput(Throughput::Elements(n as u64));
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| synthesize_cam(black_box(&settings), black_box(&traj.given)))
        });
    }
    group.finish();
}

/// The Fourier fit of both legs' hip series from the gait table (`hip_trajectories`), then the right
/// leg's theta4 jet (value and three derivatives) at the `samples` stride fractions: the input the cam
/// synthesis starts from. The fit itself does not depend on the sample count.
fn bench_hip_trajectories(c: &mut Criterion) {
    let mut group = c.benchmark_group("hip_trajectories");
    for n in SAMPLES {
        let design = design(n);
        let ts = stride_fractions(&CamSettings::from_design(&design));
        group.throughput(Throughput::Elements(n as u64));
        group.bench_with_input(BenchmarkId::new("fit_and_sample", n), &n, |b, _| {
            b.iter(|| {
                let traj = hip_trajectories(black_box(&design)).expect("fits");
                ts.iter().map(|&t| traj.given.theta4(t)).collect::<Vec<_>>()
            })
        });
    }
    group.finish();
}

/// Short measurements (2 cores shared with other builds): the whole file runs in about a minute.
fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(4))
        .sample_size(30)
}

criterion_group! {
    name = benches;
    config = config();
    targets = bench_synthesize_cam, bench_hip_trajectories
}
criterion_main!(benches);
