//! Speed of offscreen frames on the best adapter (lavapipe where there is no GPU): the time
//! plots of a long simulation, whose 60 000 samples are decimated before they are drawn. Run
//! with `cargo bench --bench render`. The whole window's frames are timed by
//! `rprpr render --state ... --json`.
//!
//! This was once a bound in `tests/it/render_robot.rs` (under 2 s); a test's wall-clock time
//! depends on the machine and its load, so the figure lives here.

use criterion::{Criterion, criterion_group, criterion_main};
use rprpr::render::{BackendPreference, Layout, OffscreenRenderer, Panel};
use std::hint::black_box;

/// The frame the test `render_robot::many_samples_are_decimated_and_still_drawn` draws.
#[allow(dead_code)]
#[path = "../tests/it/common/frames.rs"]
mod frames;

fn plots(c: &mut Criterion) {
    let mut r = OffscreenRenderer::new(BackendPreference::from_env().unwrap_or_default())
        .expect("a GPU adapter (apt-get install mesa-vulkan-drivers libvulkan1)");
    let frame = frames::long_plots_frame();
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
