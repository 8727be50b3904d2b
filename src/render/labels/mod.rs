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
//! marker's centre, if its text crosses a wall (a line that matters, [`Labels::wall`]), if
//! it lies nearer a segment it could be taken for than the one it names ([`Label::of_line`]),
//! or, for a label that names a marker ([`Label::of`]), if it lies nearer another marker or
//! farther than [`NEAR`] points from its own. Of those left, the first that covers no
//! obstacle and no marker's disc wins, else the one that covers least. A label with no place
//! left at any size is dropped; but a title, which then may cross a wall, and goes to its
//! first place if even that fails: it is never dropped.
//!
//! The markers are read from the panel's shapes (filled, opaque discs and squares: solutions,
//! joints, the joint point); a view adds what its shapes do not show ([`Labels::marker`]: the
//! phi cylinder's spheres), the lines a label should rather not cross ([`Labels::avoid`]: the
//! robot's ghosts, a curve) and those it must not ([`Labels::wall`]: the robot's ground,
//! rails, actuators and platform, the cylinder's Im φ ruler).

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
    /// title, which keeps its size, and a solution's number, which shrinks less (a tiny one
    /// reads as nobody's).
    fn scales(self) -> &'static [f32] {
        match self {
            Importance::Title => &[1.0],
            Importance::Number => &[1.0, 0.85],
            _ => &[1.0, 0.85, 0.72],
        }
    }

    /// Whether a label of this importance with no place clear of the walls crosses one rather
    /// than going: only a title does (it is never dropped); any other label goes, a joint's
    /// name too (where a drawing is so small and crowded that every place round the joint
    /// crosses a line, the name would only add to the clutter).
    fn may_cross_walls(self) -> bool {
        self == Importance::Title
    }
}

/// A label that names a marker ([`Label::of`]) lies within this many points of the marker's
/// edge (its text's nearest point), or it is dropped.
pub const NEAR: f32 = 10.0;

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

/// A segment a label names ([`Label::of_line`]) and those it could be taken for.
#[derive(Clone, Debug, PartialEq)]
struct NamedLine {
    own: (Vec2, Vec2),
    others: Vec<(Vec2, Vec2)>,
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
    line: Option<NamedLine>,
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
            line: None,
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

    /// The label names the segment `a`-`b` (an actuator it gives the length of): a place
    /// nearer one of `others` (the segments it could be taken for) than this one is refused.
    pub fn of_line(
        mut self,
        a: impl Into<Vec2>,
        b: impl Into<Vec2>,
        others: &[(Vec2, Vec2)],
    ) -> Label {
        self.line = Some(NamedLine {
            own: (a.into(), b.into()),
            others: others.to_vec(),
        });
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

/// What became of a label: a record kept until the next frame, for tests that check a drawn
/// label against what it names.
#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    /// Its text, spans run together.
    pub text: String,
    /// How much it matters.
    pub importance: Importance,
    /// Its box in target pixels, the veil included.
    pub rect: Rect,
    /// The marker it names ([`Label::of`]): centre and radius (0 where no marker of the
    /// panel is there).
    pub owner: Option<(Vec2, f32)>,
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
    walls: Vec<Obstacle>,
    taken: Vec<Rect>,
    placed: Vec<Record>,
}

impl Default for Labels {
    fn default() -> Self {
        Labels {
            bounds: Rect::new(0.0, 0.0, 0.0, 0.0),
            air: AIR,
            queue: Vec::new(),
            markers: Vec::new(),
            obstacles: Vec::new(),
            walls: Vec::new(),
            taken: Vec::new(),
            placed: Vec::new(),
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
        self.walls.clear();
        self.taken.clear();
        self.placed.clear();
    }

    /// The labels placed since [`Labels::begin`], in the order they were placed.
    pub fn placed(&self) -> &[Record] {
        &self.placed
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

    /// A line no label's text may cross (nor come within the panel's air of) where it has a
    /// place clear of it: the ground, a rail, an actuator, a ruler.
    pub fn wall(&mut self, obstacle: Obstacle) {
        self.walls.push(obstacle);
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
        let mut places = vec![None; queue.len()];
        for i in Self::order(&queue) {
            let label = &queue[i];
            let placed = self.find(glyphs, label, &markers);
            if let Some(p) = &placed {
                self.taken.push(p.rect);
                draw(glyphs, shapes, text, label, p);
                self.placed.push(Record {
                    text: label.spans.iter().map(|(t, _)| t.as_str()).collect(),
                    importance: label.importance,
                    rect: p.rect,
                    owner: label.owner.map(|own| (own, radius_at(&markers, own))),
                });
            }
            places[i] = placed;
        }
        places
    }

    /// Where `labels` would go if they were queued and placed now (with `shapes`' markers),
    /// without placing or drawing them: for a view that draws a line beside its labels,
    /// then makes it a wall and places them for good.
    pub fn preview(
        &self,
        glyphs: &Glyphs,
        shapes: &ShapeList,
        labels: &[Label],
    ) -> Vec<Option<Placed>> {
        let mut markers = markers_of(shapes, self.air / AIR);
        markers.extend_from_slice(&self.markers);
        let mut taken = self.taken.clone();
        let mut places = vec![None; labels.len()];
        let mut scratch = Labels {
            taken: Vec::new(),
            queue: Vec::new(),
            placed: Vec::new(),
            ..self.clone()
        };
        for i in Self::order(labels) {
            scratch.taken.clone_from(&taken);
            let placed = scratch.find(glyphs, &labels[i], &markers);
            if let Some(p) = &placed {
                taken.push(p.rect);
            }
            places[i] = placed;
        }
        places
    }

    /// The order labels are placed in: most important first, equals in the order they were
    /// queued (a stable sort).
    fn order(labels: &[Label]) -> Vec<usize> {
        let mut order: Vec<usize> = (0..labels.len()).collect();
        order.sort_by(|&a, &b| labels[b].importance.cmp(&labels[a].importance));
        order
    }

    /// The place of `label`: the first free candidate at the largest size that has one, of
    /// those whose text crosses no wall; where there is none, a title takes the first free one
    /// crossing a wall, and its first place if even that fails.
    fn find(&self, glyphs: &Glyphs, label: &Label, markers: &[(Vec2, f32)]) -> Option<Placed> {
        let clear = self.find_sized(glyphs, label, markers, false);
        if clear.is_some() || !label.importance.may_cross_walls() {
            return clear;
        }
        self.find_sized(glyphs, label, markers, true).or_else(|| {
            let spans = label.text_spans();
            let size = label.size;
            let w = glyphs.rich_width(&spans, size);
            let rect = label.boxed(label.candidates[0], &spans, w, size);
            Some(Placed {
                rect,
                size,
                candidate: 0,
            })
        })
    }

    /// The first free candidate at the largest size that has one (crossing walls only where
    /// `cross_walls`).
    fn find_sized(
        &self,
        glyphs: &Glyphs,
        label: &Label,
        markers: &[(Vec2, f32)],
        cross_walls: bool,
    ) -> Option<Placed> {
        let spans = label.text_spans();
        let bounds = label
            .within
            .map_or(self.bounds, |w| intersection(&w, &self.bounds));
        let inside = bounds.inset(self.air, self.air, self.air, self.air);
        let pad = label.veil.map_or(0.0, |v| v.pad);
        let ppp = self.air / AIR;
        let reach = label
            .owner
            .map(|own| (own, radius_at(markers, own) + NEAR * ppp));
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
                let named_other_line = label.line.as_ref().is_some_and(|line| {
                    let own = distance_to_segment(moved, line.own.0, line.own.1);
                    line.others
                        .iter()
                        .any(|(p, q)| distance_to_segment(moved, *p, *q) <= own)
                });
                let named_elsewhere = named_elsewhere || named_other_line;
                // The text itself (the veil may reach over a line), with the panel's air.
                let text_half =
                    Vec2::new(0.5 * rect.w - pad + self.air, 0.5 * rect.h - pad + self.air);
                let on_wall = !cross_walls && self.walls.iter().any(|o| o.meets(moved, text_half));
                let far = reach.is_some_and(|(own, most)| {
                    let text = rect.inset(pad, pad, pad, pad);
                    let dx = (text.x - own.x).max(own.x - text.right()).max(0.0);
                    let dy = (text.y - own.y).max(own.y - text.bottom()).max(0.0);
                    dx.hypot(dy) > most
                });
                if hard || named_elsewhere || on_wall || far {
                    return None;
                }
                let half = Vec2::new(0.5 * rect.w, 0.5 * rect.h);
                let covered: f32 = self
                    .obstacles
                    .iter()
                    .chain(&label.avoiding)
                    .chain(&self.walls)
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
        None
    }
}

/// The distance from `p` to the segment `a`-`b`.
fn distance_to_segment(p: Vec2, a: Vec2, b: Vec2) -> f32 {
    let d = b - a;
    let t = if d.length_squared() > 0.0 {
        ((p - a).dot(d) / d.length_squared()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    p.distance(a + d * t)
}

/// The radius of the marker at `point` (0 where none is there).
fn radius_at(markers: &[(Vec2, f32)], point: Vec2) -> f32 {
    markers
        .iter()
        .filter(|(m, _)| m.distance(point) <= 0.5)
        .map(|(_, r)| *r)
        .fold(0.0, f32::max)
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
    fn a_wall_turns_a_label_to_its_next_place_or_out_but_not_a_title() {
        let mut labels = Labels::default();
        labels.begin(Rect::new(0.0, 0.0, 300.0, 100.0), 1.0);
        // An upright line at x = 100.
        labels.wall(Obstacle::new([100.0, 0.0], [100.0, 100.0], 1.0));
        let across = [100.0, 50.0];
        labels.add(
            Label::new("l1 = 0.7 m", 17.0, white(), Importance::Length)
                .at(across, HAlign::Center, VAlign::Center)
                .at([200.0, 50.0], HAlign::Center, VAlign::Center),
        );
        labels.add(Label::new("3", 17.0, white(), Importance::Number).at(
            [100.0, 20.0],
            HAlign::Center,
            VAlign::Center,
        ));
        labels.add(Label::new("Robot", 17.0, white(), Importance::Title).at(
            [100.0, 85.0],
            HAlign::Center,
            VAlign::Center,
        ));
        let p = placed(&mut labels, &mut ShapeList::new());
        assert_eq!(p[0].as_ref().map(|p| p.candidate), Some(1), "{p:?}");
        assert!(
            p[1].is_none(),
            "every place of the number crosses the wall: {p:?}"
        );
        assert!(p[2].is_some(), "a title is never dropped");
        // Only what was placed is recorded.
        let texts: Vec<&str> = labels.placed().iter().map(|r| r.text.as_str()).collect();
        assert_eq!(texts, ["Robot", "l1 = 0.7 m"]);
    }

    #[test]
    fn a_number_stays_near_its_marker_and_a_length_near_its_own_segment() {
        let mut labels = Labels::default();
        labels.begin(Rect::new(0.0, 0.0, 400.0, 200.0), 1.0);
        let mut shapes = ShapeList::new();
        let disc = [100.0, 100.0];
        shapes.circle(disc, 6.0, Paint::fill(white()));
        // Wanted 30 px off the disc, then beside it.
        labels.add(
            Label::new("2", 17.0, white(), Importance::Number)
                .of(disc)
                .at([136.0, 100.0], HAlign::Left, VAlign::Center)
                .at([110.0, 100.0], HAlign::Left, VAlign::Center),
        );
        // A length label of the segment on the left, wanted nearer the one on the right.
        let (own, other) = (
            (Vec2::new(250.0, 20.0), Vec2::new(250.0, 180.0)),
            (Vec2::new(350.0, 20.0), Vec2::new(350.0, 180.0)),
        );
        labels.add(
            Label::new("l1", 17.0, white(), Importance::Length)
                .of_line(own.0, own.1, &[other])
                .at([320.0, 100.0], HAlign::Center, VAlign::Center)
                .at([280.0, 100.0], HAlign::Center, VAlign::Center),
        );
        let p = placed(&mut labels, &mut shapes);
        assert_eq!(p[0].as_ref().map(|p| p.candidate), Some(1), "{p:?}");
        assert_eq!(p[1].as_ref().map(|p| p.candidate), Some(1), "{p:?}");
        let record = &labels.placed()[0];
        assert_eq!(record.owner, Some((Vec2::from(disc), 6.0)));
    }

    #[test]
    fn a_preview_places_nothing() {
        let mut labels = Labels::default();
        labels.begin(Rect::new(0.0, 0.0, 300.0, 100.0), 1.0);
        let at = [100.0, 50.0];
        let queued = [
            Label::new("A1", 17.0, white(), Importance::Name).at(
                at,
                HAlign::Center,
                VAlign::Center,
            ),
            Label::new("0.5", 17.0, white(), Importance::Tick).at(
                at,
                HAlign::Center,
                VAlign::Center,
            ),
        ];
        let glyphs = Glyphs::new().unwrap();
        let seen = labels.preview(&glyphs, &ShapeList::new(), &queued);
        assert!(seen[0].is_some() && seen[1].is_none(), "{seen:?}");
        assert!(labels.placed().is_empty());
        // Placed for good, they go where the preview said.
        for l in queued {
            labels.add(l);
        }
        assert_eq!(placed(&mut labels, &mut ShapeList::new()), seen);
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
