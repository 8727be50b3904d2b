//! The native program: threads, blocking on futures, a window of its own.

mod files;
mod media;

pub use files::*;
pub use media::*;

use super::Task;
use std::future::Future;
use std::thread::JoinHandle;
use winit::window::WindowAttributes;

/// The operating systems whose graphics differ: what wgpu draws with there, and what a person
/// does when it finds nothing to draw with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Os {
    /// Linux and the other Unixes (Vulkan; Mesa where there is no GPU).
    Unix,
    /// Windows (DirectX 12, or Vulkan).
    Windows,
    /// macOS (Metal: it has no Vulkan of its own, and its OpenGL is deprecated).
    MacOs,
}

/// The system this program was built for.
pub const OS: Os = if cfg!(target_os = "windows") {
    Os::Windows
} else if cfg!(target_os = "macos") {
    Os::MacOs
} else {
    Os::Unix
};

/// The backends `BackendPreference::Auto` tries on `os`, in order: the system's own first
/// (wgpu's primary backend there), then GL.
pub const fn backends_for(os: Os) -> &'static [wgpu::Backends] {
    match os {
        Os::Unix => &[wgpu::Backends::VULKAN, wgpu::Backends::GL],
        Os::Windows => &[
            wgpu::Backends::DX12,
            wgpu::Backends::VULKAN,
            wgpu::Backends::GL,
        ],
        Os::MacOs => &[wgpu::Backends::METAL, wgpu::Backends::GL],
    }
}

/// What to do on `os` when no adapter is found.
pub const fn no_adapter_advice(os: Os) -> &'static str {
    match os {
        Os::Unix => {
            "On a machine without a GPU install Mesa's software drivers: `apt-get install -y mesa-vulkan-drivers libvulkan1` (Vulkan/lavapipe), or `libegl1 libegl-mesa0 libgl1-mesa-dri` (GL/llvmpipe)"
        }
        Os::Windows => {
            "Update the graphics driver (from the maker of the GPU, or Windows Update): rprpr needs DirectX 12, Vulkan or OpenGL 3.3; in a virtual machine, turn on its 3D acceleration"
        }
        Os::MacOs => {
            "rprpr draws with Metal, which needs macOS 10.13 (High Sierra) or later on a Mac from 2012 or later"
        }
    }
}

/// The backends `BackendPreference::Auto` tries here, in order ([`backends_for`]): Vulkan on
/// Linux (Mesa's lavapipe where there is no GPU), DirectX 12 then Vulkan on Windows, Metal on
/// macOS; then GL.
pub const AUTO_BACKENDS: &[wgpu::Backends] = backends_for(OS);

/// What to do here when no adapter is found ([`no_adapter_advice`]).
pub const NO_ADAPTER_ADVICE: &str = no_adapter_advice(OS);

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

#[cfg(test)]
mod tests {
    use super::*;

    /// Every system's chain, each tested here on whichever system builds it: the system's own
    /// backend first, GL last, and advice that fits it.
    #[test]
    fn each_system_tries_its_own_backend_first_then_gl() {
        use wgpu::Backends as B;
        assert_eq!(backends_for(Os::Unix), &[B::VULKAN, B::GL]);
        assert_eq!(backends_for(Os::Windows), &[B::DX12, B::VULKAN, B::GL]);
        assert_eq!(backends_for(Os::MacOs), &[B::METAL, B::GL]);
        assert!(no_adapter_advice(Os::Unix).contains("apt-get install"));
        assert!(no_adapter_advice(Os::Windows).contains("driver"));
        assert!(!no_adapter_advice(Os::Windows).contains("apt-get"));
        assert!(no_adapter_advice(Os::MacOs).contains("Metal"));
        assert!(!no_adapter_advice(Os::MacOs).contains("apt-get"));
        assert_eq!(AUTO_BACKENDS, backends_for(OS));
        #[cfg(target_os = "linux")]
        assert_eq!(OS, Os::Unix);
    }
}
