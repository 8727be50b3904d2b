//! [`FieldCache`]: a per-pixel field (joint or task space) drawn into a texture of its own and
//! redrawn only when what it depends on changes (design, view range, size, colours); each frame
//! then copies it into the target with a trivial shader.
//!
//! On a CPU rasteriser (llvmpipe) the joint field costs about 50 ms for a whole 1080p frame,
//! while it changes only when the design or the view does, not when the joint point moves.
//! Where the target allows it the cached image goes in by a texture-to-texture copy (no pixel
//! is shaded); otherwise by a one-texel-per-pixel copy shader inside the pass. The pixels are
//! the same either way: the field is still computed by the GPU, per pixel, at the target's
//! resolution; nothing of it is computed on the CPU or uploaded.
//!
//! A cache made by [`FieldCache::with_depth`] also owns a depth texture of the same size,
//! cleared with the image: that is how a 3D view (the phi cylinder) gets a depth buffer of its
//! own, sized to its panel, without the frame's pass needing one. [`FieldCache::prepare_over`]
//! starts a redraw from a copy of another cache's image, so a view can cache a layer that
//! changes seldom apart from one drawn over it that changes often.
//!
//! # Drafts
//!
//! While a field keeps changing (a design slider or a base joint dragged, the view panned,
//! the window resized), a cache prepared with [`FieldCache::prepare_drafted`] may draw it as a
//! draft: at half the resolution in each direction (a quarter of the pixels,
//! [`Resolution::Draft`]), each image pixel filling 2 x 2 target pixels when copied in. Time
//! decides, on the clock the renderer is given ([`PrepareContext::clock`]):
//!
//! - a change within [`DRAFT_WITHIN`] of the last one is drawn as a draft; any other change in
//!   full, so a single change (a typed value, a preset) is never a draft;
//! - a draft is kept while the field changes no more, for [`SETTLE_AFTER`] after its last
//!   change (the window draws frames in between for other reasons: egui repaints once after
//!   every input event, and a drag's moves come between frames), then drawn in full, so what
//!   settles on the screen is exactly the full picture. [`FieldCache::draft_settles_at`] says
//!   when that frame is due: the window must draw one then, input or not.
//!
//! Drafts happen only where [`PrepareContext::drafts`] allows them: the interactive window on
//! a CPU rasteriser (not while it records or takes a screenshot) and the timings of its states;
//! `render`, `record` and vector figures always draw at full resolution.

use super::background::PixelRect;
use super::error::RenderError;
use super::layout::Rect;
use super::overlay::{PrepareContext, restrict_to, unrestrict};
use super::pipeline;

/// A field that changes again within this long (seconds on [`PrepareContext::clock`]) of its
/// last change is drawn as a draft: about a quarter of a second between two moves of a drag.
pub const DRAFT_WITHIN: f64 = 0.25;

/// A draft is drawn in full once its field has not changed for this long (seconds): long
/// enough not to redraw in full between two moves of a slow drag, short enough to look
/// immediate when the hand stops.
pub const SETTLE_AFTER: f64 = 0.12;

/// The copy pipelines, shared by every cache.
#[derive(Clone, Debug)]
pub struct BlitPipeline {
    /// Texel for texel.
    pipeline: wgpu::RenderPipeline,
    /// A draft, scaled up.
    upscaled: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    format: wgpu::TextureFormat,
}

/// Uniforms of `blit.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
struct Params {
    origin: [f32; 2],
    /// Target pixels per image pixel.
    scale: f32,
    pad: f32,
}

/// The resolution a cached image is drawn at.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Resolution {
    /// One image pixel per target pixel.
    Full,
    /// One image pixel per [`Resolution::DRAFT_SCALE`] x `DRAFT_SCALE` target pixels.
    Draft,
}

impl Resolution {
    /// Target pixels per image pixel along each axis in a draft.
    pub const DRAFT_SCALE: u32 = 2;

    /// Target pixels per image pixel along each axis.
    pub fn scale(self) -> u32 {
        match self {
            Resolution::Full => 1,
            Resolution::Draft => Self::DRAFT_SCALE,
        }
    }

    /// The value of the shaders' `DRAFT` constant (`shaders/prelude.wgsl`).
    pub fn shader_constant(self) -> f64 {
        f64::from(self.scale())
    }
}

impl BlitPipeline {
    /// Compiles `blit.wgsl` for targets of `format`.
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Result<Self, RenderError> {
        pipeline::validated(device, || {
            let source = include_str!("../../shaders/blit.wgsl");
            let shader =
                pipeline::shader(device, "blit.wgsl", &[pipeline::FULLSCREEN_PRELUDE, source]);
            let layout = pipeline::uniform_texture_layout::<Params>(
                device,
                "blit bind group layout",
                wgpu::ShaderStages::FRAGMENT,
            );
            let pipeline = pipeline::fullscreen_pipeline(device, "blit", &shader, &layout, format);
            let upscaled = pipeline::render_pipeline(
                device,
                pipeline::PipelineSpec::new(
                    "blit upscaled",
                    &shader,
                    &pipeline::pipeline_layout(device, "blit upscaled", &layout),
                    ["vs_fullscreen", "fs_upscaled"],
                    format,
                ),
            );
            BlitPipeline {
                pipeline,
                upscaled,
                layout,
                format,
            }
        })
    }
}

/// The texture a field is cached in, with what drawing into it and reading from it needs.
#[derive(Debug)]
struct CacheImage {
    texture: wgpu::Texture,
    view: wgpu::TextureView,
    /// The depth attachment of the same size, with [`FieldCache::with_depth`].
    depth: Option<wgpu::TextureView>,
    bind_group: wgpu::BindGroup,
    /// The rectangle it covers, in target pixels.
    covers: [u32; 2],
    /// Its resolution, and so its own size: `covers` divided by the scale, rounded up.
    resolution: Resolution,
}

impl CacheImage {
    /// The texture's size in pixels.
    fn size(&self) -> [u32; 2] {
        image_size(self.covers, self.resolution)
    }
}

/// The size of an image covering `covers` target pixels at `resolution`.
fn image_size(covers: [u32; 2], resolution: Resolution) -> [u32; 2] {
    let s = resolution.scale();
    [covers[0].div_ceil(s), covers[1].div_ceil(s)]
}

/// The cached image of one field and where it goes this frame.
#[derive(Debug)]
pub struct FieldCache {
    blit: BlitPipeline,
    params: wgpu::Buffer,
    /// The cache texture, its view, its bind group and its size; made again only when the
    /// size changes.
    image: Option<CacheImage>,
    /// Whether the image has a depth attachment.
    depth: bool,
    /// What the image is cleared to before each redraw.
    clear: wgpu::Color,
    /// Whether each redraw writes every pixel, so that the image is not cleared first.
    covering: bool,
    /// What the cached image was drawn from (the field's uniform bytes); empty when stale.
    key: Vec<u8>,
    /// When the key or the size last changed ([`PrepareContext::clock`]).
    last_change: Option<f64>,
    /// Where the image goes this frame, in whole target pixels.
    rect: Rect,
    target: [u32; 2],
    redraws: usize,
    /// Whether this frame's image was copied into the target already (then `draw` skips it).
    copied: bool,
}

impl FieldCache {
    /// An empty cache.
    pub fn new(device: &wgpu::Device, blit: &BlitPipeline) -> Self {
        FieldCache {
            blit: blit.clone(),
            params: pipeline::uniform_buffer::<Params>(device, "blit params"),
            image: None,
            depth: false,
            clear: wgpu::Color::TRANSPARENT,
            covering: false,
            key: Vec::new(),
            last_change: None,
            rect: Rect::new(0.0, 0.0, 0.0, 0.0),
            target: [1, 1],
            redraws: 0,
            copied: false,
        }
    }

    /// An empty cache whose image comes with a depth attachment ([`Self::DEPTH_FORMAT`],
    /// cleared to 1, the far plane, before each redraw): pipelines drawing into it must use
    /// that depth format.
    pub fn with_depth(device: &wgpu::Device, blit: &BlitPipeline) -> Self {
        FieldCache {
            depth: true,
            ..FieldCache::new(device, blit)
        }
    }

    /// An empty cache whose redraws write every pixel of the image (a field on the
    /// full-viewport triangle, drawn without blending), so the image is not cleared before
    /// them: on a CPU rasteriser a clear is one more pass over every pixel.
    pub fn covering(device: &wgpu::Device, blit: &BlitPipeline) -> Self {
        FieldCache {
            covering: true,
            ..FieldCache::new(device, blit)
        }
    }

    /// The depth format of caches made by [`Self::with_depth`].
    pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

    /// Sets what the image is cleared to before each redraw (transparent unless set; the
    /// colour is part of what the caller's key must cover). An opaque colour lets the image be
    /// copied over the target as it stands.
    pub fn set_clear(&mut self, colour: wgpu::Color) {
        self.clear = colour;
    }

    /// Marks the image stale: the next [`Self::prepare`] draws the field again.
    pub fn invalidate(&mut self) {
        self.key.clear();
    }

    /// Where the image goes this frame, in whole target pixels (for vector figures, which
    /// place the field's pixels there).
    pub fn rect(&self) -> Rect {
        self.rect
    }

    /// How many times the field has been drawn into the cache (for tests and diagnostics).
    pub fn redraws(&self) -> usize {
        self.redraws
    }

    /// Whether the image is a draft ([`Resolution::Draft`]).
    pub fn is_draft(&self) -> bool {
        self.image
            .as_ref()
            .is_some_and(|image| image.resolution == Resolution::Draft)
    }

    /// When the draft this cache holds is due to be drawn in full ([`SETTLE_AFTER`] after its
    /// field last changed, on [`PrepareContext::clock`]); `None` unless it holds a draft. A
    /// frame must be drawn then even if nothing else asks for one.
    pub fn draft_settles_at(&self) -> Option<f64> {
        self.is_draft()
            .then(|| self.last_change.map(|t| t + SETTLE_AFTER))
            .flatten()
    }

    /// Places the field at `rect` (snapped to whole pixels) this frame. If the cached image was
    /// drawn from other uniforms (`key`) or at another size, `draw_field` is called to draw the
    /// field into the cache, filling a `width` x `height` viewport at its origin; the commands
    /// are submitted at once, before the frame's own.
    pub fn prepare(
        &mut self,
        cx: &PrepareContext<'_>,
        rect: Rect,
        key: &[u8],
        draw_field: impl FnOnce(&mut wgpu::RenderPass<'_>),
    ) {
        self.prepare_on(cx, rect, key, None, false, |pass, _| draw_field(pass));
    }

    /// As [`Self::prepare`], but the redraw may be a draft (see the module docs, "Drafts"):
    /// `draw_field` is told the resolution and must then draw with the shaders' `DRAFT`
    /// constant set to [`Resolution::shader_constant`], filling the image's smaller viewport.
    pub fn prepare_drafted(
        &mut self,
        cx: &PrepareContext<'_>,
        rect: Rect,
        key: &[u8],
        draw_field: impl FnOnce(&mut wgpu::RenderPass<'_>, Resolution),
    ) {
        self.prepare_on(cx, rect, key, None, true, draw_field);
    }

    /// As [`Self::prepare`], but a redraw starts from a copy of `under`'s image instead of the
    /// clear colour: `under` is a layer beneath this one, prepared just before at the same
    /// rectangle, that the caller caches apart because it changes less often (its key must be
    /// part of this one's). If `under` has no image of this size, the redraw starts cleared.
    pub fn prepare_over(
        &mut self,
        cx: &PrepareContext<'_>,
        rect: Rect,
        key: &[u8],
        under: &FieldCache,
        draw_field: impl FnOnce(&mut wgpu::RenderPass<'_>),
    ) {
        self.prepare_on(cx, rect, key, Some(under), false, |pass, _| {
            draw_field(pass)
        });
    }

    /// The common part of the prepares: `draftable` says whether `draw_field` can draw a draft.
    fn prepare_on(
        &mut self,
        cx: &PrepareContext<'_>,
        rect: Rect,
        key: &[u8],
        under: Option<&FieldCache>,
        draftable: bool,
        draw_field: impl FnOnce(&mut wgpu::RenderPass<'_>, Resolution),
    ) {
        self.target = cx.target;
        self.copied = false;
        self.rect = rect.snapped();
        let covers = [self.rect.w as u32, self.rect.h as u32];
        if covers[0] == 0 || covers[1] == 0 {
            return;
        }
        let changed = self.key != key || self.image.as_ref().is_none_or(|i| i.covers != covers);
        let drafts = draftable && cx.drafts;
        let since_change = self.last_change.map_or(f64::INFINITY, |t| cx.clock - t);
        // (The module docs, "Drafts".) A millisecond's grace: the frame the window asked for
        // at the settling time may come a little early.
        let settled = !drafts || since_change >= SETTLE_AFTER - 1e-3;
        let resolution = if drafts && changed && since_change < DRAFT_WITHIN {
            Resolution::Draft
        } else if !changed && self.is_draft() && !settled {
            // Kept as it is, with no redraw.
            Resolution::Draft
        } else {
            Resolution::Full
        };
        if changed {
            self.last_change = Some(cx.clock);
        }
        // Where the image goes, every frame (the rectangle may move), at the resolution of the
        // image it will hold.
        let params = Params {
            origin: [self.rect.x, self.rect.y],
            scale: resolution.scale() as f32,
            pad: 0.0,
        };
        cx.queue
            .write_buffer(&self.params, 0, bytemuck::bytes_of(&params));
        if !changed && (resolution == Resolution::Draft || !self.is_draft()) {
            return;
        }
        let fits = |i: &CacheImage| i.covers == covers && i.resolution == resolution;
        if !self.image.as_ref().is_some_and(fits) {
            self.image = Some(self.create_image(cx.device, covers, resolution));
        }
        let Some(image) = &self.image else {
            return;
        };
        let size = image.size();
        let mut encoder = cx
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("field cache"),
            });
        let base = under
            .and_then(|u| u.image.as_ref())
            .filter(|b| b.size() == size && b.resolution == resolution);
        if let Some(base) = base {
            encoder.copy_texture_to_texture(
                base.texture.as_image_copy(),
                image.texture.as_image_copy(),
                wgpu::Extent3d {
                    width: size[0],
                    height: size[1],
                    depth_or_array_layers: 1,
                },
            );
        }
        let load = if base.is_some() || self.covering {
            wgpu::LoadOp::Load
        } else {
            wgpu::LoadOp::Clear(self.clear)
        };
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("field cache pass"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &image.view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load,
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: image.depth.as_ref().map(|view| {
                    wgpu::RenderPassDepthStencilAttachment {
                        view,
                        depth_ops: Some(wgpu::Operations {
                            load: wgpu::LoadOp::Clear(1.0),
                            // Only this pass reads it.
                            store: wgpu::StoreOp::Discard,
                        }),
                        stencil_ops: None,
                    }
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            draw_field(&mut pass, resolution);
        }
        cx.queue.submit([encoder.finish()]);
        self.key.clear();
        self.key.extend_from_slice(key);
        self.redraws += 1;
    }

    fn create_image(
        &self,
        device: &wgpu::Device,
        covers: [u32; 2],
        resolution: Resolution,
    ) -> CacheImage {
        let size = image_size(covers, resolution);
        let extent = wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        };
        let depth = self.depth.then(|| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some("field cache depth"),
                    size: extent,
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format: Self::DEPTH_FORMAT,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                    view_formats: &[],
                })
                .create_view(&wgpu::TextureViewDescriptor::default())
        });
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("field cache"),
            size: extent,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: self.blit.format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC
                | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        });
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("field cache bind group"),
            layout: &self.blit.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: self.params.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(&view),
                },
            ],
        });
        CacheImage {
            texture,
            view,
            depth,
            bind_group,
            covers,
            resolution,
        }
    }

    /// The rectangle of a `width` x `height` target that [`Self::copy_into`] fills this frame,
    /// if any.
    pub fn copy_region(&self, width: u32, height: u32) -> Option<PixelRect> {
        self.image.as_ref()?;
        let (x, y, w, h) = self.rect.scissor(width, height)?;
        Some(PixelRect { x, y, w, h })
    }

    /// Records a texture-to-texture copy of the cached field into its rectangle of `target`
    /// (outside any render pass; `target` needs `COPY_DST` and the renderer's format). A copy
    /// shades no pixels, so it costs a fraction of [`Self::draw`]; `draw` then does nothing
    /// this frame. A draft cannot be copied (it must be scaled up): `draw` draws it.
    pub fn copy_into(&mut self, encoder: &mut wgpu::CommandEncoder, target: &wgpu::Texture) {
        let Some(image) = &self.image else {
            return;
        };
        if image.resolution == Resolution::Draft {
            return;
        }
        let Some((x, y, w, h)) = self.rect.scissor(target.width(), target.height()) else {
            return;
        };
        encoder.copy_texture_to_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &image.texture,
                mip_level: 0,
                // The rectangle may start off the target: skip the part of the image there.
                origin: wgpu::Origin3d {
                    x: (x as f32 - self.rect.x) as u32,
                    y: (y as f32 - self.rect.y) as u32,
                    z: 0,
                },
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyTextureInfo {
                texture: target,
                mip_level: 0,
                origin: wgpu::Origin3d { x, y, z: 0 },
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::Extent3d {
                width: w,
                height: h,
                depth_or_array_layers: 1,
            },
        );
        self.copied = true;
    }

    /// Draws the cached field into its rectangle of the target with the copy shader (scaling
    /// a draft up), unless [`Self::copy_into`] did it this frame.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        let Some(image) = &self.image else {
            return;
        };
        if self.copied {
            return;
        }
        if restrict_to(pass, self.rect, self.target) {
            pass.set_pipeline(match image.resolution {
                Resolution::Full => &self.blit.pipeline,
                Resolution::Draft => &self.blit.upscaled,
            });
            pass.set_bind_group(0, &image.bind_group, &[]);
            pass.draw(0..3, 0..1);
            unrestrict(pass, self.target);
        }
    }
}
