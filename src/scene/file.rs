//! The TOML scene format.
//!
//! ```toml
//! name = "my-scene"                 # optional
//! description = "what it shows"     # optional
//! [design]                          # optional, default: the paper's Fig. 7a design
//! a1 = 0.4
//! a2 = -0.2
//! b1 = 0.6
//! b2 = 0.5
//! [dynamics]                        # optional, every key optional
//! mass = 1.0          # kg, platform (every value has a valid range: docs/ranges.md)
//! slider_mass = 0.0   # kg
//! gravity = 9.81      # m/s^2, or true / false
//! friction = 1.0      # N s/m on the slider
//! kp = 400.0          # N/m
//! kd = 40.0           # N s/m
//! [start]             # either y, phi (and optionally y_dot, phi_dot) or l1, l2, mode
//! l1 = 0.9
//! l2 = 0.5
//! mode = 1
//! [[reference]]       # joint-space keyframes, times strictly increasing
//! t = 0.0
//! l1 = 0.9
//! l2 = 0.5
//! [simulation]
//! duration = 5.0          # s, default: the last keyframe's time (or 5 s)
//! sample_interval = 0.01  # s, at most 0.01
//! [animation]             # optional: what a recording or a lecture shows
//! motion = "path"         # "path" (joints follow the reference) or "dynamics" (PD control)
//! panels = ["robot", "joint", "phi"]   # default: the whole window
//! fps = 30
//! size = "1280x720"
//! theme = "dark"
//! [[animation.caption]]
//! from = 0.0
//! to = 2.0
//! text = "a loop around lambda_pi"
//! [[animation.camera]]    # the phi cylinder's camera, linear between keys
//! t = 0.0
//! yaw = -0.6
//! pitch = 0.35
//! zoom = 1.0
//! [view]                  # optional: what the window showed when it saved the scene
//! shown = 2               # see `scene::view`
//! ```

use super::animation::{Animation, CameraKey, Caption, Motion};
use super::{Scene, SceneError, Start};
use crate::model::dynamics::{Keyframe, Params, Reference, State};
use crate::model::{Design, limits};
use serde::{Deserialize, Serialize};

#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct RawScene {
    name: Option<String>,
    description: Option<String>,
    design: Option<RawDesign>,
    dynamics: Option<RawDynamics>,
    start: Option<RawStart>,
    #[serde(default)]
    reference: Vec<RawKeyframe>,
    simulation: Option<RawSimulation>,
    animation: Option<RawAnimation>,
    view: Option<RawView>,
}

#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct RawView {
    shown: Option<usize>,
    joint_range: Option<[f64; 4]>,
    y_range: Option<[f64; 4]>,
    robot_range: Option<[f64; 4]>,
    numbering: Option<[usize; 6]>,
    tab: Option<String>,
    plots: Option<bool>,
    design_map: Option<bool>,
}

#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct RawAnimation {
    motion: Option<String>,
    panels: Option<Vec<String>>,
    fps: Option<u32>,
    size: Option<String>,
    theme: Option<String>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    caption: Vec<RawCaption>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    camera: Vec<RawCameraKey>,
}

#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct RawCaption {
    from: f64,
    to: f64,
    text: String,
}

#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct RawCameraKey {
    t: f64,
    yaw: f64,
    pitch: f64,
    zoom: f64,
}

#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct RawDesign {
    a1: f64,
    a2: f64,
    b1: f64,
    b2: f64,
}

#[derive(Debug, Deserialize, Serialize)]
#[serde(untagged)]
enum Gravity {
    On(bool),
    Value(f64),
}

#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct RawDynamics {
    mass: Option<f64>,
    slider_mass: Option<f64>,
    gravity: Option<Gravity>,
    friction: Option<f64>,
    kp: Option<f64>,
    kd: Option<f64>,
}

#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct RawStart {
    y: Option<f64>,
    phi: Option<f64>,
    y_dot: Option<f64>,
    phi_dot: Option<f64>,
    l1: Option<f64>,
    l2: Option<f64>,
    mode: Option<i64>,
}

#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct RawKeyframe {
    t: f64,
    l1: f64,
    l2: f64,
}

#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct RawSimulation {
    duration: Option<f64>,
    sample_interval: Option<f64>,
}

/// Standard gravity, used for `gravity = true`.
const STANDARD_GRAVITY: f64 = 9.81;

fn value_error(key: &str, message: impl Into<String>) -> SceneError {
    SceneError::Value {
        key: key.into(),
        message: message.into(),
    }
}

/// The most characters of one line of the TOML parser's message kept, and the most lines.
const QUOTED_LINE: usize = 160;
const QUOTED_LINES: usize = 12;

/// The parser's message, each line cut to [`QUOTED_LINE`] characters: it quotes the line it
/// stopped on, and a file (or a link's scene) may be one line of megabytes, which a terminal
/// or the window's status line would then have to show.
fn briefly(message: &str) -> String {
    let mut out: Vec<String> = message
        .lines()
        .take(QUOTED_LINES)
        .map(|line| {
            if line.chars().count() > QUOTED_LINE {
                let kept: String = line.chars().take(QUOTED_LINE).collect();
                format!("{kept} ... (cut short)")
            } else {
                line.to_string()
            }
        })
        .collect();
    if message.lines().count() > QUOTED_LINES {
        out.push("... (cut short)".into());
    }
    out.join("\n")
}

/// Parses and validates a scene from TOML text; `name` is used when the file gives none.
pub fn parse(text: &str, name: &str) -> Result<Scene, SceneError> {
    let raw: RawScene =
        toml::from_str(text).map_err(|e| SceneError::Syntax(briefly(&e.to_string())))?;

    let design = match raw.design {
        None => Design::default(),
        Some(d) => Design::new(d.a1, d.a2, d.b1, d.b2)
            .map_err(|e| value_error("[design]", e.to_string()))?,
    };

    let dynamics_given = raw.dynamics.is_some();
    let mut dynamics = Params::default();
    if let Some(d) = raw.dynamics {
        let set = |slot: &mut f64, value: Option<f64>| {
            if let Some(v) = value {
                *slot = v;
            }
        };
        set(&mut dynamics.mass, d.mass);
        set(&mut dynamics.slider_mass, d.slider_mass);
        set(&mut dynamics.friction, d.friction);
        set(&mut dynamics.kp, d.kp);
        set(&mut dynamics.kd, d.kd);
        match d.gravity {
            None => {}
            Some(Gravity::On(on)) => dynamics.gravity = if on { STANDARD_GRAVITY } else { 0.0 },
            Some(Gravity::Value(g)) => dynamics.gravity = g,
        }
    }
    let dynamics = dynamics
        .validated()
        .map_err(|e| value_error(&format!("[dynamics] {}", e.name), e.to_string()))?;

    let keyframes: Vec<Keyframe> = raw
        .reference
        .iter()
        .map(|k| Keyframe {
            t: k.t,
            l1: k.l1,
            l2: k.l2,
        })
        .collect();
    let reference =
        Reference::new(keyframes).map_err(|e| value_error("[[reference]]", e.to_string()))?;
    let length_range = limits::lengths(design.scale());
    for (i, k) in reference.keyframes().iter().enumerate() {
        let key = |name: &str| format!("[[reference]] {} {name}", i + 1);
        limits::TIME
            .check(&key("t"), k.t)
            .map_err(|e| value_error(&key("t"), e.to_string()))?;
        for (name, v) in [("l1", k.l1), ("l2", k.l2)] {
            length_range
                .check(&key(name), v)
                .map_err(|e| value_error(&key(name), e.to_string()))?;
        }
    }

    let start = parse_start(raw.start, &reference, &design)?;

    let last_time = reference.keyframes().last().map(|k| k.t);
    let (duration, sample_interval) = match raw.simulation {
        None => (None, None),
        Some(s) => (s.duration, s.sample_interval),
    };
    let duration = duration.or(last_time).unwrap_or(5.0);
    if !(duration.is_finite() && duration > 0.0) {
        return Err(value_error(
            "[simulation] duration",
            format!("{duration} must be a positive number of seconds"),
        ));
    }
    if duration > 3600.0 {
        return Err(value_error(
            "[simulation] duration",
            format!("{duration} s is over the limit of 3600 s"),
        ));
    }
    let sample_interval = sample_interval.unwrap_or(0.01);
    let key = "[simulation] sample_interval";
    limits::SAMPLE_INTERVAL
        .check(key, sample_interval)
        .map_err(|e| value_error(key, e.to_string()))?;
    let samples = (duration / sample_interval).ceil();
    if samples > limits::MAX_SAMPLES as f64 {
        return Err(value_error(
            key,
            format!(
                "{sample_interval} s over a duration of {duration} s makes {samples} samples, over the limit of {}; lengthen sample_interval or shorten [simulation] duration",
                limits::MAX_SAMPLES
            ),
        ));
    }

    let mut animation =
        parse_animation(raw.animation, dynamics_given, reference.keyframes().len())?;
    if let Some(v) = raw.view {
        animation.view = super::SavedView {
            shown: v.shown,
            joint_range: v.joint_range,
            y_range: v.y_range,
            robot_range: v.robot_range,
            numbering: v.numbering,
            tab: v.tab,
            plots: v.plots,
            design_map: v.design_map,
        };
        animation.view.validate()?;
    }

    let scene = Scene {
        name: raw.name.unwrap_or_else(|| name.to_string()),
        description: raw.description.unwrap_or_default(),
        design,
        dynamics,
        start,
        reference,
        duration,
        sample_interval,
        animation,
    };
    // Resolve the start now, so that an impossible one is reported when the file is read.
    scene.start_state()?;
    Ok(scene)
}

/// The `[animation]` table. Without `motion`, a scene with a `[dynamics]` table, or with fewer
/// than two keyframes, is dynamic; otherwise its joints follow the path.
fn parse_animation(
    raw: Option<RawAnimation>,
    dynamics_given: bool,
    keyframes: usize,
) -> Result<Animation, SceneError> {
    let default_motion = if dynamics_given || keyframes < 2 {
        Motion::Dynamics
    } else {
        Motion::Path
    };
    let Some(a) = raw else {
        return Ok(Animation::plain(default_motion));
    };
    let motion = match a.motion.as_deref() {
        None => default_motion,
        Some("path") => Motion::Path,
        Some("dynamics") => Motion::Dynamics,
        Some(other) => {
            return Err(value_error(
                "[animation] motion",
                format!(
                    "unknown motion '{other}': use \"path\" (the joints follow the reference) or \"dynamics\" (PD control)"
                ),
            ));
        }
    };
    if motion == Motion::Path && keyframes < 2 {
        return Err(value_error(
            "[animation] motion",
            "\"path\" needs at least two [[reference]] keyframes to follow",
        ));
    }
    let size = match a.size {
        None => None,
        Some(text) => {
            let bad = || {
                value_error(
                    "[animation] size",
                    format!("'{text}' must be WIDTHxHEIGHT in pixels, like \"1280x720\""),
                )
            };
            let (w, h) = text.split_once(['x', 'X']).ok_or_else(bad)?;
            let w: u32 = w.trim().parse().map_err(|_| bad())?;
            let h: u32 = h.trim().parse().map_err(|_| bad())?;
            Some([w, h])
        }
    };
    let animation = Animation {
        motion,
        panels: a.panels,
        captions: a
            .caption
            .into_iter()
            .map(|c| Caption {
                from: c.from,
                to: c.to,
                text: c.text,
            })
            .collect(),
        camera: a
            .camera
            .into_iter()
            .map(|k| CameraKey {
                t: k.t,
                yaw: k.yaw,
                pitch: k.pitch,
                zoom: k.zoom,
            })
            .collect(),
        fps: a.fps,
        size,
        theme: a.theme,
        view: super::SavedView::default(),
    };
    animation.validate()?;
    Ok(animation)
}

/// Writes a scene as TOML text that [`parse`] reads back to the same scene.
pub fn to_toml(scene: &Scene) -> String {
    let d = scene.design;
    let p = scene.dynamics;
    let start = match scene.start {
        Start::Pose(s) => RawStart {
            y: Some(s.y),
            phi: Some(s.phi),
            y_dot: Some(s.y_dot),
            phi_dot: Some(s.phi_dot),
            l1: None,
            l2: None,
            mode: None,
        },
        Start::Joints { l1, l2, mode } => RawStart {
            y: None,
            phi: None,
            y_dot: None,
            phi_dot: None,
            l1: Some(l1),
            l2: Some(l2),
            mode: Some(mode as i64),
        },
    };
    let a = &scene.animation;
    let raw = RawScene {
        name: Some(scene.name.clone()),
        description: (!scene.description.is_empty()).then(|| scene.description.clone()),
        design: Some(RawDesign {
            a1: d.a1,
            a2: d.a2,
            b1: d.b1,
            b2: d.b2,
        }),
        dynamics: Some(RawDynamics {
            mass: Some(p.mass),
            slider_mass: Some(p.slider_mass),
            gravity: Some(Gravity::Value(p.gravity)),
            friction: Some(p.friction),
            kp: Some(p.kp),
            kd: Some(p.kd),
        }),
        start: Some(start),
        reference: scene
            .reference
            .keyframes()
            .iter()
            .map(|k| RawKeyframe {
                t: k.t,
                l1: k.l1,
                l2: k.l2,
            })
            .collect(),
        simulation: Some(RawSimulation {
            duration: Some(scene.duration),
            sample_interval: Some(scene.sample_interval),
        }),
        animation: Some(RawAnimation {
            motion: Some(a.motion.name().to_string()),
            panels: a.panels.clone(),
            fps: a.fps,
            size: a.size.map(|[w, h]| format!("{w}x{h}")),
            theme: a.theme.clone(),
            caption: a
                .captions
                .iter()
                .map(|c| RawCaption {
                    from: c.from,
                    to: c.to,
                    text: c.text.clone(),
                })
                .collect(),
            camera: a
                .camera
                .iter()
                .map(|k| RawCameraKey {
                    t: k.t,
                    yaw: k.yaw,
                    pitch: k.pitch,
                    zoom: k.zoom,
                })
                .collect(),
        }),
        view: (!a.view.is_empty()).then(|| RawView {
            shown: a.view.shown,
            joint_range: a.view.joint_range,
            y_range: a.view.y_range,
            robot_range: a.view.robot_range,
            numbering: a.view.numbering,
            tab: a.view.tab.clone(),
            plots: a.view.plots,
            design_map: a.view.design_map,
        }),
    };
    toml::to_string(&raw).unwrap_or_else(|e| format!("# cannot write this scene as TOML: {e}\n"))
}

fn parse_start(
    raw: Option<RawStart>,
    reference: &Reference,
    design: &Design,
) -> Result<Start, SceneError> {
    let Some(s) = raw else {
        let first = reference.keyframes().first().ok_or_else(|| {
            value_error("[start]", "missing: give [start] (y, phi or l1, l2, mode) or at least one [[reference]] keyframe")
        })?;
        return Ok(Start::Joints {
            l1: first.l1,
            l2: first.l2,
            mode: 1,
        });
    };
    let finite = |key: &str, v: f64| {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(value_error(
                &format!("[start] {key}"),
                format!("{v} is not a finite number"),
            ))
        }
    };
    let ranged = |key: &str, v: f64, range: limits::Range| {
        let key = format!("[start] {key}");
        range
            .check(&key, finite(&key[8..], v)?)
            .map_err(|e| value_error(&key, e.to_string()))
    };
    match (s.y, s.phi, s.l1, s.l2) {
        (Some(y), Some(phi), None, None) => {
            if s.mode.is_some() {
                return Err(value_error(
                    "[start] mode",
                    "only goes with l1 and l2, not with y and phi",
                ));
            }
            Ok(Start::Pose(State {
                y: ranged("y", y, limits::slider(design.scale()))?,
                phi: ranged("phi", phi, limits::ANGLE)?,
                y_dot: ranged("y_dot", s.y_dot.unwrap_or(0.0), limits::SPEED)?,
                phi_dot: ranged("phi_dot", s.phi_dot.unwrap_or(0.0), limits::ANGULAR_SPEED)?,
            }))
        }
        (None, None, Some(l1), Some(l2)) => {
            if s.y_dot.is_some() || s.phi_dot.is_some() {
                return Err(value_error(
                    "[start] y_dot, phi_dot",
                    "only go with y and phi; a start given by l1, l2 is at rest",
                ));
            }
            for (key, v) in [("l1", l1), ("l2", l2)] {
                if !(finite(key, v)? >= 0.0) {
                    return Err(value_error(
                        &format!("[start] {key}"),
                        format!("{v} is negative; lengths must be >= 0"),
                    ));
                }
                ranged(key, v, limits::lengths(design.scale()))?;
            }
            let mode = s.mode.unwrap_or(1);
            if !(1..=4).contains(&mode) {
                return Err(value_error(
                    "[start] mode",
                    format!("{mode} must be 1, 2, 3 or 4"),
                ));
            }
            Ok(Start::Joints {
                l1,
                l2,
                mode: mode as usize,
            })
        }
        _ => Err(value_error(
            "[start]",
            "give either both y and phi (optionally y_dot, phi_dot) or both l1 and l2 (optionally mode), not a mix",
        )),
    }
}

/// Reads a scene file (at most [`crate::io::bounded::SCENE_LIMIT`] bytes) and parses it.
pub fn read(path: &std::path::Path) -> Result<Scene, SceneError> {
    let text = crate::io::bounded::read_text(path, crate::io::bounded::SCENE)?;
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    parse(&text, &name).map_err(|e| match e {
        SceneError::Syntax(m) => SceneError::Syntax(format!("{}: {m}", path.display())),
        other => other,
    })
}
