//! Lecture-hall robustness of the real window, under Xvfb with real X requests and key events
//! (`xdotool`): 200 random resizes (1x1 and larger than the screen among them), minimise and
//! restore, full screen on and off, Ctrl + fifty times and Ctrl - fifty times, every preset in
//! turn with Page Down. Afterwards the window is alive, still redraws, draws its text as
//! `rprpr render` does, printed no wgpu error, and its resident memory is back near its level.

use crate::common::xsession;

use std::time::Duration;
use xsession::{XSession, differing_outside_controls, render_png};

/// A small deterministic generator (the storm is the same every run).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self, below: u32) -> u32 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 33) % u64::from(below)) as u32
    }
}

#[test]
fn the_window_survives_a_lecture_hall_storm() {
    let x = XSession::start("storm", 1920, 1080);
    let mut window = x.open(&["--preset", "encircle-lambda-pi", "--size", "1280x720"]);
    let id = window.id.clone();
    let before = window.resident_mb();
    let mut peak = before;

    let mut rng = Lcg(2026);
    for i in 0..200 {
        let (w, h) = match i {
            20 => (1, 1),
            60 => (1, 900),
            100 => (6000, 3500), // larger than the screen
            140 => (17000, 600), // wider than any texture may be
            _ => (200 + rng.next(2200), 150 + rng.next(1300)),
        };
        x.xdotool(&["windowsize", &id, &w.to_string(), &h.to_string()]);
        std::thread::sleep(Duration::from_millis(if i % 20 == 0 { 400 } else { 25 }));
        if i % 20 == 0 {
            peak = peak.max(window.resident_mb());
            assert!(
                window.alive(),
                "the window died after resize {i} to {w}x{h}"
            );
        }
    }
    x.xdotool(&["windowsize", &id, "1280", "720"]);
    std::thread::sleep(Duration::from_millis(500));

    // Minimise and restore (what a window manager does: unmap, map), full screen on and off.
    x.xdotool(&["windowunmap", &id]);
    std::thread::sleep(Duration::from_millis(300));
    x.xdotool(&["windowmap", &id]);
    // A window manager gives the restored window the focus back.
    x.xdotool(&["windowfocus", "--sync", &id]);
    std::thread::sleep(Duration::from_millis(300));
    x.key(&window, "F11");
    std::thread::sleep(Duration::from_millis(300));
    x.key(&window, "F11");
    x.xdotool(&["windowsize", &id, "1280", "720"]);

    // The largest text and back.
    for _ in 0..50 {
        x.xdotool(&["key", "ctrl+plus"]);
    }
    for _ in 0..50 {
        x.xdotool(&["key", "ctrl+minus"]);
    }
    x.key(&window, "ctrl+0");
    // Every preset in turn, back to the first one.
    for _ in 0..7 {
        x.key(&window, "Next");
        std::thread::sleep(Duration::from_millis(150));
    }
    assert!(window.alive(), "the window died in the storm");

    // It still redraws, with its text: the picture is what `render --panel all` draws for the
    // state it saves.
    std::thread::sleep(Duration::from_millis(800));
    let saved = x.save_scene(&window);
    assert_eq!(
        saved.name, "encircle-lambda-pi",
        "seven Page Downs come back to the start"
    );
    std::thread::sleep(Duration::from_millis(500));
    let after = window.resident_mb();
    let shot = x.window_pixels(1280, 720);
    let saved_path = x.dir.join("rprpr-scene-1.toml");
    let reference = render_png(
        &x.dir,
        "reference.png",
        &[
            "--panel",
            "all",
            "--size",
            "1280x720",
            "--scene",
            saved_path.to_str().unwrap(),
        ],
    );
    // The controls say "scene saved to ..." now; the views, text and all, are compared.
    let mut state = rprpr::app::AppState::default();
    state
        .open_scene(&rprpr::scene::presets::preset("encircle-lambda-pi").unwrap())
        .unwrap();
    let layout = rprpr::app::frame::layout(&state, 1280, 720);
    let differing = differing_outside_controls(&shot, &reference, &layout);
    let share = differing as f64 / (1280.0 * 720.0);
    eprintln!(
        "resident memory: {before:.0} MB before the storm, {peak:.0} MB at its largest sample, {after:.0} MB after; {:.3} % of the pixels differ from render",
        share * 100.0
    );
    assert!(
        share < 0.01,
        "{:.3} % of the pixels differ from render --panel all after the storm",
        share * 100.0
    );
    assert!(
        after < before * 1.5 + 60.0,
        "resident memory {before:.0} MB before the storm, {after:.0} MB after"
    );
    let stderr = window.close();
    for bad in ["wgpu error", "Validation Error", "panicked"] {
        assert!(
            !stderr.contains(bad),
            "the window printed '{bad}':\n{stderr}"
        );
    }
}
