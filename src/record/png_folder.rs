//! A folder of numbered PNG files, `frame_00000.png`, `frame_00001.png`, ...
//!
//! The frames are written into a staged folder beside the target and moved in by `finish`:
//! a new folder is renamed into place whole; into an existing folder each frame is renamed
//! over its namesake, and the older numbered frames beyond the new last one are removed, so
//! the folder never mixes two recordings. Other files in it are left alone.

use super::{FrameSink, RecordError, Summary};
use crate::io::staged::Staged;
use std::path::{Path, PathBuf};

/// Writes each frame to its own PNG file in a folder.
pub struct PngFolder {
    folder: PathBuf,
    staged: Staged,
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

    /// Whether `name` is a numbered frame of this writer's (`frame_` digits `.png`).
    pub fn is_frame_name(name: &str) -> bool {
        name.strip_prefix("frame_")
            .and_then(|rest| rest.strip_suffix(".png"))
            .is_some_and(|digits| !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit()))
    }

    /// Writes into `folder` (created at the end if needed; its parent must exist). Numbered
    /// frames already there are replaced, and those beyond the new recording removed.
    pub fn create(folder: &Path, width: u32, height: u32) -> Result<Self, RecordError> {
        let folder = strip_trailing_separator(folder);
        if folder.exists() && !folder.is_dir() {
            return Err(RecordError::Io {
                path: folder,
                message: "exists and is not a folder".into(),
            });
        }
        let staged = Staged::folder(&folder).map_err(|e| RecordError::io(&folder, e))?;
        Ok(PngFolder {
            folder,
            staged,
            width,
            height,
            frames: 0,
            bytes: 0,
        })
    }
}

fn strip_trailing_separator(path: &Path) -> PathBuf {
    let text = path.to_string_lossy();
    let trimmed = text.trim_end_matches(['/', std::path::MAIN_SEPARATOR]);
    if trimmed.is_empty() {
        path.to_path_buf()
    } else {
        PathBuf::from(trimmed)
    }
}

impl FrameSink for PngFolder {
    fn push(&mut self, rgba: &[u8]) -> Result<(), RecordError> {
        let path = self.staged.path().join(Self::file_name(self.frames));
        let io = |e: std::io::Error| RecordError::io(&path, e);
        let file = std::fs::File::create(&path).map_err(io)?;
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
        // `finish` writes the last chunk and flushes the buffer, checked.
        writer
            .finish()
            .map_err(|e| RecordError::Encode(e.to_string()))?;
        let file = std::fs::File::open(&path).map_err(io)?;
        file.sync_all().map_err(io)?;
        self.bytes += file.metadata().map_err(io)?.len();
        self.frames += 1;
        Ok(())
    }

    fn finish(self: Box<Self>) -> Result<Summary, RecordError> {
        let PngFolder {
            folder,
            staged,
            frames,
            bytes,
            ..
        } = *self;
        let io = |path: &Path, e: std::io::Error| RecordError::io(path, e);
        if crate::io::interrupt::requested() {
            return Err(RecordError::Encode("interrupted".into()));
        }
        if !folder.exists() {
            std::fs::rename(staged.path(), &folder).map_err(|e| io(&folder, e))?;
            staged.into_path();
        } else {
            for k in 0..frames {
                let name = Self::file_name(k);
                let to = folder.join(&name);
                std::fs::rename(staged.path().join(&name), &to).map_err(|e| io(&to, e))?;
            }
            let keep: std::collections::HashSet<String> =
                (0..frames).map(Self::file_name).collect();
            for entry in std::fs::read_dir(&folder).map_err(|e| io(&folder, e))? {
                let entry = entry.map_err(|e| io(&folder, e))?;
                let name = entry.file_name().to_string_lossy().into_owned();
                if Self::is_frame_name(&name) && !keep.contains(&name) {
                    std::fs::remove_file(entry.path()).map_err(|e| io(&entry.path(), e))?;
                }
            }
            // `staged` is dropped here, removing the emptied temporary folder.
        }
        if let Ok(dir) = std::fs::File::open(&folder) {
            let _ = dir.sync_all();
        }
        Ok(Summary {
            path: folder,
            frames,
            stored_frames: None,
            bytes,
        })
    }
}
