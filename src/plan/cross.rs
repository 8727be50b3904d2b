//! Singular transitions: a PD reference from the start out across the singularity curve and
//! back (a reflection at the curve, paper Fig. 8), searched on grids and refined by
//! Nelder–Mead, every candidate checked by simulating it.

use super::region::inside;
use super::{end_mode, mode_pose};
use crate::model::dynamics::{Dynamics, Keyframe, Params, Reference, State, simulate};
use crate::model::singular::real_count;
use crate::model::{Design, math};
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
    let speed = math::hypot(last.y_dot, scale * last.phi_dot);
    let error = math::hypot(last.l1 - start[0], last.l2 - start[1]);
    let mode = end_mode(design, start, [last.l1, last.l2], [last.y, last.phi])?;
    Some((mode, error, speed))
}

/// The directions, overshoots (fractions of the design's size) and turn times of the first,
/// coarse grid, tried before anything else (most requests are met there).
const COARSE: (usize, &[f64], &[f64]) = (36, &[0.02, 0.05, 0.1], &[0.4, 0.25, 0.6]);
/// The wider, finer grid tried when the coarse one has no success (its coarse points are not
/// simulated again).
const WIDE: (usize, &[f64], &[f64]) = (72, &[0.02, 0.05, 0.1, 0.15, 0.25], &[0.25, 0.4, 0.6, 0.9]);
/// Grid points that start a Nelder–Mead refinement when neither grid has a success.
pub const REFINE_STARTS: usize = 8;
/// Simulations per Nelder–Mead refinement.
pub const REFINE_EVALUATIONS: usize = 30;

/// What a search that found nothing tried.
#[derive(Debug, Clone, PartialEq)]
pub struct Searched {
    /// Reflections simulated in all.
    pub candidates: usize,
    /// Of which on the coarse and wide grids.
    pub grid: usize,
    /// Of which by Nelder–Mead refinement from the grid points closest to the goal mode.
    pub refined: usize,
    /// Modes the settled candidates ended in.
    pub reached: Vec<usize>,
    /// Candidates that did not come to rest near the start lengths.
    pub unsettled: usize,
}

/// One reflection: direction (rad), distance to the curve, overshoot (m), turn point, turn time.
#[derive(Debug, Clone, Copy)]
struct Candidate {
    angle: f64,
    exit: f64,
    overshoot: f64,
    turn: [f64; 2],
    t1: f64,
}

impl Candidate {
    fn new(design: &Design, start: [f64; 2], angle: f64, overshoot: f64, t1: f64) -> Option<Self> {
        let u = [math::cos(angle), math::sin(angle)];
        let exit = exit_point(design, start, u)?;
        let reach = exit + overshoot;
        let turn = [start[0] + u[0] * reach, start[1] + u[1] * reach];
        (turn[0] > 0.0 && turn[1] > 0.0).then_some(Candidate {
            angle,
            exit,
            overshoot,
            turn,
            t1,
        })
    }
}

/// A simulated candidate: (end mode, joint error, speed) when the end could be judged, and a
/// score, 0 for a success and otherwise larger the farther the end is from a settled robot in
/// the goal mode.
#[derive(Debug, Clone, Copy)]
struct Outcome {
    end: Option<(usize, f64, f64)>,
    score: f64,
}

struct Search<'a> {
    design: &'a Design,
    start: [f64; 2],
    from: usize,
    to: usize,
    params: Params,
    goal: [f64; 2],
}

impl Search<'_> {
    fn settled(&self, end: Option<(usize, f64, f64)>) -> bool {
        end.is_some_and(|(_, e, v)| e < JOINT_TOLERANCE * self.design.scale() && v < SETTLED_SPEED)
    }

    fn ok(&self, end: Option<(usize, f64, f64)>) -> bool {
        self.settled(end) && end.is_some_and(|(m, _, _)| m == self.to)
    }

    fn run(&self, c: &Candidate) -> Outcome {
        let scale = self.design.scale();
        let reference = reflection(self.start, c.turn, c.t1);
        let Some(pose) = mode_pose(self.design, self.start, self.from) else {
            return Outcome {
                end: None,
                score: f64::INFINITY,
            };
        };
        let state = State {
            y: pose[0],
            phi: pose[1],
            y_dot: 0.0,
            phi_dot: 0.0,
        };
        let dynamics = Dynamics::new(*self.design, self.params, reference, &state);
        let Some(last) = simulate(dynamics, state, 2.0 * c.t1 + SETTLE, 0.01)
            .ok()
            .and_then(|s| s.last().copied())
        else {
            return Outcome {
                end: None,
                score: f64::INFINITY,
            };
        };
        let speed = math::hypot(last.y_dot, scale * last.phi_dot);
        let error = math::hypot(last.l1 - self.start[0], last.l2 - self.start[1]);
        let end = end_mode(
            self.design,
            self.start,
            [last.l1, last.l2],
            [last.y, last.phi],
        )
        .map(|m| (m, error, speed));
        if self.ok(end) {
            return Outcome { end, score: 0.0 };
        }
        // Distance of the final pose from the goal mode's pose at the start (in metres, phi
        // scaled by the design's size), plus how far it is from settling.
        let d = math::hypot(last.y - self.goal[0], scale * (last.phi - self.goal[1]));
        let unsettled = (error / (JOINT_TOLERANCE * scale) - 1.0).max(0.0) + speed;
        Outcome {
            end,
            score: 1e-6 + d + scale * unsettled,
        }
    }

    fn grid(
        &self,
        (directions, overshoots, turn_times): (usize, &[f64], &[f64]),
        skip: Option<(usize, &[f64], &[f64])>,
    ) -> Vec<Candidate> {
        let scale = self.design.scale();
        let on = |g: (usize, &[f64], &[f64]), k: usize, o: f64, t: f64| {
            (k * g.0).is_multiple_of(directions) && g.1.contains(&o) && g.2.contains(&t)
        };
        let mut out = Vec::new();
        for k in 0..directions {
            let angle = std::f64::consts::TAU * k as f64 / directions as f64;
            for &o in overshoots {
                for &t1 in turn_times {
                    if skip.is_some_and(|g| on(g, k, o, t1)) {
                        continue;
                    }
                    if let Some(c) = Candidate::new(self.design, self.start, angle, o * scale, t1) {
                        out.push(c);
                    }
                }
            }
        }
        out
    }

    /// Nelder–Mead on (direction, overshoot, turn time) from `c`, stopping at the first
    /// success; every simulated candidate is returned.
    fn refine(&self, c: Candidate) -> Vec<(Candidate, Outcome)> {
        let scale = self.design.scale();
        let mut tried = Vec::new();
        let eval = |x: [f64; 3], tried: &mut Vec<(Candidate, Outcome)>| -> f64 {
            let o = x[1].clamp(0.005 * scale, 0.4 * scale);
            let t = x[2].clamp(0.15, 1.2);
            match Candidate::new(self.design, self.start, x[0], o, t) {
                Some(c) => {
                    let out = self.run(&c);
                    tried.push((c, out));
                    out.score
                }
                None => f64::INFINITY,
            }
        };
        let x0 = [c.angle, c.overshoot, c.t1];
        let steps = [2.5f64.to_radians(), 0.025 * scale, 0.1];
        let mut simplex: Vec<([f64; 3], f64)> = Vec::with_capacity(4);
        for i in 0..4 {
            let mut x = x0;
            if i > 0 {
                x[i - 1] += steps[i - 1];
            }
            let f = eval(x, &mut tried);
            if f == 0.0 {
                return tried;
            }
            simplex.push((x, f));
        }
        let mix = |a: [f64; 3], b: [f64; 3], t: f64| {
            [
                a[0] + t * (b[0] - a[0]),
                a[1] + t * (b[1] - a[1]),
                a[2] + t * (b[2] - a[2]),
            ]
        };
        while tried.len() < REFINE_EVALUATIONS {
            simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
            let centroid = {
                let mut m = [0.0; 3];
                for (x, _) in &simplex[..3] {
                    for (mj, xj) in m.iter_mut().zip(x) {
                        *mj += xj / 3.0;
                    }
                }
                m
            };
            let worst = simplex[3];
            let reflected = mix(worst.0, centroid, 2.0);
            let fr = eval(reflected, &mut tried);
            if fr == 0.0 {
                break;
            }
            if fr < simplex[0].1 {
                let expanded = mix(worst.0, centroid, 3.0);
                let fe = eval(expanded, &mut tried);
                if fe == 0.0 {
                    break;
                }
                simplex[3] = if fe < fr {
                    (expanded, fe)
                } else {
                    (reflected, fr)
                };
            } else if fr < simplex[2].1 {
                simplex[3] = (reflected, fr);
            } else {
                let contracted = mix(worst.0, centroid, 0.5);
                let fc = eval(contracted, &mut tried);
                if fc == 0.0 {
                    break;
                }
                if fc < worst.1 {
                    simplex[3] = (contracted, fc);
                } else {
                    let best = simplex[0].0;
                    for v in simplex.iter_mut().skip(1) {
                        v.0 = mix(best, v.0, 0.5);
                        v.1 = eval(v.0, &mut tried);
                    }
                    if simplex.iter().any(|v| v.1 == 0.0) {
                        break;
                    }
                }
            }
        }
        tried
    }
}

/// Searches reflections from `start` in mode `from` that end settled in mode `to`, in stages
/// that stop at the first with a success: a coarse grid (36 directions × 3 overshoots × 3 turn
/// times), a wider and finer one (72 × 5 × 4), then Nelder–Mead on direction, overshoot and
/// turn time from the [`REFINE_STARTS`] grid points whose ends come closest to a settled robot
/// in the goal mode. The accepted reflection has the shortest reference path. `Err` says what
/// was tried: a finite search, not a proof that no crossing exists.
pub fn plan_crossing(
    design: &Design,
    start: [f64; 2],
    from: usize,
    to: usize,
) -> Result<CrossPlan, Searched> {
    let goal = mode_pose(design, start, to).unwrap_or([f64::NAN; 2]);
    let search = Search {
        design,
        start,
        from,
        to,
        params: params(),
        goal,
    };
    let mut tried: Vec<(Candidate, Outcome)> = Vec::new();
    let mut grid = 0;
    let mut refined = 0;
    for stage in 0..3 {
        let new: Vec<(Candidate, Outcome)> = match stage {
            0 | 1 => {
                let candidates = if stage == 0 {
                    search.grid(COARSE, None)
                } else {
                    search.grid(WIDE, Some(COARSE))
                };
                grid += candidates.len();
                candidates.par_iter().map(|c| (*c, search.run(c))).collect()
            }
            _ => {
                let mut order: Vec<usize> = (0..tried.len())
                    .filter(|&i| tried[i].1.score.is_finite())
                    .collect();
                order.sort_by(|&a, &b| tried[a].1.score.total_cmp(&tried[b].1.score));
                let seeds: Vec<Candidate> = order
                    .iter()
                    .take(REFINE_STARTS)
                    .map(|&i| tried[i].0)
                    .collect();
                let out: Vec<(Candidate, Outcome)> = seeds
                    .par_iter()
                    .flat_map_iter(|c| search.refine(*c))
                    .collect();
                refined += out.len();
                out
            }
        };
        tried.extend(new);
        if tried.iter().any(|(_, o)| o.score == 0.0) {
            break;
        }
    }
    let successes = tried.iter().filter(|(_, o)| o.score == 0.0).count();
    let best = tried
        .iter()
        .filter(|(_, o)| o.score == 0.0)
        .min_by(|a, b| (a.0.exit + a.0.overshoot).total_cmp(&(b.0.exit + b.0.overshoot)));
    let Some(&(c, outcome)) = best else {
        let mut reached: Vec<usize> = tried
            .iter()
            .filter(|(_, o)| search.settled(o.end))
            .filter_map(|(_, o)| o.end.map(|e| e.0))
            .collect();
        reached.sort_unstable();
        reached.dedup();
        let unsettled = tried.iter().filter(|(_, o)| !search.settled(o.end)).count();
        return Err(Searched {
            candidates: tried.len(),
            grid,
            refined,
            reached,
            unsettled,
        });
    };
    let (end_mode, end_joint_error, end_speed) = outcome.end.unwrap_or_default();
    Ok(CrossPlan {
        direction: c.angle.rem_euclid(std::f64::consts::TAU),
        crossing: [
            start[0] + math::cos(c.angle) * c.exit,
            start[1] + math::sin(c.angle) * c.exit,
        ],
        turn: c.turn,
        overshoot: c.overshoot,
        turn_time: c.t1,
        duration: 2.0 * c.t1 + SETTLE,
        params: search.params,
        reference: reflection(start, c.turn, c.t1),
        end_mode,
        end_joint_error,
        end_speed,
        candidates: tried.len(),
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
