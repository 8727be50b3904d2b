//! Angles of algebraic points: `phi = -j ln(cos phi + j sin phi)` on the branch where
//! `|c + j s| >= 1` (paper eq. 1), for real, complex and imaginary-shape points.

use super::PointKind;
use crate::model::{atan2, logarithm};
use num_complex::Complex64;
use std::f64::consts::PI;

/// The angle of a real solution `(cos phi, sin phi) = (c, s)`, in `(-pi, pi]`
/// ([`atan2::atan2`], which the four-lane solver computes bit for bit alike).
#[inline]
pub(super) fn real_angle(c: f64, s: f64) -> f64 {
    wrap_angle(atan2::atan2(s, c))
}

/// `phi = -j ln(c + j s)` on the branch with `|c + j s| >= 1` (paper eq. 1), `Re` in `(-pi, pi]`.
pub fn angle_of(c: Complex64, s: Complex64) -> Complex64 {
    let j = Complex64::i();
    let e = c + j * s;
    let modulus_sqr = e.norm_sqr();
    let phi = if modulus_sqr >= 1.0 {
        Complex64::new(atan2::atan2(e.im, e.re), -0.5 * logarithm::ln(modulus_sqr))
    } else {
        // e^{-j phi} = c - j s has modulus >= 1 here: take its angle and negate.
        let f = c - j * s;
        Complex64::new(-atan2::atan2(f.im, f.re), 0.5 * logarithm::ln(f.norm_sqr()))
    };
    Complex64::new(wrap_angle(phi.re), phi.im)
}

/// Wraps an angle into `(-pi, pi]`.
pub fn wrap_angle(a: f64) -> f64 {
    // Angles from atan2 are already in [-pi, pi]: handle that without a division.
    if a > -PI && a <= PI {
        return a;
    }
    if a == -PI {
        return PI;
    }
    let w = a.rem_euclid(2.0 * PI);
    if w > PI { w - 2.0 * PI } else { w }
}

/// [`angle_of`] at the point `(j eta, c, j sigma)`, in real arithmetic: there
/// `c + j s = c - sigma` is real, so `Re(phi)` is `0` or `pi` (`-0` where `angle_of` negates
/// a zero angle) and `Im(phi) = -ln|c - sigma|`, from the side of modulus `>= 1`.
#[inline(always)]
pub(super) fn imaginary_angle(c: f64, sigma: f64) -> Complex64 {
    let e = c - sigma;
    let e_modulus = e * e;
    if e_modulus >= 1.0 {
        Complex64::new(
            if e > 0.0 { 0.0 } else { PI },
            -0.5 * logarithm::ln(e_modulus),
        )
    } else {
        let f = c + sigma;
        Complex64::new(if f > 0.0 { -0.0 } else { PI }, 0.5 * logarithm::ln(f * f))
    }
}

/// [`super::Solution::from_algebraic`]'s angles of up to three algebraic points (with the arithmetic
/// each was made in), their `atan2`s taken together in the lanes of one
/// [`atan2::atan2_each`]: the same values, for about half the time of three calls.
pub(super) fn three_angles(points: &[Option<([Complex64; 3], PointKind)>; 3]) -> [Complex64; 3] {
    let j = Complex64::i();
    let mut y = [0.0; 4];
    let mut x = [1.0; 4];
    // For a complex point: whether |c + j s| >= 1, and the squared modulus of the side taken.
    let mut outside = [true; 3];
    let mut modulus = [1.0; 3];
    for (k, point) in points.iter().enumerate() {
        let Some(([_, c, s], kind)) = *point else {
            continue;
        };
        match kind {
            PointKind::Real => (y[k], x[k]) = (s.re, c.re),
            PointKind::Complex => {
                let e = c + j * s;
                let e_modulus = e.norm_sqr();
                let z = if e_modulus >= 1.0 { e } else { c - j * s };
                (y[k], x[k]) = (z.im, z.re);
                (outside[k], modulus[k]) = (e_modulus >= 1.0, z.norm_sqr());
            }
            PointKind::Imaginary => {}
        }
    }
    let a = atan2::atan2_each_detected(y, x);
    std::array::from_fn(|k| match points[k] {
        Some((_, PointKind::Real)) => Complex64::new(wrap_angle(a[k]), 0.0),
        Some(([_, c, s], PointKind::Imaginary)) => imaginary_angle(c.re, s.im),
        Some(_) if outside[k] => Complex64::new(wrap_angle(a[k]), -0.5 * logarithm::ln(modulus[k])),
        Some(_) => Complex64::new(wrap_angle(-a[k]), 0.5 * logarithm::ln(modulus[k])),
        None => Complex64::new(0.0, 0.0),
    })
}
