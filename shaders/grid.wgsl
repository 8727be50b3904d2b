// Grid lines for the per-pixel plot shaders (prepended to joint_field.wgsl, task_field.wgsl
// and plot_ground.wgsl). A grid drawn here lands in the cached image, so it costs nothing per
// frame; drawn as shapes it would touch every tile of the plot every frame.
//
// The CPU sends the lines' pixel positions (relative to the plot's top-left corner, on pixel
// centres) exactly where it draws the tick marks (src/render/axes.rs, `GridUniform`).

struct Grid {
    // x positions of the vertical lines, four per vec4.
    xs: array<vec4<f32>, 4>,
    // y positions of the horizontal lines.
    ys: array<vec4<f32>, 4>,
    colour: vec4<f32>,
    // Number of vertical lines, of horizontal lines, line width in pixels, unused.
    counts: vec4<f32>,
};

// Coverage of the grid at `p`, the pixel centre relative to the plot's top-left corner.
fn grid_coverage(p: vec2<f32>, g: Grid) -> f32 {
    var d = 1e9;
    let nx = u32(g.counts.x);
    for (var i = 0u; i < nx; i++) {
        d = min(d, abs(p.x - g.xs[i / 4u][i % 4u]));
    }
    let ny = u32(g.counts.y);
    for (var i = 0u; i < ny; i++) {
        d = min(d, abs(p.y - g.ys[i / 4u][i % 4u]));
    }
    return clamp(0.5 * g.counts.z + 0.5 - d, 0.0, 1.0);
}
