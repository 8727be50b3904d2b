//! Every command against faults, extremes and interruption (issue 10): out-of-range and
//! absurd values are refused with a message naming the key and its range, loops are bounded,
//! write errors end in status 1 with a message, `fk --batch` answers every line whatever its
//! bytes, outputs appear whole or not at all, and no answer is confidently wrong.
//!
//! Commands run from outside the process, as a user would run them. Each run has a generous
//! deadline: a run past it is a hang (a bound missing), never a timing measurement.

use crate::common;

use proptest::prelude::*;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

/// The binary under test (`RPRPR_BIN` may name another build, to reproduce old failures).
fn bin() -> String {
    std::env::var("RPRPR_BIN").unwrap_or_else(|_| env!("CARGO_BIN_EXE_rprpr").to_string())
}

/// A run past this is a hang.
const DEADLINE: Duration = Duration::from_secs(120);

/// Waits for `child` up to [`DEADLINE`], killing it and failing the test past that.
fn wait_bounded(mut child: Child, what: &str) -> Output {
    let started = Instant::now();
    loop {
        match child.try_wait().expect("wait works") {
            Some(_) => return child.wait_with_output().expect("output is readable"),
            None if started.elapsed() > DEADLINE => {
                let _ = child.kill();
                let _ = child.wait();
                panic!("{what} did not end within {DEADLINE:?}: an unbounded loop");
            }
            None => std::thread::sleep(Duration::from_millis(20)),
        }
    }
}

/// Runs `rprpr args` with `stdin` as input and the environment `env`.
fn run_with(args: &[&str], stdin: &[u8], env: &[(&str, &str)]) -> Output {
    let mut child = Command::new(bin())
        .args(args)
        .envs(env.iter().copied())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let mut input = child.stdin.take().unwrap();
    let bytes = stdin.to_vec();
    let writer = std::thread::spawn(move || {
        let _ = input.write_all(&bytes);
    });
    let out = wait_bounded(child, &format!("{args:?}"));
    let _ = writer.join();
    out
}

fn run(args: &[&str]) -> Output {
    run_with(args, b"", &[])
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// The run failed cleanly: status 1 (2 where the command line's parser refused a value), no
/// panic, and a message containing every `needle`.
fn fails_cleanly(out: &Output, what: &str, needles: &[&str]) {
    let err = stderr(out);
    assert!(
        matches!(out.status.code(), Some(1 | 2)),
        "{what}: status {:?}, stderr: {err}",
        out.status
    );
    assert!(!err.contains("panicked"), "{what} panicked: {err}");
    for needle in needles {
        assert!(
            err.to_lowercase().contains(&needle.to_lowercase()),
            "{what}: stderr does not mention '{needle}': {err}"
        );
    }
}

/// Never a panic or a signal: status 0 or 1, or 2 (the command line's own usage errors).
fn ends_normally(out: &Output, what: &str) {
    let err = stderr(out);
    assert!(
        matches!(out.status.code(), Some(0..=2)),
        "{what}: status {:?}: {err}",
        out.status
    );
    assert!(!err.contains("panicked"), "{what} panicked: {err}");
    if out.status.code() != Some(0) {
        assert!(err.contains("error"), "{what}: failed without a message");
    }
}

/// A fresh folder for one test.
fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rprpr-hardening-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn write_file(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// Names in `dir`, sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// A scene: the paper's design, starting in mode 1 at (0.9, 0.5), with `extra` TOML tables.
fn scene(extra: &str) -> String {
    format!(
        "[start]\nl1 = 0.9\nl2 = 0.5\nmode = 1\n[[reference]]\nt = 0.0\nl1 = 0.9\nl2 = 0.5\n[[reference]]\nt = 1.0\nl1 = 1.0\nl2 = 0.6\n[simulation]\nduration = 1.0\n{extra}"
    )
}

// ---- Crashes, aborts, hangs: every physical input has a range ----

#[test]
fn absurd_dynamics_values_are_refused_with_their_range() {
    let dir = folder("absurd");
    let cases = [
        ("[dynamics]\ngravity = 1e200\n", "[dynamics] gravity"),
        ("[dynamics]\nmass = 1e-8\n", "[dynamics] mass"),
        ("[dynamics]\nkp = 1e12\n", "[dynamics] kp"),
        ("[dynamics]\nkd = 1e300\n", "[dynamics] kd"),
        ("[dynamics]\nfriction = 1e30\n", "[dynamics] friction"),
        ("[dynamics]\nslider_mass = 1e30\n", "[dynamics] slider_mass"),
    ];
    for (i, (table, key)) in cases.iter().enumerate() {
        let path = write_file(&dir, &format!("s{i}.toml"), &scene(table));
        let out = run(&["simulate", path.to_str().unwrap()]);
        fails_cleanly(&out, table, &[key, "valid range"]);
    }
    // Too fine a sample grid (it used to allocate hundreds of GB).
    let path = write_file(
        &dir,
        "fine.toml",
        &scene("").replace("duration = 1.0", "duration = 1.0\nsample_interval = 1e-8"),
    );
    let out = run(&["simulate", path.to_str().unwrap()]);
    fails_cleanly(
        &out,
        "sample_interval 1e-8",
        &["sample_interval", "valid range"],
    );
    let path = write_file(
        &dir,
        "many.toml",
        &scene("").replace(
            "duration = 1.0",
            "duration = 3000.0\nsample_interval = 1e-5",
        ),
    );
    let out = run(&["simulate", path.to_str().unwrap()]);
    fails_cleanly(&out, "3e8 samples", &["sample_interval", "limit"]);
    // Extreme start poses.
    for (start, key) in [
        ("[start]\ny = 1e10\nphi = 0.0\n", "[start] y"),
        ("[start]\ny = 0.3\nphi = 1e300\n", "[start] phi"),
        (
            "[start]\ny = 0.3\nphi = 0.0\ny_dot = 1e200\n",
            "[start] y_dot",
        ),
        ("[start]\nl1 = 6e5\nl2 = 0.5\n", "[start] l1"),
    ] {
        let text = format!("{start}[simulation]\nduration = 1.0\n");
        let path = write_file(&dir, "start.toml", &text);
        let out = run(&["simulate", path.to_str().unwrap()]);
        fails_cleanly(&out, start, &[key, "valid range"]);
    }
}

#[test]
fn stiff_dynamics_within_range_say_so() {
    // A tiny, light platform with the stiffest allowed damping: every value is in range, but
    // the explicit integrator would need steps far below its minimum. It used to run for
    // minutes; now it says the dynamics are too stiff.
    let dir = folder("stiff");
    let text = "[design]\na1 = 0.004\na2 = -0.002\nb1 = 0.006\nb2 = 0.005\n\
                [dynamics]\nmass = 0.001\nkp = 1e6\nkd = 1e4\n\
                [start]\ny = 0.003\nphi = 0.5\nphi_dot = 1000.0\n[simulation]\nduration = 5.0\n";
    let path = write_file(&dir, "stiff.toml", text);
    let out = run(&["simulate", path.to_str().unwrap()]);
    fails_cleanly(&out, "stiff scene", &["too stiff", "lower kp or kd"]);
    // The same scene, less damped, is within reach and simulates.
    let path = write_file(&dir, "ok.toml", &text.replace("kd = 1e4", "kd = 0.0"));
    let out = run(&["simulate", path.to_str().unwrap()]);
    assert!(out.status.success(), "{}", stderr(&out));
}

#[test]
fn huge_lengths_are_refused_everywhere() {
    let dir = folder("huge");
    for l in ["6e5", "1e30", "1e52", "1e77"] {
        let out = run(&["fk", "--l1", l, "--l2", "0.5"]);
        fails_cleanly(
            &out,
            &format!("fk --l1 {l}"),
            &["l1", "valid range", "600 m"],
        );
        let out = run(&[
            "render",
            "--panel",
            "joint",
            &format!("--l1={l}"),
            "--out",
            dir.join("x.png").to_str().unwrap(),
        ]);
        fails_cleanly(&out, &format!("render --l1={l}"), &["l1", "valid range"]);
    }
    // A loop vertex far out used to hang `track`.
    let path = write_file(&dir, "far.csv", "l1,l2\n0.9,0.5\n6e5,0.5\n1.0,0.6\n");
    let out = run(&["track", "--loop", path.to_str().unwrap()]);
    fails_cleanly(&out, "track to 6e5", &["line 3", "valid range"]);
    let out = run(&["field", "--view", "0,1e300,0,1", "--size", "8x8"]);
    fails_cleanly(&out, "field --view 1e300", &["--view", "valid range"]);
    assert!(!dir.join("x.png").exists());
}

#[test]
fn frame_counts_are_bounded() {
    let dir = folder("frames");
    let frames = ["render", "--panel", "joint", "--frames", "1000000000"];
    let out = run(&out_to(&frames, &dir.join("x.png")));
    fails_cleanly(&out, "render --frames 1e9", &["--frames", "valid range"]);
}

// ---- Write errors on standard output ----

#[cfg(unix)]
#[test]
fn a_full_standard_output_is_an_error_not_a_panic() {
    let dir = folder("devfull");
    let loop_file = write_file(&dir, "loop.csv", "l1,l2\n0.9,0.5\n1.0,0.6\n1.1,0.5\n");
    let commands: Vec<Vec<&str>> = vec![
        vec!["fk", "--l1", "0.9", "--l2", "0.5"],
        vec!["fk", "--l1", "0.9", "--l2", "0.5", "--json"],
        vec!["ik", "--y", "0.3", "--phi", "0.5"],
        vec!["singular"],
        vec!["singular", "--json", "--curves", "100"],
        vec!["track", "--loop", loop_file.to_str().unwrap()],
        vec!["simulate", "--preset", "singular-transition"],
        vec!["presets"],
        vec!["field", "--view", "0,2,0,2", "--size", "8x8"],
    ];
    for args in commands {
        let full = std::fs::File::options()
            .write(true)
            .open("/dev/full")
            .expect("/dev/full exists");
        let child = Command::new(bin())
            .args(&args)
            .stdout(full)
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let out = wait_bounded(child, &format!("{args:?} > /dev/full"));
        fails_cleanly(&out, &format!("{args:?} > /dev/full"), &["standard output"]);
    }
    // Batch mode too.
    let full = std::fs::File::options()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let mut child = Command::new(bin())
        .args(["fk", "--batch"])
        .stdin(Stdio::piped())
        .stdout(full)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(b"{\"l1\": 0.9, \"l2\": 0.5}\n")
        .unwrap();
    let out = wait_bounded(child, "fk --batch > /dev/full");
    fails_cleanly(&out, "fk --batch > /dev/full", &["standard output"]);
    // A failing standard error has nowhere to report to: status 1, not a panic (101).
    let full = std::fs::File::options()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let child = Command::new(bin())
        .args(["fk", "--l1", "-1", "--l2", "0.5"])
        .stdout(Stdio::piped())
        .stderr(full)
        .spawn()
        .unwrap();
    let out = wait_bounded(child, "fk 2> /dev/full");
    assert_eq!(out.status.code(), Some(1));
}

// ---- fk --batch answers every line whatever its bytes ----

#[test]
fn batch_answers_every_line_whatever_its_bytes() {
    let mut input = Vec::new();
    input.extend_from_slice(b"\xEF\xBB\xBF{\"l1\": 0.9, \"l2\": 0.5}\n"); // BOM on line 1
    input.extend_from_slice(b"{\"l1\": 0.9, \"l2\": \xFF\xFE}\n"); // not UTF-8
    input.extend_from_slice(b"{\"l1\": 1.0, \"l2\": 0.7}\r\n"); // CRLF
    input.extend_from_slice(b"\xC3\x28\n"); // invalid sequence
    input.extend_from_slice(b"{\"l1\": 1e52, \"l2\": 0.5}\n"); // out of range
    input.extend_from_slice(&vec![b' '; 2 << 20]); // a 2 MiB line
    input.push(b'\n');
    input.extend_from_slice(b"{\"l1\": 0.9, \"l2\": 0.5}"); // no final newline
    let out = run_with(&["fk", "--batch"], &input, &[]);
    assert_eq!(out.status.code(), Some(1), "bad lines make the status 1");
    let text = String::from_utf8(out.stdout).expect("the answers are UTF-8");
    let lines: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).expect("each answer is JSON"))
        .collect();
    assert_eq!(lines.len(), 7, "one answer per line: {text}");
    for i in [0, 2, 6] {
        assert_eq!(lines[i]["real_count"], 4, "line {}: {}", i + 1, lines[i]);
    }
    for (i, needle) in [
        (1, "UTF-8"),
        (3, "UTF-8"),
        (4, "valid range"),
        (5, "longer than"),
    ] {
        let e = lines[i]["error"].as_str().expect("an error line");
        assert!(e.contains(&format!("line {}", i + 1)), "{e}");
        assert!(e.contains(needle), "{e}");
    }
}

proptest! {
    #![proptest_config(common::cases(24))]

    #[test]
    fn batch_survives_random_bytes(lines in prop::collection::vec(prop::collection::vec(any::<u8>(), 0..40), 1..8)) {
        let mut input = Vec::new();
        let mut count = 0;
        for mut l in lines {
            l.retain(|&b| b != b'\n');
            input.extend_from_slice(&l);
            input.push(b'\n');
            count += 1;
        }
        let out = run_with(&["fk", "--batch"], &input, &[]);
        ends_normally(&out, "fk --batch");
        let text = String::from_utf8(out.stdout).expect("UTF-8 answers");
        prop_assert_eq!(text.lines().count(), count);
    }

    #[test]
    fn scene_values_never_crash_or_hang(
        key in prop::sample::select(vec![
            "mass", "slider_mass", "gravity", "friction", "kp", "kd",
            "y", "phi", "y_dot", "phi_dot", "t2", "l1_2", "duration", "sample_interval",
        ]),
        value in prop::sample::select(vec![
            "0.0", "-1.0", "1e-300", "1e-8", "1e-3", "0.5", "1.0", "250.0", "1e6", "1e12",
            "1e200", "1.7e308", "nan", "inf", "-inf", "true",
        ]),
    ) {
        let v = |k: &str, default: &str| if k == key { value.to_string() } else { default.to_string() };
        let text = format!(
            "[dynamics]\nmass = {}\nslider_mass = {}\ngravity = {}\nfriction = {}\nkp = {}\nkd = {}\n\
             [start]\ny = {}\nphi = {}\ny_dot = {}\nphi_dot = {}\n\
             [[reference]]\nt = 0.0\nl1 = 0.9\nl2 = 0.5\n[[reference]]\nt = {}\nl1 = {}\nl2 = 0.6\n\
             [simulation]\nduration = {}\nsample_interval = {}\n",
            v("mass", "1.0"), v("slider_mass", "0.0"), v("gravity", "9.81"), v("friction", "1.0"),
            v("kp", "400.0"), v("kd", "40.0"), v("y", "0.3"), v("phi", "0.4"), v("y_dot", "0.0"),
            v("phi_dot", "0.0"), v("t2", "1.0"), v("l1_2", "1.0"), v("duration", "1.0"),
            v("sample_interval", "0.01"),
        );
        let dir = folder(&format!("prop-{key}"));
        let path = write_file(&dir, "s.toml", &text);
        let out = run(&["simulate", path.to_str().unwrap()]);
        ends_normally(&out, &format!("{key} = {value}"));
        if !out.status.success() {
            let err = stderr(&out);
            let name = key.trim_end_matches("_2").trim_end_matches('2');
            prop_assert!(
                err.contains(name) || err.contains("stiff") || err.contains("diverged")
                    || err.contains("outside R4") || err.contains("TOML") || err.contains("invalid"),
                "{} = {}: {}", key, value, err
            );
        }
    }

    #[test]
    fn numbers_on_the_command_line_never_crash(
        which in 0usize..6,
        value in prop::sample::select(vec![
            "0", "-0", "1e-320", "0.4000000000001", "1e300", "-1e300", "nan", "inf", "1e52",
            "6e5", "12", "abc", "", "0x10", "1,2", "99999999999999999999",
        ]),
    ) {
        let args: Vec<String> = match which {
            0 => vec!["fk".into(), "--l1".into(), value.into(), "--l2".into(), "0.5".into()],
            1 => vec!["ik".into(), "--y".into(), value.into(), "--phi".into(), "0.1".into()],
            2 => vec!["--design".into(), format!("0.4,{value},0.6,0.5"), "singular".into()],
            3 => vec!["design-map".into(), "--b1".into(), value.into(), "--bare".into(),
                      "--size".into(), "8x8".into(), "--out".into(),
                      folder("dm").join("m.png").to_string_lossy().into_owned()],
            4 => vec!["field".into(), "--view".into(), format!("0,{value},0,2"), "--size".into(), "8x8".into()],
            _ => vec!["singular".into(), "--curves".into(), value.into()],
        };
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = run(&args);
        ends_normally(&out, &format!("{args:?}"));
    }
}

#[test]
fn the_window_state_keeps_inputs_in_their_ranges() {
    // The window's number boxes and drags go through the same checks as the scene format.
    use rprpr::app::state::AppState;
    use rprpr::model::limits;
    let mut state = AppState::new(common::PAPER);
    state.set_joints(1e30, 0.5);
    let [l1, l2] = state.joints();
    assert!(l1 <= limits::lengths(common::PAPER.scale()).max, "{l1}");
    assert!((l2 - 0.5).abs() < 1e-12);
    let mut p = state.params;
    p.gravity = 1e200;
    assert!(
        p.validated().is_err(),
        "the control tab applies only validated parameters"
    );
    p.gravity = 9.81;
    p.kp = 1e12;
    let e = p.validated().unwrap_err().to_string();
    assert!(e.contains("kp") && e.contains("valid range"), "{e}");
}

// ---- Outputs: whole or not at all ----

#[cfg(unix)]
#[test]
fn pngs_written_to_a_full_disk_fail() {
    let full = Path::new("/dev/full");
    for args in [
        out_to(&FIELD, full),
        out_to(&["design-map", "--bare", "--size", "16x16"], full),
    ] {
        let out = run(&args);
        fails_cleanly(&out, &format!("{args:?}"), &["/dev/full"]);
    }
}

#[cfg(unix)]
#[test]
fn a_recording_is_never_renamed_over_a_pipe_or_device() {
    use std::os::unix::fs::FileTypeExt;
    let dir = folder("fifo");
    let fifo = dir.join("x.gif");
    let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
    // SAFETY: a valid NUL-terminated path.
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o644) }, 0);
    let out = run(&record_args(fifo.to_str().unwrap(), "0.2"));
    fails_cleanly(&out, "record onto a FIFO", &["x.gif", "not a regular file"]);
    let kind = std::fs::metadata(&fifo).unwrap().file_type();
    assert!(kind.is_fifo(), "the FIFO was replaced");
    assert_eq!(names(&dir), vec!["x.gif"], "no temporary file is left");
}

#[test]
fn a_failed_write_leaves_no_file() {
    let dir = folder("nofile");
    let out = run(&out_to(&FIELD, &dir.join("missing/x.png")));
    fails_cleanly(&out, "field --out into a missing folder", &["missing"]);
    let out = run(&out_to(&FIELD, &dir.join("ok.png")));
    assert!(out.status.success(), "{}", stderr(&out));
    assert_eq!(names(&dir), vec!["ok.png"], "no temporary file is left");
    let img = image::open(dir.join("ok.png")).expect("a whole PNG");
    assert_eq!((img.width(), img.height()), (16, 16));
}

/// A small field picture, 16 x 16 pixels, without its `--out`.
const FIELD: [&str; 5] = ["field", "--view", "0,2,0,2", "--size", "16x16"];

/// `args`, then `--out out`.
fn out_to<'a>(args: &[&'a str], out: &'a Path) -> Vec<&'a str> {
    [args, &["--out", out.to_str().unwrap()]].concat()
}

fn record_args<'a>(out: &'a str, seconds: &'a str) -> Vec<&'a str> {
    vec![
        "record",
        "--preset",
        "encircle-lambda-pi",
        "--size",
        "64x48",
        "--fps",
        "10",
        "--duration",
        seconds,
        "--quiet",
        "--out",
        out,
    ]
}

#[cfg(unix)]
#[test]
fn an_interrupted_recording_leaves_nothing() {
    for (signal, status) in [(libc::SIGTERM, 143), (libc::SIGINT, 130)] {
        for name in ["x.gif", "x.png", "frames/"] {
            let dir = folder(&format!("interrupt-{signal}"));
            let target = dir.join(name);
            let child = Command::new(bin())
                .args(record_args(target.to_str().unwrap(), "600"))
                .stdout(Stdio::piped())
                .stderr(Stdio::piped())
                .spawn()
                .unwrap();
            // Interrupt once the staged output exists (the recording is under way).
            let started = Instant::now();
            while names(&dir).is_empty() && started.elapsed() < Duration::from_secs(60) {
                std::thread::sleep(Duration::from_millis(20));
            }
            std::thread::sleep(Duration::from_millis(300));
            // SAFETY: signalling our own child process.
            unsafe { libc::kill(child.id() as i32, signal) };
            let out = wait_bounded(child, "interrupted record");
            assert_eq!(out.status.code(), Some(status), "{name}: {}", stderr(&out));
            assert!(stderr(&out).contains("interrupted"), "{}", stderr(&out));
            assert!(names(&dir).is_empty(), "{name}: left {:?}", names(&dir));
        }
    }
}

#[cfg(unix)]
#[test]
fn an_interrupted_computation_ends_at_once() {
    // Nothing is staged yet while the field is computed: Ctrl C ends the run at once.
    let dir = folder("interrupt-field");
    let target = dir.join("big.png");
    let child = Command::new(bin())
        .args([
            "field",
            "--view",
            "0,2,0,2",
            "--size",
            "16000x16000",
            "--out",
        ])
        .arg(&target)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(500));
    // SAFETY: signalling our own child process.
    unsafe { libc::kill(child.id() as i32, libc::SIGINT) };
    let out = wait_bounded(child, "interrupted field");
    assert_eq!(out.status.code(), Some(130), "{}", stderr(&out));
    assert!(names(&dir).is_empty(), "left {:?}", names(&dir));
}

#[test]
fn two_recordings_to_one_path_give_one_whole_file() {
    // Two recordings of different lengths at once: the file is one of them, whole.
    let dir = folder("twice");
    let target = dir.join("x.gif");
    let spawn = |seconds: &str| {
        Command::new(bin())
            .args(record_args(target.to_str().unwrap(), seconds))
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap()
    };
    let (a, b) = (spawn("3"), spawn("1"));
    let (a, b) = (wait_bounded(a, "record a"), wait_bounded(b, "record b"));
    assert!(a.status.success(), "{}", stderr(&a));
    assert!(b.status.success(), "{}", stderr(&b));
    assert_eq!(names(&dir), vec!["x.gif"]);
    let decoder = gif::DecodeOptions::new()
        .read_info(std::fs::File::open(&target).unwrap())
        .expect("a whole GIF");
    let mut delay_cs = 0u32;
    for frame in decoder.into_iter() {
        delay_cs += u32::from(frame.expect("every frame decodes").delay);
    }
    assert!(
        delay_cs == 110 || delay_cs == 310,
        "the GIF lasts {delay_cs} cs: a mix of the two recordings"
    );
}

#[test]
fn a_png_folder_keeps_no_older_frames() {
    let dir = folder("pngdir");
    let frames = dir.join("frames");
    std::fs::create_dir_all(&frames).unwrap();
    for k in 0..40 {
        std::fs::write(frames.join(format!("frame_{k:05}.png")), b"old").unwrap();
    }
    std::fs::write(frames.join("notes.txt"), b"mine").unwrap();
    let out = run(&record_args(&format!("{}/", frames.display()), "0.5"));
    assert!(out.status.success(), "{}", stderr(&out));
    let expected: Vec<String> = (0..6)
        .map(|k| format!("frame_{k:05}.png"))
        .chain(["notes.txt".to_string()])
        .collect();
    assert_eq!(names(&frames), expected);
    assert_eq!(names(&dir), vec!["frames"], "no staged folder is left");
    for k in 0..6 {
        image::open(frames.join(format!("frame_{k:05}.png"))).expect("a new, whole frame");
    }
}

#[cfg(unix)]
#[test]
fn a_failing_ffmpeg_is_reported_with_what_it_said() {
    use std::os::unix::fs::PermissionsExt;
    let dir = folder("ffmpeg");
    let script = |name: &str, body: &str| {
        let path = dir.join(name);
        std::fs::write(&path, format!("#!/bin/sh\n{body}\n")).unwrap();
        std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o755)).unwrap();
        path
    };
    let no_encoder = script(
        "no-encoder",
        "echo \"Unknown encoder 'libx264'\" >&2\nexit 1",
    );
    let writes_nothing = script("writes-nothing", "cat > /dev/null\nexit 0");
    let out_dir = folder("ffmpeg-out");
    let target = out_dir.join("x.mp4");
    for (program, needles) in [
        ("/bin/false", vec!["/bin/false", "failed"]),
        (
            no_encoder.to_str().unwrap(),
            vec!["Unknown encoder 'libx264'"],
        ),
        (writes_nothing.to_str().unwrap(), vec!["output is missing"]),
    ] {
        let out = run_with(
            &record_args(target.to_str().unwrap(), "2"),
            b"",
            &[("RPRPR_FFMPEG", program)],
        );
        fails_cleanly(&out, program, &needles);
        assert!(
            names(&out_dir).is_empty(),
            "{program}: left {:?}",
            names(&out_dir)
        );
    }
}

// ---- Confident wrong answers ----

#[test]
fn a_loop_from_lambda_pi_is_refused_or_a_bijection() {
    let design = common::PAPER;
    let q = rprpr::model::singular::lambda_pi(&design);
    let loop_ = common::polygon(q.l1, q.l2, 0.1, 8, 0.0);
    let mut vertices = vec![[q.l1, q.l2]];
    vertices.extend(loop_);
    match rprpr::model::tracking::Tracker::around_loop(design, &vertices) {
        Ok(r) => {
            let mut seen = r.permutation;
            seen.sort();
            assert_eq!(seen, [0, 1, 2, 3, 4, 5], "{:?}", r.permutation);
        }
        Err(e) => assert!(e.to_string().contains("coincide"), "{e}"),
    }
    // The same through the command line.
    let dir = folder("lambda-pi");
    let mut csv = String::from("l1,l2\n");
    for v in &vertices {
        csv += &format!("{},{}\n", v[0], v[1]);
    }
    let path = write_file(&dir, "loop.csv", &csv);
    let out = run(&["track", "--loop", path.to_str().unwrap(), "--json"]);
    if out.status.success() {
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let mut p: Vec<u64> = v["permutation"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap())
            .collect();
        p.sort();
        assert_eq!(p, vec![1, 2, 3, 4, 5, 6]); // numbered from 1
    } else {
        fails_cleanly(&out, "track from lambda_pi", &["coincide"]);
    }
}

#[test]
fn messages_state_the_real_limit_and_the_right_key() {
    let out = run(&["--design", "0.4,0.4000000000001,0.6,0.5", "singular"]);
    fails_cleanly(
        &out,
        "a1 ~ a2",
        &[
            "must differ by at least 6e-10 m",
            "1e-9 times",
            "but differ by 9.99",
        ],
    );
    let out = run(&[
        "design-map",
        "--b1",
        "1e300",
        "--out",
        folder("b1").join("m.png").to_str().unwrap(),
    ]);
    fails_cleanly(&out, "design-map --b1 1e300", &["--b1", "valid range"]);
    assert!(!stderr(&out).contains("a1 ="), "{}", stderr(&out));
}

#[test]
fn a_caption_is_one_line_of_printable_text() {
    let dir = folder("caption");
    let path = write_file(
        &dir,
        "c.toml",
        &scene("[[animation.caption]]\nfrom = 0.0\nto = 1.0\ntext = \"two\\nlines\"\n"),
    );
    let out = run(&["simulate", path.to_str().unwrap()]);
    fails_cleanly(
        &out,
        "caption with a newline",
        &["caption", "control character"],
    );
    let out = run(&[
        "render",
        "--panel",
        "joint",
        "--caption",
        "two\nlines",
        "--out",
        dir.join("x.png").to_str().unwrap(),
    ]);
    fails_cleanly(
        &out,
        "render --caption",
        &["--caption", "control character"],
    );
}

#[test]
fn a_window_recording_that_cannot_start_is_a_failure() {
    let out = run(&["window", "--record", "nope/x.gif", "--record-seconds", "1"]);
    fails_cleanly(&out, "window --record nope/x.gif", &["nope"]);
}

#[test]
fn answers_at_the_edge_of_the_length_range_are_right() {
    // The range is where the forward kinematics is still right: at its top the residuals of
    // all six solutions are small, for the paper's design and for extreme ones.
    use rprpr::model::{Design, limits};
    for design in [
        common::PAPER,
        Design::new(1000.0, -1000.0, 0.001, 0.001).unwrap(),
        Design::new(0.001, -0.001, 1000.0, 0.001).unwrap(),
        Design::new(0.4, 0.4 + 1e-9, 0.6, 0.5).unwrap(),
    ] {
        let top = limits::lengths(design.scale()).max;
        for (l1, l2) in [(top, top), (top, 0.5 * top), (0.999 * top, top), (top, 0.0)] {
            let r = common::worst_residual(&design, l1, l2);
            assert!(r < 1e-6, "{design:?} at ({l1}, {l2}): residual {r:e}");
        }
    }
}

#[test]
fn the_window_says_when_its_simulation_cannot_go_on() {
    use rprpr::app::state::AppState;
    use rprpr::model::Design;
    use rprpr::model::dynamics::Params;
    let design = Design::new(0.004, -0.002, 0.006, 0.005).unwrap();
    let mut state = AppState::new(design);
    state.params = Params {
        mass: 0.001,
        kp: 1e6,
        kd: 1e4,
        ..Params::default()
    }
    .validated()
    .expect("every value is within its range");
    state.run();
    state.advance_to(0.5);
    let failure = state.dynamics_failure().expect("the integrator gave up");
    assert!(failure.contains("too stiff"), "{failure}");
    assert!(!state.is_running());
    let shown = state.recording.message.clone().unwrap_or_default();
    assert!(shown.contains("the simulation stopped"), "{shown}");
}

// ---- Every input file is read with a bound (issue 24) ----

/// The limits of docs/ranges.md, "Input files": a scene file, a loop CSV.
const SCENE_LIMIT: u64 = rprpr::io::bounded::SCENE_LIMIT;
const LOOP_LIMIT: u64 = rprpr::io::bounded::LOOP_LIMIT;

/// Runs `rprpr args` to its end (within [`DEADLINE`]) and returns what it did with its peak
/// resident memory in bytes: the largest `VmHWM` read from /proc while it ran, every 2 ms.
/// (`wait4`'s `ru_maxrss` would not do: Linux carries the spawning process's own high-water
/// mark across the exec, and this test process holds large strings of other tests.) A read
/// that grew without bound (4 GB in 3 s before the bound) is caught on its way; a peak in the
/// last 2 ms of a run would be missed. A run whose memory passes `bound` is killed at once and
/// fails the test (before the bound, `/dev/zero` took 4 GB in 3 s).
#[cfg(target_os = "linux")]
fn run_measured(args: &[&str], bound: u64) -> (Output, u64) {
    use std::io::Read;
    let mut child = Command::new(bin())
        .args(args)
        .env("NODEVICE_SELECT", "1")
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let (mut out, mut err) = (child.stdout.take().unwrap(), child.stderr.take().unwrap());
    let readers = (
        std::thread::spawn(move || {
            let mut v = Vec::new();
            let _ = out.read_to_end(&mut v);
            v
        }),
        std::thread::spawn(move || {
            let mut v = Vec::new();
            let _ = err.read_to_end(&mut v);
            v
        }),
    );
    let status_file = format!("/proc/{}/status", child.id());
    let high_water = || -> Option<u64> {
        let status = std::fs::read_to_string(&status_file).ok()?;
        let kb = status.lines().find_map(|l| l.strip_prefix("VmHWM:"))?;
        kb.trim().trim_end_matches("kB").trim().parse::<u64>().ok()
    };
    let started = Instant::now();
    let mut peak = 0;
    let status = loop {
        if let Some(kb) = high_water() {
            peak = peak.max(kb * 1024);
        }
        if peak > bound {
            let _ = child.kill();
            let _ = child.wait();
            panic!(
                "rprpr {args:?} held {} MiB, more than {} MiB: killed",
                peak >> 20,
                bound >> 20
            );
        }
        if let Some(status) = child.try_wait().expect("wait works") {
            break status;
        }
        if started.elapsed() > DEADLINE {
            let _ = child.kill();
            panic!("{args:?} did not end within {DEADLINE:?}: an unbounded read");
        }
        std::thread::sleep(Duration::from_millis(2));
    };
    let output = Output {
        status,
        stdout: readers.0.join().unwrap(),
        stderr: readers.1.join().unwrap(),
    };
    (output, peak)
}

/// Every reader of a file read whole (scene files in `simulate`, `render`, `record` and
/// `window`; the loop CSV of `track`) refuses `/dev/zero`, a FIFO fed for ever, a folder and a
/// file one byte over its limit: each ends by itself with status 1 and a message naming the
/// file, the limit and what to do, and its memory stays within the limit and a margin (it was
/// 4 to 11 GB, and growing, before the bound).
#[cfg(target_os = "linux")]
#[test]
fn every_reader_refuses_endless_and_oversized_inputs_with_bounded_memory() {
    // std ignores SIGPIPE in this process; the FIFO's writer sees EPIPE when the reader quits.
    let dir = folder("bounded");
    let png = dir.join("x.png");
    let png = png.to_str().unwrap();
    let gif = dir.join("x.gif");
    let gif = gif.to_str().unwrap();
    type Reader<'a> = (&'a str, u64, Box<dyn Fn(&str) -> Vec<String> + 'a>);
    let readers: Vec<Reader> = vec![
        (
            "simulate",
            SCENE_LIMIT,
            Box::new(|f| vec!["simulate".into(), f.into()]),
        ),
        (
            "render",
            SCENE_LIMIT,
            Box::new(move |f| vec!["render".into(), f.into(), "-o".into(), png.into()]),
        ),
        (
            "record",
            SCENE_LIMIT,
            Box::new(move |f| vec!["record".into(), f.into(), "-o".into(), gif.into()]),
        ),
        (
            "window",
            SCENE_LIMIT,
            Box::new(|f| vec!["window".into(), f.into()]),
        ),
        (
            "track",
            LOOP_LIMIT,
            Box::new(|f| vec!["track".into(), "--loop".into(), f.into()]),
        ),
    ];
    let limit_text = |limit: u64| rprpr::io::bounded::human_size(limit);
    for (name, limit, args_for) in &readers {
        let over = dir.join(format!("{name}-over.toml"));
        let file = std::fs::File::create(&over).unwrap();
        // A sparse file: its size is all that is looked at.
        file.set_len(limit + 1).unwrap();
        let fifo = dir.join(format!("{name}-fifo.toml"));
        let writer = common::fifo(&fifo, Some(b'#')).unwrap();
        let inputs: [(&str, PathBuf, &[&str]); 4] = [
            (
                "/dev/zero",
                PathBuf::from("/dev/zero"),
                &["/dev/zero", "without ending", "a regular"],
            ),
            (
                "a FIFO fed for ever",
                fifo.clone(),
                &["-fifo.toml", "without ending", "never closes"],
            ),
            (
                "a file one byte over the limit",
                over.clone(),
                &["-over.toml", "more than the", "right file"],
            ),
            ("a folder", dir.clone(), &["is a folder", "inside it"]),
        ];
        for (what, path, needles) in inputs {
            let args = args_for(path.to_str().unwrap());
            let args: Vec<&str> = args.iter().map(String::as_str).collect();
            // The limit itself, a chunk and the program (about 60 MB with its libraries).
            let bound = limit + (160 << 20);
            let (out, peak) = run_measured(&args, bound);
            let label = format!("rprpr {name} with {what}");
            assert_eq!(out.status.code(), Some(1), "{label}: {}", stderr(&out));
            fails_cleanly(&out, &label, needles);
            if what != "a folder" {
                assert!(
                    stderr(&out).contains(&limit_text(*limit)),
                    "{label}: the message does not name the limit: {}",
                    stderr(&out)
                );
            }
            assert!(
                peak < bound,
                "{label}: peak memory {} MiB, more than {} MiB",
                peak >> 20,
                bound >> 20
            );
        }
        let fed = writer.join().unwrap();
        assert!(fed > *limit, "the FIFO was fed only {fed} bytes for {name}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A valid scene just under the limit (padded with comments) still opens and simulates, and
/// a loop CSV just under its limit is read whole (its one bad line reported, so the whole
/// file was parsed).
#[test]
fn inputs_just_under_the_limit_are_read() {
    let dir = folder("under-limit");
    let text = scene("");
    let mut padded = text.clone();
    let line = format!("# {}\n", "p".repeat(77));
    while (padded.len() + line.len()) as u64 <= SCENE_LIMIT {
        padded.push_str(&line);
    }
    assert!(SCENE_LIMIT - padded.len() as u64 <= line.len() as u64);
    let path = write_file(&dir, "big.toml", &padded);
    let out = run(&["simulate", path.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "a scene just under the limit: {}",
        stderr(&out)
    );
    let plain = run(&[
        "simulate",
        write_file(&dir, "small.toml", &text).to_str().unwrap(),
    ]);
    // The same samples; the first line names the scene and the time taken.
    let samples = |o: &Output| {
        let text = String::from_utf8_lossy(&o.stdout).into_owned();
        text.lines().skip(1).collect::<Vec<_>>().join("\n")
    };
    assert!(samples(&plain).lines().count() > 20, "{}", samples(&plain));
    assert_eq!(
        samples(&out),
        samples(&plain),
        "the padded scene simulates as the plain one"
    );

    let mut csv = String::from("l1,l2\n0.9,0.5\n1.0,0.5\n1.0,0.6\n");
    let filler = "0.95,0.55\n";
    while (csv.len() + filler.len() + 16) as u64 <= LOOP_LIMIT {
        csv.push_str(filler);
    }
    csv.push_str("0.9,oops\n");
    let path = write_file(&dir, "big.csv", &csv);
    let out = run(&["track", "--loop", path.to_str().unwrap()]);
    fails_cleanly(&out, "a long loop CSV with one bad last line", &["oops"]);
    assert!(!stderr(&out).contains("more than"), "{}", stderr(&out));
    std::fs::remove_dir_all(&dir).unwrap();
}
