//! [`FieldLayer`]: a per-pixel plot shader ([`GridField`]: `shaders/prelude.wgsl` and
//! `shaders/grid.wgsl` in front of its own source, on the full-viewport triangle) together with
//! the cached image it draws into ([`FieldCache`]): what the joint field, the task field, the
//! design map and the plot grounds each hold. The image is redrawn only when its uniforms or
//! rectangle change and copied into the frame otherwise.

use super::error::RenderError;
use super::field_cache::FieldCache;
use super::layout::Rect;
use super::overlay::PrepareContext;
use super::pipeline;
use super::view::Setup;

/// A per-pixel field and its cache.
#[derive(Debug)]
pub struct FieldLayer {
    field: GridField,
    cache: FieldCache,
}

impl FieldLayer {
    /// Compiles `body` (the field's WGSL, after the shared prelude and grid code) for the
    /// setup's targets, with the uniform block `U`; validation errors come back as
    /// [`RenderError::Validation`].
    pub fn new<U: bytemuck::Pod>(
        s: &Setup<'_>,
        label: &'static str,
        body: &str,
    ) -> Result<Self, RenderError> {
        Ok(FieldLayer {
            field: GridField::new::<U>(s.device, s.format, label, body)?,
            cache: FieldCache::new(s.device, &s.pipelines.blit),
        })
    }

    /// Writes `uniforms` and redraws the cached image over `rect` (target pixels) if they or
    /// the rectangle changed since its last redraw.
    pub fn prepare<U: bytemuck::Pod>(&mut self, cx: &PrepareContext<'_>, rect: Rect, uniforms: &U) {
        self.field.prepare(cx, &mut self.cache, rect, uniforms);
    }

    /// The cached image, for the view's [`View::caches`](super::view::View::caches).
    pub fn cache(&self) -> &FieldCache {
        &self.cache
    }

    /// The cached image, mutably.
    pub fn cache_mut(&mut self) -> &mut FieldCache {
        &mut self.cache
    }

    /// Draws the cached image (unless it was copied in before the pass).
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        self.cache.draw(pass);
    }
}

/// A per-pixel plot shader (`shaders/prelude.wgsl`, `shaders/grid.wgsl`, then its own body) on
/// the full-viewport triangle, with its uniform block: the pipeline every [`FieldLayer`] draws
/// its cache with.
#[derive(Debug)]
struct GridField {
    pipeline: wgpu::RenderPipeline,
    uniforms: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
}

impl GridField {
    /// Compiles `body` (after the shared prelude and grid code) for targets of `format`, with
    /// the uniform block `U`; validation errors come back as [`RenderError::Validation`].
    fn new<U: bytemuck::Pod>(
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
        label: &'static str,
        body: &str,
    ) -> Result<Self, RenderError> {
        pipeline::validated(device, || {
            let grid = include_str!("../../shaders/grid.wgsl");
            let shader =
                pipeline::shader(device, label, &[pipeline::FULLSCREEN_PRELUDE, grid, body]);
            let (uniforms, layout, bind_group) =
                pipeline::uniform_binding::<U>(device, label, wgpu::ShaderStages::FRAGMENT);
            let pipeline = pipeline::fullscreen_pipeline(device, label, &shader, &layout, format);
            GridField {
                pipeline,
                uniforms,
                bind_group,
            }
        })
    }

    /// Writes `uniforms` and redraws `cache` over `rect` if they changed since its last redraw.
    fn prepare<U: bytemuck::Pod>(
        &self,
        cx: &PrepareContext<'_>,
        cache: &mut FieldCache,
        rect: Rect,
        uniforms: &U,
    ) {
        let bytes = bytemuck::bytes_of(uniforms);
        cx.queue.write_buffer(&self.uniforms, 0, bytes);
        cache.prepare(cx, rect, bytes, |pass| {
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &self.bind_group, &[]);
            pass.draw(0..3, 0..1);
        });
    }
}
