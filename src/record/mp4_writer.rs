//! MP4 (H.264) by piping raw frames into `ffmpeg`, which must be installed.

use super::{FrameSink, RecordError, Summary};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, Command, Stdio};

/// Streams frames to an `ffmpeg` child process.
pub struct Mp4Writer {
    path: PathBuf,
    child: Child,
    stdin: Option<ChildStdin>,
    frames: usize,
}

/// The program run (`RPRPR_FFMPEG` overrides it, for a copy that is not on `PATH`).
fn program() -> String {
    std::env::var("RPRPR_FFMPEG").unwrap_or_else(|_| "ffmpeg".into())
}

impl Mp4Writer {
    /// Starts `ffmpeg` writing `path`.
    pub fn create(path: &Path, width: u32, height: u32, fps: u32) -> Result<Self, RecordError> {
        let program = program();
        let size = format!("{width}x{height}");
        let fps = fps.to_string();
        let mut child = Command::new(&program)
            .args(["-hide_banner", "-loglevel", "error", "-y"])
            .args([
                "-f", "rawvideo", "-pix_fmt", "rgba", "-s", &size, "-r", &fps,
            ])
            .args(["-i", "-"])
            // yuv420p (what every player reads) needs even sides: pad by one pixel if odd.
            .args(["-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"])
            .args(["-c:v", "libx264", "-preset", "medium", "-crf", "18"])
            .args(["-pix_fmt", "yuv420p", "-movflags", "+faststart"])
            .args([
                "-fflags",
                "+bitexact",
                "-flags:v",
                "+bitexact",
                "-map_metadata",
                "-1",
            ])
            .arg(path)
            .stdin(Stdio::piped())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .map_err(|e| match e.kind() {
                std::io::ErrorKind::NotFound => RecordError::NoFfmpeg(program.clone()),
                _ => RecordError::Encode(format!("cannot start {program}: {e}")),
            })?;
        let stdin = child.stdin.take();
        Ok(Mp4Writer {
            path: path.to_path_buf(),
            child,
            stdin,
            frames: 0,
        })
    }

    fn ffmpeg_failed(&mut self) -> RecordError {
        self.stdin = None;
        let mut message = String::new();
        if let Some(mut err) = self.child.stderr.take() {
            let _ = err.read_to_string(&mut message);
        }
        let _ = self.child.wait();
        let message = message.trim();
        RecordError::Encode(format!(
            "ffmpeg failed{}",
            if message.is_empty() {
                String::new()
            } else {
                format!(": {message}")
            }
        ))
    }
}

impl FrameSink for Mp4Writer {
    fn push(&mut self, rgba: &[u8]) -> Result<(), RecordError> {
        let written = match self.stdin.as_mut() {
            Some(stdin) => stdin.write_all(rgba),
            None => return Err(RecordError::Encode("ffmpeg has already stopped".into())),
        };
        match written {
            Ok(()) => {
                self.frames += 1;
                Ok(())
            }
            Err(_) => Err(self.ffmpeg_failed()),
        }
    }

    fn finish(mut self: Box<Self>) -> Result<Summary, RecordError> {
        drop(self.stdin.take());
        let status = self
            .child
            .wait()
            .map_err(|e| RecordError::Encode(format!("ffmpeg: {e}")))?;
        if !status.success() {
            return Err(self.ffmpeg_failed());
        }
        Ok(Summary::of_file(&self.path, self.frames, None))
    }
}

impl Drop for Mp4Writer {
    fn drop(&mut self) {
        // An abandoned recording must not leave ffmpeg running.
        if self.stdin.take().is_some() {
            let _ = self.child.kill();
            let _ = self.child.wait();
        }
    }
}
