//! The window's recordings and screenshots: starting and stopping a recording of the window,
//! collecting the files written in the background, and reporting their outcome. Natively the
//! window reads its frames back and writes the files; a page records its canvas with the
//! browser's MediaRecorder and takes screenshots from it, as downloads
//! ([`crate::platform::CanvasRecorder`], [`crate::platform::screenshot_canvas`]).

use super::WindowApp;
use crate::app::screen_recorder::ScreenRecorder;
use image::ImageEncoder;
use std::path::PathBuf;
use winit::event_loop::ActiveEventLoop;

impl WindowApp {
    /// Starts recording to `path` (or a new default file), or says why not.
    pub(super) fn start_recording(&mut self, path: Option<PathBuf>) {
        let Some(g) = &self.graphics else {
            return;
        };
        // A page records its canvas.
        if let Some(started) = crate::platform::CanvasRecorder::start(&g.window) {
            match started {
                Ok(r) => {
                    let line = format!(
                        "recording the page to {} (downloaded when the recording stops)",
                        r.file_name()
                    );
                    self.report(Ok(line));
                    self.state.recording.active = Some(0.0);
                    self.canvas_recorder = Some(r);
                }
                Err(e) => self.report(Err(format!("cannot record: {e}"))),
            }
            self.state.mark_changed();
            return;
        }
        if !g.can_capture {
            self.report(Err(
                "this display's surface cannot be read back, so the window cannot record itself; `rprpr record` makes the same animation offscreen".into(),
            ));
            return;
        }
        let path = path
            .or_else(|| {
                let t = self.state.recording.target.trim();
                (!t.is_empty()).then(|| PathBuf::from(t))
            })
            .unwrap_or_else(|| crate::app::numbered::first_unused("rprpr-recording", "gif"));
        let (w, h) = (g.config.width, g.config.height);
        match ScreenRecorder::start(&path, w, h) {
            Ok(r) => {
                self.state.recording.message =
                    Some(format!("recording {w}x{h} to {}", path.display()));
                self.state.recording.active = Some(0.0);
                self.recorder = Some(r);
            }
            Err(e) => self.report(Err(format!("cannot record: {e}"))),
        }
        self.state.mark_changed();
    }

    /// Stops the recording; the file is completed in the background.
    pub(super) fn stop_recording(&mut self) {
        if let Some(r) = self.recorder.take() {
            self.state.recording.message = Some(format!("saving {} ...", r.path().display()));
            self.finishing.push(r.stop());
        }
        if let Some(mut r) = self.canvas_recorder.take() {
            self.state.recording.message = Some(format!("saving {} ...", r.file_name()));
            r.stop();
            self.canvas_finishing.push(r);
        }
        self.state.recording.active = None;
        self.state.mark_changed();
    }

    /// Shows an outcome in the controls and on the terminal.
    pub(super) fn report(&mut self, outcome: Result<String, String>) {
        if let Err(l) = &outcome
            && self.record_request.is_some()
        {
            self.record_failure.get_or_insert_with(|| l.clone());
        }
        crate::app::ui::tell(&mut self.state, outcome);
    }

    /// Collects finished recordings; closes the window after `--record-seconds` once all are
    /// written.
    pub(super) fn poll_recordings(&mut self, event_loop: &ActiveEventLoop) {
        let mut outcomes = Vec::new();
        self.finishing.retain_mut(|f| match f.poll() {
            Some(outcome) => {
                outcomes.push(outcome);
                false
            }
            None => true,
        });
        self.canvas_finishing.retain_mut(|r| match r.poll() {
            Some(outcome) => {
                outcomes.push(outcome);
                false
            }
            None => true,
        });
        // A recording that failed while it recorded.
        if let Some(outcome) = self.canvas_recorder.as_mut().and_then(|r| r.poll()) {
            self.canvas_recorder = None;
            self.state.recording.active = None;
            outcomes.push(outcome);
        }
        for task in std::mem::take(&mut self.screenshots) {
            match task.try_take() {
                Ok(done) => outcomes.push(
                    done.unwrap_or_else(|| Err("the screenshot could not be written".into())),
                ),
                Err(pending) => self.screenshots.push(pending),
            }
        }
        for o in outcomes {
            self.report(o);
        }
        if let Some(r) = &self.recorder {
            let limit = self.record_request.as_ref().and_then(|q| q.seconds);
            if limit.is_some_and(|s| r.elapsed() >= s) {
                self.stop_recording();
                self.quit_when_saved = true;
            }
        }
        if self.quit_when_saved && self.recorder.is_none() && self.finishing.is_empty() {
            event_loop.exit();
        }
    }
}

impl WindowApp {
    /// Whether a recording is running (the window's own or a page's).
    pub(super) fn is_recording(&self) -> bool {
        self.recorder.is_some() || self.canvas_recorder.is_some()
    }

    /// A page's recording: the controls' readout follows its whole seconds.
    pub(super) fn canvas_readout(&mut self) {
        if let Some(r) = &self.canvas_recorder {
            let seconds = r.elapsed().floor();
            if self.state.recording.active != Some(seconds) {
                self.state.recording.active = Some(seconds);
                self.state.mark_changed();
            }
        }
    }

    /// How long the event loop may sleep while a page records (until the readout's next whole
    /// second) or a stopped recording is being put together (looked at every 50 ms).
    pub(super) fn canvas_wait(&self) -> Option<crate::platform::Duration> {
        use crate::platform::Duration;
        if let Some(r) = &self.canvas_recorder {
            let t = r.elapsed();
            return Some(Duration::from_secs_f64(
                (t.floor() + 1.0 - t).clamp(0.01, 1.0),
            ));
        }
        (!self.canvas_finishing.is_empty()).then(|| Duration::from_millis(50))
    }
}

/// Writes the window's pixels (RGBA8, `w` x `h`) as `rprpr-screenshot-N.png` in the current
/// directory, in the background ([`crate::platform::spawn`]).
pub(super) fn save_screenshot(
    pixels: Option<Vec<u8>>,
    w: u32,
    h: u32,
) -> crate::platform::Task<Result<String, String>> {
    crate::platform::spawn(move || {
        let pixels = pixels.ok_or_else(|| {
            "this display's surface cannot be read back, so no screenshot was taken; `rprpr render --panel all --out FILE.png` draws the same window offscreen".to_string()
        })?;
        let path = crate::app::numbered::first_unused("rprpr-screenshot", "png");
        let mut png = Vec::new();
        image::codecs::png::PngEncoder::new(&mut png)
            .write_image(&pixels, w, h, image::ExtendedColorType::Rgba8)
            .map_err(|e| format!("cannot encode the screenshot: {e}"))?;
        // Whole or not at all, as every output of rprpr.
        crate::io::staged::write(&path, &png)
            .map_err(|e| format!("cannot write the screenshot {}: {e}", path.display()))?;
        Ok(format!("screenshot saved to {}", path.display()))
    })
}
