//! Scene files and presets: every preset is valid and does what it says; every kind of bad
//! file is an error that names the key.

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
        Tracker::around_loop(scene.design, &path[..path.len() - 1]).changed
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
