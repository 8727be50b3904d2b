//! Forward kinematics: all six complex solutions `(y, phi)` for given actuator lengths.
//!
//! Each root `psi = cos phi` of the cubic gives a pair of solutions `(y, c, s)` and
//! `(-y, c, -s)` in the algebraic unknowns `y, c = cos phi, s = sin phi`. The pair member is
//! built from whichever square root does not cancel (`1 - psi^2` or `P + Q psi`), refined by
//! Newton's method on the original equations, and converted to an angle on the branch where
//! `|c + j s| >= 1` (paper eq. 1).

use super::algebraic;
use super::cubic;
use super::design::{Design, Elimination};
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
    /// joint-space field, so the two always agree).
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
        Solution {
            y,
            phi: angle_of(c, s),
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
}

/// Checks that `(l1, l2)` are finite and non-negative.
pub fn check_lengths(l1: f64, l2: f64) -> Result<(), JointError> {
    for (name, value) in [("l1", l1), ("l2", l2)] {
        if !value.is_finite() {
            return Err(JointError::NotFinite { name, value });
        }
        if value < 0.0 {
            return Err(JointError::Negative { name, value });
        }
    }
    Ok(())
}

/// `phi = -j ln(c + j s)` on the branch with `|c + j s| >= 1` (paper eq. 1), `Re` in `(-pi, pi]`.
pub fn angle_of(c: Complex64, s: Complex64) -> Complex64 {
    let j = Complex64::i();
    let e = c + j * s;
    let modulus_sqr = e.norm_sqr();
    let phi = if modulus_sqr >= 1.0 {
        Complex64::new(e.arg(), -0.5 * modulus_sqr.ln())
    } else {
        // e^{-j phi} = c - j s has modulus >= 1 here: take its angle and negate.
        let f = c - j * s;
        Complex64::new(-f.arg(), 0.5 * f.norm_sqr().ln())
    };
    Complex64::new(wrap_angle(phi.re), phi.im)
}

/// Wraps an angle into `(-pi, pi]`.
pub fn wrap_angle(a: f64) -> f64 {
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
fn pair_member(e: &Elimination, psi: Complex64, real: bool) -> [Complex64; 3] {
    let mut w = 1.0 - psi * psi;
    let mut t = e.p + psi * e.q;
    if real {
        // Both are >= 0 for a real solution; clip rounding so the square roots stay real.
        w = Complex64::new(w.re.max(0.0), 0.0);
        t = Complex64::new(t.re.max(0.0), 0.0);
    }
    let u = e.r + psi * e.s;
    // Compare |w| / (1 + |psi|^2) with |t| / (|P| + |Q psi|), squared to avoid roots.
    let size_w = 1.0 + psi.norm_sqr();
    let size_t = e.p.abs() + e.q.abs() * psi.norm_sqr().sqrt();
    let (y, s) = if w.norm_sqr() * size_t * size_t >= t.norm_sqr() * size_w * size_w {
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

/// The six solutions of the forward kinematics at `(l1, l2)`, each polished to rounding level
/// on the original equations. Lengths should satisfy [`check_lengths`].
pub fn solve(design: &Design, l1: f64, l2: f64) -> ForwardKinematics {
    let e = design.elimination(l1, l2);
    let coefficients = e.cubic();
    let real_count = singular::real_count_of_cubic(coefficients);
    let mut roots = cubic::roots(coefficients);

    // The real solutions come from the two roots in [-1, 1] (there are exactly two when the
    // count is 4). Near the curve these can come out as a complex pair with a tiny imaginary
    // part: they are a real double root perturbed by rounding, so make them real.
    let mut real_root = [false; 3];
    if real_count == 4 {
        let distance_to_interval = |z: Complex64| z.im.abs() + (z.re.abs() - 1.0).max(0.0);
        let mut order = [0usize, 1, 2];
        order.sort_by(|&i, &j| {
            distance_to_interval(roots[i]).total_cmp(&distance_to_interval(roots[j]))
        });
        for &i in &order[..2] {
            roots[i] = Complex64::new(roots[i].re.clamp(-1.0, 1.0), 0.0);
            real_root[i] = true;
        }
    }

    let mut solutions = [Solution::from_algebraic(
        Complex64::default(),
        Complex64::new(1.0, 0.0),
        Complex64::default(),
        false,
    ); 6];
    for (k, (&psi, &real)) in roots.iter().zip(&real_root).enumerate() {
        let [y, c, s] = if real {
            let [y, c, s] = pair_member(&e, psi, true).map(|z| z.re);
            algebraic::polish(design, l1, l2, [y, c, s]).map(|v| Complex64::new(v, 0.0))
        } else {
            algebraic::polish(design, l1, l2, pair_member(&e, psi, false))
        };
        // The system is invariant under (y, s) -> (-y, -s): the partner needs no own polish.
        let first = Solution::from_algebraic(y, c, s, real);
        solutions[2 * k] = first;
        solutions[2 * k + 1] = Solution {
            y: -y,
            // e^{j phi} of the partner is c - j s = 1 / (c + j s): its angle is -phi.
            phi: Complex64::new(wrap_angle(-first.phi.re), -first.phi.im),
            cos_phi: c,
            sin_phi: -s,
            real,
        };
    }
    sort_solutions(&mut solutions);
    ForwardKinematics {
        l1,
        l2,
        solutions,
        real_count,
    }
}

/// The canonical order of solutions: real ones first, then by `Re(phi)`, `Im(phi)`, `Re(y)`.
pub fn sort_solutions(solutions: &mut [Solution; 6]) {
    // Insertion sort of six: cheaper than the general-purpose sort at this size.
    let before = |a: &Solution, b: &Solution| {
        b.real
            .cmp(&a.real)
            .then(a.phi.re.total_cmp(&b.phi.re))
            .then(a.phi.im.total_cmp(&b.phi.im))
            .then(a.y.re.total_cmp(&b.y.re))
            .is_lt()
    };
    for i in 1..6 {
        let mut j = i;
        while j > 0 && before(&solutions[j], &solutions[j - 1]) {
            solutions.swap(j, j - 1);
            j -= 1;
        }
    }
}
