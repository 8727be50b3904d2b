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

/// A part of the drawing a label should not cover: the pixels within `r` of a segment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Obstacle {
    a: Vec2,
    b: Vec2,
    r: f32,
}

impl Obstacle {
    /// The pixels within `r` of the segment from `a` to `b`.
    pub fn new(a: impl Into<Vec2>, b: impl Into<Vec2>, r: f32) -> Self {
        Obstacle {
            a: a.into(),
            b: b.into(),
            r,
        }
    }

    /// A label already placed, centre `c` and half-size `half`.
    pub fn around_box(c: impl Into<Vec2>, half: impl Into<Vec2>) -> Self {
        let (c, half) = (c.into(), half.into());
        let w = (half.x - half.y).max(0.0);
        Obstacle::new([c.x - w, c.y], [c.x + w, c.y], half.y)
    }

    /// How far a box (centre `c`, half-size `half`) reaches into this obstacle, in pixels; 0
    /// when they are apart. Measured at points along the segment (exact enough for placing
    /// labels, and cheap).
    pub fn overlap(&self, c: Vec2, half: Vec2) -> f32 {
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
    fn discs_and_boxes_meet_where_they_share_points() {
        let b = Rect::new(10.0, 10.0, 20.0, 10.0);
        assert!(disc_meets_box(Vec2::new(5.0, 15.0), 6.0, &b));
        assert!(!disc_meets_box(Vec2::new(5.0, 15.0), 4.0, &b));
        assert!(disc_meets_box(Vec2::new(20.0, 15.0), 0.5, &b));
        assert!(boxes_overlap(&b, &Rect::new(29.0, 19.0, 5.0, 5.0)));
        assert!(!boxes_overlap(&b, &Rect::new(30.0, 10.0, 5.0, 5.0)));
    }
}
