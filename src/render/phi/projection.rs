//! The phi cylinder's geometry and camera without the GPU: where a complex angle lies on the
//! cylinder ([`height_of`], [`point_on_cylinder`]), the panel's scene rectangle, and the
//! [`Projection`] of one picture, with which the view draws and the window hit-tests clicks
//! ([`project_solution`]).

use std::f32::consts::TAU;

use glam::{Mat4, Vec3, Vec4Swizzles};

use super::super::frame::CylinderCamera;
use super::super::layout::Rect;
use crate::model::Solution;

/// Radius of the cylinder, world units.
pub const RADIUS: f32 = 1.0;
/// Half the cylinder's height, world units: the rims, `Im(phi) = ±infinity`, are at `±HALF_HEIGHT`.
pub const HALF_HEIGHT: f32 = 0.9;
/// The scale `s` of the height map [`height_of`], radians: `Im(phi) = ±s` is drawn at half the
/// half-height.
pub const IM_SCALE: f64 = 1.0;
/// Radius of a solution's sphere, world units.
pub const SPHERE_RADIUS: f32 = 0.1;

/// Distance from the camera to the cylinder's centre, in radii: far enough for a mild
/// perspective that still says which side is near.
pub(super) const EYE_DISTANCE: f32 = 5.5;
/// Tick labels sit about this far from the axis (radii); the fit leaves room for them.
pub(super) const LABEL_RADIUS: f32 = 1.2;

/// The height at which `Im(phi) = im` is drawn: `(2/pi) atan(im / IM_SCALE)` times
/// [`HALF_HEIGHT`]. Odd, increasing, 0 at 0, `±HALF_HEIGHT/2` at `±IM_SCALE`, tending to
/// `±HALF_HEIGHT` (the rims) as `im` tends to `±infinity`, so every complex angle fits.
pub fn height_of(im: f64) -> f32 {
    (std::f64::consts::FRAC_2_PI * (im / IM_SCALE).atan()) as f32 * HALF_HEIGHT
}

/// The world point of the complex angle `re + j im`: angle `re` around the axis (`+y`),
/// [`height_of`]`(im)` up. Angles grow counter-clockwise seen from above.
pub fn point_on_cylinder(re: f64, im: f64) -> Vec3 {
    let re = re as f32;
    Vec3::new(RADIUS * re.cos(), height_of(im), -RADIUS * re.sin())
}

/// Where a solution's sphere is centred, or `None` if `Re(phi)` is not finite or `Im(phi)` is
/// NaN (an infinite `Im(phi)` sits on a rim).
pub fn solution_centre(solution: &Solution) -> Option<Vec3> {
    let phi = solution.phi;
    (phi.re.is_finite() && !phi.im.is_nan()).then(|| point_on_cylinder(phi.re, phi.im))
}

/// The rectangle of a phi panel the 3D scene is drawn into: below the title, above the note,
/// right of room for the `Im(phi)` ruler's labels.
pub fn scene_rect(panel: Rect, ppp: f32) -> Rect {
    panel
        .inset(RULER_ROOM * ppp, 44.0 * ppp, 12.0 * ppp, 38.0 * ppp)
        .snapped()
}

/// Points left of the scene kept free for the ruler's labels.
pub(super) const RULER_ROOM: f32 = 56.0;

/// The camera of one picture: glam matrices from a [`CylinderCamera`] and the scene rectangle
/// they map onto. Pure CPU; the GPU draws with the same matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection {
    view: Mat4,
    pub(super) view_proj: Mat4,
    eye: Vec3,
    pub(super) up: Vec3,
    /// Tangent of half the vertical field of view.
    pub(super) tan_half: f32,
    viewport: Rect,
}

impl Projection {
    /// The camera `camera` (sanitised: never fails) looking at the cylinder's centre, its field
    /// of view fitted so that the cylinder, its spheres and its labels fill `viewport` at zoom 1
    /// whatever the orbit.
    pub fn new(camera: &CylinderCamera, viewport: Rect) -> Projection {
        let c = camera.sanitized();
        let (sy, cy) = c.yaw.sin_cos();
        let (sp, cp) = c.pitch.sin_cos();
        // Above the real circle's point at angle `yaw`, in the direction of point_on_cylinder.
        let eye = EYE_DISTANCE * Vec3::new(cp * cy, sp, -cp * sy);
        let view = Mat4::look_at_rh(eye, Vec3::ZERO, Vec3::Y);
        let aspect = if viewport.w > 0.0 && viewport.h > 0.0 {
            viewport.w / viewport.h
        } else {
            1.0
        };
        // Fit: with a field of view of 90 degrees a view-space point (x, y, z) lands at
        // (x / aspect, y) / -z in normalised coordinates; narrowing the field by a factor
        // scales those by it, and shifting the picture adds a constant. So take the box of
        // the points around everything drawn (the tube with spheres on its rims, the ring of
        // angle labels) at 90 degrees, then the field that makes the box fill 96 % of the
        // viewport (divided by the zoom) and the shift that centres it. Seen from above the
        // near bottom rim is lower than the far top rim is high: centring the box, not the
        // cylinder's centre, uses the room.
        let (mut lo, mut hi) = (
            glam::Vec2::splat(f32::INFINITY),
            glam::Vec2::splat(-f32::INFINITY),
        );
        let mut reach = |p: Vec3| {
            let p = view.transform_point3(p);
            let q = glam::Vec2::new(p.x / aspect, p.y) / (-p.z).max(1e-3);
            lo = lo.min(q);
            hi = hi.max(q);
        };
        let (tube, top, labels) = (
            RADIUS + SPHERE_RADIUS,
            HALF_HEIGHT + SPHERE_RADIUS,
            LABEL_RADIUS + 0.1,
        );
        for k in 0..64 {
            let (s, c) = (TAU * k as f32 / 64.0).sin_cos();
            reach(Vec3::new(tube * c, top, tube * s));
            reach(Vec3::new(tube * c, -top, tube * s));
            reach(Vec3::new(labels * c, 0.0, labels * s));
        }
        let half = (0.5 * (hi - lo)).max_element().max(1e-3);
        let tan_half = half / 0.96 / c.zoom;
        let centre = 0.5 * (lo + hi) / tan_half;
        let near = EYE_DISTANCE - 2.5;
        let far = EYE_DISTANCE + 2.5;
        let proj = Mat4::from_translation(Vec3::new(-centre.x, -centre.y, 0.0))
            * Mat4::perspective_rh(2.0 * tan_half.atan(), aspect, near, far);
        // The camera's up: the world's up made perpendicular to the line of sight.
        let forward = -eye.normalize();
        let up = forward.cross(Vec3::Y).cross(forward).normalize();
        Projection {
            view,
            view_proj: proj * view,
            eye,
            up,
            tan_half,
            viewport,
        }
    }

    /// The camera's position.
    pub fn eye(&self) -> Vec3 {
        self.eye
    }

    /// The rectangle the scene is mapped onto.
    pub fn viewport(&self) -> Rect {
        self.viewport
    }

    /// Pixel position (target pixels, `y` down) of the world point `p`, or `None` if it is
    /// not finite, behind the camera, or the viewport is empty. Points outside the viewport
    /// are returned too (the caller decides).
    pub fn to_screen(&self, p: Vec3) -> Option<[f32; 2]> {
        if !(p.is_finite() && self.viewport.w > 0.0 && self.viewport.h > 0.0) {
            return None;
        }
        let clip = self.view_proj * p.extend(1.0);
        if clip.w <= 1e-4 {
            return None;
        }
        let ndc = clip.xy() / clip.w;
        let v = self.viewport;
        let px = [
            v.x + (0.5 + 0.5 * ndc.x) * v.w,
            v.y + (0.5 - 0.5 * ndc.y) * v.h,
        ];
        px.iter().all(|c| c.is_finite()).then_some(px)
    }

    /// How many pixels one world unit spans at the depth of `p` (across the line of sight).
    pub fn pixels_per_unit(&self, p: Vec3) -> f32 {
        let depth = -self.view.transform_point3(p).z;
        0.5 * self.viewport.h / (self.tan_half * depth.max(1e-3))
    }

    /// Whether the world point `p` of the tube (or just outside it) is on its half that faces
    /// the camera.
    pub fn faces_camera(&self, p: Vec3) -> bool {
        let outward = Vec3::new(p.x, 0.0, p.z);
        outward.length_squared() < 1e-12 || outward.dot(self.eye - p) > 0.0
    }

    /// The angle of the point where the tube's outline (the tangent from the eye) is leftmost
    /// on screen: the ruler reads heights off it.
    pub(super) fn left_outline_angle(&self) -> f32 {
        let eye_xz = Vec3::new(self.eye.x, 0.0, self.eye.z);
        let yaw = (-eye_xz.z).atan2(eye_xz.x);
        // The tangent from a point at horizontal distance d to a circle of radius r touches it
        // acos(r / d) away from the point's own direction.
        let spread = (RADIUS / eye_xz.length().max(1e-6)).min(1.0).acos();
        let screen_x = |a: f32| {
            self.to_screen(Vec3::new(RADIUS * a.cos(), 0.0, -RADIUS * a.sin()))
                .map_or(f32::INFINITY, |p| p[0])
        };
        let (a, b) = (yaw + spread, yaw - spread);
        if screen_x(a) <= screen_x(b) { a } else { b }
    }
}

/// Screen position (target pixels) of the centre of `solution`'s sphere in a phi view whose
/// scene is drawn into `viewport` (the panel's [`scene_rect`]) with `camera`; `None` if the
/// solution is not finite or falls outside the viewport. For hit-testing clicks.
pub fn project_solution(
    camera: &CylinderCamera,
    viewport: Rect,
    solution: &Solution,
) -> Option<[f32; 2]> {
    let projection = Projection::new(camera, viewport);
    let p = projection.to_screen(solution_centre(solution)?)?;
    viewport.contains(p).then_some(p)
}
