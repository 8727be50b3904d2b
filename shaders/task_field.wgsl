// Task-space singularity curves det J = 0 in the (phi, y) plane, per pixel (src/render/task.rs).
//
// l1 l2 det J = -(b1 + b2) f with f(phi, y) = cos(phi) y^2 + S sin(phi) y - (Q/2) sin(phi)^2
// (paper eqs. 2-3; model::ik::jacobian_det_numerator). The two sides of the curves are tinted
// by the sign of det J (= -sign f, lengths being positive), and the curves are drawn as lines of
// constant screen width from the distance estimate f / |grad f| in pixels.

struct Uniforms {
    // Q, S of the design; then, in pixels squared, the square of the radius around (0, 0) and
    // around (+-pi, 0) within which no curve is drawn (0 for none): there the images of lambda_0
    // and lambda_pi are isolated points of det J = 0 when they can be encircled, drawn as
    // markers instead (the distance estimate would draw a smudge there, elongated by the axes'
    // different scales).
    qs: vec4<f32>,
    // The task point at pixel position p: (phi, y) = (map.x + map.y p.x, map.z + map.w p.y).
    map: vec4<f32>,
    // Radians and metres per pixel, then pixels per radian and per metre.
    scale: vec4<f32>,
    // The viewport in target pixels: x, y, width, height.
    viewport: vec4<f32>,
    positive: vec4<f32>,
    negative: vec4<f32>,
    curve: vec4<f32>,
    curve_width: f32,
    pad0: f32,
    pad1: f32,
    pad2: f32,
    // Grid lines (grid.wgsl).
    grid: Grid,
};

@group(0) @binding(0) var<uniform> u: Uniforms;

@fragment
fn fs_main(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let at = target_pixel(pos) - u.viewport.xy;
    let phi = u.map.x + u.map.y * at.x;
    let y = u.map.z + u.map.w * at.y;

    let q = u.qs.x;
    let s_coef = u.qs.y;
    let c = cos(phi);
    let s = sin(phi);
    let f = c * y * y + s_coef * s * y - 0.5 * q * s * s;
    // Partial derivatives along phi and y, then per pixel.
    let df_dphi = -s * y * y + s_coef * c * y - q * s * c;
    let df_dy = 2.0 * c * y + s_coef * s;
    let grad_px = vec2<f32>(df_dphi, df_dy) * u.scale.xy;
    let d = f / max(length(grad_px), 1e-30);

    // det J > 0 where f < 0; blend across the curve over one pixel.
    let t = clamp(0.5 - d / DRAFT, 0.0, 1.0);
    var col = mix(u.negative.rgb, u.positive.rgb, t);
    col = with_grid(col, at);
    let to_zero = vec2<f32>(phi, y) * u.scale.zw;
    let to_pi = vec2<f32>(3.14159265 - abs(phi), y) * u.scale.zw;
    let hidden = dot(to_zero, to_zero) < u.qs.z || dot(to_pi, to_pi) < u.qs.w;
    col = mix(col, u.curve.rgb, select(line_coverage(d, u.curve_width), 0.0, hidden));
    return vec4<f32>(col, 1.0);
}
