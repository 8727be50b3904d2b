//! [`FieldLayer`]: a per-pixel plot shader ([`GridField`]: `shaders/prelude.wgsl` and
//! `shaders/grid.wgsl` in front of its own source, on the full-viewport triangle) together with
//! the cached image it draws into ([`FieldCache`]): what the joint field, the task field, the
//! design map and the plot grounds each hold. The image is redrawn only when its uniforms or
//! rectangle change and copied into the frame otherwise.
//!
//! A redraw is two draws of the same fragment shader: over the whole viewport without the grid,
//! then over narrow bands around the grid lines with it (`shaders/grid.wgsl` says why, and why
//! the pixels are those of one pass).
//!
//! A layer made [`FieldLayer::draftable`] can also draw drafts of its field while it changes
//! frame after frame ([`super::field_cache`], "Drafts"): the same two draws with the shaders'
//! `DRAFT` constant set, into an image of a quarter of the pixels.

use super::axes::GridUniform;
use super::error::RenderError;
use super::field_cache::{FieldCache, Resolution};
use super::layout::Rect;
use super::overlay::PrepareContext;
use super::pipeline;
use super::view::Setup;

/// A per-pixel field and its cache.
#[derive(Debug)]
pub struct FieldLayer {
    field: GridField,
    cache: FieldCache,
    /// Whether [`FieldLayer::enable_drafts`] makes draft pipelines for it.
    draftable: bool,
}

impl FieldLayer {
    /// Compiles `body` (the field's WGSL, after the shared prelude and grid code) for the
    /// setup's targets, with the uniform block `U`; validation errors come back as
    /// [`RenderError::Validation`].
    pub fn new<U: GridFieldUniforms>(
        s: &Setup<'_>,
        label: &'static str,
        body: &str,
    ) -> Result<Self, RenderError> {
        Ok(FieldLayer {
            field: GridField::new::<U>(s.device, s.format, label, body)?,
            cache: FieldCache::covering(s.device, &s.pipelines.blit),
            draftable: false,
        })
    }

    /// This layer, allowed to draw drafts once the renderer allows them (for the fields that
    /// cost the most per frame when they change: the joint space, the task space and the
    /// design map).
    pub fn draftable(self) -> Self {
        FieldLayer {
            draftable: true,
            ..self
        }
    }

    /// Compiles the draft pipelines of a [`Self::draftable`] layer, once; does nothing for
    /// another.
    pub fn enable_drafts(&mut self, device: &wgpu::Device) -> Result<(), RenderError> {
        if self.draftable && self.field.drafts.is_none() {
            let draft = Resolution::Draft.shader_constant();
            let drafts = pipeline::validated(device, || self.field.pipelines(device, Some(draft)))?;
            self.field.drafts = Some(drafts);
        }
        Ok(())
    }

    /// Writes `uniforms` and redraws the cached image over `rect` (target pixels) if they or
    /// the rectangle changed since its last redraw.
    pub fn prepare<U: GridFieldUniforms>(
        &mut self,
        cx: &PrepareContext<'_>,
        rect: Rect,
        uniforms: &U,
    ) {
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

/// The uniform block of a plot shader: plain bytes holding, among the rest, the grid
/// (`grid: Grid` in `shaders/grid.wgsl`).
pub trait GridFieldUniforms: bytemuck::Pod {
    /// The grid lines the shader draws.
    fn grid(&self) -> &GridUniform;
}

/// A per-pixel plot shader (`shaders/prelude.wgsl`, `shaders/grid.wgsl`, then its own body) on
/// the full-viewport triangle, with its uniform block: the pipelines every [`FieldLayer`] draws
/// its cache with.
#[derive(Debug)]
struct GridField {
    /// At full resolution.
    full: FieldPipelines,
    /// For drafts, once made ([`FieldLayer::enable_drafts`]).
    drafts: Option<FieldPipelines>,
    shader: wgpu::ShaderModule,
    layout: wgpu::PipelineLayout,
    label: &'static str,
    format: wgpu::TextureFormat,
    uniforms: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
}

/// The ways of drawing one field at one resolution.
#[derive(Debug)]
struct FieldPipelines {
    /// The whole viewport, without the grid (`WITH_GRID` false).
    whole: wgpu::RenderPipeline,
    /// The bands around the grid lines, with the grid (`vs_grid_band`).
    bands: wgpu::RenderPipeline,
    /// The whole viewport with the grid, in one pass (for [`PrepareContext::grid_in_one_pass`];
    /// not made for drafts, which draw two passes then too: the same pixels).
    one_pass: Option<wgpu::RenderPipeline>,
}

impl GridField {
    /// Compiles `body` (after the shared prelude and grid code) for targets of `format`, with
    /// the uniform block `U`; validation errors come back as [`RenderError::Validation`].
    fn new<U: GridFieldUniforms>(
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
                pipeline::uniform_binding::<U>(device, label, wgpu::ShaderStages::VERTEX_FRAGMENT);
            let layout = pipeline::pipeline_layout(device, label, &layout);
            GridField {
                full: FieldPipelines::new(device, &shader, &layout, label, format, None),
                drafts: None,
                shader,
                layout,
                label,
                format,
                uniforms,
                bind_group,
            }
        })
    }

    /// The field's pipelines with the shaders' `DRAFT` constant set to `draft` (its default,
    /// 1, for `None`: full resolution).
    fn pipelines(&self, device: &wgpu::Device, draft: Option<f64>) -> FieldPipelines {
        FieldPipelines::new(
            device,
            &self.shader,
            &self.layout,
            self.label,
            self.format,
            draft,
        )
    }

    /// Writes `uniforms` and redraws `cache` over `rect` if they changed since its last redraw
    /// (as a draft where the cache chooses one and this field has draft pipelines).
    fn prepare<U: GridFieldUniforms>(
        &self,
        cx: &PrepareContext<'_>,
        cache: &mut FieldCache,
        rect: Rect,
        uniforms: &U,
    ) {
        let bytes = bytemuck::bytes_of(uniforms);
        let bands = uniforms.grid().line_count();
        let one_pass = cx.grid_in_one_pass;
        cx.queue.write_buffer(&self.uniforms, 0, bytes);
        let draw = |pass: &mut wgpu::RenderPass<'_>, pipelines: &FieldPipelines| {
            pass.set_bind_group(0, &self.bind_group, &[]);
            if let (true, Some(whole_with_grid)) = (one_pass, &pipelines.one_pass) {
                pass.set_pipeline(whole_with_grid);
                pass.draw(0..3, 0..1);
                return;
            }
            pass.set_pipeline(&pipelines.whole);
            pass.draw(0..3, 0..1);
            if bands > 0 {
                pass.set_pipeline(&pipelines.bands);
                pass.draw(0..4, 0..bands);
            }
        };
        match &self.drafts {
            Some(drafts) => cache.prepare_drafted(cx, rect, bytes, |pass, resolution| {
                draw(
                    pass,
                    match resolution {
                        Resolution::Full => &self.full,
                        Resolution::Draft => drafts,
                    },
                )
            }),
            None => cache.prepare(cx, rect, bytes, |pass| draw(pass, &self.full)),
        }
    }
}

impl FieldPipelines {
    /// Compiles the pipelines of `shader` with `DRAFT` set to `draft` where given (and then
    /// no one-pass pipeline).
    fn new(
        device: &wgpu::Device,
        shader: &wgpu::ShaderModule,
        layout: &wgpu::PipelineLayout,
        label: &'static str,
        format: wgpu::TextureFormat,
        draft: Option<f64>,
    ) -> Self {
        let with_draft = |constants: &[(&'static str, f64)]| -> Vec<(&'static str, f64)> {
            let mut all = constants.to_vec();
            all.extend(draft.map(|d| ("DRAFT", d)));
            all
        };
        let entries = ["vs_fullscreen", "fs_main"];
        let whole_constants = with_draft(&[("WITH_GRID", 0.0)]);
        let whole = pipeline::PipelineSpec {
            constants: &whole_constants,
            ..pipeline::PipelineSpec::new(label, shader, layout, entries, format)
        };
        let grid_constants = with_draft(&[]);
        let one_pass = draft.is_none().then(|| {
            pipeline::render_pipeline(
                device,
                pipeline::PipelineSpec::new(label, shader, layout, entries, format),
            )
        });
        let entries = ["vs_grid_band", "fs_main"];
        let bands = pipeline::PipelineSpec {
            topology: wgpu::PrimitiveTopology::TriangleStrip,
            constants: &grid_constants,
            ..pipeline::PipelineSpec::new(label, shader, layout, entries, format)
        };
        FieldPipelines {
            whole: pipeline::render_pipeline(device, whole),
            bands: pipeline::render_pipeline(device, bands),
            one_pass,
        }
    }
}
