//! The task-space view (paper p4): the singularity curves `det J = 0` in the `(phi, y)` plane,
//! computed per pixel in `shaders/task_field.wgsl`, with `phi` across `[-pi, pi]` and `y` up;
//! the selected pose as a small square and the other real solutions as dots, each in its
//! solution's colour; axes in radians and metres.

use std::f64::consts::PI;

use super::axes::{self, GridUniform, Mapping, TickFormat};
use super::error::RenderError;
use super::field_layer::GridFieldUniforms;
use super::frame::{Frame, Range2};
use super::labels::{Importance, Label};
use super::layout::{Panel, Rect};
use super::overlay::PrepareContext;
use super::shapes::Paint;
use super::vector;
use super::view::{self, Content, Layers, PanelView, Setup};
use crate::model::singular;

/// Uniform block; layout matches `Uniforms` in `task_field.wgsl` (192 bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
struct Uniforms {
    qs: [f32; 4],
    map: [f32; 4],
    scale: [f32; 4],
    viewport: [f32; 4],
    positive: [f32; 4],
    negative: [f32; 4],
    curve: [f32; 4],
    curve_width: f32,
    pad: [f32; 3],
    grid: GridUniform,
}

impl GridFieldUniforms for Uniforms {
    fn grid(&self) -> &GridUniform {
        &self.grid
    }
}

// The size the shader's block has (WGSL layout rules); a mismatch would draw garbage.
const _: () = assert!(std::mem::size_of::<Uniforms>() == 192);

/// The task-space view: its one field is the curves'.
#[derive(Debug)]
pub struct TaskView;

impl TaskView {
    /// Compiles the field shader for the setup's targets.
    pub fn new(s: &Setup<'_>) -> Result<PanelView<Self>, RenderError> {
        PanelView::with_field::<Uniforms>(
            s,
            TaskView,
            "task field",
            include_str!("../../shaders/task_field.wgsl"),
        )
    }
}

/// The task view's data-to-pixel mapping for the panel rectangle `viewport`: its plot area,
/// `phi` across `[-pi, pi]` and the frame's `y` range up. The view draws with it and the
/// application's picking (`app::picking`) inverts it, so the two cannot disagree.
pub fn mapping(frame: &Frame, viewport: Rect, ppp: f32) -> Mapping {
    let [y_min, y_max] = frame.ranges.task_y;
    Mapping {
        rect: axes::plot_area(viewport, ppp),
        range: Range2::new(-PI, PI, y_min, y_max),
    }
}

/// Where a pose `(phi, y)` shows in the plot of `map` (phi across one period, `[-pi, pi]`): at
/// `phi` brought into the period, and again one period to the left or right where that copy
/// comes within `reach` pixels of the plot (a marker at an edge shows on both sides).
pub fn periodic_copies(map: &Mapping, phi: f64, y: f64, reach: f32) -> Vec<[f32; 2]> {
    let wrapped = (phi + PI).rem_euclid(2.0 * PI) - PI;
    let (left, right) = (map.rect.x - reach, map.rect.right() + reach);
    [wrapped, wrapped - 2.0 * PI, wrapped + 2.0 * PI]
        .into_iter()
        .map(|p| map.to_px(p, y))
        .filter(|c| (left..=right).contains(&c[0]))
        .collect()
}

impl Content for TaskView {
    const PANEL: Panel = Panel::Task;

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
        let e = frame.design.elimination(0.0, 0.0);
        let q0 = singular::lambda_0(&frame.design);
        let qpi = singular::lambda_pi(&frame.design);
        let marker = 9.0 * ppp;
        let hide = |enclosable: bool| if enclosable { marker } else { 0.0 };
        let grid = axes::grid_lines(&map, TickFormat::Pi, TickFormat::Decimal, ppp, p.grid);
        let grid = vector::plot_grid(cx, map.rect, grid);
        let hidden = [
            (map.to_px(0.0, 0.0), hide(q0.enclosable)),
            (map.to_px(-PI, 0.0), hide(qpi.enclosable)),
            (map.to_px(PI, 0.0), hide(qpi.enclosable)),
        ];
        let curve_width = vector::field_curve(cx, 2.5 * ppp, p.curve, map.rect, || {
            vector::curves::task(&frame.design, &map, &hidden)
        });
        let [px_per_phi, px_per_y] = map.scale();
        let u = Uniforms {
            qs: [
                e.q as f32,
                e.s as f32,
                hide(q0.enclosable).powi(2),
                hide(qpi.enclosable).powi(2),
            ],
            map: map.affine(),
            scale: [1.0 / px_per_phi, 1.0 / px_per_y, px_per_phi, px_per_y].map(|v| v as f32),
            // The field is drawn into its cache, whose origin is the plot's corner.
            viewport: [0.0, 0.0, plot.w, plot.h],
            positive: p.task_positive.to_array(),
            negative: p.task_negative.to_array(),
            curve: p.curve.to_array(),
            curve_width,
            pad: [0.0; 3],
            grid,
        };
        layers.fields[0].prepare(cx, plot, &u);

        let o = &mut layers.overlay;
        view::draw_plain_axes(
            &mut o.painter(cx),
            &map,
            ("\u{3c6}  (rad)", TickFormat::Pi),
            ("y  (m)", TickFormat::Decimal),
        );

        // The quadruple points' images: lambda_0 at (0, 0), lambda_pi at (+-pi, 0), marked as in
        // the joint view (isolated points of the curve where they can be encircled, crossings of
        // two branches where they cannot).
        o.shapes.set_clip(plot);
        let halo = Paint::stroke(p.background, 5.0 * ppp);
        let c0 = map.to_px(0.0, 0.0);
        o.shapes.circle(c0, marker - 1.0 * ppp, halo);
        o.shapes.ring(c0, marker - 1.0 * ppp, 2.5 * ppp, p.lambda_0);
        for phi in [-PI, PI] {
            let c = map.to_px(phi, 0.0);
            o.shapes.square(c, marker - 2.0 * ppp, halo);
            o.shapes
                .square(c, marker - 2.0 * ppp, Paint::stroke(p.lambda_pi, 2.5 * ppp));
        }

        // Real solutions: dots, the selected one a square, each in its own colour. The plane
        // is periodic in phi: a solution within a marker of phi = +-pi shows at both edges,
        // each copy clipped to the plot (a pose at phi = pi is the pose at -pi).
        let label = (axes::size::LABEL * ppp).round();
        let mut labels = Vec::new();
        let reach = 8.5 * ppp;
        let copies = |phi: f64, y: f64| periodic_copies(&map, phi, y, reach);
        for (i, s) in frame.solutions.iter().enumerate() {
            if !s.real || i == frame.selected {
                continue;
            }
            for c in copies(s.phi.re, s.y.re) {
                o.shapes.circle(
                    c,
                    6.0 * ppp,
                    Paint::filled_outlined(p.solutions[i], p.background, 1.5 * ppp),
                );
                labels.push((i, c));
            }
        }
        if let Some(s) = frame.solutions.get(frame.selected).filter(|s| s.real) {
            for c in copies(s.phi.re, s.y.re) {
                o.shapes.square(
                    c,
                    6.5 * ppp,
                    Paint::filled_outlined(p.solutions[frame.selected], p.text, 2.0 * ppp),
                );
                labels.push((frame.selected, c));
            }
        }
        o.shapes.clear_clip();
        for (i, c) in labels {
            if plot.contains(c) {
                // Up and to the right of the marker, else the first free place around it.
                let number = (i + 1).to_string();
                let l = Label::new(&number, label, p.text, Importance::Number)
                    .of(c)
                    .around(c, 10.0 * ppp, 8.0 * ppp);
                o.labels.add(l);
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map() -> Mapping {
        Mapping {
            rect: Rect::new(100.0, 50.0, 628.0, 300.0),
            range: Range2::new(-PI, PI, -1.0, 1.0),
        }
    }

    /// A pose near phi = +-pi shows at both edges, one period apart; one inside shows once;
    /// phi beyond the period is brought into it.
    #[test]
    fn poses_near_the_edges_show_on_both_sides() {
        let m = map();
        let px_per_rad = 628.0 / (2.0 * PI) as f32;
        let near_pi = periodic_copies(&m, PI - 0.01, 0.0, 8.0);
        assert_eq!(near_pi.len(), 2, "{near_pi:?}");
        assert!((near_pi[0][0] - (728.0 - 0.01 * px_per_rad)).abs() < 0.01);
        assert!((near_pi[1][0] - (100.0 - 0.01 * px_per_rad)).abs() < 0.01);
        assert_eq!(periodic_copies(&m, 0.3, 0.0, 8.0).len(), 1);
        let beyond = periodic_copies(&m, 0.3 + 2.0 * PI, 0.0, 8.0);
        assert_eq!(beyond, periodic_copies(&m, 0.3, 0.0, 8.0));
        assert_eq!(periodic_copies(&m, -PI, 0.5, 8.0).len(), 2);
    }
}
