//! The whole application frame (views and controls) rendered offscreen, against snapshots.

use crate::common;

use rprpr::app::offscreen::AppRenderer;
use rprpr::app::{AppState, Tab};
use rprpr::render::{BackendPreference, Theme};
use rprpr::scene::presets::preset;

fn app_renderer() -> AppRenderer {
    AppRenderer::new(BackendPreference::from_env().unwrap_or_default())
        .unwrap_or_else(|e| panic!("no GPU adapter: {e} (install mesa-vulkan-drivers libvulkan1)"))
}

#[test]
fn full_frame_snapshots() {
    let mut r = app_renderer();
    let mut state = AppState::default();
    state
        .load_scene(&preset("encircle-lambda-pi").unwrap())
        .unwrap();
    let rgba = r.render(&mut state, 1280, 720).unwrap();
    common::check_snapshot("full_frame_encircle", 1280, 720, &rgba);

    let mut state = AppState::default();
    state
        .load_scene(&preset("singular-transition").unwrap())
        .unwrap();
    state.tab = Tab::Control;
    state.show_plots = true;
    state.theme = Theme::Light;
    state.run();
    for _ in 0..36 {
        state.tick(1.0 / 60.0);
    }
    state.pause();
    let rgba = r.render(&mut state, 1280, 720).unwrap();
    common::check_snapshot("full_frame_transition_light", 1280, 720, &rgba);
}

#[test]
fn the_controls_are_drawn_in_their_panel() {
    let mut r = app_renderer();
    let mut state = AppState::default();
    let (w, h) = (1280, 720);
    let rgba = r.render(&mut state, w, h).unwrap();
    let layout = r.layout(&state, w, h);
    let controls = layout.rect_of(rprpr::render::Panel::Controls).unwrap();
    // Many distinct colours inside the controls (text, widgets), none of them from a view.
    let mut colours = std::collections::HashSet::new();
    for y in (controls.y as u32 + 4)..(controls.bottom() as u32 - 4) {
        for x in (controls.x as u32 + 4)..(controls.right() as u32 - 4) {
            colours.insert(common::pixel(&rgba, w, x, y));
        }
    }
    assert!(
        colours.len() > 20,
        "the controls panel looks empty: {} colours",
        colours.len()
    );
    // The same state renders to the same bytes.
    assert_eq!(rgba, r.render(&mut state, w, h).unwrap());
}

/// On a 1024 x 768 projector the controls stay inside their panel: every other panel shows
/// exactly what it shows with no controls drawn at all.
#[test]
fn the_controls_stay_in_their_panel_on_a_small_screen() {
    let mut r = app_renderer();
    for (w, h) in [(1024, 768), (1280, 720)] {
        let mut state = AppState::default();
        state
            .open_scene(&preset("encircle-lambda-pi").unwrap())
            .unwrap();
        let with_controls = r.render(&mut state, w, h).unwrap();
        let mut layout = r.layout(&state, w, h);
        let controls = layout.rect_of(rprpr::render::Panel::Controls).unwrap();
        layout
            .panels
            .retain(|(p, _)| *p != rprpr::render::Panel::Controls);
        let mut views_only = Vec::new();
        r.offscreen
            .render_into(&state.frame(), &layout, &mut views_only)
            .unwrap();
        let differing = common::differing_outside(&with_controls, &views_only, w, h, controls, 2.0);
        assert_eq!(
            differing, 0,
            "{w}x{h}: the controls spill over {differing} pixels"
        );
    }
}

#[test]
fn text_is_drawn_the_same_after_many_text_sizes() {
    // Ctrl + and Ctrl - again and again fill the glyph atlas with every size; it must start
    // afresh when full, so that text is still drawn, exactly as a fresh renderer draws it.
    let mut state = AppState::default();
    state
        .load_scene(&preset("encircle-lambda-pi").unwrap())
        .unwrap();
    let mut r = app_renderer();
    for k in 0..60 {
        state.ui_scale = 0.5 + 0.043 * k as f32;
        r.render(&mut state, 1920, 1080).unwrap();
    }
    state.ui_scale = 1.0;
    let after = r.render(&mut state, 1280, 720).unwrap();
    let fresh = app_renderer().render(&mut state, 1280, 720).unwrap();
    let differing = after
        .chunks(4)
        .zip(fresh.chunks(4))
        .filter(|(a, b)| a.iter().zip(b.iter()).any(|(x, y)| x.abs_diff(*y) > 2))
        .count();
    assert!(
        differing < 50,
        "{differing} pixels differ from a fresh renderer after 60 text sizes"
    );
}

#[test]
fn the_number_boxes_never_contradict_the_views() {
    // A joint point dragged far beyond the slider's range (3 scale + 1 = 2.8 m here): the
    // number box must read the true length, as the robot view does.
    let mut state = AppState::default();
    state.drag_joints(1.0, 8.758);
    let layout = rprpr::app::frame::layout(&state, 1280, 720);
    let ctx = egui::Context::default();
    rprpr::app::ui::install_fonts(&ctx);
    let mut texts = Vec::new();
    for _ in 0..2 {
        let (output, _) =
            rprpr::app::frame::run_ui(&ctx, &mut state, &layout, egui::RawInput::default(), 1.0);
        texts = output
            .shapes
            .iter()
            .filter_map(|s| match &s.shape {
                egui::Shape::Text(t) => Some(t.galley.text().to_string()),
                _ => None,
            })
            .collect();
    }
    assert!(
        texts.iter().any(|t| t.contains("8.758")),
        "no number box reads 8.758: {texts:?}"
    );
    assert!(
        !texts
            .iter()
            .any(|t| t.contains("2.8 m") || t.contains("2.800")),
        "a number box reads the slider's maximum: {texts:?}"
    );
    assert_eq!(
        state.joints(),
        [1.0, 8.758],
        "drawing the controls moved the joints"
    );
}

#[test]
fn controls_updated_piecewise_are_the_pixels_of_a_whole_repaint() {
    // While a number in the controls changes every frame, only the rectangles where egui's
    // meshes changed are redrawn into the cached image of the controls. Every such frame must
    // be exactly the frame drawn with the controls painted whole.
    use rprpr::app::workload::WindowState;
    let mut start = AppState::default();
    start
        .load_scene(&preset("singular-transition").unwrap())
        .unwrap();
    let mut r = app_renderer();
    for (ws, tab) in [
        (WindowState::JointDrag, Tab::Kinematics),
        (WindowState::Dynamics, Tab::Control),
        (WindowState::Plots, Tab::Control),
    ] {
        let mut begin = start.clone();
        begin.tab = tab;
        let mut state = begin.clone();
        ws.enter(&mut state);
        let mut compared = 0;
        for k in 1..=24 {
            ws.step(&mut state, &begin, k);
            let piecewise = r.render(&mut state, 1280, 720).unwrap();
            if k % 6 != 0 {
                continue;
            }
            r.forget_controls_cache();
            let whole = r.render(&mut state, 1280, 720).unwrap();
            let differing = piecewise
                .chunks(4)
                .zip(whole.chunks(4))
                .filter(|(a, b)| a != b)
                .count();
            assert_eq!(
                differing,
                0,
                "{}, frame {k}: {differing} pixels differ from the whole repaint",
                ws.name()
            );
            compared += 1;
        }
        assert_eq!(compared, 4);
    }
}
