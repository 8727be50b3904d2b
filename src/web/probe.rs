//! What the browser tests (`web/tests/`) and `scripts/web-bench` ask the page's own module
//! through the DevTools protocol: where the window lays out its panels for a preset, what the
//! tracker makes of a drag through given pixels, and how fast forward kinematics runs in
//! WebAssembly. Nothing here touches the running window: each call opens the preset afresh,
//! as the native window's tests replay their input on an [`AppState`] of their own.

use crate::app::{AppState, frame, picking};
use crate::model::{Design, fk, fk_lanes};
use crate::render::Panel;
use serde_json::{Value, json};
use wasm_bindgen::prelude::wasm_bindgen;

/// The most pixels [`probe_replay`] takes (a drag of a few thousand steps is plenty).
const MAX_PIXELS: usize = 100_000;

/// The preset `name` opened as the page opens it.
fn opened(name: &str) -> Result<AppState, String> {
    let scene = crate::scene::presets::preset(name).map_err(|e| e.to_string())?;
    let mut state = AppState::new(Design::default());
    state
        .open_scene(&scene)
        .map_err(|e| format!("the preset {name} cannot be opened: {e}"))?;
    Ok(state)
}

fn rect(r: crate::render::Rect) -> Value {
    json!([r.x, r.y, r.w, r.h])
}

fn answer(result: Result<Value, String>) -> String {
    result.unwrap_or_else(|e| json!({ "error": e })).to_string()
}

/// The window's layout for the preset `name` on a `width` x `height` canvas (device pixels)
/// whose display scale is `scale`, as JSON: `{"panels": {"robot": [x, y, w, h], ...},
/// "joint": {"rect": [x, y, w, h], "range": [l1_min, l1_max, l2_min, l2_max]}, "joints":
/// [l1, l2], "path": [[l1, l2], ...]}` (the path is the preset's own), or `{"error": ...}`.
#[wasm_bindgen]
pub fn probe_layout(name: &str, width: u32, height: u32, scale: f32) -> String {
    answer(layout_of(name, width, height, scale))
}

fn layout_of(name: &str, width: u32, height: u32, scale: f32) -> Result<Value, String> {
    let state = opened(name)?;
    let layout = frame::layout_scaled(&state, width, height, scale);
    let panels: serde_json::Map<String, Value> = layout
        .panels
        .iter()
        .map(|(p, r)| (p.name().to_string(), rect(*r)))
        .collect();
    let joint_rect = layout
        .rect_of(Panel::Joint)
        .ok_or("this preset's window has no joint view")?;
    let m = picking::joint_mapping(&state.frame(), joint_rect, layout.pixels_per_point);
    let path = crate::scene::presets::preset(name)
        .map_err(|e| e.to_string())?
        .path();
    Ok(json!({
        "panels": panels,
        "joint": {
            "rect": rect(m.rect),
            "range": [m.range.x_min, m.range.x_max, m.range.y_min, m.range.y_max],
        },
        "joints": state.joints(),
        "path": path,
    }))
}

/// Replays a drag of the joint point through `pixels` (JSON `[[x, y], ...]`, device pixels
/// of a `width` x `height` canvas at scale 1) on the preset `name`, as the window handles the
/// same pointer positions, and returns JSON: the joints at the end, the shown solution's
/// `(y, phi)` at the start and at the end, and the state as a scene file (`scene`, the TOML of
/// Ctrl S), or `{"error": ...}`.
#[wasm_bindgen]
pub fn probe_replay(name: &str, width: u32, height: u32, pixels: &str) -> String {
    answer(replay(name, width, height, pixels))
}

fn replay(name: &str, width: u32, height: u32, pixels: &str) -> Result<Value, String> {
    let pixels: Vec<[f32; 2]> = serde_json::from_str(pixels)
        .map_err(|e| format!("the pixels must be a JSON list of [x, y] pairs: {e}"))?;
    if pixels.len() > MAX_PIXELS {
        return Err(format!(
            "{} pixels is more than the {MAX_PIXELS} a replay takes",
            pixels.len()
        ));
    }
    let mut state = opened(name)?;
    let layout = frame::layout(&state, width, height);
    let joint_rect = layout
        .rect_of(Panel::Joint)
        .ok_or("this preset's window has no joint view")?;
    let m = picking::joint_mapping(&state.frame(), joint_rect, layout.pixels_per_point);
    let pose = |s: &AppState| {
        let shown = s.solutions()[s.selected()];
        [shown.y.re, shown.phi.re]
    };
    let start = pose(&state);
    for &p in &pixels {
        let [l1, l2] = picking::to_data(&m, p);
        state.drag_joints(l1, l2);
    }
    let scene = state.to_scene()?;
    Ok(json!({
        "joints": state.joints(),
        "start": start,
        "shown": pose(&state),
        "selected": state.selected() + 1,
        "scene": crate::scene::to_toml(&scene),
    }))
}

/// Times forward kinematics on the page's thread, as `benches/model.rs` does natively (its
/// `fk/solve_all_six_polished` and `fk/solve_many_in_lanes`): `rounds` passes over the same
/// 4096 joint points, each way. Returns JSON `{"points", "rounds", "solve_ns", "lanes_ns"}`
/// (nanoseconds per joint point, the median over the rounds).
#[wasm_bindgen]
pub fn probe_fk_speed(rounds: u32) -> String {
    let rounds = rounds.clamp(1, 1000) as usize;
    let design = Design::default();
    let points = crate::model::stress::spread(4096);
    let per_point = |mut times: Vec<f64>| {
        times.sort_by(f64::total_cmp);
        times[times.len() / 2] * 1e9 / points.len() as f64
    };
    let mut solve = Vec::with_capacity(rounds);
    let mut lanes = Vec::with_capacity(rounds);
    for _ in 0..rounds {
        let t = web_time::Instant::now();
        for &(l1, l2) in &points {
            std::hint::black_box(fk::solve(&design, std::hint::black_box(l1), l2));
        }
        solve.push(t.elapsed().as_secs_f64());
        let t = web_time::Instant::now();
        std::hint::black_box(fk_lanes::solve_many(&design, std::hint::black_box(&points)));
        lanes.push(t.elapsed().as_secs_f64());
    }
    json!({
        "points": points.len(),
        "rounds": rounds,
        "solve_ns": per_point(solve),
        "lanes_ns": per_point(lanes),
    })
    .to_string()
}
