//! A folder of numbered PNG files, `frame_00000.png`, `frame_00001.png`, ...

use super::{FrameSink, RecordError, Summary};
use std::path::{Path, PathBuf};

/// Writes each frame to its own PNG file in a folder.
pub struct PngFolder {
    folder: PathBuf,
    width: u32,
    height: u32,
    frames: usize,
    bytes: u64,
}

impl PngFolder {
    /// The file name of frame `k`.
    pub fn file_name(k: usize) -> String {
        format!("frame_{k:05}.png")
    }

    /// Writes into `folder`, creating it if needed. Frames already there with the same names
    /// are replaced.
    pub fn create(folder: &Path, width: u32, height: u32) -> Result<Self, RecordError> {
        std::fs::create_dir_all(folder).map_err(|e| RecordError::io(folder, e))?;
        Ok(PngFolder {
            folder: folder.to_path_buf(),
            width,
            height,
            frames: 0,
            bytes: 0,
        })
    }
}

impl FrameSink for PngFolder {
    fn push(&mut self, rgba: &[u8]) -> Result<(), RecordError> {
        let path = self.folder.join(Self::file_name(self.frames));
        let file = std::fs::File::create(&path).map_err(|e| RecordError::io(&path, e))?;
        let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), self.width, self.height);
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_compression(png::Compression::Fast);
        let mut writer = encoder
            .write_header()
            .map_err(|e| RecordError::Encode(e.to_string()))?;
        writer
            .write_image_data(rgba)
            .map_err(|e| RecordError::Encode(e.to_string()))?;
        writer
            .finish()
            .map_err(|e| RecordError::Encode(e.to_string()))?;
        self.bytes += std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
        self.frames += 1;
        Ok(())
    }

    fn finish(self: Box<Self>) -> Result<Summary, RecordError> {
        Ok(Summary {
            path: self.folder.clone(),
            frames: self.frames,
            stored_frames: None,
            bytes: self.bytes,
        })
    }
}
