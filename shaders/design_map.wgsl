// The design map (src/render/design_map.rs, src/model/design_map.rs): over the (a1, a2) plane
// for fixed b1, b2, which quadruple point a real loop can encircle. Per pixel, the two margins
//   m_pi = 4 b1 b2 K (a1 - a2) - (a1 b1 + a2 b2)^2   (lambda_pi inside R4 where > 0)
//   m_0  = -4 b1 b2 K (a1 - a2) - (a1 b1 + a2 b2)^2  (lambda_0 inside R4 where > 0)
// with K = b1 + b2: K^2 times the margins of model::singular::lambda_pi and lambda_0. Every
// length arrives divided by max(b1, b2), so the margins are O(1) in f32 for any robot size
// (the signs do not change: both sides are homogeneous of degree 4).
//
// Region edges are anti-aliased from the signed distance m / |grad m| in pixels; the part of
// the half-plane a1 > a2 where lambda_pi can not be encircled (the paper's rule of thumb fails)
// is hatched. Colours are linear; the sRGB target encodes on store.

struct Uniforms {
    // b1, b2 (divided by max(b1, b2)), unused, unused.
    b: vec4<f32>,
    // a1_min, a1_max, a2_min, a2_max, divided by max(b1, b2).
    range: vec4<f32>,
    // The viewport in target pixels: x, y, width, height.
    viewport: vec4<f32>,
    lambda_pi: vec4<f32>,
    lambda_0: vec4<f32>,
    neither: vec4<f32>,
    hatch: vec4<f32>,
    boundary: vec4<f32>,
    // Bare classification only: the colour of the line a1 = a2.
    invalid: vec4<f32>,
    // Boundary line width, hatch period and hatch line width, in pixels.
    boundary_width: f32,
    hatch_period: f32,
    hatch_width: f32,
    // Bit 0: bare classification (four flat colours, no AA, no hatch, no grid).
    flags: u32,
    grid: Grid,
};

@group(0) @binding(0) var<uniform> u: Uniforms;

const FLAG_BARE: u32 = 1u;

@fragment
fn fs_main(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let uv = (target_pixel(pos) - u.viewport.xy) / u.viewport.zw;
    let a1 = mix(u.range.x, u.range.y, uv.x);
    let a2 = mix(u.range.w, u.range.z, uv.y);
    let b1 = u.b.x;
    let b2 = u.b.y;
    let k = b1 + b2;
    let c = 4.0 * b1 * b2 * k;
    let d = a1 - a2;
    let s = a1 * b1 + a2 * b2;
    let m_pi = c * d - s * s;
    let m_0 = -c * d - s * s;

    if (u.flags & FLAG_BARE) != 0u {
        if d == 0.0 {
            return u.invalid;
        }
        if m_pi > 0.0 {
            return u.lambda_pi;
        }
        if m_0 > 0.0 {
            return u.lambda_0;
        }
        return u.neither;
    }

    // Gradients per unit of (a1, a2), then per pixel.
    let units_per_px = vec2<f32>(u.range.y - u.range.x, u.range.w - u.range.z) / u.viewport.zw;
    let g_s = 2.0 * s * vec2<f32>(b1, b2);
    let g_pi = vec2<f32>(c, -c) - g_s;
    let g_0 = vec2<f32>(-c, c) - g_s;
    let d_pi = m_pi / max(length(g_pi * units_per_px), 1e-30);
    let d_0 = m_0 / max(length(g_0 * units_per_px), 1e-30);
    let d_diag = d / max(length(vec2<f32>(1.0, -1.0) * units_per_px), 1e-30);

    let cov_pi = edge_coverage(d_pi);
    let cov_0 = edge_coverage(d_0);
    var col = u.neither.rgb;
    // The rule of thumb fails where a1 > a2 but lambda_pi is not enclosable: diagonal stripes
    // (running the other way from the line a1 = a2, so they never look like it).
    let p = target_pixel(pos) - u.viewport.xy;
    let t = (p.x + p.y) / u.hatch_period;
    let stripe = line_coverage((t - round(t)) * u.hatch_period, u.hatch_width);
    let fails = edge_coverage(d_diag) * (1.0 - cov_pi);
    col = mix(col, u.hatch.rgb, u.hatch.a * stripe * fails);
    col = mix(col, u.lambda_pi.rgb, cov_pi);
    col = mix(col, u.lambda_0.rgb, cov_0);
    col = with_grid(col, p);
    let edge = max(line_coverage(d_pi, u.boundary_width), line_coverage(d_0, u.boundary_width));
    col = mix(col, u.boundary.rgb, u.boundary.a * edge);
    return vec4<f32>(col, 1.0);
}
