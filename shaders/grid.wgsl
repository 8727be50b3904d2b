// Grid lines for the per-pixel plot shaders. `GridField` (src/render/field_layer.rs) puts this
// file, after prelude.wgsl, in front of each plot shader's own source (joint_field.wgsl, task_field.wgsl, plot_ground.wgsl,
// design_map.wgsl), each of which declares `var<uniform> u` with a `viewport` (its cache's size
// in .zw, starting at the cache's corner) and a `grid: Grid` member, and calls `with_grid`.
// A grid drawn here lands in the cached image, so it costs nothing per frame; drawn as shapes
// it would touch every tile of the plot every frame.
//
// The CPU sends where the lines lie (on pixel centres, relative to the plot's top-left corner)
// as a first line and a spacing, exactly where it draws the tick marks (`axes::grid_lines` in
// src/render/axes.rs, which fills `GridUniform`).
//
// The grid costs a CPU rasteriser (which runs every instruction for every pixel) a third of a
// field's time if every pixel looks for its nearest line. So a field is drawn in two passes:
// the whole viewport with `WITH_GRID` false, where `with_grid` adds nothing, then, with it true,
// only narrow bands around the lines (`vs_grid_band`), which the same fragment shader draws
// again, grid and all. Outside the bands the coverage is 0 and mixing by 0 changes nothing, so
// the image is, pixel for pixel, that of one pass with the grid everywhere.

// Whether `with_grid` draws the lines (the band pass) or adds nothing (the full pass).
override WITH_GRID: bool = true;

struct Grid {
    // Vertical lines: line k (k < count) at floor(first + k spacing) + 0.5 - origin, pixels
    // from the plot's left edge, with x = (first, spacing, origin, count). `first` and
    // `spacing` are multiples of 1/256 px, so this is exact in f32, fused or not: the very
    // positions the CPU puts the tick marks at (`TickPlacement` in src/render/axes.rs).
    x: vec4<f32>,
    // Horizontal lines, likewise from the plot's top edge.
    y: vec4<f32>,
    colour: vec4<f32>,
    // Line width in pixels, 1 / spacing of the vertical lines, 1 / spacing of the horizontal
    // ones (0 for fewer than two lines), unused.
    width: vec4<f32>,
};

// Position of line `k` of an axis `a`.
fn grid_line(a: vec4<f32>, k: f32) -> f32 {
    return floor(a.x + k * a.y) + 0.5 - a.z;
}

// Distance from `p` (an x for the vertical lines, a y for the horizontal ones) to the line of
// axis `a` that the spacing points at, whose inverse is `inv_spacing`. Rounding to pixel
// centres moves each line by less than a pixel, so a neighbour can be nearer only within about
// a pixel of the midpoint between two lines; there both lie at least spacing/2 - 1/2 px away,
// which for a spacing of at least width + 3 px (`GridUniform` sends no lines closer than that)
// is beyond the line's reach: the coverage is that of the nearest line, exactly. Arithmetic
// only, with no branch: an array indexed per pixel would cost a CPU rasteriser a gather in
// every lane, and a CPU rasteriser runs both sides of a branch.
fn grid_distance(a: vec4<f32>, inv_spacing: f32, p: f32) -> f32 {
    let k = clamp(round((p + a.z - a.x) * inv_spacing), 0.0, max(a.w - 1.0, 0.0));
    return select(abs(p - grid_line(a, k)), 1e9, a.w < 1.0);
}

// `col` with the grid over it at `p`, the pixel centre relative to the plot's top-left corner:
// `col` itself in the full pass (mixing by a coverage of 0 would change nothing, yet a CPU
// rasteriser would still spend the arithmetic on every pixel).
fn with_grid(col: vec3<f32>, p: vec2<f32>) -> vec3<f32> {
    if !WITH_GRID {
        return col;
    }
    return mix(col, u.grid.colour.rgb, u.grid.colour.a * grid_coverage(p));
}

// Coverage of the grid at `p`, the pixel centre relative to the plot's top-left corner.
fn grid_coverage(p: vec2<f32>) -> f32 {
    let g = u.grid;
    let d = min(grid_distance(g.x, g.width.y, p.x), grid_distance(g.y, g.width.z, p.y));
    if DRAFT == 1.0 {
        return clamp(0.5 * g.width.x + 0.5 - d, 0.0, 1.0);
    }
    return box_coverage(d, g.width.x);
}

// The band pass's vertex stage: a triangle strip per grid line (`instance` below the count of
// vertical lines: vertical line `instance`; beyond: the horizontal ones), over every pixel the
// line covers. Coverage vanishes at width/2 + DRAFT/2 px from the line; the band reaches half an
// image pixel further, so no covered pixel's centre lies near the band's edge. The corners are
// in target pixels over the whole target size, so a draft's smaller image gets the same bands.
@vertex
fn vs_grid_band(
    @builtin(vertex_index) corner: u32,
    @builtin(instance_index) instance: u32,
) -> @builtin(position) vec4<f32> {
    let g = u.grid;
    let size = u.viewport.zw;
    let reach = 0.5 * g.width.x + DRAFT;
    let vertical_lines = u32(max(g.x.w, 0.0));
    var lo: vec2<f32>;
    var hi: vec2<f32>;
    if instance < vertical_lines {
        let x = grid_line(g.x, f32(instance));
        lo = vec2<f32>(x - reach, 0.0);
        hi = vec2<f32>(x + reach, size.y);
    } else {
        let y = grid_line(g.y, f32(instance - vertical_lines));
        lo = vec2<f32>(0.0, y - reach);
        hi = vec2<f32>(size.x, y + reach);
    }
    // Corners (0, 0), (1, 0), (0, 1), (1, 1) of the strip; pixels to clip space (y down).
    let p = mix(lo, hi, vec2<f32>(f32(corner & 1u), f32(corner >> 1u)));
    return vec4<f32>(2.0 * p.x / size.x - 1.0, 1.0 - 2.0 * p.y / size.y, 0.0, 1.0);
}
