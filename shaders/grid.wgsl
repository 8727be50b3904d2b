// Grid lines for the per-pixel plot shaders. `GridField` (src/render/util.rs) puts this file in
// front of each plot shader's own source (joint_field.wgsl, task_field.wgsl, plot_ground.wgsl,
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

fn grid_x(i: u32) -> f32 {
    return u.grid.xs[i].x;
}

fn grid_y(i: u32) -> f32 {
    return u.grid.ys[i].x;
}

// Distance from `p` to the nearest vertical line. The lines are nearly evenly spaced (each is
// rounded to a pixel centre), so the nearest is the one the mean spacing points at, or a
// neighbour: three lookups instead of a loop over all of them.
fn grid_distance_x(p: f32) -> f32 {
    let n = u32(u.grid.counts.x);
    if n == 0u {
        return 1e9;
    }
    let k = u32(clamp(round((p - grid_x(0u)) / u.grid.spacing.x), 0.0, f32(n - 1u)));
    var d = abs(p - grid_x(k));
    if k > 0u {
        d = min(d, abs(p - grid_x(k - 1u)));
    }
    if k + 1u < n {
        d = min(d, abs(p - grid_x(k + 1u)));
    }
    return d;
}

// As grid_distance_x, for the horizontal lines.
fn grid_distance_y(p: f32) -> f32 {
    let n = u32(u.grid.counts.y);
    if n == 0u {
        return 1e9;
    }
    let k = u32(clamp(round((p - grid_y(0u)) / u.grid.spacing.y), 0.0, f32(n - 1u)));
    var d = abs(p - grid_y(k));
    if k > 0u {
        d = min(d, abs(p - grid_y(k - 1u)));
    }
    if k + 1u < n {
        d = min(d, abs(p - grid_y(k + 1u)));
    }
    return d;
}

// Coverage of the grid at `p`, the pixel centre relative to the plot's top-left corner.
fn grid_coverage(p: vec2<f32>) -> f32 {
    let d = min(grid_distance_x(p.x), grid_distance_y(p.y));
    return clamp(0.5 * u.grid.counts.z + 0.5 - d, 0.0, 1.0);
}
