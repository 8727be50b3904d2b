//! The renderer: turns a plain [`Frame`] into pixels, into a window surface or an offscreen
//! texture by the same code path. Knows nothing of egui or winit.
//!
//! - [`context`]: the wgpu instance, adapter (Vulkan, then GL) and device.
//! - [`frame`]: what one picture shows; [`layout`]: where each panel goes.
//! - [`shapes`], [`text`], [`axes`]: the 2D drawing every view shares; [`labels`]: placing
//!   labels where they cover nothing.
//! - one module per view ([`joint`], [`task`], [`phi`], [`yplane`], [`robot`], [`plots`],
//!   [`design_map`]): the 2D views are [`view::PanelView`]s around their own
//!   [`view::Content`], the phi cylinder implements [`View`] itself; the field views and the phi
//!   cylinder have a WGSL file of their own in `shaders/`, the others draw shapes and text only
//!   ([`notice`] is their shared large message).
//! - `pipeline`: every shader module and render pipeline is made there, inside a validation
//!   error scope; [`field_layer`]: a per-pixel field and its cache.
//! - [`Renderer`] owns the views and draws a whole frame; [`OffscreenRenderer`] adds a target
//!   and reads the pixels back.

pub mod axes;
pub mod background;
pub mod context;
pub mod design_map;
pub mod error;
pub mod field_cache;
pub mod field_layer;
pub mod frame;
pub mod ground;
pub mod instances;
pub mod joint;
pub mod labels;
pub mod layout;
pub mod notice;
pub mod offscreen;
pub mod overlay;
pub mod palette;
pub mod phi;
mod pipeline;
pub mod plots;
pub mod robot;
pub mod shapes;
pub mod task;
pub mod text;
pub mod vector;
pub mod view;
pub mod yplane;

pub use context::{BackendPreference, GpuContext};
pub use error::RenderError;
pub use frame::{BareColours, Frame, Range2, ViewRange, ViewRanges};
pub use layout::{Layout, Panel, Rect};
pub use offscreen::OffscreenTarget;
pub use palette::{Palette, Theme};
pub use view::View;

use overlay::{Overlay, Pipelines, PrepareContext};
use shapes::ShapePipeline;
use text::{Glyphs, HAlign, TextPipeline, VAlign};

/// Owns every view and the shared pipelines; draws a [`Frame`] laid out by a [`Layout`] into
/// any colour target of the format it was made for.
pub struct Renderer {
    pipelines: Pipelines,
    glyphs: Glyphs,
    views: Vec<Box<dyn View>>,
    /// Frame-wide text (the caption).
    chrome: Overlay,
    format: wgpu::TextureFormat,
    clear: wgpu::Color,
    /// Indices into `views` of the views prepared for the current frame, in layout order.
    prepared: Vec<usize>,
    /// While a vector figure is made: what the fields leave for it to draw (see [`vector`]).
    vector: Option<std::cell::RefCell<vector::VectorLog>>,
    /// See [`Renderer::set_grid_in_one_pass`].
    grid_in_one_pass: bool,
    /// See [`Renderer::set_drafts`] and [`Renderer::allow_drafts`].
    drafts: bool,
    /// Whether the views' draft pipelines are made ([`Renderer::set_drafts`]).
    drafts_ready: bool,
    /// See [`Renderer::set_clock`].
    clock: f64,
    /// What a target that allows copies gets instead of a clear.
    background: background::Background,
    /// The target size and the rectangles the views' cached images covered in the last frame
    /// drawn with copies: where this frame's background is left out.
    covered: ([u32; 2], Vec<background::PixelRect>),
}

/// Size of a caption in its own strip, points.
const CAPTION_SIZE: f32 = 26.0;

impl Renderer {
    /// Builds every view's pipeline for targets of `format`.
    pub fn new(gpu: &GpuContext, format: wgpu::TextureFormat) -> Result<Self, RenderError> {
        let device = &gpu.device;
        let pipelines = Pipelines {
            shapes: ShapePipeline::new(device, format)?,
            text: TextPipeline::new(device, format)?,
            blit: field_cache::BlitPipeline::new(device, format)?,
        };
        let s = view::Setup {
            device,
            format,
            pipelines: &pipelines,
        };
        let views: Vec<Box<dyn View>> = vec![
            Box::new(joint::JointView::new(&s)?),
            Box::new(task::TaskView::new(&s)?),
            Box::new(phi::PhiView::new(&s)?),
            Box::new(yplane::YPlaneView::new(&s)?),
            Box::new(robot::RobotView::new(&s)),
            Box::new(plots::PlotsView::new(&s)?),
            Box::new(design_map::DesignMapView::new(&s)?),
        ];
        Ok(Renderer {
            chrome: Overlay::new(device, &pipelines),
            glyphs: Glyphs::new()?,
            pipelines,
            views,
            format,
            clear: wgpu::Color::BLACK,
            prepared: Vec::new(),
            vector: None,
            grid_in_one_pass: false,
            drafts: false,
            drafts_ready: false,
            clock: 0.0,
            background: background::Background::new(),
            covered: ([0, 0], Vec::new()),
        })
    }

    /// Makes every view redraw its cached images at the next frame.
    pub fn invalidate_caches(&mut self) {
        for v in &mut self.views {
            v.invalidate_cache();
        }
    }

    /// Makes the per-pixel fields draw their grid lines in the same pass as the rest, every
    /// pixel looking for its nearest line, instead of in a second pass over narrow bands
    /// around the lines (the default; `shaders/grid.wgsl`). The pixels are the same, only
    /// slower on a CPU rasteriser: this is how the tests check that.
    pub fn set_grid_in_one_pass(&mut self, one_pass: bool) {
        if one_pass != self.grid_in_one_pass {
            self.grid_in_one_pass = one_pass;
            self.invalidate_caches();
        }
    }

    /// Lets the draftable per-pixel fields (joint space, task space, design map) be drawn as
    /// drafts while they keep changing, at half the resolution in each direction, and in full
    /// once they have settled ([`field_cache`], "Drafts"): for the interactive window on a CPU
    /// rasteriser, where a dragged design slider redraws them every frame. Off by default, and
    /// so for `render`, `record` and vector figures. The draft pipelines are compiled the first
    /// time drafts are allowed; a draft on the screen is redrawn in full at the next frame
    /// once they are not.
    pub fn set_drafts(&mut self, gpu: &GpuContext, drafts: bool) -> Result<(), RenderError> {
        if drafts && !self.drafts_ready {
            for v in &mut self.views {
                v.enable_drafts(&gpu.device)?;
            }
            self.drafts_ready = true;
        }
        self.drafts = drafts;
        Ok(())
    }

    /// Turns drafts off for the coming frames (a recording, a screenshot), or on again if
    /// [`Renderer::set_drafts`] made them ready; a renderer whose drafts were never made
    /// stays without them.
    pub fn allow_drafts(&mut self, allowed: bool) {
        self.drafts = allowed && self.drafts_ready;
    }

    /// Sets the time of the next frame, in seconds from any origin (the window's clock; a
    /// timed workload's frame times): drafts are drawn while a field changes again within
    /// [`field_cache::DRAFT_WITHIN`] of its last change, and drawn in full once it has not
    /// changed for [`field_cache::SETTLE_AFTER`].
    pub fn set_clock(&mut self, seconds: f64) {
        self.clock = seconds;
    }

    /// Whether the last frame showed a draft of a field.
    pub fn showing_drafts(&self) -> bool {
        self.drafts_settle_at().is_some()
    }

    /// When the drafts the last frame showed are due to be drawn in full (on the clock of
    /// [`Renderer::set_clock`]), if it showed any: the window must draw a frame then, whether
    /// or not anything else asks for one.
    pub fn drafts_settle_at(&self) -> Option<f64> {
        self.prepared
            .iter()
            .filter_map(|&i| self.views[i].draft_settles_at())
            .min_by(f64::total_cmp)
    }

    /// How many times the views have redrawn cached images (fields) so far: it grows only
    /// when a field's inputs (design, range, size, theme) change.
    pub fn cache_redraws(&self) -> usize {
        self.views.iter().map(|v| v.cache_redraws()).sum()
    }

    /// Whether a view exists for `panel`.
    pub fn has_view(&self, panel: Panel) -> bool {
        self.views.iter().any(|v| v.panel() == panel)
    }

    /// Writes everything `frame` needs into the views' buffers (every panel of the layout has a
    /// view but the controls, which the UI draws).
    pub fn prepare(
        &mut self,
        gpu: &GpuContext,
        frame: &Frame,
        layout: &Layout,
    ) -> Result<(), RenderError> {
        // The glyph atlas keeps every glyph at every size it has drawn; once it is full (many
        // text sizes: Ctrl + and - again and again), it starts afresh with what this frame needs.
        if self.glyphs.overflowed() {
            self.glyphs.clear();
        }
        self.prepare_views(gpu, frame, layout)?;
        if self.glyphs.overflowed() {
            // This frame's own glyphs did not fit beside older ones: lay it out again from an
            // empty atlas.
            self.glyphs.clear();
            self.prepare_views(gpu, frame, layout)?;
        }
        Ok(())
    }

    /// [`Renderer::prepare`] with a glyph atlas that has room.
    fn prepare_views(
        &mut self,
        gpu: &GpuContext,
        frame: &Frame,
        layout: &Layout,
    ) -> Result<(), RenderError> {
        let palette = Palette::of(frame.theme);
        self.clear = palette.background.to_wgpu();
        if let Some(log) = &self.vector {
            // A second pass (after the glyph atlas overflowed) notes everything again.
            *log.borrow_mut() = vector::VectorLog::default();
        }
        let target = [layout.width, layout.height];
        let mut cx = PrepareContext {
            device: &gpu.device,
            queue: &gpu.queue,
            glyphs: &mut self.glyphs,
            palette: &palette,
            ppp: layout.pixels_per_point,
            target,
            vector: self.vector.as_ref(),
            grid_in_one_pass: self.grid_in_one_pass,
            drafts: self.drafts && self.vector.is_none(),
            clock: self.clock,
        };
        self.prepared.clear();
        for (panel, rect) in &layout.panels {
            if let Some(i) = self.views.iter().position(|v| v.panel() == *panel) {
                self.views[i].prepare(&mut cx, frame, *rect)?;
                self.prepared.push(i);
            }
        }
        self.chrome.begin(
            Rect::new(0.0, 0.0, layout.width as f32, layout.height as f32),
            layout.pixels_per_point,
        );
        if let (Some(caption), None) = (&frame.caption, frame.bare) {
            let ppp = layout.pixels_per_point;
            match layout.caption_strip {
                // Recordings: large, bright and centred in its own strip, to be read from the
                // back of a lecture hall.
                Some(strip) => {
                    self.chrome.text.text(
                        cx.glyphs,
                        caption,
                        [strip.x + 0.5 * strip.w, strip.y + 0.5 * strip.h + 2.0 * ppp],
                        (CAPTION_SIZE * ppp).round(),
                        palette.text,
                        HAlign::Center,
                        VAlign::Center,
                    );
                }
                // A stamp at the top right, where it fits in the right 40 % of the picture:
                // further left it would run into a panel's title and its notes (the design
                // map's "for b1 = ..."), which matter more.
                None => {
                    let size = (axes::size::AXIS_TITLE * ppp).round();
                    if cx.glyphs.width(caption, size) + 18.0 * ppp <= 0.4 * layout.width as f32 {
                        self.chrome.text.text(
                            cx.glyphs,
                            caption,
                            [layout.width as f32 - 18.0 * ppp, 12.0 * ppp],
                            size,
                            palette.text_muted,
                            HAlign::Right,
                            VAlign::Top,
                        );
                    }
                }
            }
        }
        self.chrome.upload(&cx);
        self.pipelines
            .shapes
            .set_target_size(&gpu.queue, layout.width, layout.height);
        self.pipelines
            .text
            .prepare(&gpu.queue, &mut self.glyphs, layout.width, layout.height);
        Ok(())
    }

    /// The panels of the last prepared frame with each one's overlay (its shapes and text as
    /// drawn, in target pixels), in layout order; a view without an overlay is left out. What
    /// the vector writer writes, and what the tests of label placement read.
    pub fn overlays(&self) -> impl Iterator<Item = (Panel, &Overlay)> {
        self.prepared
            .iter()
            .filter_map(|&i| Some((self.views[i].panel(), self.views[i].overlay()?)))
    }

    /// The clear colour of the last prepared frame (its theme's background).
    pub fn clear_colour(&self) -> wgpu::Color {
        self.clear
    }

    /// Records the prepared frame's draws into `pass`, which must target the size the last
    /// layout was made for.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        for &i in &self.prepared {
            self.views[i].draw(pass);
        }
        self.chrome.draw(pass);
    }

    /// Prepares `frame` and records it into `target` (a window's surface texture or an
    /// offscreen texture) through `view`, a view of it; the caller submits the encoder (after
    /// adding, say, a readback copy).
    ///
    /// Where `target` allows `COPY_DST`, it is filled by a copy of a [`background::Background`]
    /// (submitted at once, before the frame is prepared) and the cached fields are copied in
    /// before the pass that draws the rest (a copy shades no pixels: on a CPU rasteriser this
    /// is the cheap way); otherwise one pass clears and draws everything.
    pub fn render(
        &mut self,
        gpu: &GpuContext,
        target: &wgpu::Texture,
        view: &wgpu::TextureView,
        frame: &Frame,
        layout: &Layout,
    ) -> Result<wgpu::CommandEncoder, RenderError> {
        let copy = target.usage().contains(wgpu::TextureUsages::COPY_DST)
            && target.format() == self.format;
        let size = [target.width(), target.height()];
        if self.covered.0 != size || !copy {
            self.covered = (size, Vec::new());
        }
        if copy {
            // The background outside what the caches covered last frame (layouts seldom
            // change); checked below against what they cover in this one.
            let colour = Palette::of(frame.theme).background.to_wgpu();
            self.background
                .fill(&gpu.device, &gpu.queue, target, colour, &self.covered.1);
        }
        self.prepare(gpu, frame, layout)?;
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("rprpr frame"),
            });
        if copy {
            let mut covered = Vec::new();
            for &i in &self.prepared {
                self.views[i].copy_regions(size[0], size[1], &mut covered);
            }
            if covered != self.covered.1 {
                // Not what was assumed: the background goes where the caches were instead,
                // before this frame's caches are copied over it.
                self.background
                    .restore(&mut encoder, target, &self.covered.1);
                self.covered.1 = covered;
            }
            for &i in &self.prepared {
                self.views[i].copy_cached(&mut encoder, target);
            }
        }
        {
            let mut pass = begin_pass(&mut encoder, view, (!copy).then_some(self.clear));
            self.draw(&mut pass);
        }
        Ok(encoder)
    }
}

/// A render pass over `view` that clears it to `clear` and stores the result.
pub fn begin_clear_pass<'e>(
    encoder: &'e mut wgpu::CommandEncoder,
    view: &wgpu::TextureView,
    clear: wgpu::Color,
) -> wgpu::RenderPass<'e> {
    begin_pass(encoder, view, Some(clear))
}

/// Records a copy of the rectangle at `(x, y)`, `width` x `height` pixels, of `from` into the
/// same rectangle of `to` (same format, `COPY_SRC` and `COPY_DST`).
pub fn copy_same_rect(
    encoder: &mut wgpu::CommandEncoder,
    from: &wgpu::Texture,
    to: &wgpu::Texture,
    [x, y, width, height]: [u32; 4],
) {
    let origin = wgpu::Origin3d { x, y, z: 0 };
    encoder.copy_texture_to_texture(
        wgpu::TexelCopyTextureInfo {
            origin,
            ..from.as_image_copy()
        },
        wgpu::TexelCopyTextureInfo {
            origin,
            ..to.as_image_copy()
        },
        wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
    );
}

/// A render pass over `view` that clears it to `clear`, or keeps its contents with `None`.
fn begin_pass<'e>(
    encoder: &'e mut wgpu::CommandEncoder,
    view: &wgpu::TextureView,
    clear: Option<wgpu::Color>,
) -> wgpu::RenderPass<'e> {
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some("rprpr pass"),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load: clear.map_or(wgpu::LoadOp::Load, wgpu::LoadOp::Clear),
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    })
}

/// A [`Renderer`] with an offscreen target of its own: frames in, RGBA8 pixels out.
pub struct OffscreenRenderer {
    /// The GPU context.
    pub gpu: GpuContext,
    /// The renderer, for `Rgba8UnormSrgb` targets.
    pub renderer: Renderer,
    target: Option<OffscreenTarget>,
    /// Whether the target allows copies into it (as offscreen targets do; some window
    /// surfaces do not).
    copy_dst: bool,
}

impl OffscreenRenderer {
    /// A context on the best adapter (`preference` order) and a renderer for it (natively: a
    /// page has no headless context, as it cannot wait for one).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn new(preference: BackendPreference) -> Result<Self, RenderError> {
        let gpu = GpuContext::new_headless(preference)?;
        let renderer = Renderer::new(&gpu, OffscreenTarget::FORMAT)?;
        Ok(OffscreenRenderer {
            gpu,
            renderer,
            target: None,
            copy_dst: true,
        })
    }

    /// Whether the target allows `COPY_DST` (the default). Without it the renderer takes the
    /// path a window surface without copies takes: one pass that also draws the cached
    /// fields with a copy shader. The pixels are the same.
    pub fn set_target_copy_dst(&mut self, copy_dst: bool) {
        if copy_dst != self.copy_dst {
            self.copy_dst = copy_dst;
            self.target = None;
        }
    }

    /// The target of this size, (re)created when the size changes.
    fn target(&mut self, width: u32, height: u32) -> Result<&OffscreenTarget, RenderError> {
        let fits = self
            .target
            .as_ref()
            .is_some_and(|t| t.width() == width && t.height() == height);
        if !fits {
            self.target = Some(OffscreenTarget::with_usage(
                &self.gpu.device,
                width,
                height,
                self.copy_dst,
            )?);
        }
        self.target.as_ref().ok_or(RenderError::EmptyTarget)
    }

    /// Renders `frame` laid out by `layout` and reads it back into `out` as tightly packed
    /// sRGB RGBA8 rows, top row first.
    pub fn render_into(
        &mut self,
        frame: &Frame,
        layout: &Layout,
        out: &mut Vec<u8>,
    ) -> Result<(), RenderError> {
        self.render_with_overlay_into(frame, layout, out, |_, _, _, _| {})
    }

    /// Like [`OffscreenRenderer::render_into`], with `overlay` recording more drawing (the
    /// application's controls) into the same encoder over the target's view before the
    /// readback.
    pub fn render_with_overlay_into(
        &mut self,
        frame: &Frame,
        layout: &Layout,
        out: &mut Vec<u8>,
        overlay: impl FnOnce(&GpuContext, &mut wgpu::CommandEncoder, &wgpu::Texture, &wgpu::TextureView),
    ) -> Result<(), RenderError> {
        self.target(layout.width, layout.height)?;
        let target = self.target.as_ref().ok_or(RenderError::EmptyTarget)?;
        let scope = self
            .gpu
            .device
            .push_error_scope(wgpu::ErrorFilter::Validation);
        let mut encoder =
            self.renderer
                .render(&self.gpu, target.texture(), target.view(), frame, layout)?;
        overlay(&self.gpu, &mut encoder, target.texture(), target.view());
        target.encode_readback(&mut encoder);
        self.gpu.queue.submit([encoder.finish()]);
        if let Some(error) = pipeline::scope_error(scope, "an offscreen frame") {
            return Err(RenderError::Validation(error.to_string()));
        }
        target.read_rgba_into(&self.gpu.device, out)
    }

    /// As [`Self::render_into`], into a new buffer.
    pub fn render(&mut self, frame: &Frame, layout: &Layout) -> Result<Vec<u8>, RenderError> {
        let mut out = Vec::new();
        self.render_into(frame, layout, &mut out)?;
        Ok(out)
    }

    /// A frame that only clears a `width` x `height` target and reads it back: the floor
    /// of what any frame costs on this device.
    pub fn clear_only_into(
        &mut self,
        width: u32,
        height: u32,
        out: &mut Vec<u8>,
    ) -> Result<(), RenderError> {
        self.target(width, height)?;
        let target = self.target.as_ref().ok_or(RenderError::EmptyTarget)?;
        let mut encoder = self
            .gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("clear-only frame"),
            });
        drop(begin_clear_pass(
            &mut encoder,
            target.view(),
            self.renderer.clear_colour(),
        ));
        target.encode_readback(&mut encoder);
        self.gpu.queue.submit([encoder.finish()]);
        target.read_rgba_into(&self.gpu.device, out)
    }
}

/// Renders one frame offscreen with a new context and renderer and returns its pixels as
/// tightly packed sRGB RGBA8 rows, top first: `panel` alone covering the `width` x `height`
/// image, or the full frame (paper Fig. 2) for `None`. For many frames keep an
/// [`OffscreenRenderer`] instead.
#[cfg(not(target_arch = "wasm32"))]
pub fn render_rgba(
    frame: &Frame,
    width: u32,
    height: u32,
    panel: Option<Panel>,
) -> Result<Vec<u8>, RenderError> {
    let layout = match panel {
        Some(p) => Layout::single(p, width, height),
        None => Layout::full(width, height, !frame.samples.is_empty()),
    };
    OffscreenRenderer::new(BackendPreference::from_env().unwrap_or_default())?
        .render(frame, &layout)
}
