//! The command line's contract: JSON shapes, batch behaviour, and a clear error (non-zero
//! exit, message on stderr, nothing on stdout) for every kind of bad input.

use crate::common;

use common::rprpr;
use serde_json::Value;
use std::io::Write;
use std::process::{Command, Stdio};

fn json_of(args: &[&str]) -> Value {
    let out = rprpr(args);
    assert!(
        out.status.success(),
        "{args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON document on stdout")
}

fn fails_with(args: &[&str], needle: &str) {
    let out = rprpr(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{args:?} should fail");
    assert!(out.stdout.is_empty(), "{args:?} printed on stdout");
    assert!(
        stderr.to_lowercase().contains(&needle.to_lowercase()),
        "{args:?}: stderr does not mention '{needle}': {stderr}"
    );
    assert!(!stderr.contains("panicked"), "{args:?} panicked: {stderr}");
}

fn temp_file(name: &str, contents: &str) -> std::path::PathBuf {
    let path = common::temp_in("cli", name);
    std::fs::write(&path, contents).unwrap();
    path
}

#[test]
fn fk_json_has_the_documented_shape() {
    let v = json_of(&["fk", "--l1", "0.9", "--l2", "0.5", "--json"]);
    assert_eq!(v["design"]["a1"], 0.4);
    assert_eq!(v["l1"], 0.9);
    assert_eq!(v["real_count"], 4);
    let sols = v["solutions"].as_array().unwrap();
    assert_eq!(sols.len(), 6);
    for s in sols {
        assert_eq!(s["y"].as_array().unwrap().len(), 2);
        let phi = s["phi"][0].as_f64().unwrap();
        assert!(phi > -std::f64::consts::PI && phi <= std::f64::consts::PI);
        assert!(s["real"].is_boolean());
    }
    assert_eq!(sols.iter().filter(|s| s["real"] == true).count(), 4);
    // --design is accepted everywhere.
    let v = json_of(&[
        "--design",
        "-1,-0.2,0.6,0.5",
        "fk",
        "--l1",
        "1.5",
        "--l2",
        "0.3",
        "--json",
    ]);
    assert_eq!(v["design"]["a1"], -1.0);
}

/// A program that writes one request and waits for its answer before the next gets each answer
/// (the batch answers a chunk while writing the previous one, but never holds answers while it
/// waits for input), as JSON Lines and as CSV.
#[test]
fn fk_batch_answers_each_request_before_the_next_arrives() {
    use std::io::{BufRead, BufReader};
    for csv in [false, true] {
        let mut args = vec!["fk", "--batch"];
        if csv {
            args.push("--csv");
        }
        let mut child = Command::new(env!("CARGO_BIN_EXE_rprpr"))
            .args(&args)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        let mut stdin = child.stdin.take().unwrap();
        let mut stdout = BufReader::new(child.stdout.take().unwrap());
        // Were an answer held back, read_line would wait for ever: a watchdog kills the batch
        // after 60 s, so that its output ends and this test (only this one: the other tests of
        // the binary run on) fails saying why.
        let child = std::sync::Arc::new(std::sync::Mutex::new(child));
        let timed_out = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
        let (done, finished) = std::sync::mpsc::channel::<()>();
        let watchdog = {
            let (child, timed_out) = (child.clone(), timed_out.clone());
            std::thread::spawn(move || {
                if finished
                    .recv_timeout(std::time::Duration::from_secs(60))
                    .is_err()
                {
                    timed_out.store(true, std::sync::atomic::Ordering::SeqCst);
                    let _ = child.lock().unwrap().kill();
                }
            })
        };
        let mut read_line = |line: &mut String| {
            line.clear();
            let read = stdout.read_line(line).unwrap();
            assert!(
                !timed_out.load(std::sync::atomic::Ordering::SeqCst),
                "{args:?}: no answer within 60 s"
            );
            assert!(read > 0, "{args:?}: the batch ended without an answer");
        };
        let mut line = String::new();
        if csv {
            read_line(&mut line);
            assert!(line.starts_with("line,"), "{line}");
        }
        for k in 0..5 {
            let l1 = 0.8 + 0.1 * k as f64;
            writeln!(stdin, r#"{{"l1": {l1}, "l2": 0.6}}"#).unwrap();
            stdin.flush().unwrap();
            for _ in 0..if csv { 6 } else { 1 } {
                read_line(&mut line);
                if csv {
                    assert!(line.starts_with(&format!("{},", k + 1)), "{line}");
                } else {
                    let v: Value = serde_json::from_str(&line).unwrap();
                    assert_eq!(v["l1"], l1, "{line}");
                }
            }
        }
        drop(stdin);
        done.send(()).unwrap();
        watchdog.join().unwrap();
        assert!(child.lock().unwrap().wait().unwrap().success());
    }
}

/// `rprpr fk --batch` with `input` written to its standard input through a pipe, from a thread
/// of its own (a long input would otherwise fill the pipe while the answers are not read).
fn fk_batch_through_a_pipe(input: String) -> std::process::Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_rprpr"))
        .args(["fk", "--batch"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || stdin.write_all(input.as_bytes()).unwrap());
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    out
}

/// A file on standard input (read ahead while the workers answer) gets the same answers,
/// errors and exit status as the same bytes through a pipe (read only as far as they are
/// there): over chunk boundaries (40,000 lines), with a byte-order mark, CRLF line ends,
/// blank, malformed and over-long lines, and a last line without its LF.
#[test]
fn fk_batch_from_a_file_answers_as_from_a_pipe() {
    let mut input = String::from("\u{feff}");
    for i in 0..40_000 {
        let l1 = 0.05 + 2.0 * ((i * 7919) % 40_000) as f64 / 40_000.0;
        input += &match i % 1000 {
            17 => "not json\n".to_string(),
            18 => "\r\n".to_string(),
            19 if i % 10_000 == 19 => {
                format!("{{\"l1\": {l1}, \"l2\": {}}}\n", "9".repeat(1 << 21))
            }
            20 => format!("{{\"design\": [0.4, 0.4, 0.6, 0.5], \"l1\": {l1}, \"l2\": 0.5}}\r\n"),
            _ => format!("{{\"l1\": {l1}, \"l2\": 0.7}}\n"),
        };
    }
    input += r#"{"l1": 1.0, "l2": 0.7}"#;
    let path = common::temp_in("batch-file", "requests.jsonl");
    std::fs::write(&path, &input).unwrap();
    let from_file = Command::new(env!("CARGO_BIN_EXE_rprpr"))
        .args(["fk", "--batch"])
        .stdin(std::fs::File::open(&path).unwrap())
        .output()
        .unwrap();
    let from_pipe = fk_batch_through_a_pipe(input);
    assert_eq!(from_file.status.code(), Some(1), "bad lines: exit status 1");
    assert_eq!(from_file.status.code(), from_pipe.status.code());
    assert_eq!(from_file.stderr, from_pipe.stderr);
    let lines = String::from_utf8(from_file.stdout.clone()).unwrap();
    assert_eq!(lines.lines().count(), 40_001, "one answer per line");
    assert_eq!(
        lines.matches("\"error\"").count(),
        3 * 40 + 4,
        "{}",
        String::from_utf8_lossy(&from_file.stderr)
    );
    assert!(
        from_file.stdout == from_pipe.stdout,
        "a file and a pipe answer differently"
    );
}

/// `fk --batch` solves four requests at a time; each answer must still be bit for bit that of
/// `fk --json` for the same request, run on its own: at random points, next to the singularity
/// curve and to both quadruple points, for two designs mixed line by line, with bad lines in
/// between (so that each request meets other neighbours in the lanes).
#[test]
fn fk_batch_answers_as_fk_json_does_one_request_at_a_time() {
    use rprpr::model::{Design, singular};
    let designs = [Design::default(), Design::new(0.3, -0.5, 0.7, 0.4).unwrap()];
    let mut requests = Vec::new();
    for (n, d) in designs.iter().enumerate() {
        let curve: Vec<[f64; 2]> = singular::joint_space_curves(d, 200)
            .into_iter()
            .flatten()
            .collect();
        let (q0, qpi) = (singular::lambda_0(d), singular::lambda_pi(d));
        for k in 0..12_usize {
            let t = k as f64 / 12.0;
            let [cl1, cl2] = curve[(k * 37) % curve.len()];
            let points = [
                (0.1 + 1.8 * t, 0.1 + 1.3 * ((7.0 * t) % 1.0)),
                (cl1 + 1e-7 * (t - 0.5), cl2),
                (q0.l1 + 1e-6 * (t - 0.5), q0.l2 + 2e-6 * t),
                (qpi.l1 + 3e-6 * t, qpi.l2 - 1e-6 * (t - 0.5)),
            ];
            for (l1, l2) in points {
                requests.push((n, d.to_array(), l1.max(0.0), l2.max(0.0)));
            }
        }
    }
    // Interleave the designs, with a bad line every seventh.
    requests.sort_by_key(|r| (r.2 * 1e6) as i64 % 97);
    let mut input = String::new();
    for (i, (_, d, l1, l2)) in requests.iter().enumerate() {
        if i % 7 == 3 {
            input += "not a request\n";
        }
        input += &format!(
            "{{\"design\": [{}, {}, {}, {}], \"l1\": {l1:?}, \"l2\": {l2:?}}}\n",
            d[0], d[1], d[2], d[3]
        );
    }
    let out = fk_batch_through_a_pipe(input);
    let answers: Vec<Value> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .filter(|v: &Value| v.get("error").is_none())
        .collect();
    assert_eq!(answers.len(), requests.len());
    for ((_, d, l1, l2), batch) in requests.iter().zip(&answers) {
        let design = format!("--design={},{},{},{}", d[0], d[1], d[2], d[3]);
        let one = rprpr(&[
            "fk",
            &design,
            &format!("--l1={l1:?}"),
            &format!("--l2={l2:?}"),
            "--json",
        ]);
        assert!(one.status.success());
        let one: Value = serde_json::from_slice(&one.stdout).unwrap();
        assert_eq!(&one, batch, "{design} l1={l1:?} l2={l2:?}");
    }
}

#[test]
fn fk_batch_answers_every_line() {
    let input = [
        r#"{"design": [0.4, -0.2, 0.6, 0.5], "l1": 0.9, "l2": 0.5}"#,
        r#"{"design": [0.4, 0.4, 0.6, 0.5], "l1": 0.9, "l2": 0.5}"#,
        "this is not json",
        r#"{"l1": 1.0, "l2": 0.7}"#,
        r#"{"design": [0.4, -0.2, -0.6, 0.5], "l1": 0.9, "l2": 0.5}"#,
        r#"{"design": [0.4, -0.2, 0.6, 0.5], "l1": -0.9, "l2": 0.5}"#,
        "",
        r#"{"design": [0.4, -0.2, 0.6], "l1": 0.9, "l2": 0.5}"#,
        r#"{"design": [0.4, -0.2, 0.6, 0.5], "l1": 0.3, "l2": 0.6}"#,
    ];
    let out = fk_batch_through_a_pipe(input.join("\n") + "\n");
    assert!(
        !out.status.success(),
        "bad lines make the exit status non-zero"
    );
    let lines: Vec<Value> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).expect("each output line is JSON"))
        .collect();
    assert_eq!(lines.len(), input.len(), "one output line per input line");
    let good = [0, 3, 8];
    for (i, line) in lines.iter().enumerate() {
        if good.contains(&i) {
            assert_eq!(line["solutions"].as_array().unwrap().len(), 6, "line {i}");
        } else {
            assert!(
                line["error"]
                    .as_str()
                    .unwrap()
                    .contains(&format!("line {}", i + 1)),
                "line {i}: {line}"
            );
        }
    }
    assert!(lines[1]["error"].as_str().unwrap().contains("a1"));
    assert!(lines[4]["error"].as_str().unwrap().contains("b1"));
    assert!(lines[5]["error"].as_str().unwrap().contains("negative"));
    assert!(String::from_utf8_lossy(&out.stderr).contains("6 of 9"));
}

#[test]
fn ik_and_fk_agree() {
    let v = json_of(&["ik", "--y", "0.3", "--phi", "0.7", "--json"]);
    let (l1, l2) = (v["l1"].as_f64().unwrap(), v["l2"].as_f64().unwrap());
    let f = json_of(&[
        "fk",
        "--l1",
        &l1.to_string(),
        "--l2",
        &l2.to_string(),
        "--json",
    ]);
    let found = f["solutions"].as_array().unwrap().iter().any(|s| {
        (s["y"][0].as_f64().unwrap() - 0.3).abs() < 1e-9
            && (s["phi"][0].as_f64().unwrap() - 0.7).abs() < 1e-9
    });
    assert!(found);
    // Negative numbers are plain decimals too.
    let v = json_of(&["ik", "--y", "-0.3", "--phi", "-2.5", "--json"]);
    assert!(v["l1"].as_f64().unwrap() > 0.0);
}

#[test]
fn singular_reports_both_points() {
    let v = json_of(&["singular", "--json"]);
    assert_eq!(v["lambda_0"]["enclosable"], false);
    assert_eq!(v["lambda_pi"]["enclosable"], true);
    assert_eq!(v["lambda_pi"]["l1"], 1.0);
    let v = json_of(&[
        "--design",
        "-1,-0.2,0.6,0.5",
        "singular",
        "--json",
        "--curves",
        "100",
    ]);
    assert_eq!(v["lambda_0"]["enclosable"], true);
    assert!(!v["joint_curves"].as_array().unwrap().is_empty());
}

#[test]
fn track_reports_the_permutation_of_loop_u() {
    let mut csv = String::from("l1,l2\n");
    for k in 0..8 {
        let a = -std::f64::consts::FRAC_PI_2 + std::f64::consts::TAU * k as f64 / 8.0;
        csv += &format!("{},{}\n", 1.0 + 0.25 * a.cos(), 0.7 + 0.25 * a.sin());
    }
    csv += "1.0,0.45\n"; // the last point may repeat the first
    let path = temp_file("u.csv", &csv);
    let v = json_of(&["track", "--loop", path.to_str().unwrap(), "--json"]);
    assert_eq!(v["changed"], true);
    let p: Vec<usize> = v["permutation"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_u64().unwrap() as usize - 1) // `track --json` numbers from 1
        .collect();
    assert_eq!(p.len(), 6);
    let mut sorted = p.clone();
    sorted.sort();
    assert_eq!(sorted, vec![0, 1, 2, 3, 4, 5]);
    // end[i] == start[p[i]]
    for i in 0..6 {
        assert_eq!(v["end"][i]["real"], v["start"][p[i]]["real"]);
        let (a, b) = (
            v["end"][i]["phi"][0].as_f64().unwrap(),
            v["start"][p[i]]["phi"][0].as_f64().unwrap(),
        );
        assert!((a - b).abs() < 1e-9);
    }
}

#[test]
fn field_counts_and_writes_an_image() {
    let png = std::env::temp_dir().join(format!("rprpr-field-{}.png", std::process::id()));
    let v = json_of(&[
        "field",
        "--view",
        "0,2,0,2",
        "--size",
        "200x100",
        "--json",
        "--out",
        png.to_str().unwrap(),
    ]);
    let h = &v["real_count_histogram"];
    let (n0, n4) = (h["0"].as_u64().unwrap(), h["4"].as_u64().unwrap());
    assert_eq!(n0 + n4, 20_000);
    assert!(n4 > 5_000 && n0 > 2_000);
    let image = image::open(&png).unwrap().to_rgb8();
    assert_eq!(image.dimensions(), (200, 100));
    // Bottom-left pixel (l1 ~ 0, l2 ~ 0) is outside R4; (1.0, 0.7) = lambda_pi is inside.
    let r4 = image::Rgb([0x3a, 0x7b, 0xd5]);
    assert_ne!(*image.get_pixel(0, 99), r4);
    assert_eq!(*image.get_pixel(100, 65), r4);
    let inside = image.pixels().filter(|p| **p == r4).count() as u64;
    assert_eq!(inside, n4);
}

#[test]
fn simulate_json_has_the_documented_shape() {
    let v = json_of(&["simulate", "--preset", "singular-transition", "--json"]);
    assert_eq!(v["assembly_mode_changed"], true);
    assert_eq!(v["params"]["design"].as_array().unwrap().len(), 4);
    for key in ["mass", "slider_mass", "gravity", "friction", "kp", "kd"] {
        assert!(v["params"][key].is_number(), "{key}");
    }
    let samples = v["samples"].as_array().unwrap();
    let times: Vec<f64> = samples.iter().map(|s| s["t"].as_f64().unwrap()).collect();
    assert!(
        times
            .windows(2)
            .all(|w| w[1] - w[0] <= 0.01 + 1e-12 && w[1] > w[0])
    );
    for key in [
        "t", "y", "phi", "y_dot", "phi_dot", "l1", "l2", "l1_ref", "l2_ref",
    ] {
        assert!(samples[0][key].is_number(), "{key}");
    }
    let scene = temp_file(
        "s.toml",
        "[start]\nl1 = 0.9\nl2 = 0.5\n[simulation]\nduration = 0.5\n",
    );
    let v = json_of(&["simulate", scene.to_str().unwrap(), "--json"]);
    assert_eq!(v["assembly_mode_changed"], false);
}

#[test]
fn presets_are_listed() {
    let out = rprpr(&["presets"]);
    let text = String::from_utf8(out.stdout).unwrap();
    for name in [
        "crossing",
        "encircle-lambda-pi",
        "beside-lambda-pi",
        "design-a1-gt-a2",
        "design-a1-lt-a2",
        "design-a1-near-a2",
        "singular-transition",
    ] {
        assert!(text.lines().any(|l| l.starts_with(name)), "{name}");
    }
}

#[test]
fn bad_input_is_a_clear_error() {
    fails_with(
        &[
            "--design",
            "0.4,0.4,0.6,0.5",
            "fk",
            "--l1",
            "1",
            "--l2",
            "1",
        ],
        "must differ",
    );
    fails_with(
        &["--design", "0.4,-0.2,0,0.5", "fk", "--l1", "1", "--l2", "1"],
        "b1",
    );
    fails_with(&["--design", "0.4,-0.2,0.6,-0.5", "singular"], "b2");
    fails_with(&["--design", "nan,-0.2,0.6,0.5", "singular"], "finite");
    fails_with(
        &["--design", "0.4,-0.2,0.6", "singular"],
        "4 comma-separated",
    );
    fails_with(&["fk", "--l1", "-1", "--l2", "0.5"], "negative");
    fails_with(&["fk", "--l1", "NaN", "--l2", "0.5"], "finite");
    fails_with(&["fk", "--l1", "abc", "--l2", "0.5"], "invalid value");
    fails_with(&["fk", "--l1", "0.5"], "l2");
    fails_with(&["ik", "--y", "inf", "--phi", "0"], "finite");
    fails_with(
        &["field", "--view", "0,2,0,2", "--size", "0x10"],
        "at least 1",
    );
    fails_with(
        &["field", "--view", "0,2,0,2", "--size", "big"],
        "WIDTHxHEIGHT",
    );
    fails_with(
        &["field", "--view", "2,0,0,2", "--size", "10x10"],
        "L1MIN < L1MAX",
    );
    fails_with(
        &[
            "field",
            "--view",
            "0,2,0,2",
            "--size",
            "10x10",
            "--out",
            "/nonexistent-dir/x.png",
        ],
        "cannot write",
    );
    fails_with(&["simulate", "--preset", "nope"], "unknown preset");
    fails_with(&["simulate"], "scene file");
    fails_with(&["simulate", "/nonexistent.toml"], "cannot read");
    let bad_toml = temp_file(
        "bad.toml",
        "[design]\na1 = 0.4\na2 = -0.2\nb1 = 0.6\nb2 = 0.5\nb3 = 2\n",
    );
    fails_with(&["simulate", bad_toml.to_str().unwrap()], "b3");
    let broken = temp_file("broken.toml", "[design\n");
    fails_with(&["simulate", broken.to_str().unwrap()], "line 1");
    let bad_csv = temp_file("bad.csv", "l1,l2\n0.9,0.5\nx,0.5\n1.0,-2\n1.1,0.6\n");
    fails_with(&["track", "--loop", bad_csv.to_str().unwrap()], "line 3");
    fails_with(&["track", "--loop", bad_csv.to_str().unwrap()], "line 4");
    let no_header = temp_file("nohead.csv", "0.9,0.5\n1.0,0.6\n1.1,0.5\n");
    fails_with(&["track", "--loop", no_header.to_str().unwrap()], "header");
    let short = temp_file("short.csv", "l1,l2\n0.9,0.5\n1.0,0.6\n");
    fails_with(&["track", "--loop", short.to_str().unwrap()], "at least 3");
    fails_with(&["track", "--loop", "/nonexistent.csv"], "cannot read");
}

#[test]
fn without_a_display_the_window_says_so_and_points_to_render() {
    let out = Command::new(env!("CARGO_BIN_EXE_rprpr"))
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .unwrap();
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("no display found")
            && stderr.contains("rprpr render")
            && stderr.contains("rprpr record"),
        "{stderr}"
    );
    assert!(!stderr.contains("panicked"));
}

#[test]
fn gpu_commands_print_no_false_alarm_without_a_desktop_session() {
    // Without XDG_RUNTIME_DIR (CI, a server), Mesa's device-selection layer used to print
    // "error: XDG_RUNTIME_DIR is invalid or not set" for every adapter probe, although the
    // picture was fine. rprpr turns that layer off there by itself.
    let dir = std::env::temp_dir().join(format!("rprpr-xdg-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out_png = dir.join("field.png");
    let out = Command::new(env!("CARGO_BIN_EXE_rprpr"))
        .args(["render", "--panel", "joint", "--size", "320x240", "--out"])
        .arg(&out_png)
        .env_remove("NODEVICE_SELECT")
        .env_remove("XDG_RUNTIME_DIR")
        .env_remove("MESA_VK_DEVICE_SELECT")
        .env_remove("RUST_LOG")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "render failed: {stderr}");
    assert!(
        stderr.trim().is_empty(),
        "a successful render printed on stderr: {stderr}"
    );
    assert!(image::open(&out_png).is_ok());
    // Real warnings stay visible: RUST_LOG reaches the libraries' logs.
    let out = Command::new(env!("CARGO_BIN_EXE_rprpr"))
        .args(["render", "--panel", "joint", "--size", "320x240", "--out"])
        .arg(&out_png)
        .env("RUST_LOG", "wgpu_core=debug")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("wgpu_core"),
        "RUST_LOG=wgpu_core=debug printed nothing from wgpu_core: {stderr}"
    );
}

#[test]
fn a_picture_s_extension_decides_its_format_and_unknown_ones_are_refused() {
    // `render --out fig.svg` used to write PNG bytes under that name and exit 0; now `render`
    // writes SVG and PDF as well (tests/it/vector.rs), the raster-only commands refuse them.
    let dir = std::env::temp_dir().join(format!("rprpr-ext-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (command, extra) in [
        ("render", &["--panel", "joint", "--size", "64x48"][..]),
        ("design-map", &["--size", "64x64"][..]),
        ("field", &["--view", "0,2,0,2", "--size", "8x8"][..]),
    ] {
        for name in ["fig.svg", "fig.pdf", "fig.jpg", "fig"] {
            if command == "render" && (name == "fig.svg" || name == "fig.pdf") {
                continue;
            }
            let path = dir.join(name);
            let out = rprpr(&[&[command], extra, &["--out", path.to_str().unwrap()]].concat());
            let stderr = String::from_utf8_lossy(&out.stderr);
            assert_eq!(
                out.status.code(),
                Some(1),
                "{command} --out {name}: {stderr}"
            );
            assert!(
                stderr.contains(".png") && stderr.contains("--out"),
                "{command} --out {name} does not say which formats it writes: {stderr}"
            );
            assert!(!path.exists(), "{command} --out {name} wrote a file");
        }
        // Upper-case extensions are the same format.
        let path = dir.join(format!("{command}.PNG"));
        let out = rprpr(&[&[command], extra, &["--out", path.to_str().unwrap()]].concat());
        assert!(out.status.success(), "{command} --out X.PNG: {:?}", out);
        assert!(image::open(&path).is_ok());
    }
}
