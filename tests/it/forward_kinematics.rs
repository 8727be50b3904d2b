//! Forward kinematics: residuals of the original equations everywhere, and especially where
//! naive formulas break (next to the singularity curve and the quadruple points).

use crate::common;

use common::worst_residual;
use proptest::prelude::*;
use rprpr::model::{Design, fk, ik, singular};
use std::f64::consts::PI;

fn design_strategy() -> impl Strategy<Value = Design> {
    (-1.5..1.5f64, -1.5..1.5f64, 0.05..1.5f64, 0.05..1.5f64)
        .prop_filter_map("a1 == a2", |(a1, a2, b1, b2)| {
            Design::new(a1, a2, b1, b2).ok()
        })
}

proptest! {
    #![proptest_config(common::cases(2000))]

    #[test]
    fn residuals_at_random_points(design in design_strategy(), l1 in 0.0..3.5f64, l2 in 0.0..3.5f64) {
        let worst = worst_residual(&design, l1, l2);
        prop_assert!(worst < 1e-9, "residual {worst:e}");
    }

    #[test]
    fn round_trip_ik_then_fk(design in design_strategy(), y in -2.0..2.0f64, phi in -PI..PI) {
        let (l1, l2) = ik::inverse(&design, y, phi);
        let r = fk::solve(&design, l1, l2);
        // The pose must be among the solutions (to the accuracy the conditioning allows).
        let best = r.solutions.iter()
            .map(|s| (s.y.re - y).abs().max(s.y.im.abs()) / design.scale()
                + (fk::wrap_angle(s.phi.re - phi)).abs() + s.phi.im.abs())
            .fold(f64::INFINITY, f64::min);
        let detj = ik::jacobian_det_numerator(&design, y, phi).abs();
        // Near det J = 0 the pose is a double solution and only half the digits are defined.
        let tolerance = if detj > 1e-3 { 1e-8 } else { 1e-4 };
        prop_assert!(best < tolerance, "pose ({y}, {phi}) not recovered: {best:e}");
    }

    #[test]
    fn structure_of_the_six_solutions(design in design_strategy(), l1 in 0.0..3.0f64, l2 in 0.0..3.0f64) {
        let r = fk::solve(&design, l1, l2);
        let real = r.solutions.iter().filter(|s| s.real).count();
        prop_assert!(r.real_count == 0 || r.real_count == 4);
        prop_assert_eq!(real, r.real_count as usize);
        for (k, s) in r.solutions.iter().enumerate() {
            prop_assert!(s.phi.re > -PI && s.phi.re <= PI);
            if s.real {
                prop_assert_eq!(s.y.im, 0.0);
                prop_assert_eq!(s.phi.im, 0.0);
                // Real solutions come first in the canonical order.
                prop_assert!(k < r.real_count as usize);
            }
            // (y, phi) and (-y, -phi) both solve the equations: the partner is in the set.
            let partner = r.solutions.iter().any(|o| {
                (o.y + s.y).norm() < 1e-9 * (1.0 + s.y.norm())
                    && (o.phi.im + s.phi.im).abs() < 1e-9 * (1.0 + s.phi.im.abs())
                    && fk::wrap_angle(o.phi.re + s.phi.re).abs() < 1e-9
            });
            prop_assert!(partner, "no partner for solution {k}");
        }
    }

    /// Within 1e-6 of the singularity curve (its points come from the task-space curve
    /// det J = 0 mapped by the inverse kinematics).
    #[test]
    fn residuals_next_to_the_singularity_curve(design in design_strategy(), pick in 0.0..1.0f64, angle in 0.0..(2.0 * PI), offset in -1e-6..1e-6f64) {
        let curves = singular::joint_space_curves(&design, 4000);
        let points: Vec<[f64; 2]> = curves.into_iter().flatten().collect();
        prop_assume!(!points.is_empty());
        let [l1, l2] = points[((pick * points.len() as f64) as usize).min(points.len() - 1)];
        let (l1, l2) = ((l1 + offset * angle.cos()).max(0.0), (l2 + offset * angle.sin()).max(0.0));
        let worst = worst_residual(&design, l1, l2);
        prop_assert!(worst < 1e-9, "residual {worst:e} at ({l1}, {l2})");
    }

    /// Within 1e-5 of lambda_0 and lambda_pi, where four solutions meet.
    #[test]
    fn residuals_next_to_the_quadruple_points(design in design_strategy(), angle in 0.0..(2.0 * PI), radius in 0.0..1e-5f64) {
        for q in [singular::lambda_0(&design), singular::lambda_pi(&design)] {
            let (l1, l2) = ((q.l1 + radius * angle.cos()).max(0.0), (q.l2 + radius * angle.sin()).max(0.0));
            let worst = worst_residual(&design, l1, l2);
            prop_assert!(worst < 1e-9, "residual {worst:e} near {:?}", q.kind);
        }
    }
}

#[test]
fn exactly_at_the_quadruple_points_four_solutions_meet() {
    let d = Design::default();
    for (q, phi0) in [(singular::lambda_0(&d), 0.0), (singular::lambda_pi(&d), PI)] {
        let r = fk::solve(&d, q.l1, q.l2);
        let meeting = r
            .solutions
            .iter()
            .filter(|s| {
                s.y.norm() < 1e-6
                    && fk::wrap_angle(s.phi.re - phi0).abs() < 1e-4
                    && s.phi.im.abs() < 1e-4
            })
            .count();
        assert_eq!(meeting, 4, "{:?}: {:?}", q.kind, r.solutions);
        assert!(worst_residual(&d, q.l1, q.l2) < 1e-9);
        // Angles are reported in (-pi, pi]: pi itself, never -pi.
        assert!(r.solutions.iter().all(|s| s.phi.re > -PI && s.phi.re <= PI));
    }
}

#[test]
fn paper_example_inside_r4_has_four_real_modes() {
    let d = Design::default();
    let r = fk::solve(&d, 0.9, 0.5);
    assert_eq!(r.real_count, 4);
    for s in r.solutions.iter().filter(|s| s.real) {
        let (l1, l2) = ik::inverse(&d, s.y.re, s.phi.re);
        assert!((l1 - 0.9).abs() < 1e-12 && (l2 - 0.5).abs() < 1e-12);
    }
    // Outside R4 nothing is real, but all six still solve the equations.
    let out = fk::solve(&d, 0.1, 1.5);
    assert_eq!(out.real_count, 0);
    assert!(out.solutions.iter().all(|s| !s.real));
    assert!(worst_residual(&d, 0.1, 1.5) < 1e-9);
}

#[test]
fn near_coincident_base_joints() {
    // a1 close to a2: the cubic's leading coefficient is tiny and one root is huge.
    for gap in [1e-2, 1e-4, 1e-6, 1e-8] {
        let d = Design::new(-0.2 + gap, -0.2, 0.6, 0.5).unwrap();
        for (l1, l2) in [(0.5, 0.5), (0.8, 0.3), (1.2, 1.0), (0.05, 0.9)] {
            let worst = worst_residual(&d, l1, l2);
            assert!(
                worst < 1e-9,
                "gap {gap}: residual {worst:e} at ({l1}, {l2})"
            );
        }
    }
}

#[test]
fn real_count_agrees_with_a_root_count() {
    // The discriminant test against counting roots of the cubic in [-1, 1] directly, on a
    // grid away from the curve.
    let d = Design::new(0.3, -0.5, 0.7, 0.4).unwrap();
    for i in 0..60 {
        for j in 0..60 {
            let (l1, l2) = (0.02 + i as f64 * 0.04, 0.02 + j as f64 * 0.04);
            let roots = rprpr::model::cubic::roots(d.elimination(l1, l2).cubic());
            let inside = roots
                .iter()
                .filter(|z| z.im.abs() < 1e-7 && z.re.abs() <= 1.0)
                .count();
            let count = singular::real_count(&d, l1, l2);
            if inside == 1 || roots.iter().any(|z| (z.re.abs() - 1.0).abs() < 1e-6) {
                continue; // on the curve itself: either answer is right
            }
            assert_eq!(
                count as usize,
                2 * inside,
                "at ({l1}, {l2}) roots {roots:?}"
            );
        }
    }
}
