//! The controls (paper p3) and the help overlay, in egui: menus for presets and the view, the
//! Kinematics, Geometry and Control tabs, and every keyboard shortcut. Needs only an
//! `egui::Context`, so the window and the offscreen renderer draw the same controls.

use super::state::{AppState, Tab};
use crate::model::{Design, singular};
use crate::render::{Rect, Theme};
use crate::scene::presets::{PRESETS, preset};
use egui::{Align, Key, Layout, Modifiers, RichText};

/// What the controls ask of the window that they cannot do themselves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WindowRequest {
    /// Toggle full screen (F11).
    ToggleFullscreen,
    /// Close the application.
    Quit,
    /// Start or stop recording the window (Ctrl R).
    ToggleRecording,
}

/// The shortcuts, as shown by the help overlay (F1).
pub const SHORTCUTS: &[(&str, &str)] = &[
    ("F1", "show or hide this help"),
    ("F11", "full screen"),
    ("Ctrl +  /  Ctrl -", "larger / smaller text and lines"),
    ("Ctrl 0", "default size"),
    ("Ctrl Z", "undo the last change"),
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
/// keyboard. Returns what the window must do.
pub fn show(ui: &mut egui::Ui, state: &mut AppState, rect: Rect, ppp: f32) -> Vec<WindowRequest> {
    let ctx = ui.ctx().clone();
    apply_style(&ctx, state.theme);
    let mut requests = Vec::new();
    super::plan_panel::poll_pending(&ctx, state);
    shortcuts(&ctx, state, &mut requests);
    let area = egui::Rect::from_min_size(
        egui::pos2(rect.x / ppp, rect.y / ppp),
        egui::vec2(rect.w / ppp, rect.h / ppp),
    );
    // A narrow panel (a 1024-pixel projector) gets shorter sliders, so that a slider row (label,
    // slider, number box: the slider plus about 112 points) stays inside the panel.
    let inner = area.width() - 24.0;
    ctx.all_styles_mut(|style| style.spacing.slider_width = (inner - 112.0).clamp(60.0, 200.0));
    let builder = egui::UiBuilder::new()
        .max_rect(area)
        .layout(Layout::top_down(Align::Min));
    ui.scope_builder(builder, |ui| {
        egui::Frame::new()
            .fill(ui.visuals().panel_fill)
            .stroke(ui.visuals().widgets.noninteractive.bg_stroke)
            .corner_radius(6.0)
            .inner_margin(12.0)
            .show(ui, |ui| {
                ui.set_min_size(area.size() - egui::vec2(24.0, 24.0));
                ui.set_max_size(area.size() - egui::vec2(24.0, 24.0));
                menu_row(ui, state, &mut requests);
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
        help_overlay(&ctx, state);
    }
    requests
}

fn shortcuts(ctx: &egui::Context, state: &mut AppState, requests: &mut Vec<WindowRequest>) {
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
        state.ui_scale = (state.ui_scale * 1.1).min(3.0);
        state.mark_changed();
    }
    if ctrl(Key::Minus) {
        state.ui_scale = (state.ui_scale / 1.1).max(0.5);
        state.mark_changed();
    }
    if ctrl(Key::Num0) {
        state.ui_scale = 1.0;
        state.mark_changed();
    }
    if ctrl(Key::Z) {
        state.undo();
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
    if pressed(Key::Escape) && state.show_help {
        state.show_help = false;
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

fn menu_row(ui: &mut egui::Ui, state: &mut AppState, requests: &mut Vec<WindowRequest>) {
    ui.horizontal_wrapped(|ui| {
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
                    state.ui_scale = (state.ui_scale / 1.1).max(0.5);
                    state.mark_changed();
                }
                ui.label(format!("size {:.0} %", state.ui_scale * 100.0));
                if ui.button("A+").clicked() {
                    state.ui_scale = (state.ui_scale * 1.1).min(3.0);
                    state.mark_changed();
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
            .add_enabled(state.can_undo(), egui::Button::new("Undo"))
            .on_hover_text("Ctrl Z")
            .clicked()
        {
            state.undo();
        }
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
            let slider = ui.add(egui::Slider::new(&mut v, range).show_value(false));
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
            let mut row =
                |ui: &mut egui::Ui, label: &str, value: &mut f64, speed: f64, suffix: &str| {
                    ui.label(label);
                    changed |= ui
                        .add(
                            egui::DragValue::new(value)
                                .speed(speed)
                                .range(0.0..=1e5)
                                .suffix(suffix),
                        )
                        .changed();
                    ui.end_row();
                };
            row(ui, "mass", &mut p.mass, 0.01, " kg");
            row(ui, "slider mass", &mut p.slider_mass, 0.01, " kg");
            row(ui, "friction", &mut p.friction, 0.05, " N s/m");
            row(ui, "kp", &mut p.kp, 5.0, " N/m");
            row(ui, "kd", &mut p.kd, 0.5, " N s/m");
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
    ui.horizontal(|ui| {
        ui.label("reference");
        let (mut a, mut b) = (r1, r2);
        let ca = ui
            .add(
                egui::DragValue::new(&mut a)
                    .speed(0.002)
                    .range(0.0..=10.0)
                    .suffix(" m"),
            )
            .changed();
        let cb = ui
            .add(
                egui::DragValue::new(&mut b)
                    .speed(0.002)
                    .range(0.0..=10.0)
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
