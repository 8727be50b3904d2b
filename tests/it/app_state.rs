//! The application driven without a window: synthetic pointer input on a full-frame layout.

use rprpr::app::input::Pointer;
use rprpr::app::{AppState, Tab, picking};
use rprpr::model::{Design, fk, ik, singular};
use rprpr::render::{Layout, Panel};
use rprpr::scene::presets::preset;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

fn layout() -> Layout {
    Layout::full(1920, 1080, false)
}

/// The pixel where the joint view draws `(l1, l2)`.
fn joint_px(state: &AppState, layout: &Layout, l: [f64; 2]) -> [f32; 2] {
    let m = picking::joint_mapping(
        &state.frame(),
        layout.rect_of(Panel::Joint).unwrap(),
        layout.pixels_per_point,
    );
    m.to_px(l[0], l[1])
}

#[test]
fn dragging_the_joint_point_around_lambda_pi_changes_the_displayed_mode() {
    let layout = layout();
    let mut state = AppState::new(Design::default());
    let lpi = singular::lambda_pi(&state.design());
    let start = [lpi.l1, lpi.l2 - 0.25];
    let mut pointer = Pointer::default();
    let px = joint_px(&state, &layout, start);
    pointer.press(&mut state, &layout, px);
    // Select the real mode nearest phi = pi (one of the two that swap).
    let k = (0..6)
        .filter(|&i| state.solutions()[i].real)
        .min_by(|&a, &b| {
            let d = |i: usize| (PI - state.solutions()[i].phi.re.abs()).abs();
            d(a).total_cmp(&d(b))
        })
        .unwrap();
    state.select(k);
    let before = state.solutions()[k];
    assert!(before.real);
    // Drag once around lambda_pi in 200 pointer moves, then release at the start.
    for step in 1..=200 {
        let a = -FRAC_PI_2 + TAU * step as f64 / 200.0;
        let p = [lpi.l1 + 0.25 * a.cos(), lpi.l2 + 0.25 * a.sin()];
        let px = joint_px(&state, &layout, p);
        pointer.moved(&mut state, &layout, px);
    }
    pointer.release();
    let j = state.joints();
    assert!(
        (j[0] - start[0]).abs() < 2e-3 && (j[1] - start[1]).abs() < 2e-3,
        "back at the start: {j:?}"
    );
    let after = state.solutions()[state.selected()];
    assert!(after.real);
    assert_eq!(
        state.selected(),
        k,
        "the selection follows the tracked solution"
    );
    // Same lengths, another assembly mode: the robot now shows the other real mode near pi.
    assert!(
        (after.phi.re - before.phi.re).abs() > 0.5,
        "before {:?} after {:?}",
        before.phi,
        after.phi
    );
    let (l1, l2) = ik::inverse(&state.design(), after.y.re, after.phi.re);
    assert!((l1 - j[0]).abs() < 1e-9 && (l2 - j[1]).abs() < 1e-9);
    // A loop beside it changes nothing.
    let mut state = AppState::new(Design::default());
    state.drag_joints(1.0, 0.45);
    state.select(k);
    let before = state.solutions()[k];
    for step in 1..=100 {
        let a = FRAC_PI_2 + TAU * step as f64 / 100.0;
        state.drag_joints(1.0 + 0.15 * a.cos(), 0.3 + 0.15 * a.sin());
    }
    assert!((state.solutions()[k].phi.re - before.phi.re).abs() < 1e-6);
}

#[test]
fn clicking_the_task_space_sets_the_joints_by_inverse_kinematics() {
    let layout = layout();
    let mut state = AppState::new(Design::default());
    let rect = layout.rect_of(Panel::Task).unwrap();
    let m = picking::task_mapping(&state.frame(), rect, layout.pixels_per_point);
    let (phi, y) = (0.7, 0.3);
    let mut pointer = Pointer::default();
    pointer.press(&mut state, &layout, m.to_px(phi, y));
    pointer.release();
    let picked = picking::to_data(&m, m.to_px(phi, y));
    let (l1, l2) = ik::inverse(&state.design(), picked[1], picked[0]);
    let j = state.joints();
    assert!((j[0] - l1).abs() < 1e-12 && (j[1] - l2).abs() < 1e-12);
    let s = state.solutions()[state.selected()];
    assert!(s.real);
    assert!((s.y.re - picked[1]).abs() < 1e-6 && (s.phi.re - picked[0]).abs() < 1e-6);
}

#[test]
fn clicking_a_solution_in_the_y_plane_selects_it() {
    let layout = layout();
    let mut state = AppState::new(Design::default());
    let rect = layout.rect_of(Panel::YPlane).unwrap();
    let frame = state.frame();
    let m = picking::y_plane_mapping(&frame, rect, layout.pixels_per_point);
    let target = (0..6)
        .find(|&i| i != state.selected() && state.solutions()[i].real)
        .unwrap();
    let s = state.solutions()[target];
    let mut pointer = Pointer::default();
    pointer.press(&mut state, &layout, m.to_px(s.y.re, s.y.im));
    assert_eq!(state.selected(), target);
    assert!(state.can_undo());
    state.undo();
    assert_ne!(state.selected(), target);
}

#[test]
fn control_tab_click_sets_the_reference_and_the_dynamics_follow() {
    let layout = layout();
    let mut state = AppState::new(Design::default());
    state.tab = Tab::Control;
    state.params.kp = 800.0;
    state.params.kd = 60.0;
    state.params.gravity = 0.0;
    let j0 = state.joints();
    let target = [j0[0] + 0.05, j0[1] + 0.03];
    let mut pointer = Pointer::default();
    let px = joint_px(&state, &layout, target);
    pointer.press(&mut state, &layout, px);
    pointer.release();
    // The click set the reference, not the joints.
    assert_eq!(state.joints(), j0);
    let r = state.reference();
    assert!((r[0] - target[0]).abs() < 2e-3 && (r[1] - target[1]).abs() < 2e-3);
    state.run();
    assert!(state.is_running());
    for _ in 0..180 {
        state.tick(1.0 / 60.0);
    }
    let j = state.joints();
    assert!(
        (j[0] - r[0]).abs() < 1e-3 && (j[1] - r[1]).abs() < 1e-3,
        "{j:?} vs {r:?}"
    );
    assert!(
        state.samples().len() >= 299,
        "samples every 10 ms: {}",
        state.samples().len()
    );
    let frame = state.frame();
    assert_eq!(frame.reference, Some(r));
    assert!(!frame.samples.is_empty());
    state.pause();
    assert!(!state.tick(0.1));
    state.reset();
    assert_eq!(state.joints(), j0);
}

#[test]
fn the_singular_transition_preset_changes_mode_when_run_in_the_app() {
    let mut state = AppState::default();
    state
        .load_scene(&rprpr::scene::presets::preset("singular-transition").unwrap())
        .unwrap();
    state.tab = Tab::Control;
    state.run();
    for _ in 0..(3 * 60) {
        state.tick(1.0 / 60.0);
    }
    assert_eq!(state.mode_changed(), Some(true));
    assert!(state.selected_is_real());
}

#[test]
fn geometry_changes_move_the_quadruple_points_and_undo_restores() {
    let mut state = AppState::default();
    let before = state.frame();
    state.checkpoint();
    state.set_design(Design::new(-1.0, -0.2, 0.6, 0.5).unwrap());
    let after = state.frame();
    assert_ne!(before.design, after.design);
    assert!(singular::lambda_0(&after.design).enclosable);
    // Dragging a base joint onto the other one is refused (a1 = a2).
    let d = state.design();
    state.drag_base_joint(0, d.a2);
    assert_eq!(state.design(), d);
    assert!(state.undo());
    assert_eq!(state.design(), Design::default());
    assert_eq!(state.joints(), before.joints);
}

#[test]
fn outside_r4_nothing_is_real_and_the_state_says_so() {
    let mut state = AppState::default();
    state.drag_joints(0.1, 1.5);
    assert_eq!(fk::solve(&state.design(), 0.1, 1.5).real_count, 0);
    assert_eq!(state.real_count(), 0);
    assert!(!state.selected_is_real());
    // Running the dynamics needs a real pose: refused.
    state.run();
    assert!(!state.is_running());
}

#[test]
fn playing_a_kinematic_preset_walks_its_path() {
    let mut state = AppState::default();
    state
        .load_scene(&rprpr::scene::presets::preset("encircle-lambda-pi").unwrap())
        .unwrap();
    let start = state.solutions()[state.selected()];
    state.play_path();
    assert!(state.is_playing());
    let mut frames = 0;
    while state.is_playing() && frames < 100_000 {
        state.tick(1.0 / 60.0);
        frames += 1;
    }
    let end = state.solutions()[state.selected()];
    // Back at the start of the loop, the displayed mode is another one.
    assert!((end.phi.re - start.phi.re).abs() > 0.5);
}

#[test]
fn dragging_a_base_joint_in_the_robot_view_changes_the_design() {
    let layout = layout();
    let mut state = AppState::default();
    let rect = layout.rect_of(Panel::Robot).unwrap();
    let ppp = layout.pixels_per_point;
    let [a1_px, _] = rprpr::render::robot::base_joint_positions(&state.frame(), rect, ppp);
    let mut pointer = Pointer::default();
    pointer.press(&mut state, &layout, a1_px);
    assert!(pointer.is_dragging());
    let target = [a1_px[0] + 30.0, a1_px[1]];
    // The base joint goes where the pointer is in the drawing as it was shown.
    let expected = rprpr::render::robot::pixel_to_world(&state.frame(), rect, ppp, target)[0];
    pointer.moved(&mut state, &layout, target);
    pointer.release();
    let d = state.design();
    assert!(
        (d.a1 - expected).abs() < 1e-9,
        "a1 = {} expected {expected}",
        d.a1
    );
    assert!(d.a1 > 0.4, "moved right");
    assert_eq!(d.a2, -0.2);
    // The quadruple points moved with it.
    assert!((singular::lambda_pi(&d).l1 - (d.a1 + d.b1)).abs() < 1e-12);
    assert!(state.undo());
    assert_eq!(state.design(), Design::default());
}

#[test]
fn clicking_a_sphere_on_the_phi_cylinder_selects_it_and_dragging_orbits() {
    let layout = layout();
    let mut state = AppState::default();
    let rect = layout.rect_of(Panel::Phi).unwrap();
    let ppp = layout.pixels_per_point;
    let frame = state.frame();
    let scene = rprpr::render::phi::scene_rect(rect, ppp);
    let target = (0..6).find(|&i| i != state.selected()).unwrap();
    let at = rprpr::render::phi::project_solution(&frame.camera, scene, &frame.solutions[target])
        .unwrap();
    let mut pointer = Pointer::default();
    pointer.press(&mut state, &layout, at);
    pointer.release();
    assert_eq!(state.selected(), target);
    // Dragging from an empty corner of the panel orbits the camera.
    let yaw = state.camera.yaw;
    let corner = [scene.x + 3.0, scene.y + 3.0];
    pointer.press(&mut state, &layout, corner);
    assert!(pointer.is_dragging());
    pointer.moved(&mut state, &layout, [corner[0] + 40.0, corner[1]]);
    pointer.release();
    assert!((state.camera.yaw - yaw).abs() > 0.1);
}

/// The state at a scene time does not depend on the steps that reached it: a window's uneven
/// frames, a recording's even ones and one jump give the same solutions, bit for bit (this is
/// what makes a recording's frame N equal `rprpr render --frame N`).
#[test]
fn the_state_at_a_time_does_not_depend_on_how_it_was_reached() {
    for name in ["encircle-lambda-pi", "singular-transition"] {
        let scene = rprpr::scene::presets::preset(name).unwrap();
        let start = || {
            let mut s = AppState::default();
            s.open_scene(&scene).unwrap();
            assert!(s.start_scene(), "{name} does not start");
            s
        };
        for t in [0.37, 2.5, 5.123] {
            let mut jump = start();
            jump.advance_to(t);
            let mut frames = start();
            let mut now = 0.0;
            let mut k = 0u32;
            while now < t {
                // Uneven steps, as a busy window makes them.
                now = (now + [0.013, 0.031, 0.0007, 0.05][(k % 4) as usize]).min(t);
                frames.advance_to(now);
                k += 1;
            }
            let (a, b) = (jump.solutions(), frames.solutions());
            for i in 0..6 {
                assert_eq!(a[i].y, b[i].y, "{name} at {t}: solution {i}");
                assert_eq!(a[i].phi, b[i].phi, "{name} at {t}: solution {i}");
            }
            assert_eq!(jump.selected(), frames.selected(), "{name} at {t}");
            assert_eq!(
                jump.frame().trail,
                frames.frame().trail,
                "{name} at {t}: the trail"
            );
            assert_eq!(jump.caption, frames.caption, "{name} at {t}");
            assert_eq!(jump.camera, frames.camera, "{name} at {t}");
            assert_eq!(
                jump.samples().len(),
                frames.samples().len(),
                "{name} at {t}"
            );
            for (p, q) in jump.samples().iter().zip(frames.samples()) {
                assert_eq!(p.y, q.y);
                assert_eq!(p.phi, q.phi);
            }
        }
    }
}

/// A scene's script drives the captions and the cylinder's camera in time.
#[test]
fn the_scripted_captions_and_camera_follow_the_scene_time() {
    let scene = rprpr::scene::presets::preset("encircle-lambda-pi").unwrap();
    let mut s = AppState::default();
    s.open_scene(&scene).unwrap();
    s.start_scene();
    let first = s.caption.clone().unwrap();
    let yaw0 = s.camera.yaw;
    s.advance_to(7.0);
    let last = s.caption.clone().unwrap();
    assert_ne!(first, last);
    assert!(last.contains("swap"), "{last}");
    assert!(s.camera.yaw > yaw0 + 0.3, "the camera did not turn");
    assert!(s.has_caption());
}

/// Turning the cylinder by hand during a scene with a scripted camera keeps the user's view:
/// the script no longer moves the camera.
#[test]
fn the_user_takes_the_camera_from_the_script() {
    let mut state = AppState::default();
    state
        .open_scene(&rprpr::scene::presets::preset("encircle-lambda-pi").unwrap())
        .unwrap();
    state.start_scene();
    state.advance_to(2.0);
    let layout = rprpr::app::frame::layout(&state, 1920, 1080);
    let rect = layout.rect_of(Panel::Phi).unwrap();
    let scene = rprpr::render::phi::scene_rect(rect, layout.pixels_per_point);
    let corner = [scene.x + 3.0, scene.y + 3.0];
    let mut pointer = Pointer::default();
    pointer.press(&mut state, &layout, corner);
    pointer.moved(&mut state, &layout, [corner[0] + 80.0, corner[1]]);
    pointer.release();
    let turned = state.camera;
    state.advance_to(5.0);
    assert_eq!(state.camera, turned, "the script moved the camera back");
    // A new scene scripts its camera again.
    state
        .open_scene(&rprpr::scene::presets::preset("encircle-lambda-pi").unwrap())
        .unwrap();
    state.start_scene();
    let start = state.camera;
    state.advance_to(5.0);
    assert_ne!(state.camera, start);
}

/// The shown solution's assembly-mode number follows the canonical order at the current
/// joints, also after a loop has permuted the tracked solutions.
#[test]
fn the_shown_mode_is_counted_at_the_current_joints() {
    let mut state = AppState::default();
    state
        .open_scene(&rprpr::scene::presets::preset("encircle-lambda-pi").unwrap())
        .unwrap();
    assert_eq!(state.shown_mode(), Some(1));
    state.select(3);
    assert_eq!(state.shown_mode(), Some(4));
    // Around lambda_pi the tracked solution 4 ends as AM1 (loop u swaps AM1 and AM4).
    state.start_scene();
    state.advance_to(100.0);
    assert_eq!(state.shown_mode(), Some(1));
    state.select(4);
    assert_eq!(state.shown_mode(), None, "solution 5 is complex");
}

#[test]
fn a_saved_state_reopens_exactly_after_loop_u() {
    // Loop u permutes the numbering of the solutions; the saved scene keeps it, with the
    // shown mode, the ranges and the view, and reads back to the same six solutions.
    let scene = preset("encircle-lambda-pi").unwrap();
    let mut state = AppState::default();
    state.open_scene(&scene).unwrap();
    for [l1, l2] in scene.path() {
        state.drag_joints(l1, l2);
    }
    state.select(2);
    state.show_plots = true;
    state.theme = rprpr::render::Theme::Light;
    state.zoom_joint_view(0.8, [1.0, 0.7]);
    let saved = state.to_scene().unwrap();
    let text = rprpr::scene::to_toml(&saved);
    let read = rprpr::scene::parse(&text, "saved").unwrap();
    let mut reopened = AppState::default();
    reopened.open_scene(&read).unwrap();
    assert_eq!(reopened.selected(), state.selected());
    for (a, b) in state.solutions().iter().zip(reopened.solutions()) {
        assert!(
            (a.y - b.y).norm() < 1e-9 && (a.phi - b.phi).norm() < 1e-9,
            "{a:?} reopened as {b:?}"
        );
    }
    for (a, b) in state.joints().iter().zip(reopened.joints()) {
        assert!((a - b).abs() < 1e-9);
    }
    assert_eq!(reopened.ranges().joint.range, state.ranges().joint.range);
    assert_eq!(
        reopened.ranges().y_plane.range,
        state.ranges().y_plane.range
    );
    assert_eq!(reopened.ranges().robot, state.ranges().robot);
    assert!(reopened.show_plots);
    assert_eq!(reopened.theme, rprpr::render::Theme::Light);
    assert_eq!(reopened.tab, state.tab);
    // Loop u did permute them: the numbering is not the solver's own.
    let numbering = read.animation.view.numbering.unwrap();
    assert_ne!(numbering, [1, 2, 3, 4, 5, 6]);
}

#[test]
fn redo_makes_an_undone_change_again_and_a_new_change_drops_it() {
    let mut state = AppState::default();
    let start = state.joints();
    state.checkpoint();
    state.drag_joints(start[0] + 0.1, start[1]);
    let moved = state.joints();
    assert!(state.undo());
    assert_eq!(state.joints(), start);
    assert!(state.can_redo());
    assert!(state.redo());
    assert_eq!(state.joints(), moved);
    assert!(state.undo());
    state.select(3);
    assert!(!state.can_redo(), "a new change must drop what was undone");
}

#[test]
fn text_size_follows_the_scale_factor_and_is_bounded_by_the_window() {
    use rprpr::app::frame;
    let mut state = AppState::default();
    // 1080p at 100 %, and at 200 % (a projector's setting): twice the pixels per point.
    assert_eq!(
        frame::layout_scaled(&state, 1920, 1080, 1.0).pixels_per_point,
        1.0
    );
    assert_eq!(
        frame::layout_scaled(&state, 1920, 1080, 2.0).pixels_per_point,
        2.0
    );
    // A 4K window at 200 % looks like 1080p at 200 %, not four times larger.
    assert_eq!(
        frame::layout_scaled(&state, 3840, 2160, 2.0).pixels_per_point,
        2.0
    );
    // Ctrl + as far as it goes: the window keeps at least 960 x 600 points.
    state.ui_scale = 3.0;
    for (w, h) in [(1920, 1080), (1280, 720), (1024, 768), (3000, 700)] {
        let l = frame::layout_scaled(&state, w, h, 1.0);
        let points = [w as f32 / l.pixels_per_point, h as f32 / l.pixels_per_point];
        assert!(
            points[0] >= 959.0 && points[1] >= 599.0 || l.pixels_per_point == 1.0,
            "{w}x{h}: {points:?} points at {} pixels per point",
            l.pixels_per_point
        );
    }
    // A small window keeps its default size (never forced below 100 %).
    assert_eq!(
        frame::layout_scaled(&state, 800, 500, 1.0).pixels_per_point,
        1.0
    );
}

#[test]
fn the_y_plane_holds_still_while_the_solutions_move_and_always_shows_them() {
    // Dragging the joint point round a small circle (the window's joint-drag): the y plane
    // grows in steps when a solution would leave it, so its range (and its cached ground)
    // changes now and then, not every frame; and every solution stays inside it.
    use rprpr::app::workload::WindowState;
    let mut start = AppState::new(rprpr::model::PAPER_DESIGN);
    start
        .open_scene(&rprpr::scene::presets::preset("singular-transition").unwrap())
        .unwrap();
    let mut state = start.clone();
    let mut ranges = Vec::new();
    for k in 1..=120 {
        WindowState::JointDrag.step(&mut state, &start, k);
        let frame = state.frame();
        let r = frame.ranges.y_plane.range;
        for s in &frame.solutions {
            assert!(
                s.y.re.abs() <= r.x_max && s.y.im.abs() <= r.y_max,
                "solution at {} outside the y plane {r:?}",
                s.y
            );
        }
        if ranges.last() != Some(&r) {
            ranges.push(r);
        }
    }
    assert!(
        ranges.len() <= 4,
        "the y plane changed {} times in 120 frames",
        ranges.len()
    );
}
