//! The controls (paper p3) and the help overlay, in egui: menus for presets and the view, the
//! Kinematics, Geometry and Control tabs, and every keyboard shortcut. Needs only an
//! `egui::Context`, so the window and the offscreen renderer draw the same controls.

use super::state::{AppState, Tab};
use crate::render::{Rect, Theme};

mod help;
mod links;
mod menus;
mod open_dialog;
mod shortcuts;
mod symbols;
mod tabs;

pub use links::link_to;
pub use open_dialog::{begin_open, poll_opening, watch_drops};
pub use symbols::with_symbols;

pub use help::SHORTCUTS;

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

/// Installs the controls' fonts in `ctx`: egui's own, with Hack (egui's monospace font) added
/// after the proportional family's fallbacks, for the characters Ubuntu Light lacks (arrows
/// such as →, which the planner's messages use), which egui would otherwise draw as an empty
/// box. The views' text falls back to Hack the same way ([`crate::render::text`]). Call it once,
/// when the context is made.
pub fn install_fonts(ctx: &egui::Context) {
    let mut fonts = egui::FontDefinitions::default();
    if let Some(family) = fonts.families.get_mut(&egui::FontFamily::Proportional)
        && !family.iter().any(|name| name == "Hack")
    {
        family.push("Hack".to_owned());
    }
    ctx.set_fonts(fonts);
}

/// Sizes of egui text for a lecture hall, in points.
fn apply_style(ctx: &egui::Context, theme: Theme) {
    let mut visuals = match theme {
        Theme::Dark => egui::Visuals::dark(),
        Theme::Light => egui::Visuals::light(),
    };
    // Greyed ("weak") text at WCAG AA (>= 4.5:1) on egui's panels and windows, not egui's
    // faded default, which a projector washes out: gray 170 on the dark theme's gray 27 is
    // 7.5:1, gray 90 on the light theme's gray 248 is 6.5:1.
    visuals.weak_text_color = Some(match theme {
        Theme::Dark => egui::Color32::from_gray(170),
        Theme::Light => egui::Color32::from_gray(90),
    });
    ctx.set_visuals(visuals);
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
        // A scroll bar always in sight while the controls are taller than their panel (a
        // 1280 x 720 projector): egui's default bar is invisible until hovered, and the
        // planner's buttons below the fold looked absent.
        style.spacing.scroll = egui::style::ScrollStyle {
            bar_width: 8.0,
            ..egui::style::ScrollStyle::solid()
        };
    });
}

/// Draws the controls into `rect` (target pixels; `ppp` pixels per point) and handles the
/// keyboard. `max_scale` bounds the text size on this window ([`crate::app::frame::max_ui_scale`]).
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
    crate::app::plan_panel::poll_pending(ctx, state);
    open_dialog::poll_opening(ctx, state);
    links::poll_copying(ctx, state);
    shortcuts::shortcuts(ctx, state, max_scale, &mut requests);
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
                    menus::menu_row(ui, state, max_scale, &mut requests);
                    ui.separator();
                    tabs::tabs(ui, state);
                    ui.separator();
                    egui::ScrollArea::vertical()
                        .auto_shrink([false, false])
                        .show(ui, |ui| match state.tab {
                            Tab::Kinematics => tabs::kinematics_tab(ui, state),
                            Tab::Geometry => tabs::geometry_tab(ui, state),
                            Tab::Control => tabs::control_tab(ui, state),
                        });
                });
        });
    if state.show_help {
        help::help_overlay(ctx, state);
    }
    open_dialog::open_dialog(ctx, state);
    requests
}

/// Shows an outcome under the menus (and on the terminal).
pub(super) fn tell(state: &mut AppState, outcome: Result<String, String>) {
    let line = match outcome {
        Ok(l) | Err(l) => l,
    };
    crate::platform::log(&line);
    state.recording.message = Some(line);
    state.mark_changed();
}
