//! Walking dynamics: 3 s of normal walking of the reference design with the fixed-step semi-implicit
//! scheme (the default), and the model's set-up (fits, body, stride table included in the walk).

use criterion::{criterion_group, criterion_main, Criterion};
use gaitcam::design::{load_design, DesignSource};
use gaitcam::math::dynamics::integrate::semi_implicit;
use gaitcam::stages::walk::walking_model;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let src = DesignSource {
        name: "reference_exact.toml".into(),
        base_dir: ".".into(),
        text: include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/designs/reference_exact.toml"
        ))
        .into(),
    };
    let design = load_design(&src, &[]).unwrap();
    let model = walking_model(&design).unwrap();
    let start = model.start(false);
    c.bench_function("walk_3s_semi_implicit", |b| {
        b.iter(|| semi_implicit(black_box(&model), &design.dynamics, start, 3.0).unwrap())
    });
    // One step: nearly all of it is tabulating a stride of prescribed kinematics.
    c.bench_function("stride_table", |b| {
        b.iter(|| semi_implicit(black_box(&model), &design.dynamics, start, 2e-4).unwrap())
    });
    c.bench_function("walking_model_setup", |b| {
        b.iter(|| walking_model(black_box(&design)).unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
