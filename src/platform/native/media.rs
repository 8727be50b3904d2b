//! The window's pictures of itself, natively: the window reads its frames back from the GPU and
//! writes screenshots and recordings itself (`app::window::recording`, `app::screen_recorder`).
//! The page's way, through its canvas (`web/media.rs`), has the same names, which answer
//! `None` here.

use winit::window::Window;

/// The window reads its frames back from the GPU (for screenshots and recordings).
pub const READS_FRAMES_BACK: bool = true;

/// Natively there is no canvas to take a screenshot of: `None`, and the window writes the
/// frame it read back.
pub fn screenshot_canvas(_window: &Window) -> Option<Result<String, String>> {
    None
}

/// A recording of a page's canvas, which natively never exists (the window records its frames
/// through `ScreenRecorder`).
pub enum CanvasRecorder {}

impl CanvasRecorder {
    /// Natively `None`: the window records its frames itself.
    pub fn start(_window: &Window) -> Option<Result<CanvasRecorder, String>> {
        None
    }

    /// The file it downloads when it stops.
    pub fn file_name(&self) -> &str {
        match *self {}
    }

    /// Seconds since it started.
    pub fn elapsed(&self) -> f64 {
        match *self {}
    }

    /// Stops recording.
    pub fn stop(&mut self) {
        match *self {}
    }

    /// What the recording came to, once it has.
    pub fn poll(&mut self) -> Option<Result<String, String>> {
        match *self {}
    }
}
