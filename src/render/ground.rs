//! [`PlotGround`]: the ground colour and grid of a plot that has no per-pixel field of its own
//! (the y plane, the time plots), drawn once into a [`FieldCache`] by
//! `shaders/plot_ground.wgsl` and copied in each frame like the fields.

use super::axes::{self, GridUniform, Mapping, TickFormat};
use super::error::RenderError;
use super::field_cache::FieldCache;
use super::field_layer::FieldLayer;
use super::overlay::{Pipelines, PrepareContext};
use super::palette::Rgba;

/// Uniform block; layout matches `Uniforms` in `plot_ground.wgsl` (608 bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
struct Uniforms {
    range: [f32; 4],
    viewport: [f32; 4],
    ground: [f32; 4],
    grid: GridUniform,
}

/// A plot's ground and grid, cached.
#[derive(Debug)]
pub struct PlotGround {
    field: FieldLayer,
}

impl PlotGround {
    /// Compiles the ground shader for targets of `format`.
    pub fn new(
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
        pipelines: &Pipelines,
    ) -> Result<Self, RenderError> {
        let field = FieldLayer::new::<Uniforms>(
            device,
            format,
            pipelines,
            "plot ground",
            include_str!("../../shaders/plot_ground.wgsl"),
        )?;
        Ok(PlotGround { field })
    }

    /// Places the ground under `map` with a grid at the ticks of `x` and `y`.
    pub fn prepare(
        &mut self,
        cx: &PrepareContext<'_>,
        map: &Mapping,
        x: TickFormat,
        y: TickFormat,
        ground: Rgba,
    ) {
        let plot = map.rect;
        let r = map.range;
        let u = Uniforms {
            range: [r.x_min, r.x_max, r.y_min, r.y_max].map(|v| v as f32),
            viewport: [0.0, 0.0, plot.w, plot.h],
            ground: ground.to_array(),
            grid: super::vector::plot_grid(
                cx,
                plot,
                axes::grid_lines(map, x, y, cx.ppp, cx.palette.grid),
            ),
        };
        self.field.prepare(cx, plot, &u);
    }

    /// The cache, for the view's `copy_cached`, `draw` and statistics.
    pub fn cache(&self) -> &FieldCache {
        self.field.cache()
    }

    /// The cache, mutably.
    pub fn cache_mut(&mut self) -> &mut FieldCache {
        self.field.cache_mut()
    }
}
