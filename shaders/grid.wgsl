// Grid lines for the per-pixel plot shaders. `GridField` (src/render/field_layer.rs) puts this
// file, after prelude.wgsl, in front of each plot shader's own source (joint_field.wgsl, task_field.wgsl, plot_ground.wgsl,
// design_map.wgsl), each of which declares `var<uniform> u` with a `grid: Grid` member.
// A grid drawn here lands in the cached image, so it costs nothing per frame; drawn as shapes
// it would touch every tile of the plot every frame.
//
// The CPU sends where the lines lie (on pixel centres, relative to the plot's top-left corner)
// as a first line and a spacing, exactly where it draws the tick marks (`axes::grid_lines` in
// src/render/axes.rs, which fills `GridUniform`).

struct Grid {
    // Vertical lines: line k (k < count) at floor(first + k spacing) + 0.5 - origin, pixels
    // from the plot's left edge, with x = (first, spacing, origin, count). `first` and
    // `spacing` are multiples of 1/256 px, so this is exact in f32, fused or not: the very
    // positions the CPU puts the tick marks at (`TickPlacement` in src/render/axes.rs).
    x: vec4<f32>,
    // Horizontal lines, likewise from the plot's top edge.
    y: vec4<f32>,
    colour: vec4<f32>,
    // Line width in pixels, unused, unused, unused.
    width: vec4<f32>,
};

// Position of line `k` of an axis `a`.
fn grid_line(a: vec4<f32>, k: f32) -> f32 {
    return floor(a.x + k * a.y) + 0.5 - a.z;
}

// Distance from `p` (an x for the vertical lines, a y for the horizontal ones) to the nearest
// line of axis `a`: the line the spacing points at or one of its neighbours (rounding to pixel
// centres moves each by up to half a pixel). Arithmetic only: an array indexed per pixel would
// cost a CPU rasteriser a gather in every lane.
fn grid_distance(a: vec4<f32>, p: f32) -> f32 {
    if a.w < 1.0 {
        return 1e9;
    }
    let spacing = select(1.0, a.y, a.y != 0.0);
    let k = clamp(round((p + a.z - a.x) / spacing), 0.0, a.w - 1.0);
    var d = abs(p - grid_line(a, k));
    if k > 0.0 {
        d = min(d, abs(p - grid_line(a, k - 1.0)));
    }
    if k + 1.0 < a.w {
        d = min(d, abs(p - grid_line(a, k + 1.0)));
    }
    return d;
}

// Coverage of the grid at `p`, the pixel centre relative to the plot's top-left corner.
fn grid_coverage(p: vec2<f32>) -> f32 {
    let d = min(grid_distance(u.grid.x, p.x), grid_distance(u.grid.y, p.y));
    return clamp(0.5 * u.grid.width.x + 0.5 - d, 0.0, 1.0);
}
