//! Speed of the CPU core: forward kinematics, classification, tracking and dynamics.
//! Run with `cargo bench --bench model`.

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use rprpr::model::dynamics::{Dynamics, simulate};
use rprpr::model::stress::spread;
use rprpr::model::{Design, fk, fk_lanes, singular, tracking::Tracker};
use rprpr::scene::presets::preset;
use std::hint::black_box;

fn forward_kinematics(c: &mut Criterion) {
    let d = Design::default();
    let points = spread(4096);
    let mut group = c.benchmark_group("fk");
    group.throughput(Throughput::Elements(points.len() as u64));
    group.bench_function("solve_all_six_polished", |b| {
        b.iter(|| {
            for &(l1, l2) in &points {
                black_box(fk::solve(&d, black_box(l1), black_box(l2)));
            }
        })
    });
    group.bench_function("solve_many_in_lanes", |b| {
        b.iter(|| black_box(fk_lanes::solve_many(&d, black_box(&points))))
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
criterion_main!(benches, lanes);

/// The parts of the four-lane forward kinematics against their scalar versions: the cubic's
/// roots and `atan2` (on x86-64 with AVX2, as `fk_lanes` runs them).
fn lane_parts(c: &mut Criterion) {
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx2") {
        use rprpr::model::lanes::{Complex, Real, WIDTH};
        use rprpr::model::{atan2, cubic, cubic_lanes};
        #[target_feature(enable = "avx2")]
        fn roots_in_lanes(c: [Real; 4]) -> [Complex; 3] {
            cubic_lanes::roots(c)
        }
        #[target_feature(enable = "avx2")]
        fn atan2_in_lanes(y: [f64; WIDTH], x: [f64; WIDTH]) -> [f64; WIDTH] {
            atan2::atan2_each(y, x)
        }
        let d = Design::default();
        let coefficients: Vec<[f64; 4]> = spread(4096)
            .iter()
            .map(|&(l1, l2)| d.elimination(l1, l2).cubic())
            .collect();
        let angles: Vec<(f64, f64)> = (0..4096)
            .map(|i| ((f64::from(i) * 0.37).sin(), (f64::from(i) * 0.91).cos()))
            .collect();
        let mut group = c.benchmark_group("lanes");
        group.throughput(Throughput::Elements(4096));
        group.bench_function("cubic_roots_one_at_a_time", |b| {
            b.iter(|| {
                for c in &coefficients {
                    black_box(cubic::roots(black_box(*c)));
                }
            })
        });
        group.bench_function("cubic_roots_in_lanes", |b| {
            b.iter(|| {
                for g in coefficients.chunks_exact(WIDTH) {
                    let c = std::array::from_fn(|k| Real(std::array::from_fn(|i| g[i][k])));
                    // SAFETY: the CPU has AVX2, checked above.
                    black_box(unsafe { roots_in_lanes(black_box(c)) });
                }
            })
        });
        group.bench_function("atan2_c_library", |b| {
            b.iter(|| {
                for &(y, x) in &angles {
                    black_box(black_box(y).atan2(x));
                }
            })
        });
        group.bench_function("atan2_in_lanes", |b| {
            b.iter(|| {
                for g in angles.chunks_exact(WIDTH) {
                    let (y, x) = (
                        std::array::from_fn(|i| g[i].0),
                        std::array::from_fn(|i| g[i].1),
                    );
                    // SAFETY: the CPU has AVX2, checked above.
                    black_box(unsafe { atan2_in_lanes(black_box(y), x) });
                }
            })
        });
        group.finish();
    }
}
criterion_group!(lanes, lane_parts);
