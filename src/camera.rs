//! The phi cylinder's orbit camera: plain data, shared by the scenes (a saved `[view]`, the
//! scripted turns of an animation), the application's state and the renderer, which all import
//! it from here so that none of them imports another for it.

/// The orbit camera of the phi cylinder view (see `render::phi`): it circles the cylinder's
/// axis, always looking at its centre, at a fixed distance; `zoom` narrows the field of view.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CylinderCamera {
    /// Azimuth, radians, measured like `Re(phi)`: the camera looks at the axis from the side of
    /// the real circle's point at this angle, which is then nearest the viewer, at the centre
    /// of the picture. Larger angles lie to the right of it.
    pub yaw: f32,
    /// Elevation above the plane of the real circle, radians (positive: seen from above);
    /// drawn clamped to `±`[`CylinderCamera::PITCH_LIMIT`].
    pub pitch: f32,
    /// Magnification, 1 = the cylinder and its labels fit the panel; drawn clamped to
    /// [`CylinderCamera::ZOOM_MIN`]`..=`[`CylinderCamera::ZOOM_MAX`].
    pub zoom: f32,
}

impl Default for CylinderCamera {
    /// Slightly from above (like the paper's Fig. 4a), turned so that `phi = 0` is in front
    /// on the right, `phi = pi` behind on the left and `±pi/2` near the sides: the angles where
    /// solutions gather (0 and pi, where the two always-complex ones often sit) then do not
    /// hide one another.
    fn default() -> Self {
        CylinderCamera {
            yaw: -0.6,
            pitch: 0.35,
            zoom: 1.0,
        }
    }
}

impl CylinderCamera {
    /// The steepest elevation drawn (about 83 degrees): straight down the axis the orbit has
    /// no up direction.
    pub const PITCH_LIMIT: f32 = 1.45;
    /// The smallest magnification.
    pub const ZOOM_MIN: f32 = 0.25;
    /// The largest magnification.
    pub const ZOOM_MAX: f32 = 8.0;

    /// Turns the camera about the axis by `dyaw` and up by `dpitch` (radians), keeping the
    /// yaw in `(-pi, pi]` and the pitch within the limit. Non-finite steps are ignored.
    pub fn orbit(&mut self, dyaw: f32, dpitch: f32) {
        use std::f32::consts::{PI, TAU};
        let c = self.sanitized();
        let dyaw = if dyaw.is_finite() { dyaw } else { 0.0 };
        let dpitch = if dpitch.is_finite() { dpitch } else { 0.0 };
        let mut yaw = (c.yaw + dyaw).rem_euclid(TAU);
        if yaw > PI {
            yaw -= TAU;
        }
        self.yaw = yaw;
        self.pitch = (c.pitch + dpitch).clamp(-Self::PITCH_LIMIT, Self::PITCH_LIMIT);
        self.zoom = c.zoom;
    }

    /// Multiplies the magnification by `factor` (a mouse-wheel step, say), within the limits.
    /// Non-finite or non-positive factors are ignored.
    pub fn zoom_by(&mut self, factor: f32) {
        let c = self.sanitized();
        let factor = if factor.is_finite() && factor > 0.0 {
            factor
        } else {
            1.0
        };
        *self = CylinderCamera {
            zoom: (c.zoom * factor).clamp(Self::ZOOM_MIN, Self::ZOOM_MAX),
            ..c
        };
    }

    /// The camera as drawn: non-finite values replaced by the default's, pitch and zoom
    /// clamped to their limits.
    pub fn sanitized(self) -> CylinderCamera {
        let d = CylinderCamera::default();
        let or = |v: f32, default: f32| if v.is_finite() { v } else { default };
        CylinderCamera {
            yaw: or(self.yaw, d.yaw),
            pitch: or(self.pitch, d.pitch).clamp(-Self::PITCH_LIMIT, Self::PITCH_LIMIT),
            zoom: or(self.zoom, d.zoom).clamp(Self::ZOOM_MIN, Self::ZOOM_MAX),
        }
    }
}
