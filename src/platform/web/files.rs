//! Files in a page: saving is a download (a Blob and an `<a download>`), opening is the
//! browser's file picker (`<input type=file>`) or a file dropped on the page, the clipboard
//! is the browser's Clipboard API, and the page's own address and fragment make links.
//!
//! The browser answers later (a picked file's text, the clipboard's promise): the answers go
//! to the callbacks given, which leave them where the window looks each frame; nothing here
//! waits.

use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::JsCast;
use wasm_bindgen::JsValue;
use wasm_bindgen::closure::Closure;
use web_sys::js_sys;

/// How long a download's object URL is kept before it is let go, ms: revoking it at once can
/// cancel the download in some browsers.
const REVOKE_AFTER_MS: i32 = 60_000;

/// A JavaScript error as text.
pub(super) fn js_error(e: JsValue) -> String {
    e.as_string()
        .or_else(|| {
            e.dyn_ref::<js_sys::Error>()
                .map(|e| String::from(e.message()))
        })
        .unwrap_or_else(|| format!("{e:?}"))
}

fn document() -> Result<web_sys::Document, String> {
    web_sys::window()
        .and_then(|w| w.document())
        .ok_or_else(|| "the page has no document".to_string())
}

/// Offers `bytes` as a download named `file_name` of type `mime` (the browser saves it into
/// its downloads folder, or asks where).
pub fn download(file_name: &str, mime: &str, bytes: &[u8]) -> Result<(), String> {
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)
        .map_err(js_error)?;
    download_blob(&blob, file_name)
}

/// Offers `blob` as a download named `file_name` (a hidden `<a download>`, clicked): what
/// [`download`] does with bytes, and the screenshots and recordings with the canvas's blobs.
pub fn download_blob(blob: &web_sys::Blob, file_name: &str) -> Result<(), String> {
    let document = document()?;
    let url = web_sys::Url::create_object_url_with_blob(blob).map_err(js_error)?;
    let anchor = document
        .create_element("a")
        .map_err(js_error)?
        .dyn_into::<web_sys::HtmlAnchorElement>()
        .map_err(|_| "cannot make a link to download".to_string())?;
    anchor.set_href(&url);
    anchor.set_download(file_name);
    let _ = anchor.set_attribute("style", "display: none");
    let body = document.body().ok_or("the page has no body")?;
    body.append_child(&anchor).map_err(js_error)?;
    anchor.click();
    let _ = body.remove_child(&anchor);
    let revoke = Closure::once_into_js(move || {
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    if let Some(window) = web_sys::window() {
        let _ = window.set_timeout_with_callback_and_timeout_and_arguments_0(
            revoke.unchecked_ref(),
            REVOKE_AFTER_MS,
        );
    }
    Ok(())
}

/// Writes a file the person saves: in a page, a download named after `path`'s file name
/// (`write`, the native program's staged write, is not used). Returns the line the window
/// shows.
pub fn save_file(
    path: &std::path::Path,
    mime: &str,
    bytes: &[u8],
    _write: impl FnOnce(&std::path::Path, &[u8]) -> std::io::Result<()>,
) -> Result<String, String> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .filter(|n| !n.is_empty())
        .ok_or_else(|| format!("{} names no file to download as", path.display()))?;
    download(&name, mime, bytes).map_err(|e| format!("the browser refused the download: {e}"))?;
    Ok(format!(
        "downloaded as {name} (the browser's downloads folder)"
    ))
}

/// The page's address without its query and fragment (`location.origin` and `pathname`): what
/// a link to this page begins with.
pub fn page_address() -> Option<String> {
    let location = web_sys::window()?.location();
    Some(format!(
        "{}{}",
        location.origin().ok()?,
        location.pathname().ok()?
    ))
}

/// The page's fragment (`location.hash`, with its `#`), if it has one.
pub fn fragment() -> Option<String> {
    web_sys::window()?
        .location()
        .hash()
        .ok()
        .filter(|h| !h.is_empty())
}

/// Puts `text` on the clipboard through the browser's Clipboard API; `done` receives the
/// outcome once the browser has answered (a refusal says why). Returns `true`: the page copies
/// itself (natively the window's own clipboard does, and `false` comes back).
pub fn copy_text(text: &str, done: impl FnOnce(Result<(), String>) + 'static) -> bool {
    let clipboard = web_sys::window().and_then(|w| {
        let navigator = w.navigator();
        js_sys::Reflect::get(&navigator, &"clipboard".into())
            .ok()
            .filter(|c| !c.is_undefined() && !c.is_null())
            .map(|_| navigator.clipboard())
    });
    let Some(clipboard) = clipboard else {
        done(Err(
            "this browser gives the page no clipboard (a page served over plain http from another computer has none: serve it over https)".into(),
        ));
        return true;
    };
    let promise = clipboard.write_text(text);
    wasm_bindgen_futures::spawn_local(async move {
        let outcome = wasm_bindgen_futures::JsFuture::from(promise)
            .await
            .map(|_| ())
            .map_err(js_error);
        done(outcome);
    });
    true
}

/// What a picked or dropped file gave: its name and text, or why it was refused.
pub type Picked = Result<(String, String), String>;

/// Reads `file` as text, at most `limit` bytes (its size is checked before anything is read),
/// and hands the outcome to `done`.
fn read_file(file: web_sys::File, limit: u64, done: impl FnOnce(Picked) + 'static) {
    let name = file.name();
    let size = file.size();
    if !(size <= limit as f64) {
        done(Err(format!(
            "{name} is {size:.0} bytes, more than the {limit} bytes ({} MiB) a scene file may hold: is it the right file?",
            limit >> 20
        )));
        return;
    }
    let promise = file.text();
    wasm_bindgen_futures::spawn_local(async move {
        let outcome = match wasm_bindgen_futures::JsFuture::from(promise).await {
            Ok(text) => text
                .as_string()
                .map(|text| (name.clone(), text))
                .ok_or_else(|| format!("{name} gave no text")),
            Err(e) => Err(format!("cannot read {name}: {}", js_error(e))),
        };
        done(outcome);
    });
}

/// A picker's `change` and `cancel` listeners, kept until one of them has answered.
type Listeners = Rc<RefCell<Option<(Closure<dyn FnMut()>, Closure<dyn FnMut()>)>>>;

/// Removes a picker's listeners from `input` and drops them, on the next turn of the browser's
/// event loop (they are running when this is called).
fn release_later(input: &web_sys::HtmlInputElement, listeners: &Listeners) {
    let (input, listeners) = (input.clone(), listeners.clone());
    let release = Closure::once_into_js(move || {
        if let Some((change, cancel)) = listeners.borrow_mut().take() {
            let _ = input
                .remove_event_listener_with_callback("change", change.as_ref().unchecked_ref());
            let _ = input
                .remove_event_listener_with_callback("cancel", cancel.as_ref().unchecked_ref());
        }
    });
    if let Some(window) = web_sys::window() {
        let _ = window.set_timeout_with_callback(release.unchecked_ref());
    }
}

/// Shows the browser's file picker for files ending in `accept` (".toml"); `done` receives
/// the chosen file's name and text (at most `limit` bytes), or why there is none (the picker
/// was closed without a choice). Returns `true`: the page has a picker of its own (natively
/// the window shows its Open dialog, and `false` comes back).
pub fn pick_file(accept: &str, limit: u64, done: impl FnOnce(Picked) + 'static) -> bool {
    let input = document().and_then(|d| {
        d.create_element("input")
            .map_err(js_error)?
            .dyn_into::<web_sys::HtmlInputElement>()
            .map_err(|_| "cannot make a file picker".to_string())
    });
    let input = match input {
        Ok(input) => input,
        Err(e) => {
            done(Err(e));
            return true;
        }
    };
    input.set_type("file");
    input.set_accept(accept);
    // `change` when a file is chosen, `cancel` when the picker closes without one: whichever
    // comes first answers, once, and then lets both listeners go (on the next turn of the
    // browser's event loop: a listener cannot be dropped while it runs).
    let done = Rc::new(RefCell::new(Some(done)));
    let listeners: Listeners = Rc::default();
    let (on_change, on_cancel) = (done.clone(), done);
    let (picked, held) = (input.clone(), listeners.clone());
    let change = Closure::<dyn FnMut()>::new(move || {
        let Some(done) = on_change.borrow_mut().take() else {
            return;
        };
        match picked.files().and_then(|files| files.get(0)) {
            Some(file) => read_file(file, limit, done),
            None => done(Err("no file was chosen".into())),
        }
        release_later(&picked, &held);
    });
    let (picked, held) = (input.clone(), listeners.clone());
    let cancel = Closure::<dyn FnMut()>::new(move || {
        if let Some(done) = on_cancel.borrow_mut().take() {
            done(Err("no file was chosen; the scene is as it was".into()));
        }
        release_later(&picked, &held);
    });
    let _ = input.add_event_listener_with_callback("change", change.as_ref().unchecked_ref());
    let _ = input.add_event_listener_with_callback("cancel", cancel.as_ref().unchecked_ref());
    *listeners.borrow_mut() = Some((change, cancel));
    input.click();
    true
}

/// Opens files dropped on the page: `on_drop` receives each dropped file's name and text (at
/// most `limit` bytes, the first file of a drop), or why it was refused. Call it once.
pub fn watch_drops(limit: u64, on_drop: impl Fn(Picked) + 'static) {
    let Ok(document) = document() else {
        return;
    };
    // A drop needs `dragover` refused by the page, or the browser opens the file itself.
    let over = Closure::<dyn FnMut(web_sys::DragEvent)>::new(|event: web_sys::DragEvent| {
        event.prevent_default();
        if let Some(transfer) = event.data_transfer() {
            transfer.set_drop_effect("copy");
        }
    });
    let on_drop = Rc::new(on_drop);
    let drop = Closure::<dyn FnMut(web_sys::DragEvent)>::new(move |event: web_sys::DragEvent| {
        event.prevent_default();
        let file = event
            .data_transfer()
            .and_then(|t| t.files())
            .and_then(|files| files.get(0));
        let on_drop = on_drop.clone();
        match file {
            Some(file) => read_file(file, limit, move |picked| on_drop(picked)),
            None => on_drop(Err(
                "what was dropped is not a file: drop a scene file (.toml)".into(),
            )),
        }
    });
    let _ = document.add_event_listener_with_callback("dragover", over.as_ref().unchecked_ref());
    let _ = document.add_event_listener_with_callback("drop", drop.as_ref().unchecked_ref());
    over.forget();
    drop.forget();
}
