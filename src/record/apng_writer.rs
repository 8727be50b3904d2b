//! Animated PNG: lossless. The first frame is stored whole; each later frame stores only the
//! rectangle that changed (blended as "source", nothing disposed), and a frame identical to the
//! previous one is a single unchanged pixel.

use super::{FrameSink, RecordError, Summary, changed_rect};
use crate::io::staged::Staged;
use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

/// Writes an animated PNG whose frame count is known in advance.
pub struct ApngWriter {
    staged: Staged,
    writer: Option<png::Writer<BufWriter<File>>>,
    width: u32,
    height: u32,
    previous: Option<Vec<u8>>,
    expected: usize,
    frames: usize,
}

fn encode_error(e: png::EncodingError) -> RecordError {
    RecordError::Encode(e.to_string())
}

impl ApngWriter {
    /// Creates `path` for `frames` frames of `width` x `height` at `fps`, looping forever.
    pub fn create(
        path: &Path,
        width: u32,
        height: u32,
        fps: u32,
        frames: usize,
    ) -> Result<Self, RecordError> {
        let (staged, file) = Staged::file(path).map_err(|e| RecordError::io(path, e))?;
        let mut encoder = png::Encoder::new(BufWriter::new(file), width, height);
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_compression(png::Compression::Balanced);
        let count = u32::try_from(frames.max(1)).map_err(|_| {
            RecordError::Encode(format!("{frames} frames are too many for one PNG"))
        })?;
        encoder.set_animated(count, 0).map_err(encode_error)?;
        let fps = u16::try_from(fps).unwrap_or(u16::MAX);
        encoder.set_frame_delay(1, fps).map_err(encode_error)?;
        let writer = encoder.write_header().map_err(encode_error)?;
        Ok(ApngWriter {
            staged,
            writer: Some(writer),
            width,
            height,
            previous: None,
            expected: frames.max(1),
            frames: 0,
        })
    }
}

impl FrameSink for ApngWriter {
    fn push(&mut self, rgba: &[u8]) -> Result<(), RecordError> {
        if self.frames >= self.expected {
            return Err(RecordError::Encode(format!(
                "an animated PNG was announced with {} frames; no more can be added",
                self.expected
            )));
        }
        let Some(writer) = self.writer.as_mut() else {
            return Err(RecordError::Encode("the PNG is already finished".into()));
        };
        let rect = match &self.previous {
            None => (0, 0, self.width, self.height),
            Some(prev) => changed_rect(self.width, self.height, prev, rgba).unwrap_or((0, 0, 1, 1)),
        };
        let (x0, y0, w, h) = rect;
        if self.previous.is_some() {
            writer.reset_frame_position().map_err(encode_error)?;
            writer.set_frame_dimension(w, h).map_err(encode_error)?;
            writer.set_frame_position(x0, y0).map_err(encode_error)?;
            writer
                .set_blend_op(png::BlendOp::Source)
                .map_err(encode_error)?;
            writer
                .set_dispose_op(png::DisposeOp::None)
                .map_err(encode_error)?;
        }
        let stride = self.width as usize * 4;
        let mut data = Vec::with_capacity((w * h * 4) as usize);
        for y in y0..y0 + h {
            let start = y as usize * stride + x0 as usize * 4;
            data.extend_from_slice(&rgba[start..start + w as usize * 4]);
        }
        writer.write_image_data(&data).map_err(encode_error)?;
        self.frames += 1;
        match &mut self.previous {
            Some(p) => p.copy_from_slice(rgba),
            None => self.previous = Some(rgba.to_vec()),
        }
        Ok(())
    }

    fn finish(mut self: Box<Self>) -> Result<Summary, RecordError> {
        if self.frames != self.expected {
            return Err(RecordError::Encode(format!(
                "the animated PNG got {} of its {} frames",
                self.frames, self.expected
            )));
        }
        // `finish` writes the last chunk and flushes, checked; then the staged file is synced
        // and renamed into place.
        if let Some(w) = self.writer.take() {
            w.finish().map_err(encode_error)?;
        }
        let ApngWriter { staged, frames, .. } = *self;
        let target = staged.target().to_path_buf();
        let bytes = staged.commit().map_err(|e| RecordError::io(&target, e))?;
        Ok(Summary::written(&target, frames, None, bytes))
    }
}
