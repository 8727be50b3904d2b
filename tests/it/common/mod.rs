//! Shared helpers of the tests: the model tests' residuals, polygons and property-test
//! configuration; running the built binary (`rprpr`, `fails_with`, `temp`); the GPU tests'
//! renderer (failing loudly when there is no adapter), sRGB colours and snapshot comparison
//! with NVIDIA's FLIP metric.
#![allow(dead_code)]

pub mod controls;
pub mod docs;
pub mod frames;
pub mod picks;
pub mod vector_compare;
pub mod xsession;

use rprpr::model::{Design, fk, ik};
use rprpr::render::{BackendPreference, OffscreenRenderer};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The largest relative residual of the six solutions at `(l1, l2)`.
pub fn worst_residual(design: &Design, l1: f64, l2: f64) -> f64 {
    let r = fk::solve(design, l1, l2);
    r.solutions
        .iter()
        .map(|s| {
            let [a, b] = ik::relative_residuals(design, l1, l2, s.y, s.phi);
            a.max(b)
        })
        .fold(0.0, f64::max)
}

/// A closed regular polygon of `n` vertices around `(cx, cy)`.
pub fn polygon(cx: f64, cy: f64, r: f64, n: usize, start: f64) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| {
            let a = start + std::f64::consts::TAU * k as f64 / n as f64;
            [cx + r * a.cos(), cy + r * a.sin()]
        })
        .collect()
}

/// Property-test configuration with `n` cases, unless `PROPTEST_CASES` asks for another number
/// (for long stress runs by hand).
pub fn cases(n: u32) -> proptest::test_runner::Config {
    let mut config = proptest::test_runner::Config::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        config.cases = n;
    }
    // Filters (points too close to l = 0, designs on the edge of enclosability) reject a
    // share of the cases; allow that share at any case count.
    config.max_global_rejects = config.max_global_rejects.max(config.cases);
    config
}

// ---- the command line ----

/// Runs the built `rprpr` with `args`, Mesa's device-selection layer off (as `./scripts/test`
/// runs it), and returns what it did.
pub fn rprpr(args: &[&str]) -> Output {
    rprpr_env(args, &[])
}

/// [`rprpr`] with more environment variables.
pub fn rprpr_env(args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_rprpr"));
    c.args(args).env("NODEVICE_SELECT", "1");
    for (k, v) in env {
        c.env(k, v);
    }
    c.output().expect("run rprpr")
}

/// Asserts that `rprpr args` fails with `needle` in its stderr, and without a panic.
pub fn fails_with(args: &[&str], needle: &str) {
    let out = rprpr(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{args:?} succeeded");
    assert!(stderr.contains(needle), "{args:?}: stderr was {stderr}");
    assert!(!stderr.contains("panicked"), "{args:?} panicked: {stderr}");
}

/// A folder of this test process's own under the system's temporary folder (created).
pub fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rprpr-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A path `name` in this test process's temporary folder `tag` ([`temp_dir`]).
pub fn temp_in(tag: &str, name: &str) -> PathBuf {
    temp_dir(tag).join(name)
}

/// Runs `rprpr args`, asserting that it succeeds, and returns its standard output.
pub fn succeeds(args: &[&str]) -> Vec<u8> {
    let out = rprpr(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

/// A scratch folder for running command lines as a user types them (the transcripts of
/// README.md and docs/, the `--help` examples): it holds a link to the repository's
/// `examples/`, and the built `rprpr` comes first on `PATH`.
pub struct Scratch {
    /// The folder the lines run in.
    pub dir: PathBuf,
    path: String,
}

impl Scratch {
    /// The scratch folder `tag` ([`temp_dir`]).
    pub fn new(tag: &str) -> Scratch {
        let dir = temp_dir(tag);
        let link = dir.join("examples");
        if !link.exists() {
            std::os::unix::fs::symlink(
                Path::new(env!("CARGO_MANIFEST_DIR")).join("examples"),
                &link,
            )
            .unwrap();
        }
        let bin = Path::new(env!("CARGO_BIN_EXE_rprpr")).parent().unwrap();
        let path = format!(
            "{}:{}",
            bin.display(),
            std::env::var("PATH").unwrap_or_default()
        );
        Scratch { dir, path }
    }

    /// Runs `line` with `bash -o pipefail -c` in the folder.
    pub fn run(&self, line: &str) -> Output {
        Command::new("bash")
            .args(["-o", "pipefail", "-c", line])
            .current_dir(&self.dir)
            .env("PATH", &self.path)
            .env("NODEVICE_SELECT", "1")
            .output()
            .expect("run bash")
    }
}

/// Asserts that two scenes are the same in every part a scene file holds. The original is
/// taken apart field by field, so a field added to `Scene` does not compile here until it is
/// compared too.
pub fn assert_same_scene(back: &rprpr::scene::Scene, original: &rprpr::scene::Scene) {
    let rprpr::scene::Scene {
        name,
        description,
        design,
        dynamics,
        start,
        reference,
        duration,
        sample_interval,
        animation,
    } = original;
    assert_eq!(&back.name, name);
    assert_eq!(&back.description, description, "{name}");
    assert_eq!(&back.design, design, "{name}");
    assert_eq!(&back.dynamics, dynamics, "{name}");
    assert_eq!(&back.start, start, "{name}");
    assert_eq!(&back.reference, reference, "{name}");
    assert_eq!(&back.duration, duration, "{name}");
    assert_eq!(&back.sample_interval, sample_interval, "{name}");
    assert_eq!(&back.animation, animation, "{name}");
}

/// Fails the test, with the line that installs it, where the program `tool` cannot be run
/// (`tool --version` is tried; `package` is its Debian package). `./scripts/test` installs
/// every tool the tests use, so a missing one is a broken setup, never a reason to skip.
pub fn require_tool(tool: &str, package: &str) {
    let found = Command::new(tool)
        .arg("--version")
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .is_ok();
    assert!(
        found,
        "{tool} is needed by this test and cannot be run: install it with \
         `apt-get install -y {package}` (./scripts/test does)"
    );
}

// ---- GPU tests ----

/// sRGB bytes of a linear, opaque palette colour.
pub fn srgb(c: rprpr::render::palette::Rgba) -> [u8; 3] {
    let enc = |v: f32| {
        let s = if v <= 0.0031308 {
            12.92 * v
        } else {
            1.055 * v.powf(1.0 / 2.4) - 0.055
        };
        (s * 255.0).round() as u8
    };
    [enc(c.r), enc(c.g), enc(c.b)]
}

/// The paper's Fig. 7a design (a1 > a2).
pub const PAPER: Design = rprpr::model::PAPER_DESIGN;
/// The paper's Fig. 7b design (a1 < a2).
pub const FIG7B: Design = Design {
    a1: -1.0,
    a2: -0.2,
    b1: 0.6,
    b2: 0.5,
};
/// The paper's Fig. 7d design (a1 close to a2: both quadruple points on the curve).
pub const FIG7D: Design = Design {
    a1: -0.18,
    a2: -0.2,
    b1: 0.6,
    b2: 0.5,
};

/// A renderer on the best adapter. Panics, saying what to install, where there is none: CI
/// always has lavapipe, so a missing adapter is a broken setup, not a reason to skip.
pub fn renderer() -> OffscreenRenderer {
    match OffscreenRenderer::new(BackendPreference::from_env().unwrap_or_default()) {
        Ok(r) => r,
        Err(e) => panic!("GPU tests need an adapter: {e}"),
    }
}

/// How many pixels of two tightly packed RGBA8 images of the same size differ at all.
pub fn differing_pixels(a: &[u8], b: &[u8]) -> usize {
    assert_eq!(a.len(), b.len(), "images of different sizes");
    a.chunks(4).zip(b.chunks(4)).filter(|(p, q)| p != q).count()
}

/// The pixel at `(x, y)` of a tightly packed RGBA8 image `width` wide.
pub fn pixel(rgba: &[u8], width: u32, x: u32, y: u32) -> [u8; 3] {
    let i = ((y * width + x) * 4) as usize;
    [rgba[i], rgba[i + 1], rgba[i + 2]]
}

/// Largest per-channel difference between two colours.
pub fn channel_distance(a: [u8; 3], b: [u8; 3]) -> u8 {
    (0..3).map(|i| a[i].abs_diff(b[i])).max().unwrap_or(0)
}

fn snapshot_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join("snapshots")
}

fn save_rgb(path: &Path, width: u32, height: u32, rgb: &[u8]) {
    image::save_buffer(path, rgb, width, height, image::ExtendedColorType::Rgb8)
        .unwrap_or_else(|e| panic!("cannot write {}: {e}", path.display()));
}

fn rgba_to_rgb(rgba: &[u8]) -> Vec<u8> {
    rgba.chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect()
}

/// Mean FLIP error allowed over the whole image.
const MAX_MEAN_ERROR: f32 = 0.005;
/// A pixel with a FLIP error above this is visibly different...
const PIXEL_ERROR: f32 = 0.2;
/// ...and at most this fraction of the pixels may be (Vulkan and GL differ by at most 2 per
/// channel, which stays far below `PIXEL_ERROR`; a missing marker or a moved curve does not).
const MAX_BAD_FRACTION: f64 = 1e-4;

/// Compares `rgba` with `tests/snapshots/NAME.png`. `UPDATE_SNAPSHOTS=1` rewrites the
/// snapshot instead. On a mismatch (or a missing snapshot) writes `NAME.new.png` and
/// `NAME.diff.png` (FLIP error map, magma colours) next to it and panics.
pub fn check_snapshot(name: &str, width: u32, height: u32, rgba: &[u8]) {
    let dir = snapshot_dir();
    let reference_path = dir.join(format!("{name}.png"));
    let new_path = dir.join(format!("{name}.new.png"));
    let diff_path = dir.join(format!("{name}.diff.png"));
    let rgb = rgba_to_rgb(rgba);
    if std::env::var_os("UPDATE_SNAPSHOTS").is_some_and(|v| v == "1") {
        save_rgb(&reference_path, width, height, &rgb);
        let _ = std::fs::remove_file(&new_path);
        let _ = std::fs::remove_file(&diff_path);
        return;
    }
    let Ok(reference) = image::open(&reference_path) else {
        save_rgb(&new_path, width, height, &rgb);
        panic!(
            "no snapshot {}; wrote {} (look at it; run with UPDATE_SNAPSHOTS=1 to accept)",
            reference_path.display(),
            new_path.display()
        );
    };
    let reference = reference.into_rgb8();
    if reference.dimensions() != (width, height) {
        save_rgb(&new_path, width, height, &rgb);
        panic!(
            "snapshot {name} is {:?}, the render {width}x{height}; wrote {}",
            reference.dimensions(),
            new_path.display()
        );
    }
    let error = nv_flip::flip(
        nv_flip::FlipImageRgb8::with_data(width, height, reference.as_raw()),
        nv_flip::FlipImageRgb8::with_data(width, height, &rgb),
        nv_flip::DEFAULT_PIXELS_PER_DEGREE,
    );
    let values = error.to_vec();
    let mean = values.iter().sum::<f32>() / values.len() as f32;
    let bad = values.iter().filter(|e| **e > PIXEL_ERROR).count();
    let bad_fraction = bad as f64 / values.len() as f64;
    if mean > MAX_MEAN_ERROR || bad_fraction > MAX_BAD_FRACTION {
        save_rgb(&new_path, width, height, &rgb);
        let map = error.apply_color_lut(&nv_flip::magma_lut());
        save_rgb(&diff_path, width, height, &map.to_vec());
        panic!(
            "snapshot {name} differs: mean FLIP error {mean:.5} (max {MAX_MEAN_ERROR}), {bad} \
             pixels above {PIXEL_ERROR} ({:.4} %, max {:.4} %); wrote {} and {}; if the change \
             is intended, look at them and rerun with UPDATE_SNAPSHOTS=1",
            100.0 * bad_fraction,
            100.0 * MAX_BAD_FRACTION,
            new_path.display(),
            diff_path.display()
        );
    }
    let _ = std::fs::remove_file(&new_path);
    let _ = std::fs::remove_file(&diff_path);
}

/// How many pixels of two `width` x `height` RGBA pictures differ in colour outside `rect`
/// widened by `margin` pixels on every side (a panel's rounded, anti-aliased border may touch
/// the next pixel): what a panel spills over the rest of the picture.
pub fn differing_outside(
    a: &[u8],
    b: &[u8],
    width: u32,
    height: u32,
    rect: rprpr::render::Rect,
    margin: f32,
) -> usize {
    let mut differing = 0;
    for y in 0..height {
        for x in 0..width {
            let inside = x as f32 >= rect.x - margin
                && x as f32 <= rect.right() + margin
                && y as f32 >= rect.y - margin
                && y as f32 <= rect.bottom() + margin;
            let i = ((y * width + x) * 4) as usize;
            if !inside && a[i..i + 3] != b[i..i + 3] {
                differing += 1;
            }
        }
    }
    differing
}

/// `ffprobe`'s `stream=ENTRIES` of the first video stream of `path`, its frames counted, as
/// one CSV line (trimmed); `None` where ffprobe cannot be run.
pub fn ffprobe_stream(path: &Path, entries: &str) -> Option<String> {
    let probe = Command::new("ffprobe")
        .args([
            "-v",
            "error",
            "-count_frames",
            "-select_streams",
            "v:0",
            "-show_entries",
            &format!("stream={entries}"),
            "-of",
            "csv=p=0",
        ])
        .arg(path)
        .output()
        .ok()?;
    Some(String::from_utf8_lossy(&probe.stdout).trim().to_string())
}

// ---- FIFOs ----

/// A FIFO at `path` (created). With `feed`, a thread writes that byte into it for ever, until
/// its reader goes away, and returns how many bytes it wrote; without, nobody ever writes (an
/// opener blocks). For the tests of bounded reading (issue 24).
#[cfg(unix)]
pub fn fifo(path: &Path, feed: Option<u8>) -> Option<std::thread::JoinHandle<u64>> {
    use std::io::Write;
    let c = std::ffi::CString::new(path.to_str().unwrap()).unwrap();
    // SAFETY: a valid NUL-terminated path.
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0, "mkfifo");
    let byte = feed?;
    let path = path.to_path_buf();
    Some(std::thread::spawn(move || {
        // Opening blocks until the reader opens its end.
        let Ok(mut f) = std::fs::OpenOptions::new().write(true).open(&path) else {
            return 0;
        };
        let chunk = vec![byte; 1 << 16];
        let mut written = 0u64;
        while f.write_all(&chunk).is_ok() {
            written += chunk.len() as u64;
        }
        written
    }))
}
