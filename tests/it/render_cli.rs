//! `rprpr render` from the outside: files written, timings printed, clear errors with a
//! non-zero exit status and no panic for bad input.

use crate::common;

use common::{fails_with, rprpr};
use std::path::{Path, PathBuf};
use std::process::Output;

fn temp(name: &str) -> PathBuf {
    common::temp_in("cli", name)
}

/// `rprpr render` with the words of `args`, then `--out out`.
fn render_args<'a>(args: &'a str, out: &'a str) -> Vec<&'a str> {
    let mut all = vec!["render"];
    all.extend(args.split_whitespace());
    all.extend(["--out", out]);
    all
}

/// Runs `rprpr render` with the words of `args`, writing to `out`, and asserts that it succeeds.
fn render(args: &str, out: &Path) -> Output {
    let args = render_args(args, out.to_str().unwrap());
    let o = rprpr(&args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

/// Asserts that `rprpr render` with the words of `args`, writing to `out`, fails with `needle`
/// in its stderr, and without a panic (the command line is in the message when not).
fn refused(args: &str, out: &str, needle: &str) {
    fails_with(&render_args(args, out), needle);
}

#[test]
fn writes_a_png_of_the_requested_size() {
    let out = temp("task.png");
    let o = render(
        "--panel task --size 320x200 --preset crossing --theme light --verbose",
        &out,
    );
    assert!(String::from_utf8_lossy(&o.stderr).contains("adapter:"));
    let img = image::open(&out).unwrap();
    assert_eq!((img.width(), img.height()), (320, 200));
}

#[test]
fn frames_json_reports_frame_and_clear_medians() {
    let out = temp("timed.png");
    let o = render(
        "--panel joint,task,y --size 480x270 --frames 3 --json",
        &out,
    );
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("one JSON document");
    let frame = v["median_frame_ms"].as_f64().unwrap();
    let clear = v["median_clear_ms"].as_f64().unwrap();
    assert!(frame > 0.0 && clear > 0.0, "{v}");
    assert_eq!(v["frames"], 3);
    assert_eq!(v["panels"].as_array().unwrap().len(), 3);
}

#[test]
fn bad_input_is_a_clear_error() {
    let out = temp("x.png");
    let out = out.to_str().unwrap();
    let temp_dir = std::env::temp_dir();
    for (args, out, needle) in [
        ("--panel joints", out, "unknown panel 'joints'"),
        ("--size 0x100", out, "at least 1 pixel"),
        ("--size 99999x100", out, "at most"),
        ("--size big", out, "WIDTHxHEIGHT"),
        ("--panel joint", "/nonexistent-dir/x.png", "does not exist"),
        (
            "--panel joint",
            temp_dir.to_str().unwrap(),
            "is a directory",
        ),
        ("--panel task --bare", out, "--bare"),
        ("--panel y --select 7", out, "1 to 6"),
        ("--panel y --l1 -1", out, "negative"),
        ("--panel y --json", out, "--frames"),
        ("--panel y --frames 0", out, "at least 1"),
        ("--panel joint --view 2,1,0,1", out, "L1MIN < L1MAX"),
    ] {
        refused(args, out, needle);
    }
}

#[test]
fn robot_and_plots_render_and_the_plots_simulate_the_scene() {
    let robot = temp("robot.png");
    render(
        "--panel robot --size 400x300 --preset encircle-lambda-pi",
        &robot,
    );
    // Outside R4 the robot view still renders (with its notice).
    render("--panel robot --size 400x300 --l1 0.1 --l2 2", &robot);
    // With a scene the plots have data: the picture differs from the empty state's.
    let (with, without) = (temp("plots.png"), temp("empty.png"));
    for (out, scene) in [(&with, "--preset singular-transition"), (&without, "")] {
        render(&format!("--panel robot,plots --size 640x480 {scene}"), out);
    }
    let a = image::open(&with).unwrap().into_rgb8();
    let b = image::open(&without).unwrap().into_rgb8();
    assert_eq!(a.dimensions(), (640, 480));
    assert!(a != b);
}

#[test]
fn state_times_the_window_in_every_state_it_goes_through() {
    let out = temp("states.png");
    let o = render(
        "--panel all --size 480x300 --preset singular-transition --frames 2 --state all --json",
        &out,
    );
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let clear = v["median_clear_ms"].as_f64().unwrap();
    assert!(clear > 0.0);
    let states = v["states"].as_array().unwrap();
    let names: Vec<&str> = states
        .iter()
        .map(|s| s["state"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        ["idle", "joint-drag", "dynamics", "plots", "orbit", "design"]
    );
    for s in states {
        // Each state against the clear-only frames timed in turn with it.
        let frame = s["median_frame_ms"].as_f64().unwrap();
        let own_clear = s["median_clear_ms"].as_f64().unwrap();
        let ratio = s["ratio"].as_f64().unwrap();
        assert!(frame > 0.0 && own_clear > 0.0, "{s}");
        assert!(
            (ratio - frame / own_clear).abs() < 1e-9 * ratio.max(1.0),
            "{s}"
        );
    }
    // The overall clear-only time is the median of the states' own.
    let mut clears: Vec<f64> = states
        .iter()
        .map(|s| s["median_clear_ms"].as_f64().unwrap())
        .collect();
    clears.sort_by(f64::total_cmp);
    assert_eq!(clear, clears[clears.len() / 2]);
    // The picture written is the state as it starts, like the plain render.
    assert!(image::open(&out).is_ok());
    // Two states by name, in the order given.
    let o = render(
        "--panel all --size 480x300 --frames 1 --state orbit,idle",
        &out,
    );
    let text = String::from_utf8_lossy(&o.stdout);
    let orbit = text.find("orbit").expect("orbit reported");
    let idle = text.find("idle").expect("idle reported");
    assert!(orbit < idle, "{text}");
    // It times the whole window only.
    let out = out.to_str().unwrap();
    for args in [
        "--panel joint --frames 2 --state idle",
        "--panel all --state idle",
    ] {
        refused(args, out, "--state times the whole window");
    }
    refused("--panel all --frames 1 --state spinning", out, "joint-drag");
}

#[test]
fn state_says_whether_changing_fields_were_drafts() {
    // On a CPU rasteriser (lavapipe in CI) the window draws changing fields as drafts, and so
    // does `--state`; a GPU never does, nor does `--no-drafts`; the JSON says which.
    let out = temp("drafts.png");
    let drafts = |extra: &str| {
        let o = render(
            &format!("--panel all --size 480x300 --frames 2 --state design --json {extra}"),
            &out,
        );
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let cpu = v["adapter"].as_str().unwrap().contains("Cpu");
        (v["drafts"].as_bool().unwrap(), cpu)
    };
    let (with, cpu) = drafts("");
    assert_eq!(with, cpu);
    assert_eq!(drafts("--no-drafts"), (false, cpu));
    refused(
        "--no-drafts",
        out.to_str().unwrap(),
        "--no-drafts changes how --state times the window: give --state as well",
    );
}
