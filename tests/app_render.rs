//! The whole application frame (views and controls) rendered offscreen, against snapshots.

mod common;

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
        let mut differing = 0;
        for y in 0..h {
            for x in 0..w {
                // The panel's rounded, anti-aliased border may touch the next pixel.
                let inside = x as f32 >= controls.x - 2.0
                    && x as f32 <= controls.right() + 2.0
                    && y as f32 >= controls.y - 2.0
                    && y as f32 <= controls.bottom() + 2.0;
                let i = ((y * w + x) * 4) as usize;
                if !inside && with_controls[i..i + 3] != views_only[i..i + 3] {
                    differing += 1;
                }
            }
        }
        assert_eq!(
            differing, 0,
            "{w}x{h}: the controls spill over {differing} pixels"
        );
    }
}
