//! The phi cylinder's scene on the CPU: its colours for a theme and this frame's spheres and
//! lines (world space), the far half's lines first.

use super::*;

/// The colours of the scene for one theme.
pub(super) struct SceneColours {
    pub(super) wall: Rgba,
    pub(super) wall_alpha: f32,
    pub(super) wall_grazing: f32,
    pub(super) circle: Rgba,
    pub(super) faint: Rgba,
    pub(super) rim: Rgba,
    pub(super) outline: Rgba,
    pub(super) specular: f32,
    /// How far spheres on the far half fade towards the background, and at most how much
    /// further for the near wall in front of them.
    pub(super) haze: f32,
    pub(super) haze_wall: f32,
}

impl SceneColours {
    pub(super) fn of(p: &Palette) -> SceneColours {
        let dark = p.background.r < 0.5;
        if dark {
            SceneColours {
                wall: Rgba::hex(0x8DB8E8).linear(),
                wall_alpha: 0.06,
                wall_grazing: 0.36,
                circle: p.text,
                faint: p.axis.with_alpha(0.30),
                rim: p.axis.with_alpha(0.55),
                outline: p.background,
                specular: 0.55,
                haze: 0.22,
                haze_wall: 0.15,
            }
        } else {
            SceneColours {
                wall: Rgba::hex(0x2A5A94).linear(),
                wall_alpha: 0.07,
                wall_grazing: 0.5,
                circle: p.text,
                faint: p.axis.with_alpha(0.32),
                rim: p.axis.with_alpha(0.55),
                outline: Rgba::hex(0x1D232B).linear(),
                specular: 0.45,
                haze: 0.12,
                haze_wall: 0.1,
            }
        }
    }
}

/// Collects the scene's lines on the CPU (world space).
pub(super) struct LineBuilder<'a> {
    pub(super) out: &'a mut Vec<LineInstance>,
    /// Segments of each circle (a multiple of 8, so that the ticks at multiples of pi/4 meet
    /// vertices).
    pub(super) segments: u32,
}

/// How many segments the tube's circles need under `projection` ([`MAX_SAGITTA_PX`]): from the
/// largest radius, in pixels, that the rims and the real circle are drawn with (half the
/// distance between the images of opposite points).
pub(super) fn circle_segments(projection: &Projection) -> u32 {
    let mut radius_px = 0.0f32;
    for height in [-HALF_HEIGHT, 0.0, HALF_HEIGHT] {
        for k in 0..8 {
            let a = FRAC_PI_4 * k as f32 * 0.5;
            let (s, c) = a.sin_cos();
            let p = Vec3::new(RADIUS * c, height, -RADIUS * s);
            let q = Vec3::new(-RADIUS * c, height, RADIUS * s);
            if let (Some(p), Some(q)) = (projection.to_screen(p), projection.to_screen(q)) {
                radius_px = radius_px.max(0.5 * (p[0] - q[0]).hypot(p[1] - q[1]));
            }
        }
    }
    // A chord of angle 2 pi / n strays by r (1 - cos(pi / n)) from the circle.
    let cosine = 1.0 - MAX_SAGITTA_PX / radius_px.max(1.0);
    let needed = if cosine > 0.0 {
        (std::f32::consts::PI / cosine.acos()).ceil() as u32
    } else {
        MIN_SEGMENTS
    };
    needed
        .div_ceil(8)
        .saturating_mul(8)
        .clamp(MIN_SEGMENTS, MAX_SEGMENTS)
}

impl LineBuilder<'_> {
    fn segment(&mut self, a: Vec3, b: Vec3, width: f32, colour: Rgba, caps: u32) {
        self.out.push(LineInstance {
            p0: a.to_array(),
            width,
            p1: b.to_array(),
            caps,
            colour: colour.to_array(),
        });
    }

    /// The horizontal circle of `radius` at `height`, as joined segments.
    fn circle(&mut self, height: f32, radius: f32, width: f32, colour: Rgba) {
        let n = self.segments;
        let at = |k: u32| {
            let a = TAU * k as f32 / n as f32;
            Vec3::new(radius * a.cos(), height, -radius * a.sin())
        };
        for k in 0..n {
            self.segment(at(k), at(k + 1), width, colour, 0);
        }
    }
}

impl PhiView {
    /// This frame's spheres and lines (CPU lists), lines on the far half first.
    pub(super) fn build_scene(
        &mut self,
        frame: &Frame,
        projection: &Projection,
        colours: &SceneColours,
        p: &Palette,
        ppp: f32,
    ) {
        self.sphere_list.clear();
        for (i, s) in frame.solutions.iter().enumerate() {
            if let Some(c) = solution_centre(s) {
                self.sphere_list.push(SphereInstance {
                    centre: c.to_array(),
                    radius: SPHERE_RADIUS,
                    colour: p.solutions[i].to_array(),
                });
            }
        }

        self.line_list.clear();
        let mut lines = LineBuilder {
            out: &mut self.line_list,
            segments: circle_segments(projection),
        };
        for v in HEIGHT_LINES {
            lines.circle(height_of(v), RADIUS, 1.2 * ppp, colours.faint);
        }
        for h in [-HALF_HEIGHT, HALF_HEIGHT] {
            lines.circle(h, RADIUS, 1.5 * ppp, colours.rim);
        }
        // Meridians at the labelled angles: they make the tube read as a tube.
        for k in 0..4 {
            let a = FRAC_PI_2 * k as f32;
            let (s, c) = a.sin_cos();
            lines.segment(
                Vec3::new(RADIUS * c, -HALF_HEIGHT, -RADIUS * s),
                Vec3::new(RADIUS * c, HALF_HEIGHT, -RADIUS * s),
                1.2 * ppp,
                colours.faint,
                CAP_START | CAP_END,
            );
        }
        // The real circle, strong, and its ticks pointing outwards: long ones at multiples of
        // pi/2, short ones between.
        lines.circle(0.0, RADIUS, 3.0 * ppp, colours.circle);
        for k in 0..8 {
            let a = FRAC_PI_4 * k as f32;
            let major = k % 2 == 0;
            let (s, c) = a.sin_cos();
            let dir = Vec3::new(c, 0.0, -s);
            let length = if major { MAJOR_TICK } else { 0.6 * MAJOR_TICK };
            lines.segment(
                dir * RADIUS,
                dir * (RADIUS + length),
                if major { 2.5 } else { 2.0 } * ppp,
                colours.circle,
                CAP_START | CAP_END,
            );
        }
        // Far half first: drawn before the near wall, which then veils it.
        let facing = |l: &LineInstance| {
            let mid = 0.5 * (Vec3::from(l.p0) + Vec3::from(l.p1));
            projection.faces_camera(mid)
        };
        self.line_list.sort_by_key(facing);
        self.back_lines = self.line_list.iter().filter(|l| !facing(l)).count() as u32;
    }
}
