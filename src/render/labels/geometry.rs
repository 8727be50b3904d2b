//! The geometry of placing labels, on glam vectors in target pixels: candidate scoring
//! ([`choose`]), where a label goes beside a point ([`label_centre`]), keeping it inside a
//! rectangle ([`clamp_into`]), and what it may cover: [`Obstacle`] (the pixels near a
//! segment), [`disc_meets_box`] and [`boxes_overlap`]. The placer itself is [`super::Labels`].

use glam::Vec2;

use crate::render::layout::Rect;

/// The first of `scored` (a candidate and its cost, `0` for one that covers nothing) whose cost
/// is 0; else the one whose cost plus `penalty` times its rank is least (the earlier of equals),
/// so that with a penalty later candidates are a little less preferred. `None` if there are
/// none.
pub fn choose<T>(scored: impl IntoIterator<Item = (T, f32)>, penalty: f32) -> Option<T> {
    let mut best: Option<(T, f32)> = None;
    for (k, (candidate, cost)) in scored.into_iter().enumerate() {
        if cost == 0.0 {
            return Some(candidate);
        }
        let score = cost + penalty * k as f32;
        if best.as_ref().is_none_or(|(_, s)| score < *s) {
            best = Some((candidate, score));
        }
    }
    best.map(|(candidate, _)| candidate)
}

/// The cost of a candidate that either clashes (1) or does not (0), for [`choose`].
pub fn clash(clashes: bool) -> f32 {
    if clashes { 1.0 } else { 0.0 }
}

/// Where to centre a label `w` x `h` pixels so that it sits `gap` pixels from `point` in the
/// direction `dir` (a unit vector).
pub fn label_centre(point: Vec2, dir: Vec2, gap: f32, w: f32, h: f32) -> Vec2 {
    let reach = gap + 0.5 * (dir.x.abs() * w + dir.y.abs() * h);
    Vec2::new(point.x + reach * dir.x, point.y + reach * dir.y)
}

/// `c` moved just enough for a label `w` x `h` pixels centred there to lie inside `bounds`
/// (with 4 pixels to spare).
pub fn clamp_into(c: Vec2, w: f32, h: f32, bounds: Rect) -> Vec2 {
    let (hw, hh) = (0.5 * w + 4.0, 0.5 * h + 4.0);
    Vec2::new(
        c.x.clamp(bounds.x + hw, (bounds.right() - hw).max(bounds.x + hw)),
        c.y.clamp(bounds.y + hh, (bounds.bottom() - hh).max(bounds.y + hh)),
    )
}

/// A part of the drawing a label should not cover: the pixels within `r` of a segment (a
/// line with round ends), or of a bar (the rectangle along a segment, `r` to each side, flat
/// at its ends: an actuator, a band, a box).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Obstacle {
    a: Vec2,
    b: Vec2,
    r: f32,
    flat: bool,
}

impl Obstacle {
    /// The pixels within `r` of the segment from `a` to `b`.
    pub fn new(a: impl Into<Vec2>, b: impl Into<Vec2>, r: f32) -> Self {
        Obstacle {
            a: a.into(),
            b: b.into(),
            r,
            flat: false,
        }
    }

    /// The rectangle along the segment from `a` to `b`, `r` to each side, flat at `a` and `b`.
    pub fn bar(a: impl Into<Vec2>, b: impl Into<Vec2>, r: f32) -> Self {
        Obstacle {
            flat: true,
            ..Obstacle::new(a, b, r)
        }
    }

    /// The axis-aligned rectangle `rect`.
    pub fn rect(rect: Rect) -> Self {
        let y = rect.y + 0.5 * rect.h;
        Obstacle::bar([rect.x, y], [rect.right(), y], 0.5 * rect.h)
    }

    /// A label already placed, centre `c` and half-size `half`.
    pub fn around_box(c: impl Into<Vec2>, half: impl Into<Vec2>) -> Self {
        let (c, half) = (c.into(), half.into());
        let w = (half.x - half.y).max(0.0);
        Obstacle::new([c.x - w, c.y], [c.x + w, c.y], half.y)
    }

    /// How far a box (centre `c`, half-size `half`) reaches into this obstacle, in pixels; 0
    /// when they are apart. For a segment, measured at points along it (exact enough for
    /// placing labels, and cheap); for a bar, the depth of the overlap.
    pub fn overlap(&self, c: Vec2, half: Vec2) -> f32 {
        if self.flat {
            return self.bar_depth(c, half);
        }
        const STEPS: usize = 24;
        let mut worst = 0.0_f32;
        for k in 0..=STEPS {
            let t = k as f32 / STEPS as f32;
            let q = self.a + (self.b - self.a) * t;
            let dx = ((q.x - c.x).abs() - half.x).max(0.0);
            let dy = ((q.y - c.y).abs() - half.y).max(0.0);
            worst = worst.max(self.r - dx.hypot(dy));
        }
        worst
    }

    /// Whether a box (centre `c`, half-size `half`) shares interior points with this
    /// obstacle: exactly, however long the segment.
    pub fn meets(&self, c: Vec2, half: Vec2) -> bool {
        if self.flat {
            self.bar_depth(c, half) > 0.0
        } else {
            segment_box_distance(self.a, self.b, c, half) < self.r
        }
    }

    /// How deep a box (centre `c`, half-size `half`) and this bar overlap: the least overlap
    /// of their projections on the four axes that could separate them (0 where one does).
    fn bar_depth(&self, c: Vec2, half: Vec2) -> f32 {
        let d = self.b - self.a;
        let along = d.try_normalize().unwrap_or(Vec2::X);
        let across = along.perp();
        let (mid, reach) = (0.5 * (self.a + self.b), 0.5 * d.length());
        let mut depth = f32::INFINITY;
        for axis in [Vec2::X, Vec2::Y, along, across] {
            let bar = reach * along.dot(axis).abs() + self.r * across.dot(axis).abs();
            let rect = half.x * axis.x.abs() + half.y * axis.y.abs();
            let apart = (c - mid).dot(axis).abs();
            depth = depth.min(bar + rect - apart);
            if depth <= 0.0 {
                return 0.0;
            }
        }
        depth
    }
}

/// The distance from the segment `a`-`b` to the box of centre `c` and half-size `half` (0
/// where the segment meets the box).
pub fn segment_box_distance(a: Vec2, b: Vec2, c: Vec2, half: Vec2) -> f32 {
    let (lo, hi) = (c - half, c + half);
    // Clip the segment to the box's slab on each axis (Liang-Barsky): whether any of it is
    // inside.
    let d = b - a;
    let (mut t0, mut t1) = (0.0_f32, 1.0_f32);
    let mut inside = true;
    for (p, q0, q1) in [(d.x, lo.x - a.x, hi.x - a.x), (d.y, lo.y - a.y, hi.y - a.y)] {
        if p.abs() < 1e-9 {
            if q0 > 0.0 || q1 < 0.0 {
                inside = false;
            }
        } else {
            let (u0, u1) = if p > 0.0 {
                (q0 / p, q1 / p)
            } else {
                (q1 / p, q0 / p)
            };
            t0 = t0.max(u0);
            t1 = t1.min(u1);
        }
    }
    if inside && t0 <= t1 {
        return 0.0;
    }
    // Apart: the nearest points are an end of the segment, or a corner of the box.
    let to_box = |v: Vec2| {
        let dx = (lo.x - v.x).max(v.x - hi.x).max(0.0);
        let dy = (lo.y - v.y).max(v.y - hi.y).max(0.0);
        dx.hypot(dy)
    };
    let to_segment = |v: Vec2| {
        let t = if d.length_squared() > 0.0 {
            ((v - a).dot(d) / d.length_squared()).clamp(0.0, 1.0)
        } else {
            0.0
        };
        v.distance(a + d * t)
    };
    [
        Vec2::new(lo.x, lo.y),
        Vec2::new(hi.x, lo.y),
        Vec2::new(hi.x, hi.y),
        Vec2::new(lo.x, hi.y),
    ]
    .into_iter()
    .map(to_segment)
    .chain([to_box(a), to_box(b)])
    .fold(f32::INFINITY, f32::min)
}

/// Whether the disc of radius `r` about `centre` meets the box `b`: its point nearest the centre
/// lies within `r`.
pub fn disc_meets_box(centre: Vec2, r: f32, b: &Rect) -> bool {
    let nx = centre.x.clamp(b.x, b.right());
    let ny = centre.y.clamp(b.y, b.bottom());
    (nx - centre.x).hypot(ny - centre.y) < r
}

/// Whether two rectangles share interior points.
pub fn boxes_overlap(a: &Rect, b: &Rect) -> bool {
    a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn choose_takes_the_first_free_else_the_cheapest() {
        assert_eq!(
            choose([("a", 2.0), ("b", 0.0), ("c", 0.0)], 0.25),
            Some("b")
        );
        assert_eq!(
            choose([("a", 2.0), ("b", 1.0), ("c", 3.0)], 0.25),
            Some("b")
        );
        // The penalty for rank decides near ties: 1.0 + 0.25 * 1 > 1.1 + 0 ...
        assert_eq!(choose([("a", 1.1), ("b", 1.0)], 0.25), Some("a"));
        // ... and with none, equals go to the earlier.
        assert_eq!(choose([("a", 1.0), ("b", 1.0)], 0.0), Some("a"));
        assert_eq!(choose(Vec::<(u8, f32)>::new(), 0.0), None);
    }

    #[test]
    fn obstacles_measure_how_far_a_box_reaches_into_them() {
        let bounds = Rect::new(0.0, 0.0, 200.0, 100.0);
        let wall = Obstacle::new([120.0, 0.0], [120.0, 100.0], 4.0);
        // Near the edge a label is moved inside, 4 px to spare.
        let edge = clamp_into(Vec2::new(198.0, 50.0), 20.0, 10.0, bounds);
        assert_eq!(edge, Vec2::new(186.0, 50.0));
        assert_eq!(
            wall.overlap(Vec2::new(60.0, 50.0), Vec2::new(10.0, 5.0)),
            0.0
        );
        assert_eq!(
            wall.overlap(Vec2::new(112.0, 50.0), Vec2::new(10.0, 5.0)),
            4.0
        );
    }

    #[test]
    fn walls_meet_a_box_exactly_however_long_they_are() {
        let half = Vec2::new(4.0, 3.0);
        // A long thin rail between two of the points the overlap samples.
        let rail = Obstacle::new([0.0, 0.0], [0.0, 1000.0], 1.0);
        assert!(rail.meets(Vec2::new(0.0, 20.0), half));
        assert!(rail.meets(Vec2::new(4.5, 20.0), half));
        assert!(!rail.meets(Vec2::new(5.5, 20.0), half));
        // Round ends: a box just off the end's corner is clear.
        assert!(!rail.meets(Vec2::new(4.8, -3.8), half));
        // A bar is flat at its ends, and as wide as it says.
        let bar = Obstacle::bar([0.0, 0.0], [100.0, 0.0], 5.0);
        assert!(bar.meets(Vec2::new(50.0, 7.5), half));
        assert!(!bar.meets(Vec2::new(50.0, 8.5), half));
        assert!(!bar.meets(Vec2::new(104.5, 0.0), half));
        assert!(bar.meets(Vec2::new(103.5, 0.0), half));
        assert_eq!(bar.overlap(Vec2::new(50.0, 7.0), half), 1.0);
        // A slanted bar: the box beside its side, off its corner, is clear.
        let slant = Obstacle::bar([0.0, 0.0], [100.0, 100.0], 2.0);
        assert!(slant.meets(Vec2::new(50.0, 50.0), half));
        assert!(!slant.meets(Vec2::new(60.0, 40.0), half));
        assert!(!slant.meets(Vec2::new(106.0, 106.0), half));
        assert!(Obstacle::rect(Rect::new(0.0, 0.0, 10.0, 10.0)).meets(Vec2::new(13.5, 5.0), half));
        assert_eq!(
            segment_box_distance(Vec2::ZERO, Vec2::new(10.0, 0.0), Vec2::new(5.0, 8.0), half),
            5.0
        );
    }

    #[test]
    fn discs_and_boxes_meet_where_they_share_points() {
        let b = Rect::new(10.0, 10.0, 20.0, 10.0);
        assert!(disc_meets_box(Vec2::new(5.0, 15.0), 6.0, &b));
        assert!(!disc_meets_box(Vec2::new(5.0, 15.0), 4.0, &b));
        assert!(disc_meets_box(Vec2::new(20.0, 15.0), 0.5, &b));
        assert!(boxes_overlap(&b, &Rect::new(29.0, 19.0, 5.0, 5.0)));
        assert!(!boxes_overlap(&b, &Rect::new(30.0, 10.0, 5.0, 5.0)));
    }
}
