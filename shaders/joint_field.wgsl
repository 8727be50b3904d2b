// Joint-space field of a 2RPR-PR design (README, "The model and its assumptions"), one triangle over the view's own
// viewport (src/render/joint.rs).
//
// Per pixel: the forward-kinematics cubic in psi = cos(phi) at (l1, l2), its discriminant and
// the two Descartes terms g1, g2. R4 (four real assembly modes) is disc > 0 && max(g1, g2) > 0,
// the same test as model::singular::real_count. Its boundary, the singularity curve, is drawn
// as a line of constant screen width from the signed distance estimate disc / |grad disc| (in
// pixels, gradient by the chain rule); the line is gated by max(g1, g2) > 0 so that the branches
// of disc = 0 that do not bound R4 (a double root outside (-1, 1)) are not drawn. Colours are
// linear; the sRGB target encodes on store.

struct Uniforms {
    // a1, a2, b1, b2 in metres.
    design: vec4<f32>,
    // l1_min, l1_max, l2_min, l2_max in metres.
    range: vec4<f32>,
    // The viewport in target pixels: x, y, width, height.
    viewport: vec4<f32>,
    r4: vec4<f32>,
    outside: vec4<f32>,
    curve: vec4<f32>,
    // Full width of the singularity curve in pixels.
    curve_width: f32,
    // Bit 0: bare classification, R4 in `r4` and the rest in `outside`, no curve, no AA.
    flags: u32,
    pad: vec2<f32>,
    // Grid lines (grid.wgsl); none in the bare field.
    grid: Grid,
};

@group(0) @binding(0) var<uniform> u: Uniforms;

const FLAG_BARE: u32 = 1u;

// Discriminant of a x^3 + b x^2 + c x + d, with k = (a, b, c, d).
fn discriminant(k: vec4<f32>) -> f32 {
    let a = k.x;
    let b = k.y;
    let c = k.z;
    let d = k.w;
    return 18.0 * a * b * c * d - 4.0 * b * b * b * d + b * b * c * c - 4.0 * a * c * c * c
        - 27.0 * a * a * d * d;
}

// Gradient of the discriminant with respect to (a, b, c, d).
fn discriminant_gradient(k: vec4<f32>) -> vec4<f32> {
    let a = k.x;
    let b = k.y;
    let c = k.z;
    let d = k.w;
    return vec4<f32>(
        18.0 * b * c * d - 4.0 * c * c * c - 54.0 * a * d * d,
        18.0 * a * c * d - 12.0 * b * b * d + 2.0 * b * c * c,
        18.0 * a * b * d + 2.0 * b * b * c - 12.0 * a * c * c,
        18.0 * a * b * c - 4.0 * b * b * b - 54.0 * a * a * d,
    );
}

// Weights of g1 = 3 c3 - c2 - c1 + 3 c0 and g2 = -3 c3 - c2 + c1 + 3 c0.
const G1: vec4<f32> = vec4<f32>(3.0, -1.0, -1.0, 3.0);
const G2: vec4<f32> = vec4<f32>(-3.0, -1.0, 1.0, 3.0);

// The classification quantities at one joint point, with gradients per metre.
struct Field {
    disc: f32,
    disc_grad: vec2<f32>,
    // max(g1, g2): R4 needs it positive.
    gate: f32,
    gate_grad: vec2<f32>,
};

fn field_at(l: vec2<f32>) -> Field {
    let a1 = u.design.x;
    let a2 = u.design.y;
    let b1 = u.design.z;
    let b2 = u.design.w;
    let k = b1 + b2;
    let p = (b2 * l.x * l.x + b1 * l.y * l.y - b2 * (b1 * b1 + a1 * a1) - b1 * (b2 * b2 + a2 * a2)) / k;
    let q = 2.0 * b1 * b2 * (a1 - a2) / k;
    let r = (l.x * l.x - l.y * l.y - b1 * b1 + b2 * b2 - a1 * a1 + a2 * a2) / (2.0 * k);
    let s = (a1 * b1 + a2 * b2) / k;
    let dp = vec2<f32>(2.0 * b2 * l.x, 2.0 * b1 * l.y) / k;
    let dr = vec2<f32>(l.x, -l.y) / k;

    // (c3, c2, c1, c0) and their derivatives along l1 and l2.
    let c = vec4<f32>(-q, -(p + s * s), q - 2.0 * r * s, p - r * r);
    let c_l1 = vec4<f32>(0.0, -dp.x, -2.0 * s * dr.x, dp.x - 2.0 * r * dr.x);
    let c_l2 = vec4<f32>(0.0, -dp.y, -2.0 * s * dr.y, dp.y - 2.0 * r * dr.y);

    // Scale the cubic to unit coefficient norm (c3 = -Q != 0, so never zero). The signs of disc
    // (degree 4) and g (degree 1) are unchanged, magnitudes stay O(1) for any design scale (f32
    // would overflow otherwise), and on the zero sets, where the distance estimate matters, the
    // derivative of the scale factor multiplies disc (or g) and vanishes.
    let n = 1.0 / length(c);
    let cn = c * n;
    let cn_l1 = c_l1 * n;
    let cn_l2 = c_l2 * n;

    let dd = discriminant_gradient(cn);
    let g1 = dot(G1, cn);
    let g2 = dot(G2, cn);
    let gw = select(G2, G1, g1 >= g2);

    var f: Field;
    f.disc = discriminant(cn);
    f.disc_grad = vec2<f32>(dot(dd, cn_l1), dot(dd, cn_l2));
    f.gate = max(g1, g2);
    f.gate_grad = vec2<f32>(dot(gw, cn_l1), dot(gw, cn_l2));
    return f;
}

@fragment
fn fs_main(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    // Pixel centre -> joint coordinates; l2 grows upwards. `pos` is in target pixels.
    let uv = (pos.xy - u.viewport.xy) / u.viewport.zw;
    let l = vec2<f32>(mix(u.range.x, u.range.y, uv.x), mix(u.range.w, u.range.z, uv.y));
    let px_per_m = u.viewport.zw / vec2<f32>(u.range.y - u.range.x, u.range.w - u.range.z);

    let f = field_at(l);
    let inside = f.disc > 0.0 && f.gate > 0.0;
    if (u.flags & FLAG_BARE) != 0u {
        return select(u.outside, u.r4, inside);
    }

    // Signed distances in pixels: to the curve (positive where disc > 0) and to the gate's zero.
    let d_curve = f.disc / max(length(f.disc_grad / px_per_m), 1e-30);
    let d_gate = f.gate / max(length(f.gate_grad / px_per_m), 1e-30);
    let gate = edge_coverage(d_gate);

    let fill = edge_coverage(d_curve) * gate;
    var col = mix(u.outside.rgb, u.r4.rgb, fill);
    col = mix(col, u.grid.colour.rgb, u.grid.colour.a * grid_coverage(pos.xy - u.viewport.xy));
    col = mix(col, u.curve.rgb, line_coverage(d_curve, u.curve_width) * gate);

    // Negative lengths are only the algebra's mirror image: fade them towards the ground.
    let physical = edge_coverage(min(l.x * px_per_m.x, l.y * px_per_m.y));
    col = mix(mix(col, u.outside.rgb, 0.6), col, physical);
    return vec4<f32>(col, 1.0);
}
