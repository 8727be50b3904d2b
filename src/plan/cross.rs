//! Singular transitions: a PD reference from the start out across the singularity curve and
//! back (a reflection at the curve, paper Fig. 8), found among a fixed set of candidates and
//! checked by simulating each.

use super::region::inside;
use super::{end_mode, mode_pose};
use crate::model::Design;
use crate::model::dynamics::{Dynamics, Keyframe, Params, Reference, State, simulate};
use crate::model::singular::real_count;
use rayon::prelude::*;

/// A planned reflection and its simulated verification.
#[derive(Debug, Clone)]
pub struct CrossPlan {
    /// Direction of the reflection in the joint plane, radians from the l1 axis.
    pub direction: f64,
    /// Where the straight line from the start leaves R4 (on the singularity curve).
    pub crossing: [f64; 2],
    /// Where the reference turns back, `overshoot` beyond the curve.
    pub turn: [f64; 2],
    /// Distance beyond the curve, m.
    pub overshoot: f64,
    /// Time of the turn, s (the reference is back at the start at twice this).
    pub turn_time: f64,
    /// Simulated duration, s.
    pub duration: f64,
    /// Dynamics parameters of the simulation.
    pub params: Params,
    /// The PD reference keyframes.
    pub reference: Reference,
    /// Mode (1..=4) the simulated robot ends in, judged at the start's lengths.
    pub end_mode: usize,
    /// Distance of the final joint lengths from the start's, m (the PD steady-state error).
    pub end_joint_error: f64,
    /// Final speed `sqrt(y'^2 + (scale phi')^2)`, m/s.
    pub end_speed: f64,
    /// Candidates simulated.
    pub candidates: usize,
    /// Candidates that ended settled in the requested mode.
    pub successes: usize,
}

/// Where the ray from `s` along `u` first leaves R4 across the singularity curve, or `None`
/// when it reaches zero length (or goes far) first.
fn exit_point(design: &Design, s: [f64; 2], u: [f64; 2]) -> Option<f64> {
    let scale = design.scale();
    let step = 2e-3 * scale;
    let p = |t: f64| [s[0] + u[0] * t, s[1] + u[1] * t];
    let mut t = 0.0;
    while t < 4.0 * scale {
        let next = t + step;
        let q = p(next);
        if q[0] <= 0.0 || q[1] <= 0.0 {
            return None;
        }
        if real_count(design, q[0], q[1]) != 4 {
            let (mut a, mut b) = (t, next);
            for _ in 0..50 {
                let m = 0.5 * (a + b);
                if inside(design, p(m)) {
                    a = m;
                } else {
                    b = m;
                }
            }
            return Some(b);
        }
        t = next;
    }
    None
}

/// Settling time after the reference returns to the start, s.
pub const SETTLE: f64 = 3.0;
/// Final speed below which the robot counts as settled, m/s.
pub const SETTLED_SPEED: f64 = 1e-3;
/// Largest final joint error (relative to the design's size) accepted: the PD laws leave a
/// steady-state error under gravity.
pub const JOINT_TOLERANCE: f64 = 0.1;

/// The dynamics parameters of a planned crossing: the scene defaults without friction, as in
/// the paper's Fig. 8.
pub fn params() -> Params {
    Params {
        friction: 0.0,
        ..Params::default()
    }
}

/// The outcome of simulating one reflection from mode `from`: (end mode, joint error, speed).
pub fn simulate_reflection(
    design: &Design,
    start: [f64; 2],
    from: usize,
    reference: &Reference,
    duration: f64,
    params: Params,
) -> Option<(usize, f64, f64)> {
    let pose = mode_pose(design, start, from)?;
    let state = State {
        y: pose[0],
        phi: pose[1],
        y_dot: 0.0,
        phi_dot: 0.0,
    };
    let dynamics = Dynamics::new(*design, params, reference.clone(), &state);
    let samples = simulate(dynamics, state, duration, 0.01).ok()?;
    let last = samples.last()?;
    let scale = design.scale();
    let speed = last.y_dot.hypot(scale * last.phi_dot);
    let error = (last.l1 - start[0]).hypot(last.l2 - start[1]);
    let mode = end_mode(design, start, [last.l1, last.l2], [last.y, last.phi])?;
    Some((mode, error, speed))
}

/// Searches reflections from `start` in mode `from` that end settled in mode `to`; the
/// accepted one has the shortest reference path. `Err` carries the number of candidates, the
/// modes the settled ones ended in, and how many did not settle back at the start.
pub fn plan_crossing(
    design: &Design,
    start: [f64; 2],
    from: usize,
    to: usize,
) -> Result<CrossPlan, (usize, Vec<usize>, usize)> {
    let scale = design.scale();
    let directions = 36;
    let overshoots = [0.02, 0.05, 0.1];
    let turn_times = [0.4, 0.25, 0.6];
    let params = params();
    let mut candidates = Vec::new();
    for k in 0..directions {
        let angle = std::f64::consts::TAU * k as f64 / directions as f64;
        let u = [angle.cos(), angle.sin()];
        let Some(exit) = exit_point(design, start, u) else {
            continue;
        };
        for &o in &overshoots {
            let reach = exit + o * scale;
            let turn = [start[0] + u[0] * reach, start[1] + u[1] * reach];
            if turn[0] <= 0.0 || turn[1] <= 0.0 {
                continue;
            }
            for &t1 in &turn_times {
                candidates.push((angle, exit, o * scale, turn, t1));
            }
        }
    }
    let outcomes: Vec<_> = candidates
        .par_iter()
        .map(|&(_, _, _, turn, t1)| {
            let reference = reflection(start, turn, t1);
            simulate_reflection(design, start, from, &reference, 2.0 * t1 + SETTLE, params)
        })
        .collect();
    let settled = |o: &Option<(usize, f64, f64)>| {
        o.is_some_and(|(_, e, v)| e < JOINT_TOLERANCE * scale && v < SETTLED_SPEED)
    };
    let ok = |o: &Option<(usize, f64, f64)>| settled(o) && o.is_some_and(|(m, _, _)| m == to);
    let successes = outcomes.iter().filter(|o| ok(o)).count();
    let best = (0..candidates.len())
        .filter(|&i| ok(&outcomes[i]))
        .min_by(|&a, &b| {
            let length = |i: usize| candidates[i].1 + candidates[i].2;
            length(a).total_cmp(&length(b))
        });
    let Some(i) = best else {
        let mut reached: Vec<usize> = outcomes
            .iter()
            .filter(|o| settled(o))
            .flatten()
            .map(|o| o.0)
            .collect();
        reached.sort_unstable();
        reached.dedup();
        let unsettled = outcomes.iter().filter(|o| !settled(o)).count();
        return Err((candidates.len(), reached, unsettled));
    };
    let (direction, exit, overshoot, turn, t1) = candidates[i];
    let (end_mode, end_joint_error, end_speed) = outcomes[i].unwrap_or_default();
    Ok(CrossPlan {
        direction,
        crossing: [
            start[0] + direction.cos() * exit,
            start[1] + direction.sin() * exit,
        ],
        turn,
        overshoot,
        turn_time: t1,
        duration: 2.0 * t1 + SETTLE,
        params,
        reference: reflection(start, turn, t1),
        end_mode,
        end_joint_error,
        end_speed,
        candidates: candidates.len(),
        successes,
    })
}

/// The reference `start -> turn` in `t1` seconds and back in as long.
fn reflection(start: [f64; 2], turn: [f64; 2], t1: f64) -> Reference {
    let k = |t: f64, p: [f64; 2]| Keyframe {
        t,
        l1: p[0],
        l2: p[1],
    };
    Reference::new(vec![k(0.0, start), k(t1, turn), k(2.0 * t1, start)]).unwrap_or_default()
}
