//! A root's pair member: the point `(y, c, s)` that a root `psi = cos phi` of the cubic gives,
//! from whichever square root (`1 - psi^2` or `P + Q psi`) has lost fewer digits; in real
//! arithmetic for a real solution and for the imaginary shape `(j eta, c, j sigma)`.

use crate::model::design::Elimination;
use num_complex::Complex64;

/// Principal square root without the polar form (which costs a `hypot`, an `atan2` and a
/// `sin_cos`): `sqrt(a + jb) = r + j b/(2r)` with `r = sqrt((|z| + a)/2)` for `a >= 0`, and the
/// mirrored formula otherwise, so nothing cancels.
#[inline]
pub fn complex_sqrt(z: Complex64) -> Complex64 {
    let (a, b) = (z.re, z.im);
    if b == 0.0 {
        return if a >= 0.0 {
            Complex64::new(a.sqrt(), b)
        } else {
            Complex64::new(0.0, (-a).sqrt().copysign(b))
        };
    }
    let modulus = (a * a + b * b).sqrt();
    let r = (0.5 * (modulus + a.abs())).sqrt();
    if a >= 0.0 {
        Complex64::new(r, b / (2.0 * r))
    } else {
        Complex64::new(b.abs() / (2.0 * r), r.copysign(b))
    }
}

/// One member `(y, c, s)` of the solution pair belonging to the root `psi`.
///
/// `y s = R + S psi` ties the two square roots together, so only one is taken: that of
/// `1 - psi^2` or `P + Q psi`, whichever has lost fewer digits to cancellation.
pub(super) fn pair_member(e: &Elimination, psi: Complex64) -> [Complex64; 3] {
    debug_assert!(psi.is_finite());
    let w = 1.0 - psi * psi;
    let t = e.p + psi * e.q;
    let u = e.r + psi * e.s;
    let (y, s) = if sqrt_of_w_first(e, psi.norm_sqr(), w.norm_sqr(), t.norm_sqr()) {
        let s = complex_sqrt(w);
        let y = if s.norm_sqr() > 0.0 {
            u / s
        } else {
            complex_sqrt(t)
        };
        (y, s)
    } else {
        let y = complex_sqrt(t);
        let s = if y.norm_sqr() > 0.0 {
            u / y
        } else {
            complex_sqrt(w)
        };
        (y, s)
    };
    [y, psi, s]
}

/// [`pair_member`] for a root `psi` in `[-1, 1]` that gives a real solution, in real arithmetic.
pub(super) fn real_pair_member(e: &Elimination, psi: f64) -> [f64; 3] {
    // Both are >= 0 for a real solution; clip rounding so the square roots stay real.
    let w = (1.0 - psi * psi).max(0.0);
    let t = (e.p + psi * e.q).max(0.0);
    let u = e.r + psi * e.s;
    let (y, s) = if sqrt_of_w_first(e, psi * psi, w * w, t * t) {
        let s = w.sqrt();
        (if s > 0.0 { u / s } else { t.sqrt() }, s)
    } else {
        let y = t.sqrt();
        (y, if y > 0.0 { u / y } else { w.sqrt() })
    };
    [y, psi, s]
}

/// [`pair_member`] for a real root `psi` beyond `[-1, 1]` whose pair has
/// [`crate::model::algebraic::imaginary_parts`]' shape `(j eta, c, j sigma)`, in real arithmetic: its
/// coordinates `(eta, psi, sigma)`, or `None` unless `P + Q psi < 0`, which makes the shape
/// exact. (`1 - psi^2 = -sigma^2` is negative beyond `[-1, 1]`, and `P + Q psi = y^2 = -eta^2`
/// is negative unless rounding has reached it, next to `y = 0`.) Of the pair, the member with
/// the positive square root is taken, and `y s = -eta sigma = R + S psi` gives the other.
#[inline(always)]
pub(super) fn imaginary_pair_member(e: &Elimination, psi: Complex64) -> Option<[f64; 3]> {
    if !has_imaginary_shape(e.p, e.q, psi) {
        return None;
    }
    let psi = psi.re;
    let t = e.p + psi * e.q;
    let w = 1.0 - psi * psi;
    let u = e.r + psi * e.s;
    Some(if sqrt_of_w_first(e, psi * psi, w * w, t * t) {
        let sigma = (-w).sqrt();
        [-u / sigma, psi, sigma]
    } else {
        let eta = (-t).sqrt();
        [eta, psi, -u / eta]
    })
}

/// Whether the root `psi` of a cubic with elimination constants `p, q` gives a pair of
/// [`imaginary_pair_member`]'s shape: `psi` real, beyond `[-1, 1]`, and `p + q psi < 0`.
#[inline(always)]
pub(in crate::model) fn has_imaginary_shape(p: f64, q: f64, psi: Complex64) -> bool {
    psi.im == 0.0 && psi.re.abs() > 1.0 && p + psi.re * q < 0.0
}

/// Whether `1 - psi^2` (squared modulus `w2`) has lost fewer digits than `P + Q psi` (`t2`):
/// `|w| / (1 + |psi|^2)` against `|t| / (|P| + |Q psi|)`, squared to avoid roots.
#[inline]
fn sqrt_of_w_first(e: &Elimination, psi2: f64, w2: f64, t2: f64) -> bool {
    let size_w = 1.0 + psi2;
    let size_t = e.p.abs() + e.q.abs() * psi2.sqrt();
    w2 * size_t * size_t >= t2 * size_w * size_w
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::algebraic;
    use crate::model::fk::{Solution, angle_of, check_lengths, near::algebraic_distance, solve};
    use crate::model::{Design, cubic, quadruple};

    /// Random designs and joint points: every pair that comes from a real root of the cubic
    /// beyond `[-1, 1]` (and not from a quadruple point's path) has exactly the shape
    /// `(j eta, c, j sigma)`, its angle is bit for bit [`angle_of`]'s, it solves the equations
    /// (paper eqs. 2-3) to rounding level, and it is the pair the complex path finds, to
    /// rounding. Pairs of that shape turn up at most points.
    #[test]
    fn real_roots_beyond_the_interval_give_pairs_of_imaginary_shape() {
        let mut rng = crate::model::ulp_check::XorShift(0x1234_5678_9abc_def1);
        let mut next = move || (rng.next_bits() >> 11) as f64 / (1u64 << 53) as f64;
        let (mut shaped, mut points) = (0, 0);
        while points < 20_000 {
            let Ok(d) = Design::new(
                3.0 * next() - 1.5,
                3.0 * next() - 1.5,
                0.05 + 1.45 * next(),
                0.05 + 1.45 * next(),
            ) else {
                continue;
            };
            let (l1, l2) = (3.5 * next(), 3.5 * next());
            if check_lengths(&d, l1, l2).is_err() || quadruple::neighbourhood(&d, l1, l2).is_some()
            {
                continue;
            }
            points += 1;
            let e = d.elimination(l1, l2);
            let got = solve(&d, l1, l2);
            for psi in cubic::roots(e.cubic()) {
                if imaginary_pair_member(&e, psi).is_none() {
                    continue;
                }
                // The complex path's pair from the same root.
                let complex = algebraic::polish(&d, l1, l2, pair_member(&e, psi));
                let found: Vec<&Solution> = got
                    .solutions
                    .iter()
                    .filter(|x| x.cos_phi == Complex64::new(psi.re, 0.0))
                    .collect();
                if found.len() != 2 {
                    // (The root was clamped into a real solution's, or polished away.)
                    continue;
                }
                shaped += 1;
                for x in found {
                    let shape = algebraic::imaginary_parts(&x.algebraic());
                    assert!(shape.is_some(), "{d:?} {l1} {l2}: {x:?}");
                    assert!(!x.real);
                    let want = angle_of(x.cos_phi, x.sin_phi);
                    assert_eq!(
                        (x.phi.re.to_bits(), x.phi.im.to_bits()),
                        (want.re.to_bits(), want.im.to_bits()),
                        "{x:?}"
                    );
                    let [a, b] = crate::model::ik::relative_residuals(&d, l1, l2, x.y, x.phi);
                    assert!(a.max(b) < 1e-13, "{d:?} {l1} {l2}: residual {a:e} {b:e}");
                    let scale = 1.0 / d.scale();
                    let nearest = [complex, algebraic::partner(&complex)]
                        .map(|p| algebraic_distance(&x.algebraic(), &p, scale))
                        .into_iter()
                        .fold(f64::INFINITY, f64::min);
                    assert!(nearest < 1e-10, "{d:?} {l1} {l2}: {nearest:e}");
                }
            }
        }
        assert!(shaped > 10_000, "{shaped} pairs of imaginary shape");
    }
}
