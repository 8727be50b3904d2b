//! What the views show of an [`AppState`]: the view ranges, the cylinder's camera ownership,
//! the joint view's zoom, and the [`Frame`] drawn from the state.

use super::{AppState, Tab};
use crate::render::frame::{ViewRanges, fit_y_plane};
use crate::render::{Frame, Range2};

impl AppState {
    /// The user turned or zoomed the cylinder: from now on the camera is theirs, and the
    /// scene's camera keys no longer move it.
    pub fn take_camera(&mut self) {
        self.camera_scripted = false;
    }

    /// What each view shows.
    pub fn ranges(&self) -> ViewRanges {
        self.ranges
    }

    /// Zooms the joint view by `factor` (< 1 zooms in) about the data point `centre`.
    pub fn zoom_joint_view(&mut self, factor: f64, centre: [f64; 2]) {
        if !(factor.is_finite() && factor > 0.0) {
            return;
        }
        let r = self.ranges.joint.range;
        let f = factor.clamp(0.2, 5.0);
        let zoomed = Range2::new(
            centre[0] - (centre[0] - r.x_min) * f,
            centre[0] + (r.x_max - centre[0]) * f,
            centre[1] - (centre[1] - r.y_min) * f,
            centre[1] + (r.y_max - centre[1]) * f,
        );
        if zoomed.is_valid() && zoomed.width() > 1e-3 && zoomed.width() < 1e3 {
            self.ranges.joint.range = zoomed;
            self.touch();
        }
    }

    /// Moves the joint view by `delta` (data units: what was at `p` is then at `p - delta`'s
    /// place on the screen), as two fingers moving together do.
    pub fn pan_joint_view(&mut self, delta: [f64; 2]) {
        if !(delta[0].is_finite() && delta[1].is_finite()) {
            return;
        }
        let r = self.ranges.joint.range;
        let moved = Range2::new(
            r.x_min + delta[0],
            r.x_max + delta[0],
            r.y_min + delta[1],
            r.y_max + delta[1],
        );
        let bounded = [moved.x_min, moved.x_max, moved.y_min, moved.y_max]
            .iter()
            .all(|v| v.abs() < 1e6);
        if moved.is_valid() && bounded {
            self.ranges.joint.range = moved;
            self.touch();
        }
    }

    /// The picture of this state.
    pub fn frame(&self) -> Frame {
        let mut frame = Frame::with_solutions(self.design, self.joints(), *self.solutions());
        frame.selected = self.selected;
        frame.trail = self.trail.clone();
        // While a scene plays, the trail holds the grid points passed; end it where the joints
        // are now.
        let joints = self.joints();
        if frame.trail.last() != Some(&joints) {
            frame.trail.push(joints);
        }
        frame.ranges = self.ranges;
        frame.theme = self.theme;
        frame.camera = self.camera;
        frame.caption = self.caption.clone();
        let control = self.tab == Tab::Control || self.simulation.is_some();
        if control {
            let reference = self
                .simulation
                .as_ref()
                .map(|s| s.integrator.dynamics.reference_at(s.time))
                .unwrap_or(self.reference);
            frame.reference = Some(reference);
        }
        frame.reference_path = self.reference_path.clone();
        frame.samples = self.samples().to_vec();
        frame.time = self.time();
        // Keep the y plane steady while the solutions move; grow it only when one leaves it,
        // and then to a round size, so that it (and its cached ground) changes only now and
        // then, not every frame of a motion.
        let y_fit = fit_y_plane(self.solutions(), self.design.scale());
        if y_fit.x_max > frame.ranges.y_plane.range.x_max {
            frame.ranges.y_plane.range = y_fit;
        }
        frame
    }
}
