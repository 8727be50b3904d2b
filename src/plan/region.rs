//! Geometry inside R4: dense checks of segments and circles, the largest safe circle around a
//! quadruple point, and a grid search (A* over an R4 mask, then string pulling) for a path
//! that stays inside R4.

use crate::model::singular::real_count;
use crate::model::{Design, math};
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// Whether `(l1, l2)` has four real assembly modes (and both lengths are positive).
#[inline]
pub fn inside(design: &Design, p: [f64; 2]) -> bool {
    p[0] > 0.0 && p[1] > 0.0 && real_count(design, p[0], p[1]) == 4
}

/// Sample spacing of the dense checks: fine everywhere (`1e-3` of the design's size), and
/// finer still near `focus` (a quadruple point), where R4 can be very narrow.
pub fn spacing(design: &Design, focus: [f64; 2], floor: f64) -> impl Fn([f64; 2]) -> f64 {
    let coarse = 1e-3 * design.scale();
    let floor = floor.min(coarse);
    move |p: [f64; 2]| {
        let d = math::hypot(p[0] - focus[0], p[1] - focus[1]);
        (0.02 * d).max(floor).min(coarse)
    }
}

/// Whether every dense sample of the segment `a`-`b` lies in R4; samples are at most
/// `spacing(p)` apart.
pub fn segment_inside(
    design: &Design,
    a: [f64; 2],
    b: [f64; 2],
    spacing: &dyn Fn([f64; 2]) -> f64,
) -> bool {
    if !inside(design, a) || !inside(design, b) {
        return false;
    }
    let d = [b[0] - a[0], b[1] - a[1]];
    let length = math::hypot(d[0], d[1]);
    let mut s = 0.0;
    while s < length {
        let p = [a[0] + d[0] * s / length, a[1] + d[1] * s / length];
        if !inside(design, p) {
            return false;
        }
        s += spacing(p).max(length * 1e-7);
    }
    true
}

/// Whether every dense sample of the polyline lies in R4.
pub fn polyline_inside(
    design: &Design,
    points: &[[f64; 2]],
    spacing: &dyn Fn([f64; 2]) -> f64,
) -> bool {
    points
        .windows(2)
        .all(|w| segment_inside(design, w[0], w[1], spacing))
}

/// `n` points on the circle of radius `r` around `c`, the first at angle `start`.
pub fn circle(c: [f64; 2], r: f64, n: usize, start: f64) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| {
            let a = start + std::f64::consts::TAU * k as f64 / n as f64;
            [c[0] + r * math::cos(a), c[1] + r * math::sin(a)]
        })
        .collect()
}

/// Samples per ring when checking a circle.
pub const RING_SAMPLES: usize = 4096;

/// Whether the circle of radius `r` around `c` lies in R4, densely sampled, with two inner
/// rings too (those far enough from `c` for the classification to be above rounding), so that
/// the disc holds no hole of non-real configurations besides `c`.
pub fn ring_ok(design: &Design, c: [f64; 2], r: f64) -> bool {
    let floor = 1e-4 * design.scale();
    [1.0, 0.75, 0.5]
        .into_iter()
        .filter(|&f| f == 1.0 || r * f > floor)
        .all(|f| {
            circle(c, r * f, RING_SAMPLES, 0.0)
                .into_iter()
                .all(|p| inside(design, p))
        })
}

/// What [`largest_ring`] tested when no circle passed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RingSearch {
    /// Circles tested.
    pub circles: usize,
    /// The largest radius tested, m.
    pub largest: f64,
    /// The smallest radius tested, m.
    pub smallest: f64,
}

/// Ratio of the radii of the first, coarse ladder of [`largest_ring`].
pub const LADDER: f64 = 0.8;
/// Ratio of the radii of the fine scan of [`largest_ring`], from `1e-2` of the design's size.
pub const FINE: f64 = 0.95;

/// The radii [`largest_ring`] tests, in order, when none passes: a ladder from `start_radius`
/// down by [`LADDER`], then a finer one from `1e-2` of the design's size (or `start_radius`)
/// down by [`FINE`], both to `1e-8` of the design's size.
pub fn ring_radii(design: &Design, start_radius: f64) -> (Vec<f64>, Vec<f64>) {
    let tiny = 1e-8 * design.scale();
    let ladder = |from: f64, ratio: f64| {
        std::iter::successors(Some(from), move |r| Some(r * ratio))
            .take_while(|&r| r >= tiny)
            .collect::<Vec<f64>>()
    };
    (
        ladder(start_radius, LADDER),
        ladder(start_radius.min(1e-2 * design.scale()), FINE),
    )
}

/// The largest radius (to a few per cent) of a circle around `c` that lies in R4 by
/// [`ring_ok`], searched from `start_radius` down (see [`ring_radii`]); `Err` says what was
/// tested when no circle down to `1e-8` of the design's size passed.
pub fn largest_ring(design: &Design, c: [f64; 2], start_radius: f64) -> Result<f64, RingSearch> {
    use rayon::prelude::*;
    let (ladder, fine) = ring_radii(design, start_radius);
    let (r, ratio) = match ladder.iter().position(|&r| ring_ok(design, c, r)) {
        Some(i) => (ladder[i], LADDER),
        None => match fine.par_iter().position_first(|&r| ring_ok(design, c, r)) {
            Some(i) => (fine[i], FINE),
            None => {
                return Err(RingSearch {
                    circles: ladder.len() + fine.len(),
                    largest: start_radius,
                    smallest: ladder
                        .last()
                        .copied()
                        .unwrap_or(start_radius)
                        .min(fine.last().copied().unwrap_or(start_radius)),
                });
            }
        },
    };
    if r == start_radius {
        return Ok(r);
    }
    // Bisect between the last good radius and the first bad one.
    let (mut good, mut bad) = (r, r / ratio);
    for _ in 0..6 {
        let mid = 0.5 * (good + bad);
        if ring_ok(design, c, mid) {
            good = mid;
        } else {
            bad = mid;
        }
    }
    Ok(good)
}

/// A rectangular grid over the joint plane with an R4 mask.
struct Grid {
    origin: [f64; 2],
    cell: [f64; 2],
    n: [usize; 2],
    free: Vec<bool>,
}

impl Grid {
    fn new(design: &Design, lo: [f64; 2], hi: [f64; 2], n: usize) -> Self {
        let cell = [(hi[0] - lo[0]) / n as f64, (hi[1] - lo[1]) / n as f64];
        let at = |i: usize, j: usize| [lo[0] + i as f64 * cell[0], lo[1] + j as f64 * cell[1]];
        // Corners first, then a cell is free when its centre and its four corners are in R4
        // (a conservative mask: narrow passages close, none opens across the curve).
        let corner: Vec<bool> = (0..=n)
            .flat_map(|j| (0..=n).map(move |i| (i, j)))
            .map(|(i, j)| inside(design, at(i, j)))
            .collect();
        let c = |i: usize, j: usize| corner[j * (n + 1) + i];
        let free = (0..n)
            .flat_map(|j| (0..n).map(move |i| (i, j)))
            .map(|(i, j)| {
                c(i, j)
                    && c(i + 1, j)
                    && c(i, j + 1)
                    && c(i + 1, j + 1)
                    && inside(
                        design,
                        [
                            lo[0] + (i as f64 + 0.5) * cell[0],
                            lo[1] + (j as f64 + 0.5) * cell[1],
                        ],
                    )
            })
            .collect();
        Grid {
            origin: lo,
            cell,
            n: [n, n],
            free,
        }
    }

    fn centre(&self, (i, j): (usize, usize)) -> [f64; 2] {
        [
            self.origin[0] + (i as f64 + 0.5) * self.cell[0],
            self.origin[1] + (j as f64 + 0.5) * self.cell[1],
        ]
    }

    fn cell_of(&self, p: [f64; 2]) -> Option<(usize, usize)> {
        let i = ((p[0] - self.origin[0]) / self.cell[0]).floor();
        let j = ((p[1] - self.origin[1]) / self.cell[1]).floor();
        (i >= 0.0 && j >= 0.0 && (i as usize) < self.n[0] && (j as usize) < self.n[1])
            .then_some((i as usize, j as usize))
    }

    fn is_free(&self, (i, j): (usize, usize)) -> bool {
        self.free[j * self.n[0] + i]
    }

    /// The free cell nearest `p` (in cells) whose centre joins `p` by a segment inside R4.
    fn nearest_free(
        &self,
        design: &Design,
        p: [f64; 2],
        spacing: &dyn Fn([f64; 2]) -> f64,
    ) -> Option<(usize, usize)> {
        let (ci, cj) = self.cell_of(p)?;
        for ring in 0..6_isize {
            let mut best: Option<((usize, usize), f64)> = None;
            for di in -ring..=ring {
                for dj in -ring..=ring {
                    if di.abs().max(dj.abs()) != ring {
                        continue;
                    }
                    let (i, j) = (ci as isize + di, cj as isize + dj);
                    if i < 0 || j < 0 || i as usize >= self.n[0] || j as usize >= self.n[1] {
                        continue;
                    }
                    let cell = (i as usize, j as usize);
                    if !self.is_free(cell) {
                        continue;
                    }
                    let q = self.centre(cell);
                    let d = math::hypot(q[0] - p[0], q[1] - p[1]);
                    if best.is_none_or(|(_, bd)| d < bd) && segment_inside(design, p, q, spacing) {
                        best = Some((cell, d));
                    }
                }
            }
            if let Some((cell, _)) = best {
                return Some(cell);
            }
        }
        None
    }
}

#[derive(PartialEq)]
struct Open {
    f: f64,
    cell: (usize, usize),
}
impl Eq for Open {}
impl Ord for Open {
    fn cmp(&self, other: &Self) -> Ordering {
        other.f.total_cmp(&self.f)
    }
}
impl PartialOrd for Open {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// A path from `a` to `b` inside R4: the straight segment when it is inside, else A* over an
/// R4 mask of a grid around both (8-connected), string-pulled with dense segment checks.
/// `None` when the grid finds no way.
pub fn path_inside(
    design: &Design,
    a: [f64; 2],
    b: [f64; 2],
    spacing: &dyn Fn([f64; 2]) -> f64,
) -> Option<Vec<[f64; 2]>> {
    if segment_inside(design, a, b, spacing) {
        return Some(vec![a, b]);
    }
    let scale = design.scale();
    let size = (b[0] - a[0]).abs().max((b[1] - a[1]).abs());
    let pad = 0.5 * size + 0.3 * scale;
    let lo = [
        (a[0].min(b[0]) - pad).max(1e-3 * scale),
        (a[1].min(b[1]) - pad).max(1e-3 * scale),
    ];
    let hi = [a[0].max(b[0]) + pad, a[1].max(b[1]) + pad];
    for n in [200usize, 400, 800] {
        let grid = Grid::new(design, lo, hi, n);
        let (Some(s), Some(g)) = (
            grid.nearest_free(design, a, spacing),
            grid.nearest_free(design, b, spacing),
        ) else {
            continue;
        };
        if let Some(cells) = astar(&grid, s, g) {
            let mut raw = vec![a];
            raw.extend(cells.into_iter().map(|c| grid.centre(c)));
            raw.push(b);
            return Some(string_pull(design, &raw, spacing));
        }
    }
    None
}

fn astar(grid: &Grid, start: (usize, usize), goal: (usize, usize)) -> Option<Vec<(usize, usize)>> {
    let [nx, ny] = grid.n;
    let index = |(i, j): (usize, usize)| j * nx + i;
    let h = |c: (usize, usize)| {
        let (dx, dy) = (c.0.abs_diff(goal.0) as f64, c.1.abs_diff(goal.1) as f64);
        math::hypot(dx * grid.cell[0], dy * grid.cell[1])
    };
    let mut g = vec![f64::INFINITY; nx * ny];
    let mut came = vec![usize::MAX; nx * ny];
    let mut open = BinaryHeap::new();
    g[index(start)] = 0.0;
    open.push(Open {
        f: h(start),
        cell: start,
    });
    while let Some(Open { cell, .. }) = open.pop() {
        if cell == goal {
            let mut out = vec![cell];
            let mut k = index(cell);
            while came[k] != usize::MAX {
                k = came[k];
                out.push((k % nx, k / nx));
            }
            out.reverse();
            return Some(out);
        }
        let gc = g[index(cell)];
        for di in -1isize..=1 {
            for dj in -1isize..=1 {
                if di == 0 && dj == 0 {
                    continue;
                }
                let (i, j) = (cell.0 as isize + di, cell.1 as isize + dj);
                if i < 0 || j < 0 || i as usize >= nx || j as usize >= ny {
                    continue;
                }
                let next = (i as usize, j as usize);
                // Diagonal moves need both side cells free, so the path never cuts a corner.
                if !grid.is_free(next)
                    || (di != 0
                        && dj != 0
                        && !(grid.is_free((next.0, cell.1)) && grid.is_free((cell.0, next.1))))
                {
                    continue;
                }
                let step = math::hypot(di as f64 * grid.cell[0], dj as f64 * grid.cell[1]);
                let tentative = gc + step;
                if tentative < g[index(next)] {
                    g[index(next)] = tentative;
                    came[index(next)] = index(cell);
                    open.push(Open {
                        f: tentative + h(next),
                        cell: next,
                    });
                }
            }
        }
    }
    None
}

/// Shortens a polyline inside R4 by joining each vertex to the farthest later vertex that a
/// densely checked straight segment reaches.
pub fn string_pull(
    design: &Design,
    points: &[[f64; 2]],
    spacing: &dyn Fn([f64; 2]) -> f64,
) -> Vec<[f64; 2]> {
    let mut out = vec![points[0]];
    let mut i = 0;
    while i + 1 < points.len() {
        let mut j = points.len() - 1;
        while j > i + 1 && !segment_inside(design, points[i], points[j], spacing) {
            j -= 1;
        }
        out.push(points[j]);
        i = j;
    }
    out
}
