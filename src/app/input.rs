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

/// What a press at a position would act on: the one answer that both a press and the hover
/// cursor use, so that the cursor always says what a click there does.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Target {
    /// A point of the joint space's plot, `at = [l1, l2]`; `on_point` when it is on the joint
    /// point itself (which a drag then moves).
    Joints { at: [f64; 2], on_point: bool },
    /// A pose in the task space's plot.
    Pose { y: f64, phi: f64 },
    /// Solution `k`'s marker, in the y plane or on the cylinder.
    Solution(usize),
    /// The cylinder away from its spheres (a drag orbits it).
    Cylinder,
    /// Base joint A1 (0) or A2 (1) in the robot view.
    BaseJoint(usize),
    /// A design in the design map.
    Design(crate::model::Design),
}

/// What the view under `pos` offers a press there, if anything.
fn target_at(state: &AppState, layout: &Layout, pos: [f32; 2]) -> Option<Target> {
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
            let on_point =
                picking::nearest_marker(pos, radius, std::iter::once(m.to_px(l1, l2))).is_some();
            Some(Target::Joints {
                at: picking::to_data(&m, pos),
                on_point,
            })
        }
        Panel::Task => {
            let m = picking::task_mapping(&frame, rect, ppp);
            picking::in_plot(&m, pos).then(|| {
                let [phi, y] = picking::to_data(&m, pos);
                Target::Pose { y, phi }
            })
        }
        Panel::YPlane => {
            let m = picking::y_plane_mapping(&frame, rect, ppp);
            picking::solution_in_y_plane(&frame, &m, pos, radius).map(Target::Solution)
        }
        Panel::Phi => {
            // A sphere shows that solution; anywhere else on the cylinder orbits it.
            let scene = phi::scene_rect(rect, ppp);
            let markers = frame.solutions.iter().map(|s| {
                phi::project_solution(&frame.camera, scene, s).unwrap_or([f32::INFINITY; 2])
            });
            Some(
                picking::nearest_marker(pos, radius, markers)
                    .map_or(Target::Cylinder, Target::Solution),
            )
        }
        Panel::Robot => {
            let joints = robot::base_joint_positions(&frame, rect, ppp);
            picking::nearest_marker(pos, radius, joints.into_iter()).map(Target::BaseJoint)
        }
        Panel::DesignMap => {
            picking::design_in_map(&frame, rect, ppp, pos, true).map(Target::Design)
        }
        Panel::Controls | Panel::Plots => None,
    }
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
        let Some(target) = target_at(state, layout, pos) else {
            return;
        };
        match target {
            Target::Joints { at: [l1, l2], .. } => {
                if state.tab == Tab::Control {
                    state.set_reference(l1, l2);
                } else {
                    state.checkpoint();
                    state.drag_joints(l1, l2);
                    self.drag = Some(Drag::Joints);
                }
            }
            Target::Pose { y, phi } => {
                state.checkpoint();
                state.set_pose(y, phi);
                self.drag = Some(Drag::Pose);
            }
            Target::Solution(k) => state.select(k),
            Target::Cylinder => self.drag = Some(Drag::Orbit(pos)),
            Target::BaseJoint(which) => {
                state.checkpoint();
                self.drag = Some(Drag::Base(which));
            }
            Target::Design(d) => {
                state.checkpoint();
                state.set_design(d);
                self.drag = Some(Drag::Design);
            }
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
        Some(match target_at(state, layout, pos)? {
            Target::Joints { on_point, .. } => match (state.tab, on_point) {
                (Tab::Control, _) | (_, false) => CursorIcon::Crosshair,
                (_, true) => CursorIcon::Grab,
            },
            Target::Pose { .. } | Target::Design(_) => CursorIcon::Crosshair,
            Target::Solution(_) => CursorIcon::PointingHand,
            Target::Cylinder => CursorIcon::Move,
            Target::BaseJoint(_) => CursorIcon::ResizeHorizontal,
        })
    }

    /// The button was released.
    pub fn release(&mut self) {
        self.drag = None;
    }

    /// Two fingers pinching (a [`crate::app::touch::Gesture::Pinch`]): the view under
    /// `start` zooms by `scale` (> 1 zooms in) and pans so that what was under `from` is under
    /// `to`, as the wheel zooms about the cursor: the joint view zooms and pans, the cylinder
    /// zooms. Ends any drag in progress.
    pub fn pinch(
        &mut self,
        state: &mut AppState,
        layout: &Layout,
        start: [f32; 2],
        from: [f32; 2],
        to: [f32; 2],
        scale: f32,
    ) {
        self.drag = None;
        if !(scale.is_finite() && scale > 0.0) {
            return;
        }
        let Some((panel, rect)) = picking::panel_at(layout, start) else {
            return;
        };
        match panel {
            Panel::Joint => {
                let m = picking::joint_mapping(&state.frame(), rect, layout.pixels_per_point);
                if !picking::in_plot(&m, start) {
                    return;
                }
                let (a, b) = (picking::to_data(&m, from), picking::to_data(&m, to));
                // What was under the old centre comes under the new one, then the view
                // zooms about it.
                state.pan_joint_view([a[0] - b[0], a[1] - b[1]]);
                state.zoom_joint_view(1.0 / f64::from(scale), a);
            }
            Panel::Phi => {
                state.take_camera();
                state.camera.zoom_by(scale);
                state.mark_changed();
            }
            _ => {}
        }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::frame;

    fn joint_point_px(state: &AppState, layout: &Layout) -> [f32; 2] {
        let rect = layout.rect_of(Panel::Joint).expect("a joint view");
        let m = picking::joint_mapping(&state.frame(), rect, layout.pixels_per_point);
        let [l1, l2] = state.joints();
        m.to_px(l1, l2)
    }

    fn setup() -> (AppState, Layout, [f32; 2]) {
        let state = AppState::new(crate::model::Design::default());
        let layout = frame::layout_scaled(&state, 1280, 800, 1.0);
        let p = joint_point_px(&state, &layout);
        (state, layout, p)
    }

    #[test]
    fn a_pinch_zooms_the_joint_view_about_the_fingers_centre() {
        let (mut state, layout, p) = setup();
        let c = [p[0] - 30.0, p[1] - 20.0];
        Pointer::default().pinch(&mut state, &layout, c, c, c, 2.0);
        let q = joint_point_px(&state, &layout);
        let expected = [c[0] + 2.0 * (p[0] - c[0]), c[1] + 2.0 * (p[1] - c[1])];
        assert!(
            (q[0] - expected[0]).abs() < 0.5 && (q[1] - expected[1]).abs() < 0.5,
            "{p:?} -> {q:?}, expected {expected:?}"
        );
    }

    #[test]
    fn a_pinch_whose_centre_moves_pans_the_joint_view_with_it() {
        let (mut state, layout, p) = setup();
        let from = [p[0] + 10.0, p[1] + 10.0];
        let to = [from[0] - 40.0, from[1] + 25.0];
        Pointer::default().pinch(&mut state, &layout, from, from, to, 1.0);
        let q = joint_point_px(&state, &layout);
        assert!(
            (q[0] - (p[0] - 40.0)).abs() < 0.5 && (q[1] - (p[1] + 25.0)).abs() < 0.5,
            "{p:?} -> {q:?}"
        );
    }

    #[test]
    fn a_pinch_on_the_cylinder_zooms_its_camera() {
        let (mut state, layout, _) = setup();
        let zoom = state.camera.zoom;
        let phi = layout.rect_of(Panel::Phi).expect("a cylinder view");
        let c = [phi.x + phi.w / 2.0, phi.y + phi.h / 2.0];
        Pointer::default().pinch(&mut state, &layout, c, c, c, 1.5);
        assert!(
            (state.camera.zoom - zoom * 1.5).abs() < 1e-5,
            "{zoom} -> {}",
            state.camera.zoom
        );
    }

    #[test]
    fn a_pinch_outside_the_zoomable_views_or_with_a_bad_scale_changes_nothing() {
        let (mut state, layout, _) = setup();
        let before = state.ranges();
        let camera = state.camera;
        let robot = layout.rect_of(Panel::Robot).expect("a robot view");
        let inside = [robot.x + robot.w / 2.0, robot.y + robot.h / 2.0];
        let mut pointer = Pointer::default();
        pointer.pinch(&mut state, &layout, inside, inside, inside, 2.0);
        for scale in [f32::NAN, 0.0, -1.0, f32::INFINITY] {
            let (_, _, p) = setup();
            pointer.pinch(&mut state, &layout, p, p, p, scale);
        }
        assert_eq!(state.ranges(), before);
        assert_eq!(state.camera, camera);
    }
}
