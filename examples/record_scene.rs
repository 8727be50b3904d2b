//! Recording a scene from a program, as `rprpr record` does: a scene (here built in code, with
//! a caption and a camera turn), the application state played at each frame's time, the
//! offscreen renderer, and an animation writer.
//!
//! `cargo run --release --example record_scene -- out.gif` (or `.png`, `.mp4`, `folder/`)

use rprpr::app::AppState;
use rprpr::app::offscreen::{AppRenderer, PanelChoice};
use rprpr::record::{self, Format};
use rprpr::render::{BackendPreference, Panel};
use rprpr::scene::{CameraKey, Caption, presets::preset};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "loop.gif".to_string());
    let path = std::path::Path::new(&out);

    // Loop u, with a script of our own: one caption and a half turn of the cylinder.
    let mut scene = preset("encircle-lambda-pi")?;
    scene.animation.captions = vec![Caption {
        from: 0.0,
        to: scene.duration,
        text: "Loop u around λπ: watch solutions 1 and 4".into(),
    }];
    scene.animation.camera = vec![
        CameraKey {
            t: 0.0,
            yaw: -0.6,
            pitch: 0.35,
            zoom: 1.0,
        },
        CameraKey {
            t: scene.duration,
            yaw: -0.6 + std::f64::consts::PI,
            pitch: 0.35,
            zoom: 1.0,
        },
    ];

    let mut state = AppState::new(scene.design);
    state.open_scene(&scene)?;
    state.start_scene();

    let (width, height, fps) = (960, 540, 25);
    let choice = PanelChoice::Panels(vec![Panel::Robot, Panel::Joint, Panel::Phi]);
    let frames = record::frame_count(scene.duration, fps);
    let mut renderer = AppRenderer::new(BackendPreference::from_env().unwrap_or_default())?;
    let mut sink = record::open(path, Format::for_path(path)?, width, height, fps, frames)?;
    let mut pixels = Vec::new();
    for k in 0..frames {
        // The state at a time does not depend on how it was reached: frame k here is
        // `rprpr render --frame k` of the same scene.
        state.advance_to(record::frame_time(k, fps));
        renderer.render_choice_into(&mut state, &choice, width, height, &mut pixels)?;
        sink.push(&pixels)?;
    }
    let summary = sink.finish()?;
    println!(
        "wrote {}: {} frames, {} bytes",
        summary.path.display(),
        summary.frames,
        summary.bytes
    );
    Ok(())
}
