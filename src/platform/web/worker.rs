//! The page's web worker for heavy jobs: `worker.js`, beside `index.html`, loads a second
//! instance of this module and answers each message `{id, job, input}` with `{id, output}`
//! (from the module's exported `run_job`) or `{id, error}`. The worker starts once the page's
//! first frame is on the screen (or with the first job, if that comes sooner) and serves
//! every job, in order.
//!
//! Where the browser cannot start the worker, or it fails to load (`worker.js` missing from
//! the site, module workers unsupported), every job still runs: on the page's own thread, as
//! [`super::spawn`]'s work does.

use super::Slot;
use std::cell::RefCell;
use std::collections::HashMap;
use wasm_bindgen::JsCast;
use wasm_bindgen::JsValue;
use wasm_bindgen::closure::Closure;

/// The worker script, relative to the page.
const SCRIPT: &str = "./worker.js";

/// A job sent to the worker and not yet answered: enough to run it here if the worker fails.
struct Pending {
    job: &'static str,
    input: String,
    run: fn(&str, &str) -> String,
    slot: Slot<String>,
}

/// The running worker and the jobs it owes answers for.
struct Running {
    worker: web_sys::Worker,
    pending: HashMap<u32, Pending>,
    next_id: u32,
    /// Kept alive for as long as the worker may call them.
    _on_message: Closure<dyn FnMut(web_sys::MessageEvent)>,
    _on_error: Closure<dyn FnMut(web_sys::Event)>,
}

enum Worker {
    NotStarted,
    Running(Running),
    /// It could not start or failed: jobs run on the page's thread.
    Unavailable,
}

thread_local! {
    static WORKER: RefCell<Worker> = const { RefCell::new(Worker::NotStarted) };
}

/// Starts the worker now, if it has not started, so that the first job does not wait while
/// the worker loads and compiles the module (seconds on a slow machine).
pub(super) fn start_early() {
    WORKER.with_borrow_mut(|state| {
        if matches!(state, Worker::NotStarted) {
            *state = started();
        }
    });
}

/// The worker started, or why not (said on the console).
fn started() -> Worker {
    match start() {
        Ok(running) => Worker::Running(running),
        Err(why) => {
            super::log(&format!(
                "no web worker ({why}); heavy work runs on the page's thread"
            ));
            Worker::Unavailable
        }
    }
}

/// Sends a job to the worker, starting it first if need be; its answer lands in `slot`. Gives
/// `input` back where there is no worker, for the caller to run the job itself.
pub(super) fn post(
    job: &'static str,
    input: String,
    run: fn(&str, &str) -> String,
    slot: Slot<String>,
) -> Result<(), String> {
    WORKER.with_borrow_mut(|state| {
        if matches!(state, Worker::NotStarted) {
            *state = started();
        }
        let Worker::Running(running) = state else {
            return Err(input);
        };
        let id = running.next_id;
        running.next_id = running.next_id.wrapping_add(1);
        let message = js_sys::Object::new();
        let set = |key: &str, value: JsValue| js_sys::Reflect::set(&message, &key.into(), &value);
        let sent = set("id", id.into())
            .and_then(|_| set("job", job.into()))
            .and_then(|_| set("input", input.as_str().into()))
            .and_then(|_| running.worker.post_message(&message));
        if sent.is_err() {
            return Err(input);
        }
        running.pending.insert(
            id,
            Pending {
                job,
                input,
                run,
                slot,
            },
        );
        Ok(())
    })
}

/// Starts `worker.js` as a module worker, with its message and error handlers.
fn start() -> Result<Running, String> {
    let options = web_sys::WorkerOptions::new();
    options.set_type(web_sys::WorkerType::Module);
    let worker = web_sys::Worker::new_with_options(SCRIPT, &options)
        .map_err(|e| format!("{SCRIPT} could not be started: {e:?}"))?;
    let on_message = Closure::<dyn FnMut(web_sys::MessageEvent)>::new(answered);
    let on_error = Closure::<dyn FnMut(web_sys::Event)>::new(failed);
    worker.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
    worker.set_onerror(Some(on_error.as_ref().unchecked_ref()));
    Ok(Running {
        worker,
        pending: HashMap::new(),
        next_id: 0,
        _on_message: on_message,
        _on_error: on_error,
    })
}

/// The worker's answer `{id, output}` or `{id, error}`: into the job's slot.
fn answered(event: web_sys::MessageEvent) {
    let data = event.data();
    let get = |key: &str| js_sys::Reflect::get(&data, &key.into()).ok();
    let Some(id) = get("id").and_then(|v| v.as_f64()) else {
        return;
    };
    let output = get("output").and_then(|v| v.as_string());
    let Some(pending) = WORKER.with_borrow_mut(|state| match state {
        Worker::Running(running) => running.pending.remove(&(id as u32)),
        _ => None,
    }) else {
        return;
    };
    if output.is_none() {
        let error = get("error").and_then(|v| v.as_string()).unwrap_or_default();
        web_sys::console::error_1(
            &format!(
                "rprpr: the {} job failed in the web worker: {error}",
                pending.job
            )
            .into(),
        );
    }
    if let Ok(mut slot) = pending.slot.lock() {
        *slot = Some(output);
    }
}

/// The worker could not load or broke down: it is let go, and the jobs it owed run here.
fn failed(event: web_sys::Event) {
    event.prevent_default();
    let owed = WORKER.with_borrow_mut(|state| {
        let owed = match state {
            Worker::Running(running) => {
                running.worker.terminate();
                std::mem::take(&mut running.pending)
            }
            _ => HashMap::new(),
        };
        *state = Worker::Unavailable;
        owed
    });
    super::log(&format!(
        "the web worker ({SCRIPT}) failed to load or stopped; heavy work runs on the page's thread"
    ));
    let mut owed: Vec<(u32, Pending)> = owed.into_iter().collect();
    owed.sort_by_key(|(id, _)| *id);
    for (_, job) in owed {
        let output = (job.run)(job.job, &job.input);
        if let Ok(mut slot) = job.slot.lock() {
            *slot = Some(Some(output));
        }
    }
}
