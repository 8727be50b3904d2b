//! Recording the window: captured frames, each stamped with the time it was shown, are turned
//! into a steady frame rate (frame k shows what was on screen at `k / fps`) and encoded on a
//! background thread, so the window keeps its pace. No GPU or window types.

use crate::platform::Instant;
use crate::record::{self, Format, FrameSink, PngFolder, RecordError, Summary};
use std::path::{Path, PathBuf};
use std::sync::mpsc::{Receiver, SyncSender, TrySendError};
use std::thread::JoinHandle;

/// Frames per second of window recordings.
pub const WINDOW_FPS: u32 = 30;

/// Captured frames that may wait for the encoder; when it falls further behind, captures are
/// dropped (the previous picture then lasts longer) instead of the memory growing.
const QUEUE: usize = 8;

enum Message {
    Frame(f64, Vec<u8>),
    Stop(f64),
}

/// Turns frames stamped with irregular times into a steady rate: output frame `k` is the last
/// frame shown at or before `k / fps`.
pub struct Resampler {
    fps: u32,
    next: usize,
    last: Option<Vec<u8>>,
}

impl Resampler {
    /// A resampler to `fps` frames per second.
    pub fn new(fps: u32) -> Self {
        Resampler {
            fps,
            next: 0,
            last: None,
        }
    }

    /// Adds the frame shown from time `t` on; `emit` receives the output frames now due.
    pub fn push<E>(
        &mut self,
        t: f64,
        frame: Vec<u8>,
        emit: &mut impl FnMut(&[u8]) -> Result<(), E>,
    ) -> Result<(), E> {
        if let Some(last) = &self.last {
            while record::frame_time(self.next, self.fps) < t {
                emit(last)?;
                self.next += 1;
            }
        }
        self.last = Some(frame);
        Ok(())
    }

    /// The recording ends at time `t`: emits the frames due up to it (at least one).
    pub fn finish<E>(
        &mut self,
        t: f64,
        emit: &mut impl FnMut(&[u8]) -> Result<(), E>,
    ) -> Result<(), E> {
        if let Some(last) = &self.last {
            while self.next == 0 || record::frame_time(self.next, self.fps) <= t {
                emit(last)?;
                self.next += 1;
            }
        }
        Ok(())
    }

    /// Output frames emitted so far.
    pub fn emitted(&self) -> usize {
        self.next
    }
}

/// A recording of the window in progress.
pub struct ScreenRecorder {
    path: PathBuf,
    format: Format,
    width: u32,
    height: u32,
    started: Instant,
    next_capture: f64,
    sender: SyncSender<Message>,
    thread: JoinHandle<Result<Summary, RecordError>>,
    dropped: usize,
}

/// A recording that was stopped and is being written out.
pub struct FinishingRecording {
    thread: Option<JoinHandle<Result<Summary, RecordError>>>,
    dropped: usize,
    format: Format,
}

impl FinishingRecording {
    /// The outcome, once the file is complete: a line for the user.
    pub fn poll(&mut self) -> Option<Result<String, String>> {
        if !self.thread.as_ref()?.is_finished() {
            return None;
        }
        let result = self.thread.take()?.join();
        Some(match result {
            Ok(Ok(s)) => {
                let dropped = if self.dropped > 0 {
                    format!(
                        "; {} captures were dropped while the encoder caught up (rprpr record makes a smooth one)",
                        self.dropped
                    )
                } else {
                    String::new()
                };
                Ok(format!(
                    "saved {} ({}, {} frames, {:.1} MiB){dropped}",
                    s.path.display(),
                    self.format.name(),
                    s.frames,
                    s.bytes as f64 / (1024.0 * 1024.0)
                ))
            }
            Ok(Err(e)) => Err(format!("recording failed: {e}")),
            Err(_) => Err("recording failed: the encoder crashed".into()),
        })
    }

    /// Waits for the file to be complete.
    pub fn wait(mut self) -> Result<String, String> {
        loop {
            if let Some(r) = self.poll() {
                return r;
            }
            if self.thread.is_none() {
                return Err("recording already reported".into());
            }
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
    }
}

impl ScreenRecorder {
    /// Starts recording `width` x `height` frames into `path` (its extension picks the format).
    pub fn start(path: &Path, width: u32, height: u32) -> Result<Self, RecordError> {
        let format = Format::for_path(path)?;
        // Open the destination now, so that a bad path is reported at once.
        let sink: Box<dyn FrameSink> = match format {
            // An animated PNG announces its frame count first: spool, then assemble.
            Format::Apng => Box::new(PngFolder::create(&spool_dir(path), width, height)?),
            _ => record::open(path, format, width, height, WINDOW_FPS, 0)?,
        };
        let (sender, receiver) = std::sync::mpsc::sync_channel(QUEUE);
        let target = path.to_path_buf();
        let thread =
            std::thread::spawn(move || encode(receiver, sink, format, &target, width, height));
        Ok(ScreenRecorder {
            path: path.to_path_buf(),
            format,
            width,
            height,
            started: Instant::now(),
            next_capture: 0.0,
            sender,
            thread,
            dropped: 0,
        })
    }

    /// The file being written.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Seconds since the recording started.
    pub fn elapsed(&self) -> f64 {
        self.started.elapsed().as_secs_f64()
    }

    /// Whether the recording is of this size (a resized window ends it).
    pub fn fits(&self, width: u32, height: u32) -> bool {
        (self.width, self.height) == (width, height)
    }

    /// Whether the frame being drawn should be captured: one per output frame is enough.
    pub fn due(&self) -> bool {
        self.elapsed() >= self.next_capture
    }

    /// How long until the next capture is due, s.
    pub fn until_due(&self) -> f64 {
        (self.next_capture - self.elapsed()).max(0.0)
    }

    /// Hands over the frame now on screen.
    pub fn offer(&mut self, rgba: Vec<u8>) {
        let t = self.elapsed();
        self.next_capture = ((t * WINDOW_FPS as f64).floor() + 1.0) / WINDOW_FPS as f64;
        match self.sender.try_send(Message::Frame(t, rgba)) {
            Ok(()) => {}
            Err(TrySendError::Full(_)) => self.dropped += 1,
            Err(TrySendError::Disconnected(_)) => {}
        }
    }

    /// Ends the recording; the file is completed in the background.
    pub fn stop(self) -> FinishingRecording {
        let t = self.elapsed();
        let _ = self.sender.send(Message::Stop(t));
        FinishingRecording {
            thread: Some(self.thread),
            dropped: self.dropped,
            format: self.format,
        }
    }
}

/// Where an animated PNG's frames wait: a folder next to the file.
fn spool_dir(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "recording".into());
    path.with_file_name(format!(".{name}.frames"))
}

/// The encoder thread.
fn encode(
    receiver: Receiver<Message>,
    mut sink: Box<dyn FrameSink>,
    format: Format,
    path: &Path,
    width: u32,
    height: u32,
) -> Result<Summary, RecordError> {
    let mut resampler = Resampler::new(WINDOW_FPS);
    let mut emit = |frame: &[u8]| sink.push(frame);
    let mut end = None;
    while end.is_none() {
        match receiver.recv() {
            Ok(Message::Frame(t, frame)) => resampler.push(t, frame, &mut emit)?,
            Ok(Message::Stop(t)) => end = Some(t),
            Err(_) => break, // the window went away: keep what was recorded
        }
    }
    let end = end.unwrap_or(f64::INFINITY);
    if end.is_finite() {
        resampler.finish(end, &mut emit)?;
    }
    let spooled = sink.finish()?;
    if format != Format::Apng {
        return Ok(spooled);
    }
    let spool = spool_dir(path);
    let frames = spooled.frames;
    let mut apng = record::open(path, Format::Apng, width, height, WINDOW_FPS, frames)?;
    for k in 0..frames {
        let file = spool.join(PngFolder::file_name(k));
        let image = image::open(&file)
            .map_err(|e| RecordError::Encode(format!("{}: {e}", file.display())))?
            .into_rgba8();
        apng.push(image.as_raw())?;
    }
    let summary = apng.finish()?;
    let _ = std::fs::remove_dir_all(&spool);
    Ok(summary)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn irregular_frames_become_a_steady_rate() {
        let mut out: Vec<u8> = Vec::new();
        let mut emit = |f: &[u8]| {
            out.push(f[0]);
            Ok::<(), ()>(())
        };
        let mut r = Resampler::new(10);
        r.push(0.0, vec![0], &mut emit).unwrap();
        r.push(0.1, vec![1], &mut emit).unwrap();
        r.push(0.25, vec![2], &mut emit).unwrap();
        r.finish(0.3, &mut emit).unwrap();
        // At 0, 0.1, 0.2 and 0.3 s the screen showed frames 0, 1, 1 and 2.
        assert_eq!(out, vec![0, 1, 1, 2]);
    }

    #[test]
    fn a_single_frame_still_makes_a_recording() {
        let mut n = 0;
        let mut emit = |_: &[u8]| {
            n += 1;
            Ok::<(), ()>(())
        };
        let mut r = Resampler::new(30);
        r.push(0.0, vec![7], &mut emit).unwrap();
        r.finish(0.0, &mut emit).unwrap();
        assert_eq!(n, 1);
    }
}
