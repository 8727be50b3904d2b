//! Planning a change of assembly mode: every planned loop is re-verified by the tracker on the
//! path of the scene as written and read back, every planned crossing by simulating the written
//! scene; refusals are checked to be true.

use crate::common;

use common::{FIG7B, FIG7D, PAPER, rprpr};
use proptest::prelude::*;
use rprpr::app::AppState;
use rprpr::model::singular::{self, real_count};
use rprpr::model::tracking::Tracker;
use rprpr::model::{Design, assembly, fk, ik};
use rprpr::plan::{self, Method, PlanError, Via, region};
use rprpr::scene::{self, Motion, Scene, Start};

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
    let samples = scene.simulate(s0).unwrap();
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
                Err(PlanError::TooThin { point, circles, largest, .. }) => {
                    // Truly: none of the circles it says it tested is real at 4096 samples.
                    let q = points.iter().find(|q| plan::point_name(q.kind) == point).unwrap();
                    let (ladder, fine) = region::ring_radii(&design, largest);
                    prop_assert_eq!(ladder.len() + fine.len(), circles);
                    for r in ladder.into_iter().chain(fine) {
                        prop_assert!(!region::ring_ok(&design, [q.l1, q.l2], r));
                    }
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
            Err(e @ PlanError::NoCrossing { .. }) => {
                let PlanError::NoCrossing { candidates, grid, refined, reached, .. } = &e else {
                    unreachable!()
                };
                prop_assert!(*candidates > 0 && *candidates == grid + refined);
                prop_assert!(e.to_string().contains("does not prove"), "{}", e);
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
    assert_eq!(t["forced_steps"], 0);
    // `plan --json` and `track --json` both number from 1.
    let tracked: Vec<usize> = serde_json::from_value(t["permutation"].clone()).unwrap();
    let perm: Vec<usize> = serde_json::from_value(v["method"]["permutation"].clone()).unwrap();
    assert_eq!(perm, tracked);
    assert!(perm.iter().all(|p| (1..=6).contains(p)), "{perm:?}");
    let r = real(&fk::solve(&PAPER, 1.0, 0.45).solutions);
    assert_eq!(perm[r[0]], r[3] + 1);
    assert_eq!(v["method"]["swapped"], serde_json::json!([1, 4]));
    assert_eq!((v["from"].as_u64(), v["to"].as_u64()), (Some(1), Some(4)));
    assert_eq!(v["planned"], true);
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
    // Each command line as words, with what its error must say.
    for (line, needle) in [
        ("plan --l1 1.7 --l2 0.5 --from 1 --to 2", "outside R4"),
        ("plan --l1 1 --l2 0.45 --from 0 --to 2", "give 1, 2, 3 or 4"),
        (
            "plan --l1 1 --l2 0.45 --from 1 --to -3",
            "give 1, 2, 3 or 4",
        ),
        ("plan --l1 1 --l2 0.45 --from 2 --to 2", "nothing to change"),
        (
            "plan --l1 1 --l2 0.45 --from 1 --to 2 --via encircle",
            "swaps AM1 and AM4",
        ),
        (
            "--design -0.18,-0.2,0.6,0.5 plan --l1 1.2 --l2 0.5 --from 1 --to 2 --via encircle",
            "neither lambda_0 nor lambda_pi",
        ),
        (
            "plan --l1 1 --l2 0.45 --from 1 --to 4 --out /nonexistent-dir/x.toml",
            "cannot write the scene",
        ),
    ] {
        fails(&line.split_whitespace().collect::<Vec<_>>(), needle);
    }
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

// ---- issue 14: crossings that exist are found, refusals are true, hints work ----

/// `rprpr [--design D] plan ARGS`, with the design given when not the paper's.
fn plan_cli(design: Option<&str>, args: &[&str]) -> std::process::Output {
    let mut all: Vec<&str> = Vec::new();
    if let Some(d) = design {
        all.extend(["--design", d]);
    }
    all.push("plan");
    all.extend(args);
    rprpr(&all)
}

#[test]
fn the_issues_crossing_examples_plan_and_simulate_confirms() {
    for (name, design, spec, l, from, to) in [
        ("ex1", PAPER, None, ["1.0", "0.45"], 1, 3),
        (
            "ex2",
            FIG7B,
            Some("-1.0,-0.2,0.6,0.5"),
            ["1.68", "0.2195"],
            2,
            4,
        ),
    ] {
        let toml = temp(&format!("{name}.toml"));
        let (f, t) = (from.to_string(), to.to_string());
        let out = plan_cli(
            spec,
            &[
                "--l1",
                l[0],
                "--l2",
                l[1],
                "--from",
                &f,
                "--to",
                &t,
                "--via",
                "cross",
                "--out",
                toml.to_str().unwrap(),
            ],
        );
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let mut args = Vec::new();
        if let Some(d) = spec {
            args.extend(["--design", d]);
        }
        args.extend(["simulate", toml.to_str().unwrap(), "--json"]);
        let sim = rprpr(&args);
        assert!(sim.status.success());
        let s: serde_json::Value = serde_json::from_slice(&sim.stdout).unwrap();
        assert_eq!(s["assembly_mode_changed"], true, "{name}");
        verify_cross_scene(&design, &scene::read(&toml).unwrap(), from, to);
    }
}

/// lambda_pi of `Design(a1, -0.2, 0.6, 0.5)` is barely inside R4 for a1 near -0.169.
fn thin(a1: f64) -> Design {
    Design::new(a1, -0.2, 0.6, 0.5).unwrap()
}
const THIN_START: [f64; 2] = [0.442, 0.698];

/// A direct test: every one of `n` samples of the circle is in R4.
fn circle_real(design: &Design, c: [f64; 2], r: f64, n: usize, phase: f64) -> bool {
    common::polygon(c[0], c[1], r, n, phase)
        .iter()
        .all(|p| p[0] > 0.0 && p[1] > 0.0 && real_count(design, p[0], p[1]) == 4)
}

#[test]
fn the_too_thin_threshold_agrees_with_a_direct_circle_test() {
    // Margins about 1.6e-3 and 9e-4: tiny verified loops, whose circles pass the direct test,
    // returned with a warning that the window cannot show them.
    for a1 in [-0.168, -0.1685] {
        let design = thin(a1);
        let lpi = singular::lambda_pi(&design);
        let p = plan::plan(&design, THIN_START, 1, 4, Via::Encircle).unwrap();
        let Method::Loop(l) = &p.method else { panic!() };
        verify_loop_scene(&design, &p.scene, 1, 4);
        for phase in [0.0, 0.3, 1.1] {
            assert!(circle_real(
                &design,
                [lpi.l1, lpi.l2],
                l.radius,
                4096,
                phase
            ));
        }
        assert!(l.too_small_to_see(), "{} m", l.radius);
        assert!(l.visible_radius > 1e-4 && l.visible_radius < 1e-2);
        let spec = format!("{a1},-0.2,0.6,0.5");
        let out = plan_cli(
            Some(&spec),
            &[
                "--l1", "0.442", "--l2", "0.698", "--from", "1", "--to", "4", "--via", "encircle",
            ],
        );
        assert!(out.status.success());
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(
            text.contains("warning:") && text.contains("invisible"),
            "{text}"
        );
    }
    // Margin 3e-4: refused, and what the refusal says it tested is what a direct test finds.
    let design = thin(-0.169);
    let lpi = singular::lambda_pi(&design);
    let c = [lpi.l1, lpi.l2];
    match plan::plan(&design, THIN_START, 1, 4, Via::Encircle) {
        Err(e @ PlanError::TooThin { .. }) => {
            let PlanError::TooThin {
                circles,
                largest,
                smallest,
                visible,
                ..
            } = e
            else {
                unreachable!()
            };
            let (ladder, fine) = region::ring_radii(&design, largest);
            assert_eq!(ladder.len() + fine.len(), circles);
            let tiny = 1e-8 * design.scale();
            assert!(
                smallest >= tiny && smallest < tiny / region::FINE,
                "{smallest}"
            );
            for r in ladder.iter().chain(&fine) {
                // The outer circle alone (inner rings are only added above 1e-4 m).
                if *r < 1e-4 * design.scale() {
                    assert!(
                        !circle_real(&design, c, *r, 4096, 0.0),
                        "radius {r} is real"
                    );
                }
                assert!(!region::ring_ok(&design, c, *r));
            }
            // The radii the issue reported as real (from another check) are not, here.
            for r in [1e-6, 7e-7, 1e-7, 7e-8, 4e-8] {
                assert!(!circle_real(&design, c, r, 4096, 0.0), "radius {r} is real");
            }
            assert!(visible > 1e-4);
            let text = e.to_string();
            assert!(!text.contains("cannot"), "{text}");
            assert!(text.contains(&format!("{circles} tested")), "{text}");
        }
        Ok(p) => {
            // If a loop is found it must be real and warned about.
            let Method::Loop(l) = &p.method else { panic!() };
            verify_loop_scene(&design, &p.scene, 1, 4);
            assert!(l.too_small_to_see());
        }
        Err(e) => panic!("{e}"),
    }
}

/// Refusals from the command line, with the hint each gives; every hint is followed and must
/// succeed, and no refusal claims impossibility without a proof.
#[test]
fn refusals_are_true_and_every_hint_printed_works() {
    let cases = [
        (None::<&str>, ["1", "0.45"], "1", "2", "encircle"),
        (None, ["1", "0.45"], "2", "3", "encircle"),
        (
            Some("1.0,0.8,0.6,0.5"),
            ["1.2", "1.0"],
            "1",
            "2",
            "encircle",
        ),
        (
            Some("1.0,0.8,0.6,0.5"),
            ["1.2", "1.0"],
            "1",
            "3",
            "encircle",
        ),
        (Some("1.0,0.8,0.6,0.5"), ["1.2", "1.0"], "1", "3", "cross"),
        (
            Some("-0.18,-0.2,0.6,0.5"),
            ["1.2", "0.5"],
            "1",
            "2",
            "encircle",
        ),
        (
            Some("-0.169,-0.2,0.6,0.5"),
            ["0.442", "0.698"],
            "1",
            "4",
            "encircle",
        ),
    ];
    let mut hints = 0;
    for (design, l, from, to, via) in cases {
        let args = [
            "--l1", l[0], "--l2", l[1], "--from", from, "--to", to, "--via", via, "--json",
        ];
        let out = plan_cli(design, &args);
        let err = String::from_utf8_lossy(&out.stderr).to_string();
        assert!(
            !out.status.success(),
            "{design:?} {args:?} is a case of refusal, but a plan was made: {}",
            String::from_utf8_lossy(&out.stdout)
        );
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        // The refusal as JSON on stdout, the message on stderr.
        let v: serde_json::Value = serde_json::from_slice(&out.stdout)
            .unwrap_or_else(|e| panic!("{args:?}: no JSON ({e}): {err}"));
        assert_eq!(v["planned"], false);
        let reason = v["reason"].as_str().unwrap();
        assert!(err.contains(reason), "{err} / {reason}");
        assert!(v["tried"].is_array());
        // Impossibility only where proved (no quadruple point inside R4, or the pair the
        // tracker found a loop to swap); otherwise the finite search says it is finite.
        assert!(!err.contains("cannot"), "{args:?}: {err}");
        assert!(!err.contains("another start point"), "{err}");
        if err.contains("no crossing found") {
            assert!(err.contains("does not prove"), "{err}");
        }
        // Follow the hint.
        let other = if err.contains("`--via cross` works") {
            Some("cross")
        } else if err.contains("`--via encircle` works") {
            Some("encircle")
        } else {
            assert!(v["hint"].is_null());
            None
        };
        if let Some(other) = other {
            hints += 1;
            assert!(v["hint"].as_str().unwrap().contains(other));
            let mut followed = args;
            followed[9] = other;
            let out = plan_cli(design, &followed);
            assert!(
                out.status.success(),
                "hint `--via {other}` for {args:?} failed: {}",
                String::from_utf8_lossy(&out.stderr)
            );
        }
    }
    assert!(hints >= 2, "hints exercised: {hints}");
}
