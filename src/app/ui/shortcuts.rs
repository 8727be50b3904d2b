//! Every keyboard shortcut of the window (the help overlay lists them), and the small actions
//! that only keys and menus start: text size, preset stepping, theme, run / pause.

use super::menus::save_scene;
use super::open_dialog::open_scene_file;
use super::{WindowRequest, tell};
use crate::app::state::{AppState, Tab};
use crate::render::Theme;
use crate::scene::presets::{PRESETS, preset};
use egui::{Key, Modifiers};

/// Enlarges (`steps` > 0) or shrinks the text and lines by 10 % a step, within 50 % and
/// `max_scale`.
pub(super) fn zoom_text(state: &mut AppState, steps: i32, max_scale: f32) {
    let current = state.ui_scale.min(max_scale);
    let next = (current * 1.1_f32.powi(steps)).clamp(0.5, max_scale.max(0.5));
    if next != state.ui_scale {
        state.ui_scale = next;
        state.mark_changed();
    }
}

pub(super) fn shortcuts(
    ctx: &egui::Context,
    state: &mut AppState,
    max_scale: f32,
    requests: &mut Vec<WindowRequest>,
) {
    if ctx.egui_wants_keyboard_input() {
        return;
    }
    let pressed = |key: Key| ctx.input_mut(|i| i.consume_key(Modifiers::NONE, key));
    let ctrl = |key: Key| ctx.input_mut(|i| i.consume_key(Modifiers::COMMAND, key));
    if pressed(Key::F1) {
        state.show_help = !state.show_help;
        state.mark_changed();
    }
    if pressed(Key::F11) {
        requests.push(WindowRequest::ToggleFullscreen);
    }
    if ctrl(Key::Plus) || ctrl(Key::Equals) {
        zoom_text(state, 1, max_scale);
    }
    if ctrl(Key::Minus) {
        zoom_text(state, -1, max_scale);
    }
    if ctrl(Key::Num0) {
        state.ui_scale = 1.0;
        state.mark_changed();
    }
    let ctrl_shift =
        |key: Key| ctx.input_mut(|i| i.consume_key(Modifiers::COMMAND | Modifiers::SHIFT, key));
    // Shifted chords first: egui's Ctrl Z would also match Ctrl Shift Z.
    if ctrl_shift(Key::Z) || ctrl(Key::Y) {
        state.redo();
    }
    if ctrl(Key::Z) {
        state.undo();
    }
    if ctrl_shift(Key::S) || pressed(Key::F12) {
        requests.push(WindowRequest::Screenshot);
    }
    if ctrl(Key::S) {
        save_scene(state);
    }
    if ctrl(Key::O) {
        if state.files.open_dialog.is_some() {
            state.files.open_dialog = None;
            state.mark_changed();
        } else {
            open_scene_file(ctx, state);
        }
    }
    if pressed(Key::PageDown) {
        step_preset(state, 1);
    }
    if pressed(Key::PageUp) {
        step_preset(state, -1);
    }
    if ctrl(Key::Q) {
        requests.push(WindowRequest::Quit);
    }
    if ctrl(Key::R) {
        requests.push(WindowRequest::ToggleRecording);
    }
    if pressed(Key::Space) {
        play_pause(state);
    }
    if pressed(Key::ArrowRight) || pressed(Key::Period) {
        state.step();
    }
    if pressed(Key::Home) {
        state.reset();
    }
    if pressed(Key::T) {
        toggle_theme(state);
    }
    if pressed(Key::P) {
        state.show_plots = !state.show_plots;
        state.mark_changed();
    }
    let digits = [
        Key::Num1,
        Key::Num2,
        Key::Num3,
        Key::Num4,
        Key::Num5,
        Key::Num6,
    ];
    for (k, key) in digits.into_iter().enumerate() {
        if pressed(key) {
            state.select(k);
        }
    }
    // Escape closes what is open on top: the Open dialog, else the help.
    if (state.files.open_dialog.is_some() || state.show_help) && pressed(Key::Escape) {
        if state.files.open_dialog.is_some() {
            state.files.open_dialog = None;
        } else {
            state.show_help = false;
        }
        state.mark_changed();
    }
}

/// Page Down / Page Up: the next or previous preset in the paper's order (Fig. 5, 6u, 6v, 7a,
/// 7b, 7d, 8), wrapping around; from a state that is not a preset, the first or last.
pub(super) fn step_preset(state: &mut AppState, step: isize) {
    let n = PRESETS.len() as isize;
    let current = state
        .scene_name
        .as_deref()
        .and_then(|name| PRESETS.iter().position(|(p, _)| *p == name));
    let next = match current {
        Some(i) => (i as isize + step).rem_euclid(n),
        None if step > 0 => 0,
        None => n - 1,
    } as usize;
    let name = PRESETS[next].0;
    let outcome = match preset(name) {
        Ok(scene) => state
            .open_scene(&scene)
            .map(|()| format!("preset {} of {n}: {name}", next + 1))
            .map_err(|e| e.to_string()),
        Err(e) => Err(e.to_string()),
    };
    match outcome {
        Ok(line) => {
            state.recording.message = Some(line);
            state.mark_changed();
        }
        Err(e) => tell(state, Err(e)),
    }
}

pub(super) fn toggle_theme(state: &mut AppState) {
    state.theme = match state.theme {
        Theme::Dark => Theme::Light,
        Theme::Light => Theme::Dark,
    };
    state.mark_changed();
}

/// Space: the dynamics in the Control tab (or when a simulation exists), else the scene's path.
pub(super) fn play_pause(state: &mut AppState) {
    if state.is_running() {
        state.pause();
    } else if state.tab == Tab::Control || state.time().is_some() {
        state.run();
    } else if state.is_playing() {
        state.reset();
    } else {
        state.play_path();
    }
}
