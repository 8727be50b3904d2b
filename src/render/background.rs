//! [`Background`]: the frame's background colour as a texture of the target's size, copied
//! into the target at the start of each frame instead of clearing it.
//!
//! On a CPU rasteriser (lavapipe) a clear is a fill of every tile, row by row: at 1920x1080
//! about 3 ms, most of what a clear-only frame costs. A texture-to-texture copy of an image
//! filled once is a plain memory copy, and submitted before the frame is prepared it runs on
//! the driver's queue thread while the CPU builds the frame. On a GPU both cost microseconds.
//! The pixels are the clear's: the image was filled by a clear to the same colour, in the same
//! format.
//!
//! Most of a frame is then overwritten by copies of the views' cached images, so only the rest
//! needs the background: [`Background::fill`] copies it outside the rectangles the caches are
//! expected to cover (the last frame's), and [`Background::restore`] fills those too when this
//! frame's turned out different. Every pixel is written each frame either way; nothing is kept
//! from an earlier one.

/// A texture filled with one colour, remade when the size, format or colour changes.
#[derive(Debug, Default)]
pub struct Background {
    image: Option<(wgpu::Texture, wgpu::Color)>,
}

impl Background {
    /// No image yet.
    pub fn new() -> Self {
        Background::default()
    }

    /// Submits a copy of `colour` over `target` (which must allow `COPY_DST`) outside the
    /// rectangles `covered`, at once: queued work runs in submission order, so it lands before
    /// anything submitted after it.
    pub fn fill(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        target: &wgpu::Texture,
        colour: wgpu::Color,
        covered: &[PixelRect],
    ) {
        let size = target.size();
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("background"),
        });
        let fits = self.image.as_ref().is_some_and(|(image, c)| {
            image.size() == size && image.format() == target.format() && *c == colour
        });
        if !fits {
            let image = device.create_texture(&wgpu::TextureDescriptor {
                label: Some("background"),
                size,
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: target.format(),
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                view_formats: &[],
            });
            let view = image.create_view(&wgpu::TextureViewDescriptor::default());
            drop(super::begin_clear_pass(&mut encoder, &view, colour));
            self.image = Some((image, colour));
        }
        let rest = uncovered(size.width, size.height, covered);
        self.copy(&mut encoder, target, &rest);
        queue.submit([encoder.finish()]);
    }

    /// Records copies of the background (as [`Self::fill`] last made it) into `rects` of
    /// `target`.
    pub fn restore(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::Texture,
        rects: &[PixelRect],
    ) {
        self.copy(encoder, target, rects);
    }

    fn copy(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::Texture,
        rects: &[PixelRect],
    ) {
        let Some((image, _)) = &self.image else {
            return;
        };
        if image.size() != target.size() {
            return;
        }
        for r in rects {
            super::copy_same_rect(encoder, image, target, [r.x, r.y, r.w, r.h]);
        }
    }
}

/// A rectangle of whole pixels: corner `(x, y)`, size `w` x `h`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelRect {
    /// Left edge.
    pub x: u32,
    /// Top edge.
    pub y: u32,
    /// Width.
    pub w: u32,
    /// Height.
    pub h: u32,
}

/// The part of a `width` x `height` target outside every rectangle of `covered` (which may
/// overlap or reach past the target), as disjoint rectangles: vertical strips between the
/// rectangles' left and right edges, each split where the rectangles spanning it leave gaps.
pub fn uncovered(width: u32, height: u32, covered: &[PixelRect]) -> Vec<PixelRect> {
    let clipped: Vec<[u32; 4]> = covered
        .iter()
        .map(|r| {
            let x1 = r.x.saturating_add(r.w).min(width);
            let y1 = r.y.saturating_add(r.h).min(height);
            [r.x.min(x1), r.y.min(y1), x1, y1]
        })
        .filter(|[x0, y0, x1, y1]| x1 > x0 && y1 > y0)
        .collect();
    let mut xs: Vec<u32> = vec![0, width];
    xs.extend(clipped.iter().flat_map(|r| [r[0], r[2]]));
    xs.sort_unstable();
    xs.dedup();
    let mut out = Vec::new();
    for pair in xs.windows(2) {
        let (xa, xb) = (pair[0], pair[1]);
        let mut spans: Vec<[u32; 2]> = clipped
            .iter()
            .filter(|r| r[0] <= xa && r[2] >= xb)
            .map(|r| [r[1], r[3]])
            .collect();
        spans.sort_unstable();
        let mut y = 0;
        for [y0, y1] in spans {
            if y0 > y {
                out.push(PixelRect {
                    x: xa,
                    y,
                    w: xb - xa,
                    h: y0 - y,
                });
            }
            y = y.max(y1);
        }
        if y < height {
            out.push(PixelRect {
                x: xa,
                y,
                w: xb - xa,
                h: height - y,
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Counts how many of `rects` cover each pixel of a `w` x `h` target.
    fn coverage(w: u32, h: u32, rects: &[PixelRect]) -> Vec<u32> {
        let mut count = vec![0; (w * h) as usize];
        for r in rects {
            for y in r.y..(r.y + r.h).min(h) {
                for x in r.x..(r.x + r.w).min(w) {
                    count[(y * w + x) as usize] += 1;
                }
            }
        }
        count
    }

    #[test]
    fn the_uncovered_part_is_exactly_what_no_rectangle_covers_once() {
        // A small generator (xorshift) of overlapping rectangles, some reaching past the edge.
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = |n: u32| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed % u64::from(n)) as u32
        };
        for _ in 0..300 {
            let (w, h) = (1 + next(40), 1 + next(30));
            let covered: Vec<PixelRect> = (0..next(6))
                .map(|_| PixelRect {
                    x: next(w + 5),
                    y: next(h + 5),
                    w: next(25),
                    h: next(25),
                })
                .collect();
            let rest = uncovered(w, h, &covered);
            let by_covered = coverage(w, h, &covered);
            let by_rest = coverage(w, h, &rest);
            for (i, (&c, &r)) in by_covered.iter().zip(&by_rest).enumerate() {
                // Every pixel outside the rectangles is filled exactly once; none inside is.
                assert_eq!(r, u32::from(c == 0), "pixel {i} of {w}x{h}, {covered:?}");
            }
            assert!(rest.iter().all(|r| r.x + r.w <= w && r.y + r.h <= h));
        }
    }

    #[test]
    fn nothing_covered_leaves_the_whole_target_and_everything_covered_nothing() {
        assert_eq!(
            uncovered(7, 5, &[]),
            [PixelRect {
                x: 0,
                y: 0,
                w: 7,
                h: 5
            }]
        );
        let all = PixelRect {
            x: 0,
            y: 0,
            w: 9,
            h: 9,
        };
        assert!(uncovered(7, 5, &[all]).is_empty());
    }
}
