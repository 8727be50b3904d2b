//! Frames the render tests draw: a pose with its solution selected, a preset's simulated
//! dynamics at a time, and the time plots of a long simulation (which `benches/render.rs`
//! times too, including this file by `#[path]`).

use rprpr::model::{Design, ik};
use rprpr::render::Frame;

/// The pose `(y, phi)` of `design`: its joint point, with the solution that is this pose
/// selected.
pub fn pose_frame(design: Design, y: f64, phi: f64) -> Frame {
    let (l1, l2) = ik::inverse(&design, y, phi);
    let mut frame = Frame::at_joints(design, l1, l2);
    frame.selected = frame
        .solutions
        .iter()
        .position(|s| s.real && (s.y.re - y).abs() < 1e-9 && (s.phi.re - phi).abs() < 1e-9)
        .expect("the pose is one of the solutions");
    frame
}

/// A preset's start with its simulated dynamics, the time marker at `time`.
pub fn simulated_frame(preset: &str, time: f64) -> Frame {
    let scene = rprpr::scene::presets::preset(preset).expect("preset");
    let start = scene.start_state().expect("start");
    let [l1, l2] = scene.start_joints().expect("start");
    let mut frame = Frame::at_joints(scene.design, l1, l2);
    frame.samples = scene.simulate(start).unwrap();
    frame.time = Some(time);
    frame
}

/// The singular-transition preset's frame at t = 1 s with the first 3 s of its samples
/// repeated 200 times, each copy 3 s after the one before: 60 000 samples, 10 minutes at
/// 100 Hz.
pub fn long_plots_frame() -> Frame {
    let mut frame = simulated_frame("singular-transition", 1.0);
    let base = std::mem::take(&mut frame.samples);
    let mut long = Vec::with_capacity(60_000);
    for k in 0..200 {
        for s in &base[..300] {
            let mut s = *s;
            s.t += 3.0 * f64::from(k);
            long.push(s);
        }
    }
    frame.samples = long;
    frame
}
