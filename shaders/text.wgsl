// Text: one textured quad per glyph (src/render/text.rs). Glyphs were rasterised once into
// an R8 coverage atlas at the exact pixel size they are drawn at, and every quad sits on whole
// pixels, so each fragment reads exactly one texel (textureLoad, no filtering): crisp text.

struct Globals {
    size: vec2<f32>,
    pad: vec2<f32>,
};

@group(0) @binding(0) var<uniform> g: Globals;
@group(0) @binding(1) var atlas: texture_2d<f32>;

struct Instance {
    // Top-left corner in target pixels (whole numbers).
    @location(0) pos: vec2<f32>,
    // Size in pixels.
    @location(1) size: vec2<f32>,
    // Top-left texel of the glyph in the atlas.
    @location(2) uv: vec2<f32>,
    // Coverage exponent: < 1 thickens strokes (dark text on light ground loses weight when
    // blended in linear light; this gives it back).
    @location(3) exponent: f32,
    @location(4) colour: vec4<f32>,
};

struct VsOut {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
    @location(1) @interpolate(flat) exponent: f32,
    @location(2) @interpolate(flat) colour: vec4<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) vi: u32, inst: Instance) -> VsOut {
    let corner = vec2<f32>(f32(vi & 1u), f32(vi >> 1u));
    let world = inst.pos + corner * inst.size;
    var out: VsOut;
    out.position = vec4<f32>(world.x / g.size.x * 2.0 - 1.0, 1.0 - world.y / g.size.y * 2.0, 0.0, 1.0);
    out.uv = inst.uv + corner * inst.size;
    out.exponent = inst.exponent;
    out.colour = inst.colour;
    return out;
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    let texel = vec2<i32>(floor(in.uv));
    let coverage = pow(textureLoad(atlas, texel, 0).r, in.exponent);
    let a = in.colour.a * coverage;
    if a <= 0.0 {
        discard;
    }
    return vec4<f32>(in.colour.rgb * a, a);
}
