// Joint-space field of a 2RPR-PR design (docs/model.md, "The model and its assumptions"), one triangle over the view's own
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
    // Every length below is in units of the design's size L. The design's elimination, worked
    // out on the CPU (src/render/joint.rs): P = p.x l1^2 + p.y l2^2 - p.z and Q = p.w;
    // R = r.x (l1^2 - l2^2) + r.y, S = r.z, and r.w = 2 r.x, the factor of dR/dl.
    p: vec4<f32>,
    r: vec4<f32>,
    // The joint point at pixel position p: (l1, l2) = (map.x + map.y p.x, map.z + map.w p.y).
    map: vec4<f32>,
    // Lengths per pixel along l1 and l2, then pixels per length.
    scale: vec4<f32>,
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

// The classification quantities at one joint point, with gradients per unit length L.
struct Field {
    disc: f32,
    disc_grad: vec2<f32>,
    // max(g1, g2): R4 needs it positive.
    gate: f32,
    gate_grad: vec2<f32>,
};

fn field_at(l: vec2<f32>) -> Field {
    let sq = l * l;
    let p = u.p.x * sq.x + u.p.y * sq.y - u.p.z;
    let q = u.p.w;
    let r = u.r.x * (sq.x - sq.y) + u.r.y;
    let s = u.r.z;
    // The gradients of P and R along (l1, l2): the coefficients depend on l through them only.
    let dp = 2.0 * u.p.xy * l;
    let dr = u.r.w * vec2<f32>(l.x, -l.y);

    // (c3, c2, c1, c0).
    let c = vec4<f32>(-q, -(p + s * s), q - 2.0 * r * s, p - r * r);

    // Scale the cubic by n > 0: c3 and c2 grow like |l|^2, c1 and c0 like |l|^4 (in units of L,
    // with O(1) factors), so n = 1 / (1 + |l|^2)^2 keeps the coefficients O(1) out to the
    // longest lengths allowed, where disc (degree 4 in them) would overflow f32 otherwise. The
    // signs of disc and g (degree 1) are unchanged, and on the zero sets, where the distance
    // estimate matters, the derivative of n multiplies disc (or g) and vanishes: the gradients
    // are those of the unscaled coefficients times n. (A norm would cost a square root, a
    // large part of this shader on a CPU rasteriser.)
    let t = 1.0 / (1.0 + sq.x + sq.y);
    let n = t * t;
    let cn = c * n;

    let dd = discriminant_gradient(cn);
    let g1 = dot(G1, cn);
    let g2 = dot(G2, cn);

    // Chain rule through P and R: dc/dP = (0, -1, 0, 1) and dc/dR = (0, 0, -2S, -2R), so
    // disc changes by dd.w - dd.y along P and by -2 (S dd.z + R dd.w) along R; both gates
    // change by 4 along P, and along R by 2S - 6R (G1) or -2S - 6R (G2).
    let disc_p = dd.w - dd.y;
    let disc_r = -2.0 * (s * dd.z + r * dd.w);
    let gate_r = select(-2.0 * s - 6.0 * r, 2.0 * s - 6.0 * r, g1 >= g2);

    var f: Field;
    // Euler's identity for a form of degree 4: k . grad disc(k) = 4 disc(k).
    f.disc = 0.25 * dot(dd, cn);
    f.disc_grad = n * (disc_p * dp + disc_r * dr);
    f.gate = max(g1, g2);
    f.gate_grad = n * (4.0 * dp + gate_r * dr);
    return f;
}

@fragment
fn fs_main(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    // Pixel centre -> joint coordinates; l2 grows upwards. `pos` is in target pixels.
    let at = target_pixel(pos) - u.viewport.xy;
    let l = u.map.xz + u.map.yw * at;

    let f = field_at(l);

    // Signed distances in pixels: to the curve (positive where disc > 0) and to the gate's zero.
    let d_curve = f.disc / max(length(f.disc_grad * u.scale.xy), 1e-30);
    let d_gate = f.gate / max(length(f.gate_grad * u.scale.xy), 1e-30);
    let gate = edge_coverage(d_gate);

    let fill = edge_coverage(d_curve) * gate;
    var col = mix(u.outside.rgb, u.r4.rgb, fill);
    col = with_grid(col, at);
    col = mix(col, u.curve.rgb, line_coverage(d_curve, u.curve_width) * gate);

    // Negative lengths are only the algebra's mirror image: fade them 60 % towards the ground.
    let physical = edge_coverage(min(l.x * u.scale.z, l.y * u.scale.w));
    col = mix(col, u.outside.rgb, 0.6 - 0.6 * physical);

    // The bare classification is chosen last rather than returned early: a CPU rasteriser
    // would run the rest under a mask, which costs more than computing it.
    let inside = f.disc > 0.0 && f.gate > 0.0;
    let bare = select(u.outside, u.r4, inside);
    return select(vec4<f32>(col, 1.0), bare, (u.flags & FLAG_BARE) != 0u);
}
