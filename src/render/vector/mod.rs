//! Vector figures of the 2D panels: [`OffscreenRenderer::render_svg`] draws a frame as SVG
//! ([`svg`]), [`pdf::from_svg`] turns that into PDF.
//!
//! The figure is made from what the views draw for the PNG: the renderer prepares the frame
//! with a [`VectorLog`] in its [`PrepareContext`](super::overlay::PrepareContext), so that
//! - each view's overlay (its [`ShapeList`](super::shapes::ShapeList) and
//!   [`TextList`](super::text::TextList)) is kept on the CPU and written as SVG shapes and
//!   `<text>`, not drawn;
//! - the per-pixel fields (R4, det J, the design map, the plot grounds) are drawn without
//!   their grid lines and singularity curves, read back, and embedded as PNG images (one
//!   colour all over, as a plot ground is, becomes a rectangle); the grid lines they leave out
//!   are written as paths, and the curves traced from the model ([`curves`]).
//!
//! The phi cylinder (3D) has no vector form: [`VECTOR_PANELS`] lists those that do.

pub mod curves;
mod log;
pub mod pdf;
pub mod svg;

use std::cell::RefCell;

pub use log::{Curves, VectorLog, field_curve, plot_grid};

use super::OffscreenRenderer;
use super::error::RenderError;
use super::frame::Frame;
use super::layout::{Layout, Panel, Rect};
use super::palette::Palette;

/// The panels a vector figure can show: every 2D panel.
pub const VECTOR_PANELS: [Panel; 6] = [
    Panel::Robot,
    Panel::Joint,
    Panel::Task,
    Panel::YPlane,
    Panel::Plots,
    Panel::DesignMap,
];

impl OffscreenRenderer {
    /// `frame` laid out by `layout` as an SVG document of the layout's size, the fonts
    /// embedded if `embed_fonts` (see [`svg::SvgWriter::finish`]). Fails with
    /// [`RenderError::NotVector`] if the layout holds a panel outside [`VECTOR_PANELS`].
    pub fn render_svg(
        &mut self,
        frame: &Frame,
        layout: &Layout,
        embed_fonts: bool,
    ) -> Result<String, RenderError> {
        if let Some((p, _)) = layout
            .panels
            .iter()
            .find(|(p, _)| !VECTOR_PANELS.contains(p))
        {
            return Err(RenderError::NotVector { panel: p.name() });
        }
        self.renderer.vector = Some(RefCell::new(VectorLog::default()));
        let mut pixels = Vec::new();
        let drawn = self.render_into(frame, layout, &mut pixels);
        let log = self.renderer.vector.take().map(RefCell::into_inner);
        drawn?;
        let log = log.unwrap_or_default();

        let palette = Palette::of(frame.theme);
        let mut out = svg::SvgWriter::new(layout.width, layout.height, palette.background);
        let r = &self.renderer;
        for &i in &r.prepared {
            for cache in r.views[i].caches() {
                let rect = cache.rect();
                out.image(rect, &crop(&pixels, layout.width, rect));
            }
        }
        for (plot, grid) in &log.grids {
            out.grid(*plot, grid.lines());
        }
        for c in &log.curves {
            out.curves(c);
        }
        for &i in &r.prepared {
            if let Some(o) = r.views[i].overlay() {
                out.shapes(&o.shapes);
                out.text(&o.text);
            }
        }
        out.shapes(&r.chrome.shapes);
        out.text(&r.chrome.text);
        Ok(out.finish(embed_fonts))
    }
}

/// The pixels of `rect` (whole pixels inside the image) out of tightly packed RGBA8 rows
/// `width` pixels wide.
fn crop(pixels: &[u8], width: u32, rect: Rect) -> Vec<u8> {
    let (x0, y0) = (rect.x.max(0.0) as usize, rect.y.max(0.0) as usize);
    let (w, h) = (rect.w as usize, rect.h as usize);
    let stride = width as usize * 4;
    let mut out = Vec::with_capacity(w * h * 4);
    for y in y0..y0 + h {
        let start = y * stride + x0 * 4;
        match pixels.get(start..start + w * 4) {
            Some(row) => out.extend_from_slice(row),
            None => return Vec::new(),
        }
    }
    out
}
