//! Scene files and presets: every preset is valid and does what it says; every kind of bad
//! file is an error that names the key.

use crate::common;

use rprpr::model::{fk, singular, tracking::Tracker};
use rprpr::scene::{Start, parse, presets};

fn error_of(text: &str) -> String {
    parse(text, "test")
        .err()
        .map(|e| e.to_string())
        .unwrap_or_else(|| panic!("accepted:\n{text}"))
}

#[test]
fn every_preset_loads_and_starts_inside_r4() {
    for (name, description) in presets::PRESETS {
        let scene = presets::preset(name).unwrap();
        assert_eq!(scene.name, *name);
        assert!(!description.is_empty());
        let [l1, l2] = scene.start_joints().unwrap();
        assert_eq!(fk::solve(&scene.design, l1, l2).real_count, 4, "{name}");
        assert!(!scene.reference.keyframes().is_empty());
        assert!(scene.duration >= scene.reference.keyframes().last().unwrap().t);
    }
    assert!(presets::preset("nope").is_err());
}

#[test]
fn kinematic_presets_show_what_they_claim() {
    let changed = |name: &str| {
        let scene = presets::preset(name).unwrap();
        let path = scene.path();
        Tracker::around_loop(scene.design, &path[..path.len() - 1])
            .unwrap()
            .changed
    };
    assert!(changed("encircle-lambda-pi"));
    assert!(!changed("beside-lambda-pi"));
    assert!(changed("design-a1-gt-a2"));
    assert!(changed("design-a1-lt-a2"));
    // Fig. 7d: neither point can be encircled for this design.
    let d = presets::preset("design-a1-near-a2").unwrap().design;
    assert!(!singular::lambda_0(&d).enclosable && !singular::lambda_pi(&d).enclosable);
    // Fig. 5: the path ends outside R4.
    let crossing = presets::preset("crossing").unwrap();
    let [l1, l2] = *crossing.path().last().unwrap();
    assert_eq!(singular::real_count(&crossing.design, l1, l2), 0);
}

#[test]
fn a_full_scene_file_parses() {
    let scene = parse(
        r#"
name = "demo"
description = "a test"
[design]
a1 = 0.4
a2 = -0.2
b1 = 0.6
b2 = 0.5
[dynamics]
mass = 2.0
slider_mass = 0.5
gravity = false
friction = 0.3
kp = 100.0
kd = 10.0
[start]
l1 = 0.9
l2 = 0.5
mode = 2
[[reference]]
t = 0.0
l1 = 0.9
l2 = 0.5
[[reference]]
t = 1.5
l1 = 1.0
l2 = 0.6
[simulation]
duration = 2.0
sample_interval = 0.005
"#,
        "x",
    )
    .unwrap();
    assert_eq!(scene.name, "demo");
    assert_eq!(scene.dynamics.gravity, 0.0);
    assert_eq!(scene.dynamics.mass, 2.0);
    assert_eq!(
        scene.start,
        Start::Joints {
            l1: 0.9,
            l2: 0.5,
            mode: 2
        }
    );
    assert_eq!(scene.reference.keyframes().len(), 2);
    assert_eq!(scene.duration, 2.0);
    let state = scene.start_state().unwrap();
    let real: Vec<_> = fk::solve(&scene.design, 0.9, 0.5)
        .solutions
        .into_iter()
        .filter(|s| s.real)
        .collect();
    assert!((state.phi - real[1].phi.re).abs() < 1e-12);
    // gravity = true is standard gravity; a number is taken as given.
    assert_eq!(
        parse(
            "[dynamics]\ngravity = true\n[start]\ny = 0.3\nphi = 0.7\n",
            "g"
        )
        .unwrap()
        .dynamics
        .gravity,
        9.81
    );
    assert_eq!(
        parse(
            "[dynamics]\ngravity = 1.62\n[start]\ny = 0.3\nphi = 0.7\n",
            "g"
        )
        .unwrap()
        .dynamics
        .gravity,
        1.62
    );
}

#[test]
fn bad_scenes_name_the_key() {
    let start = "[start]\ny = 0.3\nphi = 0.7\n";
    let cases: Vec<(String, &str)> = vec![
        (
            format!("[design]\na1 = 0.4\na2 = -0.2\nb1 = 0.6\nb2 = 0.5\nb3 = 1.0\n{start}"),
            "b3",
        ),
        (format!("[dynamics]\nmas = 1.0\n{start}"), "mas"),
        (format!("colour = \"red\"\n{start}"), "colour"),
        (
            format!("[design]\na1 = \"x\"\na2 = -0.2\nb1 = 0.6\nb2 = 0.5\n{start}"),
            "a1",
        ),
        (
            format!("[design]\na1 = 0.4\na2 = -0.2\nb1 = -0.6\nb2 = 0.5\n{start}"),
            "b1",
        ),
        (
            format!("[design]\na1 = 0.4\na2 = 0.4\nb1 = 0.6\nb2 = 0.5\n{start}"),
            "a1",
        ),
        (
            format!("[design]\na1 = nan\na2 = 0.4\nb1 = 0.6\nb2 = 0.5\n{start}"),
            "a1",
        ),
        (format!("[dynamics]\nmass = 0.0\n{start}"), "mass"),
        (format!("[dynamics]\nkp = -1.0\n{start}"), "kp"),
        (format!("[dynamics]\nfriction = inf\n{start}"), "friction"),
        (
            format!("{start}[[reference]]\nt = 0.0\nl1 = -0.5\nl2 = 0.5\n"),
            "reference",
        ),
        (
            format!(
                "{start}[[reference]]\nt = 1.0\nl1 = 0.9\nl2 = 0.5\n[[reference]]\nt = 0.5\nl1 = 0.9\nl2 = 0.5\n"
            ),
            "reference",
        ),
        (
            format!("{start}[simulation]\nduration = -1.0\n"),
            "duration",
        ),
        (
            format!("{start}[simulation]\nsample_interval = 0.5\n"),
            "sample_interval",
        ),
        (
            "[start]\nl1 = 0.9\nl2 = 0.5\nmode = 7\n".to_string(),
            "mode",
        ),
        ("[start]\nl1 = 0.1\nl2 = 1.5\n".to_string(), "l1"),
        ("[start]\ny = 0.3\nl2 = 1.5\n".to_string(), "start"),
        ("[start]\ny = 0.3\n".to_string(), "start"),
        ("".to_string(), "start"),
        ("[design\na1 = 1".to_string(), "line 1"),
    ];
    for (text, key) in cases {
        let message = error_of(&text);
        assert!(
            message.contains(key),
            "error for\n{text}\ndoes not name '{key}': {message}"
        );
    }
}

/// The real modes (1-based, canonical order at the start) that a closed loop exchanges.
fn swapped_modes(scene: &rprpr::scene::Scene) -> Vec<usize> {
    let path = scene.path();
    let result = Tracker::around_loop(scene.design, &path[..path.len() - 1]).unwrap();
    assert_eq!(result.forced_steps, 0, "{}: an ambiguous step", scene.name);
    let [l1, l2] = path[0];
    let start = fk::solve(&scene.design, l1, l2);
    let real: Vec<usize> = (0..6).filter(|&i| start.solutions[i].real).collect();
    real.iter()
        .enumerate()
        .filter(|&(_, &i)| result.permutation[i] != i)
        .map(|(mode, _)| mode + 1)
        .collect()
}

/// Every sample of the closed path, 2000 per edge, is inside R4: the loop crosses no
/// singularity.
fn stays_inside_r4(scene: &rprpr::scene::Scene) -> bool {
    scene.path().windows(2).all(|w| {
        (0..=2000).all(|k| {
            let s = k as f64 / 2000.0;
            let l1 = w[0][0] + s * (w[1][0] - w[0][0]);
            let l2 = w[0][1] + s * (w[1][1] - w[0][1]);
            singular::real_count(&scene.design, l1, l2) == 4
        })
    })
}

/// What each preset's last caption claims is what the model does.
#[test]
fn preset_captions_tell_the_truth() {
    let last_caption = |name: &str| {
        let scene = presets::preset(name).unwrap();
        let text = scene.animation.captions.last().unwrap().text.clone();
        (scene, text)
    };
    for (name, pair) in [
        ("encircle-lambda-pi", vec![1, 4]),
        ("design-a1-gt-a2", vec![1, 4]),
        ("design-a1-lt-a2", vec![2, 3]),
    ] {
        let (scene, text) = last_caption(name);
        assert!(stays_inside_r4(&scene), "{name} leaves R4");
        assert_eq!(swapped_modes(&scene), pair, "{name}");
        let claim = format!("AM{} and AM{} swap", pair[0], pair[1]);
        assert!(
            text.contains(&claim),
            "{name}: '{text}' should say '{claim}'"
        );
    }
    for name in ["beside-lambda-pi", "design-a1-near-a2"] {
        let (scene, text) = last_caption(name);
        assert!(swapped_modes(&scene).is_empty(), "{name}");
        assert!(text.contains("return"), "{name}: {text}");
    }
    // Fig. 8: the dynamics end in AM2, having started in AM1.
    let (scene, text) = last_caption("singular-transition");
    let start = scene.start_state().unwrap();
    let samples = scene.simulate(start).unwrap();
    let end = samples.last().unwrap();
    let [l1, l2] = scene.start_joints().unwrap();
    let solved = fk::solve(&scene.design, l1, l2);
    let real: Vec<usize> = (0..6).filter(|&i| solved.solutions[i].real).collect();
    let mut tracker = Tracker::new(scene.design, end.l1, end.l2);
    let i = rprpr::model::assembly::nearest(tracker.solutions(), end.y, end.phi);
    tracker.move_to(l1, l2);
    let carried = tracker.solutions()[i];
    let mode = 1 + real
        .iter()
        .position(|&k| {
            k == rprpr::model::assembly::nearest(&solved.solutions, carried.y.re, carried.phi.re)
        })
        .unwrap();
    assert_eq!(mode, 2);
    assert!(text.contains("AM1 became AM2"), "{text}");
}

/// A scene written with `to_toml` reads back to the same scene, script included.
#[test]
fn scenes_round_trip_through_toml() {
    for (name, _) in presets::PRESETS {
        let scene = presets::preset(name).unwrap();
        let text = rprpr::scene::to_toml(&scene);
        let back = parse(&text, "x").unwrap_or_else(|e| panic!("{name}: {e}\n{text}"));
        common::assert_same_scene(&back, &scene);
    }
}

#[test]
fn bad_animation_tables_name_the_key() {
    let with = |table: &str| {
        format!(
            "[[reference]]\nt = 0.0\nl1 = 1.0\nl2 = 0.45\n[[reference]]\nt = 1.0\nl1 = 1.1\nl2 = 0.5\n{table}"
        )
    };
    let cases = [
        ("[animation]\nmotion = \"fly\"", "unknown motion 'fly'"),
        (
            "[animation]\npanels = [\"robots\"]",
            "unknown panel 'robots'",
        ),
        ("[animation]\npanels = []", "is empty"),
        ("[animation]\nfps = 0", "1 to 120"),
        ("[animation]\nsize = \"big\"", "WIDTHxHEIGHT"),
        ("[animation]\ntheme = \"neon\"", "unknown theme 'neon'"),
        (
            "[[animation.caption]]\nfrom = 2.0\nto = 1.0\ntext = \"x\"",
            "from <= to",
        ),
        (
            "[[animation.caption]]\nfrom = 0.0\nto = 1.0\ntext = \" \"",
            "text is empty",
        ),
        (
            "[[animation.camera]]\nt = 1.0\nyaw = 0.0\npitch = 0.0\nzoom = 1.0\n[[animation.camera]]\nt = 0.5\nyaw = 0.0\npitch = 0.0\nzoom = 1.0",
            "increasing time",
        ),
        (
            "[[animation.camera]]\nt = 1.0\nyaw = 0.0\npitch = 0.0\nzoom = 0.0",
            "zoom = 0 must be positive",
        ),
        ("[animation]\nspeed = 2", "unknown field"),
    ];
    for (table, needle) in cases {
        let e = error_of(&with(table));
        assert!(e.contains(needle), "{table}: {e}");
    }
    // A path needs two keyframes to follow.
    let e = error_of("[start]\nl1 = 1.0\nl2 = 0.45\n[animation]\nmotion = \"path\"");
    assert!(e.contains("at least two"), "{e}");
}

#[test]
fn motion_defaults_follow_what_the_file_gives() {
    use rprpr::scene::Motion;
    let two =
        "[[reference]]\nt = 0.0\nl1 = 1.0\nl2 = 0.45\n[[reference]]\nt = 1.0\nl1 = 1.1\nl2 = 0.5\n";
    assert_eq!(parse(two, "a").unwrap().animation.motion, Motion::Path);
    let with_dynamics = format!("{two}[dynamics]\nkp = 300.0\n");
    assert_eq!(
        parse(&with_dynamics, "b").unwrap().animation.motion,
        Motion::Dynamics
    );
}

/// The example scenes in `examples/scenes/` stay valid, script included.
#[test]
fn example_scenes_parse() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenes");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let scene = rprpr::scene::read(&path).unwrap_or_else(|e| panic!("{e}"));
            assert!(scene.start_state().is_ok(), "{}", path.display());
            n += 1;
        }
    }
    assert!(n >= 1, "no example scenes found in {}", dir.display());
}

#[test]
fn a_file_of_one_long_line_is_refused_with_a_short_message() {
    // The TOML parser quotes the line it stops on: a scene file (or a link's scene) of one
    // line of megabytes must not become a message of megabytes, on the terminal or in the
    // window's status line.
    let line = format!("name = \"{}", "x".repeat(4 << 20));
    let e = error_of(&line);
    assert!(
        e.len() < 2000 && e.contains("(cut short)"),
        "{} characters: {}",
        e.len(),
        &e[..e.len().min(300)]
    );
    // And the command line says the same, briefly.
    let path = common::temp_in("long-line", "one-line.toml");
    std::fs::write(&path, &line).unwrap();
    let out = common::rprpr(&["link", path.to_str().unwrap()]);
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.len() < 2000 && stderr.contains("(cut short)"),
        "{} bytes on stderr: {}",
        stderr.len(),
        &stderr[..stderr.len().min(300)]
    );
}
