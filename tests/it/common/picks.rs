//! Which solution a test clicks: one a click picks surely, at the point where the view draws
//! it. Shared by the window tests and `examples/pointer_expectations` (the browser tests'
//! expectations), so that both choose alike.

use rprpr::app::AppState;
use rprpr::render::axes::Mapping;
use rprpr::render::{Frame, Rect};

/// Where the y-plane view with the mapping `m` draws each solution of `frame` (window pixels).
pub fn y_plane_points(frame: &Frame, m: &Mapping) -> Vec<[f32; 2]> {
    frame
        .solutions
        .iter()
        .map(|s| m.to_px(s.y.re, s.y.im))
        .collect()
}

/// Where the phi cylinder in the panel `rect` at `ppp` draws each solution of `frame` as a
/// sphere (window pixels; infinitely far for one it does not draw).
pub fn sphere_points(frame: &Frame, rect: Rect, ppp: f32) -> Vec<[f32; 2]> {
    let scene = rprpr::render::phi::scene_rect(rect, ppp);
    frame
        .solutions
        .iter()
        .map(|s| {
            rprpr::render::phi::project_solution(&frame.camera, scene, s)
                .unwrap_or([f32::INFINITY; 2])
        })
        .collect()
}

/// The real solutions other than the shown one whose point (of `points`, one per solution, in
/// window pixels) lies in `rect` and more than 30 pixels from every other solution's point,
/// in the order of their numbers.
pub fn standing_apart<'a>(
    state: &AppState,
    points: &'a [[f32; 2]],
    rect: Rect,
) -> impl Iterator<Item = usize> + 'a {
    let solutions = state.frame().solutions;
    let shown = state.selected();
    (0..6)
        .filter(move |&k| k != shown && solutions[k].real)
        .filter(move |&k| {
            rect.contains(points[k])
                && (0..6).filter(|&j| j != k).all(|j| {
                    (points[j][0] - points[k][0]).hypot(points[j][1] - points[k][1]) > 30.0
                })
        })
}
