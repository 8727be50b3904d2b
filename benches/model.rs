//! Speed of the CPU core: forward kinematics, classification, tracking and dynamics.
//! Run with `cargo bench --bench model`.

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use rprpr::model::dynamics::{Dynamics, simulate};
use rprpr::model::{Design, fk, singular, tracking::Tracker};
use rprpr::scene::presets::preset;
use std::hint::black_box;

/// A fixed spread of joint points over the paper design's interesting region.
fn joint_points(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            (
                0.05 + 2.0 * ((i * 7919) % n) as f64 / n as f64,
                0.05 + 1.5 * ((i * 104_729) % n) as f64 / n as f64,
            )
        })
        .collect()
}

fn forward_kinematics(c: &mut Criterion) {
    let d = Design::default();
    let points = joint_points(4096);
    let mut group = c.benchmark_group("fk");
    group.throughput(Throughput::Elements(points.len() as u64));
    group.bench_function("solve_all_six_polished", |b| {
        b.iter(|| {
            for &(l1, l2) in &points {
                black_box(fk::solve(&d, black_box(l1), black_box(l2)));
            }
        })
    });
    group.bench_function("real_count_classification", |b| {
        b.iter(|| {
            for &(l1, l2) in &points {
                black_box(singular::real_count(&d, black_box(l1), black_box(l2)));
            }
        })
    });
    group.finish();
}

fn tracking(c: &mut Criterion) {
    let d = Design::default();
    let fine: Vec<[f64; 2]> = (0..10_000)
        .map(|k| {
            let a = -std::f64::consts::FRAC_PI_2 + std::f64::consts::TAU * k as f64 / 10_000.0;
            [1.0 + 0.25 * a.cos(), 0.7 + 0.25 * a.sin()]
        })
        .collect();
    c.bench_function("track_loop_10000_vertices", |b| {
        b.iter(|| black_box(Tracker::around_loop(d, &fine).unwrap()))
    });
}

fn dynamics(c: &mut Criterion) {
    let scene = preset("singular-transition").expect("preset");
    let start = scene.start_state().expect("start");
    c.bench_function("simulate_10_s_singular_transition", |b| {
        b.iter_batched(
            || {
                Dynamics::new(
                    scene.design,
                    scene.dynamics,
                    scene.reference.clone(),
                    &start,
                )
            },
            |dynamics| black_box(simulate(dynamics, start, 10.0, 0.01).unwrap()),
            BatchSize::SmallInput,
        )
    });
}

criterion_group!(benches, forward_kinematics, tracking, dynamics);
criterion_main!(benches);
