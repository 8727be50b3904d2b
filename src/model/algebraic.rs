//! The forward kinematics as an algebraic system in `x = (y, c, s)`, with `c = cos phi`,
//! `s = sin phi`, and Newton's method on it.
//!
//! Squaring paper eqs. 2-3 and expanding gives polynomial equations whose Jacobian is cheap
//! and whose determinant is proportional to `det d(l1, l2)/d(y, phi)`. The code is generic
//! over real and complex scalars, so real assembly modes are refined in real arithmetic.

use super::design::Design;
use super::lanes::Operators;
use num_complex::Complex64;

/// A field the system can be evaluated in: `f64` or `Complex64`.
pub trait Scalar: Operators {
    /// The squared modulus.
    fn modulus_sqr(self) -> f64;
    /// A real constant.
    fn real(v: f64) -> Self;
}

impl Scalar for f64 {
    #[inline]
    fn modulus_sqr(self) -> f64 {
        self * self
    }
    #[inline]
    fn real(v: f64) -> Self {
        v
    }
}

impl Operators for Complex64 {}

impl Scalar for Complex64 {
    #[inline]
    fn modulus_sqr(self) -> f64 {
        self.norm_sqr()
    }
    #[inline]
    fn real(v: f64) -> Self {
        Complex64::new(v, 0.0)
    }
}

/// The system, halved:
/// `G1 = (y^2 + 2 b1 y s - 2 a1 b1 c + a1^2 + b1^2 - l1^2)/2`,
/// `G2 = (y^2 - 2 b2 y s + 2 a2 b2 c + a2^2 + b2^2 - l2^2)/2`, `G3 = (c^2 + s^2 - 1)/2`.
#[inline]
pub fn residual<T: Scalar>(d: &Design, l1: f64, l2: f64, [y, c, s]: [T; 3]) -> [T; 3] {
    let yy = y * y;
    [
        (yy + y * s * (2.0 * d.b1) - c * (2.0 * d.a1 * d.b1)
            + (d.a1 * d.a1 + d.b1 * d.b1 - l1 * l1))
            * 0.5,
        (yy - y * s * (2.0 * d.b2)
            + c * (2.0 * d.a2 * d.b2)
            + (d.a2 * d.a2 + d.b2 * d.b2 - l2 * l2))
            * 0.5,
        (c * c + s * s - 1.0) * 0.5,
    ]
}

/// The Jacobian of [`residual`] at `x = (y, c, s)`, factored for Cramer's rule:
/// `J = [[y + b1 s, -a1 b1, b1 y], [y - b2 s, a2 b2, -b2 y], [0, c, s]]`, its cofactors along
/// the first column (the third row starts with 0) and the reciprocal of its determinant.
struct Cramer<T> {
    /// `J[0][0] = y + b1 s`, `J[1][0] = y - b2 s`.
    a: T,
    b: T,
    m01: T,
    m02: T,
    m11: T,
    m12: T,
    minor0: T,
    minor1: T,
    c: T,
    s: T,
    inv: T,
}

impl<T: Scalar> Cramer<T> {
    /// `None` where `J` is singular.
    #[inline]
    fn new(d: &Design, [y, c, s]: [T; 3]) -> Option<Self> {
        Self::of(
            [
                [y + s * d.b1, T::real(-d.a1 * d.b1), y * d.b1],
                [y - s * d.b2, T::real(d.a2 * d.b2), y * (-d.b2)],
            ],
            c,
            s,
        )
    }

    /// The factors of `[[a, m01, m02], [b, m11, m12], [0, c, s]]`, given its first two rows;
    /// `None` where it is singular.
    #[inline]
    fn of([[a, m01, m02], [b, m11, m12]]: [[T; 3]; 2], c: T, s: T) -> Option<Self> {
        let minor0 = m11 * s - m12 * c;
        let minor1 = m01 * s - m02 * c;
        let det = a * minor0 - b * minor1;
        let size = det.modulus_sqr();
        if size == 0.0 || !size.is_finite() {
            return None;
        }
        Some(Cramer {
            a,
            b,
            m01,
            m02,
            m11,
            m12,
            minor0,
            minor1,
            c,
            s,
            // One division instead of three (a complex one costs two real divisions and more).
            inv: T::real(1.0) / det,
        })
    }

    /// `J^-1 rhs`.
    #[inline]
    fn solve(&self, [r0, r1, r2]: [T; 3]) -> [T; 3] {
        let Cramer {
            a,
            b,
            m01,
            m02,
            m11,
            m12,
            minor0,
            minor1,
            c,
            s,
            inv,
        } = *self;
        let dy = (r0 * minor0 - r1 * minor1 + r2 * (m01 * m12 - m02 * m11)) * inv;
        let dc = (a * (r1 * s - m12 * r2) - b * (r0 * s - m02 * r2)) * inv;
        let ds = (a * (m11 * r2 - r1 * c) - b * (m01 * r2 - r0 * c)) * inv;
        [dy, dc, ds]
    }

    /// `J^-1 (l1, 0, 0)` and `J^-1 (0, l2, 0)`: [`Cramer::solve`]'s formulas with those right
    /// sides, most terms zero.
    #[inline]
    fn joint_columns(&self, l1: f64, l2: f64) -> [[T; 3]; 2] {
        let Cramer {
            a,
            b,
            minor0,
            minor1,
            c,
            s,
            inv,
            ..
        } = *self;
        let (k1, k2) = (inv * l1, inv * l2);
        [
            [minor0 * k1, -(b * s) * k1, b * c * k1],
            [-minor1 * k2, a * s * k2, -(a * c) * k2],
        ]
    }
}

/// Solves `J dx = rhs` for the Jacobian of [`residual`] at `x` by Cramer's rule; `None` where
/// `J` is singular.
///
/// `J = [[y + b1 s, -a1 b1, b1 y], [y - b2 s, a2 b2, -b2 y], [0, c, s]]`.
#[inline]
pub fn solve_jacobian<T: Scalar>(d: &Design, x: [T; 3], rhs: [T; 3]) -> Option<[T; 3]> {
    Cramer::new(d, x).map(|j| j.solve(rhs))
}

/// Derivative `dx/dl` of a solution along a joint-space direction `(dl1, dl2)` (implicit
/// function theorem: `J dx = (l1 dl1, l2 dl2, 0)`); `None` at a singularity.
#[inline]
pub fn tangent<T: Scalar>(d: &Design, l1: f64, l2: f64, x: [T; 3], dl: [f64; 2]) -> Option<[T; 3]> {
    tangent_in::<T, Direct>(d, l1, l2, x, dl)
}

/// [`tangent`] in the coordinates `C`.
#[inline]
fn tangent_in<T: Scalar, C: Coordinates<T>>(
    d: &Design,
    l1: f64,
    l2: f64,
    x: [T; 3],
    dl: [f64; 2],
) -> Option<[T; 3]> {
    C::jacobian(d, x).map(|j| j.solve([T::real(l1 * dl[0]), T::real(l2 * dl[1]), T::real(0.0)]))
}

/// The coordinates Newton's method works in, with the system written in them: `(y, c, s)`
/// themselves ([`Direct`]), or the real coordinates `(eta, c, sigma)` of a point of
/// [`imaginary_parts`]' shape ([`ImaginaryParts`]). The polish ([`newton`]) and the tangent are
/// written once for both.
trait Coordinates<T: Scalar> {
    /// The system's residual at `x`.
    fn residual(d: &Design, l1: f64, l2: f64, x: [T; 3]) -> [T; 3];
    /// The Jacobian of [`Self::residual`] at `x`, factored; `None` where it is singular.
    fn jacobian(d: &Design, x: [T; 3]) -> Option<Cramer<T>>;
}

/// The system in `(y, c, s)`: [`residual`] and its Jacobian.
struct Direct;

impl<T: Scalar> Coordinates<T> for Direct {
    #[inline(always)]
    fn residual(d: &Design, l1: f64, l2: f64, x: [T; 3]) -> [T; 3] {
        residual(d, l1, l2, x)
    }

    #[inline(always)]
    fn jacobian(d: &Design, x: [T; 3]) -> Option<Cramer<T>> {
        Cramer::new(d, x)
    }
}

/// Reciprocal squared magnitudes of the terms of each equation at `x`: the scale against
/// which a residual counts as rounding level.
#[inline]
fn term_weights<T: Scalar>(d: &Design, l1: f64, l2: f64, [y, c, s]: [T; 3]) -> [f64; 3] {
    let (ay, ac, as_) = (y.modulus_sqr(), c.modulus_sqr(), s.modulus_sqr());
    let w1 = ay * ay
        + d.b1 * d.b1 * ay * as_
        + (d.a1 * d.b1).powi(2) * ac
        + (d.a1 * d.a1 + d.b1 * d.b1 + l1 * l1).powi(2);
    let w2 = ay * ay
        + d.b2 * d.b2 * ay * as_
        + (d.a2 * d.b2).powi(2) * ac
        + (d.a2 * d.a2 + d.b2 * d.b2 + l2 * l2).powi(2);
    let w3 = (ac + as_ + 1.0).powi(2);
    [1.0 / w1, 1.0 / w2, 1.0 / w3]
}

/// Weighted squared residual.
#[inline]
fn weighted<T: Scalar>(g: &[T; 3], w: &[f64; 3]) -> f64 {
    g[0].modulus_sqr() * w[0] + g[1].modulus_sqr() * w[1] + g[2].modulus_sqr() * w[2]
}

/// The residual of the system at `x` relative to the size of its terms (about `1e-16` at a
/// solution computed to rounding level).
pub fn relative_residual<T: Scalar>(d: &Design, l1: f64, l2: f64, x: [T; 3]) -> f64 {
    weighted(&residual(d, l1, l2, x), &term_weights(d, l1, l2, x)).sqrt()
}

/// Newton's method on the system; each step is kept only if it lowers the residual relative
/// to the size of the equations' terms, and it stops at rounding level (about `1e-15`).
pub fn polish<T: Scalar>(d: &Design, l1: f64, l2: f64, x: [T; 3]) -> [T; 3] {
    polish_with_residual(d, l1, l2, x).0
}

/// [`polish`], also returning the relative residual of the result (weighed by the size of the
/// terms at the start, which is the same to the digits that matter when it converges).
pub fn polish_with_residual<T: Scalar>(d: &Design, l1: f64, l2: f64, x: [T; 3]) -> ([T; 3], f64) {
    polished::<T, Direct>(d, l1, l2, x)
}

/// [`polish_with_residual`] in the coordinates `C`.
#[inline(always)]
fn polished<T: Scalar, C: Coordinates<T>>(
    d: &Design,
    l1: f64,
    l2: f64,
    x: [T; 3],
) -> ([T; 3], f64) {
    let (x, residual, _) = newton::<T, C, _>(d, l1, l2, x, |_| ());
    (x, residual)
}

/// [`polish_with_residual`] that also returns `dx/dl1` and `dx/dl2` (columns of the implicit
/// function theorem's tangent) from the Jacobian of its last Newton step, which is that of the
/// result to the accuracy of the step: a predictor's derivative at no extra solve. `None` for
/// them when no step was taken.
#[inline]
pub fn polish_with_tangents<T: Scalar>(
    d: &Design,
    l1: f64,
    l2: f64,
    x: [T; 3],
) -> ([T; 3], f64, Option<[[T; 3]; 2]>) {
    newton::<T, Direct, _>(d, l1, l2, x, |j| j.joint_columns(l1, l2))
}

/// The Newton iteration every polish shares, on the system in the coordinates `C`: from `x`, at
/// most four steps, each kept only if it lowers the residual weighted by the size of the terms
/// at `x` ([`term_weights`]), stopping at rounding level. Each step is solved by Cramer's rule,
/// which gives `also` too (the tangents' columns, sharing the cofactors and the determinant);
/// what it gave at the last step kept comes back (`None` when none was).
#[inline(always)]
fn newton<T: Scalar, C: Coordinates<T>, E>(
    d: &Design,
    l1: f64,
    l2: f64,
    mut x: [T; 3],
    also: impl Fn(&Cramer<T>) -> E,
) -> ([T; 3], f64, Option<E>) {
    let weights = term_weights(d, l1, l2, x);
    let mut g = C::residual(d, l1, l2, x);
    let mut size = weighted(&g, &weights);
    let mut extra = None;
    for _ in 0..4 {
        if size < 1e-30 {
            break;
        }
        let Some(j) = C::jacobian(d, x) else {
            break;
        };
        let (dx, with) = (j.solve([-g[0], -g[1], -g[2]]), also(&j));
        let next = [x[0] + dx[0], x[1] + dx[1], x[2] + dx[2]];
        let next_g = C::residual(d, l1, l2, next);
        let next_size = weighted(&next_g, &weights);
        if !(next_size < size) {
            break;
        }
        (x, g, size, extra) = (next, next_g, next_size, Some(with));
    }
    (x, size.sqrt(), extra)
}

/// Squared distance between two algebraic points `(y, c, s)`, with `y` measured in units of
/// the design's size (`inv_scale` is its reciprocal).
#[inline]
pub fn distance_sqr(a: &[Complex64; 3], b: &[Complex64; 3], inv_scale: f64) -> f64 {
    (a[0] - b[0]).norm_sqr() * inv_scale * inv_scale
        + (a[1] - b[1]).norm_sqr()
        + (a[2] - b[2]).norm_sqr()
}

/// The partner `(-y, c, -s)` of a solution: the system is invariant under `(y, s) -> (-y, -s)`.
#[inline]
pub fn partner(x: &[Complex64; 3]) -> [Complex64; 3] {
    [-x[0], x[1], -x[2]]
}

/// The coordinates `(eta, c, sigma)` of a point `(j eta, c, j sigma)`, `None` unless `x` has
/// exactly that shape.
///
/// The cubic's real roots beyond `[-1, 1]` give such solutions: `1 - c^2 < 0`, and
/// `y^2 (1 - c^2) = (y s)^2 >= 0` makes `y^2 < 0` too. There every equation of the system is
/// real (`y^2 = -eta^2`, `y s = -eta sigma`, `s^2 = -sigma^2`), Newton's steps keep the shape
/// exactly (products of two imaginary parts are real, with exactly zero imaginary part), and so
/// the pair is polished in real arithmetic, about four times cheaper.
#[inline]
pub fn imaginary_parts([y, c, s]: &[Complex64; 3]) -> Option<[f64; 3]> {
    (y.re == 0.0 && c.im == 0.0 && s.re == 0.0).then_some([y.im, c.re, s.im])
}

/// The point `(j eta, c, j sigma)` of [`imaginary_parts`].
#[inline]
pub fn from_imaginary_parts([eta, c, sigma]: [f64; 3]) -> [Complex64; 3] {
    [
        Complex64::new(0.0, eta),
        Complex64::new(c, 0.0),
        Complex64::new(0.0, sigma),
    ]
}

/// The system in the real coordinates `(eta, c, sigma)` of a point `(j eta, c, j sigma)` of
/// [`imaginary_parts`]' shape. The weights of its terms are [`term_weights`]' at the same point
/// (they depend on the moduli only). Differentiating `G(l)` by `l1` gives `-l1` in the first
/// equation, as for [`residual`], so the tangents' right sides are the same too (and the
/// tangents are `d(eta, c, sigma)/dl`).
struct ImaginaryParts;

impl Coordinates<f64> for ImaginaryParts {
    /// [`residual`] at `(j eta, c, j sigma)`, which is real:
    /// `G1 = (-eta^2 - 2 b1 eta sigma - 2 a1 b1 c + a1^2 + b1^2 - l1^2)/2`,
    /// `G2 = (-eta^2 + 2 b2 eta sigma + 2 a2 b2 c + a2^2 + b2^2 - l2^2)/2`,
    /// `G3 = (c^2 - sigma^2 - 1)/2`.
    #[inline]
    fn residual(d: &Design, l1: f64, l2: f64, [eta, c, sigma]: [f64; 3]) -> [f64; 3] {
        let ee = eta * eta;
        [
            (-ee - eta * sigma * (2.0 * d.b1) - c * (2.0 * d.a1 * d.b1)
                + (d.a1 * d.a1 + d.b1 * d.b1 - l1 * l1))
                * 0.5,
            (-ee + eta * sigma * (2.0 * d.b2)
                + c * (2.0 * d.a2 * d.b2)
                + (d.a2 * d.a2 + d.b2 * d.b2 - l2 * l2))
                * 0.5,
            (c * c - sigma * sigma - 1.0) * 0.5,
        ]
    }

    /// The Jacobian of the residual in `(eta, c, sigma)`:
    /// `[[-(eta + b1 sigma), -a1 b1, -b1 eta], [-(eta - b2 sigma), a2 b2, b2 eta], [0, c, -sigma]]`.
    #[inline]
    fn jacobian(d: &Design, [eta, c, sigma]: [f64; 3]) -> Option<Cramer<f64>> {
        Cramer::of(
            [
                [-(eta + sigma * d.b1), -d.a1 * d.b1, -eta * d.b1],
                [-(eta - sigma * d.b2), d.a2 * d.b2, eta * d.b2],
            ],
            c,
            -sigma,
        )
    }
}

/// [`polish_with_residual`] of a point of [`imaginary_parts`]' shape, in its real coordinates.
pub fn polish_imaginary(d: &Design, l1: f64, l2: f64, x: [f64; 3]) -> ([f64; 3], f64) {
    polished::<f64, ImaginaryParts>(d, l1, l2, x)
}

/// [`polish_with_residual`] of a complex point, in real arithmetic when it has
/// [`imaginary_parts`]' shape.
#[inline]
pub fn polish_complex(d: &Design, l1: f64, l2: f64, x: [Complex64; 3]) -> ([Complex64; 3], f64) {
    match imaginary_parts(&x) {
        Some(v) => {
            let (v, residual) = polish_imaginary(d, l1, l2, v);
            (from_imaginary_parts(v), residual)
        }
        None => polish_with_residual(d, l1, l2, x),
    }
}

/// [`polish_with_tangents`] of a complex point, in real arithmetic when it has
/// [`imaginary_parts`]' shape (the tangents then have it too).
#[inline]
pub fn polish_complex_with_tangents(
    d: &Design,
    l1: f64,
    l2: f64,
    x: [Complex64; 3],
) -> ([Complex64; 3], f64, Option<[[Complex64; 3]; 2]>) {
    match imaginary_parts(&x) {
        Some(v) => {
            let (v, residual, along) =
                newton::<f64, ImaginaryParts, _>(d, l1, l2, v, |j| j.joint_columns(l1, l2));
            (
                from_imaginary_parts(v),
                residual,
                along.map(|a| a.map(from_imaginary_parts)),
            )
        }
        None => polish_with_tangents(d, l1, l2, x),
    }
}

/// [`tangent`] of a point of [`imaginary_parts`]' shape, in its real coordinates.
#[inline]
pub fn imaginary_tangent(
    d: &Design,
    l1: f64,
    l2: f64,
    x: [f64; 3],
    dl: [f64; 2],
) -> Option<[f64; 3]> {
    tangent_in::<f64, ImaginaryParts>(d, l1, l2, x, dl)
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_complex::Complex64;

    /// The shared solve gives what three separate [`solve_jacobian`] calls give, for real and
    /// complex points.
    #[test]
    fn tangents_match_separate_solves() {
        let d = Design::new(0.4, -0.2, 0.6, 0.5).unwrap();
        let (l1, l2) = (1.1, 0.8);
        for k in 0..200 {
            let t = k as f64 * 0.137;
            let real = [0.3 + t.sin(), t.cos(), t.sin()];
            let complex = real.map(|v| Complex64::new(v, 0.2 * (3.0 * t).cos()));
            let g = [0.01 * t.cos(), -0.02, 0.003 * t];
            check(&d, l1, l2, real, g);
            check(&d, l1, l2, complex, g.map(|v| Complex64::new(v, -0.5 * v)));
        }
    }

    /// At points `(j eta, c, j sigma)` the real system is the complex one: the same residual,
    /// the same Newton step and tangents (in the real coordinates), and the same polished
    /// solution, to rounding.
    #[test]
    fn imaginary_system_is_the_complex_system_on_its_points() {
        let d = Design::new(0.4, -0.2, 0.6, 0.5).unwrap();
        let (l1, l2) = (1.1, 0.8);
        let close = |a: Complex64, b: Complex64, what: &str| {
            assert!(
                (a - b).norm() <= 1e-13 * b.norm().max(1.0),
                "{what}: {a} vs {b}"
            );
        };
        for k in 0..200 {
            let t = k as f64 * 0.137;
            let v = [0.3 + t.sin(), 1.5 + t.cos(), -0.7 * t.cos()];
            let x = from_imaginary_parts(v);
            assert_eq!(imaginary_parts(&x), Some(v));
            for (a, b) in ImaginaryParts::residual(&d, l1, l2, v)
                .iter()
                .zip(residual(&d, l1, l2, x))
            {
                close(Complex64::new(*a, 0.0), b, "residual");
            }
            let dl = [0.3, -0.2];
            let (Some(real), Some(complex)) = (
                imaginary_tangent(&d, l1, l2, v, dl),
                tangent(&d, l1, l2, x, dl),
            ) else {
                continue;
            };
            for (a, b) in from_imaginary_parts(real).iter().zip(complex) {
                close(*a, b, "tangent");
            }
        }
        // A real root of the cubic beyond [-1, 1] gives a solution of this shape: polished both
        // ways, it is the same solution, at rounding level.
        let e = d.elimination(l1, l2);
        let root = crate::model::cubic::roots(e.cubic())
            .into_iter()
            .find(|z| z.im == 0.0 && z.re.abs() > 1.0)
            .expect("a real root beyond [-1, 1]");
        let (w, t, u) = (
            1.0 - root.re * root.re,
            e.p + root.re * e.q,
            e.r + root.re * e.s,
        );
        assert!(w < 0.0 && t < 0.0, "w = {w}, t = {t}");
        let eta = (-t).sqrt();
        let start = [eta * 1.001, root.re * 0.999, -u / eta * 1.002];
        let (v, res, along) =
            newton::<f64, ImaginaryParts, _>(&d, l1, l2, start, |j| j.joint_columns(l1, l2));
        let (x, complex_res, complex_along) =
            polish_with_tangents(&d, l1, l2, from_imaginary_parts(start));
        assert!(
            res < 1e-15 && complex_res < 1e-15,
            "{res:e} {complex_res:e}"
        );
        for (a, b) in from_imaginary_parts(v).iter().zip(x) {
            close(*a, b, "solution");
        }
        let (along, complex_along) = (along.unwrap(), complex_along.unwrap());
        for (a, b) in along.iter().zip(complex_along) {
            for (p, q) in from_imaginary_parts(*a).iter().zip(b) {
                close(*p, q, "polish tangent");
            }
        }
        let (polished, r) = polish_complex(&d, l1, l2, from_imaginary_parts(start));
        assert!(r < 1e-15 && imaginary_parts(&polished).is_some());
    }

    fn check<T: Scalar + std::fmt::Debug>(d: &Design, l1: f64, l2: f64, x: [T; 3], g: [T; 3]) {
        let j = Cramer::new(d, x).unwrap();
        let (step, [t1, t2]) = (j.solve([-g[0], -g[1], -g[2]]), j.joint_columns(l1, l2));
        let want = solve_jacobian(d, x, [-g[0], -g[1], -g[2]]).unwrap();
        let want1 = tangent(d, l1, l2, x, [1.0, 0.0]).unwrap();
        let want2 = tangent(d, l1, l2, x, [0.0, 1.0]).unwrap();
        for (got, want) in [(step, want), (t1, want1), (t2, want2)] {
            for (a, b) in got.iter().zip(&want) {
                let scale = b.modulus_sqr().max(1.0);
                assert!(
                    (*a - *b).modulus_sqr() <= 1e-26 * scale,
                    "{got:?} vs {want:?}"
                );
            }
        }
    }
}
