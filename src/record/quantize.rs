//! Reduction of a frame's pixels to at most 255 colours for GIF, keeping flat areas exact.
//!
//! The pictures are mostly flat colours (backgrounds, the joint field, panel fills, lines) with
//! anti-aliased edges and a few shaded spheres. A generic quantizer moves every cluster's
//! colour to its mean, so a flat field would be drawn in a slightly wrong colour, and a
//! ditherer would then sprinkle noise over it. Instead:
//! 1. with at most 255 distinct colours the frame is stored exactly;
//! 2. otherwise the most frequent colours, each covering a noticeable share of the pixels, keep
//!    exact palette entries, and only the remaining pixels (edges, shading) are quantized, by
//!    `quantette`'s Wu method in Oklab, into the remaining entries. No dithering: what is left
//!    is small and varied, where dithering only adds noise.

use quantette::deps::palette::Srgb;
use quantette::{ImageRef, PaletteSize, Pipeline};
use rustc_hash::FxHashMap as HashMap;

/// The palette entries a frame may use (index 255 is kept for "unchanged", transparency).
pub const MAX_COLOURS: usize = 255;

/// The most exact entries kept before quantizing the rest.
const MAX_EXACT: usize = 96;

/// A colour keeps an exact entry when it covers at least this share of the pixels.
const EXACT_SHARE: f64 = 0.0005;

/// Indexed pixels: a palette of at most [`MAX_COLOURS`] RGB colours and one index per pixel.
#[derive(Debug, Clone, PartialEq)]
pub struct Indexed {
    /// RGB triples.
    pub palette: Vec<[u8; 3]>,
    /// One palette index per input pixel.
    pub indices: Vec<u8>,
}

fn key(c: [u8; 3]) -> u32 {
    (c[0] as u32) << 16 | (c[1] as u32) << 8 | c[2] as u32
}

/// Reduces `pixels` to at most [`MAX_COLOURS`] colours, deterministically.
pub fn indexed(pixels: &[[u8; 3]]) -> Indexed {
    let mut counts: HashMap<u32, u32> = HashMap::default();
    for &p in pixels {
        *counts.entry(key(p)).or_insert(0) += 1;
    }
    // Most frequent first; ties by colour, so the result never depends on hashing order.
    let mut by_count: Vec<(u32, u32)> = counts.into_iter().collect();
    by_count.sort_unstable_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
    let colour = |k: u32| [(k >> 16) as u8, (k >> 8) as u8, k as u8];

    if by_count.len() <= MAX_COLOURS {
        let index: HashMap<u32, u8> = by_count
            .iter()
            .enumerate()
            .map(|(i, &(k, _))| (k, i as u8))
            .collect();
        return Indexed {
            palette: by_count.iter().map(|&(k, _)| colour(k)).collect(),
            indices: pixels.iter().map(|&p| index[&key(p)]).collect(),
        };
    }

    let threshold = (pixels.len() as f64 * EXACT_SHARE).max(1.0) as u32;
    let exact: Vec<u32> = by_count
        .iter()
        .take(MAX_EXACT)
        .take_while(|&&(_, n)| n >= threshold)
        .map(|&(k, _)| k)
        .collect();
    let exact_index: HashMap<u32, u8> = exact
        .iter()
        .enumerate()
        .map(|(i, &k)| (k, i as u8))
        .collect();
    let rest: Vec<Srgb<u8>> = pixels
        .iter()
        .filter(|&&p| !exact_index.contains_key(&key(p)))
        .map(|&[r, g, b]| Srgb::new(r, g, b))
        .collect();

    let mut palette: Vec<[u8; 3]> = exact.iter().map(|&k| colour(k)).collect();
    let slots = (MAX_COLOURS - palette.len()).max(1);
    let mut rest_indices = Vec::new();
    if let Ok(image) = ImageRef::new(rest.len() as u32, 1, rest.as_slice()) {
        let quantized = Pipeline::new()
            .palette_size(PaletteSize::from_usize_clamped(slots))
            .ditherer(None)
            .input_image(image)
            .output_srgb8_indexed_image();
        let offset = palette.len();
        palette.extend(quantized.palette().iter().map(|c| [c.red, c.green, c.blue]));
        rest_indices = quantized
            .indices()
            .iter()
            .map(|&i| (i as usize + offset).min(MAX_COLOURS - 1) as u8)
            .collect();
    }
    let mut rest_iter = rest_indices.into_iter();
    let indices = pixels
        .iter()
        .map(|&p| match exact_index.get(&key(p)) {
            Some(&i) => i,
            None => rest_iter.next().unwrap_or(0),
        })
        .collect();
    Indexed { palette, indices }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn few_colours_are_exact() {
        let pixels: Vec<[u8; 3]> = (0..1000).map(|i| [(i % 7) as u8 * 30, 5, 9]).collect();
        let q = indexed(&pixels);
        assert_eq!(q.palette.len(), 7);
        for (p, &i) in pixels.iter().zip(&q.indices) {
            assert_eq!(q.palette[i as usize], *p);
        }
    }

    #[test]
    fn flat_areas_stay_exact_among_many_colours() {
        // A large flat colour plus a smooth ramp of 4096 distinct colours.
        let flat = [58u8, 123, 213];
        let mut pixels = vec![flat; 200_000];
        for i in 0..4096u32 {
            pixels.push([(i % 256) as u8, (i / 16) as u8, 40]);
        }
        let q = indexed(&pixels);
        assert!(q.palette.len() <= MAX_COLOURS);
        assert!(
            q.indices[..200_000]
                .iter()
                .all(|&i| q.palette[i as usize] == flat)
        );
        // The ramp is approximated: mean error a few levels per channel.
        let error: f64 = pixels[200_000..]
            .iter()
            .zip(&q.indices[200_000..])
            .map(|(p, &i)| {
                let c = q.palette[i as usize];
                (0..3)
                    .map(|k| (p[k] as f64 - c[k] as f64).abs())
                    .sum::<f64>()
            })
            .sum::<f64>()
            / 4096.0;
        assert!(error < 24.0, "mean error {error}");
    }
}
