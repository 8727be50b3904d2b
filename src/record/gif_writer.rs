//! Animated GIF: each frame stores only the rectangle that changed, with its own palette;
//! unchanged pixels inside it are transparent, so what stays still is never re-quantized and
//! never flickers. A frame identical to the previous one lengthens that frame's delay.

use super::quantize::{self, MAX_COLOURS};
use super::{FrameSink, RecordError, Summary, changed_rect, frame_delay_cs};
use crate::io::staged::Staged;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

/// Index used for "unchanged since the previous frame".
const TRANSPARENT: u8 = MAX_COLOURS as u8;

/// A frame waiting for its delay to be known (the next frame may be identical to it).
struct Pending {
    frame: gif::Frame<'static>,
    delay_cs: u32,
}

/// Writes an animated GIF.
pub struct GifWriter {
    staged: Staged,
    encoder: gif::Encoder<BufWriter<File>>,
    width: u32,
    height: u32,
    fps: u32,
    /// The previous frame's RGBA pixels.
    previous: Option<Vec<u8>>,
    pending: Option<Pending>,
    frames_in: usize,
    frames_out: usize,
}

impl GifWriter {
    /// Creates `path` for a `width` x `height` animation at `fps`, looping forever.
    pub fn create(path: &Path, width: u32, height: u32, fps: u32) -> Result<Self, RecordError> {
        let (w, h) = (
            u16::try_from(width).map_err(|_| RecordError::TooLarge(width, height))?,
            u16::try_from(height).map_err(|_| RecordError::TooLarge(width, height))?,
        );
        let (staged, file) = Staged::file(path).map_err(|e| RecordError::io(path, e))?;
        let mut encoder = gif::Encoder::new(BufWriter::new(file), w, h, &[])
            .map_err(|e| RecordError::Encode(e.to_string()))?;
        encoder
            .set_repeat(gif::Repeat::Infinite)
            .map_err(|e| RecordError::Encode(e.to_string()))?;
        Ok(GifWriter {
            staged,
            encoder,
            width,
            height,
            fps,
            previous: None,
            pending: None,
            frames_in: 0,
            frames_out: 0,
        })
    }

    fn flush_pending(&mut self) -> Result<(), RecordError> {
        if let Some(mut p) = self.pending.take() {
            // GIF delays are 16-bit centiseconds; a longer still is split.
            while p.delay_cs > u16::MAX as u32 {
                let mut part = p.frame.clone();
                part.delay = u16::MAX;
                self.write(&part)?;
                p.delay_cs -= u16::MAX as u32;
                // The continuation shows the same picture: one transparent pixel.
                p.frame = transparent_pixel();
            }
            p.frame.delay = p.delay_cs as u16;
            self.write(&p.frame)?;
        }
        Ok(())
    }

    fn write(&mut self, frame: &gif::Frame<'_>) -> Result<(), RecordError> {
        self.frames_out += 1;
        self.encoder
            .write_frame(frame)
            .map_err(|e| RecordError::Encode(e.to_string()))
    }
}

fn transparent_pixel() -> gif::Frame<'static> {
    let mut f = gif::Frame::from_palette_pixels(1, 1, vec![0], vec![0, 0, 0], Some(0));
    f.dispose = gif::DisposalMethod::Keep;
    f
}

impl FrameSink for GifWriter {
    fn push(&mut self, rgba: &[u8]) -> Result<(), RecordError> {
        let delay = frame_delay_cs(self.frames_in, self.fps);
        self.frames_in += 1;
        let rect = match &self.previous {
            None => Some((0, 0, self.width, self.height)),
            Some(prev) => changed_rect(self.width, self.height, prev, rgba),
        };
        let Some((x0, y0, w, h)) = rect else {
            // Nothing changed: the picture on screen simply stays longer.
            if let Some(p) = &mut self.pending {
                p.delay_cs += delay;
            }
            return Ok(());
        };
        self.flush_pending()?;
        let stride = self.width as usize * 4;
        let mut colours = Vec::with_capacity((w * h) as usize);
        let mut unchanged = Vec::with_capacity((w * h) as usize);
        for y in y0..y0 + h {
            for x in x0..x0 + w {
                let i = y as usize * stride + x as usize * 4;
                colours.push([rgba[i], rgba[i + 1], rgba[i + 2]]);
                unchanged.push(
                    self.previous
                        .as_ref()
                        .is_some_and(|p| p[i..i + 4] == rgba[i..i + 4]),
                );
            }
        }
        // Only the pixels that changed choose the palette.
        let changed: Vec<[u8; 3]> = colours
            .iter()
            .zip(&unchanged)
            .filter(|(_, u)| !**u)
            .map(|(c, _)| *c)
            .collect();
        let q = quantize::indexed(&changed);
        let mut changed_indices = q.indices.into_iter();
        let indices: Vec<u8> = unchanged
            .iter()
            .map(|&u| {
                if u {
                    TRANSPARENT
                } else {
                    changed_indices.next().unwrap_or(0)
                }
            })
            .collect();
        let mut palette: Vec<u8> = q.palette.iter().flatten().copied().collect();
        palette.resize(256 * 3, 0);
        let mut frame = gif::Frame::from_palette_pixels(
            w as u16,
            h as u16,
            indices,
            palette,
            Some(TRANSPARENT),
        );
        frame.left = x0 as u16;
        frame.top = y0 as u16;
        frame.dispose = gif::DisposalMethod::Keep;
        self.pending = Some(Pending {
            frame,
            delay_cs: delay,
        });
        match &mut self.previous {
            Some(p) => p.copy_from_slice(rgba),
            None => self.previous = Some(rgba.to_vec()),
        }
        Ok(())
    }

    fn finish(mut self: Box<Self>) -> Result<Summary, RecordError> {
        self.flush_pending()?;
        let GifWriter {
            staged,
            encoder,
            frames_in,
            frames_out,
            ..
        } = *self;
        let target = staged.target().to_path_buf();
        let io = |e: std::io::Error| RecordError::io(&target, e);
        // Writes the trailer; then every byte is flushed and checked before the rename.
        let mut file = encoder
            .into_inner()
            .map_err(|e| RecordError::Encode(e.to_string()))?;
        file.flush().map_err(io)?;
        drop(file);
        let bytes = staged.commit().map_err(io)?;
        Ok(Summary::written(
            &target,
            frames_in,
            Some(frames_out),
            bytes,
        ))
    }
}
