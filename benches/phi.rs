//! Speed of the φ cylinder at 1920 x 1080 on the best adapter (lavapipe where there is no GPU),
//! in the four cases the window meets: the whole scene redrawn (the camera orbits a little each
//! frame, as while dragging), only the solutions' layer redrawn (the joint point moves), nothing
//! redrawn (the same frame again), and a frame that is only cleared, the floor under the others.
//! Run with `cargo bench --bench phi`.
//!
//! This was once an ignored test in `tests/it/render_phi.rs` that printed its medians; a
//! timing depends on the machine and its load, so it lives here, where criterion repeats it.

use criterion::{Criterion, criterion_group, criterion_main};
use rprpr::model::PAPER_DESIGN;
use rprpr::model::tracking::Tracker;
use rprpr::render::{BackendPreference, Frame, Layout, OffscreenRenderer, Panel};
use std::hint::black_box;

const W: u32 = 1920;
const H: u32 = 1080;

fn phi_1080p(c: &mut Criterion) {
    let mut r = OffscreenRenderer::new(BackendPreference::from_env().unwrap_or_default())
        .expect("a GPU adapter (apt-get install mesa-vulkan-drivers libvulkan1)");
    let layout = Layout::single(Panel::Phi, W, H);
    let mut tracker = Tracker::new(PAPER_DESIGN, 1.0, 0.3);
    let mut frame = Frame::with_solutions(PAPER_DESIGN, tracker.joints(), *tracker.solutions());
    let mut out = Vec::new();
    // Shaders compile at the first draw: warm up before timing.
    r.render_into(&frame, &layout, &mut out).unwrap();
    eprintln!("phi cylinder benches on {}", r.gpu.describe());

    let mut group = c.benchmark_group("phi_1920x1080");
    group.sample_size(20);
    group.bench_function("camera_orbiting", |b| {
        b.iter(|| {
            frame.camera.orbit(0.01, 0.0);
            r.render_into(black_box(&frame), &layout, &mut out).unwrap();
        })
    });
    group.bench_function("joint_point_moving", |b| {
        // Back and forth along l1, so that the point stays inside the same region however many
        // iterations criterion asks for.
        let mut step = 0.002;
        b.iter(|| {
            let [l1, l2] = tracker.joints();
            if !(0.9..=1.1).contains(&(l1 + step)) {
                step = -step;
            }
            tracker.move_to(l1 + step, l2);
            frame.joints = tracker.joints();
            frame.solutions = *tracker.solutions();
            r.render_into(black_box(&frame), &layout, &mut out).unwrap();
        })
    });
    group.bench_function("unchanged", |b| {
        b.iter(|| r.render_into(black_box(&frame), &layout, &mut out).unwrap())
    });
    group.bench_function("clear_only", |b| {
        b.iter(|| r.clear_only_into(W, H, &mut out).unwrap())
    });
    group.finish();
}

criterion_group!(benches, phi_1080p);
criterion_main!(benches);
