//! Snapshot tests of the GPU views against PNGs in tests/snapshots/ (perceptual comparison with
//! FLIP; see tests/it/common). Run with UPDATE_SNAPSHOTS=1 to rewrite them after looking at them.

use crate::common;

use common::frames::{pose_frame, simulated_frame};
use common::{FIG7B, PAPER, check_snapshot, renderer};
use rprpr::model::Design;
use rprpr::model::tracking::Tracker;
use rprpr::render::frame::default_joint_point;
use rprpr::render::{Frame, Layout, Panel, Theme};

const W: u32 = 800;
const H: u32 = 500;

/// The paper's design part-way round the loop that encircles lambda_pi (preset
/// `encircle-lambda-pi`): tracked solutions, the trail so far, the reference path and the
/// current reference, solution 2 selected.
fn paper_frame() -> Frame {
    let scene = rprpr::scene::presets::preset("encircle-lambda-pi").expect("preset");
    let path = scene.path();
    let mut tracker = Tracker::new(PAPER, path[0][0], path[0][1]);
    let mut trail = vec![path[0]];
    for p in &path[1..4] {
        // Record the trail densely so it draws as a curve-following polyline.
        let from = tracker.joints();
        for k in 1..=8 {
            let t = f64::from(k) / 8.0;
            let q = [
                from[0] + (p[0] - from[0]) * t,
                from[1] + (p[1] - from[1]) * t,
            ];
            tracker.move_to(q[0], q[1]);
            trail.push(q);
        }
    }
    let mut frame = Frame::with_solutions(PAPER, tracker.joints(), *tracker.solutions());
    frame.trail = trail;
    frame.reference_path = path.clone();
    frame.reference = Some(path[4]);
    frame.selected = 1;
    frame
}

/// The Fig. 7b design at a joint point outside R4, where all six solutions are complex
/// (two near 0, four near ±2.43 rad), solution 3 selected.
fn fig7b_outside_frame() -> Frame {
    let mut frame = Frame::at_joints(FIG7B, 0.6, 1.2);
    frame.selected = 2;
    frame
}

/// A design at its default joint point, solution 1 selected.
fn default_frame(design: Design) -> Frame {
    let [l1, l2] = default_joint_point(&design);
    Frame::at_joints(design, l1, l2)
}

fn snapshot(name: &str, frame: &Frame, panel: Panel) {
    let mut r = renderer();
    let layout = Layout::single(panel, W, H);
    let pixels = r.render(frame, &layout).expect("render");
    check_snapshot(name, W, H, &pixels);
}

#[test]
fn joint_paper() {
    snapshot("joint_paper", &paper_frame(), Panel::Joint);
}

#[test]
fn joint_fig7b() {
    snapshot("joint_fig7b", &default_frame(FIG7B), Panel::Joint);
}

#[test]
fn joint_paper_light() {
    let mut frame = paper_frame();
    frame.theme = Theme::Light;
    snapshot("joint_paper_light", &frame, Panel::Joint);
}

#[test]
fn task_paper() {
    snapshot("task_paper", &paper_frame(), Panel::Task);
}

#[test]
fn task_fig7b() {
    snapshot("task_fig7b", &default_frame(FIG7B), Panel::Task);
}

#[test]
fn phi_paper() {
    let frame = paper_frame();
    assert_eq!(frame.solutions.iter().filter(|s| s.real).count(), 4);
    snapshot("phi_paper", &frame, Panel::Phi);
}

#[test]
fn phi_fig7b_outside_r4() {
    let frame = fig7b_outside_frame();
    assert!(
        frame
            .solutions
            .iter()
            .all(|s| !s.real && s.phi.im.abs() > 0.1)
    );
    snapshot("phi_fig7b", &frame, Panel::Phi);
}

#[test]
fn phi_paper_light() {
    let mut frame = paper_frame();
    frame.theme = Theme::Light;
    snapshot("phi_paper_light", &frame, Panel::Phi);
}

#[test]
fn y_plane_paper() {
    snapshot("y_plane_paper", &paper_frame(), Panel::YPlane);
}

#[test]
fn y_plane_fig7b() {
    snapshot("y_plane_fig7b", &default_frame(FIG7B), Panel::YPlane);
}

#[test]
fn y_plane_fig7b_light() {
    let mut frame = default_frame(FIG7B);
    frame.theme = Theme::Light;
    snapshot("y_plane_fig7b_light", &frame, Panel::YPlane);
}

/// The paper's design (Fig. 1 and 7a) above the base: the pose y = 0.75 m, phi = 0.3 rad, with
/// the other three real assembly modes as ghosts.
#[test]
fn robot_paper() {
    snapshot("robot_paper", &pose_frame(PAPER, 0.75, 0.3), Panel::Robot);
}

/// Fig. 7b's design (a1 < a2) in the pose y = 0.8 m, phi = pi - 0.3 (the actuators apart).
#[test]
fn robot_fig7b() {
    let frame = pose_frame(FIG7B, 0.8, std::f64::consts::PI - 0.3);
    snapshot("robot_fig7b", &frame, Panel::Robot);
}

#[test]
fn robot_fig7b_light() {
    let mut frame = pose_frame(FIG7B, 0.8, std::f64::consts::PI - 0.3);
    frame.theme = Theme::Light;
    snapshot("robot_fig7b_light", &frame, Panel::Robot);
}

/// Outside R4: the base only and the notice that the robot cannot be assembled.
#[test]
fn robot_cannot_be_assembled() {
    let frame = Frame::at_joints(PAPER, 0.3, 1.5);
    assert!(frame.solutions.iter().all(|s| !s.real));
    snapshot("robot_cannot_be_assembled", &frame, Panel::Robot);
}

/// Fig. 8's singular transition (paper design) after 0.6 s.
#[test]
fn plots_singular_transition() {
    snapshot(
        "plots_singular_transition",
        &simulated_frame("singular-transition", 0.6),
        Panel::Plots,
    );
}

#[test]
fn plots_singular_transition_light() {
    let mut frame = simulated_frame("singular-transition", 0.6);
    frame.theme = Theme::Light;
    snapshot("plots_singular_transition_light", &frame, Panel::Plots);
}

/// Fig. 7b's design following the loop around lambda_0 under PD control.
#[test]
fn plots_fig7b() {
    snapshot(
        "plots_fig7b",
        &simulated_frame("design-a1-lt-a2", 4.0),
        Panel::Plots,
    );
}

/// No samples: the empty state.
#[test]
fn plots_empty() {
    snapshot("plots_empty", &default_frame(PAPER), Panel::Plots);
}
