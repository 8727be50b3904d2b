//! The page's pictures of itself, each offered as a download: Screenshot is the canvas's own
//! PNG (the browser encodes it), and a recording is the canvas's video stream through the
//! browser's MediaRecorder (WebM where the browser writes it). Where the browser has no
//! MediaRecorder, recording says that it needs the native program.
//!
//! Natively the window reads its frames back from the GPU and writes the files itself
//! (`app::window::recording`, `app::screen_recorder`); `native.rs` has the same names, which
//! answer `None` there.

use super::files::{download_blob, js_error};
use std::cell::{Cell, RefCell};
use std::rc::Rc;
use wasm_bindgen::JsCast;
use wasm_bindgen::JsValue;
use wasm_bindgen::closure::Closure;
use web_sys::js_sys;
use winit::platform::web::WindowExtWebSys;
use winit::window::Window;

/// The page does not read its frames back from the GPU (a readback there completes only on
/// the browser's event loop): it takes screenshots and records from its canvas instead.
pub const READS_FRAMES_BACK: bool = false;

/// Why the page cannot record itself: this browser has no MediaRecorder.
pub const NO_MEDIA_RECORDER: &str = "this browser has no MediaRecorder, so the page cannot record itself: recording needs the native program (`rprpr window`, then Ctrl R, records its window; `rprpr record --preset NAME --out FILE.gif` records a scene offscreen)";

/// Frames a second the canvas's stream offers the recorder (at most: an unchanged canvas
/// gives none).
const FRAMES_PER_SECOND: f64 = 30.0;

/// Video types tried in order; the first the browser's MediaRecorder writes is used.
const VIDEO_TYPES: &[(&str, &str)] = &[
    ("video/webm;codecs=vp9", "webm"),
    ("video/webm;codecs=vp8", "webm"),
    ("video/webm", "webm"),
    ("video/mp4", "mp4"),
];

thread_local! {
    /// Screenshots and recordings offered so far: the next file's number.
    static SCREENSHOTS: Cell<u32> = const { Cell::new(0) };
    static RECORDINGS: Cell<u32> = const { Cell::new(0) };
}

fn next(counter: &'static std::thread::LocalKey<Cell<u32>>) -> u32 {
    counter.with(|c| {
        let n = c.get().saturating_add(1);
        c.set(n);
        n
    })
}

fn canvas(window: &Window) -> Result<web_sys::HtmlCanvasElement, String> {
    window
        .canvas()
        .ok_or_else(|| "the page's canvas is gone".to_string())
}

/// Screenshot: the canvas as it is now, downloaded as `rprpr-screenshot-N.png`. Call it once
/// the frame is drawn and presented, in the same task: the browser copies the canvas at once
/// and encodes the PNG later, then the download starts. Returns the line the window shows
/// (`Some` always: a page takes its screenshots this way).
pub fn screenshot_canvas(window: &Window) -> Option<Result<String, String>> {
    Some(screenshot(window))
}

fn screenshot(window: &Window) -> Result<String, String> {
    let canvas = canvas(window)?;
    let name = format!("rprpr-screenshot-{}.png", next(&SCREENSHOTS));
    let file_name = name.clone();
    let encoded = Closure::once_into_js(move |blob: Option<web_sys::Blob>| {
        let outcome = match blob {
            Some(blob) => download_blob(&blob, &file_name),
            None => Err("the browser could not encode the canvas as a PNG".into()),
        };
        if let Err(e) = outcome {
            web_sys::console::error_1(&format!("rprpr: screenshot {file_name}: {e}").into());
        }
    });
    canvas
        .to_blob_with_type(encoded.unchecked_ref(), "image/png")
        .map_err(|e| format!("cannot take a screenshot of the page: {}", js_error(e)))?;
    Ok(format!("screenshot downloaded as {name}"))
}

/// What a stopped recording has come to, set by the recorder's events.
type Outcome = Rc<RefCell<Option<Result<String, String>>>>;

/// A recording of the page's canvas with the browser's MediaRecorder: the video arrives in
/// chunks while it records, and once it stops the whole file is offered as a download.
pub struct CanvasRecorder {
    recorder: web_sys::MediaRecorder,
    stream: web_sys::MediaStream,
    file_name: String,
    started: web_time::Instant,
    outcome: Outcome,
    // The recorder's event handlers, kept while it may call them.
    _on_data: Closure<dyn FnMut(web_sys::BlobEvent)>,
    _on_stop: Closure<dyn FnMut()>,
    _on_error: Closure<dyn FnMut(web_sys::Event)>,
}

impl CanvasRecorder {
    /// Starts recording the window's canvas to `rprpr-recording-N.webm` (`.mp4` where the
    /// browser writes only that), or says why not: a browser without MediaRecorder gets
    /// [`NO_MEDIA_RECORDER`]. `Some` always: a page records this way.
    pub fn start(window: &Window) -> Option<Result<CanvasRecorder, String>> {
        Some(Self::begin(window))
    }

    fn begin(window: &Window) -> Result<CanvasRecorder, String> {
        let page = web_sys::window().ok_or("the page has no window")?;
        let has_recorder = js_sys::Reflect::get(&page, &JsValue::from_str("MediaRecorder"))
            .is_ok_and(|v| v.is_function());
        if !has_recorder {
            return Err(NO_MEDIA_RECORDER.into());
        }
        let canvas = canvas(window)?;
        let stream = canvas
            .capture_stream_with_frame_request_rate(FRAMES_PER_SECOND)
            .map_err(|e| format!("cannot record the page's canvas: {}", js_error(e)))?;
        let chosen = VIDEO_TYPES
            .iter()
            .find(|(mime, _)| web_sys::MediaRecorder::is_type_supported(mime));
        let recorder = match chosen {
            Some((mime, _)) => {
                let options = web_sys::MediaRecorderOptions::new();
                options.set_mime_type(mime);
                web_sys::MediaRecorder::new_with_media_stream_and_media_recorder_options(
                    &stream, &options,
                )
            }
            None => web_sys::MediaRecorder::new_with_media_stream(&stream),
        }
        .map_err(|e| format!("the browser's MediaRecorder refused: {}", js_error(e)))?;
        let (mime, extension) = chosen.copied().unwrap_or(("video/webm", "webm"));
        let file_name = format!("rprpr-recording-{}.{extension}", next(&RECORDINGS));

        let chunks: Rc<RefCell<Vec<web_sys::Blob>>> = Rc::default();
        let outcome: Outcome = Rc::default();
        let on_data = {
            let chunks = chunks.clone();
            Closure::<dyn FnMut(web_sys::BlobEvent)>::new(move |event: web_sys::BlobEvent| {
                if let Some(blob) = event.data()
                    && blob.size() > 0.0
                {
                    chunks.borrow_mut().push(blob);
                }
            })
        };
        let on_stop = {
            let (chunks, outcome, file_name) = (chunks.clone(), outcome.clone(), file_name.clone());
            Closure::<dyn FnMut()>::new(move || {
                let parts = js_sys::Array::new();
                for blob in chunks.borrow_mut().drain(..) {
                    parts.push(&blob);
                }
                let result = if parts.length() == 0 {
                    Err(format!(
                        "the recording {file_name} holds no video (the browser recorded nothing)"
                    ))
                } else {
                    let options = web_sys::BlobPropertyBag::new();
                    options.set_type(mime.split(';').next().unwrap_or(mime));
                    web_sys::Blob::new_with_blob_sequence_and_options(&parts, &options)
                        .map_err(js_error)
                        .and_then(|video| {
                            download_blob(&video, &file_name)?;
                            Ok(format!(
                                "recording downloaded as {file_name} ({:.1} MB)",
                                video.size() / 1e6
                            ))
                        })
                };
                outcome.borrow_mut().get_or_insert(result);
            })
        };
        let on_error = {
            let outcome = outcome.clone();
            Closure::<dyn FnMut(web_sys::Event)>::new(move |_: web_sys::Event| {
                outcome
                    .borrow_mut()
                    .get_or_insert(Err("the browser's MediaRecorder failed".into()));
            })
        };
        recorder.set_ondataavailable(Some(on_data.as_ref().unchecked_ref()));
        recorder.set_onstop(Some(on_stop.as_ref().unchecked_ref()));
        recorder.set_onerror(Some(on_error.as_ref().unchecked_ref()));
        // Chunks every second, so that the recorder does not hold the whole video itself.
        recorder
            .start_with_time_slice(1000)
            .map_err(|e| format!("the browser's MediaRecorder cannot start: {}", js_error(e)))?;
        Ok(CanvasRecorder {
            recorder,
            stream,
            file_name,
            started: web_time::Instant::now(),
            outcome,
            _on_data: on_data,
            _on_stop: on_stop,
            _on_error: on_error,
        })
    }

    /// The file it downloads when it stops.
    pub fn file_name(&self) -> &str {
        &self.file_name
    }

    /// Seconds since it started.
    pub fn elapsed(&self) -> f64 {
        self.started.elapsed().as_secs_f64()
    }

    /// Stops recording; the file is put together and downloaded once the browser has handed
    /// over the last of the video ([`CanvasRecorder::poll`] then says so).
    pub fn stop(&mut self) {
        if let Err(e) = self.recorder.stop() {
            self.outcome
                .borrow_mut()
                .get_or_insert(Err(format!("cannot stop the recording: {}", js_error(e))));
        }
        for track in self.stream.get_tracks().iter() {
            if let Ok(track) = track.dyn_into::<web_sys::MediaStreamTrack>() {
                track.stop();
            }
        }
    }

    /// What the recording came to, once it has (downloaded, or failed); `None` while it
    /// records or is being put together.
    pub fn poll(&mut self) -> Option<Result<String, String>> {
        self.outcome.borrow_mut().take()
    }
}
