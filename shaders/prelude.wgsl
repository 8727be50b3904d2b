// Shared by every shader drawn on the full-viewport triangle: the fields (joint_field.wgsl,
// task_field.wgsl, design_map.wgsl), the plot grounds (plot_ground.wgsl) and the cache copy
// (blit.wgsl). `render::pipeline::FULLSCREEN_PRELUDE` puts this file in front of each of them
// (the fields and grounds with grid.wgsl after it); their pipelines take `vs_fullscreen` as the
// vertex stage (`render::pipeline::fullscreen_pipeline`).

// (-1, -1), (3, -1), (-1, 3): one triangle covering the viewport.
@vertex
fn vs_fullscreen(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    let x = f32((index << 1u) & 2u) * 2.0 - 1.0;
    let y = f32(index & 2u) * 2.0 - 1.0;
    return vec4<f32>(x, y, 0.0, 1.0);
}

// Target pixels per pixel of the image being drawn: 1, except for a draft (src/render/
// field_cache.rs, "Drafts"), which draws a field at half the resolution while it changes frame
// after frame and is then scaled up. Every position and distance below stays in target pixels;
// only the antialiasing filter widens to one image pixel. With 1 each expression is, operation
// for operation, the one it replaces, so full-resolution images keep their bits.
override DRAFT: f32 = 1.0;

// The centre of the fragment at `pos` in target pixels (the centre of its DRAFT x DRAFT block).
fn target_pixel(pos: vec4<f32>) -> vec2<f32> {
    return pos.xy * DRAFT;
}

// Coverage of a line of `width` px at signed distance `d` px (box filter of one image pixel).
fn line_coverage(d: f32, width: f32) -> f32 {
    if DRAFT == 1.0 {
        return clamp(0.5 * width + 0.5 - abs(d), 0.0, 1.0);
    }
    return box_coverage(abs(d), width);
}

// The share of an image pixel, DRAFT target pixels wide, centred `a` px from the centre of a
// line `width` px wide, that the line covers. (The one-pixel form above overstates a line
// narrower than the box: a 1 px grid line would look half as heavy again in a draft.)
fn box_coverage(a: f32, width: f32) -> f32 {
    let overlap = min(a + 0.5 * width, 0.5 * DRAFT) - max(a - 0.5 * width, -0.5 * DRAFT);
    return clamp(overlap / DRAFT, 0.0, 1.0);
}

// Coverage of the half-plane `d > 0` at signed distance `d` px.
fn edge_coverage(d: f32) -> f32 {
    return clamp(d / DRAFT + 0.5, 0.0, 1.0);
}
