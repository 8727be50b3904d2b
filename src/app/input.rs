//! Pointer input on the views: presses, drags, releases and scrolling, in target pixels,
//! turned into actions on the [`AppState`]. The window feeds it from winit (through egui, which
//! says when the pointer is over the controls); tests feed it synthetic positions.

use super::picking;
use super::state::{AppState, Tab};
use crate::render::{Layout, Panel, phi, robot};
use egui::CursorIcon;

/// Radius, in points, within which a click picks a solution marker.
const PICK_RADIUS: f32 = 14.0;

/// What a drag in progress is doing.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Drag {
    /// Moving the joint point in joint space.
    Joints,
    /// Moving the pose in task space.
    Pose,
    /// Orbiting the phi cylinder's camera from the last pointer position.
    Orbit([f32; 2]),
    /// Moving base joint A1 (0) or A2 (1) along the base.
    Base(usize),
    /// Moving the design (a1, a2) in the design map.
    Design,
}

/// The state of the pointer between events.
#[derive(Debug, Default, Clone)]
pub struct Pointer {
    drag: Option<Drag>,
}

impl Pointer {
    /// Whether a drag is in progress.
    pub fn is_dragging(&self) -> bool {
        self.drag.is_some()
    }

    /// A button press at `pos`.
    pub fn press(&mut self, state: &mut AppState, layout: &Layout, pos: [f32; 2]) {
        let Some((panel, rect)) = picking::panel_at(layout, pos) else {
            return;
        };
        let ppp = layout.pixels_per_point;
        let frame = state.frame();
        match panel {
            Panel::Joint => {
                let m = picking::joint_mapping(&frame, rect, ppp);
                if !picking::in_plot(&m, pos) {
                    return;
                }
                let [l1, l2] = picking::to_data(&m, pos);
                if state.tab == Tab::Control {
                    state.set_reference(l1, l2);
                } else {
                    state.checkpoint();
                    state.drag_joints(l1, l2);
                    self.drag = Some(Drag::Joints);
                }
            }
            Panel::Task => {
                let m = picking::task_mapping(&frame, rect, ppp);
                if !picking::in_plot(&m, pos) {
                    return;
                }
                let [phi, y] = picking::to_data(&m, pos);
                state.checkpoint();
                state.set_pose(y, phi);
                self.drag = Some(Drag::Pose);
            }
            Panel::YPlane => {
                let m = picking::y_plane_mapping(&frame, rect, ppp);
                if let Some(k) = picking::solution_in_y_plane(&frame, &m, pos, PICK_RADIUS * ppp) {
                    state.select(k);
                }
            }
            Panel::Phi => {
                // A click on a sphere shows that solution; anywhere else starts an orbit.
                let scene = phi::scene_rect(rect, ppp);
                let markers = frame.solutions.iter().map(|s| {
                    phi::project_solution(&frame.camera, scene, s).unwrap_or([f32::INFINITY; 2])
                });
                match picking::nearest_marker(pos, PICK_RADIUS * ppp, markers) {
                    Some(k) => state.select(k),
                    None => self.drag = Some(Drag::Orbit(pos)),
                }
            }
            Panel::Robot => {
                let joints = robot::base_joint_positions(&frame, rect, ppp);
                if let Some(which) =
                    picking::nearest_marker(pos, PICK_RADIUS * ppp, joints.into_iter())
                {
                    state.checkpoint();
                    self.drag = Some(Drag::Base(which));
                }
            }
            Panel::DesignMap => {
                if let Some(d) = picking::design_in_map(&frame, rect, ppp, pos, true) {
                    state.checkpoint();
                    state.set_design(d);
                    self.drag = Some(Drag::Design);
                }
            }
            Panel::Controls | Panel::Plots => {}
        }
    }

    /// The pointer moved to `pos` (with or without a button held).
    pub fn moved(&mut self, state: &mut AppState, layout: &Layout, pos: [f32; 2]) {
        let Some(drag) = self.drag else {
            return;
        };
        let ppp = layout.pixels_per_point;
        let frame = state.frame();
        match drag {
            Drag::Joints => {
                if let Some(rect) = layout.rect_of(Panel::Joint) {
                    let [l1, l2] =
                        picking::to_data(&picking::joint_mapping(&frame, rect, ppp), pos);
                    state.drag_joints(l1, l2);
                }
            }
            Drag::Pose => {
                if let Some(rect) = layout.rect_of(Panel::Task) {
                    let [phi, y] = picking::to_data(&picking::task_mapping(&frame, rect, ppp), pos);
                    state.set_pose(y, phi.clamp(-std::f64::consts::PI, std::f64::consts::PI));
                }
            }
            Drag::Base(which) => {
                if let Some(rect) = layout.rect_of(Panel::Robot) {
                    let [x, _] = robot::pixel_to_world(&frame, rect, ppp, pos);
                    state.drag_base_joint(which, x);
                }
            }
            Drag::Design => {
                if let Some(rect) = layout.rect_of(Panel::DesignMap)
                    && let Some(d) = picking::design_in_map(&frame, rect, ppp, pos, false)
                {
                    state.set_design(d);
                }
            }
            Drag::Orbit(last) => {
                let (dx, dy) = (pos[0] - last[0], pos[1] - last[1]);
                let speed = 0.01 / ppp.max(0.1);
                state.take_camera();
                state.camera.orbit(-dx * speed, dy * speed);
                self.drag = Some(Drag::Orbit(pos));
                state.mark_changed();
            }
        }
    }

    /// The mouse cursor over the views at `pos`: what a press there would do (a hand over the
    /// draggable joint point and base joints, a crosshair where a click sets joints, a pose or
    /// a design, a pointing hand over a solution marker, arrows over the orbitable cylinder), or
    /// what the drag in progress does. `None` where a press does nothing.
    pub fn cursor(&self, state: &AppState, layout: &Layout, pos: [f32; 2]) -> Option<CursorIcon> {
        if let Some(drag) = self.drag {
            return Some(match drag {
                Drag::Orbit(_) => CursorIcon::AllScroll,
                Drag::Base(_) => CursorIcon::ResizeHorizontal,
                Drag::Joints | Drag::Pose | Drag::Design => CursorIcon::Grabbing,
            });
        }
        let (panel, rect) = picking::panel_at(layout, pos)?;
        let ppp = layout.pixels_per_point;
        let radius = PICK_RADIUS * ppp;
        let frame = state.frame();
        match panel {
            Panel::Joint => {
                let m = picking::joint_mapping(&frame, rect, ppp);
                if !picking::in_plot(&m, pos) {
                    return None;
                }
                let [l1, l2] = state.joints();
                let near = picking::nearest_marker(pos, radius, std::iter::once(m.to_px(l1, l2)));
                Some(match (state.tab, near) {
                    (Tab::Control, _) => CursorIcon::Crosshair,
                    (_, Some(_)) => CursorIcon::Grab,
                    (_, None) => CursorIcon::Crosshair,
                })
            }
            Panel::Task => {
                let m = picking::task_mapping(&frame, rect, ppp);
                picking::in_plot(&m, pos).then_some(CursorIcon::Crosshair)
            }
            Panel::YPlane => {
                let m = picking::y_plane_mapping(&frame, rect, ppp);
                picking::solution_in_y_plane(&frame, &m, pos, radius)
                    .map(|_| CursorIcon::PointingHand)
            }
            Panel::Phi => {
                let scene = phi::scene_rect(rect, ppp);
                let markers = frame.solutions.iter().map(|s| {
                    phi::project_solution(&frame.camera, scene, s).unwrap_or([f32::INFINITY; 2])
                });
                Some(match picking::nearest_marker(pos, radius, markers) {
                    Some(_) => CursorIcon::PointingHand,
                    None => CursorIcon::Move,
                })
            }
            Panel::Robot => {
                let joints = robot::base_joint_positions(&frame, rect, ppp);
                picking::nearest_marker(pos, radius, joints.into_iter())
                    .map(|_| CursorIcon::ResizeHorizontal)
            }
            Panel::DesignMap => {
                picking::design_in_map(&frame, rect, ppp, pos, true).map(|_| CursorIcon::Crosshair)
            }
            Panel::Controls | Panel::Plots => None,
        }
    }

    /// The button was released.
    pub fn release(&mut self) {
        self.drag = None;
    }

    /// Scrolling by `lines` (positive = away from the user) at `pos`: zooms the view under it.
    pub fn scroll(&mut self, state: &mut AppState, layout: &Layout, pos: [f32; 2], lines: f32) {
        let Some((panel, rect)) = picking::panel_at(layout, pos) else {
            return;
        };
        let factor = 0.9_f64.powf(f64::from(lines));
        match panel {
            Panel::Joint => {
                let m = picking::joint_mapping(&state.frame(), rect, layout.pixels_per_point);
                if picking::in_plot(&m, pos) {
                    state.zoom_joint_view(factor, picking::to_data(&m, pos));
                }
            }
            Panel::Phi => {
                state.take_camera();
                state.camera.zoom_by(1.0 / factor as f32);
                state.mark_changed();
            }
            _ => {}
        }
    }
}
