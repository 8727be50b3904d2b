//! The one label placer of every view: each panel's text goes through its [`Labels`], which
//! knows every text box and marker of the panel and places each label at the first free one of
//! its candidate places, shrinks or drops the least important, and never lets one leave the
//! panel.
//!
//! A view queues its labels ([`Labels::add`]) while it draws its shapes; the panel's overlay
//! places them all when the view is done ([`Labels::place`]), most important first
//! ([`Importance`]). For each label, at its full size and then at two smaller ones, the
//! candidates are tried in order: a candidate is moved inside the panel if it lies partly
//! outside (that counts against it), and refused if it covers a label placed already or a
//! marker's centre. Of those left, the first that covers no obstacle and no marker's disc wins,
//! else the one that covers least. A label with no place left at any size is dropped (a title
//! never is: it goes to its first place).
//!
//! The markers are read from the panel's shapes (filled, opaque discs and squares: solutions,
//! joints, the joint point); a view adds what its shapes do not show ([`Labels::marker`]: the
//! phi cylinder's spheres) and the lines a label should rather not cross
//! ([`Labels::avoid`]: the robot's legs).

mod geometry;

use glam::Vec2;

pub use geometry::{
    Obstacle, boxes_overlap, choose, clamp_into, clash, disc_meets_box, label_centre,
};

use super::layout::Rect;
use super::palette::Rgba;
use super::shapes::{Paint, ShapeKind, ShapeList};
use super::text::{CAP_HEIGHT, Glyphs, HAlign, Span, TextList, VAlign, row_height};

/// How much a label matters: where two cannot both have their place, the lesser gives way
/// (to a later candidate, a smaller size, or out). This is the one place the order is
/// written; the variants run from least to most important.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Importance {
    /// A number on an axis or a ruler (tick labels, the cylinder's Im φ ruler): the grid
    /// says nearly as much, so it goes first.
    Tick,
    /// A length or value beside what it measures (the robot's "l₁ = 0.700 m").
    Length,
    /// A note that explains a panel ("height = (2/π)·atan(Im φ)", "this design").
    Note,
    /// A solution's number beside its marker, leg or sphere.
    Number,
    /// The name of a point or a region: a joint (A₁, B₂), λ₀ and λπ, the angles round the
    /// cylinder, a region of the design map.
    Name,
    /// A panel's title, an axis title, a readout, a legend's rows: never dropped.
    Title,
}

impl Importance {
    /// The sizes tried, as fractions of the label's own: smaller before dropping, except for a
    /// title, which keeps its size.
    fn scales(self) -> &'static [f32] {
        match self {
            Importance::Title => &[1.0],
            _ => &[1.0, 0.85, 0.72],
        }
    }
}

/// A veil of the background under a label, so that it reads over lines.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Veil {
    /// Its colour (usually the background, translucent).
    pub fill: Rgba,
    /// How far it reaches beyond the text, pixels.
    pub pad: f32,
    /// Corner radius, pixels.
    pub corner: f32,
}

/// Where a label may go.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Candidate {
    /// Anchored at a point as [`TextList::text`] anchors text.
    Anchor(Vec2, HAlign, VAlign),
    /// Beside a point: `gap` pixels from it in the unit direction `dir`.
    Beside(Vec2, Vec2, f32),
}

/// One label waiting for its place: text, style, importance and candidate places in order of
/// preference.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    spans: Vec<(String, bool)>,
    size: f32,
    colour: Rgba,
    importance: Importance,
    candidates: Vec<Candidate>,
    veil: Option<Veil>,
    owner: Option<Vec2>,
    within: Option<Rect>,
    avoiding: Vec<Obstacle>,
}

impl Label {
    /// The label's text as [`TextList::rich`] takes it: measured to place it, drawn once
    /// placed.
    fn text_spans(&self) -> Vec<Span<'_>> {
        self.spans
            .iter()
            .map(|(t, sub)| Span {
                text: t,
                subscript: *sub,
            })
            .collect()
    }

    /// `text` at `size` pixels in `colour`, with no place yet (add some with [`Label::at`] and
    /// [`Label::beside`]).
    pub fn new(text: &str, size: f32, colour: Rgba, importance: Importance) -> Label {
        Label::rich(&[Span::normal(text)], size, colour, importance)
    }

    /// A row of spans (normal text and subscripts), as [`TextList::rich`] lays them out.
    pub fn rich(spans: &[Span<'_>], size: f32, colour: Rgba, importance: Importance) -> Label {
        Label {
            spans: spans
                .iter()
                .map(|s| (s.text.to_string(), s.subscript))
                .collect(),
            size: size.max(1.0),
            colour,
            importance,
            candidates: Vec::new(),
            veil: None,
            owner: None,
            within: None,
            avoiding: Vec::new(),
        }
    }

    /// A candidate place: anchored at `anchor` as `h` and `v` say.
    pub fn at(mut self, anchor: [f32; 2], h: HAlign, v: VAlign) -> Label {
        self.candidates.push(Candidate::Anchor(anchor.into(), h, v));
        self
    }

    /// Candidate places beside `point`: `gap` pixels from it in each of `dirs` (unit
    /// vectors), in that order.
    pub fn beside(mut self, point: impl Into<Vec2>, dirs: &[Vec2], gap: f32) -> Label {
        let point = point.into();
        self.candidates.extend(
            dirs.iter()
                .map(|&d| Candidate::Beside(point, d.normalize_or_zero(), gap)),
        );
        self
    }

    /// The eight places around a point, as anchors `dx` pixels beside it and `dy` above or
    /// below it: the four diagonals (up and to the right first: solutions come in mirrored
    /// pairs, and a mirrored partner's number goes the other way), then the four sides.
    pub fn around(mut self, point: [f32; 2], dx: f32, dy: f32) -> Label {
        let [x, y] = point;
        for (sx, sy) in [
            (1.0, -1.0),
            (-1.0, -1.0),
            (1.0, 1.0),
            (-1.0, 1.0),
            (1.0, 0.0),
            (-1.0, 0.0),
            (0.0, -1.0),
            (0.0, 1.0),
        ] {
            let h = match sx {
                s if s > 0.0 => HAlign::Left,
                s if s < 0.0 => HAlign::Right,
                _ => HAlign::Center,
            };
            let v = match sy {
                s if s < 0.0 => VAlign::Baseline,
                s if s > 0.0 => VAlign::Top,
                _ => VAlign::Center,
            };
            self = self.at([x + sx * dx, y + sy * dy], h, v);
        }
        self
    }

    /// The label names the marker at `point`: a place nearer another marker than this one is
    /// refused (two solutions nearly coincide; a number there would name the wrong one).
    pub fn of(mut self, point: [f32; 2]) -> Label {
        self.owner = Some(point.into());
        self
    }

    /// Keeps the label inside `rect` as well as inside the panel.
    pub fn within(mut self, rect: Rect) -> Label {
        self.within = Some(rect);
        self
    }

    /// Pixels this label (and no other) should rather not cover, besides the panel's
    /// obstacles.
    pub fn avoiding(mut self, obstacle: Obstacle) -> Label {
        self.avoiding.push(obstacle);
        self
    }

    /// A veil of `fill` under the text, `pad` pixels beyond it, with rounded corners.
    pub fn veil(mut self, fill: Rgba, pad: f32, corner: f32) -> Label {
        self.veil = Some(Veil { fill, pad, corner });
        self
    }

    /// The label's box (as [`TextList::row_boxes`] measures it, the veil included) at `size`
    /// pixels, `w` wide, at `candidate`. The anchor's vertical alignment is that of the
    /// capitals, as [`TextList::text`] has it; a subscript reaches below.
    fn boxed(&self, candidate: Candidate, spans: &[Span<'_>], w: f32, size: f32) -> Rect {
        let cap = CAP_HEIGHT * size;
        let h = row_height(spans, size);
        let pad = self.veil.map_or(0.0, |v| v.pad);
        let (x, y) = match candidate {
            Candidate::Anchor(a, ha, va) => {
                let x = match ha {
                    HAlign::Left => a.x,
                    HAlign::Center => a.x - 0.5 * w,
                    HAlign::Right => a.x - w,
                };
                let y = match va {
                    VAlign::Top => a.y,
                    VAlign::Center => a.y - 0.5 * cap,
                    VAlign::Baseline => a.y - cap,
                };
                (x - pad, y - pad)
            }
            Candidate::Beside(p, dir, gap) => {
                let c = label_centre(p, dir, gap, w + 2.0 * pad, h + 2.0 * pad);
                (c.x - 0.5 * w - pad, c.y - 0.5 * h - pad)
            }
        };
        Rect::new(x, y, w + 2.0 * pad, h + 2.0 * pad)
    }
}

/// A label given its place.
#[derive(Clone, Debug, PartialEq)]
pub struct Placed {
    /// Its box in target pixels (the veil included).
    pub rect: Rect,
    /// The size it is drawn at, pixels.
    pub size: f32,
    /// Which of its candidates it took.
    pub candidate: usize,
}

/// The labels of one panel: what is queued, the markers and obstacles they keep off, and the
/// boxes taken.
#[derive(Clone, Debug)]
pub struct Labels {
    bounds: Rect,
    air: f32,
    queue: Vec<Label>,
    markers: Vec<(Vec2, f32)>,
    obstacles: Vec<Obstacle>,
    taken: Vec<Rect>,
}

impl Default for Labels {
    fn default() -> Self {
        Labels {
            bounds: Rect::new(0.0, 0.0, 0.0, 0.0),
            air: AIR,
            queue: Vec::new(),
            markers: Vec::new(),
            obstacles: Vec::new(),
            taken: Vec::new(),
        }
    }
}

/// Labels keep this many pixels (at one pixel per point) from each other and from the
/// panel's edge.
const AIR: f32 = 2.0;

impl Labels {
    /// Forgets the last frame's labels; the new ones stay inside `bounds` (the panel), at
    /// `ppp` pixels per point.
    pub fn begin(&mut self, bounds: Rect, ppp: f32) {
        self.bounds = bounds;
        self.air = AIR * ppp;
        self.queue.clear();
        self.markers.clear();
        self.obstacles.clear();
        self.taken.clear();
    }

    /// Queues `label` for [`Labels::place`]; one without a candidate is ignored.
    pub fn add(&mut self, label: Label) {
        if !label.candidates.is_empty() {
            self.queue.push(label);
        }
    }

    /// A marker the shapes do not show (centre and radius, pixels): no label covers its
    /// centre, and a label rather stays off its disc.
    pub fn marker(&mut self, centre: impl Into<Vec2>, radius: f32) {
        self.markers.push((centre.into(), radius));
    }

    /// Pixels a label should rather not cover (a leg, a curve).
    pub fn avoid(&mut self, obstacle: Obstacle) {
        self.obstacles.push(obstacle);
    }

    /// A region no label may take (a notice's card).
    pub fn keep_clear(&mut self, rect: Rect) {
        self.taken.push(rect);
    }

    /// Places every queued label, most important first, and draws those that found a place
    /// into `text` (their veils into `shapes`); the markers of `shapes` are kept clear. Returns
    /// the places in the order the labels were queued (`None`: dropped).
    pub fn place(
        &mut self,
        glyphs: &mut Glyphs,
        shapes: &mut ShapeList,
        text: &mut TextList,
    ) -> Vec<Option<Placed>> {
        let mut markers = markers_of(shapes, self.air / AIR);
        markers.extend_from_slice(&self.markers);
        let queue = std::mem::take(&mut self.queue);
        let mut order: Vec<usize> = (0..queue.len()).collect();
        // Most important first; equals in the order they were queued (a stable sort).
        order.sort_by(|&a, &b| queue[b].importance.cmp(&queue[a].importance));
        let mut places = vec![None; queue.len()];
        for i in order {
            let label = &queue[i];
            let placed = self.find(glyphs, label, &markers);
            if let Some(p) = &placed {
                self.taken.push(p.rect);
                draw(glyphs, shapes, text, label, p);
            }
            places[i] = placed;
        }
        places
    }

    /// The place of `label`: the first free candidate at the largest size that has one.
    fn find(&self, glyphs: &Glyphs, label: &Label, markers: &[(Vec2, f32)]) -> Option<Placed> {
        let spans = label.text_spans();
        let bounds = label
            .within
            .map_or(self.bounds, |w| intersection(&w, &self.bounds));
        let inside = bounds.inset(self.air, self.air, self.air, self.air);
        for &scale in label.importance.scales() {
            let size = (label.size * scale).round().max(1.0);
            let w = glyphs.rich_width(&spans, size);
            let scored = label.candidates.iter().enumerate().filter_map(|(k, &c)| {
                let wanted = label.boxed(c, &spans, w, size);
                if wanted.w > inside.w || wanted.h > inside.h {
                    return None;
                }
                let centre = Vec2::new(wanted.x + 0.5 * wanted.w, wanted.y + 0.5 * wanted.h);
                // (clamp_into keeps 4 pixels to spare; the panel's air is what is kept.)
                let spare = self.air - 4.0;
                let moved = clamp_into(
                    centre,
                    wanted.w,
                    wanted.h,
                    bounds.inset(spare, spare, spare, spare),
                );
                let rect = Rect::new(
                    moved.x - 0.5 * wanted.w,
                    moved.y - 0.5 * wanted.h,
                    wanted.w,
                    wanted.h,
                );
                let spaced = rect.inset(-self.air, -self.air, -self.air, -self.air);
                let hard = self.taken.iter().any(|t| boxes_overlap(t, &spaced))
                    || markers.iter().any(|(m, _)| spaced.contains(m.to_array()));
                let named_elsewhere = label.owner.is_some_and(|own| {
                    let c = Vec2::new(rect.x + 0.5 * rect.w, rect.y + 0.5 * rect.h);
                    markers
                        .iter()
                        .any(|(m, _)| m.distance(own) > 0.5 && c.distance(*m) <= c.distance(own))
                });
                if hard || named_elsewhere {
                    return None;
                }
                let half = Vec2::new(0.5 * rect.w, 0.5 * rect.h);
                let covered: f32 = self
                    .obstacles
                    .iter()
                    .chain(&label.avoiding)
                    .map(|o| o.overlap(moved, half))
                    .sum();
                let on_discs: f32 = markers
                    .iter()
                    .filter(|(m, r)| disc_meets_box(*m, *r, &rect))
                    .map(|(_, r)| *r)
                    .sum();
                let cost = covered + on_discs + moved.distance(centre);
                Some((
                    Placed {
                        rect,
                        size,
                        candidate: k,
                    },
                    cost,
                ))
            });
            if let Some(p) = choose(scored, 0.25) {
                return Some(p);
            }
        }
        if label.importance == Importance::Title {
            let size = label.size;
            let w = glyphs.rich_width(&spans, size);
            let rect = label.boxed(label.candidates[0], &spans, w, size);
            return Some(Placed {
                rect,
                size,
                candidate: 0,
            });
        }
        None
    }
}

/// The rectangle `a` and `b` share (empty, at `a`'s corner, where they share none).
fn intersection(a: &Rect, b: &Rect) -> Rect {
    let (x0, y0) = (a.x.max(b.x), a.y.max(b.y));
    let (x1, y1) = (a.right().min(b.right()), a.bottom().min(b.bottom()));
    Rect::new(x0, y0, (x1 - x0).max(0.0), (y1 - y0).max(0.0))
}

/// The markers among `shapes` (centre and radius): filled, opaque discs and squares of a
/// marker's size (the veils under labels are translucent; rings, lines and large cards are
/// not markers), unless an opaque card drawn later hides the centre (a notice's). `ppp` is
/// pixels per point.
pub fn markers_of(shapes: &ShapeList, ppp: f32) -> Vec<(Vec2, f32)> {
    let all = shapes.instances();
    let hidden = |k: usize, c: [f32; 2]| {
        all[k + 1..].iter().any(|s| {
            let (p0, half, _, _) = s.geometry();
            s.kind() == ShapeKind::Box
                && s.paint().fill.a >= 0.9
                && half[0].min(half[1]) > 12.0 * ppp
                && (c[0] - p0[0]).abs() < half[0]
                && (c[1] - p0[1]).abs() < half[1]
        })
    };
    all.iter()
        .enumerate()
        .filter(|&(k, s)| !hidden(k, s.geometry().0))
        .filter_map(|(_, s)| {
            let (p0, p1, radius, _) = s.geometry();
            if s.paint().fill.a < 0.9 {
                return None;
            }
            let r = match s.kind() {
                ShapeKind::Circle => radius,
                ShapeKind::Box if p1[0] <= 12.0 * ppp && p1[1] <= 12.0 * ppp => p1[0].max(p1[1]),
                _ => return None,
            };
            (r >= 2.0 && r <= 16.0 * ppp).then_some((Vec2::from(p0), r))
        })
        .collect()
}

/// Draws `label` at its place.
fn draw(
    glyphs: &mut Glyphs,
    shapes: &mut ShapeList,
    text: &mut TextList,
    label: &Label,
    p: &Placed,
) {
    let pad = label.veil.map_or(0.0, |v| v.pad);
    if let Some(v) = label.veil {
        shapes.rounded_rect(
            [p.rect.x + 0.5 * p.rect.w, p.rect.y + 0.5 * p.rect.h],
            [0.5 * p.rect.w, 0.5 * p.rect.h],
            v.corner,
            Paint::fill(v.fill),
        );
    }
    let spans = label.text_spans();
    text.rich(
        glyphs,
        &spans,
        [p.rect.x + pad, p.rect.y + pad],
        p.size,
        label.colour,
        HAlign::Left,
        VAlign::Top,
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    fn white() -> Rgba {
        Rgba::from_srgb8([255, 255, 255])
    }

    fn placed(labels: &mut Labels, shapes: &mut ShapeList) -> Vec<Option<Placed>> {
        let mut glyphs = Glyphs::new().unwrap();
        let mut text = TextList::new();
        labels.place(&mut glyphs, shapes, &mut text)
    }

    #[test]
    fn the_more_important_label_keeps_its_place_and_the_lesser_moves_or_goes() {
        let mut labels = Labels::default();
        labels.begin(Rect::new(0.0, 0.0, 300.0, 100.0), 1.0);
        let at = [100.0, 50.0];
        // A tick label queued first, a joint name at the same place after it: the name wins.
        labels.add(Label::new("0.5", 17.0, white(), Importance::Tick).at(
            at,
            HAlign::Center,
            VAlign::Center,
        ));
        labels.add(Label::new("A1", 17.0, white(), Importance::Name).at(
            at,
            HAlign::Center,
            VAlign::Center,
        ));
        // A length label with a second place to go to.
        labels.add(
            Label::new("l1 = 0.7 m", 17.0, white(), Importance::Length)
                .at(at, HAlign::Center, VAlign::Center)
                .at([200.0, 50.0], HAlign::Center, VAlign::Center),
        );
        let p = placed(&mut labels, &mut ShapeList::new());
        assert!(p[0].is_none(), "the tick label gives way: {p:?}");
        assert_eq!(p[1].as_ref().map(|p| p.candidate), Some(0));
        assert_eq!(p[2].as_ref().map(|p| p.candidate), Some(1));
    }

    #[test]
    fn labels_stay_inside_the_panel_and_off_marker_centres() {
        let mut labels = Labels::default();
        let bounds = Rect::new(0.0, 0.0, 200.0, 100.0);
        labels.begin(bounds, 1.0);
        let mut shapes = ShapeList::new();
        shapes.circle([100.0, 50.0], 5.0, Paint::fill(white()));
        // Wanted over the marker, then past the right edge.
        labels.add(
            Label::new("3", 17.0, white(), Importance::Number)
                .at([100.0, 50.0], HAlign::Center, VAlign::Center)
                .at([199.0, 50.0], HAlign::Left, VAlign::Center),
        );
        let p = placed(&mut labels, &mut shapes);
        let r = p[0].as_ref().map(|p| p.rect).unwrap();
        assert!(r.x >= 0.0 && r.right() <= 200.0, "{r:?}");
        assert!(!r.contains([100.0, 50.0]), "{r:?}");
    }

    #[test]
    fn numbers_of_nearly_coincident_solutions_do_not_run_together() {
        // Two pairs of discs 6 px apart (as near the singularity curve), and two apart.
        let discs = [
            [100.0, 200.0],
            [94.0, 200.0],
            [300.0, 200.0],
            [306.0, 200.0],
            [200.0, 180.0],
            [200.0, 220.0],
        ];
        let mut labels = Labels::default();
        labels.begin(Rect::new(0.0, 0.0, 400.0, 400.0), 1.0);
        let mut shapes = ShapeList::new();
        for d in discs {
            shapes.circle(d, 7.0, Paint::fill(white()));
        }
        for (i, d) in discs.iter().enumerate() {
            labels.add(
                Label::new(&(i + 1).to_string(), 17.0, white(), Importance::Number)
                    .of(*d)
                    .around(*d, 13.0, 9.0),
            );
        }
        let boxes: Vec<Rect> = placed(&mut labels, &mut shapes)
            .into_iter()
            .map(|p| p.map(|p| p.rect).unwrap())
            .collect();
        for (a, ba) in boxes.iter().enumerate() {
            for bb in &boxes[a + 1..] {
                assert!(!boxes_overlap(ba, bb), "{boxes:?}");
            }
            // Nearer its own disc than any other.
            let c = Vec2::new(ba.x + 0.5 * ba.w, ba.y + 0.5 * ba.h);
            let own = c.distance(discs[a].into());
            for (k, d) in discs.iter().enumerate() {
                assert!(k == a || c.distance((*d).into()) > own, "{a}: {boxes:?}");
            }
        }
    }

    #[test]
    fn a_label_with_no_room_shrinks_then_is_dropped() {
        let mut labels = Labels::default();
        labels.begin(Rect::new(0.0, 0.0, 50.0, 40.0), 1.0);
        let wide = Label::new("a long length label", 17.0, white(), Importance::Length).at(
            [30.0, 20.0],
            HAlign::Center,
            VAlign::Center,
        );
        labels.add(wide);
        let short = Label::new("l1 = 0.7", 17.0, white(), Importance::Length).at(
            [30.0, 20.0],
            HAlign::Center,
            VAlign::Center,
        );
        labels.add(short);
        let p = placed(&mut labels, &mut ShapeList::new());
        assert!(p[0].is_none());
        assert!(p[1].as_ref().is_some_and(|p| p.size < 17.0), "{p:?}");
    }
}
