//! The time plots of the dynamics (paper section 5): the actuator lengths `l1` and `l2` over
//! time, solid, with their PD references `l1_ref` and `l2_ref` dashed, one plot per actuator
//! (stacked where the panel is tall enough, side by side in a wide strip), axes in seconds and
//! metres, and a vertical marker at the frame's time with the current lengths as dots.
//!
//! A simulation records tens of thousands of samples; each line is decimated on the CPU to at
//! most four vertices per pixel column (the first, lowest, highest and last sample falling in
//! it, in time order), which draws the same picture as every sample would. Shapes and text
//! over a cached ground with the grid for each plot ([`ground`]), as the y plane has.

use super::axes::{self, Axis, Mapping, TickFormat};
use super::error::RenderError;
use super::frame::{Frame, Range2, round_up};
use super::ground;
use super::labels::{Importance, Label};
use super::layout::{Panel, Rect};
use super::notice::{NoticeStyle, draw_notice};
use super::overlay::PrepareContext;
use super::shapes::Paint;
use super::text::{CAP_HEIGHT, HAlign, Span, VAlign};
use super::view::{Content, Layers, PanelView, Setup};
use crate::model::dynamics::Sample;

/// The notice drawn when there are no samples.
pub const EMPTY_MESSAGE: &str = "No simulation yet: run the dynamics to see the actuator lengths";

/// Smallest span of a length axis, metres: a nearly constant length is not blown up into noise.
const MIN_LENGTH_SPAN: f64 = 0.05;

/// Dashes of the reference lines, in points: dash length, gap.
const DASH: [f32; 2] = [11.0, 7.0];

/// The time-plot view; its two fields are the grounds of the `l1` and the `l2` plot.
#[derive(Debug)]
pub struct PlotsView {
    /// Decimated vertices, reused from frame to frame.
    scratch: Vec<[f32; 2]>,
}

impl PlotsView {
    /// The view with its own grounds and overlay buffers.
    pub fn new(s: &Setup<'_>) -> Result<PanelView<Self>, RenderError> {
        let grounds = vec![ground::layer(s)?, ground::layer(s)?];
        let content = PlotsView {
            scratch: Vec::new(),
        };
        Ok(PanelView::new(s, content, grounds))
    }
}

/// Which actuator a plot shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Actuator {
    /// `l1` and `l1_ref`.
    One,
    /// `l2` and `l2_ref`.
    Two,
}

impl Actuator {
    /// Both, in plot order.
    pub const BOTH: [Actuator; 2] = [Actuator::One, Actuator::Two];

    /// The actual length in `s`.
    pub fn actual(self, s: &Sample) -> f64 {
        match self {
            Actuator::One => s.l1,
            Actuator::Two => s.l2,
        }
    }

    /// The reference length in `s`.
    pub fn reference(self, s: &Sample) -> f64 {
        match self {
            Actuator::One => s.l1_ref,
            Actuator::Two => s.l2_ref,
        }
    }

    fn subscript(self) -> &'static str {
        match self {
            Actuator::One => "1",
            Actuator::Two => "2",
        }
    }
}

/// Whether the two plots are stacked (sharing the time axis) or side by side.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Arrangement {
    /// `l1` above `l2`.
    Stacked,
    /// `l1` left of `l2`.
    SideBySide,
}

/// The two plot areas (`l1`, then `l2`) inside the panel and how they are arranged: stacked
/// where each still gets 110 points of height, else side by side.
pub fn plot_rects(viewport: Rect, ppp: f32) -> ([Rect; 2], Arrangement) {
    let area = axes::plot_area(viewport, ppp);
    // Between stacked plots: the upper one's tick labels and the lower one's axis title.
    let v_gap = 64.0 * ppp;
    let h = 0.5 * (area.h - v_gap);
    if h >= 110.0 * ppp {
        let top = Rect::new(area.x, area.y, area.w, h).snapped();
        let bottom = Rect::new(area.x, area.bottom() - h, area.w, h).snapped();
        return ([top, bottom], Arrangement::Stacked);
    }
    // Beside each other: the right one's tick labels need the left margin again.
    let h_gap = 88.0 * ppp;
    let w = 0.5 * (area.w - h_gap);
    let left = Rect::new(area.x, area.y, w, area.h).snapped();
    let right = Rect::new(area.right() - w, area.y, w, area.h).snapped();
    ([left, right], Arrangement::SideBySide)
}

/// `[lo, hi]` widened outwards to whole multiples of a 1-2-5 step of about `1 / parts` of the
/// span. While a simulation runs the plotted span grows a little every frame; snapped like
/// this the axes (and the cached grounds drawn from them) change only now and then.
fn snap_out([lo, hi]: [f64; 2], parts: usize) -> [f64; 2] {
    let (_, step) = axes::nice_ticks(lo, hi, parts);
    let (a, b) = (
        (lo / step + 1e-9).floor() * step,
        (hi / step - 1e-9).ceil() * step,
    );
    if a.is_finite() && b.is_finite() && b > a {
        [a, b]
    } else {
        [lo, hi]
    }
}

/// The shortest time axis, s: a simulation that has just started fills it from the left, as
/// on an oscilloscope, instead of rescaling the axis every frame.
const MIN_TIME_SPAN: f64 = 1.0;

/// The time span of `samples` (finite times only), by [`round_span`] (at least
/// [`MIN_TIME_SPAN`]), so that while a simulation runs the axis (and the cached grounds drawn
/// from it) changes only now and then; a second about a lone sample.
pub fn time_range(samples: &[Sample]) -> Option<[f64; 2]> {
    let (lo, hi) = samples
        .iter()
        .map(|s| s.t)
        .filter(|t| t.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), t| {
            (lo.min(t), hi.max(t))
        });
    if lo > hi {
        return None;
    }
    if hi == lo {
        return Some([lo - 0.5, hi + 0.5]);
    }
    Some(round_span(lo, hi, MIN_TIME_SPAN))
}

/// An axis holding `[lo, hi]`: as long as a round number ([`round_up`], at least `min`), from
/// a multiple of a tenth of that at or before `lo`. As the data grow the axis changes only at
/// round values, not every frame, and the data fill at least two thirds of it.
fn round_span(lo: f64, hi: f64, min: f64) -> [f64; 2] {
    let span = round_up((hi - lo).max(min));
    let tenth = 0.1 * span;
    let start = (lo / tenth + 1e-9).floor() * tenth;
    let span = if start + span >= hi {
        span
    } else {
        round_up(hi - start)
    };
    if start.is_finite() && span.is_finite() && span > 0.0 {
        [start, start + span]
    } else {
        [lo, hi]
    }
}

/// The span of actuator `which`'s actual and reference lengths, padded by 4 %, at least
/// 5 cm wide and snapped to round values; `None` without a finite value.
pub fn length_range(samples: &[Sample], which: Actuator) -> Option<[f64; 2]> {
    let (lo, hi) = samples
        .iter()
        .flat_map(|s| [which.actual(s), which.reference(s)])
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if lo > hi {
        return None;
    }
    let pad = 0.04 * (hi - lo);
    let (mut lo, mut hi) = (lo - pad, hi + pad);
    if hi - lo < MIN_LENGTH_SPAN {
        let mid = 0.5 * (lo + hi);
        (lo, hi) = (mid - 0.5 * MIN_LENGTH_SPAN, mid + 0.5 * MIN_LENGTH_SPAN);
    }
    Some(snap_out([lo, hi], 20))
}

/// The value of `f` at time `t`, linearly interpolated between the samples around it (samples
/// in increasing time); `None` outside the samples' span.
pub fn value_at(samples: &[Sample], t: f64, f: impl Fn(&Sample) -> f64) -> Option<f64> {
    if !t.is_finite() {
        return None;
    }
    let k = samples.partition_point(|s| s.t < t);
    let after = samples.get(k)?;
    if after.t == t || k == 0 {
        return (after.t == t).then(|| f(after));
    }
    let before = &samples[k - 1];
    let w = (t - before.t) / (after.t - before.t);
    Some(f(before) + (f(after) - f(before)) * w)
}

/// Writes into `out` the pixel vertices of the line through `points` (data coordinates) under
/// `map`, keeping per pixel column at most the first, lowest, highest and last point in their
/// original order: the drawn line covers exactly the pixels the full line would. A non-finite
/// point becomes a NaN vertex, which breaks the line there.
pub fn decimate(
    points: impl IntoIterator<Item = [f64; 2]>,
    map: &Mapping,
    out: &mut Vec<[f32; 2]>,
) {
    /// The points of one column: (index, pixel) of the first, lowest, highest, last.
    #[derive(Clone, Copy)]
    struct Column {
        x: i64,
        keep: [(usize, [f32; 2]); 4],
    }
    fn flush(column: Option<Column>, out: &mut Vec<[f32; 2]>) {
        let Some(c) = column else { return };
        let mut keep = c.keep;
        keep.sort_by_key(|(k, _)| *k);
        let mut last = usize::MAX;
        for (k, p) in keep {
            if k != last {
                out.push(p);
                last = k;
            }
        }
    }
    out.clear();
    let mut column: Option<Column> = None;
    for (k, [x, y]) in points.into_iter().enumerate() {
        let p = map.to_px(x, y);
        if !(p[0].is_finite() && p[1].is_finite()) {
            flush(column.take(), out);
            if out.last().is_some_and(|q| q[0].is_finite()) {
                out.push([f32::NAN; 2]);
            }
            continue;
        }
        let x = p[0].floor() as i64;
        match &mut column {
            Some(c) if c.x == x => {
                // Pixel y grows downwards: the lowest value has the largest pixel y.
                if p[1] > c.keep[1].1[1] {
                    c.keep[1] = (k, p);
                }
                if p[1] < c.keep[2].1[1] {
                    c.keep[2] = (k, p);
                }
                c.keep[3] = (k, p);
            }
            _ => {
                flush(column.take(), out);
                column = Some(Column {
                    x,
                    keep: [(k, p); 4],
                });
            }
        }
    }
    flush(column, out);
}

impl Content for PlotsView {
    const PANEL: Panel = Panel::Plots;

    fn prepare(
        &mut self,
        cx: &mut PrepareContext<'_>,
        layers: &mut Layers,
        frame: &Frame,
        viewport: Rect,
    ) -> Result<(), RenderError> {
        let p = cx.palette;
        let ppp = cx.ppp;
        let Layers {
            fields: grounds,
            overlay: o,
        } = layers;
        let samples = &frame.samples;
        let ranges = time_range(samples).and_then(|t| {
            Some((
                t,
                [
                    length_range(samples, Actuator::One)?,
                    length_range(samples, Actuator::Two)?,
                ],
            ))
        });
        let Some((t, lengths)) = ranges else {
            // The empty state: no plots (their grounds placed nowhere), one large notice in
            // the middle of the panel.
            let nowhere = Mapping {
                rect: Rect::new(0.0, 0.0, 0.0, 0.0),
                range: Range2::new(0.0, 1.0, 0.0, 1.0),
            };
            for field in grounds.iter_mut() {
                ground::prepare(
                    field,
                    cx,
                    &nowhere,
                    TickFormat::Decimal,
                    TickFormat::Decimal,
                    p.outside,
                );
            }
            let size = (26.0 * ppp).round();
            draw_notice(
                &mut o.shapes,
                &mut o.text,
                cx.glyphs,
                EMPTY_MESSAGE,
                [
                    viewport.x + 0.5 * viewport.w,
                    viewport.y + 0.5 * viewport.h + 12.0 * ppp,
                ],
                (viewport.w - 40.0 * ppp).min(40.0 * size),
                size,
                2.0 * ppp,
                NoticeStyle {
                    fill: p.background.mix(p.text, 0.05),
                    border: p.axis.mix(p.background, 0.4),
                    text: p.text,
                },
            );
            return Ok(());
        };

        let (rects, arrangement) = plot_rects(viewport, ppp);
        let line = 2.5 * ppp;
        let label = (axes::size::LABEL * ppp).round();
        for (k, which) in Actuator::BOTH.into_iter().enumerate() {
            let map = Mapping {
                rect: rects[k],
                range: Range2::new(t[0], t[1], lengths[k][0], lengths[k][1]),
            };
            ground::prepare(
                &mut grounds[k],
                cx,
                &map,
                TickFormat::Decimal,
                TickFormat::Decimal,
                p.outside,
            );
            // Stacked plots share the time axis: only the lower one is titled.
            let time_title: &[Span<'_>] = if arrangement == Arrangement::Stacked && k == 0 {
                &[]
            } else {
                &[Span::normal("t  (s)")]
            };
            axes::draw_axes(
                &mut o.painter(cx),
                &map,
                Axis {
                    title: time_title,
                    format: TickFormat::Decimal,
                },
                Axis {
                    title: &[
                        Span::normal("l"),
                        Span::sub(which.subscript()),
                        Span::normal("  (m)"),
                    ],
                    format: TickFormat::Decimal,
                },
            );

            o.shapes.set_clip(map.rect);
            decimate(
                samples.iter().map(|s| [s.t, which.actual(s)]),
                &map,
                &mut self.scratch,
            );
            o.shapes.polyline(&self.scratch, line, p.text);
            decimate(
                samples.iter().map(|s| [s.t, which.reference(s)]),
                &map,
                &mut self.scratch,
            );
            o.shapes.dashed_polyline(
                &self.scratch,
                0.8 * line,
                DASH[0] * ppp,
                DASH[1] * ppp,
                p.reference,
            );

            // The current time: a vertical line and the current length as a dot.
            if let Some(now) = frame.time.filter(|now| *now >= t[0] && *now <= t[1]) {
                let x = map.to_px(now, 0.0)[0];
                let r = map.rect;
                o.shapes
                    .segment([x, r.y], [x, r.bottom()], 2.0 * ppp, p.text_muted);
                if let Some(v) = value_at(samples, now, |s| which.actual(s)) {
                    o.shapes.circle(
                        map.to_px(now, v),
                        5.5 * ppp,
                        Paint::filled_outlined(p.text, p.background, 2.0 * ppp),
                    );
                }
                if k == 0 {
                    let text = format!("t = {} s", axes::format_decimal(now, 0.01));
                    // Beside the line, on the side with room.
                    o.labels.add(
                        Label::new(&text, label, p.text, Importance::Note)
                            .at([x + 8.0 * ppp, r.y + 8.0 * ppp], HAlign::Left, VAlign::Top)
                            .at([x - 8.0 * ppp, r.y + 8.0 * ppp], HAlign::Right, VAlign::Top)
                            .within(r),
                    );
                }
            }
            o.shapes.clear_clip();
        }

        // The legend, after the panel title where it fits.
        let title_size = (axes::size::TITLE * ppp).round();
        let mut x = viewport.x
            + 14.0 * ppp
            + cx.glyphs.width(Panel::Plots.title(), title_size)
            + 36.0 * ppp;
        let y = viewport.y + 12.0 * ppp + 0.5 * CAP_HEIGHT * title_size;
        let swatch = 34.0 * ppp;
        let needed = 2.0 * swatch
            + cx.glyphs.width("actual", label)
            + cx.glyphs.width("reference", label)
            + 48.0 * ppp;
        if x + needed < viewport.right() - 12.0 * ppp {
            for (name, dashed) in [("actual", false), ("reference", true)] {
                let (a, b) = ([x, y], [x + swatch, y]);
                if dashed {
                    o.shapes.dashed_polyline(
                        &[a, b],
                        0.8 * line,
                        DASH[0] * ppp,
                        DASH[1] * ppp,
                        p.reference,
                    );
                } else {
                    o.shapes.segment(a, b, line, p.text);
                }
                let w = cx.glyphs.width(name, label);
                o.labels
                    .add(Label::new(name, label, p.text, Importance::Title).at(
                        [x + swatch + 8.0 * ppp, y],
                        HAlign::Left,
                        VAlign::Center,
                    ));
                x += swatch + w + 24.0 * ppp;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(t: f64, l1: f64, l2: f64) -> Sample {
        Sample {
            t,
            y: 0.0,
            phi: 0.0,
            y_dot: 0.0,
            phi_dot: 0.0,
            l1,
            l2,
            l1_ref: l1,
            l2_ref: l2,
        }
    }

    fn map(w: f32) -> Mapping {
        Mapping {
            rect: Rect::new(10.0, 0.0, w, 100.0),
            range: Range2::new(0.0, 1.0, -1.5, 1.5),
        }
    }

    #[test]
    fn decimation_keeps_each_columns_extremes_in_order() {
        let n = 60_000;
        let points: Vec<[f64; 2]> = (0..n)
            .map(|k| {
                let t = k as f64 / (n - 1) as f64;
                // A fast wiggle on a slow sine: many samples per column, spread vertically.
                [t, (6.0 * t).sin() + 0.3 * (2000.0 * t).sin()]
            })
            .collect();
        let m = map(500.0);
        let mut out = Vec::new();
        decimate(points.iter().copied(), &m, &mut out);
        assert!(out.len() <= 4 * 501, "{}", out.len());
        assert!(out.len() >= 500, "{}", out.len());
        // Per column, the extremes of the full line are among the kept vertices.
        let mut full: std::collections::BTreeMap<i64, (f32, f32)> = Default::default();
        for p in &points {
            let q = m.to_px(p[0], p[1]);
            let e = full.entry(q[0].floor() as i64).or_insert((q[1], q[1]));
            e.0 = e.0.min(q[1]);
            e.1 = e.1.max(q[1]);
        }
        for (x, (lo, hi)) in full {
            let kept: Vec<f32> = out
                .iter()
                .filter(|q| q[0].floor() as i64 == x)
                .map(|q| q[1])
                .collect();
            assert!(kept.contains(&lo) && kept.contains(&hi), "column {x}");
        }
        // Time order is kept: x never decreases.
        assert!(out.windows(2).all(|w| w[1][0] >= w[0][0]));
    }

    #[test]
    fn a_monotonic_line_keeps_two_vertices_a_column() {
        let points = (0..10_000).map(|k| {
            let t = f64::from(k) / 9999.0;
            [t, t]
        });
        let mut out = Vec::new();
        decimate(points, &map(200.0), &mut out);
        assert!(out.len() <= 2 * 201, "{}", out.len());
    }

    #[test]
    fn non_finite_values_break_the_line() {
        let points = [[0.0, 0.0], [0.5, f64::NAN], [1.0, 1.0]];
        let mut out = Vec::new();
        decimate(points, &map(100.0), &mut out);
        assert_eq!(out.len(), 3);
        assert!(out[1][0].is_nan());
        // Nothing at all, or only NaN: nothing drawn, no panic.
        decimate([[f64::NAN, 0.0]], &map(100.0), &mut out);
        assert!(out.is_empty());
    }

    #[test]
    fn ranges_and_interpolation() {
        let samples = [
            sample(0.0, 1.0, 0.5),
            sample(1.0, 1.2, 0.5),
            sample(2.0, 1.1, 0.5),
        ];
        assert_eq!(time_range(&samples), Some([0.0, 2.0]));
        assert_eq!(time_range(&samples[..1]), Some([-0.5, 0.5]));
        assert_eq!(time_range(&[]), None);
        // 1.0 to 1.2 padded to 0.992..1.208, snapped to steps of 0.02.
        let [lo, hi] = length_range(&samples, Actuator::One).unwrap();
        assert!(
            (lo - 0.98).abs() < 1e-12 && (hi - 1.22).abs() < 1e-12,
            "{lo} {hi}"
        );
        // A constant length still gets a readable span about it.
        let [lo, hi] = length_range(&samples, Actuator::Two).unwrap();
        assert!(
            hi - lo >= MIN_LENGTH_SPAN - 1e-12 && lo < 0.5 && hi > 0.5,
            "{lo} {hi}"
        );
        assert!((0.5 - 0.5 * (lo + hi)).abs() < 0.01, "{lo} {hi}");
        let creeping: Vec<Sample> = (0..50)
            .map(|k| sample(0.01 * k as f64, 1.0, 0.5 + 0.0001 * k as f64))
            .collect();
        // The first second of a simulation keeps one time axis.
        for n in 2..=100 {
            let t = time_range(&creeping[..n.min(50)]).unwrap();
            assert_eq!(t, [0.0, 1.0]);
        }
        // A growing simulation changes the time axis only at round values.
        let mut grown = samples.to_vec();
        grown.push(sample(2.03, 1.1, 0.5));
        assert_eq!(time_range(&grown), Some([0.0, 2.5]));
        grown.push(sample(2.41, 1.1, 0.5));
        assert_eq!(time_range(&grown), Some([0.0, 2.5]));
        let v = value_at(&samples, 0.25, |s| s.l1).unwrap();
        assert!((v - 1.05).abs() < 1e-12);
        assert_eq!(value_at(&samples, 2.0, |s| s.l1), Some(1.1));
        assert_eq!(value_at(&samples, 0.0, |s| s.l1), Some(1.0));
        assert_eq!(value_at(&samples, 2.5, |s| s.l1), None);
        assert_eq!(value_at(&samples, -0.1, |s| s.l1), None);
        assert_eq!(value_at(&samples, f64::NAN, |s| s.l1), None);
    }

    #[test]
    fn plots_stack_when_tall_and_sit_side_by_side_in_a_strip() {
        let (r, a) = plot_rects(Rect::new(0.0, 0.0, 800.0, 500.0), 1.0);
        assert_eq!(a, Arrangement::Stacked);
        assert!(r[0].bottom() < r[1].y && r[0].h > 100.0);
        let (r, a) = plot_rects(Rect::new(0.0, 0.0, 1900.0, 250.0), 1.0);
        assert_eq!(a, Arrangement::SideBySide);
        assert!(r[0].right() < r[1].x && r[0].w > 700.0);
    }
}
