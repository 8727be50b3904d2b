// The ground of a plot without a field of its own (the y plane): one colour and the grid,
// drawn once into a cache (src/render/ground.rs).

struct Uniforms {
    // x_min, x_max, y_min, y_max of the data shown (unused: the grid comes in pixels).
    range: vec4<f32>,
    // The viewport in target pixels: x, y, width, height (the cache's: x = y = 0).
    viewport: vec4<f32>,
    ground: vec4<f32>,
    // Grid lines (grid.wgsl).
    grid: Grid,
};

@group(0) @binding(0) var<uniform> u: Uniforms;

@fragment
fn fs_main(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    return vec4<f32>(with_grid(u.ground.rgb, pos.xy - u.viewport.xy), 1.0);
}
