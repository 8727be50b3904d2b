//! The complex y plane (paper p6): axes `Re y` and `Im y` in metres, the six solutions as discs
//! in their colours with their numbers, the selected one in a white rounded square (as in the
//! paper). Shapes and text over a cached ground with the grid ([`ground`]).

use super::axes::{self, Mapping, TickFormat};
use super::error::RenderError;
use super::frame::{Anchor, Frame};
use super::ground;
use super::labels::{Importance, Label, Obstacle};
use super::layout::{Panel, Rect};
use super::overlay::PrepareContext;
use super::shapes::Paint;
use super::view::{self, Content, Layers, PanelView, Setup};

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
        view::draw_plain_axes(
            &mut o.painter(cx),
            &map,
            ("Re y  (m)", TickFormat::Decimal),
            ("Im y  (m)", TickFormat::Decimal),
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
            o.labels.avoid(Obstacle::around_box(c, [half, half]));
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

        // Numbers beside the discs.
        let label = (axes::size::LABEL * ppp).round();
        for (i, c) in labels.iter().filter(|(_, c)| plot.contains(*c)) {
            o.labels.add(
                Label::new(&(i + 1).to_string(), label, p.text, Importance::Number)
                    .of(*c)
                    .around(*c, radius + 6.0 * ppp, radius + 2.0 * ppp),
            );
        }
        Ok(())
    }
}
