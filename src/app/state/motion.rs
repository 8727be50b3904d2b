//! The motion clock: playing a scene's path and running the dynamics, both stepped on the fixed `SAMPLE_INTERVAL` grid so that the state at a time does not depend on how it was reached (see `Simulation`).

use super::*;

impl AppState {
    /// Plays the loaded scene's joint path kinematically (the joints follow it in time).
    pub fn play_path(&mut self) {
        let Some(reference) = self.scene_reference.clone() else {
            return;
        };
        let Some([l1, l2]) = reference.at(0.0) else {
            return;
        };
        let last = reference.keyframes().last().map(|k| k.t).unwrap_or(0.0);
        let duration = self.scene_duration.unwrap_or(last).max(last);
        self.running = false;
        self.simulation = None;
        // From wherever the joints are, to the path's start, tracked.
        self.tracker.move_to(l1, l2);
        self.push_trail([l1, l2]);
        self.playback = Some(Playback {
            reference,
            time: 0.0,
            duration,
            base: self.tracker.clone(),
            grid: 0,
        });
        self.apply_script(0.0);
        self.touch();
    }

    /// Starts or resumes the dynamics (Run).
    pub fn run(&mut self) {
        self.run_dynamics();
    }

    pub(super) fn run_dynamics(&mut self) {
        if self.simulation.is_none() && !self.start_simulation() {
            return;
        }
        self.playback = None;
        self.running = true;
        self.touch();
    }

    /// Pauses the dynamics.
    pub fn pause(&mut self) {
        self.running = false;
        self.touch();
    }

    /// Advances the dynamics, or the kinematic playback, by one 1/60 s frame while paused.
    pub fn step(&mut self) {
        if self.playback.is_none() && self.simulation.is_none() && !self.start_simulation() {
            return;
        }
        self.running = false;
        let t = self.scene_time().unwrap_or(0.0);
        self.advance_to(t + 1.0 / 60.0);
    }

    /// Back to where the simulation (or playback) started, paused.
    pub fn reset(&mut self) {
        if let Some(sim) = self.simulation.take() {
            let start = sim.start;
            let (l1, l2) = ik::inverse(&self.design, start.y, start.phi);
            self.tracker = Tracker::new(self.design, l1, l2);
            self.selected = assembly::nearest(self.tracker.solutions(), start.y, start.phi);
            self.trail = vec![[l1, l2]];
        }
        if let Some(p) = self.playback.take()
            && let Some([l1, l2]) = p.reference.at(0.0)
        {
            self.tracker = Tracker::new(self.design, l1, l2);
            self.trail = vec![[l1, l2]];
        }
        self.running = false;
        self.touch();
    }

    /// What the PD controller follows: the loaded scene's reference path, or the reference
    /// point set by a click (as one keyframe).
    pub(super) fn dynamics_reference(
        &self,
    ) -> Result<Reference, crate::model::dynamics::ReferenceError> {
        match &self.scene_reference {
            Some(r) if !r.keyframes().is_empty() => Ok(r.clone()),
            _ => Reference::new(vec![Keyframe {
                t: 0.0,
                l1: self.reference[0],
                l2: self.reference[1],
            }]),
        }
    }

    pub(super) fn start_simulation(&mut self) -> bool {
        let s = self.solutions()[self.selected];
        if !s.real {
            return false;
        }
        let start = State {
            y: s.y.re,
            phi: s.phi.re,
            y_dot: 0.0,
            phi_dot: 0.0,
        };
        let reference = self.dynamics_reference().unwrap_or_default();
        let dynamics = Dynamics::new(self.design, self.params, reference, &start);
        let integrator = Integrator::new(dynamics, start);
        let first = integrator.sample();
        self.simulation = Some(Simulation {
            integrator,
            grid: 0,
            samples: vec![first],
            start,
            time: 0.0,
            pose: start,
            base: self.tracker.clone(),
        });
        self.apply_script(0.0);
        true
    }

    /// Advances whatever is animating by `dt` seconds of wall-clock time (the window calls this
    /// once per frame). Returns whether anything changed.
    pub fn tick(&mut self, dt: f64) -> bool {
        if !(dt.is_finite() && dt > 0.0) {
            return false;
        }
        if self.running || self.playback.is_some() {
            let t = self.scene_time().unwrap_or(0.0);
            self.advance_to(t + dt.min(MAX_FRAME_STEP));
            return true;
        }
        false
    }

    /// Advances the playing scene, or the simulation, to time `t` (s, from its start; earlier
    /// times are ignored). The result depends only on `t`, not on the steps taken to reach it
    /// (see [`Simulation`]): this is how a recording's frame N and `rprpr render --time` agree.
    pub fn advance_to(&mut self, t: f64) {
        if !t.is_finite() {
            return;
        }
        // Both motions move a base tracker through grid points only, and the trail gets those
        // points only; the joints shown at `t` come from a copy moved on from there (the frame
        // adds them to the trail). So nothing here depends on how `t` was reached.
        let mut grid_points = Vec::new();
        if let Some(p) = &mut self.playback {
            let t = t.clamp(p.time, p.duration);
            p.time = t;
            let target = grid_index(t);
            while p.grid < target {
                p.grid += 1;
                if let Some([l1, l2]) = p.reference.at(grid_time(p.grid)) {
                    p.base.move_to(l1, l2);
                    grid_points.push([l1, l2]);
                }
            }
            let mut shown = p.base.clone();
            if let Some([l1, l2]) = p.reference.at(t) {
                shown.move_to(l1, l2);
            }
            if t >= p.duration {
                self.playback = None;
            }
            self.tracker = shown;
        } else if let Some(sim) = &mut self.simulation {
            if t <= sim.time {
                return;
            }
            sim.integrator.dynamics.params = self.params;
            // The integrator steps along the sample grid, recording a sample at each point.
            let target = grid_index(t);
            while sim.grid < target {
                sim.grid += 1;
                sim.integrator.advance_to(grid_time(sim.grid));
                let sample = sim.integrator.sample();
                sim.base.move_to(sample.l1, sample.l2);
                grid_points.push([sample.l1, sample.l2]);
                sim.samples.push(sample);
            }
            if sim.samples.len() > MAX_SAMPLES {
                sim.samples.drain(..MAX_SAMPLES / 10);
            }
            if let Some(e) = sim.integrator.failure()
                && self.running
            {
                // Stiff or diverged: the motion stops where it was, and the status line of the
                // controls says why (`dynamics_failure`).
                self.running = false;
                self.recording.message = Some(format!("the simulation stopped: {e}"));
            }
            let mut shown = sim.integrator.clone();
            shown.advance_to(t);
            let pose = shown.state();
            sim.time = t;
            sim.pose = pose;
            let (l1, l2) = ik::inverse(&self.design, pose.y, pose.phi);
            let mut tracker = sim.base.clone();
            tracker.move_to(l1, l2);
            // Through a singularity the tracker's continuation is arbitrary; the robot's own
            // pose says which solution it is in.
            self.selected = assembly::nearest(tracker.solutions(), pose.y, pose.phi);
            self.tracker = tracker;
        } else {
            return;
        }
        for point in grid_points {
            self.push_trail(point);
        }
        self.apply_script(t);
        self.touch();
    }
}
