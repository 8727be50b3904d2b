// Copies a cached field image into the target (src/render/field_cache.rs). Drawn as one
// triangle inside a viewport that covers exactly the cached rectangle.
//
// `fs_main`: texel for texel, so each fragment reads the one texel under it: no filtering, the
// same pixels as drawing the field. `fs_upscaled`: a draft, drawn at 1/scale of the resolution,
// scaled up: each texel fills a scale x scale block.

struct Params {
    // Top-left corner of the rectangle in target pixels (whole numbers).
    origin: vec2<f32>,
    // Target pixels per image pixel (1 but for a draft).
    scale: f32,
    pad: f32,
};

@group(0) @binding(0) var<uniform> params: Params;
@group(0) @binding(1) var source: texture_2d<f32>;

@fragment
fn fs_main(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    return textureLoad(source, vec2<i32>(floor(pos.xy - params.origin)), 0);
}

@fragment
fn fs_upscaled(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    // The texel under the fragment's centre: a draft is on the screen only while its field
    // keeps changing, and one load per pixel is what makes it cheaper than the full field on
    // a CPU rasteriser (bilinear filtering cost more than the draft saved).
    return textureLoad(source, vec2<i32>(floor((pos.xy - params.origin) / params.scale)), 0);
}
