//! One frame of the whole application: the layout for a target size, and the egui pass that
//! draws the controls. Shared by the window and the offscreen renderer so that both show the
//! same pixels for the same state.

use super::state::AppState;
use super::ui::{self, WindowRequest};
use crate::render::{Layout, Panel};

/// The layout of the full application frame for a `width` x `height` target.
pub fn layout(state: &AppState, width: u32, height: u32) -> Layout {
    let mut layout = Layout::full(width, height, state.show_plots);
    layout.pixels_per_point *= state.ui_scale;
    if state.show_design_map {
        layout.replace_panel(Panel::Task, Panel::DesignMap);
    }
    if state.has_caption() {
        layout = layout.with_caption_strip();
    }
    layout
}

/// Runs the controls for one frame; `input` is what the window gathered (or a synthetic,
/// empty input offscreen). egui's points are the layout's points, so that text and widgets
/// scale with the views.
pub fn run_ui(
    ctx: &egui::Context,
    state: &mut AppState,
    layout: &Layout,
    mut input: egui::RawInput,
) -> (egui::FullOutput, Vec<WindowRequest>) {
    let ppp = layout.pixels_per_point;
    input.screen_rect = Some(egui::Rect::from_min_size(
        egui::Pos2::ZERO,
        egui::vec2(layout.width as f32 / ppp, layout.height as f32 / ppp),
    ));
    if let Some(v) = input.viewports.get_mut(&egui::ViewportId::ROOT) {
        v.native_pixels_per_point = Some(ppp);
    }
    ctx.set_zoom_factor(1.0);
    let controls = layout.rect_of(Panel::Controls);
    let mut requests = Vec::new();
    let output = ctx.run_ui(input, |ui| {
        if let Some(rect) = controls {
            requests = ui::show(ui, state, rect, ppp);
        }
    });
    (output, requests)
}
