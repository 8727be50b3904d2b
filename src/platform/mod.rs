//! What differs between the native program and the web page, in one place: the clock, work
//! that runs beside the window, waiting for the GPU's futures, the event loop's start, the
//! window's attributes (a canvas filling the page), and how a fatal error and the first frame
//! are announced. Everything else (the state, the renderer, the views, the shaders, the
//! controls) is the same code on both.
//!
//! `native.rs` serves every target but `wasm32`, `web.rs` the browser. Both offer the same
//! functions with the same signatures, which the shared code calls; this module re-exports
//! whichever applies. The native side adds `block_on` (the command line and the headless
//! renderer wait for the GPU), the web side what only a page has (`install_panic_hook`,
//! `query`).
//!
//! Heavy work the window starts (the planner) goes through [`spawn_job`]: a named job with its
//! input and output as text, so that the page can run it in a web worker (`web/worker.js`, a
//! second instance of the same module, calling `run_job` in `src/web.rs`) while natively it
//! runs on a thread. The platform layer imports nothing of the crate (it sits below `render` and
//! `app`), but may name wgpu and winit types.

#[cfg(not(target_arch = "wasm32"))]
mod native;
#[cfg(target_arch = "wasm32")]
mod web;

#[cfg(not(target_arch = "wasm32"))]
pub use native::*;
#[cfg(target_arch = "wasm32")]
pub use web::*;

/// The clock of the window: `std::time::Instant` natively, the browser's `performance.now()`
/// on the web (where `std::time::Instant::now()` panics). winit's `ControlFlow` takes it.
pub use web_time::{Duration, Instant};

/// The result of work started with [`spawn`], collected later without blocking the window.
pub struct Task<T>(Inner<T>);

impl<T: Send + 'static> Task<T> {
    /// Whether the result can be taken without waiting.
    pub fn is_finished(&self) -> bool {
        self.0.is_finished()
    }

    /// The result if the work is done (`None` if it panicked), else the task back. Natively
    /// this never blocks; on the web the work runs now, on the page's one thread.
    pub fn try_take(self) -> Result<Option<T>, Self> {
        self.0.try_take().map_err(Task)
    }

    /// Waits for the result (natively, the thread is joined; on the web the work runs now).
    /// `None` if the work panicked.
    pub fn wait(self) -> Option<T> {
        self.0.wait()
    }
}

impl<T> std::fmt::Debug for Task<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Task")
    }
}
