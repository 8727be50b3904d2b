//! Axes: the mapping from a data rectangle to a plot's pixels, "nice" ticks (1-2-5 steps, or
//! multiples of pi/4 for angles), tick labels, grid lines and axis titles.

use super::frame::Range2;
use super::labels::{Importance, Label};
use super::layout::Rect;
use super::overlay::Painter;
use super::text::{HAlign, Span, VAlign};

/// A data rectangle shown in a pixel rectangle; `y` grows upwards in data, downwards in pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mapping {
    /// The plot area in target pixels.
    pub rect: Rect,
    /// The data shown there.
    pub range: Range2,
}

impl Mapping {
    /// Pixel position of the data point `(x, y)`.
    pub fn to_px(&self, x: f64, y: f64) -> [f32; 2] {
        let u = (x - self.range.x_min) / self.range.width();
        let v = (self.range.y_max - y) / self.range.height();
        [
            self.rect.x + (u * f64::from(self.rect.w)) as f32,
            self.rect.y + (v * f64::from(self.rect.h)) as f32,
        ]
    }

    /// [`Mapping::to_px`] in `f64`.
    pub fn to_px_f64(&self, x: f64, y: f64) -> [f64; 2] {
        let u = (x - self.range.x_min) / self.range.width();
        let v = (self.range.y_max - y) / self.range.height();
        [
            f64::from(self.rect.x) + u * f64::from(self.rect.w),
            f64::from(self.rect.y) + v * f64::from(self.rect.h),
        ]
    }

    /// Data point at the pixel position `pos` (the inverse of [`Mapping::to_px`]): what a
    /// pointer there picks.
    pub fn to_data(&self, pos: [f32; 2]) -> [f64; 2] {
        let u = f64::from(pos[0] - self.rect.x) / f64::from(self.rect.w);
        let v = f64::from(pos[1] - self.rect.y) / f64::from(self.rect.h);
        [
            self.range.x_min + u * self.range.width(),
            self.range.y_max - v * self.range.height(),
        ]
    }

    /// The data point at each pixel of the plot as a per-pixel shader computes it: `(a, b, c,
    /// d)` such that the point at `p` (pixels from the plot's top-left corner) is
    /// `(a + b p.x, c + d p.y)`. Worked out here in `f64`, so that a shader spends one
    /// multiply-add per coordinate instead of a division and an interpolation.
    pub fn affine(&self) -> [f32; 4] {
        let [sx, sy] = self.scale();
        [
            self.range.x_min as f32,
            (1.0 / sx) as f32,
            self.range.y_max as f32,
            (-1.0 / sy) as f32,
        ]
    }

    /// Pixels per data unit along x and y.
    pub fn scale(&self) -> [f64; 2] {
        [
            f64::from(self.rect.w) / self.range.width(),
            f64::from(self.rect.h) / self.range.height(),
        ]
    }
}

/// How tick values are written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TickFormat {
    /// Decimal numbers (metres): steps of 1, 2 or 5 times a power of ten.
    Decimal,
    /// Angles in radians as fractions of pi: `-pi`, `-pi/2`, `0`, `pi/2`, `pi`.
    Pi,
}

/// One axis: its title and tick format.
#[derive(Clone, Copy, Debug)]
pub struct Axis<'a> {
    /// The title, e.g. `l` with subscript `1`, then ` (m)`.
    pub title: &'a [Span<'a>],
    /// How ticks are chosen and written.
    pub format: TickFormat,
}

/// Sizes in points (multiplied by pixels-per-point when drawn).
pub mod size {
    /// Panel titles.
    pub const TITLE: f32 = 21.0;
    /// Axis titles.
    pub const AXIS_TITLE: f32 = 19.0;
    /// Tick labels and marker labels.
    pub const LABEL: f32 = 17.0;
    /// Length of a tick mark.
    pub const TICK: f32 = 6.0;
}

/// The plot area inside a panel: room on the left for tick labels, at the top for the panel
/// title and the y-axis title, at the bottom for tick labels and the x-axis title.
pub fn plot_area(panel: Rect, ppp: f32) -> Rect {
    panel
        .inset(66.0 * ppp, 62.0 * ppp, 22.0 * ppp, 58.0 * ppp)
        .snapped()
}

/// Tick positions between `min` and `max` with a step of 1, 2 or 5 times a power of ten, about
/// `target` of them; and the step.
pub fn nice_ticks(min: f64, max: f64, target: usize) -> (Vec<f64>, f64) {
    if !(min.is_finite() && max.is_finite() && max > min) {
        return (Vec::new(), 1.0);
    }
    let raw = (max - min) / target.max(1) as f64;
    let magnitude = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * magnitude)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * magnitude);
    let first = (min / step).ceil() as i64;
    let last = (max / step).floor() as i64;
    let ticks = (first..=last).map(|k| k as f64 * step).collect();
    (ticks, step)
}

/// A tick value written with as many decimals as the step needs, with a true minus sign.
pub fn format_decimal(value: f64, step: f64) -> String {
    let decimals = (-step.log10().floor()).max(0.0) as usize;
    let text = format!("{:.*}", decimals, value.abs());
    let is_zero = text.chars().all(|c| c == '0' || c == '.');
    if value < 0.0 && !is_zero {
        format!("\u{2212}{text}")
    } else {
        text
    }
}

/// Multiples of pi/2 in `[min, max]` (of pi where fewer than 4 ticks fit), labelled as
/// fractions of pi.
pub fn pi_ticks(min: f64, max: f64, target: usize) -> Vec<(f64, String)> {
    use std::f64::consts::PI;
    if !(min.is_finite() && max.is_finite() && max > min) {
        return Vec::new();
    }
    let den: i64 = if target >= 4 { 2 } else { 1 };
    let step = PI / den as f64;
    let first = (min / step - 1e-9).ceil() as i64;
    let last = (max / step + 1e-9).floor() as i64;
    (first..=last)
        .map(|k| (k as f64 * step, pi_label(k, den)))
        .collect()
}

/// `k / den` of pi, reduced: `0`, `pi`, `-pi/2`, `3pi/2`.
fn pi_label(k: i64, den: i64) -> String {
    if k == 0 {
        return "0".into();
    }
    let g = gcd(k.abs(), den);
    let (num, den) = (k / g, den / g);
    let sign = if num < 0 { "\u{2212}" } else { "" };
    let n = num.abs();
    let numerator = if n == 1 {
        "\u{3c0}".to_string()
    } else {
        format!("{n}\u{3c0}")
    };
    if den == 1 {
        format!("{sign}{numerator}")
    } else {
        format!("{sign}{numerator}/{den}")
    }
}

fn gcd(a: i64, b: i64) -> i64 {
    if b == 0 { a.max(1) } else { gcd(b, a % b) }
}

/// Ticks along one axis: positions and labels, and their spacing.
fn ticks(
    format: TickFormat,
    min: f64,
    max: f64,
    length_px: f32,
    ppp: f32,
) -> (Vec<(f64, String)>, f64) {
    // About one tick per 90 points of axis, but three on a short axis (from 100 points) so
    // that a 1-2-5 step still leaves more than one labelled tick.
    let per_90 = (length_px / (90.0 * ppp)).round() as usize;
    let short = ((length_px / (33.0 * ppp)) as usize).min(3);
    let target = per_90.max(short).clamp(2, 10);
    match format {
        TickFormat::Decimal => {
            let (values, step) = nice_ticks(min, max, target);
            let labelled = values
                .into_iter()
                .map(|v| (v, format_decimal(v, step)))
                .collect();
            (labelled, step)
        }
        TickFormat::Pi => {
            let step = if target >= 4 {
                std::f64::consts::FRAC_PI_2
            } else {
                std::f64::consts::PI
            };
            (pi_ticks(min, max, target), step)
        }
    }
}

/// Where the ticks (and grid lines) of one axis lie, in target pixels: on pixel centres, tick
/// `k` at `floor(first + k spacing) + 0.5`.
///
/// That is where rounding each tick's exact position to a pixel centre puts it (the ticks are
/// evenly spaced in the data, so in pixels). `first` and `spacing` are multiples of 1/256 px,
/// so the sum is exact in `f32` whether or not it is fused: `shaders/grid.wgsl` computes the
/// very same positions per pixel with arithmetic alone, which on a CPU rasteriser costs far
/// less than looking a position up in an array by a per-pixel index.
#[derive(Clone, Copy, Debug, PartialEq)]
struct TickPlacement {
    first: f32,
    spacing: f32,
    count: usize,
}

impl TickPlacement {
    /// The placement of `count` ticks from pixel `px_first` to pixel `px_last` (exact
    /// positions).
    fn new(px_first: f64, px_last: f64, count: usize) -> Self {
        // 1/256 px; a spacing below 2^12 px then has at most 20 significant bits, so k spacing
        // (k < 16) is exact too, and every sum stays below 2^15 px.
        let quantum = |v: f64| ((v * 256.0).round() / 256.0) as f32;
        let spacing = if count >= 2 {
            (px_last - px_first) / (count - 1) as f64
        } else {
            0.0
        };
        TickPlacement {
            // round(x) + 0.5 = floor(x + 0.5) + 0.5.
            first: quantum(px_first + 0.5),
            spacing: quantum(spacing.clamp(-4095.0, 4095.0)),
            count,
        }
    }

    /// The placement as grid lines `width` px wide: none when they would lie closer than
    /// `width + 3` px (on an axis a few tens of pixels long), where they would merge into a
    /// smear and where `shaders/grid.wgsl`, which only measures the distance to the line the
    /// spacing points at, would no longer be exact.
    fn for_grid(self, width: f32) -> Self {
        if self.count >= 2 && self.spacing.abs() < width + 3.0 {
            TickPlacement { count: 0, ..self }
        } else {
            self
        }
    }

    /// `1 / spacing`, or 0 for fewer than two ticks.
    fn inverse_spacing(&self) -> f32 {
        if self.count >= 2 && self.spacing != 0.0 {
            1.0 / self.spacing
        } else {
            0.0
        }
    }

    /// Position of tick `k`, on a pixel centre.
    fn at(&self, k: usize) -> f32 {
        (self.first + k as f32 * self.spacing).floor() + 0.5
    }
}

/// The ticks of `format` along x (`vertical` false) or y of `map`, with their placement.
fn placed_ticks(
    map: &Mapping,
    format: TickFormat,
    ppp: f32,
    vertical: bool,
) -> (Vec<(f64, String)>, TickPlacement) {
    let (r, range) = (map.rect, map.range);
    let (list, _) = if vertical {
        ticks(format, range.y_min, range.y_max, r.h, ppp)
    } else {
        ticks(format, range.x_min, range.x_max, r.w, ppp)
    };
    let list: Vec<_> = list.into_iter().take(MAX_GRID_LINES).collect();
    let px = |v: f64| {
        if vertical {
            map.to_px_f64(range.x_min, v)[1]
        } else {
            map.to_px_f64(v, range.y_min)[0]
        }
    };
    let placement = match (list.first(), list.last()) {
        (Some(a), Some(b)) => TickPlacement::new(px(a.0), px(b.0), list.len()),
        _ => TickPlacement::new(0.0, 0.0, 0),
    };
    (list, placement)
}

/// The most ticks (and grid lines) along one axis.
const MAX_GRID_LINES: usize = 16;

/// Grid lines as the plot shaders take them (`Grid` in `shaders/grid.wgsl`, 64 bytes): per
/// axis the tick placement and the plot's corner, the colour, the width.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct GridUniform {
    /// Vertical lines: first, spacing (px, as [`TickPlacement`]), the plot's left edge
    /// (positions are relative to it), count.
    x: [f32; 4],
    /// Horizontal lines: likewise, from the plot's top edge.
    y: [f32; 4],
    colour: [f32; 4],
    /// Line width in pixels, `1 / spacing` of the vertical lines and of the horizontal ones (0
    /// for fewer than two), unused.
    width: [f32; 4],
}

impl GridUniform {
    /// No grid.
    pub fn none() -> Self {
        bytemuck::Zeroable::zeroed()
    }

    /// How many lines there are, vertical and horizontal together.
    pub fn line_count(&self) -> u32 {
        [self.x[3], self.y[3]]
            .map(|count| count.max(0.0) as u32)
            .iter()
            .sum()
    }

    /// The lines as a vector figure draws them: x positions of the vertical lines and y
    /// positions of the horizontal ones (pixels from the plot's top-left corner), the width in
    /// pixels and the colour: the positions the shader draws them at.
    pub fn lines(&self) -> (Vec<f32>, Vec<f32>, f32, super::palette::Rgba) {
        let axis = |a: [f32; 4]| -> Vec<f32> {
            let placement = TickPlacement {
                first: a[0],
                spacing: a[1],
                count: (a[3].max(0.0) as usize).min(MAX_GRID_LINES),
            };
            (0..placement.count)
                .map(|k| placement.at(k) - a[2])
                .collect()
        };
        let [r, g, b, a] = self.colour;
        (
            axis(self.x),
            axis(self.y),
            self.width[0],
            super::palette::Rgba { r, g, b, a },
        )
    }
}

/// The grid at the ticks of `map` (exactly where [`draw_axes`] puts the tick marks), in
/// `colour`, one point wide.
pub fn grid_lines(
    map: &Mapping,
    x: TickFormat,
    y: TickFormat,
    ppp: f32,
    colour: super::palette::Rgba,
) -> GridUniform {
    let r = map.rect;
    let width = 1.0 * ppp;
    let (_, px) = placed_ticks(map, x, ppp, false);
    let (_, py) = placed_ticks(map, y, ppp, true);
    let (px, py) = (px.for_grid(width), py.for_grid(width));
    GridUniform {
        x: [px.first, px.spacing, r.x, px.count as f32],
        y: [py.first, py.spacing, r.y, py.count as f32],
        colour: colour.to_array(),
        width: [width, px.inverse_spacing(), py.inverse_spacing(), 0.0],
    }
}

/// Draws the plot frame, ticks, tick labels and both axis titles around `map`. The grid lines
/// are the plot shader's (see [`grid_lines`]): drawn here they would cost every tile each frame.
pub fn draw_axes(painter: &mut Painter<'_>, map: &Mapping, x: Axis<'_>, y: Axis<'_>) {
    let Painter {
        shapes,
        labels,
        palette,
        ppp,
        ..
    } = painter;
    let ppp = *ppp;
    let r = map.rect;
    let tick = size::TICK * ppp;
    let label = (size::LABEL * ppp).round();
    let (x_ticks, x_placement) = placed_ticks(map, x.format, ppp, false);
    let (y_ticks, y_placement) = placed_ticks(map, y.format, ppp, true);

    for (k, (_, s)) in x_ticks.iter().enumerate() {
        let px = x_placement.at(k);
        shapes.segment(
            [px, r.bottom()],
            [px, r.bottom() + tick],
            1.5 * ppp,
            palette.axis,
        );
        labels.add(Label::new(s, label, palette.text, Importance::Tick).at(
            [px, r.bottom() + tick + 5.0 * ppp],
            HAlign::Center,
            VAlign::Top,
        ));
    }
    for (k, (_, s)) in y_ticks.iter().enumerate() {
        let py = y_placement.at(k);
        shapes.segment([r.x - tick, py], [r.x, py], 1.5 * ppp, palette.axis);
        labels.add(Label::new(s, label, palette.text, Importance::Tick).at(
            [r.x - tick - 5.0 * ppp, py],
            HAlign::Right,
            VAlign::Center,
        ));
    }
    shapes.rect_outline(r, 1.5 * ppp, palette.axis);

    // x title centred below the tick labels; y title above the plot's top-left corner.
    let title = (size::AXIS_TITLE * ppp).round();
    labels.add(
        Label::rich(x.title, title, palette.text, Importance::Title).at(
            [
                r.x + 0.5 * r.w,
                r.bottom() + tick + 5.0 * ppp + label + 10.0 * ppp,
            ],
            HAlign::Center,
            VAlign::Top,
        ),
    );
    labels.add(
        Label::rich(y.title, title, palette.text, Importance::Title).at(
            [r.x, r.y - 10.0 * ppp],
            HAlign::Left,
            VAlign::Baseline,
        ),
    );
}

/// Draws a panel's border and its title at the top-left corner.
pub fn draw_panel_frame(painter: &mut Painter<'_>, panel: Rect, title: &str) {
    let (ppp, palette) = (painter.ppp, painter.palette);
    painter
        .shapes
        .rect_outline(panel, 1.0 * ppp, palette.panel_border);
    painter.labels.add(
        Label::new(
            title,
            (size::TITLE * ppp).round(),
            palette.text,
            Importance::Title,
        )
        .at(
            [panel.x + 14.0 * ppp, panel.y + 12.0 * ppp],
            HAlign::Left,
            VAlign::Top,
        ),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_placement_is_exact_in_f32_and_rounds_each_tick_to_its_pixel_centre() {
        // SplitMix64, so every run checks the same cases.
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = move || {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut near_ties = 0;
        for _ in 0..20_000 {
            let first = -50.0 + 8000.0 * next();
            let spacing = (20.0 + 900.0 * next()) * if next() < 0.2 { -1.0 } else { 1.0 };
            let count = 2 + (next() * 14.0) as usize;
            let p = TickPlacement::new(first, first + spacing * (count - 1) as f64, count);
            for k in 0..count {
                // The f32 sum is the exact sum (so the shader's, fused or not, is the same).
                let exact = f64::from(p.first) + k as f64 * f64::from(p.spacing);
                assert_eq!(f64::from(p.first + k as f32 * p.spacing), exact);
                // Each tick where rounding its exact position puts it, but near a tie, where
                // the 1/256 px steps (off by up to (k + 1)/512 px at tick k) may decide either
                // way.
                let x = first + k as f64 * spacing;
                let rounded = (x.round() + 0.5) as f32;
                if (x - x.floor() - 0.5).abs() <= (k + 1) as f64 / 512.0 + 1e-9 {
                    near_ties += 1;
                    assert!((p.at(k) - rounded).abs() <= 1.0);
                } else {
                    assert_eq!(p.at(k), rounded, "tick {k} of {p:?} at {x}");
                }
            }
        }
        assert!(near_ties < 5_000, "{near_ties}");
    }

    #[test]
    fn grid_lines_are_the_tick_marks() {
        let map = Mapping {
            rect: Rect::new(37.3, 20.6, 611.0, 402.0),
            range: Range2::new(-1.3, 2.9, -0.71, 0.44),
        };
        let g = grid_lines(
            &map,
            TickFormat::Decimal,
            TickFormat::Decimal,
            1.0,
            super::super::palette::Rgba {
                r: 1.0,
                g: 1.0,
                b: 1.0,
                a: 1.0,
            },
        );
        let (xs, ys, width, _) = g.lines();
        assert_eq!(width, 1.0);
        let (xt, px) = placed_ticks(&map, TickFormat::Decimal, 1.0, false);
        let (yt, py) = placed_ticks(&map, TickFormat::Decimal, 1.0, true);
        assert!(xt.len() >= 4 && yt.len() >= 2, "{xt:?} {yt:?}");
        assert_eq!(xs.len(), xt.len());
        assert_eq!(ys.len(), yt.len());
        for (k, (v, _)) in xt.iter().enumerate() {
            assert_eq!(xs[k], px.at(k) - map.rect.x);
            // On the centre of the pixel that starts at the nearest pixel edge.
            let exact = map.to_px_f64(*v, 0.0)[0] as f32;
            assert!(
                (px.at(k) - 0.5 - exact).abs() <= 0.5 + 1e-3,
                "{k}: {} {exact}",
                px.at(k)
            );
            assert_eq!(px.at(k).fract(), 0.5);
        }
        for (k, (v, _)) in yt.iter().enumerate() {
            assert_eq!(ys[k], py.at(k) - map.rect.y);
            let exact = map.to_px_f64(0.0, *v)[1] as f32;
            assert!(
                (py.at(k) - 0.5 - exact).abs() <= 0.5 + 1e-3,
                "{k}: {} {exact}",
                py.at(k)
            );
        }
        assert_eq!(std::mem::size_of::<GridUniform>(), 64);
    }

    #[test]
    fn nice_ticks_use_1_2_5_steps() {
        let (t, s) = nice_ticks(0.0, 2.4, 5);
        assert_eq!(s, 0.5);
        assert_eq!(t, vec![0.0, 0.5, 1.0, 1.5, 2.0]);
        let (_, s) = nice_ticks(-0.13, 0.13, 5);
        assert!((s - 0.1).abs() < 1e-12, "{s}");
        let (_, s) = nice_ticks(0.0, 7.0, 4);
        assert_eq!(s, 2.0);
        assert!(nice_ticks(1.0, 1.0, 4).0.is_empty());
        assert!(nice_ticks(f64::NAN, 1.0, 4).0.is_empty());
    }

    #[test]
    fn decimals_follow_the_step() {
        assert_eq!(format_decimal(0.5, 0.5), "0.5");
        assert_eq!(format_decimal(-0.25, 0.05), "\u{2212}0.25");
        assert_eq!(format_decimal(2.0, 1.0), "2");
        assert_eq!(format_decimal(-1e-17, 0.5), "0.0");
        assert_eq!(format_decimal(10.0, 5.0), "10");
    }

    #[test]
    fn pi_ticks_cover_the_circle() {
        use std::f64::consts::PI;
        let t = pi_ticks(-PI, PI, 5);
        let labels: Vec<&str> = t.iter().map(|(_, s)| s.as_str()).collect();
        assert_eq!(
            labels,
            [
                "\u{2212}\u{3c0}",
                "\u{2212}\u{3c0}/2",
                "0",
                "\u{3c0}/2",
                "\u{3c0}"
            ]
        );
        assert!((t[0].0 + PI).abs() < 1e-12);
    }

    #[test]
    fn mapping_puts_y_up() {
        let m = Mapping {
            rect: Rect::new(10.0, 20.0, 100.0, 50.0),
            range: Range2::new(0.0, 1.0, 0.0, 1.0),
        };
        assert_eq!(m.to_px(0.0, 0.0), [10.0, 70.0]);
        assert_eq!(m.to_px(1.0, 1.0), [110.0, 20.0]);
    }
}
