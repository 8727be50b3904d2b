// Analytically anti-aliased 2D primitives, one instance each (src/render/shapes.rs).
//
// Every instance is a quad that just covers its shape plus one pixel. The fragment shader
// evaluates the shape's signed distance d (in pixels, negative inside) and turns it into
// coverage with a one-pixel box filter: fill = clamp(0.5 - d), stroke = clamp(w/2 + 0.5 - |d|).
// Positions are in target pixels, so no screen-space derivatives are needed and the result is
// the same on every backend. Output is premultiplied linear colour.

struct Globals {
    // Target size in pixels.
    size: vec2<f32>,
    pad: vec2<f32>,
};

@group(0) @binding(0) var<uniform> g: Globals;

const KIND_SEGMENT: u32 = 0u;
const KIND_CIRCLE: u32 = 1u;
const KIND_BOX: u32 = 2u;
const KIND_BAR: u32 = 3u;

struct Instance {
    // Segment, bar: start. Circle, box: centre.
    @location(0) p0: vec2<f32>,
    // Segment, bar: end. Box: half-size. Circle: unused.
    @location(1) p1: vec2<f32>,
    // Segment, bar: half-width. Circle: radius. Box: corner radius.
    @location(2) radius: f32,
    // Width of the outline centred on the boundary, 0 for none.
    @location(3) stroke_width: f32,
    @location(4) kind: u32,
    // Bar: corner radius.
    @location(8) corner: f32,
    @location(5) fill: vec4<f32>,
    @location(6) stroke: vec4<f32>,
    // Clip rectangle x0, y0, x1, y1 in pixels.
    @location(7) clip: vec4<f32>,
};

struct VsOut {
    @builtin(position) position: vec4<f32>,
    // The pixel's position in the shape's own frame, in pixels.
    @location(0) local: vec2<f32>,
    // Segment: (half-length, 0). Bar: (half-length, half-width). Box: half-size.
    @location(1) @interpolate(flat) extent: vec2<f32>,
    @location(2) @interpolate(flat) radius: f32,
    @location(3) @interpolate(flat) stroke_width: f32,
    @location(4) @interpolate(flat) kind: u32,
    @location(5) @interpolate(flat) fill: vec4<f32>,
    @location(6) @interpolate(flat) stroke: vec4<f32>,
    @location(7) @interpolate(flat) clip: vec4<f32>,
    @location(8) @interpolate(flat) corner: f32,
};

@vertex
fn vs_main(@builtin(vertex_index) vi: u32, inst: Instance) -> VsOut {
    // Triangle strip corners (-1,-1), (1,-1), (-1,1), (1,1).
    let corner = vec2<f32>(f32(vi & 1u), f32(vi >> 1u)) * 2.0 - 1.0;
    let margin = 0.5 * inst.stroke_width + 1.0;
    var world: vec2<f32>;
    var local: vec2<f32>;
    var extent = vec2<f32>(0.0);
    if inst.kind == KIND_SEGMENT || inst.kind == KIND_BAR {
        // An oriented quad along the segment, so a diagonal line covers few pixels. A capsule
        // reaches its half-width beyond the ends, a bar ends flat at them.
        let d = inst.p1 - inst.p0;
        let len = length(d);
        let dir = select(vec2<f32>(1.0, 0.0), d / max(len, 1e-6), len > 1e-6);
        let normal = vec2<f32>(-dir.y, dir.x);
        let half_len = 0.5 * len;
        let r = inst.radius + margin;
        let reach = select(r, margin, inst.kind == KIND_BAR);
        local = corner * vec2<f32>(half_len + reach, r);
        world = 0.5 * (inst.p0 + inst.p1) + dir * local.x + normal * local.y;
        extent = vec2<f32>(half_len, select(0.0, inst.radius, inst.kind == KIND_BAR));
    } else if inst.kind == KIND_CIRCLE {
        local = corner * (inst.radius + margin);
        world = inst.p0 + local;
    } else {
        local = corner * (inst.p1 + vec2<f32>(margin));
        world = inst.p0 + local;
        extent = inst.p1;
    }
    var out: VsOut;
    out.position = vec4<f32>(world.x / g.size.x * 2.0 - 1.0, 1.0 - world.y / g.size.y * 2.0, 0.0, 1.0);
    out.local = local;
    out.extent = extent;
    out.radius = inst.radius;
    out.stroke_width = inst.stroke_width;
    out.kind = inst.kind;
    out.fill = inst.fill;
    out.stroke = inst.stroke;
    out.clip = inst.clip;
    out.corner = inst.corner;
    return out;
}

// Signed distance in pixels to the shape's boundary, negative inside.
fn shape_distance(in: VsOut) -> f32 {
    if in.kind == KIND_SEGMENT {
        // Capsule: distance to the segment minus the half-width (round caps).
        let q = vec2<f32>(max(abs(in.local.x) - in.extent.x, 0.0), in.local.y);
        return length(q) - in.radius;
    } else if in.kind == KIND_CIRCLE {
        return length(in.local) - in.radius;
    } else if in.kind == KIND_BAR {
        // Oriented rounded rectangle with half-size `extent` and corner radius `corner`.
        let r = min(in.corner, min(in.extent.x, in.extent.y));
        let q = abs(in.local) - in.extent + vec2<f32>(r);
        return length(max(q, vec2<f32>(0.0))) + min(max(q.x, q.y), 0.0) - r;
    }
    // Rounded box with half-size `extent` and corner radius `radius`.
    let r = min(in.radius, min(in.extent.x, in.extent.y));
    let q = abs(in.local) - in.extent + vec2<f32>(r);
    return length(max(q, vec2<f32>(0.0))) + min(max(q.x, q.y), 0.0) - r;
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    let p = in.position.xy;
    if p.x < in.clip.x || p.y < in.clip.y || p.x > in.clip.z || p.y > in.clip.w {
        discard;
    }
    let d = shape_distance(in);
    let fill_a = in.fill.a * clamp(0.5 - d, 0.0, 1.0);
    var rgb = in.fill.rgb * fill_a;
    var a = fill_a;
    if in.stroke_width > 0.0 {
        let stroke_a = in.stroke.a * clamp(0.5 * in.stroke_width + 0.5 - abs(d), 0.0, 1.0);
        rgb = in.stroke.rgb * stroke_a + rgb * (1.0 - stroke_a);
        a = stroke_a + a * (1.0 - stroke_a);
    }
    if a <= 0.0 {
        discard;
    }
    return vec4<f32>(rgb, a);
}
