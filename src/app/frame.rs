//! One frame of the whole application: the layout for a target size, and the egui pass that
//! draws the controls. Shared by the window and the offscreen renderer so that both show the
//! same pixels for the same state.

use super::state::AppState;
use super::ui::{self, WindowRequest};
use crate::render::{Layout, Panel, layout::default_pixels_per_point};

/// The smallest drawing area, in points, that the views and controls keep however far the
/// text is enlarged (Ctrl +): below it the panels would collapse to slivers. 1024x768 at
/// 100 % is above it, so every supported window can be used at its default size.
pub const MIN_POINTS: [f32; 2] = [960.0, 600.0];

/// The pixels per point before the user's text size: the 1080p-equivalent of the target
/// ([`default_pixels_per_point`]) of the target measured in logical pixels, times the
/// system's scale factor (winit's `scale_factor`: 2 on a 200 % projector).
pub fn base_pixels_per_point(width: u32, height: u32, scale_factor: f32) -> f32 {
    let sf = sanitize_scale_factor(scale_factor);
    let logical = |v: u32| (v as f32 / sf).round().max(1.0) as u32;
    default_pixels_per_point(logical(width), logical(height)) * sf
}

/// The largest text size (multiplier of [`base_pixels_per_point`]) that leaves the target at
/// least [`MIN_POINTS`]; never below 1 (a small window keeps its default size) nor above 3.
pub fn max_ui_scale(width: u32, height: u32, scale_factor: f32) -> f32 {
    let base = base_pixels_per_point(width, height, scale_factor);
    let fit = (width as f32 / MIN_POINTS[0]).min(height as f32 / MIN_POINTS[1]);
    (fit / base).clamp(1.0, 3.0)
}

/// The text size actually used for `state` on this target: the user's choice, bounded by
/// [`max_ui_scale`].
pub fn effective_ui_scale(state: &AppState, width: u32, height: u32, scale_factor: f32) -> f32 {
    state
        .ui_scale
        .min(max_ui_scale(width, height, scale_factor))
}

/// A scale factor a display may report, made usable (finite, between 0.25 and 8).
fn sanitize_scale_factor(scale_factor: f32) -> f32 {
    if scale_factor.is_finite() {
        scale_factor.clamp(0.25, 8.0)
    } else {
        1.0
    }
}

/// The layout of the full application frame for a `width` x `height` target at scale factor 1
/// (offscreen pictures).
pub fn layout(state: &AppState, width: u32, height: u32) -> Layout {
    layout_scaled(state, width, height, 1.0)
}

/// The layout of the full application frame for a `width` x `height` window whose display
/// reports `scale_factor`.
pub fn layout_scaled(state: &AppState, width: u32, height: u32, scale_factor: f32) -> Layout {
    let mut layout = Layout::full(width, height, state.show_plots);
    layout.pixels_per_point = base_pixels_per_point(width, height, scale_factor)
        * effective_ui_scale(state, width, height, scale_factor);
    if state.show_design_map {
        layout.replace_panel(Panel::Task, Panel::DesignMap);
    }
    if state.has_caption() {
        layout = layout.with_caption_strip();
    }
    layout
}

/// Runs the controls for one frame; `input` is what the window gathered (or a synthetic,
/// empty input offscreen), with positions in logical pixels of a display whose scale factor is
/// `scale_factor` (what egui-winit gives; 1 offscreen). egui's points are the layout's points,
/// so that text and widgets scale with the views.
pub fn run_ui(
    ctx: &egui::Context,
    state: &mut AppState,
    layout: &Layout,
    mut input: egui::RawInput,
    scale_factor: f32,
) -> (egui::FullOutput, Vec<WindowRequest>) {
    let ppp = layout.pixels_per_point;
    rescale_positions(&mut input, sanitize_scale_factor(scale_factor) / ppp);
    input.screen_rect = Some(egui::Rect::from_min_size(
        egui::Pos2::ZERO,
        egui::vec2(layout.width as f32 / ppp, layout.height as f32 / ppp),
    ));
    if let Some(v) = input.viewports.get_mut(&egui::ViewportId::ROOT) {
        v.native_pixels_per_point = Some(ppp);
    }
    // egui's own Ctrl +/- zoom would fight the layout's pixels per point; ours is in `ui`.
    ctx.options_mut(|o| o.zoom_with_keyboard = false);
    ctx.set_zoom_factor(1.0);
    let controls = layout.rect_of(Panel::Controls);
    let max_scale = max_ui_scale(layout.width, layout.height, scale_factor);
    let mut requests = Vec::new();
    // The controls live in an area of their own over the controls panel, not in the root UI:
    // egui then counts only that panel (and popups, the help window) as "over egui", and the
    // pointer on the views goes to the views.
    let output = ctx.run_pass(input, |ctx| {
        if let Some(rect) = controls {
            requests = ui::show(ctx, state, rect, ppp, max_scale);
        }
    });
    (output, requests)
}

/// Scales every pointer position in `input` by `factor` (from the points egui-winit used to
/// the layout's points).
fn rescale_positions(input: &mut egui::RawInput, factor: f32) {
    if !factor.is_finite() || (factor - 1.0).abs() < 1e-6 {
        return;
    }
    let scale = |p: &mut egui::Pos2| *p = egui::pos2(p.x * factor, p.y * factor);
    for event in &mut input.events {
        match event {
            egui::Event::PointerMoved(p) => scale(p),
            egui::Event::PointerButton { pos, .. } => scale(pos),
            egui::Event::Touch { pos, .. } => scale(pos),
            egui::Event::MouseMoved(delta) => *delta *= factor,
            _ => {}
        }
    }
}
