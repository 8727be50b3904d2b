//! The Open dialog (Ctrl O, File menu): a path to type, or a scene file here to click (in a
//! page, the browser's file picker instead); and the opening itself, dialog, picker or dropped
//! file alike, which reads the file away from the window's thread (natively a thread of its
//! own, so that a FIFO with no writer or a slow disk never freezes the window; in a page the
//! browser's own reading), then opens it on the window's thread at the next frame.

use super::tell;
use crate::app::state::AppState;
use crate::scene::Scene;
use egui::{Key, RichText};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// Where the reading leaves the scene it read and the file's path (in a page, its name), or
/// why it could not.
type Slot = Arc<Mutex<Option<Result<(PathBuf, Scene), String>>>>;

/// The scene file being read, kept in egui's memory between frames.
#[derive(Clone)]
struct Opening {
    slot: Slot,
}

/// Where [`Opening`] is kept.
fn opening_id() -> egui::Id {
    egui::Id::unique("rprpr-opening-scene")
}

/// Starts opening the scene file at `path` (the Open dialog, a dropped file): the file is read
/// and checked on a thread of its own, and [`poll_opening`] opens it once read. The current
/// state stays as it is until then, and stays for good if the file is refused; the status line
/// says which. A later open replaces one still being read (its result is dropped).
pub fn begin_open(ctx: &egui::Context, state: &mut AppState, path: &Path) {
    let slot: Slot = Arc::new(Mutex::new(None));
    let reading = (path.to_path_buf(), slot.clone());
    let spawned = std::thread::Builder::new()
        .name("rprpr-open".into())
        .spawn(move || {
            let (path, slot) = reading;
            let outcome = crate::app::scene_files::read(&path).map(|scene| (path, scene));
            if let Ok(mut s) = slot.lock() {
                *s = Some(outcome);
            }
        });
    if let Err(e) = spawned {
        tell(state, Err(format!("cannot open {}: {e}", path.display())));
        return;
    }
    tell(state, Ok(format!("reading {} ...", path.display())));
    await_opening(ctx, slot);
}

/// Keeps `slot` in egui's memory, where [`poll_opening`] looks for the scene each frame.
fn await_opening(ctx: &egui::Context, slot: Slot) {
    ctx.data_mut(|d| d.insert_temp(opening_id(), Some(Opening { slot })));
    ctx.request_repaint();
}

/// What a picked or dropped file in a page gave, checked as a scene file is.
fn picked_scene(picked: crate::platform::Picked) -> Result<(PathBuf, Scene), String> {
    let (name, text) = picked?;
    let scene = crate::app::scene_files::parse_named(&name, &text)?;
    Ok((PathBuf::from(name), scene))
}

/// Ctrl O and the File menu's Open: in a page the browser's file picker (a `.toml`, at most
/// [`crate::io::bounded::SCENE_LIMIT`] bytes), natively the Open dialog.
pub(super) fn open_scene_file(ctx: &egui::Context, state: &mut AppState) {
    let slot: Slot = Arc::new(Mutex::new(None));
    let (delivered, repaint) = (slot.clone(), ctx.clone());
    let deliver = move |picked| {
        if let Ok(mut s) = delivered.lock() {
            *s = Some(picked_scene(picked));
        }
        repaint.request_repaint();
    };
    let limit = crate::io::bounded::SCENE_LIMIT;
    if crate::platform::pick_file(".toml", limit, deliver) {
        tell(state, Ok("choose a scene file (.toml) ...".into()));
        await_opening(ctx, slot);
    } else {
        show_open_dialog(ctx, state);
    }
}

/// In a page, opens a `.toml` dropped on it (natively winit reports a drop itself, and the
/// window calls [`begin_open`]); `wake` asks the window for a frame, in which
/// [`poll_opening`] opens it. Call once, when the window has its graphics.
pub fn watch_drops(ctx: &egui::Context, wake: impl Fn() + 'static) {
    let ctx = ctx.clone();
    crate::platform::watch_drops(crate::io::bounded::SCENE_LIMIT, move |picked| {
        await_opening(&ctx, Arc::new(Mutex::new(Some(picked_scene(picked)))));
        wake();
    });
}

/// Opens a scene whose reading has finished, or reports why it was refused; while one is
/// still being read, keeps the window drawing (at a modest rate) to look again. Called every
/// frame. Returns whether a reading finished.
pub fn poll_opening(ctx: &egui::Context, state: &mut AppState) -> bool {
    let Some(Some(opening)) = ctx.data(|d| d.get_temp::<Option<Opening>>(opening_id())) else {
        return false;
    };
    let done = opening.slot.lock().ok().and_then(|mut r| r.take());
    let Some(read) = done else {
        ctx.request_repaint_after(std::time::Duration::from_millis(50));
        return false;
    };
    ctx.data_mut(|d| d.insert_temp::<Option<Opening>>(opening_id(), None));
    let outcome =
        read.and_then(|(path, scene)| crate::app::scene_files::apply(state, &scene, &path));
    let failed = outcome.is_err();
    tell(state, outcome);
    if failed && state.files.open_dialog.is_none() {
        // A failed open from the dialog shows the dialog again, with its path to correct.
        if let Some(typed) = ctx.data(|d| d.get_temp::<String>(retry_id())) {
            state.files.open_dialog = Some(typed);
        }
    }
    ctx.data_mut(|d| d.remove::<String>(retry_id()));
    true
}

/// The path the dialog opened, to show again if the open fails.
fn retry_id() -> egui::Id {
    egui::Id::unique("rprpr-open-retry")
}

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
        // The dialog closes while the file is read; a failed open shows it again, with the
        // path typed, so that it can be corrected.
        ctx.data_mut(|d| d.insert_temp(retry_id(), path.display().to_string()));
        begin_open(ctx, state, &path);
        open = false;
    }
    if open {
        state.files.open_dialog = Some(typed);
    } else {
        state.mark_changed();
    }
}
