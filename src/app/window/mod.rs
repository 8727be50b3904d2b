//! The interactive window: winit events in, the views and egui's controls out, drawn only when
//! something changed or a simulation runs. Survives resizing to zero, minimising, moving
//! between screens of different scale, and lost or outdated surfaces.

mod graphics;
mod recording;
mod touch;

use super::capture::FrameCapture;
use super::frame;
use super::input::Pointer;
use super::screen_recorder::{FinishingRecording, ScreenRecorder};
use super::state::AppState;
use super::touch::Touches;
use super::ui::WindowRequest;
use crate::platform::{Duration, Instant};
use crate::render::BackendPreference;
use graphics::{Graphics, acquire, over_controls, release_freed_memory, surface_size};
use recording::save_screenshot;
use std::cell::RefCell;
use std::path::PathBuf;
use std::rc::Rc;
use winit::application::ApplicationHandler;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop, OwnedDisplayHandle};
use winit::window::{Fullscreen, WindowId};

/// Why the window could not run.
#[derive(Debug, thiserror::Error)]
pub enum WindowError {
    /// No display server to open a window on.
    #[error(
        "no display found ({0}); the interactive window needs one. Without a display, `rprpr render --out FILE.png` draws the same pictures and `rprpr record --preset NAME --out FILE.gif` records a scene (see `rprpr render --help`, `rprpr record --help`)"
    )]
    NoDisplay(String),
    /// The GPU could not be set up for the window.
    #[error("cannot draw into the window: {0}")]
    Graphics(String),
    /// The recording asked for with `--record` failed (the window ran, the file is missing).
    #[error("the recording asked for with --record failed: {0}")]
    Recording(String),
}

/// A recording asked for on the command line: `rprpr window --record FILE`.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordRequest {
    /// Where to.
    pub path: PathBuf,
    /// Stop after this many seconds, then close the window once the file is written.
    pub seconds: Option<f64>,
}

/// Options of [`run`] beyond the state.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct WindowOptions {
    /// Initial drawing area in physical pixels (default 1600x900 logical).
    pub size: Option<[u32; 2]>,
    /// Say which adapter is used.
    pub verbose: bool,
    /// Start recording at once.
    pub record: Option<RecordRequest>,
    /// Keep this window state going, a frame each redraw, drawing without pause (the page's
    /// `?state=NAME`, for measuring its frame times; see [`crate::app::workload`]).
    pub workload: Option<crate::app::workload::WindowState>,
}

struct WindowApp {
    state: AppState,
    pointer: Pointer,
    /// The fingers on the window (touch gestures).
    touches: Touches,
    graphics: Option<Graphics>,
    display: OwnedDisplayHandle,
    preference: BackendPreference,
    last_tick: Instant,
    drawn_revision: Option<u64>,
    error: Option<WindowError>,
    fullscreen: bool,
    verbose: bool,
    last_cursor: Option<[f32; 2]>,
    /// What a press at `last_cursor` would do, as a mouse cursor over the views (computed once
    /// per pointer event, not per frame).
    hover_icon: Option<egui::CursorIcon>,
    /// The last cursor icon handed to winit that `--verbose` has printed ("rprpr: cursor
    /// Grab"): a bare X server has no cursor theme to show its shape, so the tests read the
    /// request instead.
    cursor_said: Option<egui::CursorIcon>,
    size: Option<[u32; 2]>,
    recorder: Option<ScreenRecorder>,
    finishing: Vec<FinishingRecording>,
    /// In a page: the canvas being recorded (the browser's MediaRecorder), and those stopped
    /// and being put together into their downloads.
    canvas_recorder: Option<crate::platform::CanvasRecorder>,
    canvas_finishing: Vec<crate::platform::CanvasRecorder>,
    record_request: Option<RecordRequest>,
    /// Close the window once every recording is written (`--record-seconds`).
    quit_when_saved: bool,
    /// The command line's recording has yet to start.
    record_pending: bool,
    /// Screenshots being written (F12).
    screenshots: Vec<crate::platform::Task<Result<String, String>>>,
    /// The first recording failure while a `--record` was asked for: the exit status is 1.
    record_failure: Option<String>,
    /// Frames in a row that showed drafts of changing fields (said with --verbose once the
    /// fields are drawn in full again).
    draft_frames: usize,
    /// The origin of the renderer's clock ([`crate::render::Renderer::set_clock`]).
    started: Instant,
    /// When the drafts on the screen are due to be drawn in full: a frame must be drawn then,
    /// input or not.
    settle_at: Option<Instant>,
    /// Wakes the event loop (in a page, when the GPU has answered).
    proxy: winit::event_loop::EventLoopProxy<Wake>,
    /// In a page, while the GPU is being asked for: where its answer lands.
    connecting: Option<Connecting>,
    /// When egui asked to be drawn again after a delay (a scene file being read looks again
    /// every 50 ms): a frame must be drawn then, input or not.
    egui_due: Option<Instant>,
    /// A window state kept going frame after frame ([`WindowOptions::workload`]).
    workload: Option<crate::app::workload::Workload>,
}

/// Opens the window on `state` and runs until it is closed.
pub fn run(
    state: AppState,
    preference: BackendPreference,
    options: WindowOptions,
) -> Result<(), WindowError> {
    let WindowOptions {
        size,
        verbose,
        record,
        workload,
    } = options;
    let mut state = state;
    let workload = workload.map(|w| crate::app::workload::Workload::enter(w, &mut state));
    let has_display = ["DISPLAY", "WAYLAND_DISPLAY"]
        .iter()
        .any(|v| std::env::var_os(v).is_some_and(|s| !s.is_empty()));
    if !has_display && cfg!(all(unix, not(target_os = "macos"))) {
        return Err(WindowError::NoDisplay(
            "DISPLAY and WAYLAND_DISPLAY are not set".into(),
        ));
    }
    let event_loop = EventLoop::<Wake>::with_user_event()
        .build()
        .map_err(|e| WindowError::NoDisplay(e.to_string()))?;
    let proxy = event_loop.create_proxy();
    crate::platform::watch(crate::io::interrupt::requested, move || {
        let _ = proxy.send_event(Wake::Interrupted);
    });
    let app = WindowApp {
        state,
        pointer: Pointer::default(),
        touches: Touches::default(),
        graphics: None,
        display: event_loop.owned_display_handle(),
        preference,
        last_tick: Instant::now(),
        drawn_revision: None,
        error: None,
        fullscreen: false,
        verbose,
        last_cursor: None,
        hover_icon: None,
        cursor_said: None,
        size,
        recorder: None,
        finishing: Vec::new(),
        canvas_recorder: None,
        canvas_finishing: Vec::new(),
        record_pending: record.is_some(),
        record_request: record,
        quit_when_saved: false,
        screenshots: Vec::new(),
        record_failure: None,
        draft_frames: 0,
        started: Instant::now(),
        settle_at: None,
        egui_due: None,
        proxy: event_loop.create_proxy(),
        connecting: None,
        workload,
    };
    // Natively the window comes back when it is closed; in a page it runs on in the browser's
    // event loop, and says what stops it on the page itself.
    let Some(mut app) = crate::platform::run_app(event_loop, app)
        .map_err(|e| WindowError::Graphics(e.to_string()))?
    else {
        return Ok(());
    };
    match (app.error.take(), app.record_failure.take()) {
        (Some(e), _) => Err(e),
        (None, Some(failure)) => Err(WindowError::Recording(failure)),
        (None, None) => Ok(()),
    }
}

/// What wakes the event loop from outside it.
#[derive(Debug, Clone, Copy)]
enum Wake {
    /// A SIGINT or SIGTERM arrived while a file was being written (see `io::interrupt`), which
    /// only set a flag: the window must close once it sees it. The signal handler may only set
    /// a flag, and an idle window sleeps in the event loop, so [`crate::platform::watch`]
    /// looks at the flag and sends this. (While nothing is being written a signal ends the
    /// process at once, as everywhere in rprpr.)
    Interrupted,
    /// In a page: the GPU, asked for in `resumed`, has answered (into `connecting`).
    Connected,
}

/// Where the GPU's answer lands while a page waits for it.
type Connecting = Rc<RefCell<Option<Result<Graphics, WindowError>>>>;

impl WindowApp {
    fn redraw(&mut self, event_loop: &ActiveEventLoop) {
        let now = Instant::now();
        let dt = (now - self.last_tick).as_secs_f64();
        self.last_tick = now;
        self.state.tick(dt);
        if let Some(w) = &mut self.workload {
            w.advance(&mut self.state);
        }
        let Some(g) = &mut self.graphics else {
            return;
        };
        // Order matters to wgpu: configure only while no frame is held, acquire, then lay out
        // for the size of the texture actually acquired, draw, present.
        let size = surface_size(g.window.inner_size(), g.gpu.max_texture_side());
        if size[0] == 0 || size[1] == 0 {
            // Minimised: nothing to draw into, and no draft to settle until it is restored
            // (its first frame then draws the fields in full).
            self.settle_at = None;
            return;
        }
        if g.needs_configure || [g.config.width, g.config.height] != size {
            [g.config.width, g.config.height] = size;
            g.surface.configure(&g.gpu.device, &g.config);
            g.needs_configure = false;
            // A readback buffer of the old size is no longer needed.
            if self.recorder.is_none() {
                g.capture = None;
            }
            release_freed_memory(&g.gpu);
        }
        let Some(texture) = acquire(g) else {
            g.window.request_redraw();
            return;
        };
        let (width, height) = (texture.texture.width(), texture.texture.height());
        let scale = g.window.scale_factor() as f32;
        g.layout = frame::layout_scaled(&self.state, width, height, scale);
        let input = g.egui_state.take_egui_input(&g.window);
        let (mut output, requests) =
            frame::run_ui(&g.egui_ctx, &mut self.state, &g.layout, input, scale);
        // Over the views the pointer shows what a press there would do.
        if let (Some(pos), Some(icon)) = (self.last_cursor, self.hover_icon)
            && !over_controls(g, pos)
        {
            output.platform_output.cursor_icon = icon;
        }
        let cursor = output.platform_output.cursor_icon;
        if self.verbose && self.cursor_said != Some(cursor) {
            self.cursor_said = Some(cursor);
            eprintln!("rprpr: cursor {cursor:?}");
        }
        g.egui_layer.update_textures(&g.gpu, &output.textures_delta);
        let textures_delta = output.textures_delta.clone();
        let platform = output.platform_output.clone();
        g.egui_state.handle_platform_output(&g.window, platform);
        let repaint_delay = output
            .viewport_output
            .get(&egui::ViewportId::ROOT)
            .map(|v| v.repaint_delay);
        let repaint_soon = repaint_delay.is_some_and(|d| d.is_zero());
        // A delay of a second or less is a request to look again soon; egui's "never" is
        // Duration::MAX.
        self.egui_due = repaint_delay
            .filter(|d| !d.is_zero() && *d <= Duration::from_secs(1))
            .map(|d| Instant::now() + d);
        let mut toggle_recording = false;
        let mut screenshot = false;
        for request in requests {
            match request {
                WindowRequest::ToggleFullscreen => {
                    // From what winit reports now: a page's full screen may have been left
                    // with Escape (the browser's own way out), which no key here saw.
                    self.fullscreen = g.window.fullscreen().is_none();
                    g.window
                        .set_fullscreen(self.fullscreen.then_some(Fullscreen::Borderless(None)));
                    // Without a window manager (a bare X server) the request changes nothing
                    // on the screen: `--verbose` says what winit now reports, for the tests.
                    if self.verbose {
                        let on = |b: bool| if b { "on" } else { "off" };
                        eprintln!(
                            "rprpr: full screen {} (winit reports it {})",
                            on(self.fullscreen),
                            on(g.window.fullscreen().is_some())
                        );
                    }
                }
                WindowRequest::Quit => event_loop.exit(),
                WindowRequest::ToggleRecording => toggle_recording = true,
                WindowRequest::Screenshot => screenshot = true,
            }
        }
        // The UI may have changed the layout (time plots, UI scale).
        g.layout = frame::layout_scaled(&self.state, width, height, scale);
        let renderer = &g.renderer;
        g.layout
            .panels
            .retain(|(p, _)| *p == crate::render::Panel::Controls || renderer.has_view(*p));
        let view = g.frame_view(&texture.texture);
        let frame = self.state.frame();
        // A recording or a screenshot keeps every frame in full.
        g.renderer
            .allow_drafts(self.recorder.is_none() && !screenshot);
        g.renderer
            .set_clock(now.duration_since(self.started).as_secs_f64());
        match g
            .renderer
            .render(&g.gpu, &texture.texture, &view, &frame, &g.layout)
        {
            Ok(mut encoder) => {
                let background = g.renderer.clear_colour();
                match g.layout.rect_of(crate::render::Panel::Controls) {
                    Some(rect) => g.egui_layer.paint_region(
                        &g.gpu,
                        &g.egui_ctx,
                        &mut encoder,
                        &texture.texture,
                        &view,
                        output,
                        rect,
                        background,
                    ),
                    None => g.egui_layer.paint(
                        &g.gpu,
                        &g.egui_ctx,
                        &mut encoder,
                        &view,
                        [width, height],
                        output,
                    ),
                }
                let (w, h) = (width, height);
                let recording_due = self
                    .recorder
                    .as_ref()
                    .is_some_and(|r| r.due() && r.fits(w, h));
                let capturing = g.can_capture && (recording_due || screenshot);
                if capturing {
                    let format = g.config.format;
                    if !g.capture.as_ref().is_some_and(|c| c.fits(w, h)) {
                        g.capture = Some(FrameCapture::new(&g.gpu, w, h, format));
                    }
                    if let Some(c) = &g.capture {
                        c.copy(&mut encoder, &texture.texture);
                    }
                }
                g.gpu.queue.submit([encoder.finish()]);
                let pixels = if capturing {
                    g.capture.as_ref().and_then(|c| c.read(&g.gpu))
                } else {
                    None
                };
                let shot_pixels = if screenshot { pixels.clone() } else { None };
                if recording_due && let (Some(r), Some(pixels)) = (&mut self.recorder, pixels) {
                    r.offer(pixels);
                }
                if self.recorder.is_none() {
                    g.capture = None;
                }
                g.window.pre_present_notify();
                g.gpu.queue.present(texture);
                crate::platform::frame_presented();
                // A page's screenshot is its canvas, taken once the frame is on it.
                if screenshot {
                    let shot = match crate::platform::screenshot_canvas(&g.window) {
                        Some(outcome) => crate::platform::spawn(move || outcome),
                        None => save_screenshot(shot_pixels, w, h),
                    };
                    self.screenshots.push(shot);
                }
            }
            Err(e) => {
                eprintln!("rprpr: cannot draw the frame: {e}");
                // The frame is not presented: give it back before the surface may change.
                drop(texture);
            }
        }
        g.egui_layer.free_textures(&textures_delta);
        self.drawn_revision = Some(self.state.revision());
        // A draft on the screen is drawn in full once its field has settled: a frame is due
        // then (`about_to_wait`).
        self.settle_at = g
            .renderer
            .drafts_settle_at()
            .map(|t| self.started + Duration::from_secs_f64(t.max(0.0)));
        if repaint_soon || self.state.is_animating() || self.workload.is_some() {
            g.window.request_redraw();
        }
        if self.settle_at.is_some() {
            self.draft_frames += 1;
        } else if self.draft_frames > 0 {
            if self.verbose {
                eprintln!(
                    "rprpr: the fields were drawn as drafts for {} frames while they changed, then in full",
                    self.draft_frames
                );
            }
            self.draft_frames = 0;
        }
        let resized = self
            .recorder
            .as_ref()
            .is_some_and(|r| !r.fits(g.config.width, g.config.height));
        if resized {
            self.stop_recording();
            self.state.recording.message =
                Some("the window was resized, so the recording ended; saving it".into());
        }
        if let Some(r) = &self.recorder {
            // Whole seconds: the controls are repainted only when the readout changes.
            let seconds = r.elapsed().floor();
            if self.state.recording.active != Some(seconds) {
                self.state.recording.active = Some(seconds);
                self.state.mark_changed();
            }
        }
        self.canvas_readout();
        if toggle_recording {
            if self.is_recording() {
                self.stop_recording();
            } else {
                self.start_recording(None);
            }
        }
        if self.record_pending
            && let Some(request) = self.record_request.as_ref()
        {
            self.record_pending = false;
            let path = request.path.clone();
            self.start_recording(Some(path));
            if self.recorder.is_none() {
                // It could not start: say so and close, as a script expects.
                self.quit_when_saved = true;
            }
        }
        self.poll_recordings(event_loop);
    }

    fn pointer_position(_g: &Graphics, position: winit::dpi::PhysicalPosition<f64>) -> [f32; 2] {
        [position.x as f32, position.y as f32].map(|v| v.clamp(-1e6, 1e6))
    }
}

impl WindowApp {
    /// The GPU is here (or could not be had): lay the window out, or stop with the reason.
    fn connected(&mut self, event_loop: &ActiveEventLoop, outcome: Result<Graphics, WindowError>) {
        match outcome {
            Ok(mut g) => {
                let scale = g.window.scale_factor() as f32;
                g.layout =
                    frame::layout_scaled(&self.state, g.config.width, g.config.height, scale);
                // In a page, a scene file dropped on it opens (natively: DroppedFile below).
                let window = g.window.clone();
                crate::app::ui::watch_drops(&g.egui_ctx, move || window.request_redraw());
                g.window.request_redraw();
                self.graphics = Some(g);
            }
            Err(e) => self.fail(event_loop, e),
        }
    }

    /// Stops the window with `e` (the command returns it; a page shows it).
    fn fail(&mut self, event_loop: &ActiveEventLoop, e: WindowError) {
        crate::platform::show_fatal_error(&e.to_string());
        self.error = Some(e);
        event_loop.exit();
    }
}

impl ApplicationHandler<Wake> for WindowApp {
    /// An interruption: close; `Drop` completes (or, interrupted, removes) what is being
    /// written, and the command exits with 128 + the signal. In a page: the GPU answered.
    fn user_event(&mut self, event_loop: &ActiveEventLoop, event: Wake) {
        match event {
            Wake::Interrupted => event_loop.exit(),
            Wake::Connected => {
                let outcome = self.connecting.take().and_then(|c| c.borrow_mut().take());
                if let Some(outcome) = outcome {
                    self.connected(event_loop, outcome);
                }
            }
        }
    }

    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.graphics.is_some() || self.connecting.is_some() {
            return;
        }
        let window = match self.create_window(event_loop) {
            Ok(w) => w,
            Err(e) => return self.fail(event_loop, e),
        };
        let connect =
            Graphics::connect(window, self.display.clone(), self.preference, self.verbose);
        // Natively the GPU is here at once; a page hears from it later, through `user_event`.
        let slot: Connecting = Rc::default();
        let (later, proxy) = (slot.clone(), self.proxy.clone());
        let deliver = move |outcome| {
            *later.borrow_mut() = Some(outcome);
            let _ = proxy.send_event(Wake::Connected);
        };
        match crate::platform::now_or_later(connect, deliver) {
            Some(outcome) => self.connected(event_loop, outcome),
            None => self.connecting = Some(slot),
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        let Some(g) = &mut self.graphics else {
            return;
        };
        let response = g.egui_state.on_window_event(&g.window, &event);
        let before = self.state.revision();
        let pointer_event = matches!(
            event,
            WindowEvent::CursorMoved { .. }
                | WindowEvent::CursorLeft { .. }
                | WindowEvent::MouseInput { .. }
                | WindowEvent::MouseWheel { .. }
        );
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::RedrawRequested => {
                self.redraw(event_loop);
                return;
            }
            WindowEvent::Resized(_) | WindowEvent::ScaleFactorChanged { .. } => {
                g.window.request_redraw()
            }
            WindowEvent::CursorMoved { position, .. } => {
                let pos = Self::pointer_position(g, position);
                if !self.touches.is_active() {
                    self.pointer.moved(&mut self.state, &g.layout, pos);
                }
                self.last_cursor = Some(pos);
            }
            WindowEvent::CursorLeft { .. } => self.last_cursor = None,
            WindowEvent::MouseInput {
                state: ElementState::Pressed,
                button: MouseButton::Left,
                ..
            } => {
                // Decided at the press's own position (egui's idea of the pointer may be a
                // frame old): only the controls' area and egui's popups and windows are egui's.
                if let Some(pos) = self.last_cursor
                    && !over_controls(g, pos)
                    && !self.touches.is_active()
                {
                    self.pointer.press(&mut self.state, &g.layout, pos);
                    g.window.request_redraw();
                }
            }
            WindowEvent::MouseInput {
                state: ElementState::Released,
                button: MouseButton::Left,
                ..
            } if !self.touches.is_active() => {
                self.pointer.release();
                g.window.request_redraw();
            }
            WindowEvent::Touch(touch) => touch::handle(
                &mut self.touches,
                &mut self.pointer,
                &mut self.state,
                g,
                &touch,
            ),
            WindowEvent::MouseWheel { delta, .. } => {
                if let Some(pos) = self.last_cursor
                    && !over_controls(g, pos)
                {
                    let lines = match delta {
                        MouseScrollDelta::LineDelta(_, y) => y,
                        // Pixels (a touchpad's, or a browser's for a wheel) in logical
                        // pixels, so that a notch zooms as much at any scale factor.
                        MouseScrollDelta::PixelDelta(p) => {
                            (p.y / (g.window.scale_factor()
                                * crate::platform::WHEEL_PIXELS_PER_LINE))
                                as f32
                        }
                    };
                    self.pointer.scroll(&mut self.state, &g.layout, pos, lines);
                }
            }
            WindowEvent::DroppedFile(path) => {
                // Read on a thread of its own, as Ctrl O's: the window never freezes on it.
                crate::app::ui::begin_open(&g.egui_ctx, &mut self.state, &path);
                g.window.request_redraw();
            }
            _ => {}
        }
        // Pointer events may change what a press would do (a drag began or ended, the joint
        // point moved): the cursor follows, with a redraw when it changes.
        if pointer_event {
            let icon = self
                .last_cursor
                .and_then(|pos| self.pointer.cursor(&self.state, &g.layout, pos));
            if icon != self.hover_icon {
                self.hover_icon = icon;
                g.window.request_redraw();
            }
        }
        if response.repaint || self.state.revision() != before {
            g.window.request_redraw();
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        // Idle costs nothing: wait for events unless something animates or records.
        let animating = self.state.is_animating();
        event_loop.set_control_flow(ControlFlow::Wait);
        self.poll_recordings(event_loop);
        if let Some(r) = &self.recorder {
            if r.due() {
                if let Some(g) = &self.graphics {
                    g.window.request_redraw();
                }
            } else {
                let wait = Duration::from_secs_f64(r.until_due());
                event_loop.set_control_flow(ControlFlow::WaitUntil(Instant::now() + wait));
            }
        } else if !self.finishing.is_empty() {
            let wait = Duration::from_millis(50);
            event_loop.set_control_flow(ControlFlow::WaitUntil(Instant::now() + wait));
        }
        if let Some(wait) = self.canvas_wait() {
            event_loop.set_control_flow(ControlFlow::WaitUntil(Instant::now() + wait));
        }
        if let Some(g) = &self.graphics
            && (animating || self.drawn_revision != Some(self.state.revision()))
        {
            g.window.request_redraw();
        }
        // Drafts on the screen: wake up when they are due to be drawn in full; and when egui
        // asked to be drawn again.
        let due = match (self.settle_at, self.egui_due) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        };
        if let (Some(at), Some(g)) = (due, &self.graphics) {
            if Instant::now() >= at {
                g.window.request_redraw();
            } else {
                let until = match event_loop.control_flow() {
                    ControlFlow::WaitUntil(t) => t.min(at),
                    _ => at,
                };
                event_loop.set_control_flow(ControlFlow::WaitUntil(until));
            }
        }
    }
}

impl Drop for WindowApp {
    /// Closing the window while recording keeps the recording: it is completed first.
    fn drop(&mut self) {
        if let Some(r) = self.recorder.take() {
            self.finishing.push(r.stop());
        }
        for f in self.finishing.drain(..) {
            match f.wait() {
                Ok(line) | Err(line) => eprintln!("rprpr: {line}"),
            }
        }
        for task in self.screenshots.drain(..) {
            match task.wait() {
                Some(Ok(line)) | Some(Err(line)) => eprintln!("rprpr: {line}"),
                None => eprintln!("rprpr: a screenshot could not be written"),
            }
        }
    }
}
