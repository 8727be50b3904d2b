//! The controls (paper p3) and the help overlay, in egui: menus for presets and the view, the
//! Kinematics, Geometry and Control tabs, and every keyboard shortcut. Needs only an
//! `egui::Context`, so the window and the offscreen renderer draw the same controls.

use super::state::{AppState, Tab};
use crate::model::limits::{self, Range};
use crate::model::{Design, singular};
use crate::render::{Rect, Theme};
use crate::scene::presets::{PRESETS, preset};
use egui::{Key, Modifiers, RichText};

/// What the controls ask of the window that they cannot do themselves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WindowRequest {
    /// Toggle full screen (F11).
    ToggleFullscreen,
    /// Close the application.
    Quit,
    /// Start or stop recording the window (Ctrl R).
    ToggleRecording,
    /// Write a PNG screenshot of the window (F12 or Ctrl Shift S).
    Screenshot,
}

/// The shortcuts, as shown by the help overlay (F1).
pub const SHORTCUTS: &[(&str, &str)] = &[
    ("F1", "show or hide this help"),
    ("F11", "full screen"),
    ("Ctrl +  /  Ctrl -", "larger / smaller text and lines"),
    ("Ctrl 0", "default size"),
    ("Ctrl Z", "undo the last change"),
    ("Ctrl Shift Z  or  Ctrl Y", "redo"),
    (
        "Ctrl S",
        "save the state as a scene file (File menu: where to)",
    ),
    (
        "Ctrl O",
        "open a scene file (or drop a .toml on the window)",
    ),
    ("F12  or  Ctrl Shift S", "screenshot of the window (PNG)"),
    (
        "Page Down / Page Up",
        "next / previous preset in the paper's order (a presenter's remote)",
    ),
    (
        "Space",
        "run / pause the dynamics (or play the scene's path)",
    ),
    ("→  or  .", "step one frame"),
    ("Home", "reset the simulation"),
    ("1 … 6", "show solution 1 to 6 in the robot view"),
    ("T", "dark / light theme"),
    ("P", "time plots"),
    (
        "Ctrl R",
        "start / stop recording the window (View menu: where to)",
    ),
    ("Ctrl Q", "quit"),
    (
        "drag in joint space",
        "move the joints (control tab: set the PD reference)",
    ),
    ("drag in task space", "move the pose (inverse kinematics)"),
    (
        "click a solution",
        "in the y plane or on the φ cylinder: show it",
    ),
    ("drag / scroll on the cylinder", "orbit / zoom"),
    ("drag A1 or A2", "in the robot view: move a base joint"),
];

/// Sizes of egui text for a lecture hall, in points.
fn apply_style(ctx: &egui::Context, theme: Theme) {
    ctx.set_visuals(match theme {
        Theme::Dark => egui::Visuals::dark(),
        Theme::Light => egui::Visuals::light(),
    });
    ctx.all_styles_mut(|style| {
        use egui::{FontId, TextStyle};
        style.text_styles = [
            (TextStyle::Heading, FontId::proportional(22.0)),
            (TextStyle::Body, FontId::proportional(17.0)),
            (TextStyle::Button, FontId::proportional(17.0)),
            (TextStyle::Monospace, FontId::monospace(16.0)),
            (TextStyle::Small, FontId::proportional(14.0)),
        ]
        .into();
        style.spacing.item_spacing = egui::vec2(10.0, 8.0);
        style.spacing.slider_width = 200.0;
        style.spacing.interact_size.y = 26.0;
    });
}

/// Draws the controls into `rect` (target pixels; `ppp` pixels per point) and handles the
/// keyboard. `max_scale` bounds the text size on this window ([`super::frame::max_ui_scale`]).
/// Returns what the window must do.
pub fn show(
    ctx: &egui::Context,
    state: &mut AppState,
    rect: Rect,
    ppp: f32,
    max_scale: f32,
) -> Vec<WindowRequest> {
    apply_style(ctx, state.theme);
    let mut requests = Vec::new();
    super::plan_panel::poll_pending(ctx, state);
    shortcuts(ctx, state, max_scale, &mut requests);
    let area = egui::Rect::from_min_size(
        egui::pos2(rect.x / ppp, rect.y / ppp),
        egui::vec2(rect.w / ppp, rect.h / ppp),
    );
    // A narrow panel (a 1024-pixel projector) gets shorter sliders, so that a slider row (label,
    // slider, number box: the slider plus about 112 points) stays inside the panel.
    let inner = area.width() - 24.0;
    ctx.all_styles_mut(|style| style.spacing.slider_width = (inner - 112.0).clamp(60.0, 200.0));
    // An area of its own, exactly over the controls panel: only there (and over popups) does
    // egui take the pointer; everywhere else it belongs to the views.
    egui::Area::new(egui::Id::unique("rprpr-controls"))
        .fixed_pos(area.min)
        .constrain(false)
        .order(egui::Order::Middle)
        // Shown from the first frame at full strength: an offscreen picture has no time to fade.
        .fade_in(false)
        .show(ctx, |ui| {
            ui.set_clip_rect(area.expand(2.0));
            egui::Frame::new()
                .fill(ui.visuals().panel_fill)
                .stroke(ui.visuals().widgets.noninteractive.bg_stroke)
                .corner_radius(6.0)
                .inner_margin(12.0)
                .show(ui, |ui| {
                    let content = (area.size() - egui::vec2(24.0, 24.0)).max(egui::Vec2::ZERO);
                    ui.set_min_size(content);
                    ui.set_max_size(content);
                    menu_row(ui, state, max_scale, &mut requests);
                    ui.separator();
                    tabs(ui, state);
                    ui.separator();
                    egui::ScrollArea::vertical()
                        .auto_shrink([false, false])
                        .show(ui, |ui| match state.tab {
                            Tab::Kinematics => kinematics_tab(ui, state),
                            Tab::Geometry => geometry_tab(ui, state),
                            Tab::Control => control_tab(ui, state),
                        });
                });
        });
    if state.show_help {
        help_overlay(ctx, state);
    }
    open_dialog(ctx, state);
    requests
}

/// Enlarges (`steps` > 0) or shrinks the text and lines by 10 % a step, within 50 % and
/// `max_scale`.
fn zoom_text(state: &mut AppState, steps: i32, max_scale: f32) {
    let current = state.ui_scale.min(max_scale);
    let next = (current * 1.1_f32.powi(steps)).clamp(0.5, max_scale.max(0.5));
    if next != state.ui_scale {
        state.ui_scale = next;
        state.mark_changed();
    }
}

fn shortcuts(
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
            show_open_dialog(ctx, state);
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

/// Shows an outcome under the menus (and on the terminal).
pub(super) fn tell(state: &mut AppState, outcome: Result<String, String>) {
    let line = match outcome {
        Ok(l) | Err(l) => l,
    };
    eprintln!("rprpr: {line}");
    state.recording.message = Some(line);
    state.mark_changed();
}

/// Ctrl S: saves to the File menu's path, or to a new `rprpr-scene-N.toml` (which then becomes
/// the path, so that the next Ctrl S saves to the same file).
fn save_scene(state: &mut AppState) {
    let target = state.files.save_target.trim();
    let path = if target.is_empty() {
        super::scene_files::default_save_path()
    } else {
        std::path::PathBuf::from(target)
    };
    let outcome = super::scene_files::save(state, &path);
    if outcome.is_ok() {
        state.files.save_target = path.display().to_string();
    }
    tell(state, outcome);
}

/// Page Down / Page Up: the next or previous preset in the paper's order (Fig. 5, 6u, 6v, 7a,
/// 7b, 7d, 8), wrapping around; from a state that is not a preset, the first or last.
fn step_preset(state: &mut AppState, step: isize) {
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

/// The Open dialog's path field.
fn open_path_id() -> egui::Id {
    egui::Id::unique("rprpr-open-path")
}

/// Shows the Open dialog with its path field focused at once, so that what is typed right
/// after Ctrl O goes into the field (a focus requested when the field is first drawn would only
/// take effect a frame later, and keys in between would reach the shortcuts).
fn show_open_dialog(ctx: &egui::Context, state: &mut AppState) {
    state.files.open_dialog = Some(String::new());
    ctx.memory_mut(|m| m.request_focus(open_path_id()));
    state.mark_changed();
}

/// The File menu: open, save (with where to), screenshot.
fn file_menu(ui: &mut egui::Ui, state: &mut AppState, requests: &mut Vec<WindowRequest>) {
    if ui.button("Open a scene… (Ctrl O)").clicked() {
        show_open_dialog(ui.ctx(), state);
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
    ui.separator();
    if ui.button("Screenshot of the window (F12)").clicked() {
        requests.push(WindowRequest::Screenshot);
        ui.close();
    }
}

/// The Edit menu: undo and redo.
fn edit_menu(ui: &mut egui::Ui, state: &mut AppState) {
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

/// The Open dialog (Ctrl O): a path to type, or one of the scene files here to click.
fn open_dialog(ctx: &egui::Context, state: &mut AppState) {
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
            let here = super::scene_files::scene_files_in(std::path::Path::new("."), 30);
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
        let outcome = super::scene_files::open(state, &path);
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

fn toggle_theme(state: &mut AppState) {
    state.theme = match state.theme {
        Theme::Dark => Theme::Light,
        Theme::Light => Theme::Dark,
    };
    state.mark_changed();
}

/// Space: the dynamics in the Control tab (or when a simulation exists), else the scene's path.
fn play_pause(state: &mut AppState) {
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

fn menu_row(
    ui: &mut egui::Ui,
    state: &mut AppState,
    max_scale: f32,
    requests: &mut Vec<WindowRequest>,
) {
    ui.horizontal_wrapped(|ui| {
        ui.menu_button("File", |ui| file_menu(ui, state, requests));
        ui.menu_button("Edit", |ui| edit_menu(ui, state));
        ui.menu_button("Presets", |ui| {
            for (name, description) in PRESETS {
                let button = ui
                    .button(RichText::new(*name).strong())
                    .on_hover_text(*description);
                ui.label(RichText::new(*description).small().weak());
                if button.clicked()
                    && let Ok(scene) = preset(name)
                    && state.open_scene(&scene).is_ok()
                {
                    ui.close();
                }
                ui.add_space(4.0);
            }
        });
        ui.menu_button("View", |ui| {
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

/// The View menu's recording section: where to, and start / stop.
fn recording_menu(ui: &mut egui::Ui, state: &mut AppState, requests: &mut Vec<WindowRequest>) {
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

fn tabs(ui: &mut egui::Ui, state: &mut AppState) {
    ui.horizontal_wrapped(|ui| {
        for (tab, label) in [
            (Tab::Kinematics, "Kinematics"),
            (Tab::Geometry, "Geometry"),
            (Tab::Control, "Control"),
        ] {
            if ui
                .selectable_label(state.tab == tab, RichText::new(label).strong())
                .clicked()
                && state.tab != tab
            {
                state.tab = tab;
                state.mark_changed();
            }
        }
    });
}

/// A slider with a number box for a length in metres; returns the new value when it changed.
fn length_row(
    ui: &mut egui::Ui,
    label: &str,
    value: f64,
    range: std::ops::RangeInclusive<f64>,
) -> Option<f64> {
    let mut v = value;
    let changed = ui
        .horizontal(|ui| {
            ui.label(RichText::new(label).strong());
            // Only the user's edits are clamped: a value beyond the slider's range (the joint
            // point dragged far out) stays as it is, so the number box reads the same as the
            // views.
            let slider = ui.add(
                egui::Slider::new(&mut v, range)
                    .clamping(egui::SliderClamping::Edits)
                    .show_value(false),
            );
            let number = ui.add(
                egui::DragValue::new(&mut v)
                    .speed(0.002)
                    .max_decimals(4)
                    .suffix(" m"),
            );
            slider.changed() || number.changed()
        })
        .inner;
    (changed && v.is_finite()).then_some(v)
}

fn kinematics_tab(ui: &mut egui::Ui, state: &mut AppState) {
    let [l1, l2] = state.joints();
    let top = 3.0 * state.design().scale() + 1.0;
    if let Some(v) = length_row(ui, "l1", l1, 0.0..=top) {
        state.set_joints(v, l2);
    }
    if let Some(v) = length_row(ui, "l2", l2, 0.0..=top) {
        state.set_joints(l1, v);
    }
    ui.add_space(6.0);
    let real = state.real_count();
    if real == 0 {
        ui.colored_label(
            ui.visuals().warn_fg_color,
            RichText::new(
                "No real solution: outside R4 the robot cannot be assembled with these lengths.",
            )
            .strong(),
        );
    } else {
        ui.label(format!("{real} real assembly modes; 2 complex solutions."));
    }
    let k = state.selected();
    let s = state.solutions()[k];
    ui.label(format!(
        "Shown: solution {} ({}), y = {:.4} m, φ = {:.4} rad",
        k + 1,
        if s.real { "real" } else { "complex" },
        s.y.re,
        s.phi.re
    ));
    ui.horizontal_wrapped(|ui| {
        ui.label("Show:");
        for i in 0..6 {
            let label = RichText::new(format!("{}", i + 1)).strong();
            if ui.selectable_label(k == i, label).clicked() {
                state.select(i);
            }
        }
    });
    if let Some(name) = state.scene_name.clone() {
        ui.add_space(6.0);
        ui.horizontal_wrapped(|ui| {
            ui.label(format!("Scene: {name}"));
            let label = if state.is_playing() {
                "Stop"
            } else {
                "Play path"
            };
            if ui.button(label).on_hover_text("Space").clicked() {
                if state.is_playing() {
                    state.reset();
                } else {
                    state.play_path();
                }
            }
        });
    }
    super::plan_panel::plan_controls(ui, state);
}

fn geometry_tab(ui: &mut egui::Ui, state: &mut AppState) {
    let d = state.design();
    let mut next = d;
    let rows: [(&str, &mut f64, std::ops::RangeInclusive<f64>); 4] = [
        ("a1", &mut next.a1, -2.0..=2.0),
        ("a2", &mut next.a2, -2.0..=2.0),
        ("b1", &mut next.b1, 0.02..=2.0),
        ("b2", &mut next.b2, 0.02..=2.0),
    ];
    let mut changed = false;
    for (label, slot, range) in rows {
        if let Some(v) = length_row(ui, label, *slot, range) {
            *slot = v;
            changed = true;
        }
    }
    if changed {
        match Design::new(next.a1, next.a2, next.b1, next.b2) {
            Ok(valid) => {
                state.checkpoint();
                state.set_design(valid);
            }
            Err(e) => {
                ui.colored_label(ui.visuals().error_fg_color, e.to_string());
            }
        }
    }
    ui.add_space(6.0);
    for (name, q) in [
        ("λ₀", singular::lambda_0(&state.design())),
        ("λπ", singular::lambda_pi(&state.design())),
    ] {
        let verdict = if q.enclosable {
            "inside R4: can be encircled"
        } else {
            "on the curve: cannot be encircled"
        };
        ui.label(format!("{name} = ({:.3}, {:.3}) m, {verdict}", q.l1, q.l2));
    }
}

fn control_tab(ui: &mut egui::Ui, state: &mut AppState) {
    ui.label(RichText::new("Click in joint space to set the PD reference.").weak());
    let mut p = state.params;
    let mut gravity_on = p.gravity > 0.0;
    let mut changed = false;
    egui::Grid::new("control-grid")
        .num_columns(2)
        .spacing([12.0, 6.0])
        .show(ui, |ui| {
            // Each box edits within the valid range of its input (the same ranges as the
            // scene files', README "Valid ranges"), and says it on hover.
            let mut row =
                |ui: &mut egui::Ui, label: &str, value: &mut f64, speed: f64, r: Range| {
                    ui.label(label);
                    changed |= ui
                        .add(
                            egui::DragValue::new(value)
                                .speed(speed)
                                .range(r.min..=r.max)
                                .clamp_existing_to_range(false)
                                .suffix(format!(" {}", r.unit)),
                        )
                        .on_hover_text(format!(
                            "{} to {} {}",
                            limits::show(r.min),
                            limits::show(r.max),
                            r.unit
                        ))
                        .changed();
                    ui.end_row();
                };
            row(ui, "mass", &mut p.mass, 0.01, limits::MASS);
            row(
                ui,
                "slider mass",
                &mut p.slider_mass,
                0.01,
                limits::SLIDER_MASS,
            );
            row(ui, "friction", &mut p.friction, 0.05, limits::FRICTION);
            row(ui, "kp", &mut p.kp, 5.0, limits::KP);
            row(ui, "kd", &mut p.kd, 0.5, limits::KD);
            ui.label("gravity");
            changed |= ui.checkbox(&mut gravity_on, "9.81 m/s²").changed();
            ui.end_row();
        });
    if changed {
        p.gravity = if gravity_on { 9.81 } else { 0.0 };
        if let Ok(valid) = p.validated() {
            state.checkpoint();
            state.params = valid;
            state.mark_changed();
        }
    }
    let [r1, r2] = state.reference();
    let lengths = limits::lengths(state.design().scale());
    ui.horizontal(|ui| {
        ui.label("reference");
        let (mut a, mut b) = (r1, r2);
        let ca = ui
            .add(
                egui::DragValue::new(&mut a)
                    .speed(0.002)
                    .range(lengths.min..=lengths.max)
                    .clamp_existing_to_range(false)
                    .suffix(" m"),
            )
            .changed();
        let cb = ui
            .add(
                egui::DragValue::new(&mut b)
                    .speed(0.002)
                    .range(lengths.min..=lengths.max)
                    .clamp_existing_to_range(false)
                    .suffix(" m"),
            )
            .changed();
        if ca || cb {
            state.set_reference(a, b);
        }
    });
    ui.horizontal(|ui| {
        let run_label = if state.is_running() { "Pause" } else { "Run" };
        if ui
            .button(RichText::new(run_label).strong())
            .on_hover_text("Space")
            .clicked()
        {
            if state.is_running() {
                state.pause();
            } else {
                state.run();
            }
        }
        if ui.button("Step").on_hover_text("→").clicked() {
            state.step();
        }
        if ui.button("Reset").on_hover_text("Home").clicked() {
            state.reset();
        }
    });
    match (state.time(), state.mode_changed()) {
        (Some(t), Some(changed)) => {
            ui.label(format!(
                "t = {t:.2} s   assembly mode {}",
                if changed { "CHANGED" } else { "unchanged" }
            ));
        }
        _ if !state.selected_is_real() => {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                "Select a real assembly mode to simulate.",
            );
        }
        _ => {
            ui.label("Not started.");
        }
    }
}

fn help_overlay(ctx: &egui::Context, state: &mut AppState) {
    let mut open = true;
    egui::Window::new(RichText::new("Shortcuts").heading())
        .open(&mut open)
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_CENTER, egui::vec2(0.0, 0.0))
        .show(ctx, |ui| {
            egui::Grid::new("help-grid")
                .num_columns(2)
                .spacing([24.0, 8.0])
                .show(ui, |ui| {
                    for (keys, what) in SHORTCUTS {
                        ui.label(RichText::new(*keys).strong().monospace());
                        ui.label(*what);
                        ui.end_row();
                    }
                });
        });
    if !open {
        state.show_help = false;
        state.mark_changed();
    }
}
