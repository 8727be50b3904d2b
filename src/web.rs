//! The web page's entry point: what `rprpr window` is natively. `scripts/web` builds the crate
//! for `wasm32-unknown-unknown`; the page (`web/index.html`) calls [`start`] once the module
//! is loaded, and the page's web worker (`web/worker.js`, a second instance of the module)
//! calls [`run_job`] for the heavy work the window hands it (the planner).
//!
//! The page is the window: the same [`AppState`], renderer and controls, started by
//! [`crate::app::window::run`] on a canvas filling the page. `index.html?preset=NAME` opens a
//! preset (`rprpr presets` lists them); `?state=NAME` keeps one of the window's timed states
//! going (as `rprpr render --state` names them), for measuring the page's frame times.

use crate::app::AppState;
use crate::app::window::WindowOptions;
use crate::render::BackendPreference;
use wasm_bindgen::prelude::wasm_bindgen;

pub mod probe;

/// Starts the page: a panic or an error that stops the window is shown on the page (and on
/// the console), never a blank canvas. (Not the module's automatic start: the web worker
/// loads the same module and must not open a window.)
#[wasm_bindgen]
pub fn start() {
    crate::platform::install_panic_hook();
    let state = match initial_state() {
        Ok(state) => state,
        Err(message) => {
            crate::platform::show_fatal_error(&message);
            return;
        }
    };
    let workload = match workload() {
        Ok(workload) => workload,
        Err(message) => {
            crate::platform::show_fatal_error(&message);
            return;
        }
    };
    let options = WindowOptions {
        verbose: true,
        workload,
        ..WindowOptions::default()
    };
    if let Err(e) = crate::app::window::run(state, BackendPreference::Auto, options) {
        crate::platform::show_fatal_error(&e.to_string());
    }
}

/// Runs a background job in the web worker: [`crate::app::jobs::run`].
#[wasm_bindgen]
pub fn run_job(job: &str, input: &str) -> String {
    crate::app::jobs::run(job, input)
}

/// The state the page opens with: the preset named in the query string, else the paper's
/// design.
fn initial_state() -> Result<AppState, String> {
    let mut state = AppState::new(crate::model::Design::default());
    if let Some(name) = crate::platform::query("preset") {
        let scene = crate::scene::presets::preset(&name).map_err(|_| {
            let names: Vec<&str> = crate::scene::presets::PRESETS
                .iter()
                .map(|(n, _)| *n)
                .collect();
            format!(
                "index.html?preset={name} names no preset. The presets are: {}. Leave out ?preset=... for the paper's design.",
                names.join(", ")
            )
        })?;
        state
            .open_scene(&scene)
            .map_err(|e| format!("the preset {name} cannot be opened: {e}"))?;
    }
    open_linked_scene(&mut state);
    Ok(state)
}

/// Opens the scene of a link (`index.html#scene=...`, [`crate::scene::link`]). A link that
/// cannot be opened leaves the state as it was (the preset, or the paper's design) and says why
/// in the status line, as a refused Ctrl O does, and on the console.
fn open_linked_scene(state: &mut AppState) {
    let fragment = crate::platform::fragment().unwrap_or_default();
    let Some(code) = crate::scene::link::code_in_fragment(&fragment) else {
        return;
    };
    let opened = crate::scene::link::decode(code, "link")
        .map_err(|e| e.to_string())
        .and_then(|scene| {
            state
                .open_scene(&scene)
                .map_err(|e| format!("the link's scene cannot be opened: {e}"))
        });
    if let Err(e) = opened {
        let line = format!("cannot open the link: {e}");
        crate::platform::log(&line);
        state.recording.message = Some(line);
        state.mark_changed();
    }
}

/// The window state named by `?state=NAME`, kept going frame after frame (`scripts/web-bench`
/// times the page's frames in it); none without the parameter.
fn workload() -> Result<Option<crate::app::workload::WindowState>, String> {
    use crate::app::workload::WindowState;
    let Some(name) = crate::platform::query("state") else {
        return Ok(None);
    };
    WindowState::named(&name).map(Some).ok_or_else(|| {
        let names: Vec<&str> = WindowState::ALL.iter().map(|s| s.name()).collect();
        format!(
            "index.html?state={name} names no window state. The states are: {}. Leave out ?state=... for the page as a person uses it.",
            names.join(", ")
        )
    })
}
