//! Inverse kinematics (paper eqs. 2-3), the Jacobian `d(l1, l2)/d(y, phi)` and the
//! residuals of the original length equations for complex poses.

use super::design::Design;
use super::math;
use num_complex::Complex64;

/// Positions of the robot's joints for a real pose, in metres (paper Fig. 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Points {
    /// Base joint of actuator 1, `(a1, 0)`.
    pub a1: [f64; 2],
    /// Base joint of actuator 2, `(a2, 0)`.
    pub a2: [f64; 2],
    /// Pivot on the Y-axis slider, `(0, y)`.
    pub pivot: [f64; 2],
    /// Platform joint of actuator 1.
    pub b1: [f64; 2],
    /// Platform joint of actuator 2.
    pub b2: [f64; 2],
}

/// Joint points for the pose `(y, phi)`.
pub fn points(design: &Design, y: f64, phi: f64) -> Points {
    let (s, c) = math::sin_cos(phi);
    Points {
        a1: [design.a1, 0.0],
        a2: [design.a2, 0.0],
        pivot: [0.0, y],
        b1: [design.b1 * c, y + design.b1 * s],
        b2: [-design.b2 * c, y - design.b2 * s],
    }
}

/// Actuator lengths `(l1, l2)` of the pose `(y, phi)` (paper eqs. 2-3).
pub fn inverse(design: &Design, y: f64, phi: f64) -> (f64, f64) {
    let p = points(design, y, phi);
    let l1 = math::hypot(p.b1[0] - p.a1[0], p.b1[1] - p.a1[1]);
    let l2 = math::hypot(p.b2[0] - p.a2[0], p.b2[1] - p.a2[1]);
    (l1, l2)
}

/// The Jacobian `J = d(l1, l2)/d(y, phi)` as rows `[[dl1/dy, dl1/dphi], [dl2/dy, dl2/dphi]]`.
///
/// A row is zero where its actuator has zero length (the direction is undefined there).
pub fn jacobian(design: &Design, y: f64, phi: f64) -> [[f64; 2]; 2] {
    let (s, c) = math::sin_cos(phi);
    let (l1, l2) = inverse(design, y, phi);
    let Design { a1, a2, b1, b2 } = *design;
    let row = |l: f64, dy: f64, dphi: f64| {
        if l > 0.0 {
            [dy / l, dphi / l]
        } else {
            [0.0, 0.0]
        }
    };
    [
        row(l1, y + b1 * s, b1 * (a1 * s + y * c)),
        row(l2, y - b2 * s, -b2 * (a2 * s + y * c)),
    ]
}

/// `l1 l2 det J`: a polynomial in `(y, cos phi, sin phi)` whose zero set is the task-space
/// singularity curve (it has the sign of `det J` wherever both lengths are positive).
pub fn jacobian_det_numerator(design: &Design, y: f64, phi: f64) -> f64 {
    let (s, c) = math::sin_cos(phi);
    let Design { a1, a2, b1, b2 } = *design;
    -(y + b1 * s) * b2 * (a2 * s + y * c) - b1 * (a1 * s + y * c) * (y - b2 * s)
}

/// Relative residuals of the two squared length equations at a complex pose.
///
/// For `F1 = (b1 cos phi - a1)^2 + (y + b1 sin phi)^2 - l1^2` the residual is
/// `|F1| / ((b1 |cos phi| + |a1|)^2 + (|y| + b1 |sin phi|)^2 + l1^2)`: relative to the size of
/// the terms that enter the equation, so that rounding in evaluating it gives about `1e-16`
/// whatever the pose (a short actuator, `l ~ 0`, makes `F` a difference of O(1) terms; so do
/// complex angles with large `cos phi`). Likewise for `F2`.
pub fn relative_residuals(
    design: &Design,
    l1: f64,
    l2: f64,
    y: Complex64,
    phi: Complex64,
) -> [f64; 2] {
    let (c, s) = (phi.cos(), phi.sin());
    let Design { a1, a2, b1, b2 } = *design;
    let residual = |u: Complex64, v: Complex64, l: f64, size_u: f64, size_v: f64| {
        let f = u * u + v * v - l * l;
        f.norm() / (size_u * size_u + size_v * size_v + l * l).max(f64::MIN_POSITIVE)
    };
    let (nc, ns, ny) = (c.norm(), s.norm(), y.norm());
    [
        residual(
            b1 * c - a1,
            y + b1 * s,
            l1,
            b1 * nc + a1.abs(),
            ny + b1 * ns,
        ),
        residual(
            -b2 * c - a2,
            y - b2 * s,
            l2,
            b2 * nc + a2.abs(),
            ny + b2 * ns,
        ),
    ]
}
