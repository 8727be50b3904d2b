//! The menu row: File (open, save, copy link, screenshot), Edit (undo, redo), Presets, View
//! (plots, theme, size, recording) and Help, with the status line under it.

use super::links::copy_link;
use super::open_dialog::open_scene_file;
use super::shortcuts::{toggle_theme, zoom_text};
use super::{WindowRequest, tell};
use crate::app::state::AppState;
use crate::render::Theme;
use crate::scene::presets::{PRESETS, preset};
use egui::RichText;

pub(super) fn menu_row(
    ui: &mut egui::Ui,
    state: &mut AppState,
    max_scale: f32,
    requests: &mut Vec<WindowRequest>,
) {
    ui.horizontal_wrapped(|ui| {
        menu_with_fields(ui, "File", |ui| file_menu(ui, state, requests));
        ui.menu_button("Edit", |ui| edit_menu(ui, state));
        ui.menu_button("Presets", |ui| {
            for (name, description) in PRESETS {
                let description = super::with_symbols(description);
                let button = ui
                    .button(RichText::new(*name).strong())
                    .on_hover_text(&description);
                ui.label(RichText::new(description).small().weak());
                if button.clicked()
                    && let Ok(scene) = preset(name)
                    && state.open_scene(&scene).is_ok()
                {
                    ui.close();
                }
                ui.add_space(4.0);
            }
        });
        menu_with_fields(ui, "View", |ui| {
            if ui
                .checkbox(&mut state.show_plots, "Time plots (P)")
                .changed()
            {
                state.mark_changed();
            }
            let label = "Design map (instead of task space)";
            if ui.checkbox(&mut state.show_design_map, label).changed() {
                state.mark_changed();
            }
            let dark = state.theme == Theme::Dark;
            if ui
                .button(if dark {
                    "Light theme (T)"
                } else {
                    "Dark theme (T)"
                })
                .clicked()
            {
                toggle_theme(state);
            }
            if ui.button("Full screen (F11)").clicked() {
                requests.push(WindowRequest::ToggleFullscreen);
                ui.close();
            }
            ui.horizontal(|ui| {
                if ui.button("A−").clicked() {
                    zoom_text(state, -1, max_scale);
                }
                let shown = state.ui_scale.min(max_scale);
                ui.label(format!("size {:.0} %", shown * 100.0));
                if ui.button("A+").clicked() {
                    zoom_text(state, 1, max_scale);
                }
            });
            if ui.button("Clear the trail").clicked() {
                state.clear_trail();
            }
            if ui.button("Reset the cylinder view").clicked() {
                state.take_camera();
                state.camera = Default::default();
                state.mark_changed();
            }
            ui.separator();
            recording_menu(ui, state, requests);
        });
        if ui
            .selectable_label(state.show_help, "Help")
            .on_hover_text("F1")
            .clicked()
        {
            state.show_help = !state.show_help;
            state.mark_changed();
        }
    });
    // The recording's own line, under the menus (the row above has no room to spare).
    if let Some(seconds) = state.recording.active {
        let label = RichText::new(format!("REC {seconds:.0} s  ·  stop (Ctrl R)"))
            .color(egui::Color32::from_rgb(235, 70, 70))
            .strong();
        if ui
            .button(label)
            .on_hover_text(state.recording.message.clone().unwrap_or_default())
            .clicked()
        {
            requests.push(WindowRequest::ToggleRecording);
        }
    } else if let Some(message) = &state.recording.message {
        ui.add(egui::Label::new(RichText::new(message).small()).wrap());
    }
}

/// A menu button whose menu holds a text field (where to save, where to record): egui's menus
/// close on any click, inside them too, so a click into the field closed the menu before a
/// path could be typed. This one closes on a click outside it, on Escape, or where an item
/// closes it (its one-shot actions do).
fn menu_with_fields<R>(ui: &mut egui::Ui, title: &str, content: impl FnOnce(&mut egui::Ui) -> R) {
    use egui::containers::menu::{MenuButton, MenuConfig};
    let config = MenuConfig::new().close_behavior(egui::PopupCloseBehavior::CloseOnClickOutside);
    MenuButton::new(title).config(config).ui(ui, content);
}

/// The File menu: open, save (with where to), copy link, screenshot.
pub(super) fn file_menu(
    ui: &mut egui::Ui,
    state: &mut AppState,
    requests: &mut Vec<WindowRequest>,
) {
    if ui.button("Open a scene… (Ctrl O)").clicked() {
        open_scene_file(ui.ctx(), state);
        ui.close();
    }
    ui.separator();
    ui.label("Save the scene to (.toml):");
    let edit = egui::TextEdit::singleline(&mut state.files.save_target)
        .hint_text("rprpr-scene-N.toml")
        .desired_width(260.0);
    ui.add(edit);
    if ui.button("Save (Ctrl S)").clicked() {
        save_scene(state);
        ui.close();
    }
    let hover = "A link (index.html#scene=...) that opens exactly this state in the web page";
    if ui.button("Copy link").on_hover_text(hover).clicked() {
        copy_link(ui.ctx(), state);
        ui.close();
    }
    ui.separator();
    if ui.button("Screenshot of the window (F12)").clicked() {
        requests.push(WindowRequest::Screenshot);
        ui.close();
    }
}

/// The Edit menu: undo and redo.
pub(super) fn edit_menu(ui: &mut egui::Ui, state: &mut AppState) {
    if ui
        .add_enabled(state.can_undo(), egui::Button::new("Undo (Ctrl Z)"))
        .clicked()
    {
        state.undo();
    }
    if ui
        .add_enabled(state.can_redo(), egui::Button::new("Redo (Ctrl Shift Z)"))
        .clicked()
    {
        state.redo();
    }
}

/// The View menu's recording section: where to, and start / stop.
pub(super) fn recording_menu(
    ui: &mut egui::Ui,
    state: &mut AppState,
    requests: &mut Vec<WindowRequest>,
) {
    ui.label("Record the window to (.gif, .png, .mp4, or folder/):");
    let edit = egui::TextEdit::singleline(&mut state.recording.target)
        .hint_text("rprpr-recording-N.gif")
        .desired_width(260.0);
    ui.add(edit);
    let label = if state.recording.active.is_some() {
        "Stop recording (Ctrl R)"
    } else {
        "Start recording (Ctrl R)"
    };
    if ui.button(label).clicked() {
        requests.push(WindowRequest::ToggleRecording);
        ui.close();
    }
}

/// Ctrl S: saves to the File menu's path, or to a new `rprpr-scene-N.toml` (which then becomes
/// the path, so that the next Ctrl S saves to the same file).
pub(super) fn save_scene(state: &mut AppState) {
    let target = state.files.save_target.trim();
    let path = if target.is_empty() {
        crate::app::scene_files::default_save_path()
    } else {
        std::path::PathBuf::from(target)
    };
    let outcome = crate::app::scene_files::save(state, &path);
    if outcome.is_ok() {
        state.files.save_target = path.display().to_string();
    }
    tell(state, outcome);
}
