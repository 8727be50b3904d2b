//! Scenes in and out: loading, opening and saving a scene, its saved `[view]`, and its script (captions and camera keys) applied at a time.

use super::*;

impl AppState {
    /// Loads a scene (a preset or a file): its design, start and reference. A scene with
    /// dynamics parameters starts paused in the Control tab when it is a dynamic one.
    pub fn load_scene(&mut self, scene: &Scene) -> Result<(), crate::scene::SceneError> {
        let start = scene.start_state()?;
        self.checkpoint();
        self.stop_motion();
        self.design = scene.design;
        self.params = scene.dynamics;
        let (l1, l2) = ik::inverse(&self.design, start.y, start.phi);
        self.tracker = Tracker::new(self.design, l1, l2);
        self.selected = assembly::nearest(self.tracker.solutions(), start.y, start.phi);
        self.ranges = ViewRanges::for_design(&self.design, self.tracker.solutions());
        self.ranges.joint.range = containing(self.ranges.joint.range, &scene.path());
        self.trail = vec![[l1, l2]];
        self.reference_path = scene.path();
        self.reference = self.reference_path.first().copied().unwrap_or([l1, l2]);
        self.scene_reference = Some(scene.reference.clone());
        self.scene_name = Some(scene.name.clone());
        self.animation = Some(scene.animation.clone());
        self.camera_scripted = !scene.animation.camera.is_empty();
        self.scene_duration = Some(scene.duration);
        self.scene_description = Some(scene.description.clone());
        self.caption = None;
        self.apply_view(&scene.animation.view);
        if let Some(theme) = scene.animation.theme.as_deref().and_then(Theme::from_name) {
            self.theme = theme;
        }
        self.apply_script(0.0);
        self.touch();
        Ok(())
    }

    /// What a scene's `[view]` table says about the joint view, the shown solution and the
    /// panels (the tab is the opener's: [`AppState::open_scene`]).
    pub(super) fn apply_view(&mut self, view: &SavedView) {
        let range = |r: Option<[f64; 4]>| {
            r.map(|[a, b, c, d]| Range2::new(a, b, c, d))
                .filter(|r| r.is_valid())
        };
        if let Some(r) = range(view.joint_range) {
            self.ranges.joint.range = r;
        }
        if let Some(r) = range(view.y_range) {
            self.ranges.y_plane.range = r;
        }
        if let Some(r) = range(view.robot_range) {
            self.ranges.robot = r;
        }
        if let Some(n) = view.numbering
            && let Some(t) = self.tracker.reordered(n.map(|k| k.wrapping_sub(1)))
        {
            // The solution shown keeps its place under its new number.
            let canonical = self.selected;
            self.selected = n.iter().position(|&k| k == canonical + 1).unwrap_or(0);
            self.tracker = t;
        }
        if let Some(k) = view.shown
            && (1..=6).contains(&k)
        {
            self.selected = k - 1;
        }
        if let Some(on) = view.plots {
            self.show_plots = on;
        }
        if let Some(on) = view.design_map {
            self.show_design_map = on;
        }
    }

    /// The current state as a scene (Ctrl S): the design, the dynamics, the shown assembly mode
    /// at the current joints (with its velocities while a simulation is under way), the PD
    /// reference or the loaded scene's path, and the view (joint range, shown solution, tab,
    /// time plots, design map, theme, cylinder camera). `rprpr window FILE` reopens it as it
    /// was; `Err` says why a state cannot be saved.
    pub fn to_scene(&self) -> Result<Scene, String> {
        let shown = self.solutions()[self.selected];
        let start = match (&self.simulation, shown.real) {
            (Some(sim), true) => Start::Pose(sim.pose),
            (None, true) => Start::Pose(State {
                y: shown.y.re,
                phi: shown.phi.re,
                y_dot: 0.0,
                phi_dot: 0.0,
            }),
            (_, false) if self.real_count() > 0 => {
                let [l1, l2] = self.joints();
                Start::Joints { l1, l2, mode: 1 }
            }
            (_, false) => {
                return Err(
                    "there is no real assembly mode at these joints (outside R4), so no scene can start here: move the joints inside R4 and save again".into(),
                );
            }
        };
        // The reopened scene solves afresh at its start's joints: number the shown solution as
        // that solver does (tracking may have permuted this session's numbering).
        let [l1, l2] = match start {
            Start::Pose(p) => {
                let (l1, l2) = ik::inverse(&self.design, p.y, p.phi);
                [l1, l2]
            }
            Start::Joints { l1, l2, .. } => [l1, l2],
        };
        let fresh = Tracker::new(self.design, l1, l2);
        let nearest_fresh = |s: &crate::model::Solution| {
            (0..6)
                .min_by(|&i, &j| {
                    let d = |k: usize| {
                        let f = fresh.solutions()[k];
                        (f.y - s.y).norm() + (f.phi - s.phi).norm()
                    };
                    d(i).total_cmp(&d(j))
                })
                .unwrap_or(0)
        };
        // This session's numbering in terms of the solver's (when it is one to one: two
        // solutions that coincide, on the singularity curve, cannot be told apart).
        let numbering = self.solutions().each_ref().map(nearest_fresh);
        let one_to_one = (0..6).all(|k| numbering.contains(&k));
        let (numbering, shown_index) = if one_to_one {
            (Some(numbering.map(|k| k + 1)), self.selected)
        } else {
            (None, nearest_fresh(&shown))
        };
        let reference = self
            .dynamics_reference()
            .map_err(|e| format!("the PD reference cannot be saved: {e}"))?;
        let mut animation = self
            .animation
            .clone()
            .unwrap_or_else(|| Animation::plain(Motion::Dynamics));
        if animation.motion == Motion::Path && reference.keyframes().len() < 2 {
            animation.motion = Motion::Dynamics;
        }
        animation.theme = Some(self.theme.name().to_string());
        if !self.camera_scripted {
            let c = self.camera;
            animation.camera = vec![CameraKey {
                t: 0.0,
                yaw: f64::from(c.yaw),
                pitch: f64::from(c.pitch),
                zoom: f64::from(c.zoom),
            }];
        }
        let corners = |r: Range2| Some([r.x_min, r.x_max, r.y_min, r.y_max]);
        animation.view = SavedView {
            shown: Some(shown_index + 1),
            joint_range: corners(self.ranges.joint.range),
            y_range: corners(self.ranges.y_plane.range),
            robot_range: corners(self.ranges.robot),
            numbering,
            tab: Some(self.tab.name().to_string()),
            plots: Some(self.show_plots),
            design_map: Some(self.show_design_map),
        };
        Ok(Scene {
            name: self
                .scene_name
                .clone()
                .unwrap_or_else(|| "rprpr-scene".to_string()),
            description: self.scene_description.clone().unwrap_or_default(),
            design: self.design,
            dynamics: self.params,
            start,
            reference,
            duration: self.scene_duration.unwrap_or(5.0),
            sample_interval: SAMPLE_INTERVAL,
            animation,
        })
    }

    /// Opens a scene as the Presets menu and `rprpr window --preset` do: loads it, captions the
    /// views with the first part of its description, and shows the Control tab for the scene
    /// that is about dynamics (the singular transition), the Kinematics tab otherwise.
    pub fn open_scene(&mut self, scene: &Scene) -> Result<(), crate::scene::SceneError> {
        self.load_scene(scene)?;
        self.tab = match scene.animation.motion {
            Motion::Dynamics => Tab::Control,
            Motion::Path => Tab::Kinematics,
        };
        if let Some(tab) = scene.animation.view.tab.as_deref().and_then(Tab::from_name) {
            self.tab = tab;
        }
        if scene.animation.captions.is_empty() {
            let caption = scene.description.split(':').next().unwrap_or(&scene.name);
            self.caption = Some(if caption.is_empty() {
                scene.name.clone()
            } else {
                caption.to_string()
            });
        }
        Ok(())
    }

    /// The state at the start of `scene` in `theme`, opened as [`AppState::open_scene`] does and
    /// its motion started: what `rprpr record` records and `rprpr render --time` advances.
    pub fn at_scene_start(
        scene: &Scene,
        theme: Theme,
    ) -> Result<AppState, crate::scene::SceneError> {
        let mut state = AppState::new(scene.design);
        state.open_scene(scene)?;
        state.theme = theme;
        state.start_scene();
        Ok(state)
    }

    /// Starts the loaded scene's motion from its beginning, as its `[animation] motion` says:
    /// the joints follow the path, or the dynamics run. Returns whether anything started.
    pub fn start_scene(&mut self) -> bool {
        match self.animation.as_ref().map(|a| a.motion) {
            Some(Motion::Path) => self.play_path(),
            Some(Motion::Dynamics) => self.run(),
            None => {}
        }
        self.is_animating()
    }

    /// Sets the scripted caption and camera for scene time `t`.
    pub(super) fn apply_script(&mut self, t: f64) {
        let Some(a) = &self.animation else {
            return;
        };
        if !a.captions.is_empty() {
            // Past the scene's end (the window's dynamics run on, a path rests at its end) the
            // captions hold as they were at the end, instead of leaving the strip empty.
            let t = self.scene_duration.map_or(t, |end| t.min(end));
            self.caption = a.caption_at(t);
        }
        if !self.camera_scripted {
            return;
        }
        if let Some([yaw, pitch, zoom]) = a.camera_at(t) {
            self.camera = CylinderCamera {
                yaw: yaw as f32,
                pitch: pitch as f32,
                zoom: zoom as f32,
            };
        }
    }
}
