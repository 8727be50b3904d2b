// The phi cylinder (src/render/phi.rs): a 3D scene drawn into textures of the view's own, back
// to front, in five draws that share these uniforms. Into the walls' layer (no depth; redrawn
// only when the camera, size or theme change):
//
//   1. the inner side of the far wall (translucent),
//   2. the lines on the far half (the real circle, ticks, height lines),
//   3. the outer side of the near wall (translucent, veiling everything drawn so far);
//
// then, over a copy of that layer, into the scene's colour + depth texture:
//
//   4. the six solutions as ray-cast spheres, writing their true depth, so that they hide one
//      another and the near lines behind them; a sphere on the far half veils itself about as
//      the near wall would (see `veil`), while one on the near half is left clear even where it
//      dips inside the tube, so that no solution is washed out,
//   5. the lines on the near half, depth-tested against the spheres.
//
// World space: the cylinder's axis is +y, radius `wall_params.y`, from -h to +h
// (`wall_params.z`); the real angle theta sits at (r cos theta, height, -r sin theta). Colours
// are linear and premultiplied; every edge is anti-aliased analytically (no MSAA).

struct Uniforms {
    view_proj: mat4x4<f32>,
    // xyz: the camera's position. w: world size of one pixel at unit distance from the eye.
    eye: vec4<f32>,
    // xyz: the camera's up direction (world), for the sphere billboards. w: the most a far
    // sphere fades for the near wall in front of it (see `veil`).
    up: vec4<f32>,
    // x, y: size of the scene texture in pixels. z: width of the spheres' outline, pixels.
    // w: how far lines are pulled towards the eye (world units), so that a line is cut cleanly
    // where it enters a sphere rather than speckled along the surface.
    viewport: vec4<f32>,
    // The walls' colour (rgb) and their opacity seen face on (a).
    wall: vec4<f32>,
    // x: opacity added at grazing angles (the glassy edge). y: radius. z: half-height.
    // w: number of wall segments around.
    wall_params: vec4<f32>,
    // The spheres' outline colour (rgb); a: the specular highlight's strength.
    outline: vec4<f32>,
    // Unit vector towards the light (world).
    light: vec4<f32>,
    // The ground colour (rgb), towards which far spheres fade; a: how much.
    haze: vec4<f32>,
};

@group(0) @binding(0) var<uniform> u: Uniforms;

// ---- walls ------------------------------------------------------------------------------------

struct WallOut {
    @builtin(position) position: vec4<f32>,
    // Cosine of the angle between the surface's outward normal and the line of sight (towards
    // the eye). It varies slowly and smoothly around the tube, so it is computed per vertex
    // and interpolated, which leaves the walls' fragments almost no work: they cover much of
    // the panel, twice.
    @location(0) facing: f32,
};

// A triangle strip around the tube, two vertices (top, bottom) per step; no vertex buffer.
// Top first, so that the outer side winds counter-clockwise: the outer side is the front face.
@vertex
fn vs_wall(@builtin(vertex_index) vi: u32) -> WallOut {
    let segments = u.wall_params.w;
    let theta = 6.28318530718 * f32(vi / 2u) / segments;
    let height = select(u.wall_params.z, -u.wall_params.z, (vi & 1u) == 1u);
    let world = vec3<f32>(u.wall_params.y * cos(theta), height, -u.wall_params.y * sin(theta));
    var out: WallOut;
    out.position = u.view_proj * vec4<f32>(world, 1.0);
    let normal = vec3<f32>(cos(theta), 0.0, -sin(theta));
    out.facing = dot(normal, normalize(u.eye.xyz - world));
    return out;
}

// The wall's opacity where the line of sight crosses it at `facing` (see WallOut). Like glass:
// nearly clear face on, denser where the line of sight grazes the surface, so the tube's
// outline shows without a drawn edge.
fn wall_alpha(facing: f32) -> f32 {
    let grazing = 1.0 - min(abs(facing), 1.0);
    let g2 = grazing * grazing;
    return u.wall.a + u.wall_params.x * g2 * g2;
}

@fragment
fn fs_wall(in: WallOut, @builtin(front_facing) outer: bool) -> @location(0) vec4<f32> {
    // The inside (seen through the near wall or the open top) a little fainter than the outside.
    let a = wall_alpha(in.facing) * select(0.7, 1.0, outer);
    return vec4<f32>(u.wall.rgb * a, a);
}

// ---- spheres ----------------------------------------------------------------------------------

struct SphereIn {
    // xyz: centre; w: radius.
    @location(0) centre: vec4<f32>,
    @location(1) colour: vec4<f32>,
};

struct SphereOut {
    @builtin(position) position: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) @interpolate(flat) centre: vec4<f32>,
    @location(2) @interpolate(flat) colour: vec4<f32>,
    // How far the sphere's colour fades towards the ground (see `veil`).
    @location(3) @interpolate(flat) veil: f32,
};

// A sphere centred on the far half is seen through the near wall. It fades towards the
// ground (depth haze, `haze.a`) and further by the wall's opacity where the line of sight to
// its centre enters the tube's side (the nearer root of |xz(o + s dir)| = radius, within the
// height), capped. Fading towards the ground rather than tinting with the wall keeps the hue,
// which identifies the solution. One value for the whole sphere: a sphere on the outline,
// half inside the tube, is not cut in two. Spheres on the near half stay clear.
fn veil(c: vec3<f32>) -> f32 {
    let o = u.eye.xyz;
    if dot(vec3<f32>(c.x, 0.0, c.z), o - c) >= 0.0 {
        return 0.0;
    }
    let dir = normalize(c - o);
    let qa = dot(dir.xz, dir.xz);
    let qb = dot(o.xz, dir.xz);
    let qc = dot(o.xz, o.xz) - u.wall_params.y * u.wall_params.y;
    let disc = qb * qb - qa * qc;
    var wall = 0.0;
    if disc > 0.0 && qa > 1e-8 {
        let entry = o + dir * ((-qb - sqrt(disc)) / qa);
        if abs(entry.y) <= u.wall_params.z {
            let normal = normalize(vec3<f32>(entry.x, 0.0, entry.z));
            wall = min(wall_alpha(dot(normal, -dir)), u.up.w);
        }
    }
    return u.haze.a + wall;
}

// A square facing the eye that just covers the sphere's outline: the cone of lines of sight
// tangent to a sphere of radius r at distance d meets the plane through its centre,
// perpendicular to the line of sight, in a circle of radius r d / sqrt(d^2 - r^2). Two pixels
// more leave room for the anti-aliased edge.
@vertex
fn vs_sphere(@builtin(vertex_index) vi: u32, inst: SphereIn) -> SphereOut {
    let corner = vec2<f32>(f32(vi & 1u), f32(vi >> 1u)) * 2.0 - 1.0;
    let c = inst.centre.xyz;
    let r = inst.centre.w;
    let to_eye = u.eye.xyz - c;
    let d = length(to_eye);
    let f = to_eye / d;
    let side = normalize(cross(u.up.xyz, f));
    let up = cross(f, side);
    let half = r * d / sqrt(max(d * d - r * r, 1e-6)) + 2.0 * u.eye.w * d;
    let world = c + (corner.x * side + corner.y * up) * half;
    var out: SphereOut;
    out.position = u.view_proj * vec4<f32>(world, 1.0);
    out.world = world;
    out.centre = inst.centre;
    out.colour = inst.colour;
    out.veil = veil(c);
    return out;
}

// sRGB encoding and decoding (approximate gamma 2.2; only used for fading).
fn encode(c: vec3<f32>) -> vec3<f32> {
    return pow(max(c, vec3<f32>(0.0)), vec3<f32>(1.0 / 2.2));
}

fn decode(c: vec3<f32>) -> vec3<f32> {
    return pow(max(c, vec3<f32>(0.0)), vec3<f32>(2.2));
}

// `rgb` faded by `amount` towards `ground`, mixed in (about) sRGB: even steps to the eye, so
// fading towards white does not wash a colour out at the first few per cent, as a mix in
// linear light does.
fn fade(rgb: vec3<f32>, ground: vec3<f32>, amount: f32) -> vec3<f32> {
    return decode(mix(encode(rgb), encode(ground), amount));
}

struct SphereFragment {
    @location(0) colour: vec4<f32>,
    @builtin(frag_depth) depth: f32,
};

// Ray-casts the sphere through this pixel: lit (ambient, diffuse, a specular highlight), with
// a dark outline just inside its silhouette, and the true depth of the point hit, so spheres
// hide one another and the near lines behind them.
@fragment
fn fs_sphere(in: SphereOut) -> SphereFragment {
    let c = in.centre.xyz;
    let r = in.centre.w;
    let o = u.eye.xyz;
    let dir = normalize(in.world - o);
    let oc = c - o;
    // The ray passes closest to the centre at distance `along`, missing it by `miss`.
    let along = dot(oc, dir);
    let miss2 = max(dot(oc, oc) - along * along, 0.0);
    let miss = sqrt(miss2);
    // World size of a pixel at the sphere (taken before any discard: derivatives need all
    // the quad's pixels).
    let px = max(fwidth(miss), 1e-7);
    // Signed distance in pixels inside the silhouette; a one-pixel box filter gives coverage.
    let inside = (r - miss) / px;
    let coverage = clamp(inside + 0.5, 0.0, 1.0);
    if coverage <= 0.0 {
        discard;
    }
    // The nearer intersection; on the anti-aliased fringe just outside, the point of closest
    // approach (on the silhouette), whose depth is the sphere's edge.
    let t = along - sqrt(max(r * r - miss2, 0.0));
    let p = o + dir * t;
    let n = normalize(p - c);
    let v = -dir;
    let l = u.light.xyz;
    let diffuse = max(dot(n, l), 0.0);
    let h = normalize(l + v);
    let specular = u.outline.a * pow(max(dot(n, h), 0.0), 48.0);
    var rgb = in.colour.rgb * (0.32 + 0.78 * diffuse) + vec3<f32>(specular);
    rgb = fade(rgb, u.haze.rgb, in.veil);
    // The outline: `viewport.z` pixels wide, anti-aliased on its inner side too.
    let ring = clamp(u.viewport.z + 0.5 - inside, 0.0, 1.0);
    rgb = mix(rgb, u.outline.rgb, ring);
    let clip = u.view_proj * vec4<f32>(p, 1.0);
    var out: SphereFragment;
    out.colour = vec4<f32>(rgb * coverage, coverage);
    out.depth = clamp(clip.z / clip.w, 0.0, 1.0);
    return out;
}

// ---- lines ------------------------------------------------------------------------------------

const CAP_START: u32 = 1u;
const CAP_END: u32 = 2u;

struct LineIn {
    @location(0) p0: vec3<f32>,
    // Width in pixels (constant on screen, whatever the depth).
    @location(1) width: f32,
    @location(2) p1: vec3<f32>,
    // CAP_START | CAP_END: which ends are free (anti-aliased, square) rather than joined to
    // the next segment of a polyline (cut exactly at the end point, so joints do not overlap
    // and translucent lines show no beads).
    @location(3) caps: u32,
    @location(4) colour: vec4<f32>,
};

struct LineOut {
    @builtin(position) position: vec4<f32>,
    // Pixel coordinates along (from p0) and across the segment, linear in screen space, as
    // (local * w, w): the perspective-correct interpolation of both, divided in `fs_line`,
    // is the screen-space one (GLSL ES 3.0, WebGL2's, has no `@interpolate(linear)`).
    @location(0) local_w: vec3<f32>,
    @location(1) @interpolate(flat) length_width: vec2<f32>,
    @location(2) @interpolate(flat) caps: u32,
    @location(3) @interpolate(flat) colour: vec4<f32>,
};

fn towards_eye(p: vec3<f32>) -> vec3<f32> {
    return p + normalize(u.eye.xyz - p) * u.viewport.w;
}

fn to_pixels(clip: vec4<f32>) -> vec2<f32> {
    return (clip.xy / clip.w * vec2<f32>(0.5, -0.5) + 0.5) * u.viewport.xy;
}

// Both ends are projected, and the quad is built around the projected segment in pixels:
// half the width plus one pixel to each side, and as far past a free end. Each corner keeps
// the clip-space depth and w of its end, so depth is interpolated as for the 3D segment.
@vertex
fn vs_line(@builtin(vertex_index) vi: u32, inst: LineIn) -> LineOut {
    let corner = vec2<f32>(f32(vi & 1u), f32(vi >> 1u)) * 2.0 - 1.0;
    let c0 = u.view_proj * vec4<f32>(towards_eye(inst.p0), 1.0);
    let c1 = u.view_proj * vec4<f32>(towards_eye(inst.p1), 1.0);
    var out: LineOut;
    if c0.w <= 1e-4 || c1.w <= 1e-4 {
        // Behind the eye (the orbit camera never puts anything there): draw nothing.
        out.position = vec4<f32>(0.0, 0.0, 0.0, 1.0);
        return out;
    }
    let s0 = to_pixels(c0);
    let s1 = to_pixels(c1);
    let d = s1 - s0;
    let len = length(d);
    let dir = select(vec2<f32>(1.0, 0.0), d / len, len > 1e-4);
    let normal = vec2<f32>(-dir.y, dir.x);
    let margin = 0.5 * inst.width + 1.0;
    let at_end = corner.x > 0.0;
    let free = select((inst.caps & CAP_START) != 0u, (inst.caps & CAP_END) != 0u, at_end);
    let past = select(0.0, margin, free) * corner.x;
    let pixel = select(s0, s1, at_end) + dir * past + normal * (corner.y * margin);
    let clip = select(c0, c1, at_end);
    let ndc = (pixel / u.viewport.xy - 0.5) * vec2<f32>(2.0, -2.0);
    out.position = vec4<f32>(ndc * clip.w, clip.z, clip.w);
    let local = vec2<f32>(select(0.0, len, at_end) + past, corner.y * margin);
    out.local_w = vec3<f32>(local * clip.w, clip.w);
    out.length_width = vec2<f32>(len, inst.width);
    out.caps = inst.caps;
    out.colour = inst.colour;
    return out;
}

@fragment
fn fs_line(in: LineOut) -> @location(0) vec4<f32> {
    let local = in.local_w.xy / in.local_w.z;
    let half = 0.5 * in.length_width.y;
    var a = clamp(half + 0.5 - abs(local.y), 0.0, 1.0);
    if (in.caps & CAP_START) != 0u {
        a = a * clamp(local.x + 0.5, 0.0, 1.0);
    }
    if (in.caps & CAP_END) != 0u {
        a = a * clamp(in.length_width.x - local.x + 0.5, 0.0, 1.0);
    }
    a = a * in.colour.a;
    if a <= 0.0 {
        discard;
    }
    return vec4<f32>(in.colour.rgb * a, a);
}
