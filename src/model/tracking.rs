//! Continuous tracking of the six forward-kinematics solutions along a joint-space path.
//!
//! Each segment is walked in steps. A step predicts every solution at the step's end with
//! its implicit derivative (Euler predictor), matches the predictions to the exact solutions
//! there (the corrector: freshly solved and Newton-polished), and accepts the matching only if
//! it is unambiguous in both directions: the forward prediction of solution `i` and the
//! backward prediction from its match must each land well within the match's distance to its
//! neighbours. A step that fails is halved, so coarse input (an 8-vertex polygon) and fine input
//! give the same result. Only a step shorter than `1e-10` of the design's size that still fails,
//! which happens when the path passes through a singularity where two solutions coincide, is
//! accepted as the closest matching and counted in [`Tracker::forced_steps`].
//!
//! Every walk is bounded: one segment takes at most [`MAX_SEGMENT_STEPS`] steps and one loop
//! at most [`MAX_LOOP_STEPS`]; past that the tracker jumps to the segment's end by the closest
//! matching and reports it ([`Tracker::exhausted`], [`TrackError::StepLimit`]).

use super::algebraic::{self, distance_sqr, partner, tangent};
use super::design::Design;
use super::fk::{self, Solution};
use super::singular;
use num_complex::Complex64;
use std::cell::OnceCell;

/// Algebraic coordinates `(y, cos phi, sin phi)` of one solution.
type Point = [Complex64; 3];

/// `dx/dl1` and `dx/dl2` of one solution, where known.
type Tangents = Option<[Point; 2]>;

/// The six solutions followed continuously as the joints move: index `i` always refers to the
/// same continuously varying solution.
#[derive(Debug, Clone)]
pub struct Tracker {
    design: Design,
    l: [f64; 2],
    /// The tracked solutions in algebraic coordinates, and which are real.
    /// Boxed, with the scratch twin `next_points` that the corrector fills (see `tangents`).
    points: Box<[Point; 6]>,
    next_points: Box<[Point; 6]>,
    real: [bool; 6],
    /// The same as [`Solution`]s, angles included: computed only when asked for, since a
    /// step needs none of them.
    current: OnceCell<[Solution; 6]>,
    /// Lower bounds of the neighbour distances of `points`.
    separation: Separations,
    /// [`partners_before`] of `points`: kept from step to step, since the corrector keeps
    /// partners exact partners, and found afresh only where the full step replaces the set.
    partners: [Option<usize>; 6],
    /// `dx/dl1` and `dx/dl2` of each of `points` where the corrector's Newton step left them
    /// (see [`algebraic::polish_with_tangents`]); `None` where they must be computed.
    /// Boxed, with its scratch twin `next_tangents` that the corrector fills: accepting a step
    /// swaps two pointers instead of copying 600 bytes.
    tangents: Box<[Tangents; 6]>,
    next_tangents: Box<[Tangents; 6]>,
    steps: usize,
    forced_steps: usize,
    exhausted: bool,
    /// Scratch: the sub-segments [`Tracker::move_to`] has still to walk.
    pending: Vec<(f64, f64)>,
}

/// The most steps one segment ([`Tracker::move_to`]) takes before it gives up subdividing.
pub const MAX_SEGMENT_STEPS: usize = 1_000_000;
/// The most steps one loop ([`Tracker::around_loop`]) takes in all.
pub const MAX_LOOP_STEPS: usize = 10_000_000;

/// Why tracking around a loop gave no trustworthy permutation.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrackError {
    /// The step budget ran out (the path is too long for its features, or hugs a singularity).
    #[error(
        "tracking gave up after {steps} steps (the limit is {MAX_SEGMENT_STEPS} a segment and {MAX_LOOP_STEPS} a loop): the loop is too long or runs along a singularity curve; use a shorter loop farther from the singularities"
    )]
    StepLimit {
        /// Steps taken.
        steps: usize,
    },
    /// Two solutions coincide at the first vertex, so which one is which is undefined.
    #[error(
        "solutions {first} and {second} coincide at the loop's first vertex ({l1}, {l2}) (it lies on a singularity curve or at a quadruple point such as lambda_pi), so the permutation is undefined; start the loop at a vertex away from the singularities"
    )]
    CoincidentStart {
        /// One of the coinciding solutions, 1-based.
        first: usize,
        /// The other, 1-based.
        second: usize,
        /// The vertex.
        l1: f64,
        /// The vertex.
        l2: f64,
    },
}

/// Solutions closer than this (relative, in the units of [`distance_sqr`]) at a loop's first
/// vertex count as coinciding.
const COINCIDENT: f64 = 1e-5;

/// Result of tracking the solutions around a closed loop.
#[derive(Debug, Clone)]
pub struct LoopResult {
    /// The solutions at the loop's first vertex, in the canonical order of [`fk::solve`].
    pub start: [Solution; 6],
    /// `end[i]` is where `start[i]` arrives after one turn; it equals `start[permutation[i]]`.
    pub end: [Solution; 6],
    /// Tracking `start[i]` around the loop ends at `start[permutation[i]]`.
    pub permutation: [usize; 6],
    /// Whether any solution ends somewhere other than where it started.
    pub changed: bool,
    /// Steps taken (after adaptive subdivision).
    pub steps: usize,
    /// Steps that had to be accepted at the minimum size because two solutions met.
    pub forced_steps: usize,
}

/// For each solution, the squared distance to its nearest neighbour in the set.
fn separations_sqr(points: &[Point; 6], inv_scale: f64) -> [f64; 6] {
    let mut sep = [f64::INFINITY; 6];
    for i in 0..6 {
        for j in (i + 1)..6 {
            let d = distance_sqr(&points[i], &points[j], inv_scale);
            sep[i] = sep[i].min(d);
            sep[j] = sep[j].min(d);
        }
    }
    sep
}

/// Lower bounds of each solution's distance to its nearest neighbour (in the units of
/// [`distance_sqr`]), kept up to date without the 15 distances of [`separations_sqr`] at
/// every step.
///
/// When every point moves by at most `m`, no distance between two of them shrinks by more
/// than `2 m` (the triangle inequality). So the exact distances of the last refresh, less
/// the sum of `2 m` over the steps since, bound the current ones from below; a refresh is
/// due once that sum reaches [`SEPARATION_REFRESH`] of the smallest. The checks that use
/// them only get stricter by it, never looser.
#[derive(Debug, Clone, Copy)]
struct Separations {
    /// The exact distances (not squared) at the last refresh.
    exact: [f64; 6],
    /// How much any of them may have shrunk since.
    slack: f64,
    /// The slack at which they are computed afresh: [`SEPARATION_REFRESH`] of the smallest.
    refresh_at: f64,
    /// The bounds, squared: `(exact - slack)^2`.
    squared: [f64; 6],
}

/// The fraction of the smallest separation the bounds of [`Separations`] may lose before
/// they are computed afresh: the checks' limits are then at most 19 % tighter than exact.
const SEPARATION_REFRESH: f64 = 0.1;

impl Separations {
    /// Exact separations, from their squares ([`separations_sqr`]).
    fn exact(squared: [f64; 6]) -> Self {
        let exact = squared.map(f64::sqrt);
        Separations {
            exact,
            slack: 0.0,
            refresh_at: SEPARATION_REFRESH * exact.iter().copied().fold(f64::INFINITY, f64::min),
            squared,
        }
    }

    /// The bounds after every point moved by at most `moved`; `None` when they would lose too
    /// much and must be computed afresh.
    #[inline]
    fn after_moving(&self, moved: f64) -> Option<Self> {
        let slack = self.slack + 2.0 * moved;
        (slack <= self.refresh_at).then(|| Separations {
            slack,
            squared: self.exact.map(|e| (e - slack) * (e - slack)),
            ..*self
        })
    }

    /// The same bounds for the points renumbered by `order` (entry `i` is `order[i]`'s).
    fn permuted(&self, order: [usize; 6]) -> Self {
        Separations {
            exact: order.map(|k| self.exact[k]),
            squared: order.map(|k| self.squared[k]),
            ..*self
        }
    }
}

/// The implicit derivative of a solution along `dl`, in real arithmetic when the solution is
/// real or of [`algebraic::imaginary_parts`]' shape (four times cheaper, and inside R4 every
/// tracked solution is one or the other).
#[inline]
fn derivative(d: &Design, l: [f64; 2], x: Point, dl: [f64; 2]) -> Option<Point> {
    if x.iter().all(|z| z.im == 0.0) {
        tangent(d, l[0], l[1], x.map(|z| z.re), dl).map(|v| v.map(|r| Complex64::new(r, 0.0)))
    } else if let Some(v) = algebraic::imaginary_parts(&x) {
        algebraic::imaginary_tangent(d, l[0], l[1], v, dl).map(algebraic::from_imaginary_parts)
    } else {
        tangent(d, l[0], l[1], x, dl)
    }
}

/// A real point as a complex one.
#[inline]
fn complexified(v: [f64; 3]) -> Point {
    v.map(|r| Complex64::new(r, 0.0))
}

/// `x + dx`, or `x` itself where the derivative does not exist (at a singularity).
#[inline]
fn predict(x: &Point, dx: Option<Point>) -> Point {
    match dx {
        Some(d) => [x[0] + d[0], x[1] + d[1], x[2] + d[2]],
        None => *x,
    }
}

/// The first of `points[..i]` whose partner is exactly `points[i]` (and as real), if any.
///
/// Newton's method and the implicit derivative from negated points take exactly negated steps
/// (IEEE arithmetic is symmetric in the sign), so a partner's prediction and polish are its
/// partner's, negated, and need no work of their own. Partners stay exact partners all along:
/// the solver makes them so, and every step keeps it.
#[inline]
fn partner_before(points: &[Point; 6], real: &[bool; 6], i: usize) -> Option<usize> {
    (0..i).find(|&j| real[j] == real[i] && partner(&points[j]) == points[i])
}

/// [`partner_before`] of every solution, found once a step: predictions and polishes keep
/// exact partners exact, so the same map serves the predictions and the corrector.
#[inline]
fn partners_before(points: &[Point; 6], real: &[bool; 6]) -> [Option<usize>; 6] {
    std::array::from_fn(|i| partner_before(points, real, i))
}

/// How far one step may be trusted: a prediction error must stay below this fraction of the
/// distance between neighbouring solutions.
const SAFETY: f64 = 0.25;

/// Forward predictions this much closer than the neighbour distance need no backward check.
const CONFIDENT: f64 = SAFETY * SAFETY;

/// A relative residual below this is a solution to rounding level (polishing reaches about
/// `1e-16`).
const CONVERGED: f64 = 1e-13;

impl Tracker {
    /// Starts tracking at `(l1, l2)` with the solutions in canonical order.
    pub fn new(design: Design, l1: f64, l2: f64) -> Self {
        let current = fk::solve(&design, l1, l2).solutions;
        let inv_scale = 1.0 / design.scale();
        let points = current.map(|s| s.algebraic());
        Tracker {
            design,
            l: [l1, l2],
            points: Box::new(points),
            next_points: Box::new(points),
            real: current.map(|s| s.real),
            current: OnceCell::from(current),
            separation: Separations::exact(separations_sqr(&points, inv_scale)),
            partners: partners_before(&points, &current.map(|s| s.real)),
            tangents: Box::new([None; 6]),
            next_tangents: Box::new([None; 6]),
            steps: 0,
            forced_steps: 0,
            exhausted: false,
            pending: Vec::new(),
        }
    }

    /// The same tracker with its solutions renumbered: solution `i` becomes the current
    /// solution `order[i]`. `None` unless `order` is a permutation of `0..6`.
    pub fn reordered(&self, order: [usize; 6]) -> Option<Tracker> {
        let mut seen = [false; 6];
        for &k in &order {
            *seen.get_mut(k)? = true;
        }
        if seen.contains(&false) {
            return None;
        }
        let mut t = self.clone();
        *t.points = order.map(|k| self.points[k]);
        t.real = order.map(|k| self.real[k]);
        t.current = OnceCell::new();
        if let Some(c) = self.current.get() {
            t.current = OnceCell::from(order.map(|k| c[k]));
        }
        t.separation = self.separation.permuted(order);
        t.partners = partners_before(&t.points, &t.real);
        *t.tangents = order.map(|k| self.tangents[k]);
        Some(t)
    }

    /// Whether a segment ran out of steps ([`MAX_SEGMENT_STEPS`]) and jumped to its end by
    /// the closest matching: what followed may have swapped solutions.
    pub fn exhausted(&self) -> bool {
        self.exhausted
    }

    /// The robot design being tracked.
    pub fn design(&self) -> &Design {
        &self.design
    }

    /// The current joint point.
    pub fn joints(&self) -> [f64; 2] {
        self.l
    }

    /// The six tracked solutions at the current joint point.
    pub fn solutions(&self) -> &[Solution; 6] {
        self.current.get_or_init(|| {
            std::array::from_fn(|i| {
                let [y, c, s] = self.points[i];
                Solution::from_algebraic(y, c, s, self.real[i])
            })
        })
    }

    /// Steps taken so far.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Steps accepted at the minimum size because two solutions met (the path went through a
    /// singularity, where any continuation is as good as another).
    pub fn forced_steps(&self) -> usize {
        self.forced_steps
    }

    /// Moves the joints along the straight segment to `(l1, l2)`, following every solution.
    pub fn move_to(&mut self, l1: f64, l2: f64) {
        let from = self.l;
        let to = [l1, l2];
        let min_step = 1e-10 * self.design.scale();
        // Pending sub-segments as (t0, t1) on the segment, walked in order.
        // The stack is kept from call to call: one segment per vertex, no allocation each.
        let mut pending = std::mem::take(&mut self.pending);
        pending.clear();
        pending.push((0.0_f64, 1.0_f64));
        let budget = self.steps.saturating_add(MAX_SEGMENT_STEPS);
        let at = |t: f64| {
            if t >= 1.0 {
                to
            } else {
                [
                    from[0] + (to[0] - from[0]) * t,
                    from[1] + (to[1] - from[1]) * t,
                ]
            }
        };
        while let Some((t0, t1)) = pending.pop() {
            let target = at(t1);
            let (dx, dy) = (target[0] - self.l[0], target[1] - self.l[1]);
            let length = (dx * dx + dy * dy).sqrt();
            if length == 0.0 {
                continue;
            }
            if self.steps >= budget {
                // Bounded: give up subdividing and jump to the end by the closest matching.
                self.exhausted = true;
                self.try_step(to, true);
                self.steps += 1;
                self.forced_steps += 1;
                break;
            }
            let forced = length <= min_step || !length.is_finite();
            if self.try_step(target, forced) {
                self.steps += 1;
                if forced {
                    self.forced_steps += 1;
                }
            } else {
                let mid = 0.5 * (t0 + t1);
                pending.push((mid, t1));
                pending.push((t0, mid));
            }
        }
        self.l = to;
        self.pending = pending;
    }

    /// Follows a polyline of joint points, starting with a segment from the current point to
    /// the first vertex.
    pub fn follow(&mut self, path: &[[f64; 2]]) {
        for p in path {
            self.move_to(p[0], p[1]);
        }
    }

    /// One predictor-corrector step to `target`; returns whether it was accepted. With `force`
    /// the closest matching is accepted whatever its quality.
    fn try_step(&mut self, target: [f64; 2], force: bool) -> bool {
        let d = self.design;
        let inv_scale = 1.0 / d.scale();
        let h = [target[0] - self.l[0], target[1] - self.l[1]];
        let predicted = self.predictions(h);
        if !force && let Some(sep_there) = self.corrected(target, &predicted) {
            std::mem::swap(&mut self.points, &mut self.next_points);
            self.separation = sep_there;
            std::mem::swap(&mut self.tangents, &mut self.next_tangents);
            self.current = OnceCell::new();
            self.l = target;
            return true;
        }
        let now = *self.points;
        let sep_now = self.separation.squared;
        let next = fk::solve(&d, target[0], target[1]).solutions;
        let there: [Point; 6] = next.map(|s| s.algebraic());

        // Nearest exact solution to each prediction; the matching must be a bijection.
        let mut matched = [usize::MAX; 6];
        let mut used = [false; 6];
        let sep_there = separations_sqr(&there, inv_scale);
        if force {
            greedy_assignment(&predicted, &there, inv_scale, &mut matched);
        } else {
            for i in 0..6 {
                let (mut best, mut best_d) = (0, f64::INFINITY);
                for (j, x) in there.iter().enumerate() {
                    let dist = distance_sqr(&predicted[i], x, inv_scale);
                    if dist < best_d {
                        (best, best_d) = (j, dist);
                    }
                }
                if used[best] {
                    return false;
                }
                used[best] = true;
                matched[i] = best;
                // Forward check: the prediction lands well within the match's neighbourhood.
                let limit = SAFETY * SAFETY * sep_now[i].min(sep_there[best]);
                if !(best_d < limit) {
                    return false;
                }
            }
            // Backward check: predicting back from each match lands on where it came from.
            // Skipped when every forward prediction is already far closer than needed: landing
            // that close to a wrong solution by accident is practically impossible (a ball of
            // radius SAFETY^2 sep in six real dimensions).
            let confident = (0..6).all(|i| {
                let j = matched[i];
                distance_sqr(&predicted[i], &there[j], inv_scale)
                    < CONFIDENT * CONFIDENT * sep_now[i].min(sep_there[j])
            });
            let back = [-h[0], -h[1]];
            for i in (0..6).filter(|_| !confident) {
                let j = matched[i];
                let Some(dx_back) = derivative(&d, target, there[j], back) else {
                    return false;
                };
                let error = distance_sqr(&predict(&there[j], Some(dx_back)), &now[i], inv_scale);
                let limit = SAFETY * SAFETY * sep_now[i].min(sep_there[j]);
                if !(error < limit) {
                    return false;
                }
            }
        }
        *self.points = std::array::from_fn(|i| there[matched[i]]);
        self.real = std::array::from_fn(|i| next[matched[i]].real);
        self.current = OnceCell::new();
        self.separation = Separations::exact(std::array::from_fn(|i| sep_there[matched[i]]));
        self.partners = partners_before(&self.points, &self.real);
        *self.tangents = [None; 6];
        self.l = target;
        true
    }

    /// Euler predictions of every solution `h` further on; a partner's is its partner's,
    /// negated (see [`partner_before`]).
    fn predictions(&self, h: [f64; 2]) -> [Point; 6] {
        let mut predicted = *self.points;
        for i in 0..6 {
            predicted[i] = match self.partners[i] {
                Some(j) => partner(&predicted[j]),
                None => {
                    let x = self.points[i];
                    match self.tangents[i] {
                        // Euler's predictor with the corrector's derivative.
                        Some([t1, t2]) => {
                            std::array::from_fn(|k| x[k] + t1[k] * h[0] + t2[k] * h[1])
                        }
                        None => predict(&x, derivative(&self.design, self.l, x, h)),
                    }
                }
            };
        }
        predicted
    }

    /// The fast corrector: Newton's method on the system from each prediction, in real
    /// arithmetic for the real solutions. Accepted only when the real count at `target` is
    /// unchanged, every prediction converged to rounding level, and each landed within
    /// `CONFIDENT` of the neighbour distances of its start and of its end: six distinct
    /// solutions, so the whole set, and each the exact solution nearest its prediction by a wide
    /// margin. That is exactly when the full step of [`Tracker::try_step`] (a fresh solve and
    /// matching) would accept the same matching without its backward check; where it is not,
    /// the full step decides.
    fn corrected(&mut self, target: [f64; 2], predicted: &[Point; 6]) -> Option<Separations> {
        let d = &self.design;
        let partners = &self.partners;
        let [l1, l2] = target;
        let real_now = self.real.iter().filter(|&&r| r).count();
        if usize::from(singular::real_count(d, l1, l2)) != real_now {
            return None;
        }
        // Every entry of `there` is written below, each once (partners after their partners).
        let there = &mut *self.next_points;
        let tangents = &mut *self.next_tangents;
        for i in 0..6 {
            // A partner's polish is its partner's, negated (see `partner_before`); predictions
            // of partners are partners, so `partners` holds for them too.
            if let Some(j) = partners[i] {
                there[i] = partner(&there[j]);
                // Never read (a partner's prediction is its partner's): no stale value left.
                tangents[i] = None;
                continue;
            }
            let (x, real) = (predicted[i], self.real[i]);
            let residual = if real {
                let (v, residual, along) =
                    algebraic::polish_with_tangents(d, l1, l2, x.map(|z| z.re));
                there[i] = complexified(v);
                tangents[i] = along.map(|a| a.map(complexified));
                residual
            } else {
                let residual;
                (there[i], residual, tangents[i]) =
                    algebraic::polish_complex_with_tangents(d, l1, l2, x);
                residual
            };
            if !(residual < CONVERGED) {
                return None;
            }
        }
        let inv_scale = 1.0 / d.scale();
        // How far each point moved, and how far it landed from its prediction; a partner's
        // distances are its partner's (the partner map preserves distances exactly).
        let mut moved_sqr = 0.0_f64;
        let mut landed_sqr = [0.0; 6];
        for (i, partner) in partners.iter().enumerate() {
            landed_sqr[i] = match *partner {
                Some(j) => landed_sqr[j],
                None => {
                    moved_sqr = moved_sqr.max(distance_sqr(&self.points[i], &there[i], inv_scale));
                    distance_sqr(&predicted[i], &there[i], inv_scale)
                }
            };
        }
        let sep_there = self
            .separation
            .after_moving(moved_sqr.sqrt())
            .unwrap_or_else(|| Separations::exact(separations_sqr(there, inv_scale)));
        let bounds = self.separation.squared.iter().zip(&sep_there.squared);
        for (landed, (now, there)) in landed_sqr.iter().zip(bounds) {
            if !(*landed < CONFIDENT * CONFIDENT * now.min(*there)) {
                return None;
            }
        }
        Some(sep_there)
    }

    /// Tracks all six solutions once around the closed polyline `vertices` (the last vertex may
    /// repeat the first) and reports the permutation it induces, always a bijection.
    ///
    /// Fails when two solutions coincide at the first vertex (the permutation is then
    /// undefined) or when the step budget runs out; an empty `vertices` is a loop of one point.
    pub fn around_loop(design: Design, vertices: &[[f64; 2]]) -> Result<LoopResult, TrackError> {
        let Some(&first) = vertices.first() else {
            let tracker = Tracker::new(design, 0.0, 0.0);
            return Ok(LoopResult {
                start: *tracker.solutions(),
                end: *tracker.solutions(),
                permutation: [0, 1, 2, 3, 4, 5],
                changed: false,
                steps: 0,
                forced_steps: 0,
            });
        };
        let mut tracker = Tracker::new(design, first[0], first[1]);
        let start = *tracker.solutions();
        let inv_scale = 1.0 / design.scale();
        let start_points = start.map(|s| s.algebraic());
        for i in 0..6 {
            for j in (i + 1)..6 {
                if distance_sqr(&start_points[i], &start_points[j], inv_scale)
                    < COINCIDENT * COINCIDENT
                {
                    return Err(TrackError::CoincidentStart {
                        first: i + 1,
                        second: j + 1,
                        l1: first[0],
                        l2: first[1],
                    });
                }
            }
        }
        for p in vertices[1..].iter().chain(std::iter::once(&first)) {
            tracker.move_to(p[0], p[1]);
            if tracker.exhausted || tracker.steps > MAX_LOOP_STEPS {
                return Err(TrackError::StepLimit {
                    steps: tracker.steps,
                });
            }
        }
        // At the same joint point the tracked set is the canonical set permuted; matching by
        // closest pairs first makes it a bijection even where rounding blurs it.
        let end_points = *tracker.points;
        let mut permutation = [0usize; 6];
        greedy_assignment(&end_points, &start_points, inv_scale, &mut permutation);
        Ok(LoopResult {
            start,
            end: *tracker.solutions(),
            permutation,
            changed: permutation.iter().enumerate().any(|(i, &p)| i != p),
            steps: tracker.steps,
            forced_steps: tracker.forced_steps,
        })
    }
}

/// Assigns predictions to solutions by increasing distance (closest pairs first), so that the
/// result is always a bijection.
fn greedy_assignment(
    predicted: &[Point; 6],
    there: &[Point; 6],
    inv_scale: f64,
    out: &mut [usize; 6],
) {
    let mut pairs = Vec::with_capacity(36);
    for (i, p) in predicted.iter().enumerate() {
        for (j, x) in there.iter().enumerate() {
            pairs.push((distance_sqr(p, x, inv_scale), i, j));
        }
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (mut row_done, mut col_done) = ([false; 6], [false; 6]);
    for (_, i, j) in pairs {
        if !row_done[i] && !col_done[j] {
            out[i] = j;
            row_done[i] = true;
            col_done[j] = true;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Along a loop around a quadruple point, the kept separations never exceed the exact
    /// ones (to rounding), they are bounds for most steps and exact after each refresh, and the
    /// kept partner map is the one found afresh.
    #[test]
    fn kept_separations_bound_the_exact_ones() {
        let d = Design::default();
        let mut t = Tracker::new(d, 1.0, 0.45);
        let inv_scale = 1.0 / d.scale();
        let (mut bounded, mut refreshed) = (0, 0);
        for k in 1..=3000 {
            let a = k as f64 * std::f64::consts::TAU / 3000.0;
            t.move_to(1.0 + 0.25 * a.sin(), 0.7 - 0.25 * a.cos());
            let exact = separations_sqr(&t.points, inv_scale);
            for (i, (kept, exact)) in t.separation.squared.iter().zip(exact).enumerate() {
                assert!(
                    *kept <= exact * (1.0 + 1e-12),
                    "step {k}, solution {i}: {kept} > {exact}"
                );
            }
            assert_eq!(t.partners, partners_before(&t.points, &t.real), "step {k}");
            if t.separation.slack > 0.0 {
                bounded += 1;
            } else {
                refreshed += 1;
            }
        }
        assert!(bounded > 2000 && refreshed > 10, "{bounded} {refreshed}");
    }

    /// The derivatives the corrector leaves for the next prediction are the implicit
    /// derivatives at the new points, to the accuracy of the Newton step that made them; and
    /// the steps do use them (a wrong one would only send steps to the slower full path).
    #[test]
    fn kept_tangents_are_the_derivatives_there() {
        let d = Design::default();
        let mut t = Tracker::new(d, 1.0, 0.45);
        let mut used = 0;
        for k in 1..=200 {
            let a = k as f64 * 0.01;
            t.move_to(1.0 + 0.25 * a.sin(), 0.7 - 0.25 * a.cos());
            for i in 0..6 {
                let Some([t1, t2]) = t.tangents[i] else {
                    continue;
                };
                used += 1;
                let x = t.points[i];
                for (got, dl) in [(t1, [1.0, 0.0]), (t2, [0.0, 1.0])] {
                    let want = derivative(&d, t.l, x, dl).unwrap();
                    let size: f64 = want.iter().map(|z| z.norm_sqr()).sum();
                    let error: f64 = (0..3).map(|k| (got[k] - want[k]).norm_sqr()).sum();
                    assert!(
                        error <= 1e-12 * size,
                        "step {k}, solution {i}: {got:?} vs {want:?}"
                    );
                }
            }
        }
        assert!(used > 400, "{used}");
    }
}
