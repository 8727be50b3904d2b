//! Singularities: the quadruple points of the paper's Fig. 7, their enclosability computed
//! (not assumed) and checked against the field, and the curves against the discriminant.

use crate::common;

use proptest::prelude::*;
use rprpr::model::{Design, ik, singular};

fn inside_on_circle(design: &Design, l1: f64, l2: f64, radius: f64) -> bool {
    (0..720).all(|k| {
        let a = std::f64::consts::TAU * k as f64 / 720.0;
        singular::real_count(design, l1 + radius * a.cos(), l2 + radius * a.sin()) == 4
    })
}

#[test]
fn fig7a_a1_greater_than_a2_lambda_pi_enclosable() {
    let d = Design::new(0.4, -0.2, 0.6, 0.5).unwrap();
    let (l0, lpi) = (singular::lambda_0(&d), singular::lambda_pi(&d));
    assert!((l0.l1 - 0.2).abs() < 1e-15 && (l0.l2 - 0.3).abs() < 1e-15);
    assert!((lpi.l1 - 1.0).abs() < 1e-15 && (lpi.l2 - 0.7).abs() < 1e-15);
    assert!(lpi.enclosable && !l0.enclosable);
    assert!(inside_on_circle(&d, lpi.l1, lpi.l2, 0.01));
    assert!(!inside_on_circle(&d, l0.l1, l0.l2, 0.001));
}

#[test]
fn fig7b_a1_less_than_a2_lambda_0_enclosable() {
    let d = Design::new(-1.0, -0.2, 0.6, 0.5).unwrap();
    let (l0, lpi) = (singular::lambda_0(&d), singular::lambda_pi(&d));
    assert!((l0.l1 - 1.6).abs() < 1e-15 && (l0.l2 - 0.3).abs() < 1e-15);
    assert!((lpi.l1 - 0.4).abs() < 1e-15 && (lpi.l2 - 0.7).abs() < 1e-15);
    assert!(l0.enclosable && !lpi.enclosable);
    assert!(inside_on_circle(&d, l0.l1, l0.l2, 0.01));
    assert!(!inside_on_circle(&d, lpi.l1, lpi.l2, 0.001));
}

#[test]
fn fig7d_a1_near_a2_neither_enclosable() {
    let d = Design::new(-0.19, -0.2, 0.6, 0.5).unwrap();
    for q in [singular::lambda_0(&d), singular::lambda_pi(&d)] {
        assert!(!q.enclosable, "{q:?}");
        assert!(!inside_on_circle(&d, q.l1, q.l2, 0.002), "{q:?}");
    }
}

#[test]
fn a1_greater_than_a2_is_not_sufficient() {
    // The paper's rule of thumb fails here: a1 > a2, yet lambda_pi lies on the curve,
    // because 4 b1 b2 (a1 - a2)(b1 + b2) < (a1 b1 + a2 b2)^2.
    let d = Design::new(1.0, 0.8, 0.6, 0.5).unwrap();
    let lpi = singular::lambda_pi(&d);
    assert!(!lpi.enclosable);
    assert!(!singular::lambda_0(&d).enclosable);
    assert!(!inside_on_circle(&d, lpi.l1, lpi.l2, 0.001));
}

proptest! {
    #![proptest_config(common::cases(300))]

    /// The closed-form criterion agrees with what the field shows around the point.
    #[test]
    fn enclosable_matches_the_field(a1 in -1.5..1.5f64, a2 in -1.5..1.5f64, b1 in 0.1..1.5f64, b2 in 0.1..1.5f64) {
        let d = Design::new(a1, a2, b1, b2).unwrap();
        for q in [singular::lambda_0(&d), singular::lambda_pi(&d)] {
            // Skip designs on the edge of enclosability, and points too close to l = 0.
            prop_assume!(q.margin.abs() > 0.02 && q.l1 > 0.01 && q.l2 > 0.01);
            // The discriminant is reliable a little away from the point, so look at circles of
            // a few sizes: inside R4 some small circle fits; on the curve none does.
            let size = q.l1.min(q.l2).min(1.0);
            let fits: Vec<bool> = [3e-2, 1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5]
                .iter()
                .map(|f| inside_on_circle(&d, q.l1, q.l2, f * size))
                .collect();
            if q.enclosable {
                prop_assert!(fits.contains(&true), "{:?} margin {}: no circle fits", q.kind, q.margin);
            } else {
                prop_assert!(!fits.contains(&true), "{:?} margin {}: a circle fits {fits:?}", q.kind, q.margin);
            }
        }
        // Never both (the sign of Q decides which one can be).
        prop_assert!(!(singular::lambda_0(&d).enclosable && singular::lambda_pi(&d).enclosable));
    }

    /// Points of the joint-space curve are double roots: the discriminant vanishes there
    /// relative to its size, and the real count differs on its two sides.
    #[test]
    fn joint_curve_is_where_the_count_changes(a1 in -1.0..1.0f64, a2 in -1.0..1.0f64, b1 in 0.2..1.0f64, b2 in 0.2..1.0f64, pick in 0.0..1.0f64) {
        let d = Design::new(a1, a2, b1, b2).unwrap();
        let points: Vec<[f64; 2]> = singular::joint_space_curves(&d, 2000).into_iter().flatten().collect();
        prop_assume!(!points.is_empty());
        let [l1, l2] = points[((pick * points.len() as f64) as usize).min(points.len() - 1)];
        prop_assume!(l1 > 0.05 && l2 > 0.05);
        let c = d.elimination(l1, l2).cubic();
        let size: f64 = c.iter().map(|v| v.abs()).sum::<f64>().powi(4);
        prop_assert!(singular::discriminant(c).abs() < 1e-9 * size);
        // Away from the quadruple points the count changes across the curve.
        let near_lambda = [singular::lambda_0(&d), singular::lambda_pi(&d)]
            .iter().any(|q| (q.l1 - l1).hypot(q.l2 - l2) < 0.05);
        prop_assume!(!near_lambda);
        let h = 1e-4;
        let counts: Vec<u8> = (0..16).map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 16.0;
            singular::real_count(&d, l1 + h * a.cos(), l2 + h * a.sin())
        }).collect();
        prop_assert!(counts.contains(&0) && counts.contains(&4), "{counts:?} at ({l1}, {l2})");
    }

    /// The task-space curves are where det J vanishes.
    #[test]
    fn task_curves_have_zero_jacobian(a1 in -1.0..1.0f64, a2 in -1.0..1.0f64, b1 in 0.2..1.0f64, b2 in 0.2..1.0f64) {
        let d = Design::new(a1, a2, b1, b2).unwrap();
        for curve in singular::task_space_curves(&d, 500) {
            for [phi, y] in curve {
                let n = ik::jacobian_det_numerator(&d, y, phi);
                prop_assert!(n.abs() < 1e-12 * (1.0 + y * y) * (b1 + b2) * d.scale(), "{n} at ({phi}, {y})");
            }
        }
    }
}
