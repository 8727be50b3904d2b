//! The preset scenes, one per phenomenon of the paper.

use super::{Animation, CameraKey, Caption, Motion, Scene, SceneError, Start, keyframes};
use crate::model::Design;
use crate::model::dynamics::Params;

/// Name and one-line explanation of every preset, in menu order.
pub const PRESETS: &[(&str, &str)] = &[
    (
        "crossing",
        "Fig. 5: a path from inside R4 out across the singularity curve; two pairs of real solutions collide and become complex",
    ),
    (
        "encircle-lambda-pi",
        "Fig. 6, loop u: a closed path around lambda_pi; the real assembly modes near phi = pi swap without crossing a singularity",
    ),
    (
        "beside-lambda-pi",
        "Fig. 6, loop v: a closed path from the same point that does not encircle lambda_pi; every solution returns to itself",
    ),
    (
        "design-a1-gt-a2",
        "Fig. 7a: a1 > a2 puts lambda_pi inside R4 (enclosable) and lambda_0 on the curve; the path circles lambda_pi",
    ),
    (
        "design-a1-lt-a2",
        "Fig. 7b: a1 < a2 puts lambda_0 inside R4 (enclosable) and lambda_pi on the curve; the path circles lambda_0",
    ),
    (
        "design-a1-near-a2",
        "Fig. 7d: a1 close to a2 puts both lambda points on the curve: neither can be encircled",
    ),
    (
        "singular-transition",
        "Fig. 8: a PD reference reflected at the singularity curve; inertia carries the robot through the singularity into another assembly mode",
    ),
];

const FIG7_A: Design = crate::model::PAPER_DESIGN;
const FIG7_B: Design = Design {
    a1: -1.0,
    a2: -0.2,
    b1: 0.6,
    b2: 0.5,
};
const FIG7_D: Design = Design {
    a1: -0.18,
    a2: -0.2,
    b1: 0.6,
    b2: 0.5,
};

/// A closed 8-vertex polygon around `(cx, cy)` of radius `r`, starting at angle `start`
/// (radians), one vertex per `dt` seconds after the first at `t = dt`.
fn octagon(cx: f64, cy: f64, r: f64, start: f64, dt: f64) -> Vec<(f64, f64, f64)> {
    (0..=8)
        .map(|k| {
            let a = start + std::f64::consts::TAU * k as f64 / 8.0;
            ((k + 1) as f64 * dt, cx + r * a.cos(), cy + r * a.sin())
        })
        .collect()
}

fn kinematic(name: &str, design: Design, path: Vec<(f64, f64, f64)>) -> Scene {
    let (first, last) = (path[0], path[path.len() - 1]);
    let mut points = vec![(0.0, first.1, first.2)];
    points.extend(path);
    Scene {
        name: name.to_string(),
        description: describe(name).to_string(),
        design,
        dynamics: Params::default(),
        start: Start::Joints {
            l1: first.1,
            l2: first.2,
            mode: 1,
        },
        reference: keyframes(&points),
        duration: last.0 + 1.0,
        sample_interval: 0.01,
        animation: Animation::plain(Motion::Path),
    }
}

/// Captions from `(from, to, text)`.
fn captions(list: &[(f64, f64, &str)]) -> Vec<Caption> {
    list.iter()
        .map(|&(from, to, text)| Caption {
            from,
            to,
            text: text.to_string(),
        })
        .collect()
}

/// A slow turn of the phi cylinder's camera over `[0, t_end]`, by `turn` radians, so that the
/// depth of the 3D picture reads on a flat screen.
fn slow_turn(t_end: f64, turn: f64) -> Vec<CameraKey> {
    let start = crate::camera::CylinderCamera::default();
    let (yaw, pitch) = (start.yaw as f64, start.pitch as f64);
    vec![
        CameraKey {
            t: 0.0,
            yaw,
            pitch,
            zoom: 1.0,
        },
        CameraKey {
            t: t_end,
            yaw: yaw + turn,
            pitch,
            zoom: 1.0,
        },
    ]
}

/// The presentation each preset records with: the views that show its phenomenon, timed
/// captions that say what happens (each claim is checked in `tests/it/scenes.rs`), and for the
/// loops a slow turn of the cylinder.
fn scripted(mut scene: Scene) -> Scene {
    let panels = |names: &[&str]| Some(names.iter().map(|n| n.to_string()).collect());
    let a = &mut scene.animation;
    match scene.name.as_str() {
        "crossing" => {
            a.panels = panels(&["robot", "joint", "phi"]);
            a.captions = captions(&[
                (
                    0.0,
                    2.6,
                    "Fig. 5: the joints move out of R4 towards the singularity curve",
                ),
                (
                    2.6,
                    2.75,
                    "On the curve: two pairs of real solutions collide",
                ),
                (
                    2.75,
                    4.5,
                    "Outside R4: all four became complex: no real assembly mode",
                ),
            ]);
        }
        "encircle-lambda-pi" => {
            a.panels = panels(&["robot", "joint", "phi"]);
            a.captions = captions(&[
                (0.0, 6.75, "Loop u: a closed path around λπ, inside R4"),
                (6.75, 7.75, "λπ encircled: AM1 and AM4 swap"),
            ]);
            a.camera = slow_turn(7.75, 0.5);
        }
        "beside-lambda-pi" => {
            a.panels = panels(&["robot", "joint", "phi"]);
            a.captions = captions(&[
                (0.0, 6.75, "Loop v: a closed path beside λπ, inside R4"),
                (
                    6.75,
                    7.75,
                    "Not encircled: every solution returns to itself",
                ),
            ]);
            a.camera = slow_turn(7.75, 0.5);
        }
        "design-a1-gt-a2" => {
            a.panels = panels(&["robot", "joint", "phi"]);
            a.captions = captions(&[
                (
                    0.0,
                    6.75,
                    "Fig. 7a: a₁ > a₂ puts λπ inside R4: the loop circles it",
                ),
                (6.75, 7.75, "λπ encircled: AM1 and AM4 swap"),
            ]);
        }
        "design-a1-lt-a2" => {
            a.panels = panels(&["robot", "joint", "phi"]);
            a.captions = captions(&[
                (
                    0.0,
                    6.75,
                    "Fig. 7b: a₁ < a₂ puts λ₀ inside R4: the loop circles it",
                ),
                (6.75, 7.75, "λ₀ encircled: AM2 and AM3 swap"),
            ]);
        }
        "design-a1-near-a2" => {
            a.panels = panels(&["robot", "joint", "phi"]);
            a.captions = captions(&[
                (
                    0.0,
                    6.75,
                    "Fig. 7d: a₁ close to a₂ puts λ₀ and λπ on the curve",
                ),
                (
                    6.75,
                    7.75,
                    "No quadruple point inside the loop: every mode returns",
                ),
            ]);
        }
        "singular-transition" => {
            a.panels = panels(&["robot", "joint", "task", "plots"]);
            a.captions = captions(&[
                (
                    0.0,
                    0.4,
                    "Fig. 8: the PD reference runs to the singularity curve",
                ),
                (0.4, 0.8, "... and is reflected back along the same line"),
                (
                    0.8,
                    3.0,
                    "Inertia carried the robot through the singularity: AM1 became AM2",
                ),
            ]);
        }
        _ => {}
    }
    scene
}

fn describe(name: &str) -> &'static str {
    PRESETS
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, d)| *d)
        .unwrap_or("")
}

/// The preset scene called `name`.
pub fn preset(name: &str) -> Result<Scene, SceneError> {
    use std::f64::consts::FRAC_PI_2;
    let scene = match name {
        "crossing" => kinematic(
            name,
            FIG7_A,
            vec![
                (0.5, 0.8, 0.6),
                (1.5, 0.8, 0.35),
                (2.5, 0.8, 0.15),
                (3.5, 0.8, 0.02),
            ],
        ),
        // Both loops start at (1.0, 0.45), below lambda_pi = (1.0, 0.7).
        "encircle-lambda-pi" => kinematic(name, FIG7_A, octagon(1.0, 0.7, 0.25, -FRAC_PI_2, 0.75)),
        "beside-lambda-pi" => kinematic(name, FIG7_A, octagon(1.0, 0.3, 0.15, FRAC_PI_2, 0.75)),
        "design-a1-gt-a2" => kinematic(name, FIG7_A, octagon(1.0, 0.7, 0.2, -FRAC_PI_2, 0.75)),
        // Radius 0.15: a larger octagon around lambda_0 = (1.6, 0.3) leaves R4 on its way.
        "design-a1-lt-a2" => {
            let mut scene = kinematic(name, FIG7_B, octagon(1.6, 0.3, 0.15, FRAC_PI_2, 0.75));
            // Show AM2, one of the two modes that swap around lambda_0.
            if let Start::Joints { mode, .. } = &mut scene.start {
                *mode = 2;
            }
            scene
        }
        "design-a1-near-a2" => kinematic(name, FIG7_D, octagon(1.1, 0.7, 0.2, -FRAC_PI_2, 0.75)),
        "singular-transition" => singular_transition(),
        _ => return Err(SceneError::UnknownPreset(name.to_string())),
    };
    Ok(scripted(scene))
}

/// Fig. 8: from `s`, the reference runs to the singularity curve and back along the same
/// line (a reflection at the curve).
fn singular_transition() -> Scene {
    // s is inside R4; the curve crosses l2 = 0.5 at l1 = 1.610 (to the right of s); the
    // reference turns 0.03 beyond it.
    let s = (1.2, 0.5);
    let turn = (1.64, 0.5);
    Scene {
        name: "singular-transition".into(),
        description: describe("singular-transition").into(),
        design: FIG7_A,
        dynamics: Params {
            friction: 0.0,
            ..Params::default()
        },
        start: Start::Joints {
            l1: s.0,
            l2: s.1,
            mode: 1,
        },
        reference: keyframes(&[(0.0, s.0, s.1), (0.4, turn.0, turn.1), (0.8, s.0, s.1)]),
        duration: 3.0,
        sample_interval: 0.01,
        animation: Animation::plain(Motion::Dynamics),
    }
}
