//! `rprpr record` from the outside: frame counts and sizes, byte-for-byte determinism, frame N
//! of a recording equal to `rprpr render --frame N`, every format decoded back, scripted
//! captions and camera, and clear errors.

use crate::common;

use common::{fails_with, rprpr, rprpr_env};
use std::path::{Path, PathBuf};

fn temp(name: &str) -> PathBuf {
    common::temp_in("record", name)
}

fn ok(args: &[&str]) -> String {
    let o = rprpr(args);
    assert!(
        o.status.success(),
        "{args:?} failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// RGBA pixels and size of a PNG file.
fn read_png(path: &Path) -> (u32, u32, Vec<u8>) {
    let img = image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .into_rgba8();
    (img.width(), img.height(), img.into_raw())
}

/// The frames of a PNG folder, in order.
fn folder_frames(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "png"))
        .collect();
    files.sort();
    files
}

/// An animated PNG's size, composited frames and frame delays (numerator, denominator).
type Apng = (u32, u32, Vec<Vec<u8>>, Vec<(u16, u16)>);

/// Every frame of an animated PNG, composited as a viewer shows it.
fn decode_apng(path: &Path) -> Apng {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let (w, h) = (reader.info().width, reader.info().height);
    let count = reader.info().animation_control.unwrap().num_frames as usize;
    let mut canvas = vec![0u8; (w * h * 4) as usize];
    let mut frames = Vec::new();
    let mut delays = Vec::new();
    let mut buf = vec![0u8; reader.output_buffer_size().unwrap()];
    for _ in 0..count {
        let out = reader.next_frame(&mut buf).unwrap();
        let fc = reader.info().frame_control.unwrap();
        delays.push((fc.delay_num, fc.delay_den));
        assert_eq!(fc.blend_op, png::BlendOp::Source);
        let line = out.line_size;
        for y in 0..fc.height as usize {
            for x in 0..fc.width as usize {
                let src = y * line + x * 4;
                let dst = ((fc.y_offset as usize + y) * w as usize + fc.x_offset as usize + x) * 4;
                canvas[dst..dst + 4].copy_from_slice(&buf[src..src + 4]);
            }
        }
        frames.push(canvas.clone());
    }
    (w, h, frames, delays)
}

/// Every frame of a GIF, composited, and the delays in centiseconds.
fn decode_gif(path: &Path) -> (u32, u32, Vec<Vec<u8>>, Vec<u16>) {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options
        .read_info(std::fs::File::open(path).unwrap())
        .unwrap();
    let (w, h) = (decoder.width() as u32, decoder.height() as u32);
    let mut canvas = vec![0u8; (w * h * 4) as usize];
    let mut frames = Vec::new();
    let mut delays = Vec::new();
    while let Some(frame) = decoder.read_next_frame().unwrap() {
        delays.push(frame.delay);
        for y in 0..frame.height as usize {
            for x in 0..frame.width as usize {
                let src = (y * frame.width as usize + x) * 4;
                if frame.buffer[src + 3] == 0 {
                    continue; // transparent: unchanged
                }
                let dst = ((frame.top as usize + y) * w as usize + frame.left as usize + x) * 4;
                canvas[dst..dst + 4].copy_from_slice(&frame.buffer[src..src + 4]);
            }
        }
        frames.push(canvas.clone());
    }
    (w, h, frames, delays)
}

const SMALL: [&str; 6] = [
    "--size",
    "320x180",
    "--fps",
    "4",
    "--panel",
    "robot,joint,phi",
];

#[test]
fn a_png_folder_has_one_frame_per_tick_and_frame_n_equals_render() {
    let dir = temp("loop-frames/");
    let dir_text = dir.to_str().unwrap().to_string() + "/";
    let mut args = vec![
        "record",
        "--preset",
        "encircle-lambda-pi",
        "--out",
        &dir_text,
    ];
    args.extend(SMALL);
    ok(&args);
    let frames = folder_frames(&dir);
    // 7.75 s at 4 fps: frames at 0, 0.25, ..., 7.75.
    assert_eq!(frames.len(), 32);
    for f in &frames {
        let (w, h, _) = read_png(f);
        assert_eq!((w, h), (320, 180), "{}", f.display());
    }
    // The picture moves: the first and the middle frames differ.
    assert_ne!(read_png(&frames[0]).2, read_png(&frames[15]).2);
    for n in [0usize, 13, 31] {
        let out = temp(&format!("render-frame-{n}.png"));
        let n_text = n.to_string();
        let mut args = vec![
            "render",
            "--preset",
            "encircle-lambda-pi",
            "--frame",
            &n_text,
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend(SMALL);
        ok(&args);
        assert!(
            read_png(&out).2 == read_png(&frames[n]).2,
            "frame {n} of the recording differs from `render --frame {n}`"
        );
    }
}

#[test]
fn dynamic_and_whole_window_frames_equal_render() {
    // The singular transition is simulated; the whole window includes egui's controls.
    let dir = temp("transition-frames/");
    let dir_text = dir.to_str().unwrap().to_string() + "/";
    let common = [
        "--preset",
        "singular-transition",
        "--size",
        "640x360",
        "--fps",
        "5",
        "--panel",
        "all",
    ];
    let mut args = vec!["record", "--out", &dir_text];
    args.extend(common);
    ok(&args);
    let frames = folder_frames(&dir);
    assert_eq!(frames.len(), 16); // 3 s at 5 fps
    for n in [4usize, 15] {
        let out = temp(&format!("transition-{n}.png"));
        let n_text = n.to_string();
        let mut args = vec!["render", "--frame", &n_text, "--out", out.to_str().unwrap()];
        args.extend(common);
        ok(&args);
        assert!(
            read_png(&out).2 == read_png(&frames[n]).2,
            "frame {n} differs from `render --frame {n}`"
        );
    }
    // --time names the same state as --frame: frame 15 at 5 fps is t = 3 s.
    let by_time = temp("transition-t3.png");
    let mut args = vec!["render", "--time", "3", "--out", by_time.to_str().unwrap()];
    args.extend(common);
    ok(&args);
    assert!(read_png(&by_time).2 == read_png(&frames[15]).2);
}

#[test]
fn recordings_are_deterministic_and_decode_to_the_frames() {
    let folder = temp("det-frames/");
    let folder_text = folder.to_str().unwrap().to_string() + "/";
    let mut args = vec![
        "record",
        "--preset",
        "beside-lambda-pi",
        "--out",
        &folder_text,
    ];
    args.extend(SMALL);
    ok(&args);
    let reference: Vec<Vec<u8>> = folder_frames(&folder)
        .iter()
        .map(|f| read_png(f).2)
        .collect();
    assert_eq!(reference.len(), 32);

    for name in ["a.gif", "b.gif", "a.png", "b.png"] {
        let out = temp(name);
        let mut args = vec![
            "record",
            "--preset",
            "beside-lambda-pi",
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend(SMALL);
        let summary = ok(&args);
        assert!(summary.contains("32 frames"), "{summary}");
    }
    let bytes = |n: &str| std::fs::read(temp(n)).unwrap();
    assert!(
        bytes("a.gif") == bytes("b.gif"),
        "two GIFs of one scene differ"
    );
    assert!(
        bytes("a.png") == bytes("b.png"),
        "two APNGs of one scene differ"
    );

    // The animated PNG is lossless: every composited frame is the folder's frame.
    let (w, h, frames, delays) = decode_apng(&temp("a.png"));
    assert_eq!((w, h), (320, 180));
    assert_eq!(frames.len(), 32);
    assert!(delays.iter().all(|&d| d == (1, 4)), "{delays:?}");
    for (k, f) in frames.iter().enumerate() {
        assert!(*f == reference[k], "APNG frame {k} differs");
    }

    // The GIF: unchanged frames are merged, so the delays add up to the true duration, and
    // each shown picture is its frame in at most 255 colours: flat areas exact.
    let (w, h, shown, delays) = decode_gif(&temp("a.gif"));
    assert_eq!((w, h), (320, 180));
    let total: u32 = delays.iter().map(|&d| d as u32).sum();
    assert_eq!(total, 800, "32 frames at 4 fps last 8 s"); // 32 x 25 cs
    assert!(shown.len() <= 32);
    let last = shown.last().unwrap();
    let truth = &reference[31];
    // Flat areas (the colours that cover most of the picture: background, the R4 field,
    // panel fills) are exact, so the field shows no banding or dither noise...
    let mut counts = std::collections::HashMap::new();
    for p in truth.chunks_exact(4) {
        *counts.entry([p[0], p[1], p[2]]).or_insert(0usize) += 1;
    }
    let mut common: Vec<([u8; 3], usize)> = counts.into_iter().collect();
    common.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
    let flat: Vec<[u8; 3]> = common.iter().take(8).map(|c| c.0).collect();
    let (mut flat_pixels, mut flat_exact, mut error_sum) = (0usize, 0usize, 0u64);
    for (a, b) in last.chunks_exact(4).zip(truth.chunks_exact(4)) {
        if flat.contains(&[b[0], b[1], b[2]]) {
            flat_pixels += 1;
            flat_exact += usize::from(a[..3] == b[..3]);
        }
        error_sum += (0..3).map(|i| a[i].abs_diff(b[i]) as u64).sum::<u64>();
    }
    let flat_share = flat_exact as f64 / flat_pixels as f64;
    assert!(
        flat_share > 0.999,
        "only {flat_share:.4} of the flat areas are exact"
    );
    // ...and the rest (edges, shading) is close: a small mean error per channel.
    let mean = error_sum as f64 / (3 * w * h) as f64;
    assert!(mean < 2.0, "mean error {mean:.2} per channel");
}

#[test]
fn mp4_goes_through_ffmpeg_or_says_how_to_get_it() {
    let out = temp("clip.mp4");
    let args = [
        "record",
        "--preset",
        "crossing",
        "--size",
        "321x181", // odd sides are padded for yuv420p
        "--fps",
        "5",
        "--panel",
        "joint",
        "--out",
        out.to_str().unwrap(),
    ];
    let missing = rprpr_env(&args, &[("RPRPR_FFMPEG", "/nonexistent/ffmpeg")]);
    let stderr = String::from_utf8_lossy(&missing.stderr);
    assert!(!missing.status.success());
    assert!(
        stderr.contains("MP4 needs ffmpeg") && stderr.contains("apt-get install ffmpeg"),
        "{stderr}"
    );
    common::require_tool("ffprobe", "ffmpeg");
    ok(&args);
    let first = std::fs::read(&out).unwrap();
    ok(&args);
    assert!(
        std::fs::read(&out).unwrap() == first,
        "two MP4s of one scene differ"
    );
    let text = common::ffprobe_stream(&out, "nb_read_frames,width,height,codec_name")
        .expect("ffprobe runs");
    // 4.5 s at 5 fps: 23 frames of 322x182 H.264.
    assert_eq!(text.trim(), "h264,322,182,23", "{text}");
}

#[test]
fn scripted_captions_and_camera_show_up_when_they_should() {
    let scene = temp("scripted.toml");
    std::fs::write(
        &scene,
        r#"
name = "scripted"
[start]
l1 = 1.0
l2 = 0.45
[[reference]]
t = 0.0
l1 = 1.0
l2 = 0.45
[[reference]]
t = 2.0
l1 = 1.2
l2 = 0.6
[animation]
motion = "path"
panels = ["phi"]
size = "400x300"
fps = 2
[[animation.caption]]
from = 0.0
to = 1.0
text = "WWWWWWWWWWWWWWWWWWWW"
[[animation.camera]]
t = 0.0
yaw = -0.6
pitch = 0.35
zoom = 1.0
[[animation.camera]]
t = 2.0
yaw = 1.2
pitch = 0.9
zoom = 1.5
"#,
    )
    .unwrap();
    let at = |t: &str| {
        let out = temp(&format!("scripted-{t}.png"));
        ok(&[
            "render",
            "--scene",
            scene.to_str().unwrap(),
            "--time",
            t,
            "--out",
            out.to_str().unwrap(),
        ]);
        read_png(&out)
    };
    let (w, h, early) = at("0.5");
    assert_eq!((w, h), (400, 300), "the scene's size is used");
    let (_, _, late) = at("2");
    // The caption strip is the top 52 pixels: bright text there at 0.5 s, none at 2 s.
    let bright = |rgba: &[u8]| {
        rgba[..(52 * w * 4) as usize]
            .chunks_exact(4)
            .filter(|p| p[0] > 180 && p[1] > 180 && p[2] > 180)
            .count()
    };
    assert!(bright(&early) > 300, "caption missing: {}", bright(&early));
    assert_eq!(bright(&late), 0, "caption still shown after its time");
    // The camera moved: the cylinder below the strip looks different.
    let below = (60 * w * 4) as usize;
    let differing = early[below..]
        .chunks_exact(4)
        .zip(late[below..].chunks_exact(4))
        .filter(|(a, b)| a != b)
        .count();
    assert!(
        differing > 5000,
        "the camera path changed only {differing} pixels"
    );
}

#[test]
fn bad_requests_are_explained() {
    let out = temp("x.gif");
    let out = out.to_str().unwrap();
    // `render` writes pictures: its own refusals are checked with a .png target.
    let png = temp("x.png");
    let png = png.to_str().unwrap();
    let avi = temp("clip.avi");
    fails_with(
        &[
            "record",
            "--preset",
            "crossing",
            "--out",
            avi.to_str().unwrap(),
        ],
        "end the name in .gif",
    );
    assert!(!avi.exists());
    fails_with(
        &[
            "record",
            "--preset",
            "crossing",
            "--out",
            "/nonexistent/dir/a.gif",
        ],
        "does not exist",
    );
    fails_with(
        &["record", "--preset", "crossing", "--fps", "0", "--out", out],
        "1 to 120",
    );
    fails_with(
        &["record", "--preset", "nope", "--out", out],
        "unknown preset",
    );
    fails_with(&["record", "--out", out], "--preset NAME");
    fails_with(
        &[
            "record", "--preset", "crossing", "--panel", "robots", "--out", out,
        ],
        "unknown panel 'robots'",
    );
    fails_with(
        &[
            "record",
            "--preset",
            "crossing",
            "--duration",
            "-1",
            "--out",
            out,
        ],
        "0 to 3600",
    );
    fails_with(
        &["render", "--time", "1", "--out", png],
        "--time and --frame draw a scene",
    );
    // A dynamic scene far in the future would take hours to simulate: refused at once.
    fails_with(
        &[
            "render",
            "--preset",
            "singular-transition",
            "--time",
            "1e9",
            "--out",
            png,
        ],
        "0 to 3600 seconds",
    );
    fails_with(
        &[
            "render", "--preset", "crossing", "--time", "nan", "--out", png,
        ],
        "0 to 3600 seconds",
    );
    fails_with(
        &[
            "render", "--preset", "crossing", "--time", "1", "--l1", "1", "--out", png,
        ],
        "does not go with --time",
    );
}
