//! A singular change of assembly mode by dynamics (the paper's Fig. 8): the PD reference runs
//! to the singularity curve and back, and inertia carries the robot into another mode.
//!
//! `cargo run --release --example singular_transition`

use rprpr::model::dynamics::State;
use rprpr::scene::presets::preset;

fn main() {
    let scene = preset("singular-transition").expect("the preset exists");
    let start = scene.start_state().expect("the preset starts inside R4");
    let samples = scene.simulate(start).expect("the preset simulates");
    let last = samples[samples.len() - 1];
    println!("start: y = {:.4}, phi = {:.4}", start.y, start.phi);
    println!(
        "end:   y = {:.4}, phi = {:.4} at l = ({:.4}, {:.4})",
        last.y, last.phi, last.l1, last.l2
    );
    let end = State {
        y: last.y,
        phi: last.phi,
        y_dot: last.y_dot,
        phi_dot: last.phi_dot,
    };
    println!(
        "assembly mode changed: {}",
        scene.mode_changed(&end).expect("valid scene")
    );
}
