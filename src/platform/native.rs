//! The native program: threads, blocking on futures, a window of its own.

mod files;
mod media;

pub use files::*;
pub use media::*;

use super::Task;
use std::future::Future;
use std::thread::JoinHandle;
use winit::window::WindowAttributes;

/// The backends `BackendPreference::Auto` tries, in order: Vulkan (Mesa's lavapipe where there
/// is no GPU), then GL.
pub const AUTO_BACKENDS: &[wgpu::Backends] = &[wgpu::Backends::VULKAN, wgpu::Backends::GL];

/// The logical pixels of a scroll (a touchpad reports pixels, a wheel lines) that count as one
/// line of a wheel: one 10 % zoom step.
pub const WHEEL_PIXELS_PER_LINE: f64 = 40.0;

/// A thread running the work.
pub(super) struct Inner<T>(JoinHandle<T>);

impl<T: Send + 'static> Inner<T> {
    pub(super) fn is_finished(&self) -> bool {
        self.0.is_finished()
    }

    pub(super) fn try_take(self) -> Result<Option<T>, Self> {
        if self.0.is_finished() {
            Ok(self.wait())
        } else {
            Err(self)
        }
    }

    pub(super) fn wait(self) -> Option<T> {
        self.0.join().ok()
    }
}

/// Runs `work` on a thread of its own; its result is taken from the [`Task`].
pub fn spawn<T: Send + 'static>(work: impl FnOnce() -> T + Send + 'static) -> Task<T> {
    Task(Inner(std::thread::spawn(work)))
}

/// Runs `run(job, &input)` on a thread of its own (the page runs it in a web worker instead,
/// where `run` is reached through the module's exported job runner).
pub fn spawn_job(job: &'static str, input: String, run: fn(&str, &str) -> String) -> Task<String> {
    spawn(move || run(job, &input))
}

/// Waits for `future` on this thread (the headless renderer and the command line).
pub fn block_on<F: Future>(future: F) -> F::Output {
    pollster::block_on(future)
}

/// `future`'s output now: natively the thread waits for it, so `later` is never called (on the
/// web, where nothing may wait, `None` comes back and `later` receives the output once it is
/// ready).
pub fn now_or_later<F: Future + 'static>(
    future: F,
    _later: impl FnOnce(F::Output) + 'static,
) -> Option<F::Output> {
    Some(pollster::block_on(future))
}

/// Calls `then` on a thread of its own once `requested()` is true (checked ten times a
/// second): how an interruption reaches a window that sleeps in its event loop.
pub fn watch(requested: fn() -> bool, then: impl FnOnce() + Send + 'static) {
    std::thread::spawn(move || {
        while !requested() {
            std::thread::sleep(std::time::Duration::from_millis(100));
        }
        then();
    });
}

/// A wgpu instance for `desc`'s backends.
pub async fn instance(desc: wgpu::InstanceDescriptor) -> wgpu::Instance {
    wgpu::Instance::new(desc)
}

/// The window's attributes: 1600x900 logical pixels, or `size` physical pixels if given.
pub fn window_attributes(base: WindowAttributes, size: Option<[u32; 2]>) -> WindowAttributes {
    let attributes = base
        .with_inner_size(winit::dpi::LogicalSize::new(1600.0, 900.0))
        .with_min_inner_size(winit::dpi::LogicalSize::new(320.0, 200.0));
    match size {
        Some([w, h]) => attributes.with_inner_size(winit::dpi::PhysicalSize::new(w, h)),
        None => attributes,
    }
}

/// Runs `app` until its window closes and gives it back (on the web the loop runs on after
/// this returns, and `None` comes back).
pub fn run_app<T: 'static, A: winit::application::ApplicationHandler<T>>(
    event_loop: winit::event_loop::EventLoop<T>,
    mut app: A,
) -> Result<Option<A>, winit::error::EventLoopError> {
    event_loop.run_app(&mut app)?;
    Ok(Some(app))
}

/// Says that a frame was presented (the web page marks its first; natively nothing to do).
pub fn frame_presented() {}

/// Shows an error that stops the window where a person sees it: natively the command returns
/// it and prints it, so there is nothing more to do here.
pub fn show_fatal_error(_message: &str) {}

/// Where messages for a person go: the terminal.
pub fn log(message: &str) {
    eprintln!("rprpr: {message}");
}
