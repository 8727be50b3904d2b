//! Planning a change of assembly mode: every planned loop is re-verified by the tracker on the
//! path of the scene as written and read back, every planned crossing by simulating the written
//! scene; refusals are checked to be true.

mod common;

use common::rprpr;
use proptest::prelude::*;
use rprpr::app::AppState;
use rprpr::model::dynamics::{Dynamics, simulate};
use rprpr::model::singular::{self, real_count};
use rprpr::model::tracking::Tracker;
use rprpr::model::{Design, assembly, fk, ik};
use rprpr::plan::{self, Method, PlanError, Via};
use rprpr::scene::{self, Motion, Scene, Start};

const PAPER: Design = rprpr::model::PAPER_DESIGN;
const FIG7B: Design = Design {
    a1: -1.0,
    a2: -0.2,
    b1: 0.6,
    b2: 0.5,
};
const FIG7D: Design = Design {
    a1: -0.18,
    a2: -0.2,
    b1: 0.6,
    b2: 0.5,
};

/// The scene as a file would give it back.
fn round_trip(scene: &Scene) -> Scene {
    scene::parse(&scene::to_toml(scene), "planned").expect("a planned scene parses back")
}

fn real(solutions: &[rprpr::model::Solution; 6]) -> Vec<usize> {
    (0..6).filter(|&i| solutions[i].real).collect()
}

fn start_of(scene: &Scene) -> ([f64; 2], usize) {
    match scene.start {
        Start::Joints { l1, l2, mode } => ([l1, l2], mode),
        Start::Pose(_) => panic!("a planned scene starts at joints"),
    }
}

/// Re-verifies a loop scene independently: the path closes at the start, every uniformly dense
/// sample has four real solutions, and the tracker takes mode `from` to mode `to` without
/// forced steps.
fn verify_loop_scene(design: &Design, scene: &Scene, from: usize, to: usize) {
    let scene = round_trip(scene);
    assert_eq!(scene.animation.motion, Motion::Path);
    assert_eq!(scene.design, *design);
    let (start, mode) = start_of(&scene);
    assert_eq!(mode, from);
    let path = scene.path();
    assert_eq!(path[0], start, "the path starts at the start");
    assert_eq!(
        *path.last().unwrap(),
        start,
        "the path returns to the start"
    );
    for w in path.windows(2) {
        for k in 0..=64 {
            let u = k as f64 / 64.0;
            let p = [
                w[0][0] + (w[1][0] - w[0][0]) * u,
                w[0][1] + (w[1][1] - w[0][1]) * u,
            ];
            assert_eq!(
                real_count(design, p[0], p[1]),
                4,
                "sample {p:?} is outside R4"
            );
        }
    }
    let result = Tracker::around_loop(*design, &path).unwrap();
    assert_eq!(result.forced_steps, 0);
    let r = real(&result.start);
    assert_eq!(r.len(), 4);
    assert_eq!(
        result.permutation[r[from - 1]],
        r[to - 1],
        "tracking AM{from} around the loop must end in AM{to}: permutation {:?}",
        result.permutation
    );
    // Captions say what happens.
    assert!(
        scene
            .animation
            .captions
            .iter()
            .any(|c| c.text.contains(&format!("AM{from} → AM{to}"))),
        "no caption says AM{from} → AM{to}"
    );
}

/// The mode at `start` of the robot that ends at `pose`, carried back along the straight
/// joint segment (an independent re-implementation of the end-mode judgement).
fn mode_at_start(design: &Design, start: [f64; 2], pose: [f64; 2]) -> Option<usize> {
    let (l1, l2) = ik::inverse(design, pose[0], pose[1]);
    let mut tracker = Tracker::new(*design, l1, l2);
    let i = assembly::nearest(tracker.solutions(), pose[0], pose[1]);
    tracker.move_to(start[0], start[1]);
    let carried = tracker.solutions()[i];
    let canonical = fk::solve(design, start[0], start[1]).solutions;
    let k = assembly::nearest(&canonical, carried.y.re, carried.phi.re);
    real(&canonical).iter().position(|&j| j == k).map(|m| m + 1)
}

/// Re-verifies a crossing scene by simulating the written scene: it ends at rest, near the
/// start lengths, in mode `to`, and the scene's own judgement says the mode changed.
fn verify_cross_scene(design: &Design, scene: &Scene, from: usize, to: usize) {
    let scene = round_trip(scene);
    assert_eq!(scene.animation.motion, Motion::Dynamics);
    let (start, mode) = start_of(&scene);
    assert_eq!(mode, from);
    let s0 = scene.start_state().unwrap();
    let dynamics = Dynamics::new(scene.design, scene.dynamics, scene.reference.clone(), &s0);
    let samples = simulate(dynamics, s0, scene.duration, scene.sample_interval).unwrap();
    let last = *samples.last().unwrap();
    // The reference leaves R4: some reference point is outside.
    assert!(
        scene
            .path()
            .iter()
            .any(|p| real_count(design, p[0], p[1]) == 0),
        "a crossing's reference goes beyond the singularity curve"
    );
    assert!(
        last.y_dot.abs() < 1e-2 && last.phi_dot.abs() < 1e-2,
        "not at rest: {last:?}"
    );
    let error = (last.l1 - start[0]).hypot(last.l2 - start[1]);
    assert!(
        error < 0.1 * design.scale(),
        "ends {error} m from the start"
    );
    assert_eq!(mode_at_start(design, start, [last.y, last.phi]), Some(to));
    let end = last.state();
    assert!(scene.mode_changed(&end).unwrap());
}

/// The pair of modes a loop around the design's enclosable point swaps at `start`, found by
/// trying every pair; checks that exactly one pair works and every refusal names that pair.
fn swapped_pair(design: &Design, start: [f64; 2]) -> [usize; 2] {
    let mut found = Vec::new();
    let mut claimed = Vec::new();
    for from in 1..=4 {
        for to in 1..=4 {
            if from == to {
                continue;
            }
            match plan::plan(design, start, from, to, Via::Encircle) {
                Ok(p) => {
                    let Method::Loop(l) = &p.method else {
                        panic!("Via::Encircle gave a crossing")
                    };
                    assert_eq!(l.forced_steps, 0);
                    verify_loop_scene(design, &p.scene, from, to);
                    found.push([from.min(to), from.max(to)]);
                }
                Err(PlanError::WrongPair { swapped, .. }) => claimed.push(swapped),
                Err(e) => panic!("unexpected refusal for AM{from} -> AM{to}: {e}"),
            }
        }
    }
    found.dedup();
    assert_eq!(found.len(), 1, "exactly one pair is swapped: {found:?}");
    assert!(
        claimed.iter().all(|c| *c == found[0]),
        "refusals name the pair that swaps"
    );
    assert_eq!(claimed.len(), 10);
    found[0]
}

#[test]
fn paper_design_loop_u_swaps_the_same_pair_as_the_preset() {
    // The start of the paper's loop u (Fig. 6), below lambda_pi.
    let start = [1.0, 0.45];
    let pair = swapped_pair(&PAPER, start);
    // The preset loop u from the same point swaps the same two real modes.
    let preset = scene::presets::preset("encircle-lambda-pi").unwrap();
    let result = Tracker::around_loop(PAPER, &preset.path()).unwrap();
    let r = real(&result.start);
    assert_eq!(result.permutation[r[pair[0] - 1]], r[pair[1] - 1]);
    assert_eq!(result.permutation[r[pair[1] - 1]], r[pair[0] - 1]);
    let p = plan::plan(&PAPER, start, pair[0], pair[1], Via::Any).unwrap();
    let Method::Loop(l) = &p.method else { panic!() };
    assert_eq!(l.point.kind, singular::QuadrupleKind::LambdaPi);
    assert!(
        l.radius > 0.05,
        "a deep point gets a visible circle: {}",
        l.radius
    );
}

#[test]
fn fig7b_design_loops_around_lambda_0() {
    let start = [1.2, 0.5];
    let pair = swapped_pair(&FIG7B, start);
    let p = plan::plan(&FIG7B, start, pair[1], pair[0], Via::Encircle).unwrap();
    let Method::Loop(l) = &p.method else { panic!() };
    assert_eq!(l.point.kind, singular::QuadrupleKind::Lambda0);
}

#[test]
fn fig7d_design_cannot_loop_and_says_why() {
    let start = [1.2, 0.5];
    assert!(!singular::lambda_0(&FIG7D).enclosable && !singular::lambda_pi(&FIG7D).enclosable);
    match plan::plan(&FIG7D, start, 1, 2, Via::Encircle) {
        Err(PlanError::NoEnclosable {
            lambda_0_margin,
            lambda_pi_margin,
            ..
        }) => {
            assert!(lambda_0_margin <= 0.0 && lambda_pi_margin <= 0.0);
        }
        other => panic!("expected NoEnclosable, got {other:?}"),
    }
    // But a crossing does it, and falls back under Via::Any with the reason kept.
    let p = plan::plan(&FIG7D, start, 1, 2, Via::Any).unwrap();
    assert!(matches!(
        p.loop_refusal,
        Some(PlanError::NoEnclosable { .. })
    ));
    let Method::Cross(c) = &p.method else {
        panic!()
    };
    assert_eq!(c.end_mode, 2);
    verify_cross_scene(&FIG7D, &p.scene, 1, 2);
}

#[test]
fn paper_design_crossing_from_fig8_start_is_verified_by_simulation() {
    let start = [1.2, 0.5];
    let p = plan::plan(&PAPER, start, 1, 2, Via::Cross).unwrap();
    let Method::Cross(c) = &p.method else {
        panic!()
    };
    assert!(c.successes >= 1 && c.successes <= c.candidates);
    verify_cross_scene(&PAPER, &p.scene, 1, 2);
}

#[test]
fn a_small_margin_point_gets_a_tiny_verified_circle() {
    // lambda_pi barely inside R4 (margin about 0.02).
    let design = Design::new(-0.153, -0.2, 0.6, 0.5).unwrap();
    let lpi = singular::lambda_pi(&design);
    assert!(lpi.enclosable && lpi.margin < 0.03, "{lpi:?}");
    // A start inside R4 not far from lambda_pi: probe downwards from it.
    let start = (1..200)
        .map(|k| [lpi.l1 + 0.01, lpi.l2 - 0.002 * k as f64])
        .find(|p| real_count(&design, p[0], p[1]) == 4)
        .expect("R4 near lambda_pi");
    let mut done = 0;
    for (from, to) in [(1, 2), (1, 3), (1, 4), (2, 3), (2, 4), (3, 4)] {
        match plan::plan(&design, start, from, to, Via::Encircle) {
            Ok(p) => {
                let Method::Loop(l) = &p.method else { panic!() };
                assert!(l.radius < 0.05 * design.scale(), "radius {}", l.radius);
                verify_loop_scene(&design, &p.scene, from, to);
                done += 1;
            }
            Err(PlanError::WrongPair { .. }) => {}
            Err(e) => panic!("AM{from} -> AM{to}: {e}"),
        }
    }
    assert_eq!(done, 1);
}

#[test]
fn bad_requests_are_refused_clearly() {
    assert!(matches!(
        plan::plan(&PAPER, [1.7, 0.5], 1, 2, Via::Any),
        Err(PlanError::OutsideR4 { .. })
    ));
    assert!(matches!(
        plan::plan(&PAPER, [1.0, 0.45], 0, 2, Via::Any),
        Err(PlanError::BadMode { which: "from", .. })
    ));
    assert!(matches!(
        plan::plan(&PAPER, [1.0, 0.45], 1, 5, Via::Any),
        Err(PlanError::BadMode { which: "to", .. })
    ));
    assert!(matches!(
        plan::plan(&PAPER, [1.0, 0.45], 3, 3, Via::Any),
        Err(PlanError::SameMode(3))
    ));
    let lpi = singular::lambda_pi(&PAPER);
    assert!(matches!(
        plan::plan(&PAPER, [lpi.l1, lpi.l2], 1, 2, Via::Any),
        Err(PlanError::AtQuadruplePoint { .. })
    ));
}

/// A random design and a start inside R4 (the lengths of a random real pose).
fn design_and_start() -> impl Strategy<Value = (Design, [f64; 2])> {
    (
        -1.0..1.0f64,
        -1.0..1.0f64,
        0.2..1.0f64,
        0.2..1.0f64,
        -0.8..0.8f64,
        -3.1..3.1f64,
    )
        .prop_filter_map(
            "valid design, start inside R4",
            |(a1, a2, b1, b2, y, phi)| {
                let d = Design::new(a1, a2, b1, b2).ok()?;
                if (a1 - a2).abs() < 0.05 {
                    return None;
                }
                let (l1, l2) = ik::inverse(&d, y * d.scale(), phi);
                let s = [l1, l2];
                let far = [singular::lambda_0(&d), singular::lambda_pi(&d)]
                    .iter()
                    .all(|q| (q.l1 - l1).hypot(q.l2 - l2) > 1e-2 * d.scale());
                (far && l1 > 0.05 && l2 > 0.05 && real_count(&d, l1, l2) == 4).then_some((d, s))
            },
        )
}

proptest! {
    #![proptest_config(common::cases(6))]

    #[test]
    fn random_loops_are_verified_or_refused_truly((design, start) in design_and_start()) {
        let points: Vec<_> = [singular::lambda_0(&design), singular::lambda_pi(&design)]
            .into_iter().filter(|p| p.enclosable).collect();
        let mut swapped = None;
        for to in 2..=4 {
            match plan::plan(&design, start, 1, to, Via::Encircle) {
                Ok(p) => {
                    verify_loop_scene(&design, &p.scene, 1, to);
                    prop_assert!(swapped.is_none_or(|s| s == [1, to]));
                    swapped = Some([1, to]);
                }
                Err(PlanError::NoEnclosable { .. }) => prop_assert!(points.is_empty()),
                Err(PlanError::WrongPair { swapped: pair, .. }) => {
                    prop_assert!(!points.is_empty());
                    prop_assert!(swapped.is_none_or(|s| s == pair));
                    swapped = Some(pair);
                    // The claim is true: the pair named is planned and verified.
                    let p = plan::plan(&design, start, pair[0], pair[1], Via::Encircle);
                    let p = p.map_err(|e| TestCaseError::fail(format!("claimed pair {pair:?}: {e}")))?;
                    verify_loop_scene(&design, &p.scene, pair[0], pair[1]);
                }
                Err(PlanError::LoopFailed { point, why }) => {
                    // Only for a point barely inside R4, and then truly: no circle around it
                    // from 1e-2 down to 1e-8 of the design's size has all its samples real.
                    let q = points.iter().find(|q| plan::point_name(q.kind) == point).unwrap();
                    prop_assert!(q.margin < 5e-3, "{point} (margin {}): {why}", q.margin);
                    for k in 0..=36 {
                        let r = design.scale() * 1e-2 * 0.6f64.powi(k);
                        let all_real = common::polygon(q.l1, q.l2, r, 4096, 0.0)
                            .iter()
                            .all(|p| real_count(&design, p[0], p[1]) == 4);
                        prop_assert!(!all_real, "a circle of radius {r} around {point} is real");
                    }
                }
                Err(e) => return Err(TestCaseError::fail(format!(
                    "{design:?} at {start:?}, AM1 -> AM{to}: {e}"))),
            }
        }
    }

    #[test]
    fn random_crossings_are_verified_by_simulation((design, start) in design_and_start(), to in 2..=4usize) {
        match plan::plan(&design, start, 1, to, Via::Cross) {
            Ok(p) => verify_cross_scene(&design, &p.scene, 1, to),
            Err(PlanError::NoCrossing { candidates, reached, .. }) => {
                prop_assert!(candidates > 0);
                prop_assert!(!reached.contains(&to));
            }
            Err(e) => return Err(TestCaseError::fail(format!("{e}"))),
        }
    }
}

// ---- the command line ----

fn temp(name: &str) -> std::path::PathBuf {
    common::temp_in("plan", name)
}

#[test]
fn cli_plans_a_loop_that_track_confirms() {
    let (toml, csv) = (temp("loop.toml"), temp("loop.csv"));
    let out = rprpr(&[
        "plan",
        "--l1",
        "1.0",
        "--l2",
        "0.45",
        "--from",
        "1",
        "--to",
        "4",
        "--via",
        "encircle",
        "--out",
        toml.to_str().unwrap(),
        "--loop-csv",
        csv.to_str().unwrap(),
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["method"]["kind"], "encircle");
    assert_eq!(v["method"]["forced_steps"], 0);
    let scene = scene::read(&toml).unwrap();
    verify_loop_scene(&PAPER, &scene, 1, 4);
    let out = rprpr(&["track", "--loop", csv.to_str().unwrap(), "--json"]);
    assert!(out.status.success());
    let t: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(t["permutation"], v["method"]["permutation"]);
    assert_eq!(t["forced_steps"], 0);
    let perm: Vec<usize> = serde_json::from_value(t["permutation"].clone()).unwrap();
    let r = real(&fk::solve(&PAPER, 1.0, 0.45).solutions);
    assert_eq!(perm[r[0]], r[3]);
}

#[test]
fn cli_plans_a_crossing_that_simulate_confirms() {
    let toml = temp("cross.toml");
    let out = rprpr(&[
        "plan",
        "--l1",
        "1.2",
        "--l2",
        "0.5",
        "--from",
        "1",
        "--to",
        "2",
        "--out",
        toml.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("no loop:"), "{text}");
    assert!(
        text.contains("verified by simulation: ends in AM2"),
        "{text}"
    );
    let out = rprpr(&["simulate", toml.to_str().unwrap(), "--json"]);
    assert!(out.status.success());
    let s: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(s["assembly_mode_changed"], true);
    verify_cross_scene(&PAPER, &scene::read(&toml).unwrap(), 1, 2);
}

#[test]
fn cli_errors_are_clear() {
    let fails = |args: &[&str], needle: &str| {
        let out = rprpr(args);
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!err.contains("panicked"));
    };
    fails(
        &[
            "plan", "--l1", "1.7", "--l2", "0.5", "--from", "1", "--to", "2",
        ],
        "outside R4",
    );
    fails(
        &[
            "plan", "--l1", "1", "--l2", "0.45", "--from", "0", "--to", "2",
        ],
        "give 1, 2, 3 or 4",
    );
    fails(
        &[
            "plan", "--l1", "1", "--l2", "0.45", "--from", "1", "--to", "-3",
        ],
        "give 1, 2, 3 or 4",
    );
    fails(
        &[
            "plan", "--l1", "1", "--l2", "0.45", "--from", "2", "--to", "2",
        ],
        "nothing to change",
    );
    fails(
        &[
            "plan", "--l1", "1", "--l2", "0.45", "--from", "1", "--to", "2", "--via", "encircle",
        ],
        "--via cross",
    );
    fails(
        &[
            "--design",
            "-0.18,-0.2,0.6,0.5",
            "plan",
            "--l1",
            "1.2",
            "--l2",
            "0.5",
            "--from",
            "1",
            "--to",
            "2",
            "--via",
            "encircle",
        ],
        "neither lambda_0 nor lambda_pi",
    );
    fails(
        &[
            "plan",
            "--l1",
            "1",
            "--l2",
            "0.45",
            "--from",
            "1",
            "--to",
            "4",
            "--out",
            "/nonexistent-dir/x.toml",
        ],
        "cannot write the scene",
    );
}

// ---- the application hook ----

#[test]
fn app_plan_to_runs_the_planned_change_to_the_end() {
    for (design, start, via) in [
        (PAPER, [1.0, 0.45], Via::Encircle),
        (PAPER, [1.2, 0.5], Via::Cross),
    ] {
        let mut state = AppState::new(design);
        state.set_joints(start[0], start[1]);
        let canonical = fk::solve(&design, start[0], start[1]).solutions;
        let r = real(&canonical);
        // Show AM1.
        let am1 = assembly::nearest(
            state.solutions(),
            canonical[r[0]].y.re,
            canonical[r[0]].phi.re,
        );
        state.select(am1);
        let to = if via == Via::Encircle { 4 } else { 2 };
        let message = state.plan_to(to, via).expect("planned");
        assert!(message.contains(&format!("AM{to}")), "{message}");
        assert!(state.is_animating());
        let mut t = 0.0;
        while t < 20.0
            && (state.is_playing() || (state.is_running() && state.time().unwrap_or(0.0) < 5.0))
        {
            state.tick(1.0 / 30.0);
            t += 1.0 / 30.0;
        }
        assert!(!state.is_playing());
        let s = state.solutions()[state.selected()];
        assert!(s.real);
        let l = state.joints();
        assert_eq!(
            mode_at_start(&design, start, [s.y.re, s.phi.re]),
            Some(to),
            "at {l:?}"
        );
    }
    // A complex selection is refused with a reason.
    let mut state = AppState::new(PAPER);
    state.set_joints(1.0, 0.45);
    let complex = (0..6).find(|&i| !state.solutions()[i].real).unwrap();
    state.select(complex);
    assert!(state.plan_to(2, Via::Any).unwrap_err().contains("complex"));
}

/// The window plans on a thread: a request taken from the state, planned elsewhere, then
/// applied, starts the same verified motion as `plan_to`.
#[test]
fn a_plan_made_on_another_thread_starts_when_applied() {
    let mut state = AppState::new(PAPER);
    state.set_joints(1.2, 0.5);
    let request = state
        .plan_request(2, Via::Cross)
        .expect("a real mode is shown");
    assert_eq!((request.from, request.to), (1, 2));
    let planned = std::thread::spawn(move || request.plan()).join().unwrap();
    let message = state.apply_plan(planned).expect("planned");
    assert!(message.contains("AM2"), "{message}");
    assert!(state.is_running(), "the crossing's dynamics run");
    // A refusal comes back as the planner's reason.
    let request = state.plan_request(1, Via::Encircle).unwrap();
    let refused = state.apply_plan(request.plan());
    assert!(refused.is_err());
}
