//! Planning a change of assembly mode (the paper's future work): at a joint point inside R4,
//! take real assembly mode `I` to mode `J` either without crossing a singularity, by a loop
//! that encircles the right quadruple point ([`encircle`]), or by crossing the singularity
//! curve with a PD reference reflected at it, the robot's inertia carrying it into the other
//! mode ([`cross`]). Every plan is verified before it is returned: a loop by the tracker, a
//! crossing by simulating it. The result is a [`Scene`] that `record` animates and
//! `track`/`simulate` confirm.
//!
//! Modes are numbered `1..=4` among the real solutions at the start in the canonical order of
//! [`fk::solve`], as in a scene's `[start] mode`.

pub mod cross;
pub mod encircle;
pub mod region;

pub use cross::CrossPlan;
pub use encircle::{LoopPlan, point_name};

use crate::model::dynamics::{Keyframe, Params, Reference};
use crate::model::math;
use crate::model::singular::{self, real_count};
use crate::model::tracking::Tracker;
use crate::model::{Design, Solution, assembly, fk};
use crate::scene::{Animation, Caption, Motion, Scene, Start};

/// How a mode change may be made.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum Via {
    /// Only by a loop around a quadruple point (no singularity crossed).
    Encircle,
    /// Only by crossing the singularity curve under PD control.
    Cross,
    /// A loop when one exists, else a crossing.
    #[default]
    Any,
}

/// Why no plan was made; each message says what is wrong and what can be done instead.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// The start is outside R4.
    #[error(
        "({l1}, {l2}) lies outside R4: the robot has no real assembly mode there; start from lengths inside the singularity curve"
    )]
    OutsideR4 {
        /// Start length 1.
        l1: f64,
        /// Start length 2.
        l2: f64,
    },
    /// The start is (next to) a quadruple point, where four modes coincide.
    #[error(
        "the start lies {distance:.1e} m from {point}, where four assembly modes coincide and cannot be told apart; start a little away from it"
    )]
    AtQuadruplePoint {
        /// The quadruple point.
        point: &'static str,
        /// Distance from it, m.
        distance: f64,
    },
    /// A mode number is not 1 to 4.
    #[error("{which} mode {value} does not exist: give a real assembly mode from 1 to 4")]
    BadMode {
        /// `from` or `to`.
        which: &'static str,
        /// The number given.
        value: usize,
    },
    /// Start and goal are the same mode.
    #[error("from and to are both AM{0}: there is nothing to change; give two different modes")]
    SameMode(usize),
    /// No quadruple point is inside R4.
    #[error(
        "neither lambda_0 nor lambda_pi lies inside R4 for this design (lambda_0 margin = {lambda_0_margin:.4}, lambda_pi margin = {lambda_pi_margin:.4}; a point can be encircled only when its margin is positive): no loop of real configurations changes the assembly mode, so AM{from} and AM{to} can only be exchanged by crossing the singularity curve"
    )]
    NoEnclosable {
        /// `lambda_0`'s margin.
        lambda_0_margin: f64,
        /// `lambda_pi`'s margin.
        lambda_pi_margin: f64,
        /// Start mode.
        from: usize,
        /// Goal mode.
        to: usize,
    },
    /// The enclosable point swaps another pair.
    #[error(
        "for this design {point} can be encircled and swaps AM{} and AM{} at this point (checked by the tracker); AM{from} and AM{to} can only be exchanged by crossing the singularity curve",
        swapped[0], swapped[1]
    )]
    WrongPair {
        /// The quadruple point.
        point: &'static str,
        /// The pair its loop swaps.
        swapped: [usize; 2],
        /// Start mode.
        from: usize,
        /// Goal mode.
        to: usize,
    },
    /// A loop around an enclosable point could not be built or verified.
    #[error("no verified loop around {point}: {why}")]
    LoopFailed {
        /// The quadruple point.
        point: &'static str,
        /// What went wrong.
        why: String,
    },
    /// No circle around the enclosable point passed the dense test.
    #[error(
        "no circle around {point} has all its samples inside R4 among the {circles} tested (radii {largest:.1e} m down to {smallest:.1e} m, 4096 samples each): with margin {margin:.3e}, R4 around {point} is too thin for a loop this planner can verify; a loop the window could show needs a radius of at least {visible:.1e} m"
    )]
    TooThin {
        /// The quadruple point.
        point: &'static str,
        /// Its margin.
        margin: f64,
        /// Circles tested.
        circles: usize,
        /// Largest radius tested, m.
        largest: f64,
        /// Smallest radius tested, m.
        smallest: f64,
        /// The smallest radius the window shows ([`encircle::visible_radius`]), m.
        visible: f64,
    },
    /// No simulated reflection ended in the goal mode: a finite search, not a proof.
    #[error(
        "no crossing found among {candidates} simulated reflections ({grid} on grids of up to 72 directions x 5 overshoots x 4 turn times, {refined} by Nelder-Mead from the grid points closest to AM{to}): none ended settled in AM{to} (those that settled back at the start ended in {reached:?}; {unsettled} did not settle there); this search is finite and does not prove that no crossing from this point exists"
    )]
    NoCrossing {
        /// Candidates simulated.
        candidates: usize,
        /// Of which on the grids.
        grid: usize,
        /// Of which by Nelder–Mead refinement.
        refined: usize,
        /// Modes the settled candidates ended in.
        reached: Vec<usize>,
        /// Candidates that did not come to rest near the start lengths.
        unsettled: usize,
        /// Start mode.
        from: usize,
        /// Goal mode.
        to: usize,
    },
    /// Neither a loop nor a crossing works.
    #[error("no loop: {encircle}; and no crossing: {cross}")]
    Neither {
        /// Why no loop.
        encircle: Box<PlanError>,
        /// Why no crossing.
        cross: Box<PlanError>,
    },
}

/// How the planned change is made.
#[derive(Debug, Clone)]
pub enum Method {
    /// A loop around a quadruple point.
    Loop(LoopPlan),
    /// A reflection at the singularity curve.
    Cross(CrossPlan),
}

/// A verified plan.
#[derive(Debug, Clone)]
pub struct Plan {
    /// Start joint point.
    pub start: [f64; 2],
    /// Start mode, 1..=4.
    pub from: usize,
    /// Goal mode, 1..=4.
    pub to: usize,
    /// The loop or the crossing, with its verification.
    pub method: Method,
    /// Why no loop was used, when `Via::Any` fell back to a crossing.
    pub loop_refusal: Option<PlanError>,
    /// The scene that shows it.
    pub scene: Scene,
}

impl Plan {
    /// The plan that takes `start` from mode `from` to mode `to` by `method`, with the scene
    /// that shows it.
    fn new(design: &Design, start: [f64; 2], from: usize, to: usize, method: Method) -> Plan {
        let scene = match &method {
            Method::Loop(plan) => loop_scene(design, start, from, to, plan),
            Method::Cross(plan) => cross_scene(design, start, from, to, plan),
        };
        Plan {
            start,
            from,
            to,
            method,
            loop_refusal: None,
            scene,
        }
    }
}

/// Canonical indices of the real solutions, in order: mode `m` is `real_indices(..)[m - 1]`.
pub fn real_indices(solutions: &[Solution; 6]) -> Vec<usize> {
    (0..6).filter(|&i| solutions[i].real).collect()
}

/// `"AM3"`.
pub fn mode_name(mode: usize) -> String {
    format!("AM{mode}")
}

/// The pose `[y, phi]` of real mode `mode` (1..=4) at `l`.
pub fn mode_pose(design: &Design, l: [f64; 2], mode: usize) -> Option<[f64; 2]> {
    let solutions = fk::solve(design, l[0], l[1]).solutions;
    let i = *real_indices(&solutions).get(mode.checked_sub(1)?)?;
    Some([solutions[i].y.re, solutions[i].phi.re])
}

/// The mode (1..=4) at `start` of a robot resting at pose `pose` with lengths `end` near
/// `start`: the pose is carried back to `start` along the straight segment by the tracker
/// (see [`assembly::changed_between`]). `None` if it does not arrive as a real mode.
pub fn end_mode(design: &Design, start: [f64; 2], end: [f64; 2], pose: [f64; 2]) -> Option<usize> {
    let mut tracker = Tracker::new(*design, end[0], end[1]);
    let i = assembly::nearest(tracker.solutions(), pose[0], pose[1]);
    tracker.move_to(start[0], start[1]);
    let carried = tracker.solutions()[i];
    if !carried.real || tracker.forced_steps() > 0 {
        return None;
    }
    let canonical = fk::solve(design, start[0], start[1]).solutions;
    let k = assembly::nearest(&canonical, carried.y.re, carried.phi.re);
    real_indices(&canonical)
        .iter()
        .position(|&r| r == k)
        .map(|m| m + 1)
}

/// Checks the request: start inside R4, modes in 1..=4 and different.
pub fn check_request(
    design: &Design,
    start: [f64; 2],
    from: usize,
    to: usize,
) -> Result<(), PlanError> {
    let [l1, l2] = start;
    let real = fk::solve(design, l1, l2).real_count;
    if !(l1.is_finite() && l2.is_finite() && l1 > 0.0 && l2 > 0.0)
        || real_count(design, l1, l2) != 4
        || real != 4
    {
        return Err(PlanError::OutsideR4 { l1, l2 });
    }
    for q in [singular::lambda_0(design), singular::lambda_pi(design)] {
        let d = math::hypot(l1 - q.l1, l2 - q.l2);
        if d < 1e-3 * design.scale() {
            return Err(PlanError::AtQuadruplePoint {
                point: point_name(q.kind),
                distance: d,
            });
        }
    }
    for (which, value) in [("from", from), ("to", to)] {
        if !(1..=4).contains(&value) {
            return Err(PlanError::BadMode { which, value });
        }
    }
    if from == to {
        return Err(PlanError::SameMode(from));
    }
    Ok(())
}

/// Plans a loop from `start` that takes mode `from` to mode `to` without crossing a
/// singularity, verified by the tracker (the request is checked first, [`check_request`]).
fn plan_loop(design: &Design, start: [f64; 2], from: usize, to: usize) -> Result<Plan, PlanError> {
    let points = encircle::enclosable(design);
    if points.is_empty() {
        return Err(PlanError::NoEnclosable {
            lambda_0_margin: singular::lambda_0(design).margin,
            lambda_pi_margin: singular::lambda_pi(design).margin,
            from,
            to,
        });
    }
    let mut refusal = None;
    for point in points {
        match encircle::loop_around(design, start, point) {
            Ok(plan) => {
                let mut pair = plan.swapped;
                pair.sort_unstable();
                let mut asked = [from, to];
                asked.sort_unstable();
                if pair == asked {
                    return Ok(Plan::new(design, start, from, to, Method::Loop(plan)));
                }
                refusal = Some(PlanError::WrongPair {
                    point: point_name(point.kind),
                    swapped: pair,
                    from,
                    to,
                });
            }
            Err(e) => refusal = Some(e),
        }
    }
    Err(refusal.unwrap_or(PlanError::SameMode(from)))
}

/// Plans a crossing from `start` that takes mode `from` to mode `to`, verified by simulation
/// (the request is checked first, [`check_request`]).
fn plan_cross(design: &Design, start: [f64; 2], from: usize, to: usize) -> Result<Plan, PlanError> {
    match cross::plan_crossing(design, start, from, to) {
        Ok(plan) => Ok(Plan::new(design, start, from, to, Method::Cross(plan))),
        Err(searched) => Err(PlanError::NoCrossing {
            candidates: searched.candidates,
            grid: searched.grid,
            refined: searched.refined,
            reached: searched.reached,
            unsettled: searched.unsettled,
            from,
            to,
        }),
    }
}

/// Plans `from -> to` at `start` as `via` allows; `Via::Any` prefers a loop.
pub fn plan(
    design: &Design,
    start: [f64; 2],
    from: usize,
    to: usize,
    via: Via,
) -> Result<Plan, PlanError> {
    check_request(design, start, from, to)?;
    match via {
        Via::Encircle => plan_loop(design, start, from, to),
        Via::Cross => plan_cross(design, start, from, to),
        Via::Any => match plan_loop(design, start, from, to) {
            Ok(p) => Ok(p),
            Err(encircle) => match plan_cross(design, start, from, to) {
                Ok(mut p) => {
                    p.loop_refusal = Some(encircle);
                    Ok(p)
                }
                Err(cross) => Err(PlanError::Neither {
                    encircle: Box::new(encircle),
                    cross: Box::new(cross),
                }),
            },
        },
    }
}

/// Advice for a refusal of `via`, checked before it is given: the other way of changing the
/// mode, actually planned (and so verified) from the same start. `None` when that does not
/// work, or when nothing else applies (`Via::Any` has tried both).
pub fn checked_hint(
    design: &Design,
    start: [f64; 2],
    from: usize,
    to: usize,
    via: Via,
    error: &PlanError,
) -> Option<String> {
    check_request(design, start, from, to).ok()?;
    match (via, error) {
        (
            Via::Encircle,
            PlanError::NoEnclosable { .. }
            | PlanError::WrongPair { .. }
            | PlanError::LoopFailed { .. }
            | PlanError::TooThin { .. },
        ) => {
            let p = plan_cross(design, start, from, to).ok()?;
            let Method::Cross(c) = &p.method else {
                return None;
            };
            Some(format!(
                "`--via cross` works from this point (checked by simulation: a reflection towards {:.1} deg ends settled in AM{to})",
                c.direction.to_degrees()
            ))
        }
        (Via::Cross, PlanError::NoCrossing { .. }) => {
            let p = plan_loop(design, start, from, to).ok()?;
            let Method::Loop(l) = &p.method else {
                return None;
            };
            Some(format!(
                "`--via encircle` works from this point (checked by the tracker: a loop around {} swaps AM{from} and AM{to})",
                point_name(l.point.kind)
            ))
        }
        _ => None,
    }
}

/// Seconds the circle takes in a planned loop's scene.
pub const CIRCLE_SECONDS: f64 = 4.0;

fn length(points: &[[f64; 2]]) -> f64 {
    points
        .windows(2)
        .map(|w| math::hypot(w[1][0] - w[0][0], w[1][1] - w[0][1]))
        .sum()
}

/// Keyframes along `points` from time `t0` over `seconds`, times proportional to arc length
/// (the first point is not repeated).
fn timed(points: &[[f64; 2]], t0: f64, seconds: f64, out: &mut Vec<Keyframe>) {
    let total = length(points);
    let mut s = 0.0;
    for w in points.windows(2) {
        let step = math::hypot(w[1][0] - w[0][0], w[1][1] - w[0][1]);
        if step == 0.0 {
            continue;
        }
        s += step;
        out.push(Keyframe {
            t: t0 + seconds * s / total,
            l1: w[1][0],
            l2: w[1][1],
        });
    }
}

fn loop_scene(design: &Design, start: [f64; 2], from: usize, to: usize, plan: &LoopPlan) -> Scene {
    let name = point_name(plan.point.kind);
    // Captions are drawn with the views' fonts, which have the Greek letters and arrows.
    let symbol = match plan.point.kind {
        crate::model::singular::QuadrupleKind::Lambda0 => "λ₀",
        crate::model::singular::QuadrupleKind::LambdaPi => "λπ",
    };
    let circumference = std::f64::consts::TAU * plan.radius;
    let speed = circumference / CIRCLE_SECONDS;
    let approach_length = length(&plan.approach);
    let approach_seconds = if approach_length == 0.0 {
        0.0
    } else {
        (approach_length / speed).clamp(1.0, 3.0)
    };
    let hold = 0.5;
    let mut keys = vec![
        Keyframe {
            t: 0.0,
            l1: start[0],
            l2: start[1],
        },
        Keyframe {
            t: hold,
            l1: start[0],
            l2: start[1],
        },
    ];
    timed(&plan.approach, hold, approach_seconds, &mut keys);
    let circle_from = hold + approach_seconds;
    let n = plan.approach.len();
    let ring = &plan.path[n - 1..n + plan.circle_vertices];
    timed(ring, circle_from, CIRCLE_SECONDS, &mut keys);
    let circle_to = circle_from + CIRCLE_SECONDS;
    let back: Vec<[f64; 2]> = plan.approach.iter().rev().copied().collect();
    timed(&back, circle_to, approach_seconds, &mut keys);
    let end = circle_to + approach_seconds;
    let duration = end + 1.5;
    let (a, b) = (mode_name(from), mode_name(to));
    let captions = vec![
        Caption {
            from: 0.0,
            to: circle_from,
            text: format!("Start in {a}; heading for {symbol} inside R4"),
        },
        Caption {
            from: circle_from,
            to: circle_to,
            text: format!("Encircling {symbol}: {a} → {b}, no singularity crossed"),
        },
        Caption {
            from: circle_to,
            to: duration,
            text: format!("Back at the start, now in {b} (started in {a})"),
        },
    ];
    let mut animation = Animation::plain(Motion::Path);
    animation.captions = captions;
    Scene {
        description: format!(
            "Planned {a} -> {b} by encircling {name}: a loop from ({:.4}, {:.4}) around {name} (radius {:.3e} m) and back, inside R4, verified by the tracker",
            start[0], start[1], plan.radius
        ),
        reference: Reference::new(keys).unwrap_or_default(),
        duration,
        ..plan_scene(design, start, from, to, animation)
    }
}

/// What the scenes of both kinds of plan share: named for the modes, on `design`, starting at
/// `start` in mode `from`, sampled every 10 ms, shown with `animation`; the default dynamics,
/// and no description, reference or duration yet (each kind gives its own).
fn plan_scene(
    design: &Design,
    start: [f64; 2],
    from: usize,
    to: usize,
    animation: Animation,
) -> Scene {
    let (a, b) = (mode_name(from), mode_name(to));
    Scene {
        name: format!("plan-{}-to-{}", a.to_lowercase(), b.to_lowercase()),
        description: String::new(),
        design: *design,
        dynamics: Params::default(),
        start: Start::Joints {
            l1: start[0],
            l2: start[1],
            mode: from,
        },
        reference: Reference::default(),
        duration: 0.0,
        sample_interval: 0.01,
        animation,
    }
}

fn cross_scene(
    design: &Design,
    start: [f64; 2],
    from: usize,
    to: usize,
    plan: &CrossPlan,
) -> Scene {
    let (a, b) = (mode_name(from), mode_name(to));
    let t1 = plan.turn_time;
    let mut animation = Animation::plain(Motion::Dynamics);
    animation.captions = vec![
        Caption {
            from: 0.0,
            to: t1,
            text: format!("Start in {a}; the PD reference heads out across the singularity curve"),
        },
        Caption {
            from: t1,
            to: 2.0 * t1 + 0.5,
            text: "Reflected at the curve: inertia carries the robot through the singularity"
                .into(),
        },
        Caption {
            from: 2.0 * t1 + 0.5,
            to: plan.duration,
            text: format!("Settled back at the start lengths, now in {b} (started in {a})"),
        },
    ];
    Scene {
        description: format!(
            "Planned {a} -> {b} by crossing the singularity: a PD reference from ({:.4}, {:.4}) to {:.3} m beyond the curve and back (Fig. 8), verified by simulation",
            start[0], start[1], plan.overshoot
        ),
        dynamics: plan.params,
        reference: plan.reference.clone(),
        duration: plan.duration,
        ..plan_scene(design, start, from, to, animation)
    }
}
