//! The Open dialog (Ctrl O, File menu): a path to type, or a scene file here to click.

use super::tell;
use crate::app::state::AppState;
use egui::{Key, RichText};

/// The Open dialog's path field.
pub(super) fn open_path_id() -> egui::Id {
    egui::Id::unique("rprpr-open-path")
}

/// Shows the Open dialog with its path field focused at once, so that what is typed right
/// after Ctrl O goes into the field (a focus requested when the field is first drawn would only
/// take effect a frame later, and keys in between would reach the shortcuts).
pub(super) fn show_open_dialog(ctx: &egui::Context, state: &mut AppState) {
    state.files.open_dialog = Some(String::new());
    ctx.memory_mut(|m| m.request_focus(open_path_id()));
    state.mark_changed();
}

/// The Open dialog (Ctrl O): a path to type, or one of the scene files here to click.
pub(super) fn open_dialog(ctx: &egui::Context, state: &mut AppState) {
    let Some(mut typed) = state.files.open_dialog.take() else {
        return;
    };
    let mut open = true;
    // Escape while the text field has the focus (the shortcuts, which close the dialog on
    // Escape otherwise, are off while a field is edited).
    let mut cancelled = ctx.input(|i| i.key_pressed(Key::Escape));
    let mut chosen: Option<std::path::PathBuf> = None;
    egui::Window::new(RichText::new("Open a scene").heading())
        .open(&mut open)
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_CENTER, egui::vec2(0.0, 0.0))
        .show(ctx, |ui| {
            ui.label("Path of a scene file (.toml), then Enter:");
            let edit = ui.add(
                egui::TextEdit::singleline(&mut typed)
                    .id(open_path_id())
                    .hint_text("scenes/my-scene.toml")
                    .desired_width(420.0),
            );
            if !edit.has_focus() && typed.is_empty() {
                edit.request_focus();
            }
            if edit.lost_focus() && ui.input(|i| i.key_pressed(Key::Enter)) && !typed.is_empty() {
                chosen = Some(std::path::PathBuf::from(typed.trim()));
            }
            let here = crate::app::scene_files::scene_files_in(std::path::Path::new("."), 30);
            if !here.is_empty() {
                ui.add_space(6.0);
                ui.label(RichText::new("In the current folder:").weak());
                for path in here {
                    if ui.button(path.display().to_string()).clicked() {
                        chosen = Some(path);
                    }
                }
            }
            ui.add_space(6.0);
            ui.horizontal(|ui| {
                if ui.button("Open").clicked() && !typed.is_empty() {
                    chosen = Some(std::path::PathBuf::from(typed.trim()));
                }
                if ui.button("Cancel").clicked() {
                    cancelled = true;
                }
            });
        });
    if cancelled {
        open = false;
    }
    if let Some(path) = chosen {
        let outcome = crate::app::scene_files::open(state, &path);
        let failed = outcome.is_err();
        tell(state, outcome);
        // A failed open keeps the dialog, so the path can be corrected.
        open = failed;
    }
    if open {
        state.files.open_dialog = Some(typed);
    } else {
        state.mark_changed();
    }
}
