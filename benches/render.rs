//! Speed of offscreen frames on the best adapter (lavapipe where there is no GPU): the time
//! plots of a long simulation, whose 60 000 samples are decimated before they are drawn. Run
//! with `cargo bench --bench render`. The whole window's frames are timed by
//! `rprpr render --state ... --json`.
//!
//! This was once a bound in `tests/it/render_robot.rs` (under 2 s); a test's wall-clock time
//! depends on the machine and its load, so the figure lives here.

use criterion::{Criterion, criterion_group, criterion_main};
use rprpr::render::{BackendPreference, Frame, Layout, OffscreenRenderer, Panel};
use std::hint::black_box;

/// The singular-transition preset's frame at t = 1 s with its samples repeated 200 times: 60 000
/// samples, 10 minutes at 100 Hz.
fn long_plots_frame() -> Frame {
    let scene = rprpr::scene::presets::preset("singular-transition").unwrap();
    let start = scene.start_state().unwrap();
    let [l1, l2] = scene.start_joints().unwrap();
    let mut frame = Frame::at_joints(scene.design, l1, l2);
    let base = scene.simulate(start).unwrap();
    let mut long = Vec::with_capacity(60_000);
    for k in 0..200 {
        for s in &base[..300] {
            let mut s = *s;
            s.t += 3.0 * f64::from(k);
            long.push(s);
        }
    }
    frame.samples = long;
    frame.time = Some(1.0);
    frame
}

fn plots(c: &mut Criterion) {
    let mut r = OffscreenRenderer::new(BackendPreference::from_env().unwrap_or_default())
        .expect("a GPU adapter (apt-get install mesa-vulkan-drivers libvulkan1)");
    let frame = long_plots_frame();
    let layout = Layout::single(Panel::Plots, 800, 500);
    // Shaders compile at the first draw: warm up before timing.
    r.render(&frame, &layout).unwrap();
    let mut group = c.benchmark_group("render");
    group.sample_size(10);
    group.bench_function("plots_60000_samples_800x500", |b| {
        b.iter(|| black_box(r.render(black_box(&frame), &layout).unwrap()))
    });
    group.finish();
}

criterion_group!(benches, plots);
criterion_main!(benches);
