//! From a pointer position in the window to what it points at: which panel, and where in that
//! panel's data plane, using the same plot areas and ranges the views draw with.

use crate::render::axes::Mapping;
use crate::render::{Frame, Layout, Panel, Rect, design_map, joint, task, yplane};

/// The panel under `pos` (target pixels) and its rectangle.
pub fn panel_at(layout: &Layout, pos: [f32; 2]) -> Option<(Panel, Rect)> {
    layout
        .panels
        .iter()
        .find(|(_, r)| r.contains(pos))
        .map(|(p, r)| (*p, *r))
}

/// Data coordinates of a pixel under `mapping` (the inverse of [`Mapping::to_px`]).
pub fn to_data(mapping: &Mapping, pos: [f32; 2]) -> [f64; 2] {
    mapping.to_data(pos)
}

/// The joint view's mapping for a panel rectangle ([`joint::mapping`], the one it draws with).
pub fn joint_mapping(frame: &Frame, panel: Rect, ppp: f32) -> Mapping {
    joint::mapping(frame, panel, ppp)
}

/// The task view's mapping ([`task::mapping`]: phi horizontal over `[-pi, pi]`, y vertical).
pub fn task_mapping(frame: &Frame, panel: Rect, ppp: f32) -> Mapping {
    task::mapping(frame, panel, ppp)
}

/// The complex y plane's mapping ([`yplane::mapping`]).
pub fn y_plane_mapping(frame: &Frame, panel: Rect, ppp: f32) -> Mapping {
    yplane::mapping(frame, panel, ppp)
}

/// The design map's mapping ([`design_map::mapping`]).
pub fn design_map_mapping(frame: &Frame, panel: Rect, ppp: f32) -> Mapping {
    design_map::mapping(frame, panel, ppp)
}

/// Whether `pos` lies in the plot area (not the margins) of `mapping`.
pub fn in_plot(mapping: &Mapping, pos: [f32; 2]) -> bool {
    mapping.rect.contains(pos)
}

/// The solution whose marker in the y plane is nearest `pos`, within `radius` pixels.
pub fn solution_in_y_plane(
    frame: &Frame,
    mapping: &Mapping,
    pos: [f32; 2],
    radius: f32,
) -> Option<usize> {
    nearest_marker(
        pos,
        radius,
        frame
            .solutions
            .iter()
            .map(|s| mapping.to_px(s.y.re, s.y.im)),
    )
}

/// Index of the marker nearest `pos` within `radius` pixels.
pub fn nearest_marker(
    pos: [f32; 2],
    radius: f32,
    markers: impl Iterator<Item = [f32; 2]>,
) -> Option<usize> {
    markers
        .enumerate()
        .map(|(i, m)| (i, (m[0] - pos[0]).hypot(m[1] - pos[1])))
        .filter(|&(_, d)| d <= radius)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(i, _)| i)
}

/// The design a pointer at `pos` picks in the design map at `panel`: the frame's `b1, b2` with
/// `(a1, a2)` under the pointer, clamped into the plot; `None` outside the plot when `start`
/// (a press must land on the map; a drag may leave it), or where `a1 = a2`.
pub fn design_in_map(
    frame: &Frame,
    panel: Rect,
    ppp: f32,
    pos: [f32; 2],
    start: bool,
) -> Option<crate::model::Design> {
    let m = design_map_mapping(frame, panel, ppp);
    if start && !in_plot(&m, pos) {
        return None;
    }
    let r = m.rect;
    let pos = [pos[0].clamp(r.x, r.right()), pos[1].clamp(r.y, r.bottom())];
    let [a1, a2] = to_data(&m, pos);
    crate::model::Design::new(a1, a2, frame.design.b1, frame.design.b2).ok()
}
