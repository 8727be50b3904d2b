// Copies a cached field image into the target texel for texel (src/render/field_cache.rs).
// Drawn as one triangle inside a viewport that covers exactly the cached rectangle, so each
// fragment reads the one texel under it: no filtering, the same pixels as drawing the field.

struct Params {
    // Top-left corner of the rectangle in target pixels (whole numbers).
    origin: vec2<f32>,
    pad: vec2<f32>,
};

@group(0) @binding(0) var<uniform> params: Params;
@group(0) @binding(1) var source: texture_2d<f32>;

@fragment
fn fs_main(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    return textureLoad(source, vec2<i32>(floor(pos.xy - params.origin)), 0);
}
