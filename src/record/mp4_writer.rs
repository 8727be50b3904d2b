//! MP4 (H.264) by piping raw frames into `ffmpeg`, which must be installed.
//!
//! `ffmpeg` writes a staged file beside the target ([`crate::io::staged`]), renamed into place
//! only when it exited successfully and wrote something. Its standard error is collected all
//! along and shown in any failure; a write to its closed input is an error (SIGPIPE is
//! ignored), never a silent death.

use super::{FrameSink, RecordError, Summary};
use crate::io::staged::Staged;
use std::io::{Read, Write};
use std::path::Path;
use std::process::{Child, ChildStdin, Command, Stdio};
use std::thread::JoinHandle;

/// Streams frames to an `ffmpeg` child process.
pub struct Mp4Writer {
    staged: Option<Staged>,
    program: String,
    child: Child,
    stdin: Option<ChildStdin>,
    stderr: Option<JoinHandle<String>>,
    frames: usize,
}

/// The program run (`RPRPR_FFMPEG` overrides it, for a copy that is not on `PATH`).
fn program() -> String {
    std::env::var("RPRPR_FFMPEG").unwrap_or_else(|_| "ffmpeg".into())
}

/// At most this much of ffmpeg's standard error is kept (its end, where the reason is).
const STDERR_TAIL: usize = 4000;

impl Mp4Writer {
    /// Starts `ffmpeg` writing (a staged file beside) `path`.
    pub fn create(path: &Path, width: u32, height: u32, fps: u32) -> Result<Self, RecordError> {
        let program = program();
        let size = format!("{width}x{height}");
        let fps = fps.to_string();
        let staged = Staged::beside(path);
        let mut child = Command::new(&program)
            .args(["-hide_banner", "-loglevel", "error", "-y"])
            .args([
                "-f", "rawvideo", "-pix_fmt", "rgba", "-s", &size, "-r", &fps,
            ])
            .args(["-i", "pipe:0"])
            // yuv420p (what every player reads) needs even sides: pad by one pixel if odd.
            .args(["-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"])
            // veryfast at CRF 16 keeps the quality of medium at CRF 18 (PSNR within 0.3 dB on
            // a 720p recording, 14 % larger) in 40 % less time, so encoding keeps up with
            // rendering.
            .args(["-c:v", "libx264", "-preset", "veryfast", "-crf", "16"])
            .args(["-pix_fmt", "yuv420p", "-movflags", "+faststart"])
            .args([
                "-fflags",
                "+bitexact",
                "-flags:v",
                "+bitexact",
                "-map_metadata",
                "-1",
            ])
            .args(["-f", "mp4"])
            .arg(staged.path())
            .stdin(Stdio::piped())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .map_err(|e| match e.kind() {
                std::io::ErrorKind::NotFound => RecordError::NoFfmpeg(program.clone()),
                _ => RecordError::Encode(format!("cannot start {program}: {e}")),
            })?;
        let stdin = child.stdin.take();
        // Read standard error as it comes, so that a talkative ffmpeg never blocks on it.
        let stderr = child.stderr.take().map(|mut err| {
            std::thread::spawn(move || {
                let mut bytes = Vec::new();
                let _ = err.read_to_end(&mut bytes);
                let text = String::from_utf8_lossy(&bytes).trim().to_string();
                match text.char_indices().rev().nth(STDERR_TAIL) {
                    Some((i, _)) => format!("...{}", &text[i..]),
                    None => text,
                }
            })
        });
        Ok(Mp4Writer {
            staged: Some(staged),
            program,
            child,
            stdin,
            stderr,
            frames: 0,
        })
    }

    /// Closes ffmpeg's input, waits for it, and describes how it failed (with what it said).
    fn ffmpeg_failed(&mut self, what: &str) -> RecordError {
        self.stdin = None;
        let status = self.child.wait();
        let said = self
            .stderr
            .take()
            .and_then(|h| h.join().ok())
            .unwrap_or_default();
        let status = match status {
            Ok(s) if s.success() => "it exited with status 0".to_string(),
            Ok(s) => format!("it {}", describe_status(s)),
            Err(e) => format!("cannot wait for it: {e}"),
        };
        RecordError::Encode(format!(
            "{} ({}) failed {what}: {status}{}",
            self.program,
            "MP4 encoder",
            if said.is_empty() {
                "; it printed nothing".to_string()
            } else {
                format!("; it said:\n{said}")
            }
        ))
    }
}

fn describe_status(s: std::process::ExitStatus) -> String {
    #[cfg(unix)]
    {
        use std::os::unix::process::ExitStatusExt;
        if let Some(signal) = s.signal() {
            return format!("was killed by signal {signal}");
        }
    }
    match s.code() {
        Some(code) => format!("exited with status {code}"),
        None => "ended abnormally".into(),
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
            Err(_) => Err(self.ffmpeg_failed(&format!("at frame {}", self.frames + 1))),
        }
    }

    fn finish(mut self: Box<Self>) -> Result<Summary, RecordError> {
        let flushed = self.stdin.as_mut().map(|s| s.flush());
        drop(self.stdin.take());
        let status = self
            .child
            .wait()
            .map_err(|e| RecordError::Encode(format!("{}: {e}", self.program)))?;
        if !status.success() || matches!(flushed, Some(Err(_))) {
            return Err(self.ffmpeg_failed("to finish the video"));
        }
        let said = self
            .stderr
            .take()
            .and_then(|h| h.join().ok())
            .unwrap_or_default();
        let Some(staged) = self.staged.take() else {
            return Err(RecordError::Encode("the MP4 was already finished".into()));
        };
        let frames = self.frames;
        let target = staged.target().to_path_buf();
        match staged.commit() {
            Ok(bytes) => Ok(Summary::written(&target, frames, None, bytes)),
            Err(e) => Err(RecordError::Encode(format!(
                "ffmpeg exited with status 0 but its output is missing or unusable ({e}){}",
                if said.is_empty() {
                    String::new()
                } else {
                    format!("; it said:\n{said}")
                }
            ))),
        }
    }
}

impl Drop for Mp4Writer {
    fn drop(&mut self) {
        // An abandoned recording must not leave ffmpeg running; the staged file is removed
        // when `staged` drops.
        if self.stdin.take().is_some() {
            let _ = self.child.kill();
            let _ = self.child.wait();
        }
    }
}
