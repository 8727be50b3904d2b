//! What the window's pointer input does to a preset, replayed on a state of the example's own:
//! the same mappings and state calls the window makes (as the native window's tests replay
//! their input), so that a test that sends the same pointer events to another front end (the
//! web page, `web/tests/test_pointer.py`) knows what it must end in.
//!
//! ```text
//! cargo run --release --example pointer_expectations -- PRESET WIDTHxHEIGHT
//! ```
//!
//! Prints one JSON document, every position in window pixels at scale factor 1:
//! - `task_click`: a point of the task space and the joints inverse kinematics gives for it;
//! - `y_click`: the marker of a real solution that stands apart in the y plane (not the shown
//!   one) and its pose;
//! - `a1_drag`: a drag of base joint A1 to the right, the `a1` it ends with (`was` before)
//!   and the `a2` it leaves alone;
//! - `wheel`: a point of the joint view and the joint range after 1 to 6 zoom steps in there;
//! - `orbit`: a drag across the φ cylinder's panel and the camera's yaw and pitch after it;
//! - `sphere_click`: the sphere of a real solution that stands apart on the φ cylinder (not
//!   the shown one) and its pose;
//! - `map_click`: with the design map shown in the task space's place, a point beside the
//!   design's marker and the design `[a1, a2, b1, b2]` a click there sets.

#[path = "../tests/it/common/picks.rs"]
mod picks;

use rprpr::app::{AppState, frame, picking};
use rprpr::model::ik;
use rprpr::render::{Panel, robot};
use serde_json::json;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [preset, size] = args.as_slice() else {
        eprintln!("usage: pointer_expectations PRESET WIDTHxHEIGHT");
        return ExitCode::from(2);
    };
    let Some((w, h)) = size
        .split_once('x')
        .and_then(|(w, h)| Some((w.parse::<u32>().ok()?, h.parse::<u32>().ok()?)))
    else {
        eprintln!("pointer_expectations: the size '{size}' is not WIDTHxHEIGHT, e.g. 1280x800");
        return ExitCode::from(2);
    };
    match expectations(preset, w, h) {
        Ok(doc) => {
            println!("{doc}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("pointer_expectations: {e}");
            ExitCode::from(1)
        }
    }
}

fn opened(preset: &str) -> Result<AppState, String> {
    let scene = rprpr::scene::presets::preset(preset).map_err(|e| e.to_string())?;
    let mut state = AppState::default();
    state.open_scene(&scene).map_err(|e| e.to_string())?;
    Ok(state)
}

fn whole(p: [f32; 2]) -> [f32; 2] {
    [p[0].round(), p[1].round()]
}

fn expectations(preset: &str, w: u32, h: u32) -> Result<serde_json::Value, String> {
    let state = opened(preset)?;
    let l = frame::layout(&state, w, h);
    let ppp = l.pixels_per_point;
    let rect = |panel| {
        l.rect_of(panel)
            .ok_or(format!("no {panel:?} view at this size"))
    };
    let frame = state.frame();

    // A click in the task space: the joints of its pose (tests/it/window_input.rs).
    let m = picking::task_mapping(&frame, rect(Panel::Task)?, ppp);
    let at = whole([m.rect.x + 0.3 * m.rect.w, m.rect.y + 0.4 * m.rect.h]);
    let [phi, y] = picking::to_data(&m, at);
    let (l1, l2) = ik::inverse(&state.design(), y, phi);
    let task_click = json!({ "at": at, "pose": [y, phi], "joints": [l1, l2] });

    // A real solution's marker in the y plane, apart from the others and not the shown one.
    let m = picking::y_plane_mapping(&frame, rect(Panel::YPlane)?, ppp);
    let markers = picks::y_plane_points(&frame, &m);
    let k = picks::standing_apart(&state, &markers, m.rect)
        .next()
        .ok_or("no real solution stands apart in the y plane")?;
    let s = frame.solutions[k];
    let y_click = json!({ "at": whole(markers[k]), "solution": k + 1, "pose": [s.y.re, s.phi.re] });

    // A1 dragged 32 pixels to the right, each move mapped with the view as then drawn.
    let robot_rect = rect(Panel::Robot)?;
    let [a1, _] = robot::base_joint_positions(&frame, robot_rect, ppp);
    let from = whole(a1);
    let path: Vec<[f32; 2]> = (1..=8)
        .map(|i| [from[0] + 4.0 * i as f32, from[1]])
        .collect();
    let mut dragged = opened(preset)?;
    for &p in &path {
        let [x_world, _] = robot::pixel_to_world(&dragged.frame(), robot_rect, ppp, p);
        dragged.drag_base_joint(0, x_world);
    }
    let a1_drag = json!({
        "from": from, "path": path, "a1": dragged.design().a1, "was": state.design().a1,
        "a2": state.design().a2,
    });

    // Zoom steps of 10 % about the data point under the pointer in the joint view.
    let joint_rect = rect(Panel::Joint)?;
    let jm = picking::joint_mapping(&frame, joint_rect, ppp);
    let at = whole([jm.rect.x + 0.3 * jm.rect.w, jm.rect.y + 0.6 * jm.rect.h]);
    let mut zoomed = opened(preset)?;
    let mut ranges = Vec::new();
    for _ in 0..6 {
        let m = picking::joint_mapping(&zoomed.frame(), joint_rect, ppp);
        zoomed.zoom_joint_view(0.9, picking::to_data(&m, at));
        let r = zoomed.ranges().joint.range;
        ranges.push([r.x_min, r.x_max, r.y_min, r.y_max]);
    }
    let wheel = json!({ "at": at, "ranges": ranges });

    // An orbit across an empty part of the cylinder's panel.
    let phi_rect = rect(Panel::Phi)?;
    let from = whole([
        phi_rect.x + 0.12 * phi_rect.w,
        phi_rect.y + 0.85 * phi_rect.h,
    ]);
    let path: Vec<[f32; 2]> = (1..=10)
        .map(|i| [from[0] + 6.0 * i as f32, from[1] - 2.0 * i as f32])
        .collect();
    let mut camera = state.camera;
    let mut last = from;
    for &p in &path {
        camera.orbit(-(p[0] - last[0]) * 0.01, (p[1] - last[1]) * 0.01);
        last = p;
    }
    let orbit = json!({ "from": from, "path": path, "yaw": camera.yaw, "pitch": camera.pitch });

    // A real solution's sphere on the cylinder, apart from the others and not the shown one.
    let spheres = picks::sphere_points(&frame, phi_rect, ppp);
    let k = picks::standing_apart(&state, &spheres, phi_rect)
        .next()
        .ok_or("no real solution's sphere stands apart on the cylinder")?;
    let s = frame.solutions[k];
    let sphere_click =
        json!({ "at": whole(spheres[k]), "solution": k + 1, "pose": [s.y.re, s.phi.re] });

    // The design map in the task space's place: a click beside the design's marker.
    let mut mapped = opened(preset)?;
    mapped.show_design_map = true;
    let ml = frame::layout(&mapped, w, h);
    let map_rect = ml
        .rect_of(Panel::DesignMap)
        .ok_or("no design map at this size")?;
    let shown = mapped.frame();
    let m = picking::design_map_mapping(&shown, map_rect, ppp);
    let d = shown.design;
    let marker = m.to_px(d.a1, d.a2);
    let at = whole([marker[0] + 14.0, marker[1] - 10.0]);
    let want = picking::design_in_map(&shown, map_rect, ppp, at, true).ok_or("off the map")?;
    let map_click = json!({
        "at": at, "design": [want.a1, want.a2, want.b1, want.b2], "was": [d.a1, d.a2, d.b1, d.b2],
    });

    Ok(json!({
        "sphere_click": sphere_click,
        "map_click": map_click,
        "task_click": task_click,
        "y_click": y_click,
        "a1_drag": a1_drag,
        "wheel": wheel,
        "orbit": orbit,
    }))
}
