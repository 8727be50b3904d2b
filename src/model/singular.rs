//! Singularities: the cubic's discriminant and the real-solution count in joint space, the
//! task-space curves `det J = 0`, their image in the joint plane (the boundary of R4), and the
//! quadruple points lambda_0 and lambda_pi with whether a real loop can encircle them.

use super::design::Design;
use super::ik;
use serde::Serialize;

/// Discriminant of `c3 x^3 + c2 x^2 + c1 x + c0`: positive for three distinct real roots,
/// negative for one real root and a complex pair.
#[inline]
pub fn discriminant([a, b, c, d]: [f64; 4]) -> f64 {
    18.0 * a * b * c * d - 4.0 * b * b * b * d + b * b * c * c
        - 4.0 * a * c * c * c
        - 27.0 * a * a * d * d
}

/// Number of real solutions of the forward kinematics (0 or 4) from the cubic's
/// coefficients, without computing roots.
///
/// With `psi = (t - 1)/(t + 1)` the roots in `(-1, 1)` become positive roots in `t`; the
/// transformed cubic has coefficients `[f(1), g2, g1, f(-1)]` where `f(+-1) <= 0`, so by
/// Descartes' rule (exact when all roots are real) two roots lie in `(-1, 1)` exactly when the
/// discriminant is positive and `g1 > 0` or `g2 > 0` (docs/model.md, "The model and its
/// assumptions", "Real or not").
#[inline]
pub fn real_count_of_cubic(c: [f64; 4]) -> u8 {
    let [c3, c2, c1, c0] = c;
    let g1 = 3.0 * c3 - c2 - c1 + 3.0 * c0;
    let g2 = -3.0 * c3 - c2 + c1 + 3.0 * c0;
    if discriminant(c) > 0.0 && (g1 > 0.0 || g2 > 0.0) {
        4
    } else {
        0
    }
}

/// Number of real assembly modes (0 or 4) at joint lengths `(l1, l2)`.
#[inline]
pub fn real_count(design: &Design, l1: f64, l2: f64) -> u8 {
    real_count_of_cubic(design.elimination(l1, l2).cubic())
}

/// Which quadruple point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum QuadrupleKind {
    /// Four solutions meet at `y = 0, phi = 0`.
    Lambda0,
    /// Four solutions meet at `y = 0, phi = pi`.
    LambdaPi,
}

/// A quadruple point of the joint space and whether it can be encircled by a real loop.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct QuadruplePoint {
    /// Which point this is.
    #[serde(skip)]
    pub kind: QuadrupleKind,
    /// Actuator length l1 at the point.
    pub l1: f64,
    /// Actuator length l2 at the point.
    pub l2: f64,
    /// Whether the point lies inside R4 (not on its boundary), so that a loop of real
    /// configurations can encircle it and swap assembly modes.
    pub enclosable: bool,
    /// `2|Q| - S^2` with the sign of Q that this point needs: positive exactly when
    /// `enclosable`; its size says how deep inside R4 the point sits.
    pub margin: f64,
}

/// The quadruple point `lambda_0 = (|b1 - a1|, |b2 + a2|)`.
///
/// Near `psi = 1` the cubic is `f(1 - u) = f(1) - f'(1) u + h u^2 + ...` with `f(1) = -(R+S)^2`,
/// which vanishes, with `f'(1)`, at the point itself; `h = -(2Q + S^2)` there. For `h > 0` one
/// local root lies inside `(-1, 1)` on every side, and the third root, `-1 - S^2/Q`, lies inside
/// too exactly when `-2Q > S^2`: then every nearby joint point has four real solutions. For
/// `h < 0` the nearby R4 is a wedge with its corner at the point, which is on the boundary.
pub fn lambda_0(design: &Design) -> QuadruplePoint {
    let e = design.elimination(0.0, 0.0);
    let margin = -2.0 * e.q - e.s * e.s;
    QuadruplePoint {
        kind: QuadrupleKind::Lambda0,
        l1: (design.b1 - design.a1).abs(),
        l2: (design.b2 + design.a2).abs(),
        enclosable: margin > 0.0,
        margin,
    }
}

/// The quadruple point `lambda_pi = (|a1 + b1|, |b2 - a2|)`.
///
/// The mirror of [`lambda_0`] at `psi = -1`: `h = 2Q - S^2`, third root `1 - S^2/Q`, so the
/// point is inside R4 exactly when `2Q > S^2`, i.e. `4 b1 b2 (a1 - a2)(b1 + b2) >
/// (a1 b1 + a2 b2)^2`. So `a1 > a2` is necessary but not sufficient (the paper's rule of thumb).
pub fn lambda_pi(design: &Design) -> QuadruplePoint {
    let e = design.elimination(0.0, 0.0);
    let margin = 2.0 * e.q - e.s * e.s;
    QuadruplePoint {
        kind: QuadrupleKind::LambdaPi,
        l1: (design.a1 + design.b1).abs(),
        l2: (design.b2 - design.a2).abs(),
        enclosable: margin > 0.0,
        margin,
    }
}

/// A polyline of real poses `(phi, y)` on the task-space singularity curve `det J = 0`.
pub type TaskCurve = Vec<[f64; 2]>;

/// The task-space singularity curves `det J = 0`, sampled with `samples` values of phi over
/// `(-pi, pi]`.
///
/// `l1 l2 det J = -(b1 + b2) [cos phi y^2 + S sin phi y - (Q/2) sin^2 phi]` is a quadratic in
/// `y` for each phi, so each branch is `y = sin phi (-S +- sqrt(S^2 + 2 Q cos phi)) / (2 cos phi)`
/// (written without cancellation); phi runs where `S^2 + 2 Q cos phi >= 0`.
pub fn task_space_curves(design: &Design, samples: usize) -> Vec<TaskCurve> {
    let e = design.elimination(0.0, 0.0);
    let (q, s_coef) = (e.q, e.s);
    let mut curves: Vec<TaskCurve> = Vec::new();
    for sign in [1.0_f64, -1.0] {
        let mut current: TaskCurve = Vec::new();
        for i in 0..=samples {
            let phi =
                -std::f64::consts::PI + 2.0 * std::f64::consts::PI * i as f64 / samples as f64;
            let (s, c) = phi.sin_cos();
            let disc = s_coef * s_coef + 2.0 * q * c;
            if disc < 0.0 {
                if current.len() > 1 {
                    curves.push(std::mem::take(&mut current));
                }
                current.clear();
                continue;
            }
            // Roots of c y^2 + S s y - (Q/2) s^2 = 0: y = s (-S + sign sqrt(d)) / (2c), or the
            // same root as -Q s / (-S - sign sqrt(d)); take whichever form does not cancel.
            let root = disc.sqrt();
            let (plus, minus) = (-s_coef + sign * root, -s_coef - sign * root);
            let y = if minus.abs() >= plus.abs() {
                -q * s / minus
            } else {
                s * plus / (2.0 * c)
            };
            if !y.is_finite() || y.abs() > 1e3 * design.scale() {
                if current.len() > 1 {
                    curves.push(std::mem::take(&mut current));
                }
                current.clear();
                continue;
            }
            current.push([phi, y]);
        }
        if current.len() > 1 {
            curves.push(current);
        }
    }
    curves
}

/// The boundary of R4 in the joint plane: the image of [`task_space_curves`] under the
/// inverse kinematics, as polylines of `(l1, l2)`.
pub fn joint_space_curves(design: &Design, samples: usize) -> Vec<Vec<[f64; 2]>> {
    task_space_curves(design, samples)
        .into_iter()
        .map(|curve| {
            curve
                .into_iter()
                .map(|[phi, y]| {
                    let (l1, l2) = ik::inverse(design, y, phi);
                    [l1, l2]
                })
                .collect()
        })
        .collect()
}
