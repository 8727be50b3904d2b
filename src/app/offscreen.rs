//! The whole application frame, controls included, rendered offscreen: what the window shows
//! for a state, as pixels (for `rprpr render --panel all`, recordings and tests).

use super::egui_layer::EguiLayer;
use super::frame;
use super::state::AppState;
use crate::render::{Layout, OffscreenRenderer, Panel, RenderError};

/// What a picture shows.
#[derive(Debug, Clone, PartialEq)]
pub enum PanelChoice {
    /// The whole window, controls included.
    Window,
    /// These views, packed to fill the picture.
    Panels(Vec<Panel>),
}

/// An offscreen renderer of the views plus an egui context and painter for the controls.
pub struct AppRenderer {
    /// The views' renderer and its target.
    pub offscreen: OffscreenRenderer,
    egui_layer: EguiLayer,
    ctx: egui::Context,
    /// The display scale factor the whole frame is drawn for (1 by default; 2 draws what a
    /// window on a 200 % display shows: text and lines twice as large).
    pub scale_factor: f32,
}

/// The most egui passes a picture takes to settle (see [`AppRenderer::render_into`]).
const MAX_PASSES: usize = 6;

impl AppRenderer {
    /// A renderer on the best adapter in `preference` order (natively, as
    /// [`OffscreenRenderer::new`]).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn new(preference: crate::render::BackendPreference) -> Result<Self, RenderError> {
        let offscreen = OffscreenRenderer::new(preference)?;
        let egui_layer = EguiLayer::new(&offscreen.gpu, crate::render::OffscreenTarget::FORMAT);
        let ctx = egui::Context::default();
        crate::app::ui::install_fonts(&ctx);
        // A picture shows the controls as they settle in the window, not a moment of their
        // fades (the controls' scroll bar fades in over a tenth of a second there): the same
        // pixels on every render of the same state.
        ctx.all_styles_mut(|style| style.animation_time = 0.0);
        Ok(AppRenderer {
            offscreen,
            egui_layer,
            ctx,
            scale_factor: 1.0,
        })
    }

    /// The layout of the full frame for `state` at this size, without panels that have no
    /// view yet.
    pub fn layout(&self, state: &AppState, width: u32, height: u32) -> Layout {
        let mut layout = frame::layout_scaled(state, width, height, self.scale_factor);
        let renderer = &self.offscreen.renderer;
        layout
            .panels
            .retain(|(p, _)| *p == Panel::Controls || renderer.has_view(*p));
        layout
    }

    /// Renders `state` as the window would show it at `width` x `height`, into `out` as
    /// tightly packed RGBA8 (sRGB).
    pub fn render_into(
        &mut self,
        state: &mut AppState,
        width: u32,
        height: u32,
        out: &mut Vec<u8>,
    ) -> Result<(), RenderError> {
        let layout = self.layout(state, width, height);
        // egui lays a frame out from what it measured in the previous one: two passes settle
        // the controls; a window that has just opened (the help) takes more, and says so by
        // asking for the next frame at once, as the window would draw it.
        let mut output = None;
        for pass in 0..MAX_PASSES {
            let settled = pass >= 2
                && output.as_ref().is_some_and(|o: &egui::FullOutput| {
                    o.viewport_output
                        .get(&egui::ViewportId::ROOT)
                        .is_none_or(|v| !v.repaint_delay.is_zero())
                });
            if settled {
                break;
            }
            let (o, _) = frame::run_ui(
                &self.ctx,
                state,
                &layout,
                egui::RawInput::default(),
                self.scale_factor,
            );
            self.egui_layer
                .update_textures(&self.offscreen.gpu, &o.textures_delta);
            if let Some(previous) = output.replace(o) {
                let previous: egui::FullOutput = previous;
                self.egui_layer.free_textures(&previous.textures_delta);
            }
        }
        let Some(output) = output else {
            return Err(RenderError::EmptyTarget);
        };
        let delta = output.textures_delta.clone();
        let picture = state.frame();
        let controls = layout.rect_of(Panel::Controls);
        let (layer, ctx) = (&mut self.egui_layer, &self.ctx);
        let renderer = &mut self.offscreen;
        let background = crate::render::Palette::of(picture.theme)
            .background
            .to_wgpu();
        renderer.render_with_overlay_into(
            &picture,
            &layout,
            out,
            |gpu, encoder, texture, view| match controls {
                Some(rect) => {
                    layer.paint_region(gpu, ctx, encoder, texture, view, output, rect, background)
                }
                None => layer.paint(gpu, ctx, encoder, view, [width, height], output),
            },
        )?;
        self.egui_layer.free_textures(&delta);
        Ok(())
    }

    /// Makes the next frame draw the controls whole instead of updating the rectangles of
    /// their cached image that changed ([`EguiLayer::forget_cache`]).
    pub fn forget_controls_cache(&mut self) {
        self.egui_layer.forget_cache();
    }

    /// Renders `state` as `choice` says: the whole window, or a list of views packed by
    /// [`Layout::compact`] (no controls). Used by `rprpr record` and `rprpr render`, so that a
    /// recording's frame and a rendered picture of the same state are the same pixels.
    pub fn render_choice_into(
        &mut self,
        state: &mut AppState,
        choice: &PanelChoice,
        width: u32,
        height: u32,
        out: &mut Vec<u8>,
    ) -> Result<(), RenderError> {
        match choice {
            PanelChoice::Window => self.render_into(state, width, height, out),
            PanelChoice::Panels(panels) => {
                // A strip for the caption when the scene has one, the same in every frame.
                let mut layout = Layout::compact(width, height, panels, state.has_caption());
                let renderer = &self.offscreen.renderer;
                layout.panels.retain(|(p, _)| renderer.has_view(*p));
                let frame = state.frame();
                self.offscreen.render_into(&frame, &layout, out)
            }
        }
    }

    /// Like [`AppRenderer::render_into`], returning the pixels.
    pub fn render(
        &mut self,
        state: &mut AppState,
        width: u32,
        height: u32,
    ) -> Result<Vec<u8>, RenderError> {
        let mut out = Vec::new();
        self.render_into(state, width, height, &mut out)?;
        Ok(out)
    }
}
