// Grid lines for the per-pixel plot shaders. `GridField` (src/render/field_layer.rs) puts this
// file, after prelude.wgsl, in front of each plot shader's own source (joint_field.wgsl, task_field.wgsl, plot_ground.wgsl,
// design_map.wgsl), each of which declares `var<uniform> u` with a `grid: Grid` member.
// A grid drawn here lands in the cached image, so it costs nothing per frame; drawn as shapes
// it would touch every tile of the plot every frame.
//
// The CPU sends the lines' pixel positions (relative to the plot's top-left corner, on pixel
// centres) exactly where it draws the tick marks (`axes::grid_lines` in src/render/axes.rs,
// which fills `GridUniform`).

struct Grid {
    // x positions of the vertical lines, in order, in .x (one line per 16-byte element: plain
    // array indexing is cheaper than picking a vector component by a computed index).
    xs: array<vec4<f32>, 16>,
    // y positions of the horizontal lines, in order, in .x.
    ys: array<vec4<f32>, 16>,
    colour: vec4<f32>,
    // Number of vertical lines, of horizontal lines, line width in pixels, unused.
    counts: vec4<f32>,
    // Mean spacing of the vertical and of the horizontal lines (signed), unused, unused.
    spacing: vec4<f32>,
};

// Position of line `i` of the vertical lines (`axis` 0) or of the horizontal lines (`axis` 1).
fn grid_line(axis: u32, i: u32) -> f32 {
    if axis == 0u {
        return u.grid.xs[i].x;
    }
    return u.grid.ys[i].x;
}

// Distance from `p` (an x for `axis` 0, a y for `axis` 1) to the nearest line of that axis.
// The lines are nearly evenly spaced (each is rounded to a pixel centre), so the nearest is the
// one the mean spacing points at, or a neighbour: three lookups instead of a loop over all of
// them.
fn grid_distance(axis: u32, p: f32) -> f32 {
    let n = u32(select(u.grid.counts.y, u.grid.counts.x, axis == 0u));
    if n == 0u {
        return 1e9;
    }
    let spacing = select(u.grid.spacing.y, u.grid.spacing.x, axis == 0u);
    let k = u32(clamp(round((p - grid_line(axis, 0u)) / spacing), 0.0, f32(n - 1u)));
    var d = abs(p - grid_line(axis, k));
    if k > 0u {
        d = min(d, abs(p - grid_line(axis, k - 1u)));
    }
    if k + 1u < n {
        d = min(d, abs(p - grid_line(axis, k + 1u)));
    }
    return d;
}

// Coverage of the grid at `p`, the pixel centre relative to the plot's top-left corner.
fn grid_coverage(p: vec2<f32>) -> f32 {
    let d = min(grid_distance(0u, p.x), grid_distance(1u, p.y));
    return clamp(0.5 * u.grid.counts.z + 0.5 - d, 0.0, 1.0);
}
