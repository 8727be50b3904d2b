//! The design map view: over the `(a1, a2)` plane, for the frame's `b1, b2`, where lambda_pi
//! (bluish green) or lambda_0 (reddish purple) can be encircled, computed per pixel in
//! `shaders/design_map.wgsl` from the closed form of [`crate::model::design_map`]; where
//! neither can, grey, hatched in orange on the side `a1 > a2` (where the paper's rule of thumb
//! promises lambda_pi and is wrong). The line `a1 = a2` (no robot) is dashed and labelled, the
//! frame's design is a ringed cross, and a legend beside the plot names every mark.
//!
//! With [`Frame::bare`] set the view draws only the classification over exactly
//! `ranges.design_map.range`, one flat colour per class ([`BARE_COLOURS`], the colours of
//! `rprpr design-map --bare`), for comparing the GPU with the CPU.

use super::axes::{self, Axis, GridUniform, Mapping, TickFormat};
use super::error::RenderError;
use super::field_layer::GridFieldUniforms;
use super::frame::{Anchor, Frame, Range2};
use super::labels::{Importance, Label, Obstacle};
use super::layout::{Panel, Rect};
use super::overlay::{Overlay, PrepareContext};
use super::palette::{Rgba, Theme};
use super::shapes::Paint;
use super::text::{HAlign, Span, VAlign};
use super::vector;
use super::view::{self, Content, Layers, PanelView, Setup};
use crate::model::design_map::DesignClass;

/// The flat colours of the bare map (sRGB), indexed by [`DesignClass::index`]: lambda_pi
/// enclosable `#009E73`, lambda_0 enclosable `#CC79A7` (Okabe-Ito bluish green and reddish
/// purple), neither `#3C4350`, the line `a1 = a2` `#FFFFFF`.
pub const BARE_COLOURS: [[u8; 3]; 4] = [
    [0x00, 0x9e, 0x73],
    [0xcc, 0x79, 0xa7],
    [0x3c, 0x43, 0x50],
    [0xff, 0xff, 0xff],
];

/// The bare colour of `class`.
pub fn bare_colour(class: DesignClass) -> [u8; 3] {
    BARE_COLOURS[class.index()]
}

const FLAG_BARE: u32 = 1;

/// Uniform block; layout matches `Uniforms` in `design_map.wgsl` (224 bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
struct Uniforms {
    b: [f32; 4],
    range: [f32; 4],
    viewport: [f32; 4],
    lambda_pi: [f32; 4],
    lambda_0: [f32; 4],
    neither: [f32; 4],
    hatch: [f32; 4],
    boundary: [f32; 4],
    invalid: [f32; 4],
    boundary_width: f32,
    hatch_period: f32,
    hatch_width: f32,
    flags: u32,
    grid: GridUniform,
}

impl GridFieldUniforms for Uniforms {
    fn grid(&self) -> &GridUniform {
        &self.grid
    }
}

// The size the shader's block has (WGSL layout rules); a mismatch would draw garbage.
const _: () = assert!(std::mem::size_of::<Uniforms>() == 224);

/// The map's own colours, for one theme (distinct from the joint field's blues).
#[derive(Clone, Copy, Debug)]
struct MapColours {
    lambda_pi: Rgba,
    lambda_0: Rgba,
    neither: Rgba,
    hatch: Rgba,
    boundary: Rgba,
    diagonal: Rgba,
}

fn colours(theme: Theme) -> MapColours {
    match theme {
        Theme::Dark => MapColours {
            lambda_pi: Rgba::hex(0x009E73).linear(),
            lambda_0: Rgba::hex(0xCC79A7).linear(),
            neither: Rgba::hex(0x2E343E).linear(),
            hatch: Rgba::hex(0xE69F00).linear().with_alpha(0.9),
            boundary: Rgba::hex(0xF2F4F7).linear().with_alpha(0.9),
            diagonal: Rgba::hex(0xFFFFFF).linear(),
        },
        Theme::Light => MapColours {
            lambda_pi: Rgba::hex(0x6CC9AA).linear(),
            lambda_0: Rgba::hex(0xE2A9C8).linear(),
            neither: Rgba::hex(0xE6E8EC).linear(),
            hatch: Rgba::hex(0xC98A00).linear().with_alpha(0.9),
            boundary: Rgba::hex(0x11151A).linear().with_alpha(0.85),
            diagonal: Rgba::hex(0x11151A).linear(),
        },
    }
}

/// The design map view: its one field is the classification's.
#[derive(Debug)]
pub struct DesignMapView;

impl DesignMapView {
    /// Compiles the map's shader for the setup's targets.
    pub fn new(s: &Setup<'_>) -> Result<PanelView<Self>, RenderError> {
        PanelView::with_field::<Uniforms>(
            s,
            DesignMapView,
            "design map",
            include_str!("../../shaders/design_map.wgsl"),
        )
    }
}

/// Legend text size in points: larger than tick labels, for the back row.
const LEGEND_SIZE: f32 = 19.0;

/// Width in points of a legend column at full size: a swatch and the longest row's words.
const LEGEND_COLUMN: f32 = 276.0;

/// Height in points of a legend row at full size.
const LEGEND_ROW: f32 = 1.75 * LEGEND_SIZE;

/// The legend's rows ([`DesignMapView::legend`]).
const LEGEND_ROWS: usize = 6;

/// Height in points of the note under a one-column legend (two lines of tick-label text).
const LEGEND_NOTE: f32 = 46.0;

/// The smallest plot, in points, worth shrinking the legend's text for.
const MIN_PLOT: f32 = 110.0;

/// Where the legend goes and how it is set: in `columns` columns of rows inside `area`, its
/// text `scale` times [`LEGEND_SIZE`] (smaller only where the panel has no room for it at full
/// size), with the note on the hatching under a single column when it fits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegendLayout {
    /// Target pixels the legend is drawn in (it never reaches beyond them).
    pub area: Rect,
    /// 1 or 2.
    pub columns: usize,
    /// Text and swatch size, relative to full size.
    pub scale: f32,
    /// Whether the note on the hatching is drawn under the rows.
    pub note: bool,
}

impl LegendLayout {
    /// The legend's height in target pixels: its rows (and the note, when drawn).
    pub fn height(&self, ppp: f32) -> f32 {
        let rows = LEGEND_ROWS.div_ceil(self.columns) as f32;
        let note = if self.note { LEGEND_NOTE } else { 0.0 };
        (6.0 + rows * LEGEND_ROW + note) * self.scale * ppp
    }
}

/// Where the plot and the legend go inside a panel. The legend is beside the plot, or below it
/// in two columns or in one, whichever leaves the largest square of the map in sight; where
/// none fits at full size with a plot of at least [`MIN_PLOT`] points, the legend's text is
/// made smaller (down to 60 %), so that it always stays inside the panel.
pub fn plot_and_legend(viewport: Rect, ppp: f32) -> (Rect, LegendLayout) {
    let gap = 24.0 * ppp;
    let mut best: Option<(f32, Rect, LegendLayout)> = None;
    for scale in [1.0_f32, 0.85, 0.72, 0.6] {
        let column = LEGEND_COLUMN * scale * ppp;
        let mut options = Vec::new();
        // Beside: one column, with the note.
        {
            let legend = LegendLayout {
                area: Rect::new(0.0, 0.0, column, 0.0),
                columns: 1,
                scale,
                note: true,
            };
            let plot = axes::plot_area(viewport.inset(0.0, 0.0, column + gap, 0.0), ppp);
            let area = Rect::new(plot.right() + gap, plot.y, column, legend.height(ppp));
            options.push((plot, LegendLayout { area, ..legend }));
        }
        // Below: two columns (no note), or one with the note.
        for (columns, note) in [(2, false), (1, true)] {
            let legend = LegendLayout {
                area: Rect::new(0.0, 0.0, 0.0, 0.0),
                columns,
                scale,
                note,
            };
            let h = legend.height(ppp);
            // The x axis' ticks and title sit under the plot, about 62 points.
            let below = 62.0 * ppp;
            let plot = axes::plot_area(viewport.inset(0.0, 0.0, 0.0, h + 8.0 * ppp), ppp);
            let area = Rect::new(plot.x, plot.bottom() + below, columns as f32 * column, h);
            options.push((plot, LegendLayout { area, ..legend }));
        }
        let inside = |r: &Rect| {
            r.x >= viewport.x - 0.5
                && r.y >= viewport.y - 0.5
                && r.right() <= viewport.right() + 0.5
                && r.bottom() <= viewport.bottom() + 0.5
        };
        for (plot, legend) in options {
            let side = plot.w.min(plot.h);
            if !inside(&legend.area) || plot.w <= 0.0 || plot.h <= 0.0 {
                continue;
            }
            if best.as_ref().is_none_or(|(s, _, _)| side > *s) {
                best = Some((side, plot, legend));
            }
        }
        if best
            .as_ref()
            .is_some_and(|(side, _, _)| *side >= MIN_PLOT * ppp)
        {
            break;
        }
    }
    match best {
        Some((_, plot, legend)) => (plot, legend),
        // A panel too small for any legend: the plot alone.
        None => (
            axes::plot_area(viewport, ppp),
            LegendLayout {
                area: Rect::new(viewport.x, viewport.y, 0.0, 0.0),
                columns: 1,
                scale: 0.0,
                note: false,
            },
        ),
    }
}

/// The mapping from `(a1, a2)` to pixels for a panel at `viewport` (what the view draws with,
/// and what a click in it is read with).
pub fn mapping(frame: &Frame, viewport: Rect, ppp: f32) -> Mapping {
    let plot = view::field_plot(frame, viewport, || plot_and_legend(viewport, ppp).0);
    Mapping {
        rect: plot,
        range: shown_range(frame, plot),
    }
}

/// The part of the `(a1, a2)` plane shown in a plot of the given size.
pub fn shown_range(frame: &Frame, plot: Rect) -> Range2 {
    view::shown_part(frame, frame.ranges.design_map, plot, Anchor::Centre)
}

impl Content for DesignMapView {
    const PANEL: Panel = Panel::DesignMap;

    fn prepare(
        &mut self,
        cx: &mut PrepareContext<'_>,
        layers: &mut Layers,
        frame: &Frame,
        viewport: Rect,
    ) -> Result<(), RenderError> {
        let p = cx.palette;
        let ppp = cx.ppp;
        let c = colours(frame.theme);
        let map = mapping(frame, viewport, ppp);
        let (plot, range) = (map.rect, map.range);
        let d = frame.design;
        let scale = d.b1.max(d.b2);
        let bare = frame.bare.is_some();
        let (pi, zero, neither) = if bare {
            (
                Rgba::from_srgb8(BARE_COLOURS[0]),
                Rgba::from_srgb8(BARE_COLOURS[1]),
                Rgba::from_srgb8(BARE_COLOURS[2]),
            )
        } else {
            (c.lambda_pi, c.lambda_0, c.neither)
        };
        let grid = if bare {
            GridUniform::none()
        } else {
            axes::grid_lines(&map, TickFormat::Decimal, TickFormat::Decimal, ppp, p.grid)
        };
        let grid = vector::plot_grid(cx, map.rect, grid);
        let u = Uniforms {
            b: [d.b1 / scale, d.b2 / scale, 0.0, 0.0].map(|v| v as f32),
            range: [range.x_min, range.x_max, range.y_min, range.y_max].map(|v| (v / scale) as f32),
            viewport: [0.0, 0.0, plot.w, plot.h],
            lambda_pi: pi.to_array(),
            lambda_0: zero.to_array(),
            neither: neither.to_array(),
            hatch: c.hatch.to_array(),
            boundary: c.boundary.to_array(),
            invalid: Rgba::from_srgb8(BARE_COLOURS[3]).to_array(),
            boundary_width: 1.5 * ppp,
            hatch_period: 11.0 * ppp,
            hatch_width: 2.5 * ppp,
            flags: if bare { FLAG_BARE } else { 0 },
            grid,
        };
        layers.fields[0].prepare(cx, plot, &u);
        if !bare {
            Self::overlay_for(&mut layers.overlay, cx, frame, viewport, &map, &c);
        }
        Ok(())
    }
}

/// `a` with subscript `i`.
fn a_sub(i: &str) -> [Span<'_>; 2] {
    [Span::normal("a"), Span::sub(i)]
}

impl DesignMapView {
    /// Axes, the diagonal, the design's marker and the legend, into `o`.
    fn overlay_for(
        o: &mut Overlay,
        cx: &mut PrepareContext<'_>,
        frame: &Frame,
        viewport: Rect,
        map: &Mapping,
        c: &MapColours,
    ) {
        let p = cx.palette;
        let ppp = cx.ppp;
        let plot = map.rect;
        axes::draw_axes(
            &mut o.painter(cx),
            map,
            Axis {
                title: &[Span::normal("a"), Span::sub("1"), Span::normal("  (m)")],
                format: TickFormat::Decimal,
            },
            Axis {
                title: &[Span::normal("a"), Span::sub("2"), Span::normal("  (m)")],
                format: TickFormat::Decimal,
            },
        );
        // Which b the map is for, beside the panel title.
        let title_size = (axes::size::TITLE * ppp).round();
        let title_w = cx.glyphs.width(Panel::DesignMap.title(), title_size);
        let d = frame.design;
        let b1 = format!(" = {} m,  ", trim(d.b1));
        let b2 = format!(" = {} m", trim(d.b2));
        let spans = [
            Span::normal("for b"),
            Span::sub("1"),
            Span::normal(&b1),
            Span::normal("b"),
            Span::sub("2"),
            Span::normal(&b2),
        ];
        let note_size = (axes::size::AXIS_TITLE * ppp).round();
        // Beside the title, else under it.
        o.labels.add(
            Label::rich(&spans, note_size, p.text_muted, Importance::Note)
                .at(
                    [
                        viewport.x + 14.0 * ppp + title_w + 18.0 * ppp,
                        viewport.y + 12.0 * ppp,
                    ],
                    HAlign::Left,
                    VAlign::Top,
                )
                .at(
                    [
                        viewport.x + 14.0 * ppp,
                        viewport.y + 12.0 * ppp + 1.3 * title_size,
                    ],
                    HAlign::Left,
                    VAlign::Top,
                ),
        );

        // The line a1 = a2 across the plot, dashed, labelled near its upper end.
        let r = map.range;
        let lo = r.x_min.max(r.y_min);
        let hi = r.x_max.min(r.y_max);
        let label = (LEGEND_SIZE * ppp).round();
        o.shapes.set_clip(plot);
        if hi > lo {
            let (s, e) = (map.to_px(lo, lo), map.to_px(hi, hi));
            let halo = p.background.with_alpha(0.6);
            o.shapes.segment(s, e, 5.0 * ppp, halo);
            o.shapes
                .dashed_polyline(&[s, e], 2.5 * ppp, 12.0 * ppp, 7.0 * ppp, c.diagonal);
        }
        // The design: a ringed cross with a dark halo.
        let m = map.to_px(d.a1, d.a2);
        let arm = 11.0 * ppp;
        for (w, col) in [(6.0 * ppp, p.marker_outline), (2.5 * ppp, p.marker)] {
            o.shapes
                .segment([m[0] - arm, m[1]], [m[0] + arm, m[1]], w, col);
            o.shapes
                .segment([m[0], m[1] - arm], [m[0], m[1] + arm], w, col);
            o.shapes.ring(m, 0.62 * arm, w, col);
        }
        o.shapes.clear_clip();

        // What the labels should not cover: the diagonal and the design's marker.
        o.labels.avoid(Obstacle::new(m, m, arm + 4.0 * ppp));
        if hi > lo {
            o.labels.avoid(Obstacle::new(
                map.to_px(lo, lo),
                map.to_px(hi, hi),
                3.0 * ppp,
            ));
            // Labels on the two sides of the diagonal, 78 % of the way up it, or at another
            // point of it; on a dark (light) pad, so that the hatching does not eat the letters.
            let off = 14.0 * ppp;
            let pad = 4.0 * ppp;
            let upper = [a_sub("1"), [Span::normal(" < a"), Span::sub("2")]].concat();
            let lower = [a_sub("1"), [Span::normal(" > a"), Span::sub("2")]].concat();
            for (spans, above) in [(&upper, true), (&lower, false)] {
                let mut l = Label::rich(spans, label, p.text, Importance::Name)
                    .veil(p.background.with_alpha(0.8), pad, 4.0 * ppp)
                    .within(plot);
                for f in [0.78, 0.9, 0.66, 0.55, 0.45] {
                    let t = lo + f * (hi - lo);
                    let q = map.to_px(t, t);
                    l = if above {
                        l.at([q[0] - off, q[1] - off], HAlign::Right, VAlign::Baseline)
                    } else {
                        l.at([q[0] + off, q[1] + off], HAlign::Left, VAlign::Top)
                    };
                }
                o.labels.add(l);
            }
        }
        if plot.contains(m) {
            // Beside the marker, up and to the right first, inside the plot.
            let d = std::f32::consts::FRAC_1_SQRT_2;
            let dirs = [
                [d, -d],
                [-d, -d],
                [d, d],
                [-d, d],
                [1.0, 0.0],
                [-1.0, 0.0],
                [0.0, -1.0],
                [0.0, 1.0],
            ]
            .map(glam::Vec2::from);
            o.labels.add(
                Label::new("this design", label, p.text, Importance::Note)
                    .beside(m, &dirs, arm + 3.0 * ppp)
                    .within(plot),
            );
        }
        Self::legend(o, cx, viewport, c);
    }

    /// The legend: one row per mark, swatch then words.
    fn legend(o: &mut Overlay, cx: &mut PrepareContext<'_>, viewport: Rect, c: &MapColours) {
        let p = cx.palette;
        let ppp = cx.ppp;
        let (_, layout) = plot_and_legend(viewport, ppp);
        if layout.scale <= 0.0 {
            return;
        }
        let area = layout.area;
        let k = layout.scale * ppp;
        let size = (LEGEND_SIZE * k).round();
        let row = LEGEND_ROW * k;
        let sw = [30.0 * k, 0.95 * size];
        let wide = layout.columns == 2;
        let rows: [(&[Span<'_>], u8); 6] = [
            (
                &[
                    Span::normal("\u{3bb}"),
                    Span::sub("\u{3c0}"),
                    Span::normal(" can be encircled"),
                ],
                0,
            ),
            (
                &[
                    Span::normal("\u{3bb}"),
                    Span::sub("0"),
                    Span::normal(" can be encircled"),
                ],
                1,
            ),
            (&[Span::normal("neither: both on the curve")], 2),
            (
                &[
                    Span::normal("a"),
                    Span::sub("1"),
                    Span::normal(" > a"),
                    Span::sub("2"),
                    Span::normal(", yet no \u{3bb}"),
                    Span::sub("\u{3c0}"),
                ],
                3,
            ),
            (
                &[
                    Span::normal("a"),
                    Span::sub("1"),
                    Span::normal(" = a"),
                    Span::sub("2"),
                    Span::normal(": no robot"),
                ],
                4,
            ),
            (&[Span::normal("this design")], 5),
        ];
        // In a wide strip below the plot: two columns of three rows.
        let col_w = if wide { 0.5 * area.w } else { area.w };
        for (i, (spans, kind)) in rows.iter().enumerate() {
            let (col, r) = if wide { (i / 3, i % 3) } else { (0, i) };
            let x = area.x + col as f32 * col_w;
            let y = area.y + 6.0 * k + r as f32 * row;
            let centre = [x + 0.5 * sw[0], y + 0.5 * size];
            let swatch = Rect::new(x, y, sw[0], sw[1]);
            let half = [0.5 * sw[0], 0.5 * sw[1]];
            let outline = |fill: Rgba| Paint::filled_outlined(fill, p.axis, 1.0 * ppp);
            match kind {
                0 => o
                    .shapes
                    .rounded_rect(centre, half, 2.0 * ppp, outline(c.lambda_pi)),
                1 => o
                    .shapes
                    .rounded_rect(centre, half, 2.0 * ppp, outline(c.lambda_0)),
                2 => o
                    .shapes
                    .rounded_rect(centre, half, 2.0 * ppp, outline(c.neither)),
                3 => {
                    o.shapes
                        .rounded_rect(centre, half, 2.0 * ppp, outline(c.neither));
                    o.shapes.set_clip(swatch);
                    let period = 11.0 * ppp;
                    let mut s = x - sw[1];
                    while s < x + sw[0] + sw[1] {
                        o.shapes.segment(
                            [s + sw[1], y],
                            [s, y + sw[1]],
                            2.5 * ppp,
                            c.hatch.with_alpha(1.0),
                        );
                        s += period;
                    }
                    o.shapes.clear_clip();
                    o.shapes.rounded_rect(
                        centre,
                        half,
                        2.0 * ppp,
                        Paint::stroke(p.axis, 1.0 * ppp),
                    );
                }
                4 => o.shapes.dashed_polyline(
                    &[[x, centre[1]], [x + sw[0], centre[1]]],
                    2.5 * ppp,
                    10.0 * ppp,
                    6.0 * ppp,
                    c.diagonal,
                ),
                _ => {
                    let arm = 9.0 * ppp;
                    let m = centre;
                    for (w, col) in [(5.0 * ppp, p.marker_outline), (2.5 * ppp, p.marker)] {
                        o.shapes
                            .segment([m[0] - arm, m[1]], [m[0] + arm, m[1]], w, col);
                        o.shapes
                            .segment([m[0], m[1] - arm], [m[0], m[1] + arm], w, col);
                        o.shapes.ring(m, 0.62 * arm, w, col);
                    }
                }
            }
            o.labels
                .add(Label::rich(spans, size, p.text, Importance::Title).at(
                    [x + sw[0] + 12.0 * ppp, centre[1]],
                    HAlign::Left,
                    VAlign::Center,
                ));
        }
        // The rule the hatching refers to, under the rows.
        if layout.note {
            let y = area.y + 6.0 * k + 6.0 * row + 0.3 * size;
            let note = (axes::size::LABEL * k).round();
            let first: &[Span<'_>] = &[Span::normal("hatched: where the rule of thumb")];
            let second: &[Span<'_>] = &[
                Span::normal("\u{201c}a"),
                Span::sub("1"),
                Span::normal(" > a"),
                Span::sub("2"),
                Span::normal(" gives \u{3bb}"),
                Span::sub("\u{3c0}"),
                Span::normal("\u{201d} fails"),
            ];
            for (k, line) in [first, second].iter().enumerate() {
                o.labels
                    .add(Label::rich(line, note, p.text_muted, Importance::Note).at(
                        [area.x, y + k as f32 * 1.4 * note],
                        HAlign::Left,
                        VAlign::Top,
                    ));
            }
        }
    }
}

/// A length for a label: up to three decimals, trailing zeros dropped.
fn trim(v: f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}
