//! Forward kinematics: all six complex solutions `(y, phi)` for given actuator lengths.
//!
//! Each root `psi = cos phi` of the cubic gives a pair of solutions `(y, c, s)` and
//! `(-y, c, -s)` in the algebraic unknowns `y, c = cos phi, s = sin phi`. The pair member is
//! built from whichever square root does not cancel (`1 - psi^2` or `P + Q psi`), refined by
//! Newton's method on the original equations, and converted to an angle on the branch where
//! `|c + j s| >= 1` (paper eq. 1).

use super::algebraic;
use super::atan2;
use super::cubic;
use super::design::{Design, Elimination};
use super::logarithm;
use super::quadruple;
use super::singular;
use num_complex::Complex64;
use std::f64::consts::PI;

/// A complex solution of the forward kinematics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solution {
    /// Position of the pivot on the slider, in metres (complex in general).
    pub y: Complex64,
    /// Platform angle in radians, `Re(phi)` in `(-pi, pi]`.
    pub phi: Complex64,
    /// `cos phi`, the root of the cubic this solution comes from.
    pub cos_phi: Complex64,
    /// `sin phi`.
    pub sin_phi: Complex64,
    /// Whether this is a real assembly mode (decided by the same discriminant test as the
    /// joint-space field, so the two agree, except within `1e-5` (relative) of a quadruple
    /// point, where the discriminant is below rounding and the solutions decide).
    pub real: bool,
}

impl Solution {
    /// The algebraic coordinates `(y, cos phi, sin phi)`, in which solutions vary smoothly with
    /// the joint lengths and never wrap.
    pub fn algebraic(&self) -> [Complex64; 3] {
        [self.y, self.cos_phi, self.sin_phi]
    }

    /// Builds a solution from algebraic coordinates, computing the angle on the branch that
    /// avoids cancellation.
    pub fn from_algebraic(y: Complex64, c: Complex64, s: Complex64, real: bool) -> Self {
        let phi = if real {
            // c^2 + s^2 = 1 only to rounding: keep a real angle exactly real.
            Complex64::new(real_angle(c.re, s.re), 0.0)
        } else {
            angle_of(c, s)
        };
        Solution {
            y,
            phi,
            cos_phi: c,
            sin_phi: s,
            real,
        }
    }
}

/// All six solutions at one joint point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForwardKinematics {
    /// Actuator length l1.
    pub l1: f64,
    /// Actuator length l2.
    pub l2: f64,
    /// The six solutions: the real ones first, then by increasing `Re(phi)`, then `Im(phi)`.
    pub solutions: [Solution; 6],
    /// Number of real solutions, 0 or 4.
    pub real_count: u8,
}

/// Why a joint point was rejected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum JointError {
    /// A length is NaN or infinite.
    #[error(
        "actuator length {name} = {value} is not a finite number; give a plain decimal in metres"
    )]
    NotFinite {
        /// `l1` or `l2`.
        name: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A length is negative.
    #[error(
        "actuator length {name} = {value} is negative; lengths are distances, give a value >= 0"
    )]
    Negative {
        /// `l1` or `l2`.
        name: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A length is beyond [`super::limits::lengths`] for the design.
    #[error(
        "actuator length {0}: beyond {factor} times the design's size the forward kinematics loses every correct digit",
        factor = super::limits::LENGTH_FACTOR
    )]
    TooLong(super::limits::RangeError),
}

/// Checks that `(l1, l2)` are finite, non-negative and within [`super::limits::lengths`] of
/// `design`.
pub fn check_lengths(design: &Design, l1: f64, l2: f64) -> Result<(), JointError> {
    let range = super::limits::lengths(design.scale());
    for (name, value) in [("l1", l1), ("l2", l2)] {
        if !value.is_finite() {
            return Err(JointError::NotFinite { name, value });
        }
        if value < 0.0 {
            return Err(JointError::Negative { name, value });
        }
        range.check(name, value).map_err(JointError::TooLong)?;
    }
    Ok(())
}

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
fn pair_member(e: &Elimination, psi: Complex64) -> [Complex64; 3] {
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
fn real_pair_member(e: &Elimination, psi: f64) -> [f64; 3] {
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
/// [`algebraic::imaginary_parts`]' shape `(j eta, c, j sigma)`, in real arithmetic: its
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
pub(super) fn has_imaginary_shape(p: f64, q: f64, psi: Complex64) -> bool {
    psi.im == 0.0 && psi.re.abs() > 1.0 && p + psi.re * q < 0.0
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

/// Whether `1 - psi^2` (squared modulus `w2`) has lost fewer digits than `P + Q psi` (`t2`):
/// `|w| / (1 + |psi|^2)` against `|t| / (|P| + |Q psi|)`, squared to avoid roots.
#[inline]
fn sqrt_of_w_first(e: &Elimination, psi2: f64, w2: f64, t2: f64) -> bool {
    let size_w = 1.0 + psi2;
    let size_t = e.p.abs() + e.q.abs() * psi2.sqrt();
    w2 * size_t * size_t >= t2 * size_w * size_w
}

/// The six solutions of the forward kinematics at `(l1, l2)`, each polished to rounding level
/// on the original equations. Lengths should satisfy [`check_lengths`].
pub fn solve(design: &Design, l1: f64, l2: f64) -> ForwardKinematics {
    let e = design.elimination(l1, l2);
    let coefficients = e.cubic();
    let real_count = singular::real_count_of_cubic(coefficients);
    let mut roots = cubic::roots(coefficients);
    if let Some(near) = quadruple::neighbourhood(design, l1, l2) {
        return solve_near_quadruple(design, l1, l2, &e, &near, &roots, real_count);
    }

    // The real solutions come from the two roots in [-1, 1] (there are exactly two when the
    // count is 4). Near the curve these can come out as a complex pair with a tiny imaginary
    // part: they are a real double root perturbed by rounding, so make them real.
    let mut real_root = [false; 3];
    if real_count == 0 && roots[1].im == 0.0 {
        // No real solution, yet the quadratic factor gave two real roots: if both lie in
        // [-1, 1] they would be real solutions, so rounding has merged a complex pair (near the
        // curve and the quadruple points). Recover the pair.
        let (x2, x3) = (roots[1].re, roots[2].re);
        if x2.abs() <= 1.0 && x3.abs() <= 1.0 {
            (roots[1], roots[2]) = cubic::split_real_pair(coefficients, roots[0].re, x2, x3);
        }
    }
    if real_count == 4 {
        let distance_to_interval = |z: Complex64| z.im.abs() + (z.re.abs() - 1.0).max(0.0);
        // The two roots nearest [-1, 1]: all but the farthest.
        let distances = roots.map(distance_to_interval);
        let farthest = (0..3).fold(0, |f, i| if distances[i] > distances[f] { i } else { f });
        for i in (0..3).filter(|&i| i != farthest) {
            roots[i] = Complex64::new(roots[i].re.clamp(-1.0, 1.0), 0.0);
            real_root[i] = true;
        }
    }

    // Each root's polished pair member (none for the conjugate of the one before: the system
    // has real coefficients, so the conjugate of a solution solves it too, and Newton's method
    // from conjugated starts takes exactly conjugated steps, IEEE arithmetic being symmetric in
    // the sign), then the three angles at once. A real root beyond [-1, 1] gives a pair of
    // imaginary shape, made and polished in real arithmetic.
    let mut points = [None; 3];
    for (k, (&psi, &real)) in roots.iter().zip(&real_root).enumerate() {
        points[k] = if real {
            let [y, c, s] = algebraic::polish(design, l1, l2, real_pair_member(&e, psi.re));
            Some(([y, c, s].map(|v| Complex64::new(v, 0.0)), PointKind::Real))
        } else if k == 2 && !real_root[1] && psi.im != 0.0 && psi == roots[1].conj() {
            None
        } else if let Some(x) = imaginary_pair_member(&e, psi) {
            let (x, _) = algebraic::polish_imaginary(design, l1, l2, x);
            Some((algebraic::from_imaginary_parts(x), PointKind::Imaginary))
        } else {
            Some((
                algebraic::polish(design, l1, l2, pair_member(&e, psi)),
                PointKind::Complex,
            ))
        };
    }
    let angles = three_angles(&points);
    let mut solutions = [PLACEHOLDER; 6];
    for k in 0..3 {
        [solutions[2 * k], solutions[2 * k + 1]] = match points[k] {
            Some(([y, c, s], kind)) => with_partner(Solution {
                y,
                phi: angles[k],
                cos_phi: c,
                sin_phi: s,
                real: kind == PointKind::Real,
            }),
            None => [conjugate(&solutions[2]), conjugate(&solutions[3])],
        };
    }
    in_canonical_order(l1, l2, &solutions, real_root, real_count)
}

/// Which arithmetic one of [`solve`]'s pair members was made in.
#[derive(Clone, Copy, PartialEq, Eq)]
enum PointKind {
    /// Real, a real solution.
    Real,
    /// Complex.
    Complex,
    /// Real, as the coordinates of [`algebraic::imaginary_parts`]' shape.
    Imaginary,
}

/// [`Solution::from_algebraic`]'s angles of up to three algebraic points (with the arithmetic
/// each was made in), their `atan2`s taken together in the lanes of one
/// [`atan2::atan2_each`]: the same values, for about half the time of three calls.
fn three_angles(points: &[Option<([Complex64; 3], PointKind)>; 3]) -> [Complex64; 3] {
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

/// An unused slot value, overwritten before any solution is returned.
pub(super) const PLACEHOLDER: Solution = Solution {
    y: Complex64::new(0.0, 0.0),
    phi: Complex64::new(0.0, 0.0),
    cos_phi: Complex64::new(1.0, 0.0),
    sin_phi: Complex64::new(0.0, 0.0),
    real: false,
};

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

/// `first` and its partner `(-y, c, -s)`.
pub(super) fn with_partner(first: Solution) -> [Solution; 2] {
    let second = Solution {
        y: -first.y,
        // e^{j phi} of the partner is c - j s = 1 / (c + j s): its angle is -phi.
        phi: Complex64::new(wrap_angle(-first.phi.re), -first.phi.im + 0.0),
        cos_phi: first.cos_phi,
        sin_phi: -first.sin_phi,
        real: first.real,
    };
    [first, second]
}

/// The complex-conjugate solution: `phi` goes to its conjugate, since `cos` and `sin` have
/// real coefficients.
pub(super) fn conjugate(x: &Solution) -> Solution {
    Solution {
        y: x.y.conj(),
        phi: x.phi.conj(),
        cos_phi: x.cos_phi.conj(),
        sin_phi: x.sin_phi.conj(),
        real: x.real,
    }
}

/// The six solutions next to a quadruple point.
///
/// The three root pairs of the cubic are polished first. Most often (for 99.5 % of
/// `fk_stress`'s points within `1e-5` of a quadruple point) they reach rounding level and
/// their six solutions lie clearly apart ([`SURELY_APART`], a thousand times the distance at
/// which the competition below merges duplicates): they are then the six. Otherwise two sets of
/// starting points compete ([`competing_pairs`]). The pairs closest to the real axis are the
/// real ones, as many as the discriminant test says.
fn solve_near_quadruple(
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
fn algebraic_distance(a: &[Complex64; 3], b: &[Complex64; 3], inv_scale: f64) -> f64 {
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

/// The canonical order of solutions: real ones first, then by `Re(phi)`, `Im(phi)`, `Re(y)`,
/// and equal keys in their order in `solutions` (as a stable sort leaves them).
pub fn sort_solutions(solutions: &mut [Solution; 6]) {
    let order = canonical_order(solutions);
    *solutions = order.map(|k| solutions[usize::from(k)]);
}

/// The result with `solutions` in [`sort_solutions`]'s order, each copied once, straight into
/// place.
#[inline]
pub(super) fn in_canonical_order(
    l1: f64,
    l2: f64,
    solutions: &[Solution; 6],
    real_pairs: [bool; 3],
    real_count: u8,
) -> ForwardKinematics {
    let order = canonical_order_of_pairs(solutions, real_pairs);
    ForwardKinematics {
        l1,
        l2,
        solutions: std::array::from_fn(|i| solutions[usize::from(order[i])]),
        real_count,
    }
}

/// [`in_canonical_order`] written into `slot`, an answer's place not yet filled.
#[inline(always)]
pub(super) fn write_in_canonical_order(
    slot: &mut std::mem::MaybeUninit<ForwardKinematics>,
    l1: f64,
    l2: f64,
    solutions: &[Solution; 6],
    real_pairs: [bool; 3],
    real_count: u8,
) {
    let order = canonical_order_of_pairs(solutions, real_pairs);
    let place = slot.as_mut_ptr();
    // SAFETY: `place` points to `slot`, valid for writes; each field is written once, in
    // place, with no whole result built first and copied (a copy of 456 bytes per answer).
    unsafe {
        std::ptr::addr_of_mut!((*place).l1).write(l1);
        std::ptr::addr_of_mut!((*place).l2).write(l2);
        std::ptr::addr_of_mut!((*place).real_count).write(real_count);
        let first = std::ptr::addr_of_mut!((*place).solutions).cast::<Solution>();
        for (i, &k) in order.iter().enumerate() {
            first.add(i).write(solutions[usize::from(k)]);
        }
    }
}

/// The positions of `solutions` in [`sort_solutions`]'s order.
fn canonical_order(solutions: &[Solution; 6]) -> [u8; 6] {
    // A sorting network of integer keys, each comparator a branch-free min and max in
    // registers: the order of six solutions at random joint points is unpredictable, and the
    // mispredicted branches of a comparison sort cost more than the rest of it. A key holds
    // the real flag, `Re(phi)`, the top 60 bits of `Im(phi)` and, in the last three bits, the
    // position. Should two keys agree but for the position (the same angle, at a
    // singularity), the full keys decide.
    let mut keys: [u128; 6] = std::array::from_fn(|i| order_key(solutions, i));
    for (i, j) in SIX_SORTER {
        let (a, b) = (keys[i], keys[j]);
        keys[i] = a.min(b);
        keys[j] = a.max(b);
    }
    let tie = (0..5).any(|k| keys[k] >> 3 == keys[k + 1] >> 3);
    if tie {
        stable_order(solutions)
    } else {
        keys.map(|k| (k & 7) as u8)
    }
}

/// [`canonical_order`] of solutions that come in pairs `(2k, 2k + 1)`, the pairs of
/// `real_pairs` real: with four real solutions, the real ones come first anyway (the top bit
/// of their keys), so the four and the other two are sorted apart, with 6 comparators
/// instead of 12 (the same order, tested).
#[inline]
fn canonical_order_of_pairs(solutions: &[Solution; 6], real_pairs: [bool; 3]) -> [u8; 6] {
    let complex_pair = match real_pairs {
        [false, true, true] => 0,
        [true, false, true] => 1,
        [true, true, false] => 2,
        _ => return canonical_order(solutions),
    };
    debug_assert!((0..6).all(|i| solutions[i].real == real_pairs[i / 2]));
    let (first, second) = ((complex_pair + 1) % 3, (complex_pair + 2) % 3);
    // The real ones' keys in 64 bits: `Re(phi)` but for its last three bits, which hold the
    // position (their `Im(phi)` is zero). Angles within 8 units in the last place of each
    // other count as a tie, which the full keys decide.
    let real_key = |i: usize| (ordered_bits(solutions[i].phi.re) & !7) | i as u64;
    // (An array built in place: `map` here is a call the compiler does not inline.)
    let mut real = [
        real_key(2 * first),
        real_key(2 * first + 1),
        real_key(2 * second),
        real_key(2 * second + 1),
    ];
    for (i, j) in FOUR_SORTER {
        let (a, b) = (real[i], real[j]);
        real[i] = a.min(b);
        real[j] = a.max(b);
    }
    let (a, b) = (
        order_key(solutions, 2 * complex_pair),
        order_key(solutions, 2 * complex_pair + 1),
    );
    let tie = (0..3).any(|k| real[k] >> 3 == real[k + 1] >> 3) || a >> 3 == b >> 3;
    if tie {
        return stable_order(solutions);
    }
    let position = |k: u64| (k & 7) as u8;
    [
        position(real[0]),
        position(real[1]),
        position(real[2]),
        position(real[3]),
        (a.min(b) & 7) as u8,
        (a.max(b) & 7) as u8,
    ]
}

/// The sort key of `solutions[i]`: the real flag (inverted, so real ones first), `Re(phi)`,
/// the top 60 bits of `Im(phi)` and, in the last three bits, the position.
#[inline(always)]
fn order_key(solutions: &[Solution; 6], i: usize) -> u128 {
    let x = &solutions[i];
    (u128::from(!x.real) << 127)
        | (u128::from(ordered_bits(x.phi.re)) << 63)
        | (u128::from(ordered_bits(x.phi.im) >> 1) & !7)
        | i as u128
}

/// An optimal sorting network for four elements: 5 comparators in 3 layers; elements that
/// end up adjacent are compared directly.
const FOUR_SORTER: [(usize, usize); 5] = [(0, 1), (2, 3), (0, 2), (1, 3), (1, 2)];

/// An optimal sorting network for six elements: 12 comparators in 5 layers (Knuth, TAOCP
/// vol. 3, sec. 5.3.4). Elements that end up adjacent are always compared directly, so the
/// network sees any tie.
const SIX_SORTER: [(usize, usize); 12] = [
    (0, 5),
    (1, 3),
    (2, 4),
    (1, 2),
    (3, 4),
    (0, 3),
    (2, 5),
    (0, 1),
    (2, 3),
    (4, 5),
    (1, 2),
    (3, 4),
];

/// The bits of `v` as an unsigned integer in [`f64::total_cmp`]'s order.
#[inline]
fn ordered_bits(v: f64) -> u64 {
    let bits = v.to_bits();
    // Negative values: every bit flipped (larger magnitudes first); others: the sign bit set.
    let negative = ((bits as i64) >> 63) as u64;
    bits ^ (negative >> 1) ^ (1 << 63)
}

/// [`sort_solutions`]'s order by the full keys (`Re(y)` last), equal keys in their order in
/// `solutions`: an insertion sort of indices.
fn stable_order(solutions: &[Solution; 6]) -> [u8; 6] {
    let before = |a: &Solution, b: &Solution| {
        b.real
            .cmp(&a.real)
            .then(a.phi.re.total_cmp(&b.phi.re))
            .then(a.phi.im.total_cmp(&b.phi.im))
            .then(a.y.re.total_cmp(&b.y.re))
            .is_lt()
    };
    let mut order = [0_u8, 1, 2, 3, 4, 5];
    for i in 1..6 {
        let mut j = i;
        while j > 0
            && before(
                &solutions[usize::from(order[j])],
                &solutions[usize::from(order[j - 1])],
            )
        {
            order.swap(j, j - 1);
            j -= 1;
        }
    }
    order
}

#[cfg(test)]
mod tests {
    use super::*;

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

    /// The network sorts every sequence of zeros and ones, so it sorts everything (the 0-1
    /// principle, Knuth 5.3.4).
    #[test]
    fn six_sorter_is_a_sorting_network() {
        for bits in 0_u32..64 {
            let mut v: [u32; 6] = std::array::from_fn(|i| (bits >> i) & 1);
            for (i, j) in SIX_SORTER {
                let (a, b) = (v[i], v[j]);
                (v[i], v[j]) = (a.min(b), a.max(b));
            }
            assert!(v.windows(2).all(|w| w[0] <= w[1]), "{bits:06b} gives {v:?}");
        }
    }

    fn solution(real: bool, phi: (f64, f64), y: f64) -> Solution {
        Solution {
            y: Complex64::new(y, 0.5),
            phi: Complex64::new(phi.0, phi.1),
            cos_phi: Complex64::new(1.0, 0.0),
            sin_phi: Complex64::new(0.0, 0.0),
            real,
        }
    }

    /// The network's order is the stable sort's by the full keys: at random joint points, and
    /// for the ties the short keys cannot tell apart (equal angles, signed zeros, angles one
    /// unit in the last place apart, `Im(phi)` in the dropped bits), where the full keys decide.
    #[test]
    fn canonical_order_is_the_stable_order_of_the_full_keys() {
        let d = Design::default();
        for k in 0..2000 {
            let (l1, l2) = (
                0.05 + 2.0 * ((k * 7919) % 2000) as f64 / 2000.0,
                0.3 + 0.0007 * k as f64,
            );
            let x = solve(&d, l1, l2).solutions;
            let mut reversed = x;
            reversed.reverse();
            for set in [x, reversed] {
                assert_eq!(canonical_order(&set), stable_order(&set), "{set:?}");
            }
        }
        let a = 1.25_f64;
        let next = f64::from_bits(a.to_bits() + 1);
        let tiny = f64::from_bits(1.0e-3_f64.to_bits() + 3);
        let sets = [
            [
                (true, (a, 0.0), 0.1),
                (true, (a, 0.0), -0.1),
                (false, (a, 0.2), 0.3),
                (false, (a, -0.2), 0.0),
                (true, (-a, 0.0), 0.0),
                (false, (PI, 0.1), 0.0),
            ],
            [
                (true, (0.0, 0.0), 0.2),
                (true, (-0.0, 0.0), 0.1),
                (false, (0.0, 1.0), 0.0),
                (false, (-0.0, -1.0), 0.0),
                (false, (PI, 2.0), 0.0),
                (false, (PI, -2.0), 0.0),
            ],
            [
                (true, (next, 0.0), 0.0),
                (true, (a, 0.0), 0.0),
                (false, (a, 1.0e-3), 0.0),
                (false, (a, tiny), 0.0),
                (false, (a, tiny), -1.0),
                (true, (a, 0.0), 1.0),
            ],
        ];
        for set in sets {
            let set = set.map(|(real, phi, y)| solution(real, phi, y));
            for rotation in 0..6 {
                let mut v = set;
                v.rotate_left(rotation);
                let want = stable_order(&v);
                assert_eq!(canonical_order(&v), want, "{v:?}");
                let mut sorted = v;
                sort_solutions(&mut sorted);
                assert_eq!(sorted, want.map(|k| v[usize::from(k)]));
            }
        }
    }

    /// With four real solutions in two of the three pairs, the real four and the complex two
    /// sorted apart give `canonical_order`'s order: four real solutions of random joint points
    /// and sets with ties (equal angles, signed zeros), each in all 24 orders, with the complex
    /// two in either order in each of the three pairs.
    #[test]
    fn four_real_solutions_sorted_apart_give_the_canonical_order() {
        let d = Design::default();
        let mut sets = Vec::new();
        for k in 0..400 {
            let (l1, l2) = (
                0.05 + 2.0 * ((k * 7919) % 400) as f64 / 400.0,
                0.3 + 0.003 * k as f64,
            );
            let x = solve(&d, l1, l2);
            if x.real_count == 4 {
                sets.push(x.solutions);
            }
        }
        assert!(sets.len() > 100);
        let a = 1.25_f64;
        for tied in [
            [
                (true, (a, 0.0), 0.1),
                (true, (a, 0.0), -0.1),
                (true, (-a, 0.0), 0.0),
                (true, (a, 0.0), 0.3),
                (false, (PI, 0.1), 0.0),
                (false, (PI, 0.1), 1.0),
            ],
            [
                (true, (0.0, 0.0), 0.2),
                (true, (-0.0, 0.0), 0.1),
                (true, (PI, 0.0), 0.0),
                (true, (-PI, 0.0), 0.0),
                (false, (0.0, 1.0), 0.0),
                (false, (-0.0, -1.0), 0.0),
            ],
        ] {
            sets.push(tied.map(|(real, phi, y)| solution(real, phi, y)));
        }
        let mut checked = 0;
        for set in &sets {
            let (real, complex): (Vec<Solution>, Vec<Solution>) = set.iter().partition(|x| x.real);
            assert_eq!((real.len(), complex.len()), (4, 2));
            for permutation in 0..24 {
                // The permutation's Lehmer code picks the real ones in turn.
                let mut left = real.clone();
                let mut code = permutation;
                let ordered: Vec<Solution> = (0..4)
                    .map(|i| {
                        let pick = code % (4 - i);
                        code /= 4 - i;
                        left.remove(pick)
                    })
                    .collect();
                for complex_pair in 0..3 {
                    for swap in [false, true] {
                        let mut v = [PLACEHOLDER; 6];
                        let mut reals = ordered.iter();
                        for (i, place) in v.iter_mut().enumerate() {
                            *place = if i / 2 == complex_pair {
                                complex[(i % 2) ^ usize::from(swap)]
                            } else {
                                *reals.next().unwrap()
                            };
                        }
                        let real_pairs = [0, 1, 2].map(|k| k != complex_pair);
                        assert_eq!(
                            canonical_order_of_pairs(&v, real_pairs),
                            canonical_order(&v),
                            "{v:?}"
                        );
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked > 10_000);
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

    /// Random designs and joint points: every pair that comes from a real root of the cubic
    /// beyond `[-1, 1]` (and not from a quadruple point's path) has exactly the shape
    /// `(j eta, c, j sigma)`, its angle is bit for bit [`angle_of`]'s, it solves the equations
    /// (paper eqs. 2-3) to rounding level, and it is the pair the complex path finds, to
    /// rounding. Pairs of that shape turn up at most points.
    #[test]
    fn real_roots_beyond_the_interval_give_pairs_of_imaginary_shape() {
        let mut rng = super::super::ulp_check::XorShift(0x1234_5678_9abc_def1);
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
