//! The adaptive Dormand-Prince 5(4) integrator of [`Dynamics`] and the sampled simulation
//! built on it.

use super::{Dynamics, DynamicsError, MAX_STEPS, MIN_STEP, Sample, State};
use crate::model::{fk, ik, limits, math};

/// Tolerances of the adaptive integrator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    /// Relative tolerance per step.
    pub relative: f64,
    /// Absolute tolerance per step.
    pub absolute: f64,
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
                    (0.9 * math::pow(err, -0.2)).clamp(0.2, 5.0)
                };
                if !last || grow < 1.0 {
                    self.h = h * grow;
                }
            } else {
                // Rejected (a NaN error counts as rejected): shrink, or give up when too small.
                let shrink = (0.9 * math::pow(err, -0.2)).clamp(0.1, 1.0);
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
            phi: fk::wrap_angle(s.phi),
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
