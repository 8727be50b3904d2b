//! Where the window's controls draw each of their texts, for a preset at a window size, before
//! and after clicks on named texts: the same egui code the window runs, replayed headless (the
//! replay the window tests use, `tests/it/common/controls.rs`). The browser tests use it to find
//! a button in the page's canvas, which has no DOM of its own to query.
//!
//! ```text
//! cargo run --release --example controls_layout -- PRESET WIDTHxHEIGHT [TEXT ...]
//! ```
//!
//! `PRESET` is a preset's name (`rprpr presets`), a scene file (`FILE.toml`, as Ctrl S saves
//! it), or `none` for the state the window opens with when it is given none.
//!
//! Prints one JSON document per line: the texts at the start (`"after": null`), then after each
//! click on `TEXT` (once any plan it started has been made), each text with its rectangle
//! `[left, top, right, bottom]` in window pixels at scale factor 1.

#[path = "../tests/it/common/controls.rs"]
mod controls;

use controls::{Controls, DrawnText};
use rprpr::app::AppState;
use std::process::ExitCode;
use std::time::{Duration, Instant};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (preset, size, clicks) = match args.as_slice() {
        [preset, size, clicks @ ..] => (preset, size, clicks),
        _ => {
            eprintln!("usage: controls_layout PRESET|FILE.toml|none WIDTHxHEIGHT [TEXT ...]");
            return ExitCode::from(2);
        }
    };
    let Some((w, h)) = size
        .split_once('x')
        .and_then(|(w, h)| Some((w.parse::<u32>().ok()?, h.parse::<u32>().ok()?)))
    else {
        eprintln!("controls_layout: the size '{size}' is not WIDTHxHEIGHT, e.g. 1280x800");
        return ExitCode::from(2);
    };
    // `none` is the state the window opens with when given no preset.
    let mut state = AppState::default();
    if preset != "none" {
        let scene = if preset.ends_with(".toml") {
            rprpr::scene::read(std::path::Path::new(preset))
        } else {
            rprpr::scene::presets::preset(preset)
        };
        let scene = match scene {
            Ok(scene) => scene,
            Err(e) => {
                eprintln!("controls_layout: {e}");
                return ExitCode::from(2);
            }
        };
        if let Err(e) = state.open_scene(&scene) {
            eprintln!("controls_layout: the preset {preset} does not open: {e}");
            return ExitCode::from(1);
        }
    }
    let mut controls = Controls::new(state, w, h);
    print(None, controls.texts());
    for text in clicks {
        let Some(target) = controls.texts().iter().find(|t| &t.text == text).cloned() else {
            eprintln!("controls_layout: the controls draw no text '{text}'");
            return ExitCode::from(1);
        };
        controls.click(target.centre());
        let clicked = Instant::now();
        // A plan is made in the background: run frames, as the window does, until it is in.
        let until = Instant::now() + Duration::from_secs(60);
        while controls.texts().iter().any(|t| t.text == "planning ...") && Instant::now() < until {
            std::thread::sleep(Duration::from_millis(10));
            controls.frame(Vec::new());
        }
        let took = clicked.elapsed();
        controls.settle();
        print(Some(text), controls.texts());
        eprintln!("controls_layout: '{text}' answered in {took:.2?}");
    }
    ExitCode::SUCCESS
}

/// One line of JSON: what was clicked, and every text drawn after it.
fn print(after: Option<&str>, texts: &[DrawnText]) {
    let texts: Vec<serde_json::Value> = texts
        .iter()
        .map(|t| serde_json::json!({ "text": t.text, "rect": t.rect }))
        .collect();
    println!("{}", serde_json::json!({ "after": after, "texts": texts }));
}
