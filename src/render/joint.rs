//! The joint-space view (paper p2): the field of R4 computed per pixel in
//! `shaders/joint_field.wgsl`, the quadruple points (lambda_0 a magenta circle, lambda_pi a green
//! square, as in the paper), the trail, the PD reference, the current joint point (a small white
//! square) and axes in metres.

use super::axes::{self, Axis, GridUniform, Mapping, TickFormat};
use super::error::RenderError;
use super::field_layer::GridFieldUniforms;
use super::frame::{Anchor, Frame, Range2};
use super::labels::{Importance, Label};
use super::layout::{Panel, Rect};
use super::overlay::{Overlay, PrepareContext};
use super::palette::Rgba;
use super::shapes::Paint;
use super::text::{HAlign, Span, VAlign};
use super::vector;
use super::view::{self, Content, Layers, PanelView, Setup};
use crate::model::singular;

const FLAG_BARE: u32 = 1;

/// Uniform block; layout matches `Uniforms` in `joint_field.wgsl` (208 bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
struct Uniforms {
    p: [f32; 4],
    r: [f32; 4],
    map: [f32; 4],
    scale: [f32; 4],
    viewport: [f32; 4],
    r4: [f32; 4],
    outside: [f32; 4],
    curve: [f32; 4],
    curve_width: f32,
    flags: u32,
    pad: [f32; 2],
    grid: GridUniform,
}

impl GridFieldUniforms for Uniforms {
    fn grid(&self) -> &GridUniform {
        &self.grid
    }
}

// The size the shader's block has (WGSL layout rules); a mismatch would draw garbage.
const _: () = assert!(std::mem::size_of::<Uniforms>() == 208);

/// The elimination of `design` ([`Design::elimination`](crate::model::Design::elimination))
/// as `joint_field.wgsl` takes it, with every length in units of the design's size `L`
/// ([`Design::scale`](crate::model::Design::scale)): `P / L^2` and `R / L` are affine in
/// `((l1 / L)^2, (l2 / L)^2)`, so they go as their coefficients and constants, worked out in
/// `f64` from the model's own formulas; then `Q / L^2`, `S / L` and the derivative factor of
/// `R / L`. In these units the cubic's coefficients are `O(1)` near the robot for any size.
fn elimination_coefficients(d: &crate::model::Design) -> [[f32; 4]; 2] {
    let size = d.scale();
    let at_zero = d.elimination(0.0, 0.0);
    let along_l1 = d.elimination(1.0, 0.0);
    let along_l2 = d.elimination(0.0, 1.0);
    // P = a l1^2 + b l2^2 + P(0), R = k (l1^2 - l2^2) + R(0), in metres.
    let (a, b) = (along_l1.p - at_zero.p, along_l2.p - at_zero.p);
    let k = along_l1.r - at_zero.r;
    [
        [a, b, -at_zero.p / (size * size), at_zero.q / (size * size)],
        [k * size, at_zero.r / size, at_zero.s / size, 2.0 * k * size],
    ]
    .map(|row| row.map(|v| v as f32))
}

/// The joint-space view: its one field is R4's.
#[derive(Debug)]
pub struct JointView;

impl JointView {
    /// Compiles the field shader for the setup's targets.
    pub fn new(s: &Setup<'_>) -> Result<PanelView<Self>, RenderError> {
        PanelView::with_field::<Uniforms>(
            s,
            JointView,
            "joint field",
            include_str!("../../shaders/joint_field.wgsl"),
        )
    }
}

/// The part of the joint plane shown in a plot of the given size.
pub fn shown_range(frame: &Frame, plot: Rect) -> Range2 {
    view::shown_part(frame, frame.ranges.joint, plot, Anchor::Min)
}

/// The joint view's data-to-pixel mapping for the panel rectangle `viewport`: its plot area
/// (the whole panel, snapped to pixels, for a bare field) and the part of the `(l1, l2)` plane
/// shown there. The view draws with it and the application's picking (`app::picking`)
/// inverts it, so the two cannot disagree.
pub fn mapping(frame: &Frame, viewport: Rect, ppp: f32) -> Mapping {
    let plot = view::field_plot(frame, viewport, || axes::plot_area(viewport, ppp));
    Mapping {
        rect: plot,
        range: shown_range(frame, plot),
    }
}

impl Content for JointView {
    const PANEL: Panel = Panel::Joint;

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
        let plot = map.rect;
        let (r4, outside, flags) = match frame.bare {
            Some(b) => (
                Rgba::from_srgb8(b.inside),
                Rgba::from_srgb8(b.outside),
                FLAG_BARE,
            ),
            None => (p.r4, p.outside, 0),
        };
        let grid = if frame.bare.is_some() {
            GridUniform::none()
        } else {
            axes::grid_lines(&map, TickFormat::Decimal, TickFormat::Decimal, ppp, p.grid)
        };
        let grid = vector::plot_grid(cx, map.rect, grid);
        let curve_width =
            vector::field_curve(cx, 2.5 * ppp, p.curve, map.rect, || match frame.bare {
                Some(_) => Vec::new(),
                None => vector::curves::joint(&frame.design, &map),
            });
        let [p_coefficients, r_coefficients] = elimination_coefficients(&frame.design);
        // Lengths in units of the design's size (see `elimination_coefficients`).
        let size = frame.design.scale();
        let [px_per_l1, px_per_l2] = map.scale().map(|v| v * size);
        let u = Uniforms {
            p: p_coefficients,
            r: r_coefficients,
            map: map.affine().map(|v| (f64::from(v) / size) as f32),
            scale: [1.0 / px_per_l1, 1.0 / px_per_l2, px_per_l1, px_per_l2].map(|v| v as f32),
            // The field is drawn into its cache, whose origin is the plot's corner.
            viewport: [0.0, 0.0, plot.w, plot.h],
            r4: r4.to_array(),
            outside: outside.to_array(),
            curve: p.curve.to_array(),
            curve_width,
            flags,
            pad: [0.0; 2],
            grid,
        };
        layers.fields[0].prepare(cx, plot, &u);
        if frame.bare.is_none() {
            overlay_for(&mut layers.overlay, cx, frame, &map);
        }
        Ok(())
    }
}

/// Axes, markers, trail and labels, into `o`.
fn overlay_for(o: &mut Overlay, cx: &mut PrepareContext<'_>, frame: &Frame, map: &Mapping) {
    let plot = map.rect;
    let p = cx.palette;
    let ppp = cx.ppp;
    axes::draw_axes(
        &mut o.painter(cx),
        map,
        Axis {
            title: &[Span::normal("l"), Span::sub("1"), Span::normal("  (m)")],
            format: TickFormat::Decimal,
        },
        Axis {
            title: &[Span::normal("l"), Span::sub("2"), Span::normal("  (m)")],
            format: TickFormat::Decimal,
        },
    );

    o.shapes.set_clip(plot);
    let to_px = |q: &[f64; 2]| map.to_px(q[0], q[1]);
    if frame.reference_path.len() > 1 {
        let path: Vec<[f32; 2]> = frame.reference_path.iter().map(to_px).collect();
        let faint = p.reference.mix(p.r4, 0.45).with_alpha(1.0);
        o.shapes.polyline(&path, 1.5 * ppp, faint);
    }
    if frame.trail.len() > 1 {
        let trail: Vec<[f32; 2]> = frame.trail.iter().map(to_px).collect();
        o.shapes
            .polyline(&trail, 2.0 * ppp, p.trail.with_alpha(1.0));
    }

    // Quadruple points, labelled.
    let q0 = singular::lambda_0(&frame.design);
    let qpi = singular::lambda_pi(&frame.design);
    let c0 = map.to_px(q0.l1, q0.l2);
    let cpi = map.to_px(qpi.l1, qpi.l2);
    let halo = Paint::stroke(p.outside, 5.5 * ppp);
    o.shapes.circle(c0, 9.0 * ppp, halo);
    o.shapes.ring(c0, 9.0 * ppp, 3.0 * ppp, p.lambda_0);
    o.shapes.square(cpi, 8.0 * ppp, halo);
    o.shapes
        .square(cpi, 8.0 * ppp, Paint::stroke(p.lambda_pi, 3.0 * ppp));

    if let Some(r) = frame.reference {
        let c = to_px(&r);
        let arm = 7.0 * ppp;
        o.shapes.segment(
            [c[0] - arm, c[1]],
            [c[0] + arm, c[1]],
            2.0 * ppp,
            p.reference,
        );
        o.shapes.segment(
            [c[0], c[1] - arm],
            [c[0], c[1] + arm],
            2.0 * ppp,
            p.reference,
        );
        o.shapes.ring(c, 0.6 * arm, 1.5 * ppp, p.reference);
    }

    // The current joint point: the paper's small white square.
    let j = to_px(&frame.joints);
    o.shapes.square(
        j,
        6.0 * ppp,
        Paint::filled_outlined(p.marker, p.marker_outline, 1.5 * ppp),
    );
    o.shapes.clear_clip();

    let label = (axes::size::LABEL * ppp).round();
    let offset = 11.0 * ppp;
    for (c, sub) in [(c0, "0"), (cpi, "\u{3c0}")] {
        if plot.contains(c) {
            // Up and to the right of the point, else the other diagonals.
            let mut name = Label::rich(
                &[Span::normal("\u{3bb}"), Span::sub(sub)],
                label + 2.0,
                p.text,
                Importance::Name,
            );
            for (sx, sy) in [(1.0, -1.0), (-1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                let h = if sx > 0.0 {
                    HAlign::Left
                } else {
                    HAlign::Right
                };
                let v = if sy < 0.0 {
                    VAlign::Baseline
                } else {
                    VAlign::Top
                };
                name = name.at([c[0] + sx * offset, c[1] + sy * offset], h, v);
            }
            o.labels.add(name);
        }
    }
}
