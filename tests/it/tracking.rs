//! Tracking the six solutions along joint-space paths: the permutations of the paper's Fig. 6
//! loops, independence from how coarsely a loop is given, and continuity along the way.

use crate::common;

use common::polygon;
use rprpr::model::{Design, fk, ik, singular, tracking::Tracker};
use std::f64::consts::{FRAC_PI_2, PI};

/// Closed 8-vertex loops from the same start point (1.0, 0.45): u around lambda_pi, v beside it.
fn loop_u() -> Vec<[f64; 2]> {
    polygon(1.0, 0.7, 0.25, 8, -FRAC_PI_2)
}
fn loop_v() -> Vec<[f64; 2]> {
    polygon(1.0, 0.3, 0.15, 8, FRAC_PI_2)
}

fn all_inside_r4(design: &Design, vertices: &[[f64; 2]], samples_per_edge: usize) -> bool {
    (0..vertices.len()).all(|i| {
        let (a, b) = (vertices[i], vertices[(i + 1) % vertices.len()]);
        (0..samples_per_edge).all(|k| {
            let t = k as f64 / samples_per_edge as f64;
            singular::real_count(design, a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t) == 4
        })
    })
}

#[test]
fn loop_u_around_lambda_pi_swaps_the_two_real_modes_near_pi() {
    let d = Design::default();
    let u = loop_u();
    assert!((u[0][0] - 1.0).abs() < 1e-12 && (u[0][1] - 0.45).abs() < 1e-12);
    assert!(
        all_inside_r4(&d, &u, 200),
        "the loop must stay inside R4 (a nonsingular transition)"
    );
    let r = Tracker::around_loop(d, &u).unwrap();
    assert!(r.changed);
    assert_eq!(r.forced_steps, 0);
    // The real modes that move are exactly the two whose angle is nearest pi.
    let real: Vec<usize> = (0..6).filter(|&i| r.start[i].real).collect();
    assert_eq!(real.len(), 4);
    let mut by_distance_to_pi = real.clone();
    by_distance_to_pi.sort_by(|&a, &b| {
        let da = (PI - r.start[a].phi.re.abs()).abs();
        let db = (PI - r.start[b].phi.re.abs()).abs();
        da.total_cmp(&db)
    });
    let (m, n) = (by_distance_to_pi[0], by_distance_to_pi[1]);
    assert_eq!(r.permutation[m], n);
    assert_eq!(r.permutation[n], m);
    for &i in &by_distance_to_pi[2..] {
        assert_eq!(r.permutation[i], i, "real mode {i} must return to itself");
    }
    // The end set equals the start set permuted.
    for i in 0..6 {
        let (a, b) = (r.end[i], r.start[r.permutation[i]]);
        assert!((a.y - b.y).norm() < 1e-9 && (a.phi - b.phi).norm() < 1e-9);
    }
}

#[test]
fn loop_v_beside_lambda_pi_changes_nothing() {
    let d = Design::default();
    let v = loop_v();
    assert!(all_inside_r4(&d, &v, 200));
    let r = Tracker::around_loop(d, &v).unwrap();
    assert!(!r.changed);
    assert_eq!(r.permutation, [0, 1, 2, 3, 4, 5]);
}

#[test]
fn coarse_and_fine_loops_agree() {
    let d = Design::default();
    for (coarse, radius, centre) in [(loop_u(), 0.25, (1.0, 0.7)), (loop_v(), 0.15, (1.0, 0.3))] {
        let start = if centre.1 > 0.5 {
            -FRAC_PI_2
        } else {
            FRAC_PI_2
        };
        let fine = polygon(centre.0, centre.1, radius, 10_000, start);
        let a = Tracker::around_loop(d, &coarse).unwrap();
        let b = Tracker::around_loop(d, &fine).unwrap();
        assert_eq!(a.permutation, b.permutation);
    }
}

#[test]
fn loop_around_lambda_0_swaps_modes_near_zero_for_fig7b() {
    let d = Design::new(-1.0, -0.2, 0.6, 0.5).unwrap();
    let l0 = singular::lambda_0(&d);
    let loop_ = polygon(l0.l1, l0.l2, 0.15, 8, FRAC_PI_2);
    assert!(all_inside_r4(&d, &loop_, 200));
    let r = Tracker::around_loop(d, &loop_).unwrap();
    assert!(r.changed);
    let moved: Vec<usize> = (0..6)
        .filter(|&i| r.permutation[i] != i && r.start[i].real)
        .collect();
    assert_eq!(moved.len(), 2);
    for &i in &moved {
        assert!(
            r.start[i].phi.re.abs() < FRAC_PI_2,
            "the modes that swap are near phi = 0"
        );
    }
}

#[test]
fn tracked_solutions_stay_solutions_and_move_continuously() {
    let d = Design::default();
    let mut t = Tracker::new(d, 1.0, 0.45);
    let mut previous = *t.solutions();
    for [l1, l2] in polygon(1.0, 0.7, 0.25, 64, -FRAC_PI_2) {
        t.move_to(l1, l2);
        for (i, s) in t.solutions().iter().enumerate() {
            let [r1, r2] = ik::relative_residuals(&d, l1, l2, s.y, s.phi);
            assert!(r1.max(r2) < 1e-9);
            // Consecutive points are 0.025 apart: no solution may jump far.
            let jump = (s.y - previous[i].y).norm() + (s.cos_phi - previous[i].cos_phi).norm();
            assert!(jump < 0.2, "solution {i} jumped by {jump}");
        }
        previous = *t.solutions();
    }
}

#[test]
fn crossing_the_curve_turns_a_real_mode_complex() {
    // Fig. 5: from inside R4 straight down across the curve.
    let d = Design::default();
    let mut t = Tracker::new(d, 0.8, 0.6);
    let selected = 0;
    assert!(t.solutions()[selected].real);
    t.move_to(0.8, 0.02);
    assert_eq!(fk::solve(&d, 0.8, 0.02).real_count, 0);
    assert!(t.solutions().iter().all(|s| !s.real));
    // The segment passes through the fold, where two solutions coincide: the tracker says so.
    assert!(t.forced_steps() > 0);
    // Back inside along the same segment the tracked set is the starting set again (as a set:
    // at the fold either continuation is as valid as the other).
    let before = fk::solve(&d, 0.8, 0.6).solutions;
    t.move_to(0.8, 0.6);
    let mut matched = [false; 6];
    for a in t.solutions() {
        let j = (0..6)
            .find(|&j| {
                !matched[j]
                    && (a.y - before[j].y).norm() < 1e-9
                    && (a.cos_phi - before[j].cos_phi).norm() < 1e-9
            })
            .expect("every tracked solution is one of the starting solutions");
        matched[j] = true;
    }
}

#[test]
fn ten_thousand_vertex_loop_takes_one_step_per_vertex() {
    let d = Design::default();
    let fine = polygon(1.0, 0.7, 0.25, 10_000, -FRAC_PI_2);
    let r = Tracker::around_loop(d, &fine).unwrap();
    assert_eq!(r.steps, 10_000);
    assert!(r.changed);
}
