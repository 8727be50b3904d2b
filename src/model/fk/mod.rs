//! Forward kinematics: all six complex solutions `(y, phi)` for given actuator lengths.
//!
//! Each root `psi = cos phi` of the cubic gives a pair of solutions `(y, c, s)` and
//! `(-y, c, -s)` in the algebraic unknowns `y, c = cos phi, s = sin phi`. The pair member is
//! built from whichever square root does not cancel (`1 - psi^2` or `P + Q psi`), refined by
//! Newton's method on the original equations, and converted to an angle on the branch where
//! `|c + j s| >= 1` (paper eq. 1).
//!
//! Split by job: `pairs` makes a root's pair member (from the root's square roots, and
//! for a real root beyond `[-1, 1]` in the imaginary shape), `angles` turns algebraic points
//! into angles, `near` polishes and chooses the solutions next to a quadruple point, and
//! `order` puts the six into the canonical order. [`solve`], here, ties them together.

mod angles;
mod near;
mod order;
mod pairs;

pub use angles::{angle_of, wrap_angle};
use angles::{real_angle, three_angles};
use near::solve_near_quadruple;
use order::in_canonical_order;
pub use order::sort_solutions;
pub(super) use order::write_in_canonical_order;
pub use pairs::complex_sqrt;
pub(super) use pairs::has_imaginary_shape;
use pairs::{imaginary_pair_member, pair_member, real_pair_member};

use super::algebraic;
use super::cubic;
use super::design::Design;
use super::quadruple;
use super::singular;
use num_complex::Complex64;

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

/// An unused slot value, overwritten before any solution is returned.
pub(super) const PLACEHOLDER: Solution = Solution {
    y: Complex64::new(0.0, 0.0),
    phi: Complex64::new(0.0, 0.0),
    cos_phi: Complex64::new(1.0, 0.0),
    sin_phi: Complex64::new(0.0, 0.0),
    real: false,
};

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
