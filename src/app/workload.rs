//! The window's typical states as repeatable workloads, for measuring frame times
//! (`rprpr render --panel all --frames N --state NAME`, `scripts/gpu-check`): each state is
//! entered once and then advanced one 1/60 s window frame at a time, exactly as the window
//! would change between two of its frames.

use super::state::{AppState, Tab};
use crate::model::Design;

/// A state of the window whose frames are timed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WindowState {
    /// Nothing changes between frames (a redraw for a hover or an expose).
    Idle,
    /// The joint point is dragged round a small circle (tracked solutions, trail).
    JointDrag,
    /// The PD dynamics run in the Control tab.
    Dynamics,
    /// The dynamics run with the time plots shown.
    Plots,
    /// The phi cylinder is orbited.
    Orbit,
    /// The design changes every frame, so every per-pixel field is redrawn.
    Design,
}

/// One window frame, s (the window's display rate).
pub const FRAME: f64 = 1.0 / 60.0;

impl WindowState {
    /// Every state, in the order they are reported.
    pub const ALL: [WindowState; 6] = [
        WindowState::Idle,
        WindowState::JointDrag,
        WindowState::Dynamics,
        WindowState::Plots,
        WindowState::Orbit,
        WindowState::Design,
    ];

    /// The name on the command line and in the JSON.
    pub fn name(self) -> &'static str {
        match self {
            WindowState::Idle => "idle",
            WindowState::JointDrag => "joint-drag",
            WindowState::Dynamics => "dynamics",
            WindowState::Plots => "plots",
            WindowState::Orbit => "orbit",
            WindowState::Design => "design",
        }
    }

    /// Puts `state` into this window state (before the first timed frame).
    pub fn enter(self, state: &mut AppState) {
        match self {
            WindowState::Dynamics | WindowState::Plots => {
                state.tab = Tab::Control;
                state.show_plots = self == WindowState::Plots;
                state.run();
            }
            WindowState::Orbit => state.take_camera(),
            WindowState::Idle | WindowState::JointDrag | WindowState::Design => {}
        }
        state.mark_changed();
    }

    /// Advances `state` by window frame `k` of this workload, starting from `start`, the state
    /// as it was entered.
    pub fn step(self, state: &mut AppState, start: &AppState, k: usize) {
        // One turn every two seconds.
        let angle = k as f64 * FRAME * std::f64::consts::PI;
        match self {
            WindowState::Idle => {}
            WindowState::JointDrag => {
                let [l1, l2] = start.joints();
                let r = 0.02 * start.design().scale();
                state.drag_joints(l1 + r * angle.cos() - r, l2 + r * angle.sin());
            }
            WindowState::Dynamics | WindowState::Plots => {
                state.tick(FRAME);
                if !state.is_running() {
                    // The scene's simulation ended: start it again, as a lecturer would.
                    state.reset();
                    state.run();
                }
            }
            WindowState::Orbit => {
                state.camera.orbit(0.02, 0.0);
                state.mark_changed();
            }
            WindowState::Design => {
                let d = start.design();
                let wobble = 0.02 * d.scale() * angle.sin();
                if let Ok(next) = Design::new(d.a1 + wobble, d.a2, d.b1, d.b2) {
                    state.set_design(next);
                }
            }
        }
    }
}

/// A window state kept going frame after frame in a live window (the page's `?state=NAME`,
/// for measuring its frame times): entered once, then advanced one frame each time the window
/// draws.
pub struct Workload {
    state: WindowState,
    start: AppState,
    k: usize,
}

impl Workload {
    /// Puts `app` into `state` and keeps what it was, which every step starts from.
    pub fn enter(state: WindowState, app: &mut AppState) -> Self {
        let start = app.clone();
        state.enter(app);
        Workload { state, start, k: 0 }
    }

    /// Advances `app` by the next frame of the workload.
    pub fn advance(&mut self, app: &mut AppState) {
        self.k += 1;
        self.state.step(app, &self.start, self.k);
    }

    /// The window state kept going.
    pub fn state(&self) -> WindowState {
        self.state
    }
}

impl WindowState {
    /// The state named `name` (as [`WindowState::name`] gives it), if any.
    pub fn named(name: &str) -> Option<WindowState> {
        WindowState::ALL.into_iter().find(|s| s.name() == name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_workload_advances_its_state_frame_after_frame() {
        assert_eq!(
            WindowState::named("joint-drag"),
            Some(WindowState::JointDrag)
        );
        assert_eq!(WindowState::named("nothing"), None);
        let mut app = AppState::default();
        let mut w = Workload::enter(WindowState::JointDrag, &mut app);
        let mut seen = vec![app.joints()];
        for _ in 0..3 {
            w.advance(&mut app);
            seen.push(app.joints());
        }
        assert!(seen.windows(2).all(|p| p[0] != p[1]), "{seen:?}");
    }

    #[test]
    fn every_state_changes_what_it_claims_to() {
        let start = AppState::default();
        for ws in WindowState::ALL {
            let mut state = start.clone();
            ws.enter(&mut state);
            let before = state.frame();
            for k in 1..=5 {
                ws.step(&mut state, &start, k);
            }
            let after = state.frame();
            match ws {
                WindowState::Idle => assert_eq!(before.joints, after.joints),
                WindowState::JointDrag => assert_ne!(before.joints, after.joints),
                WindowState::Dynamics | WindowState::Plots => {
                    assert!(after.time.unwrap_or(0.0) > 0.05, "{}", ws.name());
                    assert_eq!(state.show_plots, ws == WindowState::Plots);
                }
                WindowState::Orbit => assert_ne!(before.camera, after.camera),
                WindowState::Design => assert_ne!(before.design, after.design),
            }
        }
    }
}
