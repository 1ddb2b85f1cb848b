//! Benchmark of the tolerance study (GitHub issue 16, item 5): `tolerance_study` on the built-in
//! reference design (`designs/thesis_foot_release.toml`, 101 stride points, every tolerance at its
//! assumed default) with 10 000 samples: the Monte Carlo (rayon, every core), the 256 worst-case
//! corners, the sensitivities and the band's quantiles. The cams are synthesized once, outside the
//! timing. Target: under 1 s on the project machine's 2 cores.
//!
//! Run: `cargo bench --bench tolerance` (about half a minute). Results: `docs/performance.md`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use gaitcam::core::legs::Leg;
use gaitcam::design::{load_design, DesignSource};
use gaitcam::stages::analysis::{Analysis, Scope};
use gaitcam::study::tolerance::{tolerance_study, ToleranceSettings};

const SAMPLES: usize = 10_000;

fn bench_tolerance_study(c: &mut Criterion) {
    let design = load_design(&DesignSource::builtin(), &[]).expect("the built-in design loads");
    let analysis = Analysis::of(&design, &Scope::cams(&Leg::BOTH)).expect("the analysis runs");
    let cams = analysis.cams.as_ref().expect("the built-in design's cams");
    let legs = [
        cams.leg(Leg::Right).expect("right cam"),
        cams.leg(Leg::Left).expect("left cam"),
    ];
    let settings = ToleranceSettings {
        samples: SAMPLES,
        seed: 1,
        leg: design.gait.data_leg,
    };
    let study = tolerance_study(&design, &analysis.trajectories, legs, &settings).expect("runs");
    assert_eq!(study.solved_samples, SAMPLES);
    let mut group = c.benchmark_group("tolerance_study");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(20));
    group.throughput(Throughput::Elements(SAMPLES as u64));
    group.bench_function("10000", |b| {
        b.iter(|| {
            tolerance_study(
                black_box(&design),
                &analysis.trajectories,
                legs,
                black_box(&settings),
            )
        })
    });
    group.finish();
}

criterion_group!(benches, bench_tolerance_study);
criterion_main!(benches);
