//! Writing animations: frames (tightly packed RGBA8, sRGB) in, an animated GIF, an animated
//! PNG, a folder of numbered PNGs or an MP4 out. No GPU or window types: the frames come from
//! `rprpr record` (offscreen) or from the window.
//!
//! Every writer is deterministic: the same frames give the same bytes (MP4: for the same
//! `ffmpeg`). Every writer stages its output beside the target ([`crate::io::staged`]) and
//! renames it into place only in `finish`, after every write was checked and flushed to disk:
//! a recording that fails, is interrupted or is dropped leaves nothing under the real name.

mod apng_writer;
mod gif_writer;
mod mp4_writer;
mod png_folder;
pub mod quantize;

pub use apng_writer::ApngWriter;
pub use gif_writer::GifWriter;
pub use mp4_writer::Mp4Writer;
pub use png_folder::PngFolder;

use std::path::{Path, PathBuf};

/// The kinds of output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Animated GIF (`.gif`).
    Gif,
    /// Animated PNG (`.png`), lossless.
    Apng,
    /// A folder of numbered PNG files (a path ending in `/`, or an existing folder).
    PngFolder,
    /// H.264 MP4 (`.mp4`) through `ffmpeg`.
    Mp4,
}

impl Format {
    /// The format a path asks for, by its extension, or a folder.
    pub fn for_path(path: &Path) -> Result<Format, RecordError> {
        let text = path.to_string_lossy();
        if path.is_dir() || text.ends_with('/') || text.ends_with(std::path::MAIN_SEPARATOR) {
            return Ok(Format::PngFolder);
        }
        let extension = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase());
        match extension.as_deref() {
            Some("gif") => Ok(Format::Gif),
            Some("png") | Some("apng") => Ok(Format::Apng),
            Some("mp4") => Ok(Format::Mp4),
            _ => Err(RecordError::UnknownFormat(path.to_path_buf())),
        }
    }

    /// A short name for messages.
    pub fn name(self) -> &'static str {
        match self {
            Format::Gif => "GIF",
            Format::Apng => "animated PNG",
            Format::PngFolder => "PNG folder",
            Format::Mp4 => "MP4",
        }
    }
}

/// How to install ffmpeg on the system rprpr was built for (the advice of
/// [`RecordError::NoFfmpeg`]).
pub const FFMPEG_INSTALL: &str = if cfg!(windows) {
    "Windows: winget install Gyan.FFmpeg, then open a new terminal"
} else if cfg!(target_os = "macos") {
    "macOS: brew install ffmpeg"
} else {
    "Debian/Ubuntu: apt-get install ffmpeg"
};

/// Why a recording could not be written.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// The output's extension names no format.
    #[error(
        "cannot tell the format of {0}: end the name in .gif, .png (animated PNG) or .mp4, or end it in / for a folder of numbered PNGs"
    )]
    UnknownFormat(PathBuf),
    /// `ffmpeg` is not installed.
    #[error(
        "MP4 needs ffmpeg, and '{0}' was not found: install it ({FFMPEG_INSTALL}), set RPRPR_FFMPEG to its path, or record to .gif, .png or a folder instead"
    )]
    NoFfmpeg(String),
    /// A file could not be created or written.
    #[error("cannot write {path}: {message}")]
    Io {
        /// The path.
        path: PathBuf,
        /// The operating system's message.
        message: String,
    },
    /// The picture is too large for the format.
    #[error("{0}x{1} is too large for a GIF (at most 65535 pixels a side)")]
    TooLarge(u32, u32),
    /// The encoder failed.
    #[error("{0}")]
    Encode(String),
}

impl RecordError {
    fn io(path: &Path, e: std::io::Error) -> Self {
        RecordError::Io {
            path: path.to_path_buf(),
            message: e.to_string(),
        }
    }
}

/// What was written.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    /// The file or folder.
    pub path: PathBuf,
    /// Frames received.
    pub frames: usize,
    /// Frames stored, where the format merges unchanged frames (GIF).
    pub stored_frames: Option<usize>,
    /// Bytes written.
    pub bytes: u64,
}

impl Summary {
    fn written(path: &Path, frames: usize, stored_frames: Option<usize>, bytes: u64) -> Self {
        Summary {
            path: path.to_path_buf(),
            frames,
            stored_frames,
            bytes,
        }
    }
}

/// A destination for frames of one size.
pub trait FrameSink: Send {
    /// Adds the next frame, `width * height * 4` bytes of RGBA.
    fn push(&mut self, rgba: &[u8]) -> Result<(), RecordError>;
    /// Completes the file.
    fn finish(self: Box<Self>) -> Result<Summary, RecordError>;
}

/// Opens a writer for `frames` frames of `width` x `height` at `fps` in `format`.
pub fn open(
    path: &Path,
    format: Format,
    width: u32,
    height: u32,
    fps: u32,
    frames: usize,
) -> Result<Box<dyn FrameSink>, RecordError> {
    Ok(match format {
        Format::Gif => Box::new(GifWriter::create(path, width, height, fps)?),
        Format::Apng => Box::new(ApngWriter::create(path, width, height, fps, frames)?),
        Format::PngFolder => Box::new(PngFolder::create(path, width, height)?),
        Format::Mp4 => Box::new(Mp4Writer::create(path, width, height, fps)?),
    })
}

/// Number of frames of a recording of `duration` seconds at `fps`: one at every multiple of
/// `1/fps` from 0 up to and including the duration.
pub fn frame_count(duration: f64, fps: u32) -> usize {
    if !(duration.is_finite() && duration >= 0.0) || fps == 0 {
        return 1;
    }
    (duration * fps as f64 + 1e-9).floor() as usize + 1
}

/// Time of frame `k` at `fps`, s. Computed the same way everywhere (`rprpr render --frame`).
pub fn frame_time(k: usize, fps: u32) -> f64 {
    k as f64 / fps.max(1) as f64
}

/// Delay of frame `k` in GIF centiseconds, so that the delays add up to the true time
/// without drift (3, 3, 4, 3, 3, 4, ... at 30 fps).
pub fn frame_delay_cs(k: usize, fps: u32) -> u32 {
    let fps = fps.max(1) as u64;
    let at = |k: u64| (k * 100 + fps / 2) / fps;
    (at(k as u64 + 1) - at(k as u64)) as u32
}

/// The smallest rectangle `(x, y, w, h)` holding every pixel where the RGBA images `a` and
/// `b` differ, if any.
pub fn changed_rect(width: u32, height: u32, a: &[u8], b: &[u8]) -> Option<(u32, u32, u32, u32)> {
    let (w, h) = (width as usize, height as usize);
    let row = |y: usize| a[y * w * 4..(y + 1) * w * 4] != b[y * w * 4..(y + 1) * w * 4];
    let top = (0..h).find(|&y| row(y))?;
    let bottom = (top..h).rev().find(|&y| row(y))?;
    let column_differs = |x: usize| {
        (top..=bottom).any(|y| {
            let i = (y * w + x) * 4;
            a[i..i + 4] != b[i..i + 4]
        })
    };
    let left = (0..w).find(|&x| column_differs(x))?;
    let right = (left..w).rev().find(|&x| column_differs(x))?;
    Some((
        left as u32,
        top as u32,
        (right - left + 1) as u32,
        (bottom - top + 1) as u32,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_follow_the_name() {
        assert_eq!(Format::for_path(Path::new("a.gif")).unwrap(), Format::Gif);
        assert_eq!(Format::for_path(Path::new("a.PNG")).unwrap(), Format::Apng);
        assert_eq!(Format::for_path(Path::new("a.mp4")).unwrap(), Format::Mp4);
        assert_eq!(
            Format::for_path(Path::new("frames/")).unwrap(),
            Format::PngFolder
        );
        let e = Format::for_path(Path::new("a.avi"))
            .unwrap_err()
            .to_string();
        assert!(e.contains(".gif") && e.contains("folder"), "{e}");
    }

    #[test]
    fn frame_counts_and_times() {
        assert_eq!(frame_count(1.0, 30), 31);
        assert_eq!(frame_count(0.0, 30), 1);
        assert_eq!(frame_count(6.5, 2), 14);
        assert_eq!(frame_time(75, 30), 2.5);
    }

    #[test]
    fn gif_delays_do_not_drift() {
        let total: u32 = (0..300).map(|k| frame_delay_cs(k, 30)).sum();
        assert_eq!(total, 1000);
        assert!((0..300).all(|k| (3..=4).contains(&frame_delay_cs(k, 30))));
        assert_eq!(frame_delay_cs(0, 50), 2);
    }

    #[test]
    fn changed_rect_bounds_the_differences() {
        let (w, h) = (8u32, 6u32);
        let a = vec![0u8; (w * h * 4) as usize];
        let mut b = a.clone();
        assert_eq!(changed_rect(w, h, &a, &b), None);
        b[((2 * w + 3) * 4) as usize] = 9;
        b[((4 * w + 6) * 4 + 2) as usize] = 9;
        assert_eq!(changed_rect(w, h, &a, &b), Some((3, 2, 4, 3)));
    }
}
