//! The ground colour and grid of a plot that has no per-pixel field of its own (the y plane,
//! the time plots): a [`FieldLayer`] drawn once by `shaders/plot_ground.wgsl` and copied in
//! each frame like the fields.

use super::axes::{self, GridUniform, Mapping, TickFormat};
use super::error::RenderError;
use super::field_layer::{FieldLayer, GridFieldUniforms};
use super::overlay::PrepareContext;
use super::palette::Rgba;
use super::view::Setup;

/// Uniform block; layout matches `Uniforms` in `plot_ground.wgsl` (112 bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
struct Uniforms {
    range: [f32; 4],
    viewport: [f32; 4],
    ground: [f32; 4],
    grid: GridUniform,
}

impl GridFieldUniforms for Uniforms {
    fn grid(&self) -> &GridUniform {
        &self.grid
    }
}

// The size the shader's block has (WGSL layout rules); a mismatch would draw garbage.
const _: () = assert!(std::mem::size_of::<Uniforms>() == 112);

/// A plot ground's field: the ground shader compiled for the setup's targets.
pub fn layer(s: &Setup<'_>) -> Result<FieldLayer, RenderError> {
    FieldLayer::new::<Uniforms>(
        s,
        "plot ground",
        include_str!("../../shaders/plot_ground.wgsl"),
    )
}

/// Places the ground `field` (made by [`layer`]) under `map`, in the colour `ground`, with a
/// grid at the ticks of `x` and `y`.
pub fn prepare(
    field: &mut FieldLayer,
    cx: &PrepareContext<'_>,
    map: &Mapping,
    x: TickFormat,
    y: TickFormat,
    ground: Rgba,
) {
    let plot = map.rect;
    let u = Uniforms {
        range: map.range.to_f32(),
        viewport: [0.0, 0.0, plot.w, plot.h],
        ground: ground.to_array(),
        grid: super::vector::plot_grid(
            cx,
            plot,
            axes::grid_lines(map, x, y, cx.ppp, cx.palette.grid),
        ),
    };
    field.prepare(cx, plot, &u);
}
