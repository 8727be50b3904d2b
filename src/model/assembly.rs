//! Which assembly mode a real pose is in, and whether a motion changed it.
//!
//! Assembly modes have no global labels (encircling a quadruple point permutes them), so a
//! change is judged where it is well defined: at the starting joint lengths, by which real
//! solution the robot is in (paper section 4).

use super::design::Design;
use super::fk;
use super::tracking::Tracker;
use num_complex::Complex64;

/// Index, in the canonical order of [`fk::solve`] at the pose's own joint lengths, of the
/// solution closest to the real pose `(y, phi)`.
pub fn mode_index(design: &Design, y: f64, phi: f64) -> usize {
    let (l1, l2) = super::ik::inverse(design, y, phi);
    nearest(&fk::solve(design, l1, l2).solutions, y, phi)
}

/// Index of the solution closest to `(y, phi)`, comparing `(y, cos phi, sin phi)`.
pub fn nearest(solutions: &[fk::Solution; 6], y: f64, phi: f64) -> usize {
    let (s, c) = phi.sin_cos();
    let key = [
        Complex64::new(y, 0.0),
        Complex64::new(c, 0.0),
        Complex64::new(s, 0.0),
    ];
    let distance = |x: &fk::Solution| {
        let a = x.algebraic();
        (0..3).map(|i| (a[i] - key[i]).norm_sqr()).sum::<f64>()
    };
    (0..6)
        .min_by(|&a, &b| distance(&solutions[a]).total_cmp(&distance(&solutions[b])))
        .unwrap_or(0)
}

/// Whether a robot that went from pose `start` to pose `end` changed assembly mode.
///
/// At one joint point this is plain: the end pose is another real solution than the start pose
/// (paper section 4). When the end lengths differ from the start lengths (a PD controller
/// leaves a small steady-state error, or the motion is not closed), the end pose is first
/// carried back to the start lengths along the straight joint-space segment by the tracker,
/// then compared.
pub fn changed_between(design: &Design, start: (f64, f64), end: (f64, f64)) -> bool {
    let (l1, l2) = super::ik::inverse(design, end.0, end.1);
    let mut tracker = Tracker::new(*design, l1, l2);
    let i = nearest(tracker.solutions(), end.0, end.1);
    let (s1, s2) = super::ik::inverse(design, start.0, start.1);
    tracker.move_to(s1, s2);
    let carried = tracker.solutions()[i];
    let canonical = fk::solve(design, s1, s2).solutions;
    nearest(&canonical, carried.y.re, carried.phi.re) != nearest(&canonical, start.0, start.1)
}
