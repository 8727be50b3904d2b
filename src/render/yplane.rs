//! The complex y plane (paper p6): axes `Re y` and `Im y` in metres, the six solutions as discs
//! in their colours with their numbers, the selected one in a white rounded square (as in the
//! paper). Shapes and text over a cached ground with the grid ([`ground`]).

use super::axes::{self, Axis, Mapping, TickFormat};
use super::error::RenderError;
use super::frame::{Anchor, Frame};
use super::ground;
use super::labels;
use super::layout::{Panel, Rect};
use super::overlay::PrepareContext;
use super::shapes::Paint;
use super::text::{CAP_HEIGHT, HAlign, Span, VAlign};
use super::view::{Content, Layers, PanelView, Setup};

/// The y-plane view: its ground is its one field.
#[derive(Debug)]
pub struct YPlaneView;

impl YPlaneView {
    /// The view with its own ground and overlay buffers.
    pub fn new(s: &Setup<'_>) -> Result<PanelView<Self>, RenderError> {
        Ok(PanelView::new(s, YPlaneView, vec![ground::layer(s)?]))
    }
}

/// Where the complex y plane is drawn in a panel, and which part of it is shown.
pub fn mapping(frame: &Frame, panel: Rect, ppp: f32) -> Mapping {
    let plot = axes::plot_area(panel, ppp);
    let range = frame.ranges.y_plane.shown(plot.w, plot.h, Anchor::Centre);
    Mapping { rect: plot, range }
}

impl Content for YPlaneView {
    const PANEL: Panel = Panel::YPlane;

    fn prepare(
        &mut self,
        cx: &mut PrepareContext<'_>,
        layers: &mut Layers,
        frame: &Frame,
        viewport: Rect,
    ) -> Result<(), RenderError> {
        let p = cx.palette;
        let ppp = cx.ppp;
        let map = mapping(frame, viewport, ppp);
        let (plot, range) = (map.rect, map.range);
        let o = &mut layers.overlay;
        ground::prepare(
            &mut layers.fields[0],
            cx,
            &map,
            TickFormat::Decimal,
            TickFormat::Decimal,
            p.outside,
        );
        axes::draw_axes(
            &mut o.painter(cx),
            &map,
            Axis {
                title: &[Span::normal("Re y  (m)")],
                format: TickFormat::Decimal,
            },
            Axis {
                title: &[Span::normal("Im y  (m)")],
                format: TickFormat::Decimal,
            },
        );

        o.shapes.set_clip(plot);
        // The real axis, where real solutions lie, and the imaginary axis.
        let left = map.to_px(range.x_min, 0.0);
        let right = map.to_px(range.x_max, 0.0);
        o.shapes.segment(left, right, 2.0 * ppp, p.axis);
        let bottom = map.to_px(0.0, range.y_min);
        let top = map.to_px(0.0, range.y_max);
        o.shapes
            .segment(bottom, top, 1.0 * ppp, p.axis.with_alpha(0.6));

        let radius = 7.0 * ppp;
        let mut labels = Vec::new();
        for (i, s) in frame.solutions.iter().enumerate() {
            let c = map.to_px(s.y.re, s.y.im);
            o.shapes.circle(
                c,
                radius,
                Paint::filled_outlined(p.solutions[i], p.background, 1.5 * ppp),
            );
            labels.push((i, c));
        }
        if let Some(s) = frame.solutions.get(frame.selected) {
            let c = map.to_px(s.y.re, s.y.im);
            // The paper's white rounded square, on a dark underlay so it shows over anything; on
            // the light theme a dark square instead (white would vanish on white).
            let half = radius + 5.0 * ppp;
            let corner = 4.0 * ppp;
            if p.background.r > 0.5 {
                o.shapes.rounded_rect(
                    c,
                    [half, half],
                    corner,
                    Paint::stroke(p.marker_outline, 2.5 * ppp),
                );
            } else {
                o.shapes.rounded_rect(
                    c,
                    [half, half],
                    corner,
                    Paint::stroke(p.marker_outline, 5.0 * ppp),
                );
                o.shapes
                    .rounded_rect(c, [half, half], corner, Paint::stroke(p.marker, 2.5 * ppp));
            }
        }
        o.shapes.clear_clip();

        // Numbers beside the discs, placed by `number_boxes`.
        let label = (axes::size::LABEL * ppp).round();
        let shown: Vec<_> = labels.iter().filter(|(_, c)| plot.contains(*c)).collect();
        let discs: Vec<[f32; 2]> = labels.iter().map(|(_, c)| *c).collect();
        let widths: Vec<f32> = shown
            .iter()
            .map(|(i, _)| cx.glyphs.width(&(i + 1).to_string(), label))
            .collect();
        let numbers: Vec<(usize, f32)> = shown.iter().map(|(i, _)| *i).zip(widths).collect();
        let boxes = number_boxes(&discs, &numbers, radius, CAP_HEIGHT * label, ppp);
        for ((i, _), b) in numbers.iter().zip(boxes) {
            o.text.text(
                cx.glyphs,
                &(i + 1).to_string(),
                [b.x, b.bottom()],
                label,
                p.text,
                HAlign::Left,
                VAlign::Baseline,
            );
        }
        Ok(())
    }
}

/// Where the numbers of the discs go: for each `(index, ink width)` of `numbers` (in drawing
/// order; `index` into `discs`, the discs' centres, `radius` pixels), the box of its ink, a
/// digit's height (`cap`) tall.
///
/// Solutions come in pairs (y, -y) and conjugates, so a number goes up and to the right of its
/// disc, which stays clear of a mirrored partner, unless there it would cover a disc or an
/// earlier number or lie nearer another disc than its own (two solutions nearly coincide);
/// then to the first free one of the other diagonals, then of the four sides.
pub fn number_boxes(
    discs: &[[f32; 2]],
    numbers: &[(usize, f32)],
    radius: f32,
    cap: f32,
    ppp: f32,
) -> Vec<Rect> {
    let centres: Vec<glam::Vec2> = discs.iter().map(|c| glam::Vec2::from(*c)).collect();
    let mut taken: Vec<Rect> = Vec::new();
    for &(i, w) in numbers {
        let Some(&own) = centres.get(i) else {
            continue;
        };
        let (dx, dy) = (radius + 6.0 * ppp, radius + 2.0 * ppp);
        let boxed = |sx: f32, sy: f32| {
            let x = match sx {
                s if s > 0.0 => own.x + dx,
                s if s < 0.0 => own.x - dx - w,
                _ => own.x - 0.5 * w,
            };
            let baseline = match sy {
                s if s < 0.0 => own.y - dy,
                s if s > 0.0 => own.y + dy + cap,
                _ => own.y + 0.5 * cap,
            };
            Rect::new(x, baseline - cap, w, cap)
        };
        let candidates = [
            (1.0, -1.0),
            (-1.0, -1.0),
            (1.0, 1.0),
            (-1.0, 1.0),
            (1.0, 0.0),
            (-1.0, 0.0),
            (0.0, -1.0),
            (0.0, 1.0),
        ]
        .map(|(x, y)| boxed(x, y));
        let apart = 3.0 * ppp;
        let free = |b: &Rect| {
            let centre = glam::Vec2::new(b.x + 0.5 * b.w, b.y + 0.5 * b.h);
            // A disc at the very same place cannot be told apart anyway.
            let nearest_is_own = centres
                .iter()
                .all(|d| *d == own || centre.distance(*d) > centre.distance(own));
            let b = b.inset(-apart, -apart, -apart, -apart);
            nearest_is_own
                && !taken.iter().any(|t| labels::boxes_overlap(t, &b))
                && !centres
                    .iter()
                    .enumerate()
                    .any(|(k, d)| k != i && labels::disc_meets_box(*d, radius, &b))
        };
        let scored = candidates.iter().map(|b| (*b, labels::clash(!free(b))));
        taken.push(labels::choose(scored, 0.0).unwrap_or(candidates[0]));
    }
    taken
}

#[cfg(test)]
mod tests {
    use super::*;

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
        let numbers: Vec<(usize, f32)> = (0..6).map(|i| (i, 8.0)).collect();
        let boxes = number_boxes(&discs, &numbers, 7.0, 11.0, 1.0);
        assert_eq!(boxes.len(), 6);
        for (a, ba) in boxes.iter().enumerate() {
            for bb in &boxes[a + 1..] {
                assert!(!labels::boxes_overlap(ba, bb), "{boxes:?}");
            }
            // Nearer its own disc than any other.
            let c = glam::Vec2::new(ba.x + 0.5 * ba.w, ba.y + 0.5 * ba.h);
            let own = c.distance(discs[a].into());
            for (k, d) in discs.iter().enumerate() {
                assert!(k == a || c.distance((*d).into()) > own, "{a}: {boxes:?}");
            }
        }
        // A lone disc's number goes up and to the right, as before.
        let lone = number_boxes(&[[50.0, 50.0]], &[(0, 8.0)], 7.0, 11.0, 1.0);
        assert_eq!(lone[0], Rect::new(63.0, 30.0, 8.0, 11.0));
    }
}
