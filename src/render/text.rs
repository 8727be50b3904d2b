//! Text: a glyph atlas filled with ab_glyph and drawn as textured quads (`shaders/text.wgsl`).
//!
//! A glyph is rasterised once per pixel size, the first time it is used, into a fixed R8
//! atlas texture (the upload is a `write_texture` of that glyph's rectangle only). Quads are
//! placed on whole pixels and read the atlas texel for texel, so text is crisp at any scale
//! (sizes are given in pixels; the caller multiplies by pixels-per-point). The font is egui's
//! default proportional font (Ubuntu Light, from `epaint_default_fonts`), so the window's UI
//! and these labels match.

use std::collections::HashMap;

use ab_glyph::{Font, FontArc, GlyphId, PxScale, ScaleFont, point};

use super::error::RenderError;
use super::layout::Rect;
use super::palette::Rgba;

mod gpu;

pub use gpu::{TextLayer, TextPipeline};

/// Side of the square atlas texture, in texels.
const ATLAS_SIDE: u32 = 2048;

/// Horizontal placement of a text relative to its anchor point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HAlign {
    /// The text starts at the anchor.
    Left,
    /// The text is centred on the anchor.
    Center,
    /// The text ends at the anchor.
    Right,
}

/// Vertical placement of a text relative to its anchor point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VAlign {
    /// The anchor is at the top of the capitals.
    Top,
    /// The anchor is half-way up the capitals.
    Center,
    /// The anchor is on the baseline.
    Baseline,
}

/// A run of text with one style; [`TextList::rich`] lays out several in a row.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Span<'a> {
    /// The characters.
    pub text: &'a str,
    /// Whether this run is a subscript (smaller, lowered), as in `l1`'s `1`.
    pub subscript: bool,
}

impl<'a> Span<'a> {
    /// Normal text.
    pub fn normal(text: &'a str) -> Self {
        Span {
            text,
            subscript: false,
        }
    }

    /// A subscript.
    pub fn sub(text: &'a str) -> Self {
        Span {
            text,
            subscript: true,
        }
    }
}

/// Subscripts are this fraction of the size, lowered by `SUB_DROP` of the size.
const SUB_SCALE: f32 = 0.7;
const SUB_DROP: f32 = 0.22;
/// Height of capitals as a fraction of the pixel size (Ubuntu: 693/1000 em; the pixel size
/// ab_glyph uses is ascent - descent, about 1.1 em, so about 0.63 of it).
pub const CAP_HEIGHT: f32 = 0.63;

/// Strokes are thickened by this fraction of the pixel size (0.5 px at 17 px).
pub const EMBOLDEN: f32 = 0.03;

/// Where a rasterised glyph sits in the atlas.
#[derive(Clone, Copy, Debug, PartialEq)]
struct AtlasGlyph {
    /// Top-left texel in the atlas.
    uv: [u32; 2],
    /// Size in texels (0 for blank glyphs such as spaces).
    size: [u32; 2],
    /// Offset of the bitmap's top-left corner from the pen position on the baseline.
    offset: [i32; 2],
}

/// A glyph rectangle waiting to be written into the atlas texture.
#[derive(Debug)]
struct Upload {
    origin: [u32; 2],
    size: [u32; 2],
    coverage: Vec<u8>,
}

/// The font and the CPU side of the atlas: which glyph at which size is where, plus the
/// rectangles not yet uploaded.
#[derive(Debug)]
pub struct Glyphs {
    /// Ubuntu Light first; for characters it lacks (arrows, many symbols), Hack.
    fonts: Vec<FontArc>,
    /// Keyed by font index, glyph and size in quarter pixels.
    map: HashMap<(usize, GlyphId, u32), AtlasGlyph>,
    /// Shelf packer: current shelf's left cursor, top and height.
    cursor: [u32; 2],
    shelf_height: u32,
    pending: Vec<Upload>,
    /// Whether a glyph did not fit (it is then drawn as nothing).
    overflowed: bool,
}

impl Glyphs {
    /// Loads egui's default proportional font and its fallbacks.
    pub fn new() -> Result<Self, RenderError> {
        let fonts = [
            epaint_default_fonts::UBUNTU_LIGHT,
            epaint_default_fonts::HACK_REGULAR,
        ]
        .into_iter()
        .map(|bytes| FontArc::try_from_slice(bytes).map_err(|e| RenderError::Font(e.to_string())))
        .collect::<Result<Vec<_>, _>>()?;
        Ok(Glyphs {
            fonts,
            map: HashMap::new(),
            cursor: [1, 1],
            shelf_height: 0,
            pending: Vec::new(),
            overflowed: false,
        })
    }

    /// Whether some glyph did not fit into the atlas (it was skipped).
    pub fn overflowed(&self) -> bool {
        self.overflowed
    }

    /// Empties the atlas: every glyph is rasterised again when next used (the texture's old
    /// texels are overwritten as the new glyphs are uploaded).
    pub fn clear(&mut self) {
        self.map.clear();
        self.cursor = [1, 1];
        self.shelf_height = 0;
        self.pending.clear();
        self.overflowed = false;
    }

    /// How many glyphs (font, glyph, size) the atlas holds.
    pub fn len(&self) -> usize {
        self.map.len()
    }

    /// Whether the atlas holds no glyph.
    pub fn is_empty(&self) -> bool {
        self.map.is_empty()
    }

    /// The font that has `c` (the first of [`Glyphs::fonts`] that does, else the first) and
    /// its glyph there.
    fn resolve(&self, c: char) -> (usize, GlyphId) {
        self.fonts
            .iter()
            .enumerate()
            .map(|(i, f)| (i, f.glyph_id(c)))
            .find(|(_, id)| id.0 != 0)
            .unwrap_or((0, self.fonts[0].glyph_id(c)))
    }

    /// Whether some font has a glyph for `c` (otherwise it is drawn as the "missing" box).
    pub fn has_glyph(&self, c: char) -> bool {
        self.fonts.iter().any(|f| f.glyph_id(c).0 != 0)
    }

    /// Lays `text` out at `size` pixels: for each character its font, glyph and the pen's
    /// offset from the start; and the total width. Kerning applies within one font.
    fn layout(&self, text: &str, size: f32) -> (Vec<(usize, GlyphId, f32)>, f32) {
        let scale = PxScale::from(size);
        let mut pen = 0.0;
        let mut previous: Option<(usize, GlyphId)> = None;
        let mut placed = Vec::with_capacity(text.len());
        for c in text.chars() {
            let (font, id) = self.resolve(c);
            let scaled = self.fonts[font].as_scaled(scale);
            if let Some((pf, pid)) = previous
                && pf == font
            {
                pen += scaled.kern(pid, id);
            }
            placed.push((font, id, pen));
            pen += scaled.h_advance(id);
            previous = Some((font, id));
        }
        (placed, pen)
    }

    /// Width in pixels of `text` at `size` pixels.
    pub fn width(&self, text: &str, size: f32) -> f32 {
        self.layout(text, size).1
    }

    /// Width in pixels of a row of spans whose normal text is `size` pixels.
    pub fn rich_width(&self, spans: &[Span<'_>], size: f32) -> f32 {
        spans
            .iter()
            .map(|s| self.width(s.text, span_size(s, size)))
            .sum()
    }

    /// The atlas entry of glyph `id` at `size` pixels, rasterising it on first use.
    fn glyph(&mut self, font: usize, id: GlyphId, size: f32) -> Option<AtlasGlyph> {
        // Sizes are keyed in quarter pixels; the glyph is rasterised at the keyed size.
        let key = (font, id, (size * 4.0).round() as u32);
        if let Some(g) = self.map.get(&key) {
            return Some(*g);
        }
        let px = key.2 as f32 / 4.0;
        let scale = PxScale::from(px);
        // Synthetic bold: the outline is rasterised at four sub-pixel offsets (right and down by
        // `EMBOLDEN` of the size) and the coverages combined by maximum, which thickens every
        // stroke by that much. Ubuntu Light is egui's font but too thin for a projector.
        let shift = EMBOLDEN * px;
        let outlines: Vec<_> = [(0.0, 0.0), (shift, 0.0), (0.0, shift), (shift, shift)]
            .iter()
            .filter_map(|&(dx, dy)| {
                self.fonts[font].outline_glyph(id.with_scale_and_position(scale, point(dx, dy)))
            })
            .collect();
        let entry = if outlines.is_empty() {
            AtlasGlyph {
                uv: [0, 0],
                size: [0, 0],
                offset: [0, 0],
            }
        } else {
            // The union of the pixel bounds (whole pixels) of the four rasterisations.
            let (mut x0, mut y0, mut x1, mut y1) = (i32::MAX, i32::MAX, i32::MIN, i32::MIN);
            for o in &outlines {
                let b = o.px_bounds();
                x0 = x0.min(b.min.x as i32);
                y0 = y0.min(b.min.y as i32);
                x1 = x1.max(b.max.x as i32);
                y1 = y1.max(b.max.y as i32);
            }
            let (w, h) = ((x1 - x0) as u32, (y1 - y0) as u32);
            let uv = self.allocate(w, h)?;
            let mut coverage = vec![0u8; (w * h) as usize];
            for o in &outlines {
                let b = o.px_bounds();
                let (ox, oy) = ((b.min.x as i32 - x0) as u32, (b.min.y as i32 - y0) as u32);
                o.draw(|x, y, c| {
                    let (x, y) = (x + ox, y + oy);
                    if x < w && y < h {
                        let v = (c.clamp(0.0, 1.0) * 255.0).round() as u8;
                        let cell = &mut coverage[(y * w + x) as usize];
                        *cell = (*cell).max(v);
                    }
                });
            }
            self.pending.push(Upload {
                origin: uv,
                size: [w, h],
                coverage,
            });
            AtlasGlyph {
                uv,
                size: [w, h],
                offset: [x0, y0],
            }
        };
        self.map.insert(key, entry);
        Some(entry)
    }

    /// Finds room for a `w` x `h` bitmap (with one texel of padding), shelf by shelf.
    fn allocate(&mut self, w: u32, h: u32) -> Option<[u32; 2]> {
        if w + 2 > ATLAS_SIDE || h + 2 > ATLAS_SIDE {
            self.overflowed = true;
            return None;
        }
        if self.cursor[0] + w + 1 > ATLAS_SIDE {
            self.cursor = [1, self.cursor[1] + self.shelf_height + 1];
            self.shelf_height = 0;
        }
        if self.cursor[1] + h + 1 > ATLAS_SIDE {
            self.overflowed = true;
            return None;
        }
        let at = self.cursor;
        self.cursor[0] += w + 1;
        self.shelf_height = self.shelf_height.max(h);
        Some(at)
    }
}

/// The height of a row of spans whose normal text is `size` pixels, from the top of its
/// capitals to its lowest baseline (a subscript's, lowered): the height of the box
/// [`TextList::row_boxes`] gives it.
pub fn row_height(spans: &[Span<'_>], size: f32) -> f32 {
    let drop = if spans.iter().any(|s| s.subscript) {
        (SUB_DROP * size).round()
    } else {
        0.0
    };
    CAP_HEIGHT * size + drop
}

fn span_size(span: &Span<'_>, size: f32) -> f32 {
    if span.subscript {
        (size * SUB_SCALE).round()
    } else {
        size
    }
}

/// One glyph quad as the shader reads it (48 bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct GlyphInstance {
    pos: [f32; 2],
    size: [f32; 2],
    uv: [f32; 2],
    exponent: f32,
    pad: f32,
    colour: [f32; 4],
}

/// One laid-out run of text as a vector figure writes it (`render::vector`): its characters
/// (a range of [`TextList::chars`]), where its pen starts on the baseline, its size and colour.
/// The glyph quads are the GPU's picture of the same run.
#[derive(Clone, Debug, PartialEq)]
pub struct TextRun {
    /// Byte range of the characters in [`TextList::chars`].
    pub chars: std::ops::Range<usize>,
    /// Pen position at the run's start, on its baseline, in target pixels.
    pub origin: [f32; 2],
    /// Pixel size (ab_glyph's scale: ascent - descent).
    pub size: f32,
    /// Colour (linear, straight alpha).
    pub colour: Rgba,
    /// Whether the run is a subscript of the runs before it in the same row.
    pub subscript: bool,
    /// Runs laid out by one call ([`TextList::rich`]) share this number.
    pub row: u32,
}

/// Glyph quads collected on the CPU for one layer, and the runs they came from.
#[derive(Clone, Debug, Default)]
pub struct TextList {
    instances: Vec<GlyphInstance>,
    runs: Vec<TextRun>,
    /// The characters of every run, one after another (one buffer: no allocation per run).
    chars: String,
    rows: u32,
}

impl TextList {
    /// An empty list.
    pub fn new() -> Self {
        TextList::default()
    }

    /// Removes every glyph, keeping the allocation.
    pub fn clear(&mut self) {
        self.instances.clear();
        self.runs.clear();
        self.chars.clear();
        self.rows = 0;
    }

    /// The collected glyph quads.
    pub fn instances(&self) -> &[GlyphInstance] {
        &self.instances
    }

    /// The laid-out runs, in drawing order.
    pub fn runs(&self) -> &[TextRun] {
        &self.runs
    }

    /// The characters of `run`.
    pub fn run_text(&self, run: &TextRun) -> &str {
        self.chars.get(run.chars.clone()).unwrap_or("")
    }

    /// The box of each laid-out row ([`TextList::rich`] call) in target pixels, in drawing
    /// order, with the row's characters: across from the first pen position to the last run's
    /// end, down from the top of the capitals to the baseline (a subscript's lowered baseline
    /// included). What a reader of the drawing sees as one label.
    pub fn row_boxes(&self, glyphs: &Glyphs) -> Vec<(Rect, String)> {
        let mut out: Vec<(u32, [f32; 4], String)> = Vec::new();
        for run in &self.runs {
            let text = self.run_text(run);
            let [x, y] = run.origin;
            let edges = [
                x,
                y - CAP_HEIGHT * run.size,
                x + glyphs.width(text, run.size),
                y,
            ];
            match out.last_mut() {
                Some((row, e, s)) if *row == run.row => {
                    *e = [
                        e[0].min(edges[0]),
                        e[1].min(edges[1]),
                        e[2].max(edges[2]),
                        e[3].max(edges[3]),
                    ];
                    s.push_str(text);
                }
                _ => out.push((run.row, edges, text.to_string())),
            }
        }
        out.into_iter()
            .filter(|(_, _, s)| !s.trim().is_empty())
            .map(|(_, e, s)| (Rect::new(e[0], e[1], e[2] - e[0], e[3] - e[1]), s))
            .collect()
    }

    /// Lays out `text` at `size` pixels, anchored at `anchor` as `h` and `v` say.
    #[allow(clippy::too_many_arguments)]
    pub fn text(
        &mut self,
        glyphs: &mut Glyphs,
        text: &str,
        anchor: [f32; 2],
        size: f32,
        colour: Rgba,
        h: HAlign,
        v: VAlign,
    ) {
        self.rich(glyphs, &[Span::normal(text)], anchor, size, colour, h, v);
    }

    /// Lays out a row of spans (normal text and subscripts) like [`Self::text`]; returns the
    /// laid-out width in pixels.
    #[allow(clippy::too_many_arguments)]
    pub fn rich(
        &mut self,
        glyphs: &mut Glyphs,
        spans: &[Span<'_>],
        anchor: [f32; 2],
        size: f32,
        colour: Rgba,
        h: HAlign,
        v: VAlign,
    ) -> f32 {
        let size = size.max(1.0);
        let width = glyphs.rich_width(spans, size);
        let x0 = match h {
            HAlign::Left => anchor[0],
            HAlign::Center => anchor[0] - 0.5 * width,
            HAlign::Right => anchor[0] - width,
        };
        let baseline = match v {
            VAlign::Top => anchor[1] + CAP_HEIGHT * size,
            VAlign::Center => anchor[1] + 0.5 * CAP_HEIGHT * size,
            VAlign::Baseline => anchor[1],
        };
        // Light text on a dark ground keeps its weight; dark text on light is thickened.
        let luminance = 0.2126 * colour.r + 0.7152 * colour.g + 0.0722 * colour.b;
        let exponent = if luminance < 0.18 { 0.8 } else { 1.0 };
        let mut pen = x0;
        for span in spans {
            let s = span_size(span, size);
            let base = if span.subscript {
                baseline + (SUB_DROP * size).round()
            } else {
                baseline
            };
            let (placed, span_width) = glyphs.layout(span.text, s);
            let start = self.chars.len();
            self.chars.push_str(span.text);
            self.runs.push(TextRun {
                chars: start..self.chars.len(),
                origin: [pen, base],
                size: s,
                colour,
                subscript: span.subscript,
                row: self.rows,
            });
            for (font, id, x) in placed {
                let at = pen + x;
                if let Some(g) = glyphs.glyph(font, id, s)
                    && g.size[0] > 0
                {
                    self.instances.push(GlyphInstance {
                        pos: [
                            at.round() + g.offset[0] as f32,
                            base.round() + g.offset[1] as f32,
                        ],
                        size: [g.size[0] as f32, g.size[1] as f32],
                        uv: [g.uv[0] as f32, g.uv[1] as f32],
                        exponent,
                        pad: 0.0,
                        colour: colour.to_array(),
                    });
                }
            }
            pen += span_width;
        }
        self.rows += 1;
        width
    }
}

#[cfg(test)]
mod tests {
    use super::gpu::GLYPH_ATTRIBUTES;
    use super::*;

    #[test]
    fn glyph_instance_is_48_bytes_and_attributes_match_fields() {
        assert_eq!(std::mem::size_of::<GlyphInstance>(), 48);
        let offsets: Vec<u64> = GLYPH_ATTRIBUTES.iter().map(|a| a.offset).collect();
        assert_eq!(offsets, [0, 8, 16, 24, 32]);
    }

    #[test]
    fn characters_the_main_font_lacks_come_from_the_fallback() {
        let g = Glyphs::new().unwrap();
        // Ubuntu Light has Greek and subscripts; the arrow comes from Hack.
        assert_eq!(g.resolve('λ').0, 0);
        assert_eq!(g.resolve('₀').0, 0);
        assert_eq!(g.resolve('→').0, 1);
        assert!(g.has_glyph('→'));
        assert!(g.width("→", 20.0) > 5.0);
        // Kerning and advances within one font are unchanged by the fallback.
        assert_eq!(g.width("AV", 20.0), g.layout("AV", 20.0).1);
    }

    #[test]
    fn glyphs_are_rasterised_once_per_size() {
        let mut glyphs = Glyphs::new().unwrap();
        let mut list = TextList::new();
        let white = Rgba::from_srgb8([255, 255, 255]);
        for _ in 0..3 {
            list.text(
                &mut glyphs,
                "l2 = 0.5",
                [10.0, 10.0],
                17.0,
                white,
                HAlign::Left,
                VAlign::Top,
            );
        }
        // "l2 = 0.5": l, 2, =, 0, ., 5 have ink (spaces do not): 6 bitmaps.
        assert_eq!(glyphs.pending.len(), 6);
        assert_eq!(list.instances().len(), 18);
        // Quads sit on whole pixels.
        assert!(
            list.instances()
                .iter()
                .all(|g| g.pos[0].fract() == 0.0 && g.pos[1].fract() == 0.0)
        );
    }

    #[test]
    fn width_grows_with_size_and_length() {
        let glyphs = Glyphs::new().unwrap();
        assert!(glyphs.width("0.5", 34.0) > 1.9 * glyphs.width("0.5", 17.0));
        assert!(glyphs.width("0.55", 17.0) > glyphs.width("0.5", 17.0));
    }
}
