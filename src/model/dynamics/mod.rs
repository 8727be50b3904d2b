//! PD-controlled dynamics of the robot (paper section 5; docs/model.md, "The model and its
//! assumptions").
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

mod integrator;
mod reference;

pub use integrator::{Integrator, Tolerance, simulate, simulate_until};
pub use reference::{Keyframe, Reference, ReferenceError};

use super::design::Design;
use super::ik;
use super::limits;
use super::math;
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

    /// Checks every parameter against its range in [`limits`] (docs/ranges.md, "Valid ranges");
    /// the window's number boxes, the scene format and the command line all go through here.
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
                        "is outside its valid range {} to {} {}; give a value in that range (docs/ranges.md)",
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
        let (s, c) = math::sin_cos(x.phi);
        // l' = J q' with J = dl/dq (rows: actuators, columns: y and phi).
        let [[j11, j12], [j21, j22]] = ik::jacobian(&self.design, x.y, x.phi);
        let jacobian = Matrix2::new(j11, j12, j21, j22);
        let q_dot = Vector2::new(x.y_dot, x.phi_dot);
        let (l1, l2) = ik::inverse(&self.design, x.y, x.phi);
        let l_dot = jacobian * q_dot;
        // The PD laws F_i = kp (l_i_ref - l_i) - kd l_i'.
        let force = (Vector2::from(self.reference_at(t)) - Vector2::new(l1, l2)) * kp - l_dot * kd;
        // The right-hand side of the Lagrange equations in the header: Coriolis, gravity and
        // friction, plus the actuator forces mapped to generalised forces, J^T F.
        let bias = Vector2::new(
            m * d * s * x.phi_dot * x.phi_dot - (m + ms) * g - cf * x.y_dot,
            -m * g * d * c,
        );
        let rhs = bias + jacobian.transpose() * force;
        // M(q) q'' = rhs with the mass matrix, symmetric positive definite: Cholesky.
        let mass_matrix = Matrix2::new(m + ms, m * d * c, m * d * c, m * d * d + inertia);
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
        let (s, c) = math::sin_cos(x.phi);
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
