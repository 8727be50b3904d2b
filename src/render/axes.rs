//! Axes: the mapping from a data rectangle to a plot's pixels, "nice" ticks (1-2-5 steps, or
//! multiples of pi/4 for angles), tick labels, grid lines and axis titles.

use super::frame::Range2;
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

/// Pixel position of the tick (and grid line) at `v` along x, on a pixel centre.
fn tick_x(map: &Mapping, v: f64) -> f32 {
    map.to_px(v, map.range.y_min)[0].round() + 0.5
}

/// Pixel position of the tick (and grid line) at `v` along y, on a pixel centre.
fn tick_y(map: &Mapping, v: f64) -> f32 {
    map.to_px(map.range.x_min, v)[1].round() + 0.5
}

/// Grid lines as the plot shaders take them (`Grid` in `shaders/grid.wgsl`, 560 bytes): up to
/// 16 positions per axis in pixels from the plot's top-left corner (one per 16-byte element, in
/// its first float), colour, counts and width, mean spacings.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct GridUniform {
    xs: [[f32; 4]; 16],
    ys: [[f32; 4]; 16],
    colour: [f32; 4],
    counts: [f32; 4],
    spacing: [f32; 4],
}

impl GridUniform {
    /// No grid.
    pub fn none() -> Self {
        bytemuck::Zeroable::zeroed()
    }

    /// The lines as a vector figure draws them: x positions of the vertical lines and y
    /// positions of the horizontal ones (pixels from the plot's top-left corner), the width in
    /// pixels and the colour.
    pub fn lines(&self) -> (Vec<f32>, Vec<f32>, f32, super::palette::Rgba) {
        let n = |c: f32| (c.max(0.0) as usize).min(16);
        let xs = self.xs[..n(self.counts[0])].iter().map(|v| v[0]).collect();
        let ys = self.ys[..n(self.counts[1])].iter().map(|v| v[0]).collect();
        let [r, g, b, a] = self.colour;
        (xs, ys, self.counts[2], super::palette::Rgba { r, g, b, a })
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
    let mut g = GridUniform::none();
    let (xt, _) = ticks(x, map.range.x_min, map.range.x_max, r.w, ppp);
    let (yt, _) = ticks(y, map.range.y_min, map.range.y_max, r.h, ppp);
    let mut nx = 0;
    for (v, _) in xt.iter().take(16) {
        g.xs[nx][0] = tick_x(map, *v) - r.x;
        nx += 1;
    }
    let mut ny = 0;
    for (v, _) in yt.iter().take(16) {
        g.ys[ny][0] = tick_y(map, *v) - r.y;
        ny += 1;
    }
    g.colour = colour.to_array();
    g.counts = [nx as f32, ny as f32, 1.0 * ppp, 0.0];
    let mean = |v: &[[f32; 4]], n: usize| {
        if n >= 2 {
            (v[n - 1][0] - v[0][0]) / (n - 1) as f32
        } else {
            1.0
        }
    };
    g.spacing = [mean(&g.xs, nx), mean(&g.ys, ny), 0.0, 0.0];
    g
}

/// Draws the plot frame, ticks, tick labels and both axis titles around `map`. The grid lines
/// are the plot shader's (see [`grid_lines`]): drawn here they would cost every tile each frame.
pub fn draw_axes(painter: &mut Painter<'_>, map: &Mapping, x: Axis<'_>, y: Axis<'_>) {
    let Painter {
        shapes,
        text,
        glyphs,
        palette,
        ppp,
    } = painter;
    let ppp = *ppp;
    let r = map.rect;
    let tick = size::TICK * ppp;
    let label = (size::LABEL * ppp).round();
    let (x_ticks, _) = ticks(x.format, map.range.x_min, map.range.x_max, r.w, ppp);
    let (y_ticks, _) = ticks(y.format, map.range.y_min, map.range.y_max, r.h, ppp);

    for (v, s) in &x_ticks {
        let px = tick_x(map, *v);
        shapes.segment(
            [px, r.bottom()],
            [px, r.bottom() + tick],
            1.5 * ppp,
            palette.axis,
        );
        text.text(
            glyphs,
            s,
            [px, r.bottom() + tick + 5.0 * ppp],
            label,
            palette.text,
            HAlign::Center,
            VAlign::Top,
        );
    }
    for (v, s) in &y_ticks {
        let py = tick_y(map, *v);
        shapes.segment([r.x - tick, py], [r.x, py], 1.5 * ppp, palette.axis);
        text.text(
            glyphs,
            s,
            [r.x - tick - 5.0 * ppp, py],
            label,
            palette.text,
            HAlign::Right,
            VAlign::Center,
        );
    }
    shapes.rect_outline(r, 1.5 * ppp, palette.axis);

    // x title centred below the tick labels; y title above the plot's top-left corner.
    let title = (size::AXIS_TITLE * ppp).round();
    text.rich(
        glyphs,
        x.title,
        [
            r.x + 0.5 * r.w,
            r.bottom() + tick + 5.0 * ppp + label + 10.0 * ppp,
        ],
        title,
        palette.text,
        HAlign::Center,
        VAlign::Top,
    );
    text.rich(
        glyphs,
        y.title,
        [r.x, r.y - 10.0 * ppp],
        title,
        palette.text,
        HAlign::Left,
        VAlign::Baseline,
    );
}

/// Draws a panel's border and its title at the top-left corner.
pub fn draw_panel_frame(painter: &mut Painter<'_>, panel: Rect, title: &str) {
    let (ppp, palette) = (painter.ppp, painter.palette);
    painter
        .shapes
        .rect_outline(panel, 1.0 * ppp, palette.panel_border);
    painter.text.text(
        painter.glyphs,
        title,
        [panel.x + 14.0 * ppp, panel.y + 12.0 * ppp],
        (size::TITLE * ppp).round(),
        palette.text,
        HAlign::Left,
        VAlign::Top,
    );
}

#[cfg(test)]
mod tests {
    use super::*;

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
