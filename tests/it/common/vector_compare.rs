//! Whether a vector figure, rasterised (resvg for SVG, `pdftoppm` for PDF), looks like the PNG
//! of the same request: the pixel checks of `tests/it/vector.rs` and `tests/it/vector_markers.rs`.
//!
//! Two measures over the whole picture (mean FLIP error, and the share of plainly different
//! pixels) allow for the small differences along every edge and glyph (the PNG's glyphs are
//! hinted to whole pixels, a little heavier, and its shapes blended in linear light; the
//! rasterised SVG's are not). They cannot see one missing marker or label: all six solution
//! discs of the y plane gone moved them by less than the tolerance. So a third, local measure,
//! square by square (`WINDOW` pixels a side): how much the two pictures differ there, both
//! blurred a little (which washes out a sub-pixel shift of an edge), as a share of the detail
//! (the difference from a wide blur: markers, glyphs, lines) the busier of the two has there.
//! A glyph a little heavier in one picture differs by a part of its detail (at most 0.61 in
//! the figures tested); a marker or a label missing from one differs by about all of it (0.88
//! and more). `tests/it/vector_markers.rs` shows that removing any one marker or text fails it.
#![allow(dead_code)]

/// A vector figure looks like the PNG of the same request: mean FLIP error at most this...
pub const MAX_MEAN: f32 = 0.07;
/// ...at most this fraction of the pixels plainly different (FLIP error above 0.5; a missing
/// curve is far more)...
pub const MAX_BAD: f64 = 0.012;
/// ...and nowhere a square of this many pixels a side...
pub const WINDOW: usize = 12;
/// ...whose blurred pictures differ by more than this share of the detail there...
pub const MAX_LOCAL: f32 = 0.75;
/// ...where they differ by at least this much on average (0 to 1; below it, nothing shows).
const MIN_LOCAL_DIFFERENCE: f32 = 0.04;
/// The slight blur's radius, pixels (a box of 2 r + 1 a side, applied twice)...
const BLUR: usize = 2;
/// ...and the wide blur's, whose difference from the picture is its detail (applied three
/// times).
const WIDE_BLUR: usize = 4;
/// Detail below this (0 to 1) counts as this, so that a flat square's noise is no share.
const MIN_DETAIL: f32 = 0.02;

/// How alike two pictures are.
#[derive(Clone, Copy, Debug)]
pub struct Likeness {
    /// Mean FLIP error.
    pub mean: f32,
    /// Share of the pixels with a FLIP error above 0.5.
    pub bad: f64,
    /// The largest difference of the slightly blurred luminances over a `WINDOW`-pixel
    /// square, as a share of the detail there (squares that differ by less than
    /// `MIN_LOCAL_DIFFERENCE` aside)...
    pub local: f32,
    /// ...and that square's top-left corner.
    pub at: [usize; 2],
}

impl Likeness {
    /// Measures two RGBA8 pictures of `width` x `height`.
    pub fn of(width: u32, height: u32, a: &[u8], b: &[u8]) -> Likeness {
        assert_eq!(a.len(), b.len(), "pictures of different sizes");
        let (a3, b3) = (rgb(a), rgb(b));
        let error = nv_flip::flip(
            nv_flip::FlipImageRgb8::with_data(width, height, &a3),
            nv_flip::FlipImageRgb8::with_data(width, height, &b3),
            nv_flip::DEFAULT_PIXELS_PER_DEGREE,
        );
        let v = error.to_vec();
        let mean = v.iter().sum::<f32>() / v.len() as f32;
        let bad = v.iter().filter(|e| **e > 0.5).count() as f64 / v.len() as f64;
        let (w, h) = (width as usize, height as usize);
        // Each picture's detail: slightly blurred, less its wide blur (signed).
        let detail = |y: &[f32]| -> Vec<f32> {
            let near = blurred(y, w, h, BLUR, 2);
            let wide = blurred(y, w, h, WIDE_BLUR, 3);
            near.iter().zip(&wide).map(|(v, b)| v - b).collect()
        };
        let (da, db) = (detail(&luminance(a)), detail(&luminance(b)));
        let diff: Vec<f32> = da.iter().zip(&db).map(|(x, y)| (x - y).abs()).collect();
        let magnitude = |d: &[f32]| d.iter().map(|v| v.abs()).collect::<Vec<f32>>();
        let (da, db) = (
            window_means(&magnitude(&da), w, h, WINDOW),
            window_means(&magnitude(&db), w, h, WINDOW),
        );
        let (mut local, mut at) = (0.0f32, [0, 0]);
        for (i, d) in window_means(&diff, w, h, WINDOW).iter().enumerate() {
            if *d >= MIN_LOCAL_DIFFERENCE {
                let share = d / da[i].max(db[i]).max(MIN_DETAIL);
                if share > local {
                    (local, at) = (share, [i % w, i / w]);
                }
            }
        }
        Likeness {
            mean,
            bad,
            local,
            at,
        }
    }

    /// Whether every measure is within its tolerance; if not, which is not.
    pub fn verdict(&self) -> Result<(), String> {
        let mut wrong = Vec::new();
        if self.mean > MAX_MEAN {
            wrong.push(format!("mean FLIP error {:.4} (max {MAX_MEAN})", self.mean));
        }
        if self.bad > MAX_BAD {
            wrong.push(format!(
                "{:.3} % of the pixels plainly different (max {:.3} %)",
                100.0 * self.bad,
                100.0 * MAX_BAD
            ));
        }
        if self.local > MAX_LOCAL {
            wrong.push(format!(
                "the {WINDOW} x {WINDOW} square at {:?} differs by {:.2} of its detail (max \
                 {MAX_LOCAL}): something drawn in one picture is missing from the other",
                self.at, self.local
            ));
        }
        if wrong.is_empty() {
            Ok(())
        } else {
            Err(wrong.join("; "))
        }
    }
}

fn rgb(rgba: &[u8]) -> Vec<u8> {
    rgba.chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect()
}

/// Rec. 709 luma of the sRGB bytes, 0 to 1 (the figures are opaque).
fn luminance(rgba: &[u8]) -> Vec<f32> {
    rgba.chunks_exact(4)
        .map(|p| (0.2126 * p[0] as f32 + 0.7152 * p[1] as f32 + 0.0722 * p[2] as f32) / 255.0)
        .collect()
}

/// A box blur of radius `r`, `passes` times (close to a Gaussian), clamped at the edges.
fn blurred(v: &[f32], w: usize, h: usize, r: usize, passes: usize) -> Vec<f32> {
    let mut out = v.to_vec();
    for _ in 0..passes {
        out = box_pass(&out, w, h, r, true);
        out = box_pass(&out, w, h, r, false);
    }
    out
}

/// One box blur of radius `r` along the rows or the columns.
fn box_pass(v: &[f32], w: usize, h: usize, r: usize, along_rows: bool) -> Vec<f32> {
    let mut out = vec![0.0; v.len()];
    for y in 0..h {
        for x in 0..w {
            let (mut sum, mut n) = (0.0, 0.0);
            for d in 0..=2 * r {
                let (u, t) = if along_rows {
                    ((x + d).checked_sub(r), Some(y))
                } else {
                    (Some(x), (y + d).checked_sub(r))
                };
                if let (Some(u), Some(t)) = (u, t)
                    && u < w
                    && t < h
                {
                    sum += v[t * w + u];
                    n += 1.0;
                }
            }
            out[y * w + x] = sum / n;
        }
    }
    out
}

/// The mean of `v` over the `k` x `k` square whose top-left corner is each pixel (0 where the
/// square would leave the picture), from a summed-area table.
fn window_means(v: &[f32], w: usize, h: usize, k: usize) -> Vec<f32> {
    let mut s = vec![0.0f64; (w + 1) * (h + 1)];
    for y in 0..h {
        for x in 0..w {
            s[(y + 1) * (w + 1) + x + 1] =
                f64::from(v[y * w + x]) + s[y * (w + 1) + x + 1] + s[(y + 1) * (w + 1) + x]
                    - s[y * (w + 1) + x];
        }
    }
    let mut out = vec![0.0f32; w * h];
    for y in 0..=h.saturating_sub(k) {
        for x in 0..=w.saturating_sub(k) {
            let (x1, y1) = (x + k, y + k);
            let sum = s[y1 * (w + 1) + x1] - s[y * (w + 1) + x1] - s[y1 * (w + 1) + x]
                + s[y * (w + 1) + x];
            out[y * w + x] = (sum / (k * k) as f64) as f32;
        }
    }
    out
}
