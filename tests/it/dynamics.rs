//! Dynamics: energy conservation of the integrator, dissipation, PD regulation, and the
//! singular transition of the paper's Fig. 8.

use rprpr::model::dynamics::{Dynamics, Integrator, Keyframe, Params, Reference, State, simulate};
use rprpr::model::{Design, assembly, ik};
use rprpr::scene::presets::preset;

fn free(gravity: f64, slider_mass: f64) -> Params {
    Params {
        mass: 1.3,
        slider_mass,
        gravity,
        friction: 0.0,
        kp: 0.0,
        kd: 0.0,
    }
}

fn energy_drift(design: Design, params: Params, start: State, seconds: f64) -> f64 {
    let dynamics = Dynamics::new(design, params, Reference::default(), &start);
    let e0 = dynamics.energy(&start);
    let mut integrator = Integrator::new(dynamics.clone(), start);
    let mut worst: f64 = 0.0;
    for k in 1..=100 {
        integrator.advance_to(seconds * k as f64 / 100.0);
        worst = worst.max((dynamics.energy(&integrator.state()) - e0).abs());
    }
    // Relative to the energy's scale (kinetic + |potential| at the start).
    worst / e0.abs().max(1.0)
}

#[test]
fn energy_is_conserved_without_pd_and_friction() {
    let start = State {
        y: 0.3,
        phi: 0.7,
        y_dot: 0.4,
        phi_dot: 3.0,
    };
    for design in [
        Design::default(),
        Design::new(-1.0, -0.2, 0.6, 0.5).unwrap(),
        Design::new(0.1, 0.3, 0.2, 0.9).unwrap(),
    ] {
        for (g, ms) in [(0.0, 0.0), (9.81, 0.0), (9.81, 0.7)] {
            let drift = energy_drift(design, free(g, ms), start, 10.0);
            assert!(
                drift < 1e-6,
                "design {design:?} g {g} ms {ms}: relative drift {drift:e}"
            );
        }
    }
}

#[test]
fn a_spinning_platform_without_gravity_keeps_its_energy_exactly_in_closed_form() {
    // No forces at all and b1 = b2 (centre of mass on the pivot): y' and phi' are constant.
    let d = Design::new(0.4, -0.2, 0.5, 0.5).unwrap();
    let start = State {
        y: 0.1,
        phi: 0.2,
        y_dot: 0.3,
        phi_dot: 2.0,
    };
    let s = simulate(
        Dynamics::new(d, free(0.0, 0.0), Reference::default(), &start),
        start,
        2.0,
        0.01,
    )
    .unwrap();
    let last = s.last().unwrap();
    assert!((last.y - (0.1 + 0.3 * 2.0)).abs() < 1e-9);
    assert!((rprpr::model::fk::wrap_angle(last.phi - (0.2 + 2.0 * 2.0))).abs() < 1e-9);
}

#[test]
fn friction_only_dissipates() {
    let d = Design::default();
    let params = Params {
        friction: 2.0,
        ..free(9.81, 0.2)
    };
    let start = State {
        y: 0.3,
        phi: 0.7,
        y_dot: 1.0,
        phi_dot: 1.0,
    };
    let dynamics = Dynamics::new(d, params, Reference::default(), &start);
    let mut integrator = Integrator::new(dynamics.clone(), start);
    let mut previous = dynamics.energy(&start);
    for k in 1..=200 {
        integrator.advance_to(k as f64 * 0.01);
        let e = dynamics.energy(&integrator.state());
        assert!(e <= previous + 1e-9, "energy rose from {previous} to {e}");
        previous = e;
    }
    assert!(previous < dynamics.energy(&start) - 1e-3);
}

#[test]
fn pd_control_reaches_a_constant_reference_without_gravity() {
    let d = Design::default();
    let params = Params {
        gravity: 0.0,
        ..Params::default()
    };
    let start = State {
        y: 0.3,
        phi: 0.7,
        y_dot: 0.0,
        phi_dot: 0.0,
    };
    let (l1, l2) = (0.75, 0.3);
    let reference = Reference::new(vec![Keyframe { t: 0.0, l1, l2 }]).unwrap();
    let s = simulate(
        Dynamics::new(d, params, reference, &start),
        start,
        5.0,
        0.01,
    )
    .unwrap();
    let last = s.last().unwrap();
    assert!(
        (last.l1 - l1).abs() < 1e-6 && (last.l2 - l2).abs() < 1e-6,
        "{last:?}"
    );
    // It arrives in its own assembly mode continued to the new lengths.
    let (s1, s2) = ik::inverse(&d, start.y, start.phi);
    let mut tracker = rprpr::model::tracking::Tracker::new(d, s1, s2);
    let mode = assembly::nearest(tracker.solutions(), start.y, start.phi);
    tracker.move_to(l1, l2);
    let expected = tracker.solutions()[mode];
    assert!(
        (last.y - expected.y.re).abs() < 1e-5 && (last.phi - expected.phi.re).abs() < 1e-5,
        "{last:?} vs {expected:?}"
    );
    // Samples are every 10 ms.
    assert!(s.windows(2).all(|w| (w[1].t - w[0].t) <= 0.01 + 1e-12));
}

#[test]
fn singular_transition_preset_changes_assembly_mode_through_a_singularity() {
    let scene = preset("singular-transition").unwrap();
    let start = scene.start_state().unwrap();
    let samples = scene.simulate(start).unwrap();
    let last = samples.last().unwrap();
    let end = last.state();
    assert!(scene.mode_changed(&end).unwrap());
    // Back at the starting lengths, in another real solution.
    let [s1, s2] = scene.start_joints().unwrap();
    assert!((last.l1 - s1).abs() < 0.05 && (last.l2 - s2).abs() < 0.05);
    // The motion crossed det J = 0: the Jacobian's sign differs at start and end.
    let sign = |y: f64, phi: f64| ik::jacobian_det_numerator(&scene.design, y, phi).signum();
    assert_ne!(sign(start.y, start.phi), sign(last.y, last.phi));
    assert!(
        samples.iter().any(|s| s.l1 > 1.6),
        "the robot reached the curve (l1 = 1.61)"
    );
}

#[test]
fn the_same_reference_turning_before_the_curve_keeps_the_mode() {
    let mut scene = preset("singular-transition").unwrap();
    let k = scene.reference.keyframes().to_vec();
    let short = vec![k[0], Keyframe { l1: 1.5, ..k[1] }, k[2]];
    scene.reference = Reference::new(short).unwrap();
    let start = scene.start_state().unwrap();
    let samples = scene.simulate(start).unwrap();
    let last = samples.last().unwrap();
    let end = last.state();
    assert!(!scene.mode_changed(&end).unwrap());
}

#[test]
fn following_loop_u_under_pd_is_a_nonsingular_mode_change() {
    for (name, changed) in [("encircle-lambda-pi", true), ("beside-lambda-pi", false)] {
        let scene = preset(name).unwrap();
        let start = scene.start_state().unwrap();
        let samples = scene.simulate(start).unwrap();
        let last = samples.last().unwrap();
        assert_eq!(
            assembly::changed_between(&scene.design, (start.y, start.phi), (last.y, last.phi)),
            changed,
            "{name}"
        );
        // The robot never crossed a singularity on the way: det J keeps its sign.
        let sign0 = ik::jacobian_det_numerator(&scene.design, start.y, start.phi).signum();
        assert!(
            samples
                .iter()
                .all(|s| ik::jacobian_det_numerator(&scene.design, s.y, s.phi).signum() == sign0),
            "{name}"
        );
    }
}
