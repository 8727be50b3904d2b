//! Forward kinematics next to a quadruple point, where four solutions meet and the cubic in
//! `cos phi` cannot separate them.
//!
//! Within a small distance of `lambda_0` (`y = 0, phi = 0`), write `sigma = 1 - cos phi`,
//! which is `s^2/2` to leading order. Paper eqs. 2-3 become
//! `y^2 + 2 b1 y s + 2 a1 b1 sigma + delta1 = 0` and `y^2 - 2 b2 y s - 2 a2 b2 sigma + delta2 = 0`
//! with the small constants `delta1 = (a1 - b1)^2 - l1^2`, `delta2 = (a2 + b2)^2 - l2^2`,
//! computed as products so that they keep all their digits. Near `lambda_pi` the same holds
//! with `sigma = 1 + cos phi`, `delta1 = (a1 + b1)^2 - l1^2`, `delta2 = (a2 - b2)^2 - l2^2`
//! and the signs of `a1, a2` flipped. The leading-order system is two quadratic forms in
//! `(y, s)`: with `y = k s` it reduces to a quadratic in `k`, giving the four solutions in
//! closed form with relative accuracy `O(delta)`; Newton's method on the full equations then
//! finishes them.

use super::design::Design;
use num_complex::Complex64;

/// Which quadruple point, and the small constants of the local system.
#[derive(Debug, Clone, Copy)]
pub struct Neighbourhood {
    /// `+1` next to lambda_0 (`cos phi ~ 1`), `-1` next to lambda_pi.
    pub sign: f64,
    delta1: f64,
    delta2: f64,
    alpha1: f64,
    alpha2: f64,
}

/// `u^2 - v^2` as a product, exact to rounding even when `u ~ v`.
fn difference_of_squares(u: f64, v: f64) -> f64 {
    (u - v) * (u + v)
}

/// How close (relative to the design's size squared) a joint point must be to a quadruple
/// point for the local solution to be used.
const RADIUS: f64 = 1e-3;

/// The quadruple point `(l1, l2)` lies next to, if any.
pub fn neighbourhood(d: &Design, l1: f64, l2: f64) -> Option<Neighbourhood> {
    let limit = RADIUS * d.scale() * d.scale();
    let candidates = [
        (
            1.0,
            (d.a1 - d.b1).abs(),
            (d.a2 + d.b2).abs(),
            d.a1 * d.b1,
            -d.a2 * d.b2,
        ),
        (
            -1.0,
            (d.a1 + d.b1).abs(),
            (d.a2 - d.b2).abs(),
            -d.a1 * d.b1,
            d.a2 * d.b2,
        ),
    ];
    candidates
        .into_iter()
        .find_map(|(sign, q1, q2, alpha1, alpha2)| {
            let (delta1, delta2) = (difference_of_squares(q1, l1), difference_of_squares(q2, l2));
            (delta1.abs() <= limit && delta2.abs() <= limit).then_some(Neighbourhood {
                sign,
                delta1,
                delta2,
                alpha1,
                alpha2,
            })
        })
}

/// Stable roots of `a x^2 + b x + c` (complex); `None` for a root at infinity.
fn quadratic(a: Complex64, b: Complex64, c: Complex64) -> [Option<Complex64>; 2] {
    let disc = super::fk::complex_sqrt(b * b - 4.0 * a * c);
    // Pick the sign that avoids cancellation in -b -+ sqrt(disc).
    let q = if (b.conj() * disc).re >= 0.0 {
        -(b + disc) * 0.5
    } else {
        -(b - disc) * 0.5
    };
    let first = if a.norm_sqr() > 0.0 {
        Some(q / a)
    } else {
        None
    };
    let second = if q.norm_sqr() > 0.0 {
        Some(c / q)
    } else {
        None
    };
    [first, second]
}

/// The four solutions `(y, cos phi, sin phi)` that meet at the quadruple point, to leading
/// order (to be polished on the full equations).
pub fn local_solutions(n: &Neighbourhood, d: &Design) -> [[Complex64; 3]; 4] {
    let zero = Complex64::new(0.0, 0.0);
    let c0 = Complex64::new(n.sign, 0.0);
    let (b1, b2) = (d.b1, d.b2);
    let (d1, d2) = (n.delta1, n.delta2);
    // Quadratic forms F1(y, s) = y^2 + 2 b1 y s + alpha1 s^2 = -delta1, F2 likewise.
    let form1 = |k: Complex64| k * k + 2.0 * b1 * k + n.alpha1;
    let form2 = |k: Complex64| k * k - 2.0 * b2 * k + n.alpha2;
    // Ratio y = k s: delta2 F1(k, 1) = delta1 F2(k, 1).
    let ks = quadratic(
        Complex64::new(d2 - d1, 0.0),
        Complex64::new(2.0 * (d2 * b1 + d1 * b2), 0.0),
        Complex64::new(d2 * n.alpha1 - d1 * n.alpha2, 0.0),
    );
    let mut out = [[zero, c0, zero]; 4];
    for (slot, k) in ks.iter().enumerate() {
        // s^2 from whichever form is larger (better conditioned); a root at infinity means
        // s = 0 with y^2 = -delta.
        let (y, s) = match k {
            Some(k) if k.norm_sqr() <= 1.0 => {
                let (f1, f2) = (form1(*k), form2(*k));
                let s2 = if f1.norm_sqr() >= f2.norm_sqr() {
                    -d1 / f1
                } else {
                    -d2 / f2
                };
                let s2 = if s2.is_finite() { s2 } else { zero };
                let s = super::fk::complex_sqrt(s2);
                (*k * s, s)
            }
            _ => {
                // y-major form with m = s / y = 1/k: y^2 (1 + 2 b1 m + alpha1 m^2) = -delta1.
                let m = k.map(|k| 1.0 / k).unwrap_or(zero);
                let g1 = 1.0 + 2.0 * b1 * m + n.alpha1 * m * m;
                let g2 = 1.0 - 2.0 * b2 * m + n.alpha2 * m * m;
                let y2 = if g1.norm_sqr() >= g2.norm_sqr() {
                    -d1 / g1
                } else {
                    -d2 / g2
                };
                let y2 = if y2.is_finite() { y2 } else { zero };
                let y = super::fk::complex_sqrt(y2);
                (y, m * y)
            }
        };
        // cos phi = sign sqrt(1 - s^2), written without cancellation for small s.
        let c = c0 * super::fk::complex_sqrt(1.0 - s * s);
        out[2 * slot] = [y, c, s];
        out[2 * slot + 1] = [-y, c, -s];
    }
    out
}
