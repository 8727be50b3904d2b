//! The web page: one thread, no waiting, no files; the window is a canvas filling the page.
//!
//! The page (`web/index.html`, built by `scripts/web`) holds `<canvas id="rprpr">` and an
//! element for messages; the program draws into the canvas and writes a fatal error, or a
//! panic, into the page as text as well as to the console.

mod files;
mod media;
mod worker;

pub use files::*;
pub use media::*;

use super::Task;
use std::cell::Cell;
use std::future::Future;
use std::sync::{Arc, Mutex};
use wasm_bindgen::JsCast;
use winit::platform::web::WindowAttributesExtWebSys;
use winit::window::WindowAttributes;

/// The backends `BackendPreference::Auto` tries, in order: the browser's WebGPU, then WebGL2
/// (through wgpu's GL backend) where the browser hands out no WebGPU adapter.
pub const AUTO_BACKENDS: &[wgpu::Backends] = &[wgpu::Backends::BROWSER_WEBGPU, wgpu::Backends::GL];

/// What to do when the browser hands out no adapter.
pub const NO_ADAPTER_ADVICE: &str = "This browser offers neither WebGPU nor WebGL2, or has them turned off (look for \"hardware acceleration\" or \"WebGL\" in its settings); a current Chrome, Edge, Firefox or Safari runs the page, and so does the native program";

/// The logical pixels of a scroll that count as one line of a wheel (one 10 % zoom step):
/// browsers report a mouse wheel's notch as 100 CSS pixels (Chromium, Edge, Safari), and a
/// touchpad in smaller steps.
pub const WHEEL_PIXELS_PER_LINE: f64 = 100.0;

/// Work for the page: a closure run on the page's one thread when its result is first asked
/// for, or a job running in the web worker, whose answer lands in a slot.
pub(super) enum Inner<T> {
    Deferred(Box<dyn FnOnce() -> T + Send>),
    InWorker(Slot<T>),
}

/// Where a worker's answer lands: `Some(Some(output))`, or `Some(None)` if the job failed.
pub(super) type Slot<T> = Arc<Mutex<Option<Option<T>>>>;

impl<T: Send + 'static> Inner<T> {
    pub(super) fn is_finished(&self) -> bool {
        match self {
            Inner::Deferred(_) => true,
            Inner::InWorker(slot) => slot.lock().map(|s| s.is_some()).unwrap_or(true),
        }
    }

    pub(super) fn try_take(self) -> Result<Option<T>, Self> {
        match self {
            Inner::Deferred(work) => Ok(Some(work())),
            Inner::InWorker(slot) => {
                let answer = slot.lock().ok().and_then(|mut s| s.take());
                match answer {
                    Some(output) => Ok(output),
                    None => Err(Inner::InWorker(slot)),
                }
            }
        }
    }

    pub(super) fn wait(self) -> Option<T> {
        match self {
            Inner::Deferred(work) => Some(work()),
            // Nothing may wait in a page: a job not yet answered is given up.
            Inner::InWorker(slot) => slot.lock().ok().and_then(|mut s| s.take()).flatten(),
        }
    }
}

/// Keeps `work` until its result is asked for ([`Task::try_take`]), then runs it on the page's
/// thread: the frame that started it is drawn first, the page then waits for the work.
pub fn spawn<T: Send + 'static>(work: impl FnOnce() -> T + Send + 'static) -> Task<T> {
    Task(Inner::Deferred(Box::new(work)))
}

/// Runs `run(job, &input)` in the page's web worker (`worker.js`, which loads a second
/// instance of this module and calls its `run_job`), so that the page keeps drawing while it
/// works. Where the browser cannot start the worker, or the worker fails to load, the job runs
/// on the page's thread instead, as [`spawn`]'s work does.
pub fn spawn_job(job: &'static str, input: String, run: fn(&str, &str) -> String) -> Task<String> {
    let slot: Slot<String> = Arc::new(Mutex::new(None));
    match worker::post(job, input, run, slot.clone()) {
        Ok(()) => Task(Inner::InWorker(slot)),
        Err(input) => spawn(move || run(job, &input)),
    }
}

/// Nothing may wait in a page: `future` runs on the browser's event loop and `later` receives
/// its output; `None` comes back at once.
pub fn now_or_later<F: Future + 'static>(
    future: F,
    later: impl FnOnce(F::Output) + 'static,
) -> Option<F::Output> {
    wasm_bindgen_futures::spawn_local(async move { later(future.await) });
    None
}

/// A page receives no signals, so there is nothing to watch for.
pub fn watch(_requested: fn() -> bool, _then: impl FnOnce() + Send + 'static) {}

/// A wgpu instance for `desc`'s backends, without WebGPU where the browser offers no WebGPU
/// adapter (Chromium without WebGPU has `navigator.gpu` but no adapter, and an instance with
/// WebGPU would then never try WebGL2).
pub async fn instance(desc: wgpu::InstanceDescriptor) -> wgpu::Instance {
    wgpu::util::new_instance_with_webgpu_detection(desc).await
}

/// The window's attributes: the page's `<canvas id="rprpr">` (or a new canvas added to the
/// page), sized by the page's style sheet; the browser's own handling of keys and the wheel
/// is left out. `size` is the native window's and does not apply.
pub fn window_attributes(base: WindowAttributes, _size: Option<[u32; 2]>) -> WindowAttributes {
    let canvas = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("rprpr"))
        .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok());
    let append = canvas.is_none();
    base.with_canvas(canvas)
        .with_append(append)
        .with_prevent_default(true)
        .with_focusable(true)
}

/// Starts `app` on the browser's event loop; this returns at once, with `None`, while the
/// loop runs on (natively the app comes back when its window closes).
pub fn run_app<T: 'static, A: winit::application::ApplicationHandler<T> + 'static>(
    event_loop: winit::event_loop::EventLoop<T>,
    app: A,
) -> Result<Option<A>, winit::error::EventLoopError> {
    use winit::platform::web::EventLoopExtWebSys;
    event_loop.spawn_app(app);
    Ok(None)
}

thread_local! {
    static PRESENTED: Cell<bool> = const { Cell::new(false) };
}

/// Marks the page ready (`document.documentElement.dataset.rprpr = "ready"`, which tests wait
/// for) when the first frame is presented, and says on the console how long that took; then
/// starts the web worker, which loads while the page is looked at.
pub fn frame_presented() {
    if PRESENTED.replace(true) {
        return;
    }
    worker::start_early();
    let Some(window) = web_sys::window() else {
        return;
    };
    if let Some(root) = window.document().and_then(|d| d.document_element())
        && let Some(root) = root.dyn_ref::<web_sys::HtmlElement>()
    {
        let _ = root.dataset().set("rprpr", "ready");
    }
    if let Some(performance) = window.performance() {
        log(&format!(
            "first frame presented {:.0} ms after navigation",
            performance.now()
        ));
    }
}

/// Shows `message` in the page, in place of the canvas, and on the console; the page is
/// marked `data-rprpr="error"`.
pub fn show_fatal_error(message: &str) {
    web_sys::console::error_1(&format!("rprpr: {message}").into());
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    if let Some(root) = document.document_element()
        && let Some(root) = root.dyn_ref::<web_sys::HtmlElement>()
    {
        let _ = root.dataset().set("rprpr", "error");
    }
    let shown = match document.get_element_by_id("rprpr-message") {
        Some(element) => Some(element),
        None => document.create_element("pre").ok().inspect(|element| {
            element.set_id("rprpr-message");
            if let Some(body) = document.body() {
                let _ = body.append_child(element);
            }
        }),
    };
    if let Some(element) = shown {
        element.set_text_content(Some(message));
        let _ = element.set_attribute("class", "shown");
    }
    if let Some(canvas) = document.get_element_by_id("rprpr") {
        let _ = canvas.set_attribute("class", "hidden");
    }
}

/// Where messages for a person go: the browser's console.
pub fn log(message: &str) {
    web_sys::console::log_1(&format!("rprpr: {message}").into());
}

/// Sends panics to the console (with `console_error_panic_hook`'s stack) and into the page;
/// the page keeps the first, which is the cause (winit's handlers run on after a panic and
/// may panic again, on a `RefCell` the first left borrowed).
pub fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        console_error_panic_hook::hook(info);
        if PANIC_SHOWN.replace(true) {
            return;
        }
        show_fatal_error(&format!(
            "rprpr stopped: {info}\n\nThis is a bug; please report it with the browser's console output. Reloading the page starts again."
        ));
    }));
}

/// The value of `name` in the page's query string (`index.html?preset=NAME`), if given.
pub fn query(name: &str) -> Option<String> {
    let search = web_sys::window()?.location().search().ok()?;
    web_sys::UrlSearchParams::new_with_str(&search)
        .ok()?
        .get(name)
}

thread_local! {
    /// A panic is already shown on the page.
    static PANIC_SHOWN: Cell<bool> = const { Cell::new(false) };
}
