//! [`Overlay`]: a view's shapes and text, collected on the CPU each frame and uploaded into the
//! view's own instance buffers; [`PrepareContext`], what a view's `prepare` may use; and
//! [`Painter`], the two together as the shared drawing helpers take them.

use std::cell::RefCell;

use super::field_cache::BlitPipeline;
use super::labels::Labels;
use super::layout::Rect;
use super::palette::Palette;
use super::shapes::{ShapeLayer, ShapeList, ShapePipeline};
use super::text::{Glyphs, TextLayer, TextList, TextPipeline};
use super::vector::VectorLog;

/// The GPU objects every view shares: the two overlay pipelines and the field-cache copy.
#[derive(Clone, Debug)]
pub struct Pipelines {
    /// Anti-aliased 2D primitives.
    pub shapes: ShapePipeline,
    /// Glyph quads.
    pub text: TextPipeline,
    /// Copies cached field images into the target.
    pub blit: BlitPipeline,
}

/// What a view's `prepare` gets: the device and queue (for uploads in place), the glyph cache,
/// the palette of the frame's theme and the size of things.
pub struct PrepareContext<'a> {
    /// The device (only used to grow a buffer that overflows its headroom).
    pub device: &'a wgpu::Device,
    /// The queue, for `write_buffer`.
    pub queue: &'a wgpu::Queue,
    /// The font and the glyph atlas's CPU side.
    pub glyphs: &'a mut Glyphs,
    /// Colours of the frame's theme.
    pub palette: &'a Palette,
    /// Pixels per point: multiply every size in points by it.
    pub ppp: f32,
    /// Target size in pixels.
    pub target: [u32; 2],
    /// While a vector figure is made (`render::vector`): where the views note what their
    /// per-pixel fields would otherwise draw (grid lines, singularity curves), which then
    /// leave it out; the overlays are then kept on the CPU only, not drawn.
    pub vector: Option<&'a RefCell<VectorLog>>,
    /// Whether a per-pixel field draws its grid in the same pass as the rest (every pixel
    /// looking for its line) rather than in a second pass over the lines' bands
    /// (`shaders/grid.wgsl`): slower, the same pixels; for tests of that claim.
    pub grid_in_one_pass: bool,
    /// Whether a field that changes in frame after frame may be drawn as a draft, at a
    /// quarter of its pixels, until it settles ([`super::field_cache`], "Drafts"): the
    /// interactive window's choice, never `render`'s or `record`'s.
    pub drafts: bool,
    /// The time of this frame in seconds, from any origin ([`super::Renderer::set_clock`]):
    /// what decides drafts.
    pub clock: f64,
}

/// Shapes drawn first, then text, both clipped by the caller's choice of clip rectangles.
#[derive(Debug)]
pub struct Overlay {
    /// This frame's primitives (cleared by [`Overlay::begin`]).
    pub shapes: ShapeList,
    /// This frame's glyphs.
    pub text: TextList,
    /// This frame's labels, placed into `text` by [`Overlay::place_labels`].
    pub labels: Labels,
    shape_layer: ShapeLayer,
    text_layer: TextLayer,
}

impl Overlay {
    /// An empty overlay with its own instance buffers.
    pub fn new(device: &wgpu::Device, pipelines: &Pipelines) -> Self {
        Overlay {
            shapes: ShapeList::new(),
            text: TextList::new(),
            labels: Labels::default(),
            shape_layer: pipelines.shapes.layer(device),
            text_layer: pipelines.text.layer(device),
        }
    }

    /// Starts a frame: forgets the last frame's shapes, text and labels (keeping the
    /// allocations); this frame's labels stay inside `panel`.
    pub fn begin(&mut self, panel: Rect, ppp: f32) {
        self.shapes.clear();
        self.text.clear();
        self.labels.begin(panel, ppp);
    }

    /// Places the queued labels (see [`Labels::place`]) and draws them into the text.
    pub fn place_labels(&mut self, cx: &mut PrepareContext<'_>) {
        self.labels
            .place(cx.glyphs, &mut self.shapes, &mut self.text);
    }

    /// This overlay's shapes and text with the context's glyphs, palette and pixels per point,
    /// for the shared drawing helpers ([`axes::draw_panel_frame`](super::axes::draw_panel_frame),
    /// [`axes::draw_axes`](super::axes::draw_axes)).
    pub fn painter<'p>(&'p mut self, cx: &'p mut PrepareContext<'_>) -> Painter<'p> {
        Painter {
            shapes: &mut self.shapes,
            text: &mut self.text,
            labels: &mut self.labels,
            glyphs: cx.glyphs,
            palette: cx.palette,
            ppp: cx.ppp,
        }
    }

    /// Uploads this frame's shapes and text (nothing while a vector figure is made: it writes
    /// them itself, over the fields' pixels).
    pub fn upload(&mut self, cx: &PrepareContext<'_>) {
        if cx.vector.is_some() {
            self.shape_layer.upload(cx.device, cx.queue, &[]);
            self.text_layer.upload(cx.device, cx.queue, &[]);
            return;
        }
        self.shape_layer
            .upload(cx.device, cx.queue, self.shapes.instances());
        self.text_layer
            .upload(cx.device, cx.queue, self.text.instances());
    }

    /// Draws the shapes, then the text.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        self.shape_layer.draw(pass);
        self.text_layer.draw(pass);
    }
}

/// Where a view draws in 2D this frame, like egui's `Painter`: its shapes and text, the glyphs
/// the text needs, the theme's colours and the pixels per point (multiply every size in points
/// by it). Made by [`Overlay::painter`].
pub struct Painter<'p> {
    /// The view's primitives.
    pub shapes: &'p mut ShapeList,
    /// The view's glyphs.
    pub text: &'p mut TextList,
    /// The view's labels, placed when it is done.
    pub labels: &'p mut Labels,
    /// The font and the glyph atlas's CPU side.
    pub glyphs: &'p mut Glyphs,
    /// Colours of the frame's theme.
    pub palette: &'p Palette,
    /// Pixels per point.
    pub ppp: f32,
}

/// Restricts the next draws of `pass` to `rect` (viewport and scissor), so that a per-pixel
/// shader runs only over its own panel. Returns false if nothing of `rect` is on the target.
pub fn restrict_to(pass: &mut wgpu::RenderPass<'_>, rect: Rect, target: [u32; 2]) -> bool {
    let Some((x, y, w, h)) = rect.scissor(target[0], target[1]) else {
        return false;
    };
    pass.set_viewport(x as f32, y as f32, w as f32, h as f32, 0.0, 1.0);
    pass.set_scissor_rect(x, y, w, h);
    true
}

/// Undoes [`restrict_to`]: the whole target again.
pub fn unrestrict(pass: &mut wgpu::RenderPass<'_>, target: [u32; 2]) {
    pass.set_viewport(0.0, 0.0, target[0] as f32, target[1] as f32, 0.0, 1.0);
    pass.set_scissor_rect(0, 0, target[0], target[1]);
}
