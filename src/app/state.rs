//! The application's state and every action a user can take, with no window or GPU types:
//! the window, the offscreen renderer and the tests all drive the same [`AppState`].
//!
//! Its methods are split by job, each file an `impl AppState` block: the joints, pose and
//! design here; undo and redo in `state/history.rs`; opening, saving and scripting scenes in
//! `state/scenes.rs`; the motion clock (path playback and dynamics on the 0.01 s grid) in
//! `state/motion.rs`; planning a mode change in `state/planning.rs`; the view ranges, the
//! camera and the picture of the state ([`AppState::frame`]) in `state/picture.rs`.

use crate::model::dynamics::{Dynamics, Integrator, Keyframe, Params, Reference, Sample, State};
use crate::model::tracking::Tracker;
use crate::model::{Design, assembly, ik, limits};
use crate::render::frame::{CylinderCamera, ViewRanges, default_joint_point};
use crate::render::{Range2, Theme};
use crate::scene::{Animation, CameraKey, Motion, SavedView, Scene, Start};

mod history;
mod motion;
mod picture;
mod planning;
mod scenes;

/// The tabs of the control panel (paper p3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tab {
    /// Joint lengths: sliders and number boxes.
    Kinematics,
    /// The design `a1, a2, b1, b2`.
    Geometry,
    /// Dynamics and PD control: a click in joint space sets the reference.
    Control,
}

impl Tab {
    /// The name used in scene files (`[view] tab`).
    pub fn name(self) -> &'static str {
        match self {
            Tab::Kinematics => "kinematics",
            Tab::Geometry => "geometry",
            Tab::Control => "control",
        }
    }

    /// The tab of a name from [`Tab::name`].
    pub fn from_name(name: &str) -> Option<Tab> {
        [Tab::Kinematics, Tab::Geometry, Tab::Control]
            .into_iter()
            .find(|t| t.name() == name)
    }
}

/// How many joint points the trail keeps.
const TRAIL_LENGTH: usize = 4000;
/// How many recorded samples the time plots keep (10 minutes at 100 Hz).
const MAX_SAMPLES: usize = 60_000;
/// How many undo steps are kept.
const UNDO_DEPTH: usize = 100;
/// Interval between recorded dynamics samples, s.
const SAMPLE_INTERVAL: f64 = 0.01;
/// The longest stretch of simulated time one frame may advance (a stalled window must not
/// make the simulation jump).
const MAX_FRAME_STEP: f64 = 0.1;

/// A running or paused simulation of the dynamics.
///
/// The integrator itself only ever stops on the sample grid `k * SAMPLE_INTERVAL` (and the
/// reference's keyframes, which it lands on by itself); the pose shown at time `time` comes
/// from a copy advanced from the last grid point. So the state at a time does not depend on
/// how the time was reached: a window's irregular frames, a recording's frames and a single
/// jump (`rprpr render --time`) give the same numbers, bit for bit.
#[derive(Debug, Clone)]
struct Simulation {
    integrator: Integrator,
    /// Index of the grid point the integrator is at.
    grid: u64,
    samples: Vec<Sample>,
    /// Pose the simulation started from (for Reset and the mode-change verdict).
    start: State,
    /// Time shown, s.
    time: f64,
    /// Pose shown, at `time`.
    pose: State,
    /// The tracker, moved through the joint lengths of the grid's samples only.
    base: Tracker,
}

/// A kinematic scene being played back: the joints follow the scene's reference path in time.
///
/// As for [`Simulation`], the tracker `base` only steps along the grid `k * SAMPLE_INTERVAL`
/// of the path; the solutions shown at `time` come from a copy moved on from there.
#[derive(Debug, Clone)]
struct Playback {
    reference: Reference,
    time: f64,
    duration: f64,
    base: Tracker,
    grid: u64,
}

/// The largest grid index `k` with `k * SAMPLE_INTERVAL <= t`.
fn grid_index(t: f64) -> u64 {
    let mut k = (t / SAMPLE_INTERVAL).floor().max(0.0) as u64;
    while grid_time(k + 1) <= t {
        k += 1;
    }
    while k > 0 && grid_time(k) > t {
        k -= 1;
    }
    k
}

/// Time of grid point `k`.
fn grid_time(k: u64) -> f64 {
    k as f64 * SAMPLE_INTERVAL
}

/// What Undo restores.
#[derive(Debug, Clone)]
struct Snapshot {
    design: Design,
    tracker: Tracker,
    selected: usize,
    params: Params,
    reference: [f64; 2],
    trail: Vec<[f64; 2]>,
    ranges: ViewRanges,
}

/// The window's screen recording as the controls show and set it (plain data: the window does
/// the recording).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RecordingStatus {
    /// Where the next recording goes; its extension picks the format (.gif, .png, .mp4, or a
    /// folder ending in /). Empty: a new `rprpr-recording-N.gif` in the current directory.
    pub target: String,
    /// Seconds recorded so far, while recording.
    pub active: Option<f64>,
    /// The last outcome ("saved ...", or what went wrong).
    pub message: Option<String>,
}

/// The scene files as the controls show and set them (File menu, Ctrl S, Ctrl O).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FilesStatus {
    /// Where Ctrl S saves; empty: a new `rprpr-scene-N.toml` in the current directory (then
    /// this path, so the next Ctrl S saves to the same file).
    pub save_target: String,
    /// The Open dialog (Ctrl O), while shown: the path typed so far.
    pub open_dialog: Option<String>,
}

/// A planning job: everything [`crate::plan::plan`] needs, taken from the state, so that it
/// can run away from the window's thread (or, as JSON, in the page's web worker:
/// [`crate::app::jobs`]).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PlanRequest {
    /// The robot.
    pub design: Design,
    /// The joint point planned from.
    pub start: [f64; 2],
    /// The shown mode, 1..=4.
    pub from: usize,
    /// The goal mode, 1..=4.
    pub to: usize,
    /// A loop, a crossing, or either.
    pub via: crate::plan::Via,
}

impl PlanRequest {
    /// Plans it (a loop takes milliseconds, a crossing a few tenths of a second).
    pub fn plan(&self) -> Result<crate::plan::Plan, crate::plan::PlanError> {
        crate::plan::plan(&self.design, self.start, self.from, self.to, self.via)
    }
}

/// Everything the application shows and every change a user can make.
#[derive(Debug, Clone)]
pub struct AppState {
    design: Design,
    tracker: Tracker,
    selected: usize,
    trail: Vec<[f64; 2]>,
    ranges: ViewRanges,
    /// Active tab of the control panel.
    pub tab: Tab,
    /// Dynamics and control parameters.
    pub params: Params,
    reference: [f64; 2],
    reference_path: Vec<[f64; 2]>,
    scene_reference: Option<Reference>,
    simulation: Option<Simulation>,
    running: bool,
    playback: Option<Playback>,
    /// Colour theme.
    pub theme: Theme,
    /// Multiplier of every size in the UI and the views (Ctrl + / Ctrl -).
    pub ui_scale: f32,
    /// Whether the time plots are shown (View menu).
    pub show_plots: bool,
    /// Whether the help overlay is shown (F1).
    pub show_help: bool,
    /// Whether the design map is shown in the task space's place (View menu).
    pub show_design_map: bool,
    /// The phi cylinder's camera.
    pub camera: CylinderCamera,
    /// A line shown at the top right of the views.
    pub caption: Option<String>,
    /// Name of the loaded preset or scene.
    pub scene_name: Option<String>,
    /// What the loaded scene scripts (motion, captions, camera, panels), if one is loaded.
    animation: Option<Animation>,
    /// The window's screen recording, as the controls show it.
    pub recording: RecordingStatus,
    /// Saving and opening scene files.
    pub files: FilesStatus,
    /// Whether the scene's camera keys drive the camera (until the user orbits or zooms).
    camera_scripted: bool,
    /// The loaded scene's duration, s.
    scene_duration: Option<f64>,
    /// The loaded scene's description.
    scene_description: Option<String>,
    undo: Vec<Snapshot>,
    /// What Undo took back, for Redo (emptied by every new change).
    redo: Vec<Snapshot>,
    revision: u64,
}

impl Default for AppState {
    fn default() -> Self {
        AppState::new(Design::default())
    }
}

impl AppState {
    /// A fresh state for `design`, at a joint point inside R4 next to the quadruple point that
    /// can be encircled (if any).
    pub fn new(design: Design) -> Self {
        let [l1, l2] = default_joint_point(&design);
        let tracker = Tracker::new(design, l1, l2);
        let selected = first_real(tracker.solutions()).unwrap_or(0);
        let ranges = ViewRanges::for_design(&design, tracker.solutions());
        AppState {
            design,
            tracker,
            selected,
            trail: vec![[l1, l2]],
            ranges,
            tab: Tab::Kinematics,
            params: Params::default(),
            reference: [l1, l2],
            reference_path: Vec::new(),
            scene_reference: None,
            simulation: None,
            running: false,
            playback: None,
            theme: Theme::Dark,
            ui_scale: 1.0,
            show_plots: false,
            show_help: false,
            show_design_map: false,
            camera: CylinderCamera::default(),
            caption: None,
            scene_name: None,
            animation: None,
            recording: RecordingStatus::default(),
            files: FilesStatus::default(),
            camera_scripted: false,
            scene_duration: None,
            scene_description: None,
            undo: Vec::new(),
            redo: Vec::new(),
            revision: 0,
        }
    }

    /// Counts changes: the window redraws when this differs from what it last drew.
    pub fn revision(&self) -> u64 {
        self.revision
    }

    fn touch(&mut self) {
        self.revision = self.revision.wrapping_add(1);
    }

    /// Records a change made directly to a public field (camera, theme, ...), so the window
    /// redraws.
    pub fn mark_changed(&mut self) {
        self.touch();
    }

    /// The robot's design.
    pub fn design(&self) -> Design {
        self.design
    }

    /// The current joint point.
    pub fn joints(&self) -> [f64; 2] {
        self.tracker.joints()
    }

    /// The six tracked solutions (index = identity = colour).
    pub fn solutions(&self) -> &[crate::model::Solution; 6] {
        self.tracker.solutions()
    }

    /// Index of the selected solution.
    pub fn selected(&self) -> usize {
        self.selected
    }

    /// Whether the selected solution is a real assembly mode.
    pub fn selected_is_real(&self) -> bool {
        self.solutions()[self.selected].real
    }

    /// Number of real solutions at the current joint point.
    pub fn real_count(&self) -> usize {
        self.solutions().iter().filter(|s| s.real).count()
    }

    /// The PD reference lengths.
    pub fn reference(&self) -> [f64; 2] {
        self.reference
    }

    /// Whether the dynamics are running.
    pub fn is_running(&self) -> bool {
        self.running
    }

    /// Whether a kinematic scene is playing.
    pub fn is_playing(&self) -> bool {
        self.playback.is_some()
    }

    /// Whether the picture changes by itself (the window then keeps redrawing).
    pub fn is_animating(&self) -> bool {
        self.running || self.playback.is_some()
    }

    /// Simulated time, when a simulation exists.
    pub fn time(&self) -> Option<f64> {
        self.simulation.as_ref().map(|s| s.time)
    }

    /// Time of whatever is animating (a simulation or a scene's playback), s.
    pub fn scene_time(&self) -> Option<f64> {
        self.playback
            .as_ref()
            .map(|p| p.time)
            .or_else(|| self.time())
    }

    /// What the loaded scene scripts, if a scene is loaded.
    pub fn animation(&self) -> Option<&Animation> {
        self.animation.as_ref()
    }

    /// Whether the picture has a caption, now or at some time of the loaded scene's script
    /// (the layout then keeps a strip for it, the same in every frame).
    pub fn has_caption(&self) -> bool {
        self.caption.is_some()
            || self
                .animation
                .as_ref()
                .is_some_and(|a| !a.captions.is_empty())
    }

    /// The loaded scene's duration, s.
    pub fn scene_duration(&self) -> Option<f64> {
        self.scene_duration
    }

    /// Recorded samples of the current simulation.
    pub fn samples(&self) -> &[Sample] {
        self.simulation
            .as_ref()
            .map(|s| s.samples.as_slice())
            .unwrap_or(&[])
    }

    /// Whether the robot, simulated, is now in a different assembly mode than it started in.
    pub fn mode_changed(&self) -> Option<bool> {
        let sim = self.simulation.as_ref()?;
        let end = sim.pose;
        Some(assembly::changed_between(
            &self.design,
            (sim.start.y, sim.start.phi),
            (end.y, end.phi),
        ))
    }

    fn stop_motion(&mut self) {
        self.running = false;
        self.playback = None;
        self.simulation = None;
    }

    /// Moves the joints to `(l1, l2)` with the solutions tracked continuously, so that colours
    /// and the selected assembly mode follow (a loop around lambda_pi swaps modes). Lengths are
    /// clamped at zero.
    pub fn drag_joints(&mut self, l1: f64, l2: f64) {
        if !(l1.is_finite() && l2.is_finite()) {
            return;
        }
        self.stop_motion();
        let [l1, l2] = self.clamp_lengths(l1, l2);
        self.move_joints(l1, l2);
    }

    /// Lengths clamped into their valid range for the design ([`limits::lengths`],
    /// docs/ranges.md), as the number boxes and drags of the window give them.
    fn clamp_lengths(&self, l1: f64, l2: f64) -> [f64; 2] {
        let max = limits::lengths(self.design.scale()).max;
        [l1.clamp(0.0, max), l2.clamp(0.0, max)]
    }

    /// Why the running simulation stopped (stiffness, divergence, its step limit), if it did.
    pub fn dynamics_failure(&self) -> Option<String> {
        let sim = self.simulation.as_ref()?;
        sim.integrator.failure().map(|e| e.to_string())
    }

    fn move_joints(&mut self, l1: f64, l2: f64) {
        self.tracker.move_to(l1, l2);
        self.push_trail([l1, l2]);
        self.touch();
    }

    fn push_trail(&mut self, p: [f64; 2]) {
        if self.trail.last() != Some(&p) {
            if self.trail.len() >= TRAIL_LENGTH {
                self.trail.drain(..TRAIL_LENGTH / 4);
            }
            self.trail.push(p);
        }
    }

    /// Sets the joints from the control panel (a slider or number box): tracked like a drag.
    pub fn set_joints(&mut self, l1: f64, l2: f64) {
        self.drag_joints(l1, l2);
    }

    /// Clears the trail of visited joint points.
    pub fn clear_trail(&mut self) {
        self.trail.clear();
        let j = self.joints();
        self.trail.push(j);
        self.touch();
    }

    /// A click or drag in the task space at pose `(phi, y)`: the inverse kinematics set the
    /// joints (tracked), and the solution nearest the pose is selected.
    pub fn set_pose(&mut self, y: f64, phi: f64) {
        if !(y.is_finite() && phi.is_finite()) {
            return;
        }
        let (l1, l2) = ik::inverse(&self.design, y, phi);
        self.drag_joints(l1, l2);
        self.selected = assembly::nearest(self.tracker.solutions(), y, phi);
        self.touch();
    }

    /// Selects solution `k` (0..6) for the robot view.
    pub fn select(&mut self, k: usize) {
        if k < 6 && k != self.selected {
            self.checkpoint();
            self.selected = k;
            self.touch();
        }
    }

    /// A click in joint space while the Control tab is active: the PD reference.
    pub fn set_reference(&mut self, l1: f64, l2: f64) {
        if !(l1.is_finite() && l2.is_finite()) {
            return;
        }
        self.checkpoint();
        self.reference = self.clamp_lengths(l1, l2);
        self.scene_reference = None;
        self.reference_path.clear();
        if let Some(sim) = &mut self.simulation {
            let reference = Reference::new(vec![Keyframe {
                t: 0.0,
                l1: self.reference[0],
                l2: self.reference[1],
            }])
            .unwrap_or_default();
            sim.integrator.dynamics.reference = reference;
        }
        self.touch();
    }

    /// Changes the design (Geometry tab, or dragging a base joint): the singularity curves and
    /// quadruple points follow; the joints are kept and the solutions re-solved.
    pub fn set_design(&mut self, design: Design) {
        if design == self.design || design.validated().is_err() {
            return;
        }
        self.stop_motion();
        let [l1, l2] = self.joints();
        let previous = self.solutions()[self.selected];
        self.design = design;
        self.tracker = Tracker::new(design, l1, l2);
        // Keep showing the closest thing to what was shown.
        self.selected = assembly::nearest(self.tracker.solutions(), previous.y.re, previous.phi.re);
        self.ranges = ViewRanges::for_design(&design, self.tracker.solutions());
        self.trail = vec![[l1, l2]];
        self.touch();
    }

    /// Moves base joint `which` (0 for A1, 1 for A2) to abscissa `x`; refused where it would
    /// make `a1 = a2`.
    pub fn drag_base_joint(&mut self, which: usize, x: f64) {
        let mut d = self.design;
        match which {
            0 => d.a1 = x,
            1 => d.a2 = x,
            _ => return,
        }
        if let Ok(d) = d.validated() {
            // Keep the robot's drawing still under the pointer while the base joint moves.
            let robot = self.ranges.robot;
            self.set_design(d);
            self.ranges.robot = robot;
        }
    }
}

/// `range` grown, if needed, to hold every point of `path` with a margin of 8 % of the path's
/// extent (a scene's whole path is then in view from its start).
fn containing(range: Range2, path: &[[f64; 2]]) -> Range2 {
    let Some(first) = path.first() else {
        return range;
    };
    let (mut x0, mut x1, mut y0, mut y1) = (first[0], first[0], first[1], first[1]);
    for p in path {
        x0 = x0.min(p[0]);
        x1 = x1.max(p[0]);
        y0 = y0.min(p[1]);
        y1 = y1.max(p[1]);
    }
    let pad = 0.08 * (x1 - x0).max(y1 - y0).max(1e-3);
    Range2::new(
        range.x_min.min(x0 - pad).max(0.0).min(range.x_min),
        range.x_max.max(x1 + pad),
        range.y_min.min(y0 - pad).max(0.0).min(range.y_min),
        range.y_max.max(y1 + pad),
    )
}

/// Index of the first real solution, if any.
fn first_real(solutions: &[crate::model::Solution; 6]) -> Option<usize> {
    solutions.iter().position(|s| s.real)
}
