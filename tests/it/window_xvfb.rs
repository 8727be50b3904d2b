//! The real window under a virtual X server (Xvfb, started by `common/xsession.rs` or by
//! `xvfb-run`), screenshotted, against `rprpr render --panel all` of the same state; and its
//! recordings, decoded. Needs Xvfb, `xvfb-run` and ImageMagick's `import` (`./scripts/test`
//! installs them).

use crate::common::xsession;

use std::path::Path;
use std::process::Command;
use std::time::Duration;
use xsession::{XSession, bin, differing, render_png};

fn load(path: &Path) -> image::RgbImage {
    image::open(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
        .to_rgb8()
}

#[test]
fn the_window_shows_the_same_pixels_as_render_panel_all() {
    let (w, h) = (1280, 720);
    let size = "1280x720";
    let x = XSession::start("first-frame", w, h);
    let a = render_png(
        &x.dir,
        "reference.png",
        &[
            "--panel",
            "all",
            "--preset",
            "encircle-lambda-pi",
            "--size",
            size,
        ],
    );
    // Open the window (`open` waits until the screen is no longer black), then wait until it
    // has settled: two screenshots in a row the same. No fixed pause: a loaded machine only
    // takes longer.
    let window = x.open(&["--preset", "encircle-lambda-pi", "--size", size]);
    let mut last = x.window_pixels(w, h);
    let b = x.wait_for(Duration::from_secs(60), "the window to settle", || {
        let now = x.window_pixels(w, h);
        let settled = differing(&now, &last) == 0;
        last = now.clone();
        settled.then_some(now)
    });
    window.close();

    assert_eq!(a.dimensions(), b.dimensions());
    let share = differing(&a, &b) as f64 / f64::from(w * h);
    assert!(
        share < 0.005,
        "{:.3} % of the pixels differ between the window and render --panel all",
        share * 100.0
    );
    // And the picture is not empty: the controls and the joint field are there.
    let distinct: std::collections::HashSet<[u8; 3]> = b.pixels().map(|p| p.0).collect();
    assert!(
        distinct.len() > 200,
        "the window shows a nearly uniform picture"
    );
}

/// An animated PNG, decoded.
struct Apng {
    width: u32,
    height: u32,
    /// Every frame, composited (RGBA8).
    frames: Vec<Vec<u8>>,
    /// Each frame's delay: numerator, denominator, in seconds.
    delays: Vec<(u16, u16)>,
}

/// Every frame of an animated PNG, composited (source blend, as `rprpr` writes them), and
/// each frame's delay.
fn apng_frames(path: &Path) -> Apng {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let (w, h) = (reader.info().width, reader.info().height);
    let count = reader.info().animation_control.unwrap().num_frames as usize;
    let mut canvas = vec![0u8; (w * h * 4) as usize];
    let mut buf = vec![0u8; reader.output_buffer_size().unwrap()];
    let (mut frames, mut delays) = (Vec::new(), Vec::new());
    for _ in 0..count {
        let out = reader.next_frame(&mut buf).unwrap();
        let fc = reader.info().frame_control.unwrap();
        delays.push((fc.delay_num, fc.delay_den));
        for y in 0..fc.height as usize {
            let src = y * out.line_size;
            let dst = ((fc.y_offset as usize + y) * w as usize + fc.x_offset as usize) * 4;
            let n = fc.width as usize * 4;
            canvas[dst..dst + n].copy_from_slice(&buf[src..src + n]);
        }
        frames.push(canvas.clone());
    }
    Apng {
        width: w,
        height: h,
        frames,
        delays,
    }
}

#[test]
fn the_window_records_itself() {
    let dir = std::env::temp_dir().join(format!("rprpr-window-rec-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (still, moving, reference) = (
        dir.join("still.png"),
        dir.join("moving.png"),
        dir.join("reference.png"),
    );
    let size = "1280x720";
    // Recording from the start for 1.5 s, then the window closes by itself; once still,
    // once playing the loop.
    let script = format!(
        r#""{bin}" window --preset encircle-lambda-pi --size {size} --record "{still}" --record-seconds 1.5 &&
"{bin}" window --preset encircle-lambda-pi --size {size} --play --record "{moving}" --record-seconds 1.5"#,
        bin = bin(),
        still = still.display(),
        moving = moving.display()
    );
    let output = Command::new("xvfb-run")
        .args([
            "-a",
            "-s",
            "-screen 0 1280x720x24",
            "timeout",
            "120",
            "bash",
            "-c",
            &script,
        ])
        .output()
        .expect("xvfb-run is installed (./scripts/test installs it)");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        output.status.success(),
        "the recording windows failed: {stderr}"
    );
    assert!(stderr.contains("saved"), "no 'saved' line: {stderr}");

    // At least 1.5 s at 30 fps: 46 frames or more (how many more depends on how soon a busy
    // machine stops the recording, so no upper bound), each shown for 1/30 s, and as many as
    // the window said it saved.
    let Apng {
        width: w,
        height: h,
        frames,
        delays,
    } = apng_frames(&still);
    assert_eq!((w, h), (1280, 720));
    assert!(frames.len() >= 46, "{} frames", frames.len());
    assert!(
        delays.iter().all(|&d| d == (1, 30)),
        "frame delays other than 1/30 s: {delays:?}"
    );
    let said = format!(", {} frames", frames.len());
    assert!(
        stderr.lines().any(|l| l.contains("saved")
            && l.contains(&still.display().to_string())
            && l.contains(&said)),
        "no 'saved {} ... {said}' line: {stderr}",
        still.display()
    );

    // The views in the recording are what `render --panel all` draws (the controls differ: they
    // show the REC button).
    let status = Command::new(bin())
        .args(["render", "--panel", "all", "--preset", "encircle-lambda-pi"])
        .args(["--size", size, "--out"])
        .arg(&reference)
        .status()
        .expect("rprpr runs");
    assert!(status.success());
    let reference = load(&reference);
    let mut state = rprpr::app::AppState::default();
    state
        .open_scene(&rprpr::scene::presets::preset("encircle-lambda-pi").unwrap())
        .unwrap();
    let layout = rprpr::app::frame::layout(&state, w, h);
    let controls = layout.rect_of(rprpr::render::Panel::Controls).unwrap();
    let last = frames.last().unwrap();
    let (mut compared, mut differing) = (0usize, 0usize);
    for y in 0..h {
        for x in 0..w {
            let (fx, fy) = (x as f32, y as f32);
            if fx >= controls.x - 2.0
                && fx <= controls.right() + 2.0
                && fy >= controls.y - 2.0
                && fy <= controls.bottom() + 2.0
            {
                continue;
            }
            compared += 1;
            let i = ((y * w + x) * 4) as usize;
            let p = reference.get_pixel(x, y).0;
            if (0..3).any(|c| last[i + c].abs_diff(p[c]) > 8) {
                differing += 1;
            }
        }
    }
    let share = differing as f64 / compared as f64;
    assert!(
        share < 0.005,
        "{:.3} % of the views differ from render",
        share * 100.0
    );

    // Playing, the picture moves during the recording.
    let frames = apng_frames(&moving).frames;
    assert!(frames.len() >= 46);
    assert!(
        frames[0] != *frames.last().unwrap(),
        "the recording of a playing scene is still"
    );
}

#[test]
fn a_failing_ffmpeg_in_the_window_is_reported_and_the_status_is_1() {
    // The window records to MP4 through an ffmpeg that fails at once: it used to die of
    // SIGPIPE (status 141, no message); now it reports ffmpeg's failure and, as the recording
    // asked for on the command line failed, ends with status 1.
    let dir = std::env::temp_dir().join(format!("rprpr-window-ffmpeg-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let target = dir.join("x.mp4");
    let output = Command::new("xvfb-run")
        .args(["-a", "-s", "-screen 0 640x480x24", "timeout", "120"])
        .arg(bin())
        .args(["window", "--size", "320x240", "--record"])
        .arg(&target)
        .args(["--record-seconds", "1"])
        .env("RPRPR_FFMPEG", "/bin/false")
        .output()
        .expect("xvfb-run is installed (./scripts/test installs it)");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("/bin/false"), "{stderr}");
    assert!(!target.exists());
    let left: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
    assert!(left.is_empty(), "left {left:?}");
}
