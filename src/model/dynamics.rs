//! PD-controlled dynamics of the robot (paper section 5; README, "The model and its assumptions").
//!
//! Generalised coordinates `q = (y, phi)`. The platform is a uniform bar from B2 to B1 of mass
//! `M` whose centre of mass lies `d = (b1 - b2)/2` from the pivot along the bar, with inertia
//! `I = M (b1 + b2)^2 / 12` about its centre; the slider carriage adds `m_s`; the actuators are
//! massless; viscous friction `c_f` acts on the slider; gravity `g` acts along -Y. Lagrange's
//! equations give
//!
//! ```text
//! [M + m_s,     M d cos phi] [y'' ]   [M d sin phi phi'^2 - (M + m_s) g - c_f y']
//! [M d cos phi, M d^2 + I  ] [phi''] = [-M g d cos phi                          ] + J^T F
//! ```
//!
//! with `F_i = kp (l_i_ref - l_i) - kd l_i'` and `l' = J q'`. The mass matrix is positive
//! definite everywhere (its determinant is `(M + m_s)(M d^2 + I) - M^2 d^2 cos^2 phi >= M I`),
//! so the motion passes through singularities of `J` without trouble.

use super::design::Design;
use super::ik;
use super::limits;
use nalgebra::{Matrix2, Vector2};
use serde::{Deserialize, Serialize};

/// Physical and control parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// Platform mass `M` in kg (> 0).
    pub mass: f64,
    /// Slider carriage mass `m_s` in kg (>= 0).
    pub slider_mass: f64,
    /// Gravitational acceleration in m/s^2 along -Y (0 switches gravity off).
    pub gravity: f64,
    /// Viscous friction coefficient on the slider, N s/m (>= 0).
    pub friction: f64,
    /// Proportional gain of each actuator's PD law, N/m (>= 0).
    pub kp: f64,
    /// Derivative gain of each actuator's PD law, N s/m (>= 0).
    pub kd: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            mass: 1.0,
            slider_mass: 0.0,
            gravity: 9.81,
            friction: 1.0,
            kp: 400.0,
            kd: 40.0,
        }
    }
}

/// Why dynamics parameters were rejected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("dynamics parameter {name} = {shown} {requirement}", shown = limits::show(*.value))]
pub struct ParamsError {
    /// The parameter's name as in the scene file.
    pub name: &'static str,
    /// The offending value.
    pub value: f64,
    /// What it should be, with its valid range.
    pub requirement: String,
}

impl Params {
    /// Each parameter's name (as in a scene file), value and valid range.
    pub fn fields(&self) -> [(&'static str, f64, limits::Range); 6] {
        [
            ("mass", self.mass, limits::MASS),
            ("slider_mass", self.slider_mass, limits::SLIDER_MASS),
            ("gravity", self.gravity, limits::GRAVITY),
            ("friction", self.friction, limits::FRICTION),
            ("kp", self.kp, limits::KP),
            ("kd", self.kd, limits::KD),
        ]
    }

    /// Checks every parameter against its range in [`limits`] (README "Valid ranges"); the
    /// window's number boxes, the scene format and the command line all go through here.
    pub fn validated(self) -> Result<Self, ParamsError> {
        for (name, value, range) in self.fields() {
            if !value.is_finite() {
                return Err(ParamsError {
                    name,
                    value,
                    requirement: "is not a finite number".into(),
                });
            }
            if !range.contains(value) {
                return Err(ParamsError {
                    name,
                    value,
                    requirement: format!(
                        "is outside its valid range {} to {} {}; give a value in that range (README, \"Valid ranges\")",
                        limits::show(range.min),
                        limits::show(range.max),
                        range.unit
                    ),
                });
            }
        }
        Ok(self)
    }
}

/// Why a simulation stopped before its end.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    /// The step size the error control asks for fell below [`MIN_STEP`].
    #[error(
        "the integrator cannot make progress at t = {t:.6} s: the dynamics are too stiff (it would need steps below {MIN_STEP:e} s); lower kp or kd, or raise mass"
    )]
    Stiff {
        /// Time reached.
        t: f64,
    },
    /// The state became infinite or NaN.
    #[error(
        "the motion diverged at t = {t:.6} s (the state is no longer a finite number); lower the gains or the speeds of the start"
    )]
    Diverged {
        /// Time reached.
        t: f64,
    },
    /// More than [`MAX_STEPS`] steps were taken.
    #[error(
        "the simulation took more than {MAX_STEPS} integrator steps by t = {t:.6} s; shorten the duration or make the dynamics less stiff"
    )]
    StepLimit {
        /// Time reached.
        t: f64,
    },
    /// Too many samples requested.
    #[error(
        "{samples} samples (duration / sample_interval) exceed the limit of {max}; lengthen [simulation] sample_interval or shorten duration",
        max = limits::MAX_SAMPLES
    )]
    TooManySamples {
        /// Samples requested.
        samples: f64,
    },
    /// The simulation was interrupted (Ctrl C, SIGTERM).
    #[error("interrupted")]
    Interrupted,
}

/// The smallest step the integrator takes before it reports stiffness, s.
pub const MIN_STEP: f64 = 1e-7;
/// The most integrator steps of one [`Integrator`] (about ten seconds of computing).
pub const MAX_STEPS: usize = 50_000_000;

/// Mechanical state: pose and velocities.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct State {
    /// Pivot position on the slider, m.
    pub y: f64,
    /// Platform angle, rad (continuous, not wrapped).
    pub phi: f64,
    /// Slider velocity, m/s.
    pub y_dot: f64,
    /// Angular velocity, rad/s.
    pub phi_dot: f64,
}

impl State {
    fn to_array(self) -> [f64; 4] {
        [self.y, self.phi, self.y_dot, self.phi_dot]
    }

    fn from_array([y, phi, y_dot, phi_dot]: [f64; 4]) -> Self {
        State {
            y,
            phi,
            y_dot,
            phi_dot,
        }
    }
}

/// One keyframe of a joint-space reference: at time `t` the reference lengths are `(l1, l2)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Keyframe {
    /// Time in seconds.
    pub t: f64,
    /// Reference length of actuator 1, m.
    pub l1: f64,
    /// Reference length of actuator 2, m.
    pub l2: f64,
}

/// A piecewise-linear joint-space reference through keyframes sorted by time; held constant
/// before the first and after the last.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Reference {
    keyframes: Vec<Keyframe>,
}

/// Why a reference was rejected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReferenceError {
    /// A number is NaN, infinite, or a length is negative.
    #[error("reference keyframe {index}: {what}")]
    BadValue {
        /// Zero-based keyframe index.
        index: usize,
        /// What is wrong.
        what: String,
    },
    /// Times do not increase.
    #[error(
        "reference keyframe {index}: time t = {t} is not after the previous keyframe's t = {previous}; keyframes must be in increasing time"
    )]
    NotIncreasing {
        /// Zero-based keyframe index.
        index: usize,
        /// Its time.
        t: f64,
        /// The previous keyframe's time.
        previous: f64,
    },
}

impl Reference {
    /// Builds a reference, checking that times strictly increase and lengths are valid.
    pub fn new(keyframes: Vec<Keyframe>) -> Result<Self, ReferenceError> {
        for (index, k) in keyframes.iter().enumerate() {
            if !k.t.is_finite() || !k.l1.is_finite() || !k.l2.is_finite() {
                return Err(ReferenceError::BadValue {
                    index,
                    what: format!(
                        "t, l1 and l2 must be finite numbers (got t = {}, l1 = {}, l2 = {})",
                        k.t, k.l1, k.l2
                    ),
                });
            }
            if k.l1 < 0.0 || k.l2 < 0.0 {
                return Err(ReferenceError::BadValue {
                    index,
                    what: format!(
                        "lengths must not be negative (got l1 = {}, l2 = {})",
                        k.l1, k.l2
                    ),
                });
            }
            if index > 0 && k.t <= keyframes[index - 1].t {
                return Err(ReferenceError::NotIncreasing {
                    index,
                    t: k.t,
                    previous: keyframes[index - 1].t,
                });
            }
        }
        Ok(Reference { keyframes })
    }

    /// The keyframes.
    pub fn keyframes(&self) -> &[Keyframe] {
        &self.keyframes
    }

    /// Reference lengths at time `t`, or `None` for an empty reference.
    pub fn at(&self, t: f64) -> Option<[f64; 2]> {
        let k = &self.keyframes;
        let first = k.first()?;
        // `!(t > ..)` also holds for a NaN time, which must not index before the first.
        if !(t > first.t) {
            return Some([first.l1, first.l2]);
        }
        let i = k.partition_point(|f| f.t <= t);
        if i >= k.len() {
            let last = k[k.len() - 1];
            return Some([last.l1, last.l2]);
        }
        let (a, b) = (k[i - 1], k[i]);
        let u = (t - a.t) / (b.t - a.t);
        Some([a.l1 + (b.l1 - a.l1) * u, a.l2 + (b.l2 - a.l2) * u])
    }
}

/// The equations of motion for one design, parameter set and reference.
#[derive(Debug, Clone)]
pub struct Dynamics {
    /// Robot geometry.
    pub design: Design,
    /// Physical and control parameters.
    pub params: Params,
    /// Joint-space reference for the PD laws; empty means hold the initial lengths.
    pub reference: Reference,
    /// Lengths held when the reference is empty.
    hold: [f64; 2],
}

impl Dynamics {
    /// Dynamics that start from `start`; with an empty reference the PD laws hold the
    /// starting lengths.
    pub fn new(design: Design, params: Params, reference: Reference, start: &State) -> Self {
        let (l1, l2) = ik::inverse(&design, start.y, start.phi);
        Dynamics {
            design,
            params,
            reference,
            hold: [l1, l2],
        }
    }

    /// Reference lengths at time `t`.
    pub fn reference_at(&self, t: f64) -> [f64; 2] {
        self.reference.at(t).unwrap_or(self.hold)
    }

    /// Centre-of-mass offset `d` and central inertia `I` of the platform bar.
    fn bar(&self) -> (f64, f64) {
        let d = 0.5 * (self.design.b1 - self.design.b2);
        let k = self.design.b1 + self.design.b2;
        (d, self.params.mass * k * k / 12.0)
    }

    /// Accelerations `(y'', phi'')` at time `t` and state `x`.
    pub fn accelerations(&self, t: f64, x: &State) -> [f64; 2] {
        let Params {
            mass: m,
            slider_mass: ms,
            gravity: g,
            friction: cf,
            kp,
            kd,
        } = self.params;
        let (d, inertia) = self.bar();
        let (s, c) = x.phi.sin_cos();
        let j = ik::jacobian(&self.design, x.y, x.phi);
        let (l1, l2) = ik::inverse(&self.design, x.y, x.phi);
        let reference = self.reference_at(t);
        let l_dot = [
            j[0][0] * x.y_dot + j[0][1] * x.phi_dot,
            j[1][0] * x.y_dot + j[1][1] * x.phi_dot,
        ];
        let force = [
            kp * (reference[0] - l1) - kd * l_dot[0],
            kp * (reference[1] - l2) - kd * l_dot[1],
        ];
        let rhs_y = m * d * s * x.phi_dot * x.phi_dot - (m + ms) * g - cf * x.y_dot
            + j[0][0] * force[0]
            + j[1][0] * force[1];
        let rhs_phi = -m * g * d * c + j[0][1] * force[0] + j[1][1] * force[1];
        // M(q) q'' = rhs with the mass matrix, symmetric positive definite: Cholesky.
        let mass_matrix = Matrix2::new(m + ms, m * d * c, m * d * c, m * d * d + inertia);
        let rhs = Vector2::new(rhs_y, rhs_phi);
        let q_ddot = match mass_matrix.cholesky() {
            Some(factor) => factor.solve(&rhs),
            // Unreachable for valid parameters (det M >= M I > 0); stay finite regardless.
            None => Vector2::zeros(),
        };
        [q_ddot.x, q_ddot.y]
    }

    /// Kinetic plus gravitational potential energy (the PD springs are not included).
    pub fn energy(&self, x: &State) -> f64 {
        let Params {
            mass: m,
            slider_mass: ms,
            gravity: g,
            ..
        } = self.params;
        let (d, inertia) = self.bar();
        let (s, c) = x.phi.sin_cos();
        let kinetic = 0.5 * (m + ms) * x.y_dot * x.y_dot
            + m * d * c * x.y_dot * x.phi_dot
            + 0.5 * (m * d * d + inertia) * x.phi_dot * x.phi_dot;
        let potential = (m + ms) * g * x.y + m * g * d * s;
        kinetic + potential
    }

    fn derivative(&self, t: f64, x: [f64; 4]) -> [f64; 4] {
        let state = State::from_array(x);
        let [ay, aphi] = self.accelerations(t, &state);
        [x[2], x[3], ay, aphi]
    }
}

/// One recorded sample of a simulation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Pivot position, m.
    pub y: f64,
    /// Platform angle wrapped to `(-pi, pi]`, rad.
    pub phi: f64,
    /// Slider velocity, m/s.
    pub y_dot: f64,
    /// Angular velocity, rad/s.
    pub phi_dot: f64,
    /// Actuator length 1, m.
    pub l1: f64,
    /// Actuator length 2, m.
    pub l2: f64,
    /// Reference length 1, m.
    pub l1_ref: f64,
    /// Reference length 2, m.
    pub l2_ref: f64,
}

/// Tolerances of the adaptive integrator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    /// Relative tolerance per step.
    pub relative: f64,
    /// Absolute tolerance per step.
    pub absolute: f64,
}

impl Sample {
    /// The state of the robot at this sample: position and velocity, without the lengths.
    pub fn state(&self) -> State {
        State {
            y: self.y,
            phi: self.phi,
            y_dot: self.y_dot,
            phi_dot: self.phi_dot,
        }
    }
}

impl Default for Tolerance {
    fn default() -> Self {
        Tolerance {
            relative: 1e-10,
            absolute: 1e-12,
        }
    }
}

/// Dormand-Prince 5(4) tableau.
const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// Fifth-order weights (the last row of `A`; FSAL) minus the embedded fourth-order ones.
const E: [f64; 7] = [
    35.0 / 384.0 - 5179.0 / 57600.0,
    0.0,
    500.0 / 1113.0 - 7571.0 / 16695.0,
    125.0 / 192.0 - 393.0 / 640.0,
    -2187.0 / 6784.0 + 92097.0 / 339200.0,
    11.0 / 84.0 - 187.0 / 2100.0,
    -1.0 / 40.0,
];

/// An adaptive Dormand-Prince 5(4) integrator of [`Dynamics`], stepping exactly onto
/// requested times (samples and reference keyframes, where the reference has kinks).
#[derive(Debug, Clone)]
pub struct Integrator {
    /// The equations being integrated.
    pub dynamics: Dynamics,
    /// Step tolerances.
    pub tolerance: Tolerance,
    t: f64,
    x: [f64; 4],
    h: f64,
    steps: usize,
    failure: Option<DynamicsError>,
}

impl Integrator {
    /// Starts at time 0 in `start`.
    pub fn new(dynamics: Dynamics, start: State) -> Self {
        Integrator {
            dynamics,
            tolerance: Tolerance::default(),
            t: 0.0,
            x: start.to_array(),
            h: 1e-3,
            steps: 0,
            failure: None,
        }
    }

    /// Why the integrator stopped, if it did: it then stays at the last good state.
    pub fn failure(&self) -> Option<&DynamicsError> {
        self.failure.as_ref()
    }

    /// Current time.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// Current state.
    pub fn state(&self) -> State {
        State::from_array(self.x)
    }

    /// Accepted steps so far.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Replaces the state (for example after the user drags the robot), keeping the time.
    pub fn set_state(&mut self, state: State) {
        self.x = state.to_array();
    }

    /// Integrates up to time `t_end`, landing on it exactly and never stepping over a
    /// reference keyframe. After a failure ([`Integrator::failure`]) it does nothing.
    pub fn advance_to(&mut self, t_end: f64) {
        let _ = self.try_advance_to(t_end);
    }

    /// Like [`Integrator::advance_to`], but says why it stopped short: stiffness (the step
    /// would fall below [`MIN_STEP`]), divergence (a non-finite state) or more than
    /// [`MAX_STEPS`] steps. The state stays at the last good step.
    pub fn try_advance_to(&mut self, t_end: f64) -> Result<(), DynamicsError> {
        if let Some(e) = &self.failure {
            return Err(e.clone());
        }
        if !self.x.iter().all(|v| v.is_finite()) {
            return Err(self.fail(DynamicsError::Diverged { t: self.t }));
        }
        while self.t < t_end {
            let next_kink = self
                .dynamics
                .reference
                .keyframes()
                .iter()
                .map(|k| k.t)
                .find(|&tk| tk > self.t + 1e-12)
                .unwrap_or(f64::INFINITY);
            let stop = t_end.min(next_kink);
            if let Err(e) = self.integrate_until(stop) {
                return Err(self.fail(e));
            }
        }
        Ok(())
    }

    fn fail(&mut self, e: DynamicsError) -> DynamicsError {
        self.failure = Some(e.clone());
        e
    }

    fn integrate_until(&mut self, stop: f64) -> Result<(), DynamicsError> {
        let tol = self.tolerance;
        while self.t < stop {
            if self.steps >= MAX_STEPS {
                return Err(DynamicsError::StepLimit { t: self.t });
            }
            let remaining = stop - self.t;
            let last = self.h >= remaining;
            let h = if last { remaining } else { self.h };
            let (x_new, error) = self.trial(h);
            let scale =
                |i: usize| tol.absolute + tol.relative * self.x[i].abs().max(x_new[i].abs());
            let err = (0..4)
                .map(|i| (error[i] / scale(i)).powi(2))
                .sum::<f64>()
                .sqrt()
                / 2.0;
            if err <= 1.0 {
                if !x_new.iter().all(|v| v.is_finite()) {
                    return Err(DynamicsError::Diverged { t: self.t });
                }
                let t_new = if last { stop } else { self.t + h };
                if t_new <= self.t {
                    // The step is below the resolution of the clock: no progress is possible.
                    return Err(DynamicsError::Stiff { t: self.t });
                }
                self.t = t_new;
                self.x = x_new;
                self.steps += 1;
                let grow = if err == 0.0 {
                    5.0
                } else {
                    (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
                };
                if !last || grow < 1.0 {
                    self.h = h * grow;
                }
            } else {
                // Rejected (a NaN error counts as rejected): shrink, or give up when too small.
                let shrink = (0.9 * err.powf(-0.2)).clamp(0.1, 1.0);
                let shrink = if shrink.is_nan() { 0.1 } else { shrink };
                self.h = h * shrink;
                if self.h < MIN_STEP && remaining > MIN_STEP {
                    return Err(if x_new.iter().all(|v| v.is_finite()) {
                        DynamicsError::Stiff { t: self.t }
                    } else {
                        DynamicsError::Diverged { t: self.t }
                    });
                }
                self.steps += 1;
            }
        }
        Ok(())
    }

    /// One Dormand-Prince step of size `h`: the fifth-order solution and the error estimate.
    fn trial(&self, h: f64) -> ([f64; 4], [f64; 4]) {
        let mut k = [[0.0; 4]; 7];
        for stage in 0..7 {
            let mut xs = self.x;
            for (prev, kp) in k.iter().enumerate().take(stage) {
                for i in 0..4 {
                    xs[i] += h * A[stage][prev] * kp[i];
                }
            }
            k[stage] = self.dynamics.derivative(self.t + C[stage] * h, xs);
        }
        let mut x_new = self.x;
        let mut error = [0.0; 4];
        for i in 0..4 {
            for stage in 0..6 {
                x_new[i] += h * A[6][stage] * k[stage][i];
            }
        }
        for i in 0..4 {
            for (stage, ks) in k.iter().enumerate() {
                error[i] += h * E[stage] * ks[i];
            }
        }
        (x_new, error)
    }

    /// The current state as a sample.
    pub fn sample(&self) -> Sample {
        let s = self.state();
        let (l1, l2) = ik::inverse(&self.dynamics.design, s.y, s.phi);
        let [l1_ref, l2_ref] = self.dynamics.reference_at(self.t);
        Sample {
            t: self.t,
            y: s.y,
            phi: super::fk::wrap_angle(s.phi),
            y_dot: s.y_dot,
            phi_dot: s.phi_dot,
            l1,
            l2,
            l1_ref,
            l2_ref,
        }
    }
}

/// Simulates from `start` for `duration` seconds, sampling every `interval` seconds
/// (the first sample at t = 0, the last at `duration`).
///
/// Bounded: at most [`limits::MAX_SAMPLES`] samples and [`MAX_STEPS`] integrator steps; stops
/// early on stiffness or divergence.
pub fn simulate(
    dynamics: Dynamics,
    start: State,
    duration: f64,
    interval: f64,
) -> Result<Vec<Sample>, DynamicsError> {
    simulate_until(dynamics, start, duration, interval, || false)
}

/// [`simulate`], also stopping with [`DynamicsError::Interrupted`] as soon as `stop()` says so
/// (checked before each sample; the command line passes its Ctrl C flag).
pub fn simulate_until(
    dynamics: Dynamics,
    start: State,
    duration: f64,
    interval: f64,
    stop: impl Fn() -> bool,
) -> Result<Vec<Sample>, DynamicsError> {
    let samples = (duration / interval).ceil().max(0.0);
    if !(samples <= limits::MAX_SAMPLES as f64) {
        return Err(DynamicsError::TooManySamples { samples });
    }
    let count = samples as usize;
    let mut integrator = Integrator::new(dynamics, start);
    let mut out = Vec::with_capacity(count + 1);
    out.push(integrator.sample());
    for i in 1..=count {
        if stop() {
            return Err(DynamicsError::Interrupted);
        }
        let t = (i as f64 * interval).min(duration);
        integrator.try_advance_to(t)?;
        out.push(integrator.sample());
    }
    Ok(out)
}
