//! The six solutions next to a quadruple point, where the discriminant is below rounding: the
//! cubic's pairs polished, and when they do not surely give the six, competing starts.

use super::order::in_canonical_order;
use super::pairs::pair_member;
use super::{ForwardKinematics, PLACEHOLDER, Solution, with_partner};
use crate::model::algebraic;
use crate::model::cubic;
use crate::model::design::{Design, Elimination};
use crate::model::quadruple;
use num_complex::Complex64;

/// Polishes the complex start `x` and returns it with its partner `(-y, c, -s)`: the system
/// is invariant under `(y, s) -> (-y, -s)`, so the partner needs no polish of its own.
///
/// In complex arithmetic even for a start of [`algebraic::imaginary_parts`]' shape (which it
/// keeps exactly): the starts from the cubic are at rounding level already, so the polish is
/// one residual, and telling the shapes apart costs more than the real arithmetic saves.
fn polished_pair(d: &Design, l1: f64, l2: f64, x: [Complex64; 3]) -> [Solution; 2] {
    let [y, c, s] = algebraic::polish(d, l1, l2, x);
    with_partner(Solution::from_algebraic(y, c, s, false))
}

/// [`polished_pair`] for a real solution, polished in real arithmetic.
fn real_polished_pair(d: &Design, l1: f64, l2: f64, x: [f64; 3]) -> [Solution; 2] {
    let [y, c, s] = algebraic::polish(d, l1, l2, x);
    let real = |v: f64| Complex64::new(v, 0.0);
    with_partner(Solution::from_algebraic(real(y), real(c), real(s), true))
}

/// The six solutions next to a quadruple point.
///
/// The three root pairs of the cubic are polished first. Most often (for 99.5 % of
/// `fk_stress`'s points within `1e-5` of a quadruple point) they reach rounding level and
/// their six solutions lie clearly apart ([`SURELY_APART`], a thousand times the distance at
/// which the competition below merges duplicates): they are then the six. Otherwise two sets of
/// starting points compete ([`competing_pairs`]). The pairs closest to the real axis are the
/// real ones, as many as the discriminant test says.
pub(super) fn solve_near_quadruple(
    design: &Design,
    l1: f64,
    l2: f64,
    e: &Elimination,
    near: &quadruple::Neighbourhood,
    roots: &[Complex64; 3],
    real_count: u8,
) -> ForwardKinematics {
    let inv_scale = 1.0 / design.scale();
    let from_roots =
        roots.map(|psi| algebraic::polish_complex(design, l1, l2, pair_member(e, psi)).0);
    let residuals = from_roots.map(|x| algebraic::relative_residual(design, l1, l2, x));
    let chosen = if surely_the_six(&from_roots, &residuals, inv_scale) {
        from_roots
    } else {
        competing_pairs(design, l1, l2, e, near, roots, from_roots, residuals)
    };
    // How far from real a pair is, relative to its own (small) size.
    let imaginary = |x: &[Complex64; 3]| {
        (x[0].im.abs() * inv_scale + x[2].im.abs())
            / (x[0].norm() * inv_scale + x[2].norm()).max(f64::MIN_POSITIVE)
    };
    let mut chosen = chosen.map(|x| (x, imaginary(&x)));
    chosen.sort_by(|a, b| a.1.total_cmp(&b.1));
    // This close to the point the discriminant is below rounding (it vanishes to second
    // order there), so the solutions themselves say which are real when they clearly can.
    let clearly_real = chosen.iter().filter(|x| x.1 < 1e-6).count().min(2);
    let real_pairs = if clearly_real == 1 {
        real_count as usize / 2
    } else {
        clearly_real
    };
    let real_count = 2 * real_pairs as u8;
    let mut solutions = [PLACEHOLDER; 6];
    for (k, (x, _)) in chosen.iter().enumerate() {
        [solutions[2 * k], solutions[2 * k + 1]] = if k < real_pairs {
            real_polished_pair(design, l1, l2, x.map(|z| z.re))
        } else {
            polished_pair(design, l1, l2, *x)
        };
    }
    let real = [0, 1, 2].map(|k| k < real_pairs);
    in_canonical_order(l1, l2, &solutions, real, real_count)
}

/// Distances below this (relative: `y` in units of the design's size) make
/// [`solve_near_quadruple`] merge two polished candidates as one solution.
const DUPLICATE: f64 = 1e-9;

/// Solutions at least this far apart (the units of [`DUPLICATE`]) are surely distinct.
const SURELY_APART: f64 = 1e3 * DUPLICATE;

/// A relative residual at rounding level, as [`algebraic::polish`] reaches it.
const ROUNDING_LEVEL: f64 = 1e-15;

/// The distance between two algebraic points, with `y` in units of the design's size.
#[inline]
pub(super) fn algebraic_distance(a: &[Complex64; 3], b: &[Complex64; 3], inv_scale: f64) -> f64 {
    algebraic::distance_sqr(a, b, inv_scale).sqrt()
}

/// Whether three polished pairs (with their relative `residuals`) are surely the six
/// solutions: all at rounding level, and their six solutions [`SURELY_APART`].
fn surely_the_six(pairs: &[[Complex64; 3]; 3], residuals: &[f64; 3], inv_scale: f64) -> bool {
    let apart = |a: &[Complex64; 3], b: &[Complex64; 3]| {
        algebraic_distance(a, b, inv_scale) >= SURELY_APART
    };
    residuals.iter().all(|&r| r < ROUNDING_LEVEL)
        && (0..3).all(|i| {
            apart(&pairs[i], &algebraic::partner(&pairs[i]))
                && (i + 1..3).all(|j| {
                    apart(&pairs[i], &pairs[j]) && apart(&algebraic::partner(&pairs[i]), &pairs[j])
                })
        })
}

/// [`solve_near_quadruple`]'s three pairs when the cubic's alone do not surely give them: the
/// cubic's three (`from_roots`, from its `roots`, with their relative `residuals`), the two
/// pairs of the local closed form of [`quadruple`] (exact to leading order when the cubic's third
/// root is far from `+-1`, poor when it is not) and, when the cubic gave two real roots whose
/// pairs did not reach rounding level, the complex pair those may really be
/// ([`cubic::split_real_pair`]) compete; the three best distinct pairs win.
///
/// The split pair matters where the two roots are a complex pair closer to each other than
/// rounding resolves: the discriminant is below rounding there too, so nothing else tells the
/// pair from two real roots, and Newton's method from real starts cannot leave the real axis
/// (it stalls at the real minimum of the residual, far above rounding level).
#[allow(clippy::too_many_arguments)]
fn competing_pairs(
    design: &Design,
    l1: f64,
    l2: f64,
    e: &Elimination,
    near: &quadruple::Neighbourhood,
    roots: &[Complex64; 3],
    from_roots: [[Complex64; 3]; 3],
    residuals: [f64; 3],
) -> [[Complex64; 3]; 3] {
    let polish = |x| algebraic::polish_complex(design, l1, l2, x).0;
    let local = quadruple::local_solutions(near, design);
    let local = [local[0], local[2]].map(polish);
    // Only where Newton's method stalled from those real starts: where it reached rounding
    // level they are solutions, which a split pair (a near-real approximation of them, at the
    // same residual) must not displace.
    let stalled = residuals[1].max(residuals[2]) >= ROUNDING_LEVEL;
    let split = (stalled && roots[1].im == 0.0 && roots[2].im == 0.0).then(|| {
        let (z, z_conj) = cubic::split_real_pair(e.cubic(), roots[0].re, roots[1].re, roots[2].re);
        [z, z_conj].map(|psi| polish(pair_member(e, psi)))
    });
    let mut polished = vec![
        from_roots[0],
        from_roots[1],
        from_roots[2],
        local[0],
        local[1],
    ];
    polished.extend(split.iter().flatten());
    // By residual, best first (each computed once, not at every comparison of the sort).
    let mut ranked: Vec<(f64, [Complex64; 3])> = polished
        .iter()
        .enumerate()
        .map(|(k, &x)| {
            let residual = residuals
                .get(k)
                .copied()
                .unwrap_or_else(|| algebraic::relative_residual(design, l1, l2, x));
            (residual, x)
        })
        .collect();
    ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
    let candidates: Vec<[Complex64; 3]> = ranked.into_iter().map(|(_, x)| x).collect();
    let inv_scale = 1.0 / design.scale();
    let mut chosen: Vec<[Complex64; 3]> = Vec::with_capacity(3);
    for x in &candidates {
        let duplicate = chosen.iter().any(|c| {
            algebraic_distance(c, x, inv_scale) < DUPLICATE
                || algebraic_distance(&algebraic::partner(c), x, inv_scale) < DUPLICATE
        });
        if !duplicate && chosen.len() < 3 {
            chosen.push(*x);
        }
    }
    // Should rounding have merged two candidates, fall back to the best ones in order.
    for x in &candidates[..3] {
        if chosen.len() < 3 {
            chosen.push(*x);
        }
    }
    [chosen[0], chosen[1], chosen[2]]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::fk::solve;
    use crate::model::singular;

    /// Near both quadruple points of two designs, at distances from `1e-5` down to `1e-15` of
    /// the design's size: where the cubic's pairs are taken alone, every one of the six
    /// solutions is a solution the full competition of [`competing_pairs`] finds too (to the
    /// conditioning there); both ways are taken; and every solution solves the equations to
    /// rounding level.
    #[test]
    fn near_a_quadruple_point_the_cubic_pairs_alone_are_the_competitions_winners() {
        let (mut alone, mut competed) = (0, 0);
        for d in [Design::default(), Design::new(0.3, -0.5, 0.7, 0.4).unwrap()] {
            for q in [singular::lambda_0(&d), singular::lambda_pi(&d)] {
                for k in 0..400 {
                    let r = d.scale() * 10_f64.powf(-5.0 - 10.0 * f64::from(k) / 400.0);
                    let a = 2.399_963 * f64::from(k);
                    let (l1, l2) = (q.l1 + r * a.cos(), q.l2 + r * a.sin());
                    let Some(near) = quadruple::neighbourhood(&d, l1, l2) else {
                        continue;
                    };
                    let e = d.elimination(l1, l2);
                    let roots = cubic::roots(e.cubic());
                    let from_roots = roots
                        .map(|psi| algebraic::polish_complex(&d, l1, l2, pair_member(&e, psi)).0);
                    let residuals = from_roots.map(|x| algebraic::relative_residual(&d, l1, l2, x));
                    let full =
                        competing_pairs(&d, l1, l2, &e, &near, &roots, from_roots, residuals);
                    let got = solve(&d, l1, l2);
                    for x in &got.solutions {
                        let [a, b] = crate::model::ik::relative_residuals(&d, l1, l2, x.y, x.phi);
                        assert!(a.max(b) < 1e-13, "{l1} {l2}: residual {a:e} {b:e}");
                    }
                    if !surely_the_six(&from_roots, &residuals, 1.0 / d.scale()) {
                        competed += 1;
                        continue;
                    }
                    alone += 1;
                    for x in &got.solutions {
                        let nearest = full
                            .iter()
                            .flat_map(|p| [*p, algebraic::partner(p)])
                            .map(|p| algebraic_distance(&x.algebraic(), &p, 1.0 / d.scale()))
                            .fold(f64::INFINITY, f64::min);
                        assert!(nearest < 1e-7, "{l1} {l2}: {nearest:e} from {full:?}");
                    }
                }
            }
        }
        assert!(
            alone > 100 && competed > 10,
            "{alone} alone, {competed} competed"
        );
    }

    /// A design with `a1 + b1` nearly zero, so that its lambda_pi sits at `l1 = 4.6e-5`, and a
    /// joint point 3e-6 from it: the cubic's two roots near `-1` are a complex pair
    /// `-0.99999460377767275 +- 1.8073409e-8 j` (60-digit arithmetic; the discriminant is
    /// `-7.3e-18` there, and `+9.1e-18` in doubles), which the cubic's solver returns as two
    /// real roots. Newton's method from those real starts stalls at a relative residual of
    /// `7e-12` (the real minimum of the residual); the split pair must win instead: no real
    /// solution, and all six solutions at rounding level.
    #[test]
    fn near_lambda_pi_two_real_roots_that_are_a_complex_pair_give_no_real_solution() {
        let d = Design::new(
            -0.5421204147076253,
            -0.5890346521472837,
            0.542074579757437,
            0.37863001672459784,
        )
        .unwrap();
        let (l1, l2) = (4.867549245189909e-5, 0.9676673534331559);
        assert!(quadruple::neighbourhood(&d, l1, l2).is_some());
        let got = solve(&d, l1, l2);
        assert_eq!(got.real_count, 0);
        for x in &got.solutions {
            assert!(!x.real);
            let [a, b] = crate::model::ik::relative_residuals(&d, l1, l2, x.y, x.phi);
            assert!(a.max(b) < 1e-14, "residual {a:e} {b:e} at {x:?}");
        }
        let exact = Complex64::new(-0.999_994_603_777_672_8, 1.807_340_9e-8);
        let near = |z: Complex64| (z - exact).norm().min((z - exact.conj()).norm());
        let close = got
            .solutions
            .iter()
            .filter(|x| near(x.cos_phi) < 1e-12)
            .count();
        assert_eq!(close, 4, "{:?}", got.solutions);
    }
}
