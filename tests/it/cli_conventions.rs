//! The command line's conventions: `presets NAME --toml`, shell completions, manual pages, one
//! way to give a scene to every command, short flags, and the EXAMPLES of every `--help`
//! (each CPU example is run as written).

use crate::common;

use common::{fails_with, rprpr, temp_dir};
use rprpr::scene::{self, presets::PRESETS};
use std::path::Path;
use std::process::Command;

use common::succeeds as ok;

/// Every command, as `rprpr COMMAND` names it.
const COMMANDS: [&str; 15] = [
    "fk",
    "ik",
    "singular",
    "track",
    "field",
    "design-map",
    "simulate",
    "window",
    "render",
    "record",
    "plan",
    "presets",
    "link",
    "completions",
    "man",
];

fn text(args: &[&str]) -> String {
    String::from_utf8(ok(args)).unwrap()
}

/// Every preset printed with `--toml` reads back to the very scene the preset builds.
#[test]
fn presets_print_as_scene_files_that_read_back_identically() {
    let dir = temp_dir("conventions-toml");
    for (name, description) in PRESETS {
        let toml = text(&["presets", name, "--toml"]);
        let path = dir.join(format!("copy-of-{name}.toml"));
        std::fs::write(&path, &toml).unwrap();
        let back = scene::read(&path).unwrap_or_else(|e| panic!("{name}: {e}\n{toml}"));
        let original = scene::presets::preset(name).unwrap();
        assert_eq!(back.name, *name, "the name is the preset's, not the file's");
        common::assert_same_scene(&back, &original);
        assert_eq!(back.description, *description);
        assert_eq!(back.sample_interval, original.sample_interval);
        // And the commands read it as they read the preset.
        let from_file = ok(&["simulate", path.to_str().unwrap(), "--csv"]);
        assert_eq!(
            from_file,
            ok(&["simulate", "--preset", name, "--csv"]),
            "{name}"
        );
    }
    // Without --toml, the one preset's line of the list.
    let line = text(&["presets", "crossing"]);
    assert!(
        line.starts_with("crossing ") && line.lines().count() == 1,
        "{line}"
    );
    fails_with(&["presets", "--toml"], "NAME");
    fails_with(&["presets", "nope", "--toml"], "unknown preset 'nope'");
}

/// `--preset` takes only the presets' names, which the error and the completions list.
#[test]
fn preset_names_are_checked_listed_and_completed() {
    let png = temp_dir("conventions-presets").join("x.png");
    let out = rprpr(&["render", "--preset", "crosing", "-o", png.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2), "a malformed command line");
    let stderr = String::from_utf8_lossy(&out.stderr);
    for (name, _) in PRESETS {
        assert!(stderr.contains(name), "{stderr}");
    }
    assert!(!png.exists());
    let bash = text(&["completions", "bash"]);
    let fish = text(&["completions", "fish"]);
    let zsh = text(&["completions", "zsh"]);
    for (name, _) in PRESETS {
        for (shell, script) in [("bash", &bash), ("fish", &fish), ("zsh", &zsh)] {
            assert!(script.contains(name), "{shell} does not complete {name}");
        }
    }
}

/// Each shell's script parses in that shell; bash's registers the completion when sourced and
/// completes commands and preset names.
#[test]
fn completion_scripts_parse_in_their_shells() {
    let dir = temp_dir("conventions-completions");
    for shell in ["bash", "zsh", "fish", "elvish", "powershell"] {
        let script = ok(&["completions", shell]);
        assert!(script.len() > 1000, "{shell}: {} bytes", script.len());
        std::fs::write(dir.join(shell), &script).unwrap();
    }
    let bash = dir.join("bash");
    let complete = |line: &str| -> String {
        // What bash offers after `line`: run the completion function as bash would.
        let words: Vec<&str> = line.split(' ').collect();
        let program = format!(
            "source {}; COMP_WORDS=({}); COMP_CWORD={}; COMP_LINE='{line}'; COMP_POINT=${{#COMP_LINE}}; _rprpr rprpr '{}' '{}'; printf '%s\\n' \"${{COMPREPLY[@]}}\"",
            bash.display(),
            words
                .iter()
                .map(|w| format!("'{w}'"))
                .collect::<Vec<_>>()
                .join(" "),
            words.len() - 1,
            words[words.len() - 1],
            words[words.len() - 2],
        );
        let out = Command::new("bash")
            .args(["-c", &program])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    let out = Command::new("bash")
        .args([
            "-c",
            &format!("source {} && complete -p rprpr", bash.display()),
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success() && String::from_utf8_lossy(&out.stdout).contains("_rprpr"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let commands = complete("rprpr ");
    for c in ["fk", "render", "record", "presets", "completions", "man"] {
        assert!(commands.lines().any(|l| l == c), "{c} in {commands}");
    }
    let presets = complete("rprpr record --preset enc");
    assert_eq!(presets.trim(), "encircle-lambda-pi");
    for (shell, check) in [
        ("zsh", ["-n"].as_slice()),
        ("fish", ["--no-execute"].as_slice()),
    ] {
        common::require_tool(shell, shell);
        let out = Command::new(shell)
            .args(check)
            .arg(dir.join(shell))
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{shell}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

/// `rprpr man` is a roff page that groff renders without a warning, with every command and an
/// EXAMPLES section; `--out DIR` writes one page per command.
#[test]
fn manual_pages_render() {
    let page = text(&["man"]);
    for needed in [
        ".TH rprpr 1",
        ".SH NAME",
        ".SH SYNOPSIS",
        ".SH OPTIONS",
        ".SH EXAMPLES",
    ] {
        assert!(page.contains(needed), "{needed} missing");
    }
    let dir = temp_dir("conventions-man");
    let said = text(&["man", "-o", dir.to_str().unwrap()]);
    assert!(said.contains("manual pages"), "{said}");
    for c in COMMANDS {
        let sub = std::fs::read_to_string(dir.join(format!("rprpr-{c}.1"))).unwrap();
        assert!(sub.contains(&format!(".TH rprpr-{c} 1")), "rprpr-{c}.1");
        assert!(sub.contains(".SH EXAMPLES"), "rprpr-{c}.1 has no examples");
    }
    assert_eq!(std::fs::read_to_string(dir.join("rprpr.1")).unwrap(), page);
    fails_with(&["man", "-o", "/nonexistent/folder"], "not a folder");
    common::require_tool("groff", "groff-base");
    for file in std::fs::read_dir(&dir).unwrap() {
        let path = file.unwrap().path();
        let out = Command::new("groff")
            .args(["-man", "-Tutf8", "-ww", "-z"])
            .arg(&path)
            .output()
            .unwrap();
        assert!(
            out.status.success() && out.stderr.is_empty(),
            "{}: {}",
            path.display(),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let rendered = Command::new("groff")
        .args(["-man", "-Tutf8"])
        .arg(dir.join("rprpr-fk.1"))
        .output()
        .unwrap();
    let rendered = String::from_utf8_lossy(&rendered.stdout);
    assert!(rendered.contains("--csv"), "{rendered}");
}

/// A scene file is given as `SCENE.toml` or as `--scene SCENE.toml` to every command that takes
/// one, never with --preset or twice.
#[test]
fn a_scene_is_given_the_same_way_to_every_command() {
    let dir = temp_dir("conventions-scene");
    let path = dir.join("crossing.toml");
    std::fs::write(&path, ok(&["presets", "crossing", "--toml"])).unwrap();
    let file = path.to_str().unwrap();
    assert_eq!(
        ok(&["simulate", file, "--csv"]),
        ok(&["simulate", "--scene", file, "--csv"])
    );
    // Refused before anything is written; the outputs are named in the scratch folder all
    // the same, so that a refusal that did write would not leave a file in the repository.
    let (png, gif) = (dir.join("x.png"), dir.join("x.gif"));
    let (png, gif) = (png.to_str().unwrap(), gif.to_str().unwrap());
    for (command, out) in [
        ("simulate", [].as_slice()),
        ("render", ["-o", png].as_slice()),
        ("record", ["-o", gif].as_slice()),
        ("window", [].as_slice()),
        ("link", [].as_slice()),
    ] {
        let extra: &[&str] = out;
        let out = rprpr(&[&[command, file, "--preset", "crossing"], extra].concat());
        assert_eq!(
            out.status.code(),
            Some(2),
            "{command}: both a file and a preset"
        );
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            stderr.contains("cannot be used with"),
            "{command}: {stderr}"
        );
        let twice = rprpr(&[&[command, file, "--scene", file], extra].concat());
        assert_eq!(twice.status.code(), Some(2), "{command}: the file twice");
        let help = text(&[command, "--help"]);
        assert!(
            help.contains("[SCENE.toml]") && help.contains("--scene <SCENE.toml>"),
            "{help}"
        );
        assert!(
            help.contains("--preset <NAME>") && help.contains("encircle-lambda-pi"),
            "{help}"
        );
    }
    fails_with(&["record", "-o", gif], "--preset NAME");
    assert!(
        !Path::new(png).exists() && !Path::new(gif).exists(),
        "a refused command wrote its output"
    );
}

/// `-o`, `-q` and `-v` where users expect them.
#[test]
fn short_flags_are_the_long_ones() {
    let dir = temp_dir("conventions-short");
    let png = dir.join("field.png");
    ok(&[
        "field",
        "--view",
        "0,2,0,2",
        "--size",
        "40x30",
        "-o",
        png.to_str().unwrap(),
    ]);
    assert_eq!(image::image_dimensions(&png).unwrap(), (40, 30));
    for (command, flags) in [
        ("render", ["-o, --out", "-v, --verbose"].as_slice()),
        (
            "record",
            ["-o, --out", "-q, --quiet", "-v, --verbose"].as_slice(),
        ),
        ("window", ["-v, --verbose"].as_slice()),
        ("design-map", ["-o, --out"].as_slice()),
        ("plan", ["-o, --out"].as_slice()),
        ("man", ["-o, --out"].as_slice()),
    ] {
        let help = text(&[command, "--help"]);
        for flag in flags {
            assert!(help.contains(flag), "{command}: {flag} in {help}");
        }
    }
}

/// Every command's `--help` ends with examples, and every one that needs no GPU or window runs
/// as written (in a scratch folder holding the repository's examples/).
#[test]
fn every_help_has_examples_that_run() {
    let scratch = common::Scratch::new("conventions-examples");
    let mut ran = 0;
    // The presets example writes my-scene.toml, which later examples read: run it first.
    let presets_first = ["presets", ""]
        .into_iter()
        .chain(COMMANDS.into_iter().filter(|c| *c != "presets"));
    for command in presets_first {
        let help = if command.is_empty() {
            text(&["--help"])
        } else {
            text(&[command, "--help"])
        };
        let (_, section) = help
            .split_once("\nExamples:\n")
            .unwrap_or_else(|| panic!("`rprpr {command} --help` has no examples"));
        let lines: Vec<&str> = section.lines().map(str::trim).collect();
        assert!(!lines.is_empty(), "{command}");
        for line in lines {
            let example = line.split("   ").next().unwrap().trim(); // drop a comment column
            assert!(example.contains("rprpr"), "{command}: {example}");
            let gpu = ["render", "record", "window"]
                .iter()
                .any(|c| example.contains(&format!("rprpr {c}")))
                || (example.contains("design-map") && !example.contains("--bare"))
                || example == "rprpr";
            let elsewhere =
                example.contains('~') || example.contains("/usr/") || example.contains("man -l");
            if gpu || elsewhere {
                continue;
            }
            let out = scratch.run(example);
            assert!(
                out.status.success(),
                "`{example}` failed: {}",
                String::from_utf8_lossy(&out.stderr)
            );
            ran += 1;
        }
    }
    assert!(ran >= 20, "only {ran} examples ran");
}

/// A preset saved with `--toml` draws exactly as the preset (GPU, offscreen): the full window
/// at its start, and panels at a time in its motion.
#[test]
fn a_preset_s_scene_file_draws_as_the_preset() {
    let dir = temp_dir("conventions-render");
    for name in ["encircle-lambda-pi", "singular-transition"] {
        let path = dir.join(format!("{name}.toml"));
        std::fs::write(&path, ok(&["presets", name, "--toml"])).unwrap();
        let file = path.to_str().unwrap();
        for (tag, args) in [
            ("window", ["--size", "480x270"].as_slice()),
            (
                "panels",
                [
                    "--panel",
                    "joint,task,phi",
                    "--time",
                    "1.5",
                    "--size",
                    "480x270",
                ]
                .as_slice(),
            ),
        ] {
            let pixels = |source: &[&str], out: &str| {
                let png = dir.join(out);
                let png = png.to_str().unwrap();
                ok(&[&["render", "-o", png], source, args].concat());
                image::open(png).unwrap().to_rgba8().into_raw()
            };
            let from_preset = pixels(&["--preset", name], &format!("{name}-{tag}-preset.png"));
            let from_file = pixels(&["--scene", file], &format!("{name}-{tag}-file.png"));
            assert_eq!(from_preset.len(), 480 * 270 * 4);
            assert!(
                from_preset == from_file,
                "{name} {tag}: the file draws differently"
            );
        }
    }
}
