//! The real window driven as a person drives it: `rprpr window` under Xvfb, real X pointer and
//! key events through XTEST (`xdotool`), and the effect read back from outside the process,
//! from the scene file the window saves on Ctrl S (and, for the screenshot, from its PNG).
//!
//! Where to press is computed from the same layout and mappings the window draws with; what
//! should come out is computed by replaying the same pixels on an [`AppState`] in the test.

use crate::common;
use crate::common::controls;
use crate::common::picks;
use crate::common::xsession;

use controls::Controls;
use rprpr::app::{AppState, Tab, frame, picking};
use rprpr::model::ik;
use rprpr::render::axes::Mapping;
use rprpr::render::{Frame, Layout, Panel, robot};
use rprpr::scene::{Scene, Start, presets::preset};
use std::time::Duration;
use xsession::{
    AppWindow, XSession, differing, differing_in_controls, differing_outside_controls, render_png,
};

const W: u32 = 1280;
const H: u32 = 720;
const SIZE: &str = "1280x720";

fn opened(name: &str) -> AppState {
    let mut state = AppState::default();
    state.open_scene(&preset(name).unwrap()).unwrap();
    state
}

fn layout(state: &AppState) -> Layout {
    frame::layout(state, W, H)
}

/// The joint point of `scene` and where the window's joint view draws it.
fn joint_mapping(state: &AppState) -> rprpr::render::axes::Mapping {
    let l = layout(state);
    let rect = l.rect_of(Panel::Joint).unwrap();
    picking::joint_mapping(&state.frame(), rect, l.pixels_per_point)
}

/// Pixels as the X server delivers them: whole.
fn whole(p: [f32; 2]) -> [f32; 2] {
    [p[0].round(), p[1].round()]
}

/// Whether both coordinates of `a` are within `tolerance` of those of `b`.
fn within(a: [f64; 2], b: [f64; 2], tolerance: f64) -> bool {
    (a[0] - b[0]).abs() < tolerance && (a[1] - b[1]).abs() < tolerance
}

/// The joints a saved scene starts at.
fn start_joints(scene: &Scene) -> [f64; 2] {
    match scene.start {
        Start::Pose(p) => {
            let (l1, l2) = ik::inverse(&scene.design, p.y, p.phi);
            [l1, l2]
        }
        Start::Joints { l1, l2, .. } => [l1, l2],
    }
}

/// The pose `(y, phi)` a saved scene starts in.
fn start_pose(scene: &Scene) -> [f64; 2] {
    let p = scene.start_state().unwrap();
    [p.y, p.phi]
}

/// A server of its own named `session`, `rprpr window --preset PRESET` on it, and the same
/// preset opened on an `AppState` in the test with its layout.
fn preset_session(session: &str, preset_name: &str) -> (XSession, AppWindow, AppState, Layout) {
    let x = XSession::start(session, 1600, 900);
    let window = open_preset(&x, preset_name);
    let state = opened(preset_name);
    let l = layout(&state);
    (x, window, state, l)
}

fn open_preset(x: &XSession, name: &str) -> AppWindow {
    open_preset_with(x, name, &[])
}

/// [`open_preset`] with `extra` arguments after the preset and the size.
fn open_preset_with(x: &XSession, name: &str, extra: &[&str]) -> AppWindow {
    x.open(&[&["--preset", name, "--size", SIZE][..], extra].concat())
}

/// `rprpr render --panel all --size SIZE` of `source` (a scene file, or `--preset NAME`):
/// the whole window as a fresh render draws it, read back.
fn render_window(x: &XSession, source: &[&str]) -> image::RgbImage {
    render_png(
        &x.dir,
        "reference.png",
        &[&["--panel", "all", "--size", SIZE][..], source].concat(),
    )
}

/// Closes the window and checks that it printed no error on the way.
fn close_cleanly(window: AppWindow) {
    let stderr = window.close();
    for bad in [
        "wgpu error",
        "Validation Error",
        "panicked",
        "XDG_RUNTIME_DIR",
    ] {
        assert!(
            !stderr.contains(bad),
            "the window printed '{bad}':\n{stderr}"
        );
    }
}

/// A loop through `vertices` (data), densified so that no step is longer than 4 pixels, as
/// whole pixels; the press point first.
fn pixel_loop(m: &rprpr::render::axes::Mapping, vertices: &[[f64; 2]]) -> Vec<[f32; 2]> {
    let mut out: Vec<[f32; 2]> = Vec::new();
    for w in vertices.windows(2) {
        let (a, b) = (m.to_px(w[0][0], w[0][1]), m.to_px(w[1][0], w[1][1]));
        let n = ((b[0] - a[0]).hypot(b[1] - a[1]) / 4.0).ceil().max(1.0) as usize;
        for i in 0..n {
            let t = i as f32 / n as f32;
            let p = whole([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
            if out.last() != Some(&p) {
                out.push(p);
            }
        }
    }
    let end = whole(m.to_px(
        vertices[vertices.len() - 1][0],
        vertices[vertices.len() - 1][1],
    ));
    if out.last() != Some(&end) {
        out.push(end);
    }
    out
}

#[test]
fn dragging_the_joint_point_moves_the_joints() {
    let (x, window, state, _) = preset_session("drag", "encircle-lambda-pi");
    let m = joint_mapping(&state);
    let [l1, l2] = state.joints();
    let p0 = whole(m.to_px(l1, l2));
    let path: Vec<[f32; 2]> = (1..=12).map(|i| [p0[0] + 5.0 * i as f32, p0[1]]).collect();
    x.drag(&window, p0, &path, 15);
    let saved = x.save_scene(&window);
    let expected = picking::to_data(&m, *path.last().unwrap());
    let got = start_joints(&saved);
    assert!(
        within(got, expected, 1e-6),
        "joints {got:?}, expected {expected:?} (from {:?})",
        [l1, l2]
    );
    assert!(
        got[0] - l1 > 0.01,
        "the drag to the right did not lengthen l1"
    );
    close_cleanly(window);
}

#[test]
fn the_controls_after_a_drag_are_what_a_fresh_render_draws() {
    // While the joint point is dragged in the Kinematics tab its number boxes change every
    // frame, and only the rectangles of the controls' cached image where egui's meshes changed
    // are redrawn. After the drag the controls on the screen must be the controls that
    // `rprpr render` draws from scratch for the same state (the scene the window saves).
    let (x, window, state, l) = preset_session("controls", "encircle-lambda-pi");
    assert_eq!(state.tab, Tab::Kinematics);
    let m = joint_mapping(&state);
    let [l1, l2] = state.joints();
    let p0 = whole(m.to_px(l1, l2));
    let path: Vec<[f32; 2]> = (1..=20)
        .map(|i| [p0[0] + 4.0 * i as f32, p0[1] - 2.0 * i as f32])
        .collect();
    x.drag(&window, p0, &path, 30);
    x.wait_until_still("the drag to be drawn");
    let screen = x.window_pixels(W, H);
    let saved = x.save_scene(&window);
    close_cleanly(window);
    assert!(
        (start_joints(&saved)[0] - l1).abs() > 0.01,
        "the drag did not move the joints"
    );
    let scene = x.dir.join("rprpr-scene-1.toml");
    let reference = render_window(&x, &[scene.to_str().unwrap()]);
    let (inside, differ) = differing_in_controls(&screen, &reference, &l);
    assert!(inside > 10_000, "{inside}");
    assert!(
        differ < inside / 1000,
        "{differ} of the controls' {inside} pixels differ from a fresh render of the same state"
    );
}

/// Drags the joint point around the preset's own loop by hand, checks that the window shows
/// the solution the tracker gives for the same pixels (replayed on an `AppState`), and returns
/// the shown pose `(y, phi)` at the start and at the end.
fn drag_preset_loop(name: &str) -> ([f64; 2], [f64; 2]) {
    let x = XSession::start(name, 1600, 900);
    let window = open_preset(&x, name);
    let mut expected = opened(name);
    let m = joint_mapping(&expected);
    let scene = preset(name).unwrap();
    let vertices = scene.path();
    let pixels = pixel_loop(&m, &vertices);
    let start = expected.solutions()[expected.selected()];
    let at_start = [start.y.re, start.phi.re];
    for &p in &pixels {
        let [l1, l2] = picking::to_data(&m, p);
        expected.drag_joints(l1, l2);
    }
    x.drag(&window, pixels[0], &pixels[1..], 8);
    let saved = x.save_scene(&window);
    close_cleanly(window);
    let shown = expected.solutions()[expected.selected()];
    let got = start_pose(&saved);
    assert!(
        within(got, [shown.y.re, shown.phi.re], 1e-6),
        "the window shows (y, phi) = {got:?}; the tracker says {:?}",
        [shown.y.re, shown.phi.re]
    );
    (at_start, got)
}

#[test]
fn a_hand_drawn_loop_around_lambda_pi_swaps_the_assembly_mode() {
    let (start, got) = drag_preset_loop("encircle-lambda-pi");
    assert!(
        (got[1] - start[1]).abs() > 0.05,
        "back at the start the mode is the same ({start:?} -> {got:?}): loop u must swap it"
    );
}

#[test]
fn a_hand_drawn_loop_beside_lambda_pi_keeps_the_assembly_mode() {
    let (start, got) = drag_preset_loop("beside-lambda-pi");
    // Back at (within a pixel of) the start, in the same mode: the same pose but for the
    // pixel the joint point was pressed at.
    assert!(
        within(got, start, 0.02),
        "loop v changed the mode: {start:?} -> {got:?}"
    );
}

#[test]
fn a_click_in_the_task_space_sets_the_joints_by_inverse_kinematics() {
    let (x, window, state, l) = preset_session("task", "encircle-lambda-pi");
    let rect = l.rect_of(Panel::Task).unwrap();
    let m = picking::task_mapping(&state.frame(), rect, l.pixels_per_point);
    let at = whole([m.rect.x + 0.3 * m.rect.w, m.rect.y + 0.4 * m.rect.h]);
    let [phi, y] = picking::to_data(&m, at);
    x.click(&window, at);
    let saved = x.save_scene(&window);
    let (l1, l2) = ik::inverse(&saved.design, y, phi);
    let got = start_joints(&saved);
    assert!(
        within(got, [l1, l2], 1e-6),
        "joints {got:?}, inverse kinematics of the click {:?}",
        [l1, l2]
    );
    let pose = start_pose(&saved);
    assert!(
        within(pose, [y, phi], 1e-6),
        "shown pose {pose:?}, clicked {:?}",
        [y, phi]
    );
    close_cleanly(window);
}

#[test]
fn clicking_a_solution_in_the_y_plane_shows_it() {
    let (x, window, state, l) = preset_session("yplane", "encircle-lambda-pi");
    let frame = state.frame();
    let (m, markers) = y_plane_markers(&frame, &l);
    // A real solution other than the shown one, whose marker stands apart from the others.
    let k = picks::standing_apart(&state, &markers, m.rect)
        .next()
        .expect("a real solution stands apart in the y plane");
    let what = format!("the click on solution {} at {:?}", k + 1, markers[k]);
    click_shows_solution(&x, &window, whole(markers[k]), &frame, k, &what);
    close_cleanly(window);
}

#[test]
fn a_click_in_joint_space_in_the_control_tab_sets_the_reference() {
    let (x, window, state, _) = preset_session("control", "singular-transition");
    assert_eq!(
        state.tab,
        Tab::Control,
        "the preset opens in the Control tab"
    );
    let m = joint_mapping(&state);
    let at = whole([m.rect.x + 0.62 * m.rect.w, m.rect.y + 0.35 * m.rect.h]);
    let want = picking::to_data(&m, at);
    x.click(&window, at);
    let saved = x.save_scene(&window);
    let keys = saved.reference.keyframes();
    assert_eq!(
        keys.len(),
        1,
        "a clicked reference is one keyframe: {keys:?}"
    );
    assert!(
        within([keys[0].l1, keys[0].l2], want, 1e-6),
        "reference {:?}, clicked {want:?}",
        [keys[0].l1, keys[0].l2]
    );
    // The joints did not move: the click set only the reference.
    let got = start_joints(&saved);
    let [l1, l2] = state.joints();
    assert!(within(got, [l1, l2], 1e-6));
    close_cleanly(window);
}

#[test]
fn dragging_base_joint_a1_changes_a1() {
    let (x, window, state, l) = preset_session("base", "encircle-lambda-pi");
    let rect = l.rect_of(Panel::Robot).unwrap();
    let frame = state.frame();
    let ppp = l.pixels_per_point;
    let [a1, _] = robot::base_joint_positions(&frame, rect, ppp);
    let from = whole(a1);
    let path: Vec<[f32; 2]> = (1..=8)
        .map(|i| [from[0] + 4.0 * i as f32, from[1]])
        .collect();
    // Replayed: each move maps the pointer with the robot view as it is drawn then.
    let mut expected = opened("encircle-lambda-pi");
    for &p in &path {
        let [x_world, _] = robot::pixel_to_world(&expected.frame(), rect, ppp, p);
        expected.drag_base_joint(0, x_world);
    }
    let want = expected.design().a1;
    x.drag(&window, from, &path, 20);
    let saved = x.save_scene(&window);
    assert!(
        (saved.design.a1 - want).abs() < 1e-6,
        "a1 = {}, expected {want} (was {})",
        saved.design.a1,
        state.design().a1
    );
    assert!(saved.design.a1 > state.design().a1 + 1e-3);
    assert_eq!(saved.design.a2, state.design().a2);
    close_cleanly(window);
}

/// Presses on A1 and moves it 40 pixels to the right in 1-pixel moves 4 ms apart, quicker
/// than the window's frames (so every frame has a new design), leaving the button held.
fn press_and_drag_a1_quickly(x: &XSession, window: &AppWindow, state: &AppState) {
    let l = layout(state);
    let rect = l.rect_of(Panel::Robot).unwrap();
    let [a1, _] = robot::base_joint_positions(&state.frame(), rect, l.pixels_per_point);
    let from = whole(a1);
    let path: Vec<[f32; 2]> = (1..=40).map(|i| [from[0] + i as f32, from[1]]).collect();
    let mut moves: Vec<String> = Vec::new();
    for (k, p) in std::iter::once(from).chain(path).enumerate() {
        moves.extend(["mousemove", "--window", &window.id].map(String::from));
        moves.extend([format!("{}", p[0]), format!("{}", p[1])]);
        if k == 0 {
            moves.extend(["sleep", "0.1", "mousedown", "1"].map(String::from));
        }
        moves.extend(["sleep", "0.004"].map(String::from));
    }
    let refs: Vec<&str> = moves.iter().map(String::as_str).collect();
    x.xdotool(&refs);
}

/// How many 2 x 2 blocks of `rect` (inset by 2 pixels) are not of one colour (within 8 in a
/// channel), for the alignment of blocks that gives the fewest. A draft fills its field with
/// aligned blocks, so only the shapes over it break them; a full field's antialiased curve and
/// 1-pixel grid lines break blocks at any alignment.
fn least_broken_blocks(img: &image::RgbImage, rect: rprpr::render::Rect) -> usize {
    let (x0, y0) = (rect.x as u32 + 2, rect.y as u32 + 2);
    let (x1, y1) = (rect.right() as u32 - 2, rect.bottom() as u32 - 2);
    let mut fewest = usize::MAX;
    for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
        let mut broken = 0;
        for y in ((y0 + dy)..y1 - 1).step_by(2) {
            for x in ((x0 + dx)..x1 - 1).step_by(2) {
                let c = img.get_pixel(x, y);
                let others = [(x + 1, y), (x, y + 1), (x + 1, y + 1)];
                if others
                    .iter()
                    .any(|&(u, v)| xsession::differs(c, img.get_pixel(u, v)))
                {
                    broken += 1;
                }
            }
        }
        fewest = fewest.min(broken);
    }
    fewest
}

/// Whether the window that printed `printed` (with `--verbose`, which names its adapter as
/// `rprpr: adapter "NAME" (BACKEND, DEVICE TYPE, ...)`) draws on a CPU rasteriser (lavapipe,
/// llvmpipe), the one kind of adapter on which the window draws changing fields as drafts
/// (`GpuContext::rasterises_on_the_cpu`, whose unit test covers every device type).
fn window_rasterises_on_the_cpu(printed: &str) -> bool {
    let line = printed
        .lines()
        .find(|l| l.starts_with("rprpr: adapter "))
        .unwrap_or_else(|| panic!("the window did not name its adapter:\n{printed}"));
    let device_type = line
        .rsplit_once("\" (")
        .and_then(|(_, rest)| rest.split(", ").nth(1))
        .unwrap_or_else(|| panic!("no device type in {line:?}"));
    device_type == "Cpu"
}

#[test]
fn a_recording_made_while_a_base_joint_is_dragged_holds_no_drafts() {
    // While the window records, every frame is drawn in full, also while the design changes
    // frame after frame: a recording is for slides and papers. (On a GPU the window never
    // draws drafts; the frames must be full all the same.)
    let x = XSession::start("record-drafts", 1600, 900);
    let folder = format!("{}/", x.dir.join("frames").display());
    // Recording from the first frame, which `open` waits for: the frames before the drag are
    // in the recording, and it stops (Ctrl R) only once the drag is over, however slowly the
    // machine runs.
    let window = open_preset_with(
        &x,
        "encircle-lambda-pi",
        &["--record", &folder, "--verbose"],
    );
    let state = opened("encircle-lambda-pi");
    press_and_drag_a1_quickly(&x, &window, &state);
    x.xdotool(&["mouseup", "1"]);
    x.key(&window, "ctrl+r");
    x.wait_for(std::time::Duration::from_secs(60), "the recording", || {
        window.printed().contains("saved").then_some(())
    });
    let printed = window.close();
    window_rasterises_on_the_cpu(&printed);
    assert!(
        !printed.contains("drawn as drafts"),
        "the window drew drafts while recording:\n{printed}"
    );
    let mut paths: Vec<_> = std::fs::read_dir(&folder)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "png"))
        .collect();
    paths.sort();
    let frames: Vec<image::RgbImage> = paths
        .iter()
        .map(|p| image::open(p).unwrap().to_rgb8())
        .collect();
    assert!(
        frames.first() != frames.last(),
        "the drag is not in the recording"
    );
    // Frames drawn while the design changed, not only before and after the drag: at least one
    // picture between the first and the last (how many more depends on the machine's speed,
    // so no more is asked).
    let mut distinct: Vec<&image::RgbImage> = Vec::new();
    for f in &frames {
        if !distinct.contains(&f) {
            distinct.push(f);
        }
    }
    assert!(
        distinct.len() >= 3,
        "{} distinct frames of {}: none drawn during the drag",
        distinct.len(),
        frames.len()
    );
    let l = layout(&state);
    let rect = picking::joint_mapping(
        &state.frame(),
        l.rect_of(Panel::Joint).unwrap(),
        l.pixels_per_point,
    )
    .rect;
    let reference = render_window(&x, &["--preset", "encircle-lambda-pi"]);
    let full = least_broken_blocks(&reference, rect);
    for (k, frame) in frames.iter().enumerate() {
        let broken = least_broken_blocks(frame, rect);
        // A draft breaks about a quarter as many blocks as a full field.
        assert!(
            2 * broken > full,
            "frame {k} looks like a draft: {broken} broken blocks, {full} in a full field"
        );
    }
}

#[test]
fn fields_drafted_while_a_base_joint_is_dragged_settle_to_what_render_draws() {
    // Dragging a base joint changes the design at every pointer move, so the joint and task
    // fields change frame after frame and the window draws them as drafts (a quarter of the
    // pixels). Once the pointer stops, the button still held, the window must draw them in
    // full by itself, with no further event: the screen is then what `rprpr render` draws for
    // the saved scene.
    let x = XSession::start("drafts", 1600, 900);
    let window = open_preset_with(&x, "encircle-lambda-pi", &["--verbose"]);
    let state = opened("encircle-lambda-pi");
    let l = layout(&state);
    let ppp = l.pixels_per_point;
    press_and_drag_a1_quickly(&x, &window, &state);
    x.wait_until_still("the fields to settle");
    let screen = x.window_pixels(W, H);
    x.xdotool(&["mouseup", "1"]);
    let saved = x.save_scene(&window);
    let stderr = window.close();
    assert!(
        saved.design.a1 > state.design().a1 + 1e-3,
        "the drag did not move a1"
    );
    // Drafts on a CPU rasteriser only; on a GPU the fields are drawn in full at every frame,
    // and the screen must equal the render below all the same.
    let cpu = window_rasterises_on_the_cpu(&stderr);
    assert_eq!(
        stderr.contains("drawn as drafts for"),
        cpu,
        "drafts while the design changed: expected exactly where the adapter rasterises on the CPU ({cpu}):\n{stderr}"
    );
    let scene = x.dir.join("rprpr-scene-1.toml");
    let reference = render_window(&x, &[scene.to_str().unwrap()]);
    let settled = rprpr::app::frame::layout(&opened("encircle-lambda-pi"), W, H);
    let moved = {
        let mut s = opened("encircle-lambda-pi");
        s.set_design(saved.design);
        s.frame()
    };
    let fields = [
        picking::joint_mapping(&moved, settled.rect_of(Panel::Joint).unwrap(), ppp).rect,
        picking::task_mapping(&moved, settled.rect_of(Panel::Task).unwrap(), ppp).rect,
    ];
    let (mut area, mut differ) = (0usize, 0usize);
    for (px, py, p) in screen.enumerate_pixels() {
        let (fx, fy) = (px as f32 + 0.5, py as f32 + 0.5);
        if fields
            .iter()
            .any(|r| fx >= r.x && fx < r.right() && fy >= r.y && fy < r.bottom())
        {
            area += 1;
            if xsession::differs(p, reference.get_pixel(px, py)) {
                differ += 1;
            }
        }
    }
    // A draft left on the screen differs in several per cent of these pixels.
    assert!(area > 50_000, "{area}");
    assert!(
        differ * 500 < area,
        "{differ} of the fields' {area} pixels differ from a fresh render of the same scene"
    );
    let outside = differing_outside_controls(&screen, &reference, &l);
    assert!(
        outside < (W * H / 200) as usize,
        "{outside} pixels of the views differ from a fresh render"
    );
}

#[test]
fn scrolling_zooms_the_joint_view_and_dragging_orbits_the_cylinder() {
    let x = XSession::start("zoom", 1600, 900);
    let window = open_preset(&x, "encircle-lambda-pi");
    let expected = opened("encircle-lambda-pi");
    let l = layout(&expected);
    // Three wheel steps up (zoom in) at a point of the joint view. winit 0.30 reports each
    // XTEST wheel click twice (the button, and the scroll valuator the server emulates from
    // it, which winit does not filter; a real mouse's wheel arrives once), so the window zooms
    // by three or by six steps of 10 %, each about the data point under the pointer.
    let m = joint_mapping(&expected);
    let at = whole([m.rect.x + 0.3 * m.rect.w, m.rect.y + 0.6 * m.rect.h]);
    let zoomed = |steps: usize| {
        let mut s = opened("encircle-lambda-pi");
        for _ in 0..steps {
            let centre = picking::to_data(&joint_mapping(&s), at);
            s.zoom_joint_view(0.9, centre);
        }
        let r = s.ranges().joint.range;
        [r.x_min, r.x_max, r.y_min, r.y_max]
    };
    x.move_to(&window, at, &["sleep", "0.1"]);
    for _ in 0..3 {
        x.xdotool(&["click", "4", "sleep", "0.15"]);
    }
    // An orbit: a drag across an empty part of the cylinder's panel.
    let rect = l.rect_of(Panel::Phi).unwrap();
    let from = whole([rect.x + 0.12 * rect.w, rect.y + 0.85 * rect.h]);
    let path: Vec<[f32; 2]> = (1..=10)
        .map(|i| [from[0] + 6.0 * i as f32, from[1] - 2.0 * i as f32])
        .collect();
    let mut camera = expected.camera;
    let mut last = from;
    for &p in &path {
        camera.orbit(-(p[0] - last[0]) * 0.01, (p[1] - last[1]) * 0.01);
        last = p;
    }
    x.drag(&window, from, &path, 20);
    let saved = x.save_scene(&window);
    let got = saved.animation.view.joint_range.expect("the view is saved");
    let close = |want: [f64; 4]| got.iter().zip(want).all(|(g, w)| (g - w).abs() < 1e-9);
    assert!(
        close(zoomed(3)) || close(zoomed(6)),
        "joint range {got:?}, expected {:?} (or {:?})",
        zoomed(3),
        zoomed(6)
    );
    let key = saved.animation.camera.first().expect("the camera is saved");
    assert!(
        (key.yaw - f64::from(camera.yaw)).abs() < 1e-4
            && (key.pitch - f64::from(camera.pitch)).abs() < 1e-4,
        "camera yaw {} pitch {}, expected {} {}",
        key.yaw,
        key.pitch,
        camera.yaw,
        camera.pitch
    );
    close_cleanly(window);
}

#[test]
fn keyboard_shortcuts_work_once_the_window_has_focus() {
    let (x, window, state, _) = preset_session("keys", "encircle-lambda-pi");
    // Theme, time plots (each key's effect is saved before the next key is sent).
    x.key(&window, "t");
    assert_eq!(
        x.save_scene(&window).animation.theme.as_deref(),
        Some("light")
    );
    x.key(&window, "p");
    assert_eq!(x.save_scene(&window).animation.view.plots, Some(true));
    // 1 to 6, real or complex: the saved view names the solution shown (a fresh preset numbers
    // its solutions as the solver does), and a real one is the pose shown.
    for k in 1..=6 {
        x.key(&window, &k.to_string());
        let saved = x.save_scene(&window);
        assert_eq!(saved.animation.view.shown, Some(k), "key {k}");
        let s = state.solutions()[k - 1];
        if s.real {
            assert_pose(
                start_pose(&saved),
                [s.y.re, s.phi.re],
                1e-6,
                &format!("key {k}"),
            );
        }
    }
    let shown = state.selected() + 1;
    x.key(&window, &shown.to_string());
    assert_eq!(x.save_scene(&window).animation.view.shown, Some(shown));
    // Undo and redo of a drag, in the joint view as it is laid out now, beside the time
    // plots (a drag where it lay before P once missed it, and undo and redo had nothing to
    // act on).
    let mut with_plots = opened("encircle-lambda-pi");
    with_plots.show_plots = true;
    let m = joint_mapping(&with_plots);
    let [l1, l2] = state.joints();
    let p0 = whole(m.to_px(l1, l2));
    let path: Vec<[f32; 2]> = (1..=6).map(|i| [p0[0], p0[1] - 5.0 * i as f32]).collect();
    x.drag(&window, p0, &path, 15);
    let dragged = start_joints(&x.save_scene(&window));
    assert!(
        (dragged[1] - l2).abs() > 0.01,
        "the drag did not move the joints: {dragged:?}"
    );
    x.key(&window, "ctrl+z");
    let undone = start_joints(&x.save_scene(&window));
    assert!(
        (undone[1] - l2).abs() < 1e-3,
        "Ctrl Z did not undo the drag: {undone:?}"
    );
    let redoes = |keys: &str, name: &str| {
        x.key(&window, keys);
        let redone = start_joints(&x.save_scene(&window));
        assert!(
            (redone[1] - dragged[1]).abs() < 1e-9,
            "{name} did not redo: {redone:?} vs {dragged:?}"
        );
    };
    redoes("ctrl+shift+z", "Ctrl Shift Z");
    // Ctrl Y redoes too.
    x.key(&window, "ctrl+z");
    assert!((start_joints(&x.save_scene(&window))[1] - l2).abs() < 1e-3);
    redoes("ctrl+y", "Ctrl Y");
    // The presenter's remote: Page Down to the next preset in the paper's order, Page Up back.
    x.key(&window, "Next");
    assert_eq!(x.save_scene(&window).name, "beside-lambda-pi");
    x.key(&window, "Prior");
    x.key(&window, "Prior");
    assert_eq!(x.save_scene(&window).name, "crossing");
    // Ctrl Q: the window closes by itself, with success.
    x.key(&window, "ctrl+q");
    let Some((status, printed)) = window.wait_for_exit(Duration::from_secs(30)) else {
        panic!("Ctrl Q did not close the window within 30 s");
    };
    assert!(status.success(), "Ctrl Q: {status}\n{printed}");
    assert!(!printed.contains("panicked"), "{printed}");
}

/// Ctrl O, `name` typed into the Open dialog, and Return.
fn open_by_typing(x: &XSession, window: &AppWindow, name: &str) {
    let before = x.window_pixels(W, H);
    x.key(window, "ctrl+o");
    x.wait_for(Duration::from_secs(20), "the Open dialog", || {
        (differing(&x.window_pixels(W, H), &before) > 5000).then_some(())
    });
    // Type once the dialog has settled on screen: two screenshots in a row the same.
    let mut last = x.window_pixels(W, H);
    x.wait_for(Duration::from_secs(20), "the Open dialog to settle", || {
        let now = x.window_pixels(W, H);
        let same = differing(&now, &last) == 0;
        last = now;
        same.then_some(())
    });
    x.xdotool(&["type", "--delay", "20", name]);
    x.xdotool(&["key", "Return"]);
}

/// Waits for the window to print a line containing every one of `needles`, and returns it.
fn printed_line(window: &AppWindow, needles: &[&str]) -> String {
    let deadline = std::time::Instant::now() + Duration::from_secs(30);
    loop {
        let printed = window.printed();
        if let Some(line) = printed
            .lines()
            .find(|l| needles.iter().all(|n| l.contains(n)))
        {
            return line.to_string();
        }
        assert!(
            std::time::Instant::now() < deadline,
            "the window did not print {needles:?}; it printed:\n{printed}"
        );
        std::thread::sleep(Duration::from_millis(100));
    }
}

/// Ctrl O on an endless FIFO and on a file over the limit: the window says why it refused, in
/// a few seconds, its state stays as it was and its memory bounded; a FIFO with no writer
/// (which blocks whoever opens it) is read on the side, and the window goes on answering keys
/// meanwhile (issue 24).
#[test]
fn ctrl_o_refuses_endless_and_oversized_files_and_never_freezes() {
    let (x, window, state, _) = preset_session("open-bounded", "encircle-lambda-pi");
    // The legacy WM_NAME (Latin-1) holds plain ASCII, so no tool shows mojibake; the UTF-8
    // _NET_WM_NAME says the same (issue 28).
    let xprop = |property: &str| {
        let out = std::process::Command::new("xprop")
            .args(["-display", &x.display, "-id", &window.id, property])
            .output()
            .expect("xprop is installed (apt-get install x11-utils; ./scripts/test does)");
        String::from_utf8_lossy(&out.stdout).trim().to_string()
    };
    let legacy = xprop("WM_NAME");
    assert!(
        legacy.contains("\"rprpr - the 2RPR-PR parallel robot\""),
        "{legacy}"
    );
    assert!(legacy.is_ascii(), "{legacy}");
    let modern = xprop("_NET_WM_NAME");
    assert!(
        modern.contains("\"rprpr - the 2RPR-PR parallel robot\""),
        "{modern}"
    );
    let before = x.save_scene(&window);
    let limit = rprpr::io::bounded::human_size(rprpr::io::bounded::SCENE_LIMIT);
    let over = x.dir.join("over.toml");
    std::fs::File::create(&over)
        .unwrap()
        .set_len(rprpr::io::bounded::SCENE_LIMIT + 1)
        .unwrap();
    common::fifo(&x.dir.join("endless.toml"), Some(b'#'));
    common::fifo(&x.dir.join("stuck.toml"), None);
    for (name, needle) in [
        ("over.toml", "more than the"),
        ("endless.toml", "without ending"),
    ] {
        open_by_typing(&x, &window, name);
        let line = printed_line(&window, &["cannot open the scene", name]);
        assert!(line.contains(needle) && line.contains(&limit), "{line}");
        // The dialog shows again with the path, to correct it; Escape closes it.
        let with_dialog = x.window_pixels(W, H);
        x.key(&window, "Escape");
        x.wait_for(
            Duration::from_secs(20),
            "Escape to close the dialog",
            || (differing(&x.window_pixels(W, H), &with_dialog) > 5000).then_some(()),
        );
        let after = x.save_scene(&window);
        assert_eq!(after.name, before.name, "{name} changed the scene");
        assert_eq!(start_joints(&after), start_joints(&before), "{name}");
    }
    let peak = window.peak_mb();
    assert!(peak < 600.0, "the window's peak memory was {peak:.0} MB");

    // A FIFO nobody writes: reading it never ends, but the window goes on answering.
    open_by_typing(&x, &window, "stuck.toml");
    printed_line(&window, &["reading", "stuck.toml"]);
    // Once the closed dialog has let go of the keyboard (egui keeps a vanished field's focus
    // for a frame), T switches the theme.
    x.wait_until_still("the Open dialog to close");
    x.key(&window, "t");
    let themed = x.save_scene(&window);
    assert_eq!(themed.animation.theme.as_deref(), Some("light"));
    assert_eq!(themed.name, before.name);
    // And a good file opened after it is opened.
    let mut good = preset("crossing").unwrap();
    good.name = "opened-after-a-stuck-fifo".into();
    std::fs::write(x.dir.join("good.toml"), rprpr::scene::to_toml(&good)).unwrap();
    open_by_typing(&x, &window, "good.toml");
    printed_line(&window, &["rprpr: opened", "good.toml"]);
    // It is now the save target: Ctrl S writes it anew.
    let good_path = x.dir.join("good.toml");
    std::fs::remove_file(&good_path).unwrap();
    x.key(&window, "ctrl+s");
    let saved = x.wait_for(Duration::from_secs(20), "good.toml saved", || {
        rprpr::scene::read(&good_path).ok()
    });
    assert_eq!(saved.name, "opened-after-a-stuck-fifo");
    drop(state);
    close_cleanly(window);
}

#[test]
fn a_saved_scene_reopens_as_it_was_and_ctrl_o_opens_one() {
    let x = XSession::start("reopen", 1600, 900);
    let window = open_preset(&x, "encircle-lambda-pi");
    // Change the state by hand: drag the joints, light theme, solution 2.
    let state = opened("encircle-lambda-pi");
    let m = joint_mapping(&state);
    let [l1, l2] = state.joints();
    let p0 = whole(m.to_px(l1, l2));
    let path: Vec<[f32; 2]> = (1..=6).map(|i| [p0[0] - 4.0 * i as f32, p0[1]]).collect();
    x.drag(&window, p0, &path, 15);
    x.key(&window, "t");
    let first = x.save_scene(&window);
    let saved_path = x.dir.join("rprpr-scene-1.toml");
    let shot_a = x.window_pixels(W, H);
    close_cleanly(window);

    // `rprpr window FILE` shows the same picture (apart from the trail of the drag).
    let reopened = x.open(&[saved_path.to_str().unwrap(), "--size", SIZE]);
    let shot_b = x.window_pixels(W, H);
    shot_a.save(x.dir.join("saved.png")).unwrap();
    shot_b.save(x.dir.join("reopened.png")).unwrap();
    let differing = differing_outside_controls(&shot_a, &shot_b, &layout(&state));
    assert!(
        differing < (W * H / 200) as usize,
        "{differing} pixels of the views differ between the saved and the reopened window"
    );
    let again = x.save_scene(&reopened);
    let (a, b) = (start_joints(&again), start_joints(&first));
    assert!(within(a, b, 1e-9), "reopened at {a:?}, saved at {b:?}");
    assert_eq!(again.animation.view, first.animation.view);
    assert_eq!(again.animation.theme.as_deref(), Some("light"));

    // Ctrl O, a typed path and Enter open another scene.
    let other = x.dir.join("other.toml");
    let mut scene = preset("crossing").unwrap();
    scene.name = "opened-by-ctrl-o".into();
    std::fs::write(&other, rprpr::scene::to_toml(&scene)).unwrap();
    // The window draws the save's message ("scene saved to ...") a frame or more after the file
    // is written; the picture to compare with must hold it (a run under load once took it
    // before the message, and the message alone then kept the dialog "open").
    x.wait_until_still("the save's message to be drawn");
    let before_dialog = x.window_pixels(W, H);
    let changed_pixels = || {
        x.window_pixels(W, H)
            .pixels()
            .zip(before_dialog.pixels())
            .filter(|(p, q)| p != q)
            .count()
    };
    // Ctrl O shows the dialog, and the keys that follow go to it once it has settled on screen
    // (a CI run under load once lost an Escape sent the moment the dialog's first pixels
    // appeared).
    let open_dialog = || {
        x.key(&reopened, "ctrl+o");
        x.wait_for(
            std::time::Duration::from_secs(20),
            "the Open dialog",
            || (changed_pixels() > 5000).then_some(()),
        );
        std::thread::sleep(std::time::Duration::from_millis(300));
    };
    // Escape closes it again (although its text field has the focus).
    open_dialog();
    x.key(&reopened, "Escape");
    x.wait_for(
        std::time::Duration::from_secs(20),
        "Escape to close the Open dialog",
        || (changed_pixels() < 500).then_some(()),
    );
    // Type only once the dialog is on screen (it takes its text field's focus when shown).
    open_dialog();
    x.xdotool(&["type", "--delay", "20", "other.toml"]);
    x.xdotool(&["key", "Return"]);
    // The window reports the outcome of the open (on screen and on stderr), after "reading
    // other.toml ..." (the file is read on a thread of its own).
    x.wait_for(
        std::time::Duration::from_secs(20),
        "the window to report opening other.toml",
        || {
            let printed = reopened.printed();
            printed
                .lines()
                .any(|l| l.starts_with("rprpr: opened") || l.contains("cannot"))
                .then_some(())
        },
    );
    let report = reopened.printed();
    assert!(
        report
            .lines()
            .any(|l| l.starts_with("rprpr: opened") && l.ends_with("other.toml")),
        "typing other.toml and Return did not open it; the window said:\n{report}"
    );
    // Opening a file makes it the save target: Ctrl S now writes other.toml.
    let before = std::fs::metadata(&other).unwrap().modified().unwrap();
    x.key(&reopened, "ctrl+s");
    let written = x.wait_for(
        std::time::Duration::from_secs(20),
        "other.toml to be saved",
        || {
            let m = std::fs::metadata(&other).ok()?.modified().ok()?;
            (m > before)
                .then(|| rprpr::scene::read(&other).ok())
                .flatten()
        },
    );
    assert_eq!(written.name, "opened-by-ctrl-o");
    assert_eq!(written.design, scene.design);
    close_cleanly(reopened);
}

/// The pixels of `img` inside `rect` (left, top, right, bottom) in egui's warning colour of the
/// dark theme (orange, 255 143 0), within the antialiasing's blend towards the background.
fn warning_pixels(img: &image::RgbImage, rect: [f32; 4]) -> usize {
    let (w, h) = img.dimensions();
    let x0 = rect[0].max(0.0) as u32;
    let y0 = rect[1].max(0.0) as u32;
    let x1 = (rect[2].ceil() as u32).min(w);
    let y1 = (rect[3].ceil() as u32).min(h);
    (y0..y1)
        .flat_map(|y| (x0..x1).map(move |x| (x, y)))
        .filter(|&(x, y)| {
            let [r, g, b] = img.get_pixel(x, y).0;
            r > 200 && (100..=170).contains(&g) && b < 60
        })
        .count()
}

/// Checks that the window's pose `got` `(y, phi)` is `want` within `tolerance`, saying `what`
/// should have put it there.
fn assert_pose(got: [f64; 2], want: [f64; 2], tolerance: f64, what: &str) {
    assert!(
        within(got, want, tolerance),
        "the window shows (y, phi) = {got:?}; {what} gives {want:?}"
    );
}

/// Clicks at `at` and checks that the window then shows solution `k` of `frame` (`what` says
/// what the click was on).
fn click_shows_solution(
    x: &XSession,
    window: &AppWindow,
    at: [f32; 2],
    frame: &Frame,
    k: usize,
    what: &str,
) {
    x.click(window, at);
    let want = frame.solutions[k];
    assert_pose(
        start_pose(&x.save_scene(window)),
        [want.y.re, want.phi.re],
        1e-6,
        what,
    );
}

/// The y-plane view's mapping in the layout `l`, and where it draws each solution of `frame`.
fn y_plane_markers(frame: &Frame, l: &Layout) -> (Mapping, Vec<[f32; 2]>) {
    let rect = l.rect_of(Panel::YPlane).unwrap();
    let m = picking::y_plane_mapping(frame, rect, l.pixels_per_point);
    let markers = picks::y_plane_points(frame, &m);
    (m, markers)
}

/// Twelve turns of the wheel down over the controls, in the window and in the replayed
/// controls alike, then a wait for a still screen, as a person looks before clicking: egui
/// drops a click that comes while the content is still sliding under the pointer (measured: a
/// click 0.1 s after the last wheel step did nothing, one a second later worked).
fn scroll_controls_to_the_bottom(x: &XSession, window: &AppWindow, controls: &mut Controls) {
    let l = layout(&controls.state);
    let panel = l.rect_of(Panel::Controls).unwrap();
    let over = [panel.x + 0.5 * panel.w, panel.y + 0.8 * panel.h];
    x.move_to(
        window,
        over,
        &[
            "sleep", "0.1", "click", "--repeat", "12", "--delay", "30", "5",
        ],
    );
    controls.wheel_down(over, 12);
    x.wait_until_still("the controls to stop scrolling");
}

#[test]
fn the_plan_buttons_give_a_reason_in_sight_then_plan_and_play_a_loop() {
    let (x, window, state, l) = preset_session("plan", "encircle-lambda-pi");
    let start = state.solutions()[state.selected()];
    let panel = l.rect_of(Panel::Controls).unwrap();
    let mut controls = Controls::new(state, W, H);
    let before = x.window_pixels(W, H);

    // On this window the planner's controls lie below the fold: scroll down to them.
    scroll_controls_to_the_bottom(&x, &window, &mut controls);
    // AM1 to AM2 (the goal the controls start with) by encircling: λπ swaps AM1 and AM4, so
    // the planner refuses and says why.
    let encircle = controls.find("Encircle").centre();
    x.click(&window, encircle);
    controls.click(encircle);
    controls.wait_for_text(Duration::from_secs(20), |t| {
        t.starts_with("for this design λπ can be encircled and swaps AM1 and AM4")
    });
    // The reason lies below the buttons, beyond the panel's bottom: the controls scroll it
    // into sight, and the window shows it there.
    controls.settle();
    let reason = controls.wait_for_text(Duration::ZERO, |t| t.starts_with("for this design λπ"));
    assert!(
        reason.rect[3] <= panel.y + panel.h + 1.0 && reason.rect[1] >= panel.y,
        "the reason {:?} is outside the controls panel {panel:?}",
        reason.rect
    );
    assert_eq!(
        warning_pixels(&before, reason.rect),
        0,
        "the place of the reason was orange before the click"
    );
    x.wait_for(
        Duration::from_secs(20),
        "the planner's reason in sight",
        || (warning_pixels(&x.window_pixels(W, H), reason.rect) > 100).then_some(()),
    );

    // AM4 as the goal from the drop-down, then Encircle again: a loop around λπ, played.
    let goal = controls.find("AM2").centre();
    x.click(&window, goal);
    controls.click(goal);
    let am4 = controls.find("AM4").centre();
    x.click(&window, am4);
    controls.click(am4);
    let encircle = controls.find("Encircle").centre();
    x.click(&window, encircle);
    controls.click(encircle);
    controls.wait_for_text(Duration::from_secs(20), |t| {
        t == "AM1 → AM4: encircling λπ (loop verified by the tracker)"
    });
    assert!(
        controls.state.is_playing(),
        "the planned loop does not play"
    );
    let duration = controls.state.scene_duration().unwrap();
    controls.state.advance_to(duration + 1.0);
    let expected = controls.state.solutions()[controls.state.selected()];
    // The window plays it in real time (more slowly on a loaded machine); once it has ended,
    // the saved scene is the plan's, in the mode the tracker ends in.
    let want = [expected.y.re, expected.phi.re];
    let at_end = |s: &Scene| {
        let p = start_pose(s);
        within(p, want, 1e-6)
    };
    let limit = Duration::from_secs_f64(4.0 * duration + 60.0);
    let saved = save_until(&x, &window, limit, "the loop's end", at_end);
    assert_eq!(saved.name, "plan-am1-to-am4");
    let got = start_pose(&saved);
    assert!(
        (got[1] - start.phi.re).abs() > 0.05,
        "the loop left the mode as it was: {:?} -> {got:?}",
        [start.y.re, start.phi.re]
    );
    close_cleanly(window);
}

/// Clicks the text `text` of the controls in the window and in the replayed controls alike,
/// and waits until the window has drawn what the click did (a still screen): a menu item
/// clicked before its menu is on the screen would land on what lies under it.
fn click_text(x: &XSession, window: &AppWindow, controls: &mut Controls, text: &str) {
    click_text_and_go(x, window, controls, text);
    x.wait_until_still(&format!("the click on '{text}' to be drawn"));
}

/// [`click_text`] for a click that sets something moving (Run, Play path): the screen will
/// not stand still, so the test waits for what it expects itself.
fn click_text_and_go(x: &XSession, window: &AppWindow, controls: &mut Controls, text: &str) {
    let at = controls.find(text).centre();
    x.click(window, at);
    controls.click(at);
}

#[test]
fn the_menus_tabs_and_number_boxes_work_under_the_mouse() {
    let (x, window, state, _) = preset_session("widgets", "encircle-lambda-pi");
    let mut controls = Controls::new(state, W, H);
    // A preset from the Presets menu.
    click_text(&x, &window, &mut controls, "Presets");
    click_text(&x, &window, &mut controls, "crossing");
    // The Geometry tab; a1 typed into its number box.
    click_text(&x, &window, &mut controls, "Geometry");
    let a1 = controls.right_of("a1");
    assert!(
        a1.text.trim().parse::<f64>().is_ok(),
        "a1's number box reads '{}'",
        a1.text
    );
    x.click(&window, a1.centre());
    controls.click(a1.centre());
    x.xdotool(&["type", "--delay", "40", "0.3"]);
    x.xdotool(&["key", "Return"]);
    controls.type_and_enter("0.3");
    assert_eq!(controls.state.design().a1, 0.3, "the replay did not type");
    // Solution 3 from the Kinematics tab's "Show:" row.
    click_text(&x, &window, &mut controls, "Kinematics");
    let third = controls.right_of("Show:");
    assert_eq!(third.text, "1");
    let three = controls.find("3").centre();
    x.click(&window, three);
    controls.click(three);
    assert_eq!(controls.state.selected(), 2);
    // The time plots from the View menu (a checkbox: the menu stays open until View is
    // clicked again). They take room from the controls, which then scroll.
    click_text(&x, &window, &mut controls, "View");
    click_text(&x, &window, &mut controls, "Time plots (P)");
    click_text(&x, &window, &mut controls, "View");
    // Saved from the File menu, not with Ctrl S.
    let path = x.dir.join("rprpr-scene-1.toml");
    assert!(!path.exists());
    click_text(&x, &window, &mut controls, "File");
    // Only in the window: the replay would save a file of its own.
    x.click(&window, controls.find("Save (Ctrl S)").centre());
    let saved = x.wait_for(Duration::from_secs(20), "the saved scene", || {
        rprpr::scene::read(&path).ok()
    });
    assert_eq!(saved.name, "crossing");
    assert_eq!(saved.animation.view.plots, Some(true));
    assert_eq!(saved.design.a1, 0.3);
    let expected = controls.state.solutions()[2];
    let got = start_pose(&saved);
    assert_pose(got, [expected.y.re, expected.phi.re], 1e-6, "solution 3");
    close_cleanly(window);
}

#[test]
fn play_path_plays_loop_u_and_swaps_the_mode() {
    let (x, window, state, _) = preset_session("play", "encircle-lambda-pi");
    let start = start_pose(&state.to_scene().unwrap());
    let mut controls = Controls::new(state, W, H);
    scroll_controls_to_the_bottom(&x, &window, &mut controls);
    click_text_and_go(&x, &window, &mut controls, "Play path");
    assert!(
        controls.state.is_playing(),
        "Play path did not start the replayed path"
    );
    assert_eq!(controls.find("Stop").text, "Stop");
    let duration = controls.state.scene_duration().unwrap();
    controls.state.advance_to(duration);
    let expected = start_pose(&controls.state.to_scene().unwrap());
    assert!(
        (expected[1] - start[1]).abs() > 0.05,
        "loop u must swap the mode: {start:?} -> {expected:?}"
    );
    let at_end = |s: &Scene| {
        let p = start_pose(s);
        within(p, expected, 1e-6)
    };
    let limit = Duration::from_secs_f64(4.0 * duration + 60.0);
    let saved = save_until(&x, &window, limit, "the path's end", at_end);
    assert_pose(
        start_pose(&saved),
        expected,
        1e-6,
        "the tracker at the path's end",
    );
    close_cleanly(window);
}

#[test]
fn run_in_the_control_tab_carries_the_robot_through_the_singularity() {
    // Fig. 8: the preset opens in the Control tab with its reflected PD reference; a click on
    // Run, and inertia carries the robot through the singularity into another mode, where the
    // PD control holds it.
    let (x, window, state, _) = preset_session("run", "singular-transition");
    let start = start_pose(&state.to_scene().unwrap());
    let mut controls = Controls::new(state, W, H);
    click_text_and_go(&x, &window, &mut controls, "Run");
    assert!(
        controls.state.is_running(),
        "Run did not start the replayed dynamics"
    );
    // The same dynamics in the test: settled long before 8 s (checked against 12 s).
    controls.state.advance_to(8.0);
    let settled = start_pose(&controls.state.to_scene().unwrap());
    controls.state.advance_to(12.0);
    let later = start_pose(&controls.state.to_scene().unwrap());
    assert!(
        within(settled, later, 1e-4),
        "not settled at 8 s: {settled:?} then {later:?}"
    );
    assert!(
        (settled[1] - start[1]).abs() > 0.5,
        "the simulation stays in the starting mode: {start:?} -> {settled:?}"
    );
    // The window runs it in real time (more slowly when frames take over 0.1 s): saved again
    // and again until it has settled, at rest in the pose the same dynamics settle in.
    let at_rest = motion(&controls.state.to_scene().unwrap());
    assert!(
        at_rest[2].abs() < 1e-3 && at_rest[3].abs() < 1e-3,
        "{at_rest:?}"
    );
    let rest = |s: &Scene| {
        let m = motion(s);
        (m[0] - settled[0]).abs() < 1e-3
            && (m[1] - settled[1]).abs() < 1e-3
            && m[2].abs() < 1e-2
            && m[3].abs() < 1e-2
    };
    let saved = save_until(
        &x,
        &window,
        Duration::from_secs(90),
        "the robot to settle",
        rest,
    );
    // Long after the scene's 3 s, its last caption still says what happened: the strip at the
    // top holds its text (light pixels on the dark background), as the replay says.
    assert_eq!(
        controls.state.caption.as_deref(),
        Some("Inertia carried the robot through the singularity: AM1 became AM2")
    );
    let strip = layout(&controls.state).caption_strip.unwrap();
    let screen = x.window_pixels(W, H);
    let text_pixels = (0..strip.h as u32)
        .flat_map(|py| (0..W).map(move |px| (px, py)))
        .filter(|&(px, py)| screen.get_pixel(px, py).0.iter().all(|&c| c > 180))
        .count();
    assert!(
        text_pixels > 200,
        "the caption strip is empty after the scene's end ({text_pixels} light pixels)"
    );
    assert_pose(start_pose(&saved), settled, 1e-3, "the settled dynamics");
    close_cleanly(window);
}

#[test]
fn the_help_fits_a_short_window_with_its_title_and_close_button_in_sight() {
    // 1280 x 720 is shorter than the list of shortcuts: the list scrolls inside the help
    // window, and its title bar (with the close button) stays on the screen.
    let (x, window, mut state, _) = preset_session("help", "encircle-lambda-pi");
    x.key(&window, "F1");
    state.show_help = true;
    let mut controls = Controls::new(state.clone(), W, H);
    controls.settle();
    let title = controls.find("Shortcuts");
    assert!(
        title.rect[1] > 0.0 && title.rect[3] < H as f32,
        "the help's title {:?} is off the {W} x {H} window",
        title.rect
    );
    // The window shows the help as the offscreen renderer draws the same state.
    x.wait_until_still("the help to be drawn");
    let screen = x.window_pixels(W, H);
    let mut renderer =
        rprpr::app::offscreen::AppRenderer::new(rprpr::render::BackendPreference::default())
            .unwrap();
    let rgba = renderer.render(&mut state, W, H).unwrap();
    let expected = image::RgbImage::from_fn(W, H, |px, py| {
        let i = ((py * W + px) * 4) as usize;
        image::Rgb([rgba[i], rgba[i + 1], rgba[i + 2]])
    });
    let off = differing(&screen, &expected);
    assert!(
        off < (W * H / 200) as usize,
        "{off} pixels differ between the window with its help and the same state rendered"
    );
    // F1 again closes it.
    x.key(&window, "F1");
    x.wait_for(Duration::from_secs(20), "F1 to close the help", || {
        (differing(&x.window_pixels(W, H), &expected) > (W * H / 20) as usize).then_some(())
    });
    close_cleanly(window);
}

#[test]
fn a_recording_path_typed_into_the_view_menu_is_where_the_window_records() {
    // The View menu's field takes a click and a typed path (egui's menus used to close on the
    // click, before anything could be typed), its letters are not shortcuts ("p" of "clip"
    // would toggle the time plots), and Start recording records there.
    let (x, window, state, _) = preset_session("recpath", "encircle-lambda-pi");
    let mut controls = Controls::new(state, W, H);
    click_text(&x, &window, &mut controls, "View");
    let field = controls.find("rprpr-recording-N.gif").centre();
    x.click(&window, field);
    controls.click(field);
    x.xdotool(&["type", "--delay", "40", "clip.gif"]);
    controls.frame(vec![egui::Event::Text("clip.gif".into())]);
    controls.frame(Vec::new());
    assert_eq!(controls.state.recording.target, "clip.gif");
    // Start, only in the window (the replay would record too), then Ctrl R stops it once the
    // red REC button is on the screen (so at least the frame showing it is recorded).
    x.click(&window, controls.find("Start recording (Ctrl R)").centre());
    wait_for_rec(&x);
    x.key(&window, "ctrl+r");
    let path = x.dir.join("clip.gif");
    let frames = x.wait_for(Duration::from_secs(30), "the recording", || {
        let text = common::ffprobe_stream(&path, "nb_read_frames,width,height")?;
        let fields: Vec<u32> = text.split(',').filter_map(|f| f.parse().ok()).collect();
        (fields.len() == 3).then_some(fields)
    });
    assert_eq!(
        &frames[..2],
        &[W, H],
        "clip.gif is not of the window: {frames:?}"
    );
    // An idle window draws (and records) only the frames that change: a few here.
    assert!(frames[2] >= 1, "clip.gif holds no frame");
    let saved = x.save_scene(&window);
    assert_ne!(
        saved.animation.view.plots,
        Some(true),
        "typing the path toggled the time plots"
    );
    close_cleanly(window);
}

#[test]
fn f12_writes_a_screenshot_of_the_window() {
    let x = XSession::start("f12", 1600, 900);
    let window = open_preset(&x, "encircle-lambda-pi");
    x.key(&window, "F12");
    let path = x.dir.join("rprpr-screenshot-1.png");
    let shot = x.wait_for(std::time::Duration::from_secs(20), "the screenshot", || {
        image::open(&path).ok().map(|i| i.to_rgb8())
    });
    assert_eq!(shot.dimensions(), (W, H));
    // It is what the screen shows (the controls now say where the screenshot went).
    let screen = x.window_pixels(W, H);
    let l = layout(&opened("encircle-lambda-pi"));
    let from_screen = differing_outside_controls(&shot, &screen, &l);
    assert!(
        from_screen < (W * H / 500) as usize,
        "{from_screen} pixels differ between the screenshot and the screen"
    );
    // Ctrl Shift S and File → Screenshot write the next two, of the screen too.
    let mut controls = Controls::new(opened("encircle-lambda-pi"), W, H);
    for (n, how) in [(2, "Ctrl Shift S"), (3, "File → Screenshot")] {
        if n == 2 {
            x.key(&window, "ctrl+shift+s");
        } else {
            click_text(&x, &window, &mut controls, "File");
            x.click(
                &window,
                controls.find("Screenshot of the window (F12)").centre(),
            );
        }
        let path = x.dir.join(format!("rprpr-screenshot-{n}.png"));
        let shot = x.wait_for(Duration::from_secs(20), how, || {
            image::open(&path).ok().map(|i| i.to_rgb8())
        });
        assert_eq!(shot.dimensions(), (W, H), "{how}");
        let off = differing_outside_controls(&shot, &x.window_pixels(W, H), &l);
        assert!(
            off < (W * H / 500) as usize,
            "{off} pixels differ between {how}'s screenshot and the screen"
        );
    }
    close_cleanly(window);
    // And `rprpr render` of the same state agrees with it.
    let reference = render_window(&x, &["--preset", "encircle-lambda-pi"]);
    let from_render = differing(&shot, &reference);
    assert!(
        from_render < (W * H / 200) as usize,
        "{from_render} pixels differ between the screenshot and render --panel all"
    );
    assert!(
        shot.pixels()
            .map(|p| p.0)
            .collect::<std::collections::HashSet<_>>()
            .len()
            > 200,
        "the screenshot is nearly uniform"
    );
}

#[test]
fn the_window_honours_the_display_scale_factor() {
    // A display set to 200 % (winit's scale factor 2, here from WINIT_X11_SCALE_FACTOR as a
    // desktop's Xft.dpi would give it): text and lines twice as large, exactly as
    // `render --scale-factor 2` draws the same window.
    let x = XSession::start("scale", 1920, 1080);
    let window = x.open_with_env(
        &["--preset", "encircle-lambda-pi", "--size", "1920x1080"],
        &[("WINIT_X11_SCALE_FACTOR", "2")],
    );
    let shot = x.window_pixels(1920, 1080);
    close_cleanly(window);
    let whole_window = [
        "--panel",
        "all",
        "--preset",
        "encircle-lambda-pi",
        "--size",
        "1920x1080",
    ];
    let reference = render_png(
        &x.dir,
        "reference.png",
        &[&whole_window[..], &["--scale-factor", "2"]].concat(),
    );
    let differing_200 = differing(&shot, &reference);
    assert!(
        differing_200 < (1920 * 1080 / 200) as usize,
        "{differing_200} pixels differ between the window at 200 % and render --scale-factor 2"
    );
    // And that is not the 100 % picture.
    let plain = render_png(&x.dir, "plain.png", &whole_window);
    let from_plain = differing(&shot, &plain);
    assert!(
        from_plain > (1920 * 1080 / 20) as usize,
        "the window at 200 % looks like the 100 % picture"
    );
}

#[test]
fn sigterm_closes_a_window_that_is_writing_a_file() {
    // While a file is being written (here the window's own recording) a signal only sets a
    // flag, so that the file is finished or removed rather than left half written; the idle
    // window must still notice it and close.
    let x = XSession::start("sigterm", 1600, 900);
    let window = open_preset_with(&x, "encircle-lambda-pi", &["--record", "rec.gif"]);
    // The recording starts with the first frames: under way once its REC button shows.
    wait_for_rec(&x);
    let Some((status, printed)) =
        window.signal_and_wait("TERM", std::time::Duration::from_secs(30))
    else {
        panic!("the window did not close within 30 s of SIGTERM while recording");
    };
    assert_eq!(status.code(), Some(143), "{printed}");
    assert!(printed.contains("interrupted"), "{printed}");
    assert!(!printed.contains("panicked"), "{printed}");
    // Interrupted outputs are never left under their name, nor as temporary files.
    let left: Vec<String> = std::fs::read_dir(&x.dir)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains("rec"))
        .collect();
    assert!(left.is_empty(), "left behind: {left:?}");
}

/// Waits until the controls on the screen show the red REC button of a recording under way:
/// its text's colour, 235, 70, 70, within 30 (a solution's vermillion text, 213, 94, 0, is not
/// it).
fn wait_for_rec(x: &XSession) {
    let c = layout(&opened("encircle-lambda-pi"))
        .rect_of(Panel::Controls)
        .unwrap();
    let red = || {
        x.window_pixels(W, H)
            .enumerate_pixels()
            .filter(|(px, py, _)| c.contains([*px as f32 + 0.5, *py as f32 + 0.5]))
            .filter(|(_, _, p)| {
                p[0].abs_diff(235) <= 30 && p[1].abs_diff(70) <= 30 && p[2].abs_diff(70) <= 30
            })
            .count()
    };
    x.wait_for(Duration::from_secs(30), "the REC button", || {
        (red() > 40).then_some(())
    });
}

/// The line under the menus once the window has saved its first scene, shown by the replayed
/// controls too (it moves what lies below it by a line).
fn as_saved(controls: &mut Controls) {
    controls.state.recording.message = Some("scene saved to rprpr-scene-1.toml".into());
    controls.settle();
}

/// The motion a saved scene starts in: `[y, phi, y_dot, phi_dot]`.
fn motion(scene: &Scene) -> [f64; 4] {
    let s = scene.start_state().unwrap();
    [s.y, s.phi, s.y_dot, s.phi_dot]
}

/// Ctrl S, again and again, until the saved scene satisfies `wanted`: the window's state is
/// polled, never waited for by the clock. Fails after `limit`, naming the last motion saved.
fn save_until(
    x: &XSession,
    window: &AppWindow,
    limit: Duration,
    what: &str,
    mut wanted: impl FnMut(&Scene) -> bool,
) -> Scene {
    let start = std::time::Instant::now();
    loop {
        let scene = x.save_scene(window);
        if wanted(&scene) {
            return scene;
        }
        if start.elapsed() > limit {
            let shot = x.dir.join("timed-out.png");
            let _ = x.screenshot(&shot);
            panic!(
                "timed out waiting for {what}; the last saved scene starts at {:?} (the screen: {})",
                motion(&scene),
                shot.display()
            );
        }
        std::thread::sleep(Duration::from_millis(150));
    }
}

/// Saves until two saves in a row hold the same motion (the window's clock stands still), and
/// returns it.
fn save_until_still(x: &XSession, window: &AppWindow, what: &str) -> [f64; 4] {
    let mut last: Option<[f64; 4]> = None;
    let scene = save_until(x, window, Duration::from_secs(60), what, |s| {
        let now = motion(s);
        let same = last == Some(now);
        last = Some(now);
        same
    });
    motion(&scene)
}

/// Checks that the saved motion is the replayed state's, to rounding.
fn assert_motion(saved: &Scene, expected: &AppState, what: &str) {
    let (got, want) = (motion(saved), motion(&expected.to_scene().unwrap()));
    assert!(
        got.iter().zip(want).all(|(g, w)| (g - w).abs() < 1e-9),
        "after {what} the window is at {got:?}; the replayed state is at {want:?}"
    );
}

/// The text of the replayed controls nearest to the right of `of` on its row: the second
/// number box of a row such as "reference".
fn right_of_text(controls: &Controls, of: &controls::DrawnText) -> controls::DrawnText {
    let row = (of.rect[1] + of.rect[3]) / 2.0;
    controls
        .texts()
        .iter()
        .filter(|t| t.rect[0] > of.rect[2] && t.rect[1] <= row && row <= t.rect[3])
        .filter(|t| t.text.trim().parse::<f64>().is_ok())
        .min_by(|a, b| a.rect[0].total_cmp(&b.rect[0]))
        .cloned()
        .unwrap_or_else(|| panic!("nothing to the right of '{}'", of.text))
}

/// Clicks the number box `at` in the window and in the replay, types `value` and Return.
fn type_into(x: &XSession, window: &AppWindow, controls: &mut Controls, at: [f32; 2], value: &str) {
    // The box becomes an edit field a frame after the click; keys that arrive before it is
    // drawn go to the shortcuts instead (digits choose a solution, "." steps). So type only
    // once the box around `at` has changed on the screen and settled.
    let around = rprpr::render::Rect::new(at[0] - 40.0, at[1] - 14.0, 80.0, 28.0);
    let before = x.window_pixels(W, H);
    x.click(window, at);
    controls.click(at);
    x.wait_for(
        Duration::from_secs(30),
        "the number box to become an edit field",
        || (differing_in(&x.window_pixels(W, H), &before, around) > 20).then_some(()),
    );
    x.wait_until_still("the edit field to settle");
    x.xdotool(&["type", "--delay", "40", value]);
    x.xdotool(&["key", "Return"]);
    controls.type_and_enter(value);
    x.wait_until_still("the typed number to be taken");
}

/// The number a number box shows ("1.2345 m" -> 1.2345).
fn number_in(text: &controls::DrawnText) -> f64 {
    let n = text.text.split_whitespace().next().unwrap_or_default();
    n.parse()
        .unwrap_or_else(|_| panic!("the number box reads '{}'", text.text))
}

#[test]
fn step_run_pause_and_reset_work_by_button_and_by_key_in_the_control_tab() {
    // Fig. 8 opens in the Control tab. Step (the button, → and .) advances the paused
    // simulation by one 1/60 s frame each, exactly as the same calls on the replayed state;
    // Run and Space start it, Pause and Space stop it (the window's clock then stands still),
    // Reset and Home take it back to its start. The saved scene holds the motion (pose and
    // velocities) the window shows.
    let (x, window, state, _) = preset_session("step", "singular-transition");
    assert_eq!(state.tab, Tab::Control);
    let start = motion(&state.to_scene().unwrap());
    let mut controls = Controls::new(state, W, H);
    click_text(&x, &window, &mut controls, "Step");
    let one = x.save_scene(&window);
    as_saved(&mut controls);
    assert_motion(&one, &controls.state, "the Step button");
    assert_ne!(motion(&one), start, "Step did not move the simulation");
    let mut last = motion(&one);
    for key in ["Right", "period"] {
        x.key(&window, key);
        controls.state.step();
        let saved = x.save_scene(&window);
        assert_motion(&saved, &controls.state, key);
        assert_ne!(motion(&saved), last, "{key} did not step");
        last = motion(&saved);
    }
    // Run, then Pause (the same button, relabelled).
    click_text_and_go(&x, &window, &mut controls, "Run");
    save_until(&x, &window, Duration::from_secs(30), "Run to move", |s| {
        motion(s) != last
    });
    click_text(&x, &window, &mut controls, "Pause");
    let paused = save_until_still(&x, &window, "Pause to stop the clock");
    assert_ne!(paused, last, "the simulation did not run");
    click_text(&x, &window, &mut controls, "Reset");
    assert_eq!(
        motion(&x.save_scene(&window)),
        start,
        "Reset did not go back"
    );
    // Space runs and pauses, Home resets.
    x.key(&window, "space");
    save_until(&x, &window, Duration::from_secs(30), "Space to run", |s| {
        motion(s) != start
    });
    x.key(&window, "space");
    let paused = save_until_still(&x, &window, "Space to pause");
    assert_ne!(paused, start);
    x.key(&window, "Home");
    assert_eq!(motion(&x.save_scene(&window)), start, "Home did not reset");

    // The number boxes: mass, kp and the reference, typed.
    let mass = controls.right_of("mass");
    type_into(&x, &window, &mut controls, mass.centre(), "2.5");
    // The rest lie below the fold of this window.
    scroll_controls_to_the_bottom(&x, &window, &mut controls);
    let kp = controls.right_of("kp");
    type_into(&x, &window, &mut controls, kp.centre(), "321");
    let first = controls.right_of("reference");
    let second = right_of_text(&controls, &first);
    let (r1, r2) = (number_in(&first) + 0.05, number_in(&second) - 0.04);
    type_into(
        &x,
        &window,
        &mut controls,
        first.centre(),
        &format!("{r1:.3}"),
    );
    type_into(
        &x,
        &window,
        &mut controls,
        second.centre(),
        &format!("{r2:.3}"),
    );
    assert_eq!(controls.state.params.mass, 2.5, "the replay did not type");
    let saved = x.save_scene(&window);
    assert_eq!(saved.dynamics.mass, 2.5);
    assert_eq!(saved.dynamics.kp, 321.0);
    let keys = saved.reference.keyframes();
    assert_eq!(keys.len(), 1, "a typed reference is one keyframe: {keys:?}");
    let want = [format!("{r1:.3}"), format!("{r2:.3}")].map(|v| v.parse::<f64>().unwrap());
    assert!(
        within([keys[0].l1, keys[0].l2], want, 1e-9),
        "reference {:?}, typed {want:?}",
        [keys[0].l1, keys[0].l2]
    );
    close_cleanly(window);
}

#[test]
fn the_l1_and_l2_sliders_and_number_boxes_set_the_joints() {
    // The Kinematics tab's rows: a number typed into l1's box, a click on l2's slider and on
    // l1's (the value under the pointer, as the same egui code gives it on the replayed
    // state), then a number typed into l2's box. The joints the window saves are those.
    let (x, window, state, _) = preset_session("sliders", "encircle-lambda-pi");
    let mut controls = Controls::new(state, W, H);
    let check = |x: &XSession, controls: &Controls, what: &str| {
        let got = start_joints(&x.save_scene(&window));
        let want = controls.state.joints();
        assert!(
            within(got, want, 1e-6),
            "after {what} the window's joints are {got:?}; the replay's {want:?}"
        );
        got
    };
    let before = controls.state.joints();
    x.save_scene(&window);
    as_saved(&mut controls);
    let l1_box = controls.right_of("l1");
    let typed = format!("{:.4}", number_in(&l1_box) + 0.03);
    type_into(&x, &window, &mut controls, l1_box.centre(), &typed);
    let got = check(&x, &controls, "typing l1");
    assert!((got[0] - typed.parse::<f64>().unwrap()).abs() < 1e-6);
    assert!((got[1] - before[1]).abs() < 1e-6, "typing l1 moved l2");
    // A click on each slider a few pixels right of its handle (where the handle is follows
    // from the value's share of the rail, between the row's label and its number box).
    for (row, other) in [("l2", 0), ("l1", 1)] {
        let label = controls.find(row);
        let number = controls.right_of(row);
        let top = 3.0 * controls.state.design().scale() + 1.0;
        let value = controls.state.joints()[1 - other];
        let (left, right) = (label.rect[2] + 12.0, number.rect[0] - 12.0);
        let handle = left + (right - left) * (value / top) as f32;
        let at = whole([handle + 8.0, (number.rect[1] + number.rect[3]) / 2.0]);
        let was = controls.state.joints();
        // Held, as a hand holds a button, until the row shows the new value, and released
        // only then; the pointer leaves (for Ctrl S) only once the release is drawn. On a
        // loaded machine one slow frame can take in the press, the release and the move away
        // together, and egui then takes the slider's value where the pointer ended (far left,
        // l = 0), so each step waits for the screen instead of a fixed time.
        let strip = rprpr::render::Rect::new(
            label.rect[0],
            number.rect[1],
            number.rect[2] - label.rect[0],
            number.rect[3] - number.rect[1],
        );
        let before = x.window_pixels(W, H);
        x.move_to(&window, at, &["sleep", "0.1", "mousedown", "1"]);
        x.wait_for(
            Duration::from_secs(30),
            &format!("{row}'s slider to follow the pressed pointer"),
            || (differing_in(&x.window_pixels(W, H), &before, strip) > 20).then_some(()),
        );
        x.wait_until_still(&format!("{row}'s slider to settle under the pointer"));
        x.xdotool(&["mouseup", "1"]);
        x.wait_until_still(&format!("the release on {row}'s slider to be drawn"));
        controls.click(at);
        let now = controls.state.joints();
        assert!(
            (now[1 - other] - was[1 - other]).abs() > 1e-3 && now[other] == was[other],
            "the replayed click on {row}'s slider moved the joints {was:?} -> {now:?}"
        );
        check(&x, &controls, &format!("a click on {row}'s slider"));
    }
    let l2_box = controls.right_of("l2");
    let typed = format!("{:.4}", number_in(&l2_box) - 0.02);
    type_into(&x, &window, &mut controls, l2_box.centre(), &typed);
    let got = check(&x, &controls, "typing l2");
    assert!((got[1] - typed.parse::<f64>().unwrap()).abs() < 1e-6);
    close_cleanly(window);
}

/// How many pixels inside `rect` differ ([`xsession::differs`]) between `a` and `b`.
fn differing_in(a: &image::RgbImage, b: &image::RgbImage, rect: rprpr::render::Rect) -> usize {
    a.enumerate_pixels()
        .filter(|(px, py, _)| rect.contains([*px as f32 + 0.5, *py as f32 + 0.5]))
        .filter(|(px, py, p)| xsession::differs(p, b.get_pixel(*px, *py)))
        .count()
}

#[test]
fn the_view_menu_clears_the_trail_resets_the_cylinder_and_switches_the_theme() {
    let (x, window, state, l) = preset_session("viewmenu", "encircle-lambda-pi");
    // A trail: the joint point dragged round three sides of a square; and the cylinder
    // orbited.
    let m = joint_mapping(&state);
    let [l1, l2] = state.joints();
    let p0 = whole(m.to_px(l1, l2));
    let mut path: Vec<[f32; 2]> = (1..=10).map(|i| [p0[0] + 4.0 * i as f32, p0[1]]).collect();
    path.extend((1..=10).map(|i| [p0[0] + 40.0, p0[1] - 4.0 * i as f32]));
    path.extend((1..=10).map(|i| [p0[0] + 40.0 - 4.0 * i as f32, p0[1] - 40.0]));
    x.drag(&window, p0, &path, 10);
    let cylinder = l.rect_of(Panel::Phi).unwrap();
    let from = whole([
        cylinder.x + 0.12 * cylinder.w,
        cylinder.y + 0.85 * cylinder.h,
    ]);
    let orbit: Vec<[f32; 2]> = (1..=10)
        .map(|i| [from[0] + 6.0 * i as f32, from[1] - 2.0 * i as f32])
        .collect();
    x.drag(&window, from, &orbit, 20);
    let dragged = x.save_scene(&window);
    let default_camera = rprpr::camera::CylinderCamera::default();
    let camera = |s: &Scene| {
        let k = s.animation.camera.first().expect("the camera is saved");
        [k.yaw, k.pitch, k.zoom]
    };
    let default = [
        f64::from(default_camera.yaw),
        f64::from(default_camera.pitch),
        f64::from(default_camera.zoom),
    ];
    assert_ne!(
        camera(&dragged),
        default,
        "the orbit did not turn the camera"
    );
    // The joint view as a fresh render of the saved state draws it: with no trail.
    let joint = l.rect_of(Panel::Joint).unwrap();
    let scene = x.dir.join("rprpr-scene-1.toml");
    let reference = render_window(&x, &[scene.to_str().unwrap()]);
    x.wait_until_still("the drags to be drawn");
    let with_trail = differing_in(&x.window_pixels(W, H), &reference, joint);
    let mut controls = Controls::new(opened("encircle-lambda-pi"), W, H);
    as_saved(&mut controls);
    click_text(&x, &window, &mut controls, "View");
    click_text(&x, &window, &mut controls, "Clear the trail");
    click_text(&x, &window, &mut controls, "View");
    x.wait_until_still("the trail to be cleared");
    let cleared = differing_in(&x.window_pixels(W, H), &reference, joint);
    assert!(
        with_trail > 150 && cleared * 10 < with_trail,
        "the joint view differs from a render with no trail in {with_trail} pixels before \
         'Clear the trail' and in {cleared} after"
    );
    // Reset the cylinder view; the theme button.
    click_text(&x, &window, &mut controls, "View");
    click_text(&x, &window, &mut controls, "Reset the cylinder view");
    click_text(&x, &window, &mut controls, "Light theme (T)");
    assert!(controls.find("Dark theme (T)").text.starts_with("Dark"));
    click_text(&x, &window, &mut controls, "View");
    let saved = x.save_scene(&window);
    assert_eq!(saved.animation.theme.as_deref(), Some("light"));
    let got = camera(&saved);
    assert!(
        got.iter().zip(default).all(|(g, d)| (g - d).abs() < 1e-6),
        "the camera is at {got:?} after 'Reset the cylinder view', not {default:?}"
    );
    assert_eq!(start_joints(&saved), start_joints(&dragged));
    close_cleanly(window);
}

/// The menu row's extent on the screen, in pixels from the left of "File" to the right of
/// "Presets" (the row wraps before "View" when the text grows), measured on the screen alone:
/// the columns of text (more than 60 from the band's commonest colour in a channel) between the
/// top of the controls panel and `bottom`, grouped into words (gaps over 8 pixels), from the
/// first word's left to the third's right.
fn menu_row_span(screen: &image::RgbImage, panel: rprpr::render::Rect, bottom: f32) -> f32 {
    let (top, bottom) = (panel.y as u32 + 2, bottom as u32);
    let (left, right) = (panel.x as u32 + 2, panel.right() as u32 - 2);
    let mut counts = std::collections::HashMap::new();
    for py in top..bottom {
        for px in left..right {
            *counts.entry(screen.get_pixel(px, py).0).or_insert(0usize) += 1;
        }
    }
    let ground = counts.into_iter().max_by_key(|(_, n)| *n).unwrap().0;
    let ink = |px: u32| {
        (top..bottom).any(|py| {
            let p = screen.get_pixel(px, py).0;
            p.iter().zip(ground).any(|(a, b)| a.abs_diff(b) > 60)
        })
    };
    let mut words: Vec<[u32; 2]> = Vec::new();
    for px in (left..right).filter(|&px| ink(px)) {
        match words.last_mut() {
            Some(w) if px - w[1] <= 8 => w[1] = px,
            _ => words.push([px, px]),
        }
    }
    assert!(words.len() >= 3, "the menu row shows {words:?}");
    (words[2][1] - words[0][0] + 1) as f32
}

/// Where the row under the menus (the "scene saved" line) begins in the replayed controls:
/// the bottom of the band [`menu_row_span`] looks in.
fn under_the_menus(controls: &Controls) -> f32 {
    controls.find("scene saved to rprpr-scene-1.toml").rect[1] - 2.0
}

#[test]
fn ctrl_plus_minus_and_zero_and_the_view_menus_size_buttons_scale_the_text_on_the_screen() {
    // On 1280 x 720 the text may grow to 120 % (the window must keep 960 x 600 points); each
    // step is 10 %, down to 50 %. Measured on the screen: the width of the menu row from
    // "File" to "Presets", which egui lays out in points.
    let (x, window, state, l) = preset_session("textsize", "encircle-lambda-pi");
    let panel = l.rect_of(Panel::Controls).unwrap();
    let max = frame::max_ui_scale(W, H, 1.0);
    assert!((max - 1.2).abs() < 1e-6, "{max}");
    let mut controls = Controls::new(state, W, H);
    x.save_scene(&window);
    as_saved(&mut controls);
    x.wait_until_still("the window to settle");
    let base = menu_row_span(&x.window_pixels(W, H), panel, under_the_menus(&controls));
    let replayed_base = controls.find("Presets").rect[2] - controls.find("File").rect[0];
    assert!(
        (base - replayed_base).abs() <= 3.0,
        "the menu row is {base} pixels wide on the screen, {replayed_base} as replayed"
    );
    // What the text size should be after each step, and the step.
    let steps: [(&str, f32); 9] = [
        ("ctrl+plus", 1.1),
        ("ctrl+plus", 1.2),
        ("ctrl+plus", 1.2),
        ("ctrl+0", 1.0),
        ("ctrl+minus", 1.0 / 1.1),
        ("ctrl+minus", 1.0 / 1.21),
        ("A+", 1.0 / 1.1),
        ("A−", 1.0 / 1.21),
        ("ctrl+0", 1.0),
    ];
    for (step, scale) in steps {
        if step.starts_with("ctrl") {
            x.key(&window, step);
            controls.state.ui_scale = scale;
            controls.settle();
        } else {
            click_text(&x, &window, &mut controls, "View");
            click_text(&x, &window, &mut controls, step);
            assert!(
                (controls.state.ui_scale - scale).abs() < 1e-4,
                "the replayed {step} gave {}",
                controls.state.ui_scale
            );
            click_text(&x, &window, &mut controls, "View");
        }
        // Saving, which the window does after every key before it, then a still screen.
        x.save_scene(&window);
        x.wait_until_still("the new text size to be drawn");
        let span = menu_row_span(&x.window_pixels(W, H), panel, under_the_menus(&controls));
        let ratio = span / base;
        assert!(
            (ratio - scale).abs() < 0.025,
            "after {step} the menu row is {span} pixels wide, {ratio:.3} times the {base} at \
             100 %; the text size should be {scale:.3}"
        );
    }
    close_cleanly(window);
}

#[test]
fn a_scene_file_clicked_in_the_open_dialog_opens() {
    // The dialog lists the .toml files of the window's folder. The replayed controls list the
    // test's own folder (the package's root), so the window's folder gets the same names, each
    // a scene of its own: the dialog is then laid out alike in both, and the replay says
    // where each name is drawn.
    let names = rprpr::app::scene_files::scene_files_in(std::path::Path::new("."), 30);
    assert!(!names.is_empty(), "the package root holds Cargo.toml");
    let x = XSession::start("openlist", 1600, 900);
    for (k, name) in names.iter().enumerate() {
        let mut scene = preset("crossing").unwrap();
        scene.name = format!("listed-{k}");
        std::fs::write(x.dir.join(name), rprpr::scene::to_toml(&scene)).unwrap();
    }
    let window = open_preset(&x, "encircle-lambda-pi");
    let mut controls = Controls::new(opened("encircle-lambda-pi"), W, H);
    let before = x.window_pixels(W, H);
    x.key(&window, "ctrl+o");
    controls.state.files.open_dialog = Some(String::new());
    controls.settle();
    x.wait_for(Duration::from_secs(20), "the Open dialog", || {
        (differing(&x.window_pixels(W, H), &before) > 5000).then_some(())
    });
    // The last name, clicked only in the window (the replay would open its own file).
    let k = names.len() - 1;
    let name = names[k].display().to_string();
    x.click(&window, controls.find(&name).centre());
    let line = window.wait_printed(&["rprpr: opened"]);
    assert!(line.ends_with(&name), "{line}");
    // It is the save target now: Ctrl S writes it anew.
    let path = x.dir.join(&names[k]);
    std::fs::remove_file(&path).unwrap();
    x.key(&window, "ctrl+s");
    let saved = x.wait_for(Duration::from_secs(20), "the opened file saved", || {
        rprpr::scene::read(&path).ok()
    });
    assert_eq!(saved.name, format!("listed-{k}"));
    close_cleanly(window);
}

#[test]
fn a_click_on_a_sphere_of_the_cylinder_and_one_in_the_design_map_act_in_the_window() {
    let (x, window, state, l) = preset_session("sphere", "encircle-lambda-pi");
    let ppp = l.pixels_per_point;
    let rect = l.rect_of(Panel::Phi).unwrap();
    let frame = state.frame();
    let spheres = picks::sphere_points(&frame, rect, ppp);
    // A real solution other than the shown one whose sphere stands apart from the others.
    let k = picks::standing_apart(&state, &spheres, rect)
        .next()
        .expect("a real solution's sphere stands apart");
    let what = format!("solution {}'s sphere", k + 1);
    click_shows_solution(&x, &window, whole(spheres[k]), &frame, k, &what);
    // The design map from the View menu, in the task space's place; a click near the design's
    // marker sets (a1, a2) there.
    let mut controls = Controls::new(opened("encircle-lambda-pi"), W, H);
    as_saved(&mut controls);
    click_text(&x, &window, &mut controls, "View");
    click_text(
        &x,
        &window,
        &mut controls,
        "Design map (instead of task space)",
    );
    click_text(&x, &window, &mut controls, "View");
    assert!(controls.state.show_design_map);
    let l = layout(&controls.state);
    let map_rect = l.rect_of(Panel::DesignMap).unwrap();
    let shown = controls.state.frame();
    let m = picking::design_map_mapping(&shown, map_rect, ppp);
    let d = shown.design;
    let marker = m.to_px(d.a1, d.a2);
    let at = whole([marker[0] + 14.0, marker[1] - 10.0]);
    let want = picking::design_in_map(&shown, map_rect, ppp, at, true).expect("on the map");
    x.wait_until_still("the design map to be drawn");
    x.click(&window, at);
    let saved = x.save_scene(&window);
    assert_eq!(saved.animation.view.design_map, Some(true));
    assert!(
        within([saved.design.a1, saved.design.a2], [want.a1, want.a2], 1e-9),
        "design {:?}, clicked {want:?}",
        saved.design
    );
    assert!(
        (saved.design.a1 - d.a1).abs() > 1e-3,
        "the click did not move a1"
    );
    assert_eq!([saved.design.b1, saved.design.b2], [d.b1, d.b2]);
    close_cleanly(window);
}

/// The last cursor the window said (with `--verbose`) it asked winit for.
fn last_cursor(window: &AppWindow) -> Option<String> {
    window
        .printed()
        .lines()
        .rev()
        .find_map(|l| l.strip_prefix("rprpr: cursor "))
        .map(str::to_string)
}

#[test]
fn the_window_asks_for_the_cursor_of_what_a_press_does_and_for_full_screen() {
    // Under a bare X server neither shows on the screen: there is no cursor theme (the
    // cursor's shape) and no window manager (which acts on a request for full screen). So the
    // test reads the requests: the cursor icon the window hands winit and the full-screen
    // state winit reports, both printed with --verbose, and the _NET_WM_STATE message winit
    // sends the root window for a window manager, seen by `xev`.
    let x = XSession::start("cursor", 1600, 900);
    let events = x.dir.join("xev.txt");
    let mut xev = std::process::Command::new("xev")
        .args(["-root", "-event", "substructure"])
        .env("DISPLAY", &x.display)
        .stdout(std::fs::File::create(&events).unwrap())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("xev is installed (x11-utils; ./scripts/test installs it)");
    let window = open_preset_with(&x, "encircle-lambda-pi", &["--verbose"]);
    let state = opened("encircle-lambda-pi");
    let l = layout(&state);
    let ppp = l.pixels_per_point;
    let frame = state.frame();
    let m = joint_mapping(&state);
    let [l1, l2] = state.joints();
    let point = whole(m.to_px(l1, l2));
    let task = picking::task_mapping(&frame, l.rect_of(Panel::Task).unwrap(), ppp);
    let y_plane = picking::y_plane_mapping(&frame, l.rect_of(Panel::YPlane).unwrap(), ppp);
    let shown = frame.solutions[state.selected()];
    let robot_rect = l.rect_of(Panel::Robot).unwrap();
    let [a1, _] = robot::base_joint_positions(&frame, robot_rect, ppp);
    let cylinder = l.rect_of(Panel::Phi).unwrap();
    let places: [([f32; 2], &str); 7] = [
        (point, "Grab"),
        (
            whole([
                task.rect.x + 0.3 * task.rect.w,
                task.rect.y + 0.4 * task.rect.h,
            ]),
            "Crosshair",
        ),
        (whole(y_plane.to_px(shown.y.re, shown.y.im)), "PointingHand"),
        (
            whole([
                cylinder.x + 0.12 * cylinder.w,
                cylinder.y + 0.85 * cylinder.h,
            ]),
            "Move",
        ),
        (whole(a1), "ResizeHorizontal"),
        (
            whole([
                robot_rect.x + 0.5 * robot_rect.w,
                robot_rect.y + 0.12 * robot_rect.h,
            ]),
            "Default",
        ),
        (whole([point[0] + 40.0, point[1] - 30.0]), "Crosshair"),
    ];
    for (at, icon) in places {
        x.move_to(&window, at, &[]);
        x.wait_for(
            Duration::from_secs(20),
            &format!("the cursor {icon} at {at:?}"),
            || (last_cursor(&window).as_deref() == Some(icon)).then_some(()),
        );
    }
    // While the joint point is dragged: the closed hand.
    x.move_to(&window, point, &["mousedown", "1"]);
    x.move_to(&window, [point[0] + 6.0, point[1]], &[]);
    x.wait_for(Duration::from_secs(20), "the cursor Grabbing", || {
        (last_cursor(&window).as_deref() == Some("Grabbing")).then_some(())
    });
    x.xdotool(&["mouseup", "1"]);

    // F11, F11 again, and the View menu's Full screen.
    let requests = || {
        std::fs::read_to_string(&events)
            .unwrap_or_default()
            .matches("(_NET_WM_STATE)")
            .count()
    };
    let said = |what: &str| window.printed().matches(what).count();
    let on = "rprpr: full screen on (winit reports it on)";
    let off = "rprpr: full screen off (winit reports it off)";
    let before = requests();
    x.key(&window, "F11");
    x.wait_for(Duration::from_secs(20), "F11's full screen", || {
        (said(on) == 1 && requests() > before).then_some(())
    });
    let after_first = requests();
    x.key(&window, "F11");
    x.wait_for(Duration::from_secs(20), "F11 again", || {
        (said(off) == 1 && requests() > after_first).then_some(())
    });
    let mut controls = Controls::new(state, W, H);
    click_text(&x, &window, &mut controls, "View");
    x.click(&window, controls.find("Full screen (F11)").centre());
    x.wait_for(Duration::from_secs(20), "View's Full screen", || {
        (said(on) == 2).then_some(())
    });
    let _ = xev.kill();
    let _ = xev.wait();
    close_cleanly(window);
}

/// The planner's goal list after a real click on a solution in the y plane: the solution
/// clicked is chosen among those whose mode is the controls' current goal (the case of issue
/// 28, "From AM2 (shown) to AM2"), so the goal must move off it; the list the window opens
/// then offers exactly the other three modes (the replayed controls list them, the screen
/// changes where they are drawn), and each one clicked in the window becomes the goal, the
/// last one planned to the scene the replay plans.
#[test]
fn after_a_click_on_a_solution_the_planner_offers_only_the_other_modes() {
    let (x, window, state, l) = preset_session("goals", "encircle-lambda-pi");
    // The goal the controls offer before the click, read from the replay.
    let mut first = Controls::new(state.clone(), W, H);
    let shown_before = state.shown_mode().expect("the preset shows a real mode");
    let label_before = format!("From AM{shown_before} (shown) to");
    let panel = l.rect_of(Panel::Controls).unwrap();
    first.wheel_down([panel.x + 0.5 * panel.w, panel.y + 0.8 * panel.h], 12);
    let goal_before = first.right_of(&label_before).text;
    // A real solution other than the shown one, standing apart in the y plane, whose mode is
    // that goal.
    let frame = state.frame();
    let (m, markers) = y_plane_markers(&frame, &l);
    let mode_of = |k: usize| {
        let mut s = state.clone();
        s.select(k);
        s.shown_mode()
    };
    let k = picks::standing_apart(&state, &markers, m.rect)
        .find(|&k| mode_of(k).map(|m| format!("AM{m}")) == Some(goal_before.clone()))
        .unwrap_or_else(|| panic!("no solution of mode {goal_before} stands apart"));
    let at = whole(markers[k]);
    let what = format!("the click on solution {}", k + 1);
    click_shows_solution(&x, &window, at, &frame, k, &what);
    // The same click on the replayed state, and the same scroll down to the planner.
    let mut replayed = state.clone();
    let mut pointer = rprpr::app::input::Pointer::default();
    pointer.press(&mut replayed, &l, at);
    pointer.release();
    assert_eq!(replayed.selected(), k);
    let mut controls = Controls::new(replayed, W, H);
    as_saved(&mut controls);
    scroll_controls_to_the_bottom(&x, &window, &mut controls);
    let shown = controls.state.shown_mode().unwrap();
    let shown_name = format!("AM{shown}");
    assert_eq!(
        shown_name, goal_before,
        "the click did not show the goal's mode"
    );
    let label = format!("From AM{shown} (shown) to");
    let goal = controls.right_of(&label);
    assert_ne!(
        goal.text, shown_name,
        "the planner offers the shown mode as its goal: '{label} {}'",
        goal.text
    );
    let is_mode = |t: &str| t.len() == 3 && t.starts_with("AM");
    let mut current = goal.text.clone();
    let mut offered_order: Vec<String> = Vec::new();
    for round in 0..3 {
        // Open the list in the window and in the replay.
        let before = x.window_pixels(W, H);
        let combo = controls.right_of(&label);
        assert_eq!(combo.text, current);
        x.click(&window, combo.centre());
        controls.click(combo.centre());
        controls.settle();
        x.wait_until_still("the goal list to open");
        let items: Vec<controls::DrawnText> = controls
            .texts()
            .iter()
            .filter(|t| is_mode(&t.text) && t.rect != combo.rect)
            .cloned()
            .collect();
        let mut offered: Vec<String> = items.iter().map(|t| t.text.clone()).collect();
        assert!(
            !offered.contains(&shown_name),
            "the list offers the shown mode {shown_name}: {offered:?}"
        );
        offered.sort();
        let others: Vec<String> = (1..=4)
            .filter(|&m| m != shown)
            .map(|m| format!("AM{m}"))
            .collect();
        assert_eq!(offered, others, "the goals offered from {shown_name}");
        let open = x.window_pixels(W, H);
        for item in &items {
            let r = item.rect;
            let r = rprpr::render::Rect::new(r[0], r[1], r[2] - r[0], r[3] - r[1]);
            assert!(
                differing_in(&open, &before, r) > 10,
                "the window draws no '{}' where the replayed list has it ({r:?})",
                item.text
            );
        }
        if round == 0 {
            offered_order = items.iter().map(|t| t.text.clone()).collect();
        }
        // Choose the round's goal (each offered one in turn) in both.
        let pick = items
            .iter()
            .find(|t| t.text == offered_order[round])
            .unwrap()
            .clone();
        let shut = x.window_pixels(W, H);
        x.click(&window, pick.centre());
        controls.click(pick.centre());
        controls.settle();
        x.wait_until_still("the chosen goal to be drawn");
        let chosen = controls.right_of(&label);
        assert_eq!(chosen.text, pick.text, "the replay did not take the goal");
        let after = x.window_pixels(W, H);
        let r = chosen.rect;
        let r = rprpr::render::Rect::new(r[0], r[1], r[2] - r[0], r[3] - r[1]);
        if pick.text != current {
            assert!(
                differing_in(&after, &before, r) > 10,
                "the goal shown in the window did not change from {current} to {}",
                pick.text
            );
        }
        assert!(
            differing_in(&after, &shut, r) > 10 || pick.text == current,
            "the list did not close over the goal"
        );
        current = pick.text.clone();
    }
    // The last goal chosen is the window's goal as it is the replay's: the same plan (or the
    // same refusal, in sight) from the same button.
    let before = x.window_pixels(W, H);
    let name_before = controls.state.to_scene().unwrap().name;
    let cross = controls.find("Cross the singularity").centre();
    x.click(&window, cross);
    controls.click(cross);
    // The planner's answer (it runs on a thread of its own): a plan, which the controls
    // apply at once (the Control tab, a scene of the plan's name), or the reason there is
    // none, under the buttons.
    let deadline = std::time::Instant::now() + Duration::from_secs(60);
    let refusal = loop {
        if controls.state.to_scene().unwrap().name != name_before {
            break None;
        }
        let button = controls.find("Cross the singularity");
        if let Some(t) = controls
            .texts()
            .iter()
            .find(|t| t.rect[1] > button.rect[3] && t.text != "planning ...")
        {
            break Some(t.clone());
        }
        assert!(
            std::time::Instant::now() < deadline,
            "the replayed planner gave no answer; the controls show {:?}",
            controls.texts().iter().map(|t| &t.text).collect::<Vec<_>>()
        );
        std::thread::sleep(Duration::from_millis(10));
        controls.frame(Vec::new());
    };
    match refusal {
        None => {
            let planned = controls.state.to_scene().unwrap().name;
            assert_eq!(
                planned,
                format!("plan-am{shown}-to-{}", current.to_lowercase())
            );
            save_until(&x, &window, Duration::from_secs(60), "the plan", |s| {
                s.name == planned
            });
        }
        Some(message) => {
            controls.settle();
            let reason = controls.wait_for_text(Duration::ZERO, |t| t == message.text);
            x.wait_for(
                Duration::from_secs(20),
                "the planner's reason in sight",
                || (warning_pixels(&x.window_pixels(W, H), reason.rect) > 100).then_some(()),
            );
            assert_eq!(warning_pixels(&before, reason.rect), 0);
        }
    }
    close_cleanly(window);
}

/// The text of the robot view's caption in the SVG that `rprpr render` writes for `scene` at
/// the window's size: the `<tspan>` holding "φ = ".
fn phi_caption(x: &XSession, scene: &std::path::Path) -> String {
    let out = x.dir.join("caption.svg");
    let status = std::process::Command::new(xsession::bin())
        .arg("render")
        .arg(scene)
        .args(["--panel", "all", "--size", SIZE, "--out"])
        .arg(&out)
        .status()
        .expect("rprpr runs");
    assert!(status.success(), "rprpr render {} failed", scene.display());
    let svg = std::fs::read_to_string(&out).unwrap();
    let captions: Vec<&str> = svg
        .split("<tspan")
        .skip(1)
        .filter_map(|t| t.split_once('>').and_then(|(_, r)| r.split_once('<')))
        .map(|(text, _)| text)
        .filter(|t| t.contains("\u{3c6} = "))
        .collect();
    match captions.as_slice() {
        [one] => one.to_string(),
        _ => panic!("{} φ captions in the render: {captions:?}", captions.len()),
    }
}

/// The robot view's caption gives φ in degrees as well as radians across the range of φ (the
/// issue: "φ = 2.077 rad (119.0°)" against "φ = −2.213 rad"), in the real window at 1280 x
/// 720, where its robot panel is narrow: each pose set by a click in the task space, saved,
/// and the caption read as text from what the renderer draws for the saved scene, whose
/// robot panel is the window's on the screen.
#[test]
fn the_robot_caption_gives_phi_in_degrees_across_its_range() {
    let (x, window, state, l) = preset_session("caption", "encircle-lambda-pi");
    let mut replayed = state;
    let mut pointer = rprpr::app::input::Pointer::default();
    let task = l.rect_of(Panel::Task).unwrap();
    let robot = l.rect_of(Panel::Robot).unwrap();
    let fmt = rprpr::render::axes::format_decimal;
    for phi in [-3.05, -2.213, -1.2, 0.35, 2.077, 3.05] {
        let lay = layout(&replayed);
        let m = picking::task_mapping(&replayed.frame(), task, lay.pixels_per_point);
        let [_, y] = picking::to_data(&m, [m.rect.x + 0.5 * m.rect.w, m.rect.y + 0.4 * m.rect.h]);
        let at = whole(m.to_px(phi, y));
        x.click(&window, at);
        pointer.press(&mut replayed, &lay, at);
        pointer.release();
        x.wait_until_still("the click to be drawn");
        let screen = x.window_pixels(W, H);
        let saved = x.save_scene(&window);
        let s = replayed.solutions()[replayed.selected()];
        let pose = start_pose(&saved);
        assert_pose(
            pose,
            [s.y.re, s.phi.re],
            1e-6,
            &format!("the click at φ = {phi}"),
        );
        assert!(
            (pose[1] - phi).abs() < 0.05,
            "the click at φ = {phi} shows φ = {}",
            pose[1]
        );
        let file = x.dir.join("rprpr-scene-1.toml");
        let caption = phi_caption(&x, &file);
        let want = format!(
            "\u{3c6} = {} rad ({}\u{b0})",
            fmt(pose[1], 0.001),
            fmt(pose[1].to_degrees(), 0.1)
        );
        assert!(
            caption.contains(&want),
            "at φ = {phi} the caption reads '{caption}', not '{want}'"
        );
        // What was rendered is what the window shows in its robot panel.
        let reference = render_window(&x, &[file.to_str().unwrap()]);
        let inside = (robot.w * robot.h) as usize;
        let differ = differing_in(&screen, &reference, robot);
        assert!(
            differ < inside / 1000,
            "at φ = {phi} {differ} of the robot panel's {inside} pixels differ from a render of the saved scene"
        );
    }
    close_cleanly(window);
}
