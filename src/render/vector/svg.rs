//! The SVG writer: a view's own [`ShapeList`] instances as SVG shapes (so the figure cannot
//! drift from the PNG), its [`TextList`] runs as real `<text>`, field pixels as embedded PNG
//! images, grid lines and singularity curves as paths.
//!
//! Colours: the renderer works in linear RGB; SVG colours are sRGB, so each is encoded here.
//! Text is set in the renderer's own fonts (Ubuntu Light, Hack for the characters it lacks),
//! embedded as `@font-face` data so that browsers show the same glyphs, and named in a
//! family list for tools that ignore embedded fonts.

use std::fmt::Write;

use ab_glyph::{Font, FontRef};
use base64::Engine;

use super::super::layout::Rect;
use super::super::palette::Rgba;
use super::super::shapes::{ShapeInstance, ShapeKind, ShapeList};
use super::super::text::{EMBOLDEN, TextList};
use super::log::Curves;

/// The family names the figure's text asks for, in order (the embedded fonts come first).
pub const FONT_FAMILIES: &str = "'Ubuntu', 'Ubuntu Light', 'Hack', 'DejaVu Sans', sans-serif";

/// The class of the singularity curves' paths (tests find them by it).
pub const CURVE_CLASS: &str = "singularity-curve";

/// The class of the discs drawn over the curves' isolated points.
pub const POINT_CLASS: &str = "singularity-point";

/// An SVG document being written, `width` x `height` pixels (CSS px: 96 per inch).
pub struct SvgWriter {
    width: u32,
    height: u32,
    defs: String,
    body: String,
    clips: Vec<[f32; 4]>,
    /// Whether some text needs Hack (a character Ubuntu Light lacks).
    needs_hack: bool,
    ubuntu: FontRef<'static>,
    hack: FontRef<'static>,
}

/// A number for SVG: at most two decimals, trailing zeros dropped.
fn n(v: f32) -> String {
    let s = format!("{v:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// Linear to sRGB-encoded 0..255.
fn encode(c: f32) -> u8 {
    let c = c.clamp(0.0, 1.0);
    let s = if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    };
    (s * 255.0).round() as u8
}

/// `#rrggbb` of a linear colour.
pub fn hex(c: Rgba) -> String {
    format!("#{:02x}{:02x}{:02x}", encode(c.r), encode(c.g), encode(c.b))
}

/// `name="#rrggbb"` and, if translucent, `name-opacity`.
fn colour_attr(name: &str, c: Rgba) -> String {
    let mut s = format!(" {name}=\"{}\"", hex(c));
    if c.a < 0.999 {
        let _ = write!(s, " {name}-opacity=\"{}\"", n(c.a.clamp(0.0, 1.0)));
    }
    s
}

fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '&' => out.push_str("&amp;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}

fn font(bytes: &'static [u8]) -> FontRef<'static> {
    // Both fonts are compiled in and parse (the renderer's `Glyphs::new` checks them too).
    FontRef::try_from_slice(bytes).unwrap_or_else(|_| unreachable!("the embedded fonts parse"))
}

impl SvgWriter {
    /// An empty figure of `width` x `height` pixels on `background`.
    pub fn new(width: u32, height: u32, background: Rgba) -> Self {
        let mut w = SvgWriter {
            width,
            height,
            defs: String::new(),
            body: String::new(),
            clips: Vec::new(),
            needs_hack: false,
            ubuntu: font(epaint_default_fonts::UBUNTU_LIGHT),
            hack: font(epaint_default_fonts::HACK_REGULAR),
        };
        let _ = writeln!(
            w.body,
            "<rect width=\"{width}\" height=\"{height}\"{}/>",
            colour_attr("fill", background)
        );
        w
    }

    /// The id of the clip path for `rect`, defined on first use.
    fn clip_id(&mut self, rect: [f32; 4]) -> usize {
        if let Some(i) = self.clips.iter().position(|c| *c == rect) {
            return i;
        }
        let i = self.clips.len();
        self.clips.push(rect);
        let _ = writeln!(
            self.defs,
            "<clipPath id=\"clip{i}\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>",
            n(rect[0]),
            n(rect[1]),
            n(rect[2] - rect[0]),
            n(rect[3] - rect[1])
        );
        i
    }

    /// An image of `rect` from tightly packed sRGB RGBA8 `pixels` (`rect`'s size); one colour
    /// all over becomes a plain rectangle.
    pub fn image(&mut self, rect: Rect, pixels: &[u8]) {
        let (w, h) = (rect.w as u32, rect.h as u32);
        if w == 0 || h == 0 || pixels.len() != (w * h * 4) as usize {
            return;
        }
        let first = &pixels[..4];
        if pixels.chunks_exact(4).all(|p| p == first) {
            let c = format!("#{:02x}{:02x}{:02x}", first[0], first[1], first[2]);
            let opacity = f32::from(first[3]) / 255.0;
            let _ = writeln!(
                self.body,
                "<rect x=\"{}\" y=\"{}\" width=\"{w}\" height=\"{h}\" fill=\"{c}\"{}/>",
                n(rect.x),
                n(rect.y),
                if opacity < 0.999 {
                    format!(" fill-opacity=\"{}\"", n(opacity))
                } else {
                    String::new()
                }
            );
            return;
        }
        let mut png = Vec::new();
        let encoded = image::write_buffer_with_format(
            &mut std::io::Cursor::new(&mut png),
            pixels,
            w,
            h,
            image::ExtendedColorType::Rgba8,
            image::ImageFormat::Png,
        );
        if encoded.is_err() {
            return;
        }
        let data = base64::engine::general_purpose::STANDARD.encode(&png);
        let _ = writeln!(
            self.body,
            "<image x=\"{}\" y=\"{}\" width=\"{w}\" height=\"{h}\" preserveAspectRatio=\"none\" xlink:href=\"data:image/png;base64,{data}\"/>",
            n(rect.x),
            n(rect.y)
        );
    }

    /// Grid lines at `xs` (vertical) and `ys` (horizontal), relative to `plot`'s corner, as one
    /// path (so crossings are not painted twice, as in the shader).
    pub fn grid(&mut self, plot: Rect, (xs, ys, width, colour): (Vec<f32>, Vec<f32>, f32, Rgba)) {
        if (xs.is_empty() && ys.is_empty()) || width <= 0.0 || colour.a <= 0.0 {
            return;
        }
        let mut d = String::new();
        for x in xs {
            let x = plot.x + x;
            let _ = write!(d, "M{} {}V{}", n(x), n(plot.y), n(plot.bottom()));
        }
        for y in ys {
            let y = plot.y + y;
            let _ = write!(d, "M{} {}H{}", n(plot.x), n(y), n(plot.right()));
        }
        let _ = writeln!(
            self.body,
            "<path class=\"grid\" d=\"{d}\" fill=\"none\"{} stroke-width=\"{}\"/>",
            colour_attr("stroke", colour),
            n(width)
        );
    }

    /// Singularity curves as round-joined polylines clipped to their plot.
    pub fn curves(&mut self, c: &Curves) {
        let clip = self.clip_id([c.clip.x, c.clip.y, c.clip.right(), c.clip.bottom()]);
        let _ = writeln!(self.body, "<g clip-path=\"url(#clip{clip})\">");
        for line in &c.lines {
            let points = line
                .iter()
                .map(|p| format!("{},{}", n(p[0]), n(p[1])))
                .collect::<Vec<_>>()
                .join(" ");
            let _ = writeln!(
                self.body,
                "<polyline class=\"{CURVE_CLASS}\" points=\"{points}\" fill=\"none\"{} stroke-width=\"{}\" stroke-linecap=\"round\" stroke-linejoin=\"round\"/>",
                colour_attr("stroke", c.colour),
                n(c.width)
            );
            // An isolated point of the curve (a quadruple point that can be encircled) comes
            // as a line of (almost) no length: its round caps make a dot of the curve's width,
            // which a PDF viewer may draw as next to nothing (pdftoppm did). The field shader
            // draws it twice as wide (near a double zero, its distance estimate disc / |grad|
            // is half the distance), so a disc of that size goes over it, as in the PNG
            // (`tests/it/vector.rs` compares them square by square).
            if let Some(&first) = line.first() {
                let extent = line.iter().fold(0.0f32, |m, p| {
                    m.max((p[0] - first[0]).abs()).max((p[1] - first[1]).abs())
                });
                if extent < 0.5 {
                    let _ = writeln!(
                        self.body,
                        "<circle class=\"{POINT_CLASS}\" cx=\"{}\" cy=\"{}\" r=\"{}\"{}/>",
                        n(first[0]),
                        n(first[1]),
                        n(c.width),
                        colour_attr("fill", c.colour)
                    );
                }
            }
        }
        self.body.push_str("</g>\n");
    }

    /// Every primitive of `shapes`, in order; runs of joined segments of one colour and width
    /// become one polyline, primitives with one clip rectangle one group.
    pub fn shapes(&mut self, shapes: &ShapeList) {
        let mut open_clip: Option<Option<[f32; 4]>> = None;
        let mut line: Vec<[f32; 2]> = Vec::new();
        let mut line_style: Option<(f32, [f32; 4])> = None;
        for s in shapes.instances() {
            let clip = s.clip();
            if open_clip != Some(clip) {
                self.flush_line(&mut line, line_style);
                if matches!(open_clip, Some(Some(_))) {
                    self.body.push_str("</g>\n");
                }
                if let Some(rect) = clip {
                    let id = self.clip_id(rect);
                    let _ = writeln!(self.body, "<g clip-path=\"url(#clip{id})\">");
                }
                open_clip = Some(clip);
            }
            let (p0, p1, radius, _) = s.geometry();
            let paint = s.paint();
            let plain_line = s.kind() == ShapeKind::Segment
                && paint.stroke_width <= 0.0
                && (p0[0] - p1[0]).hypot(p0[1] - p1[1]) > 1e-3;
            if plain_line {
                let style = (radius, paint.fill.to_array());
                let joined = line_style == Some(style) && line.last() == Some(&p0);
                if !joined {
                    self.flush_line(&mut line, line_style);
                    line.push(p0);
                    line_style = Some(style);
                }
                line.push(p1);
                continue;
            }
            self.flush_line(&mut line, line_style);
            self.shape(s);
        }
        self.flush_line(&mut line, line_style);
        if matches!(open_clip, Some(Some(_))) {
            self.body.push_str("</g>\n");
        }
    }

    fn flush_line(&mut self, line: &mut Vec<[f32; 2]>, style: Option<(f32, [f32; 4])>) {
        if let (Some((radius, [r, g, b, a])), true) = (style, line.len() > 1) {
            let colour = Rgba { r, g, b, a };
            let (tag, points) = if line.len() == 2 {
                (
                    "line",
                    format!(
                        "x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"",
                        n(line[0][0]),
                        n(line[0][1]),
                        n(line[1][0]),
                        n(line[1][1])
                    ),
                )
            } else {
                let p = line
                    .iter()
                    .map(|p| format!("{},{}", n(p[0]), n(p[1])))
                    .collect::<Vec<_>>()
                    .join(" ");
                ("polyline", format!("points=\"{p}\" fill=\"none\""))
            };
            let _ = writeln!(
                self.body,
                "<{tag} {points}{} stroke-width=\"{}\" stroke-linecap=\"round\" stroke-linejoin=\"round\"/>",
                colour_attr("stroke", colour),
                n(2.0 * radius)
            );
        }
        line.clear();
    }

    /// One primitive with its fill and outline.
    fn shape(&mut self, s: &ShapeInstance) {
        let (p0, p1, radius, corner) = s.geometry();
        let paint = s.paint();
        let mut attrs = if paint.fill.a > 0.0 {
            colour_attr("fill", paint.fill)
        } else {
            " fill=\"none\"".to_string()
        };
        if paint.stroke_width > 0.0 && paint.stroke.a > 0.0 {
            attrs += &colour_attr("stroke", paint.stroke);
            let _ = write!(attrs, " stroke-width=\"{}\"", n(paint.stroke_width));
        }
        let element = match s.kind() {
            ShapeKind::Circle => format!(
                "<circle cx=\"{}\" cy=\"{}\" r=\"{}\"{attrs}/>",
                n(p0[0]),
                n(p0[1]),
                n(radius)
            ),
            ShapeKind::Box => {
                let r = radius.min(p1[0]).min(p1[1]).max(0.0);
                format!(
                    "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"{}{attrs}/>",
                    n(p0[0] - p1[0]),
                    n(p0[1] - p1[1]),
                    n(2.0 * p1[0]),
                    n(2.0 * p1[1]),
                    if r > 0.0 {
                        format!(" rx=\"{}\"", n(r))
                    } else {
                        String::new()
                    }
                )
            }
            ShapeKind::Bar => {
                let half = 0.5 * (p1[0] - p0[0]).hypot(p1[1] - p0[1]);
                let r = corner.min(half).min(radius).max(0.0);
                let angle = (p1[1] - p0[1]).atan2(p1[0] - p0[0]).to_degrees();
                format!(
                    "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"{} transform=\"translate({} {}) rotate({})\"{attrs}/>",
                    n(-half),
                    n(-radius),
                    n(2.0 * half),
                    n(2.0 * radius),
                    if r > 0.0 {
                        format!(" rx=\"{}\"", n(r))
                    } else {
                        String::new()
                    },
                    n(0.5 * (p0[0] + p1[0])),
                    n(0.5 * (p0[1] + p1[1])),
                    n(angle)
                )
            }
            ShapeKind::Segment => {
                let len = (p1[0] - p0[0]).hypot(p1[1] - p0[1]);
                if len <= 1e-3 {
                    format!(
                        "<circle cx=\"{}\" cy=\"{}\" r=\"{}\"{attrs}/>",
                        n(p0[0]),
                        n(p0[1]),
                        n(radius)
                    )
                } else {
                    // A stadium: the two long sides and a half circle round each end.
                    let d = [(p1[0] - p0[0]) / len, (p1[1] - p0[1]) / len];
                    let o = [-d[1] * radius, d[0] * radius];
                    let r = n(radius);
                    format!(
                        "<path d=\"M{} {}L{} {}A{r} {r} 0 0 0 {} {}L{} {}A{r} {r} 0 0 0 {} {}Z\"{attrs}/>",
                        n(p0[0] + o[0]),
                        n(p0[1] + o[1]),
                        n(p1[0] + o[0]),
                        n(p1[1] + o[1]),
                        n(p1[0] - o[0]),
                        n(p1[1] - o[1]),
                        n(p0[0] - o[0]),
                        n(p0[1] - o[1]),
                        n(p0[0] + o[0]),
                        n(p0[1] + o[1]),
                    )
                }
            }
        };
        self.body.push_str(&element);
        self.body.push('\n');
    }

    /// Every run of `text` as real text: one `<text>` per laid-out row, one `<tspan>` per run,
    /// each placed where the renderer put its pen. The renderer thickens its glyphs by
    /// [`EMBOLDEN`] of their size (towards the lower right); so does a stroke of that width here.
    pub fn text(&mut self, text: &TextList) {
        let runs = text.runs();
        let mut i = 0;
        while i < runs.len() {
            let row = runs[i].row;
            let _ = write!(
                self.body,
                "<text xml:space=\"preserve\" stroke-linejoin=\"round\">"
            );
            while i < runs.len() && runs[i].row == row {
                let run = &runs[i];
                let chars = text.run_text(run);
                if chars
                    .chars()
                    .any(|c| self.ubuntu.glyph_id(c).0 == 0 && self.hack.glyph_id(c).0 != 0)
                {
                    self.needs_hack = true;
                }
                // ab_glyph's pixel size is ascent - descent; SVG's font size is the em.
                let em = run.size * self.ubuntu.units_per_em().unwrap_or(1000.0)
                    / self.ubuntu.height_unscaled();
                let shift = 0.5 * EMBOLDEN * run.size;
                let _ = write!(
                    self.body,
                    "<tspan x=\"{}\" y=\"{}\" font-size=\"{}\"{}{} stroke-width=\"{}\">{}</tspan>",
                    n(run.origin[0] + shift),
                    n(run.origin[1] + shift),
                    n(em),
                    colour_attr("fill", run.colour),
                    colour_attr("stroke", run.colour),
                    n(2.0 * shift),
                    escape(chars)
                );
                i += 1;
            }
            self.body.push_str("</text>\n");
        }
    }

    /// The finished document, with the fonts embedded if `embed_fonts` (as `@font-face` data:
    /// browsers use them; usvg, and so the PDF, takes them from its font database instead).
    pub fn finish(self, embed_fonts: bool) -> String {
        let mut out = String::with_capacity(self.body.len() + self.defs.len() + 600_000);
        let _ = writeln!(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
        let _ = writeln!(
            out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" version=\"1.1\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"{FONT_FAMILIES}\" font-weight=\"300\">",
            w = self.width,
            h = self.height
        );
        let _ = writeln!(out, "<title>rprpr figure</title>\n<defs>");
        if embed_fonts {
            self.embed_fonts(&mut out);
        }
        out.push_str(&self.defs);
        out.push_str("</defs>\n");
        out.push_str(&self.body);
        out.push_str("</svg>\n");
        out
    }

    /// The `<style>` with the fonts as `@font-face` rules (Hack only if some text needs it).
    fn embed_fonts(&self, out: &mut String) {
        out.push_str("<style>\n");
        let b64 = base64::engine::general_purpose::STANDARD;
        let _ = writeln!(
            out,
            "@font-face {{ font-family: 'Ubuntu'; font-weight: 300; src: url(data:font/ttf;base64,{}) format('truetype'); }}",
            b64.encode(epaint_default_fonts::UBUNTU_LIGHT)
        );
        if self.needs_hack {
            let _ = writeln!(
                out,
                "@font-face {{ font-family: 'Hack'; src: url(data:font/ttf;base64,{}) format('truetype'); }}",
                b64.encode(epaint_default_fonts::HACK_REGULAR)
            );
        }
        out.push_str("</style>\n");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_and_colours_are_written_compactly() {
        assert_eq!(n(1.0), "1");
        assert_eq!(n(1.255), "1.25");
        assert_eq!(n(-0.001), "0");
        assert_eq!(hex(Rgba::from_srgb8([0x12, 0xab, 0xff])), "#12abff");
        assert_eq!(escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
    }
}
