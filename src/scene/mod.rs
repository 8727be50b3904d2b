//! Scenes: a design, dynamics parameters, a starting state and a joint-space reference, read
//! from TOML files or taken from the presets of the paper.

pub mod animation;
mod file;
pub mod link;
pub mod presets;
pub mod view;

pub use animation::{Animation, CameraKey, Caption, Motion};
pub use file::{parse, read, to_toml};
pub use view::SavedView;

use crate::model::assembly;
use crate::model::dynamics::{
    Dynamics, DynamicsError, Keyframe, Params, Reference, Sample, State, simulate_until,
};
use crate::model::{Design, fk, ik};

/// Where a scene starts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    /// A pose and velocities.
    Pose(State),
    /// Joint lengths and an assembly mode, `1..=4` among the real solutions in canonical
    /// order (increasing phi); the robot starts at rest.
    Joints {
        /// Actuator length 1.
        l1: f64,
        /// Actuator length 2.
        l2: f64,
        /// Assembly mode number, 1 to 4.
        mode: usize,
    },
}

/// A complete, validated scene.
#[derive(Debug, Clone)]
pub struct Scene {
    /// Short name (the preset's name, or the file's).
    pub name: String,
    /// One line saying what the scene shows.
    pub description: String,
    /// Robot geometry.
    pub design: Design,
    /// Dynamics and control parameters.
    pub dynamics: Params,
    /// Starting state.
    pub start: Start,
    /// Joint-space reference: the joint path of a kinematic scene, and the PD reference of a
    /// dynamic one.
    pub reference: Reference,
    /// Simulated duration, s.
    pub duration: f64,
    /// Interval between recorded samples, s (at most 0.01).
    pub sample_interval: f64,
    /// How the scene moves and what a recording of it shows.
    pub animation: Animation,
}

/// Why a scene could not be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SceneError {
    /// The TOML text is malformed or has unknown keys or wrong types.
    #[error("{0}")]
    Syntax(String),
    /// A value is impossible.
    #[error("{key}: {message}")]
    Value {
        /// The key, written as in the file (`[design] b1`).
        key: String,
        /// What is wrong and what to do.
        message: String,
    },
    /// The file could not be read: missing, a folder, not text, or over its limit
    /// ([`crate::io::bounded`]).
    #[error("{0}")]
    Read(#[from] crate::io::bounded::ReadError),
    /// No preset has this name.
    #[error("unknown preset '{0}'; run `rprpr presets` to list them")]
    UnknownPreset(String),
}

impl Scene {
    /// The scene's dynamics (design, parameters, PD reference) simulated from `start` (usually
    /// [`Scene::start_state`]) for its duration, one sample every `sample_interval`.
    pub fn simulate(&self, start: State) -> Result<Vec<Sample>, DynamicsError> {
        self.simulate_from(start, || false)
    }

    /// [`Scene::simulate`] with a stop flag: the scene's dynamics simulated from `start` (usually
    /// [`Scene::start_state`]) for its duration, one sample every `sample_interval`; `stop` ends
    /// it early with [`DynamicsError::Interrupted`] (the command line passes its Ctrl C flag).
    pub fn simulate_from(
        &self,
        start: State,
        stop: impl Fn() -> bool,
    ) -> Result<Vec<Sample>, DynamicsError> {
        let dynamics = Dynamics::new(self.design, self.dynamics, self.reference.clone(), &start);
        simulate_until(dynamics, start, self.duration, self.sample_interval, stop)
    }

    /// The starting state, resolving `Start::Joints` through the forward kinematics.
    pub fn start_state(&self) -> Result<State, SceneError> {
        match self.start {
            Start::Pose(state) => Ok(state),
            Start::Joints { l1, l2, mode } => {
                let solved = fk::solve(&self.design, l1, l2);
                if solved.real_count == 0 {
                    return Err(SceneError::Value {
                        key: "[start] l1, l2".into(),
                        message: format!(
                            "({l1}, {l2}) lies outside R4: no real assembly mode exists there, so the robot cannot be assembled; choose lengths inside the singularity curve"
                        ),
                    });
                }
                let real: Vec<_> = solved.solutions.iter().filter(|s| s.real).collect();
                let chosen = real
                    .get(mode.wrapping_sub(1))
                    .ok_or_else(|| SceneError::Value {
                        key: "[start] mode".into(),
                        message: format!("mode = {mode} does not exist; give 1 to {}", real.len()),
                    })?;
                Ok(State {
                    y: chosen.y.re,
                    phi: chosen.phi.re,
                    y_dot: 0.0,
                    phi_dot: 0.0,
                })
            }
        }
    }

    /// The scene with another design (`--design` over a scene file), validated again as a
    /// whole by the scene format's own checks, so that its start, keyframes and lengths are
    /// within their ranges for the new design (docs/ranges.md, "Valid ranges").
    pub fn with_design(&self, design: Design) -> Result<Scene, SceneError> {
        let mut scene = self.clone();
        scene.design = design;
        let checked = parse(&to_toml(&scene), &scene.name).map_err(|e| match e {
            SceneError::Value { key, message } => SceneError::Value {
                key,
                message: format!("{message} (with --design {design:?})"),
            },
            other => other,
        })?;
        Ok(Scene {
            name: scene.name,
            ..checked
        })
    }

    /// The joint lengths the scene starts at.
    pub fn start_joints(&self) -> Result<[f64; 2], SceneError> {
        let s = self.start_state()?;
        let (l1, l2) = ik::inverse(&self.design, s.y, s.phi);
        Ok([l1, l2])
    }

    /// The reference keyframes as a joint path.
    pub fn path(&self) -> Vec<[f64; 2]> {
        self.reference
            .keyframes()
            .iter()
            .map(|k| [k.l1, k.l2])
            .collect()
    }

    /// Whether a simulated motion from this scene's start to `end` changed assembly mode
    /// (see [`assembly::changed_between`]).
    pub fn mode_changed(&self, end: &State) -> Result<bool, SceneError> {
        let start = self.start_state()?;
        Ok(assembly::changed_between(
            &self.design,
            (start.y, start.phi),
            (end.y, end.phi),
        ))
    }
}

/// Helper for building keyframes in presets.
pub(crate) fn keyframes(points: &[(f64, f64, f64)]) -> Reference {
    Reference::new(
        points
            .iter()
            .map(|&(t, l1, l2)| Keyframe { t, l1, l2 })
            .collect(),
    )
    .expect("preset keyframes are valid")
}
