//! The real window under a virtual X server, driven with real X input: `Xvfb` on a free display,
//! `rprpr window` started as a user starts it, pointer and keys sent with `xdotool` (XTEST, the
//! same path as a mouse's and a keyboard's events), results read back from outside the
//! process: files the window writes (Ctrl S, F12) and screenshots (ImageMagick's `import`).
//! `./scripts/test` installs Xvfb, xdotool and ImageMagick.
#![allow(dead_code)]

use std::io::BufRead;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// The `rprpr` binary under test.
pub fn bin() -> &'static str {
    env!("CARGO_BIN_EXE_rprpr")
}

/// How many pixels differ (by more than 8 in a channel) between two pictures of the window,
/// outside its controls panel (which shows messages such as "scene saved to ...").
/// Whether two pixels differ by more than 8 in a channel (the tolerance of every window test:
/// screenshots and renders agree within it).
pub fn differs(p: &image::Rgb<u8>, q: &image::Rgb<u8>) -> bool {
    p.0.iter().zip(q.0.iter()).any(|(u, v)| u.abs_diff(*v) > 8)
}

/// How many pixels differ ([`differs`]) between two pictures of the same size.
pub fn differing(a: &image::RgbImage, b: &image::RgbImage) -> usize {
    a.pixels()
        .zip(b.pixels())
        .filter(|(p, q)| differs(p, q))
        .count()
}

/// `rprpr render ARGS --out DIR/NAME` (it must succeed), read back.
pub fn render_png(dir: &Path, name: &str, args: &[&str]) -> image::RgbImage {
    let path = dir.join(name);
    let status = Command::new(bin())
        .arg("render")
        .args(args)
        .arg("--out")
        .arg(&path)
        .status()
        .expect("rprpr runs");
    assert!(status.success(), "rprpr render {args:?} failed");
    image::open(&path).unwrap().to_rgb8()
}

pub fn differing_outside_controls(
    a: &image::RgbImage,
    b: &image::RgbImage,
    layout: &rprpr::render::Layout,
) -> usize {
    let c = layout.rect_of(rprpr::render::Panel::Controls).unwrap();
    a.enumerate_pixels()
        .filter(|(x, y, _)| {
            let (x, y) = (*x as f32, *y as f32);
            !(x >= c.x - 3.0 && x <= c.right() + 3.0 && y >= c.y - 3.0 && y <= c.bottom() + 3.0)
        })
        .filter(|(x, y, p)| differs(p, b.get_pixel(*x, *y)))
        .count()
}

/// How many pixels lie in the controls' panel of `layout`, and how many of them differ
/// ([`differs`]) between `a` and `b`: the other side of [`differing_outside_controls`].
pub fn differing_in_controls(
    a: &image::RgbImage,
    b: &image::RgbImage,
    layout: &rprpr::render::Layout,
) -> (usize, usize) {
    let c = layout.rect_of(rprpr::render::Panel::Controls).unwrap();
    let inside: Vec<_> = a
        .enumerate_pixels()
        .filter(|(x, y, _)| {
            let (x, y) = (*x as f32, *y as f32);
            x >= c.x && x < c.right() && y >= c.y && y < c.bottom()
        })
        .collect();
    let differing = inside
        .iter()
        .filter(|(x, y, p)| differs(p, b.get_pixel(*x, *y)))
        .count();
    (inside.len(), differing)
}

/// A virtual X server of its own, and a folder for what the window writes.
pub struct XSession {
    server: Child,
    /// `:N`.
    pub display: String,
    /// The window's working directory (scene files and screenshots land here).
    pub dir: PathBuf,
}

/// A running `rprpr window`.
pub struct AppWindow {
    child: Child,
    /// The X window id (decimal, as xdotool prints it).
    pub id: String,
    stderr: Option<std::thread::JoinHandle<String>>,
    /// What it has printed on stderr so far, line by line as it comes.
    printed: std::sync::Arc<std::sync::Mutex<String>>,
}

impl XSession {
    /// Starts `Xvfb` with a `width` x `height` screen on a display it picks itself.
    pub fn start(name: &str, width: u32, height: u32) -> XSession {
        let dir = std::env::temp_dir().join(format!("rprpr-x-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        // A display number of this test's own: from a range picked by the process id, one
        // number per session, skipping numbers another server holds (its lock file exists).
        static NEXT: std::sync::atomic::AtomicU32 = std::sync::atomic::AtomicU32::new(0);
        let base = 300 + (std::process::id() % 400) * 16;
        for _attempt in 0..16 {
            let n = base + NEXT.fetch_add(1, std::sync::atomic::Ordering::SeqCst) % 16;
            if Path::new(&format!("/tmp/.X{n}-lock")).exists() {
                continue;
            }
            let display = format!(":{n}");
            // -noreset: by default the server resets when its last client leaves (the
            // readiness probe below), and a window connecting during the reset is refused.
            let mut server = Command::new("Xvfb")
                .arg(&display)
                .args(["-nolisten", "tcp", "-noreset", "-screen", "0"])
                .arg(format!("{width}x{height}x24"))
                .stdout(Stdio::null())
                .stderr(
                    std::fs::File::create(dir.join(format!("xvfb-{n}.log")))
                        .map(Stdio::from)
                        .unwrap_or(Stdio::null()),
                )
                .spawn()
                .expect("Xvfb is installed (./scripts/test installs it)");
            let deadline = Instant::now() + Duration::from_secs(10);
            let answers = loop {
                if matches!(server.try_wait(), Ok(Some(_))) {
                    break false;
                }
                let ok = Command::new("xdotool")
                    .arg("getdisplaygeometry")
                    .env("DISPLAY", &display)
                    .output()
                    .is_ok_and(|o| o.status.success());
                if ok {
                    break true;
                }
                if Instant::now() > deadline {
                    break false;
                }
                std::thread::sleep(Duration::from_millis(50));
            };
            if answers {
                return XSession {
                    server,
                    display,
                    dir,
                };
            }
            let _ = server.kill();
            let _ = server.wait();
            std::thread::sleep(Duration::from_millis(200));
        }
        panic!("Xvfb did not start a display that answers");
    }

    /// Starts `rprpr window ARGS` on this display and waits until it has drawn its first frame.
    pub fn open(&self, args: &[&str]) -> AppWindow {
        self.open_with_env(args, &[])
    }

    /// [`XSession::open`] with extra environment variables.
    pub fn open_with_env(&self, args: &[&str], env: &[(&str, &str)]) -> AppWindow {
        let mut command = Command::new(bin());
        command
            .arg("window")
            .args(args)
            .current_dir(&self.dir)
            .env("DISPLAY", &self.display)
            .env_remove("WAYLAND_DISPLAY")
            .stdout(Stdio::null())
            .stderr(Stdio::piped());
        for (k, v) in env {
            command.env(k, v);
        }
        let mut child = command.spawn().expect("rprpr runs");
        let stderr = child.stderr.take().unwrap();
        let printed = std::sync::Arc::new(std::sync::Mutex::new(String::new()));
        let sink = printed.clone();
        let stderr = std::thread::spawn(move || {
            for line in std::io::BufReader::new(stderr)
                .lines()
                .map_while(Result::ok)
            {
                let mut all = sink.lock().unwrap_or_else(|e| e.into_inner());
                all.push_str(&line);
                all.push('\n');
            }
            sink.lock().unwrap_or_else(|e| e.into_inner()).clone()
        });
        let start = Instant::now();
        let id = loop {
            let out = self.xdotool_output(&["search", "--name", "rprpr"]);
            if let Some(id) = out.lines().next() {
                break id.to_string();
            }
            if let Ok(Some(status)) = child.try_wait() {
                let text = stderr.join().unwrap_or_default();
                let server = std::fs::read_dir(&self.dir)
                    .into_iter()
                    .flatten()
                    .flatten()
                    .filter(|e| e.file_name().to_string_lossy().starts_with("xvfb-"))
                    .map(|e| std::fs::read_to_string(e.path()).unwrap_or_default())
                    .collect::<Vec<_>>()
                    .join("\n");
                panic!(
                    "rprpr window exited ({status}) before its window appeared on {}:\n{text}\nXvfb said:\n{server}",
                    self.display
                );
            }
            if start.elapsed() > Duration::from_secs(60) {
                let _ = child.kill();
                let text = stderr.join().unwrap_or_default();
                panic!("timed out waiting for the window to appear; it printed:\n{text}");
            }
            std::thread::sleep(Duration::from_millis(100));
        };
        // Give it the keyboard focus, as a window manager does when a window is opened or
        // clicked (with no window manager, winit sees keys only after a focus change).
        self.xdotool(&["windowfocus", "--sync", &id]);
        let window = AppWindow {
            child,
            id,
            stderr: Some(stderr),
            printed,
        };
        // Drawn once the screen is no longer black.
        let shot = self.dir.join("first-frame.png");
        self.wait_for(Duration::from_secs(60), "the first frame", || {
            self.screenshot(&shot).ok()?;
            let img = image::open(&shot).ok()?.to_rgb8();
            let lit = img.pixels().filter(|p| p.0.iter().any(|&c| c > 40)).count();
            (lit * 50 > (img.width() * img.height()) as usize).then_some(())
        });
        // Let egui settle its layout (it measures in one frame what it lays out in the next):
        // the screen the same across two reads. (A window that records shows its running time,
        // and one that plays moves: they never stand still, and their tests wait for what they
        // need.)
        if !args.iter().any(|a| *a == "--record" || *a == "--play") {
            self.wait_until_still("the first frames to settle");
        }
        window
    }

    /// Waits until the screen is the same, byte for byte, across two reads a fifth of a
    /// second apart (and the time a screenshot takes): whatever was under way on it (egui's
    /// layout, a menu opening, a scroll, a draft drawn in full) has ended. Fails after 60 s.
    pub fn wait_until_still(&self, what: &str) {
        // BMP: three times quicker to write than PNG, and compared undecoded.
        let path = self.dir.join("still.bmp");
        let read = || {
            self.screenshot(&path).ok()?;
            std::fs::read(&path).ok()
        };
        let mut last: Option<Vec<u8>> = None;
        self.wait_for(Duration::from_secs(60), what, || {
            std::thread::sleep(Duration::from_millis(200));
            let now = read()?;
            let same = last.as_ref() == Some(&now);
            last = Some(now);
            same.then_some(())
        });
    }

    /// Runs `xdotool ARGS` on this display and checks that it succeeded.
    pub fn xdotool(&self, args: &[&str]) {
        let out = Command::new("xdotool")
            .args(args)
            .env("DISPLAY", &self.display)
            .output()
            .expect("xdotool is installed (./scripts/test installs it)");
        assert!(
            out.status.success(),
            "xdotool {args:?} failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }

    /// The standard output of `xdotool ARGS` (empty if it failed).
    pub fn xdotool_output(&self, args: &[&str]) -> String {
        Command::new("xdotool")
            .args(args)
            .env("DISPLAY", &self.display)
            .output()
            .map(|o| String::from_utf8_lossy(&o.stdout).into_owned())
            .unwrap_or_default()
    }

    /// A screenshot of the whole screen, through ImageMagick's `import`.
    pub fn screenshot(&self, path: &Path) -> Result<(), String> {
        let out = Command::new("import")
            .args(["-window", "root"])
            .arg(path)
            .env("DISPLAY", &self.display)
            .output()
            .map_err(|e| format!("ImageMagick's import: {e}"))?;
        if out.status.success() {
            Ok(())
        } else {
            Err(String::from_utf8_lossy(&out.stderr).into_owned())
        }
    }

    /// The screenshot cropped to the window's top-left `w` x `h` pixels (the window sits at the
    /// screen's origin: there is no window manager to move it).
    pub fn window_pixels(&self, w: u32, h: u32) -> image::RgbImage {
        let path = self.dir.join("shot.png");
        self.screenshot(&path).unwrap();
        let img = image::open(&path).unwrap().to_rgb8();
        image::imageops::crop_imm(&img, 0, 0, w, h).to_image()
    }

    /// Polls `check` every 100 ms until it returns something, or panics after `limit` (with a
    /// screenshot of the display, named in the message).
    pub fn wait_for<T>(
        &self,
        limit: Duration,
        what: &str,
        mut check: impl FnMut() -> Option<T>,
    ) -> T {
        let start = Instant::now();
        loop {
            if let Some(v) = check() {
                return v;
            }
            if start.elapsed() >= limit {
                // What the screen showed then, for the one who reads the failure.
                let shot = self.dir.join("timed-out.png");
                let seen = match self.screenshot(&shot) {
                    Ok(()) => format!("the screen then: {}", shot.display()),
                    Err(e) => format!("no screenshot: {e}"),
                };
                panic!("timed out waiting for {what} ({seen})");
            }
            std::thread::sleep(Duration::from_millis(100));
        }
    }

    /// Presses Ctrl S in the window and reads back the scene it saves (the first save of a
    /// window goes to `rprpr-scene-1.toml` in its working directory, later ones to the same
    /// file). The file of an earlier save is deleted first and this save's awaited: the window
    /// writes a scene whole or not at all (`rprpr::io::staged`), so the file is there once it
    /// is complete. (Waiting instead for a newer modification time hung when two saves fell in
    /// one tick of the file system's clock.)
    pub fn save_scene(&self, window: &AppWindow) -> rprpr::scene::Scene {
        let path = self.dir.join("rprpr-scene-1.toml");
        match std::fs::remove_file(&path) {
            Ok(()) => {}
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => panic!("cannot delete the last save {}: {e}", path.display()),
        }
        self.key(window, "ctrl+s");
        self.wait_for(Duration::from_secs(20), "the saved scene", || {
            rprpr::scene::read(&path).ok()
        })
    }

    /// Sends the key chord `keys` (xdotool's names: `ctrl+s`, `Next`, `F12`) with the pointer
    /// over the window, so that the keyboard focus (which follows the pointer without a
    /// window manager) is the window's.
    pub fn key(&self, window: &AppWindow, keys: &str) {
        self.move_to(window, [5.0, 5.0], &[]);
        self.xdotool(&["key", "--delay", "30", keys]);
    }

    /// Moves the pointer to `at` (window pixels, rounded to whole ones), then runs the xdotool
    /// commands `then` in the same call (`sleep 0.1`, `mousedown 1`, ...).
    pub fn move_to(&self, window: &AppWindow, at: [f32; 2], then: &[&str]) {
        let (x, y) = (format!("{}", at[0].round()), format!("{}", at[1].round()));
        let mut args = vec!["mousemove", "--window", &window.id, &x, &y];
        args.extend(then);
        self.xdotool(&args);
    }

    /// A press at `from`, moves through `path` and a release at its end (window pixels), with
    /// `pause_ms` between moves.
    pub fn drag(&self, window: &AppWindow, from: [f32; 2], path: &[[f32; 2]], pause_ms: u32) {
        let mut args: Vec<String> = Vec::new();
        let move_to = |args: &mut Vec<String>, p: [f32; 2]| {
            args.extend([
                "mousemove".to_string(),
                "--window".into(),
                window.id.clone(),
                format!("{}", p[0].round()),
                format!("{}", p[1].round()),
                "sleep".into(),
                format!("{}", f64::from(pause_ms) / 1000.0),
            ]);
        };
        move_to(&mut args, from);
        args.extend(["mousedown".to_string(), "1".into()]);
        for &p in path {
            move_to(&mut args, p);
        }
        args.extend(["mouseup".to_string(), "1".into()]);
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        self.xdotool(&refs);
    }

    /// A left click at `at` (window pixels).
    pub fn click(&self, window: &AppWindow, at: [f32; 2]) {
        self.move_to(window, at, &["sleep", "0.1"]);
        self.xdotool(&["click", "1"]);
    }
}

impl AppWindow {
    /// The process id.
    pub fn pid(&self) -> u32 {
        self.child.id()
    }

    /// Whether the process is still running.
    pub fn alive(&mut self) -> bool {
        self.child.try_wait().ok().flatten().is_none()
    }

    /// Resident memory of the process, MB (from /proc).
    pub fn resident_mb(&self) -> f64 {
        self.memory_mb("VmRSS")
    }

    /// The most resident memory the process has held so far, MB (from /proc).
    pub fn peak_mb(&self) -> f64 {
        self.memory_mb("VmHWM")
    }

    /// The field `key` (in kB) of the process's /proc status, MB; 0 once it has exited.
    fn memory_mb(&self, key: &str) -> f64 {
        let status =
            std::fs::read_to_string(format!("/proc/{}/status", self.pid())).unwrap_or_default();
        status
            .lines()
            .find_map(|l| l.strip_prefix(key)?.strip_prefix(':'))
            .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<f64>().ok())
            .map(|kb| kb / 1024.0)
            .unwrap_or(0.0)
    }

    /// What the window has printed on stderr so far (its reports: "opened …", "scene saved
    /// to …", errors).
    pub fn printed(&self) -> String {
        self.printed
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clone()
    }

    /// Sends `signal` (a `kill -s` name: TERM, INT) and waits up to `limit` for the window to
    /// exit: its exit status and what it printed, or `None` if it was still running (it is
    /// then killed).
    pub fn signal_and_wait(
        self,
        signal: &str,
        limit: Duration,
    ) -> Option<(std::process::ExitStatus, String)> {
        let _ = Command::new("kill")
            .args(["-s", signal, &self.child.id().to_string()])
            .status();
        self.wait_for_exit(limit)
    }

    /// Waits up to `limit` for the window to exit by itself (Ctrl Q): its exit status and what
    /// it printed, or `None` if it was still running (it is then killed).
    pub fn wait_for_exit(mut self, limit: Duration) -> Option<(std::process::ExitStatus, String)> {
        let start = Instant::now();
        while start.elapsed() < limit {
            if let Ok(Some(status)) = self.child.try_wait() {
                let printed = self
                    .stderr
                    .take()
                    .and_then(|h| h.join().ok())
                    .unwrap_or_default();
                return Some((status, printed));
            }
            std::thread::sleep(Duration::from_millis(50));
        }
        None
    }

    /// Waits for the window to print a line containing every one of `needles` (30 s at most),
    /// and returns that line.
    pub fn wait_printed(&self, needles: &[&str]) -> String {
        let start = Instant::now();
        loop {
            if let Some(line) = self
                .printed()
                .lines()
                .find(|l| needles.iter().all(|n| l.contains(n)))
            {
                return line.to_string();
            }
            assert!(
                start.elapsed() < Duration::from_secs(30),
                "the window did not print {needles:?}; it printed:\n{}",
                self.printed()
            );
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    /// Closes the window (SIGTERM) and returns what it printed on stderr.
    pub fn close(mut self) -> String {
        let _ = Command::new("kill")
            .arg(self.child.id().to_string())
            .status();
        let _ = self.child.wait();
        self.stderr
            .take()
            .and_then(|h| h.join().ok())
            .unwrap_or_default()
    }
}

impl Drop for AppWindow {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

impl Drop for XSession {
    /// SIGTERM, so that the server removes its socket and lock file.
    fn drop(&mut self) {
        let _ = Command::new("kill")
            .arg(self.server.id().to_string())
            .status();
        let _ = self.server.wait();
    }
}
