//! The singularity curves of the joint and the task space as pixel polylines, traced from the
//! model (`model::singular::task_space_curves`, and its image under the inverse kinematics) for
//! vector figures: sampled finely in phi, then thinned to what stays within
//! [`TOLERANCE`] pixels of the dense polyline, so they look smooth at 10x zoom.

use super::super::axes::Mapping;
use crate::model::{Design, singular};

/// Samples of phi over `(-pi, pi]` per branch before thinning.
pub const SAMPLES: usize = 8192;

/// The thinned polyline stays within this many pixels of the dense one (0.2 px at 10x zoom).
pub const TOLERANCE: f32 = 0.02;

/// The joint-space curves (the boundary of R4) of `design` under `map`, in target pixels. A
/// quadruple point that can be encircled is an isolated point of the curve (the field shader
/// shows it as a dot inside its marker); it comes as a dot here too (a polyline of length
/// 0.01 px, which round caps make a disc of the stroke's width).
pub fn joint(design: &Design, map: &Mapping) -> Vec<Vec<[f32; 2]>> {
    let curves = singular::joint_space_curves(design, SAMPLES);
    let mut lines = to_pixels(&curves, map, &[]);
    for q in [singular::lambda_0(design), singular::lambda_pi(design)] {
        let p = map.to_px(q.l1, q.l2);
        if q.enclosable && map.rect.contains(p) {
            lines.push(vec![p, [p[0] + 0.01, p[1]]]);
        }
    }
    lines
}

/// The task-space curves `det J = 0` of `design` under `map`, in target pixels, with the parts
/// within `hidden` (centre, radius in pixels) left out, as the field shader leaves them out
/// under the quadruple points' markers.
pub fn task(design: &Design, map: &Mapping, hidden: &[([f32; 2], f32)]) -> Vec<Vec<[f32; 2]>> {
    let curves = singular::task_space_curves(design, SAMPLES);
    to_pixels(&curves, map, hidden)
}

/// Maps each curve to pixels, breaks it at non-finite and hidden points and at jumps of more
/// than a plot's size (a branch running off to infinity), and thins each piece.
fn to_pixels(
    curves: &[Vec<[f64; 2]>],
    map: &Mapping,
    hidden: &[([f32; 2], f32)],
) -> Vec<Vec<[f32; 2]>> {
    let jump = 2.0 * map.rect.w.max(map.rect.h);
    let mut out = Vec::new();
    for curve in curves {
        let mut piece: Vec<[f32; 2]> = Vec::new();
        for q in curve {
            let p = map.to_px(q[0], q[1]);
            let visible = p.iter().all(|v| v.is_finite())
                && !hidden
                    .iter()
                    .any(|(c, r)| (p[0] - c[0]).hypot(p[1] - c[1]) < *r);
            let far = piece
                .last()
                .is_some_and(|l| (p[0] - l[0]).hypot(p[1] - l[1]) > jump);
            if !visible || far {
                flush(&mut piece, &mut out);
            }
            if visible {
                piece.push(p);
            }
        }
        flush(&mut piece, &mut out);
    }
    out
}

fn flush(piece: &mut Vec<[f32; 2]>, out: &mut Vec<Vec<[f32; 2]>>) {
    if piece.len() > 1 {
        out.push(thin(piece, TOLERANCE));
    }
    piece.clear();
}

/// Ramer-Douglas-Peucker: the fewest points of `points` (first and last kept) whose polyline
/// stays within `tolerance` of every dropped point.
pub fn thin(points: &[[f32; 2]], tolerance: f32) -> Vec<[f32; 2]> {
    if points.len() < 3 {
        return points.to_vec();
    }
    let mut keep = vec![false; points.len()];
    keep[0] = true;
    keep[points.len() - 1] = true;
    let mut stack = vec![(0, points.len() - 1)];
    while let Some((i, j)) = stack.pop() {
        let (a, b) = (points[i], points[j]);
        let (mut worst, mut at) = (0.0_f32, i);
        for (k, p) in points.iter().enumerate().take(j).skip(i + 1) {
            let d = distance_to_segment(*p, a, b);
            if d > worst {
                (worst, at) = (d, k);
            }
        }
        if worst > tolerance {
            keep[at] = true;
            stack.push((i, at));
            stack.push((at, j));
        }
    }
    points
        .iter()
        .zip(keep)
        .filter_map(|(p, k)| k.then_some(*p))
        .collect()
}

/// Distance from `p` to the segment `a`-`b`.
pub fn distance_to_segment(p: [f32; 2], a: [f32; 2], b: [f32; 2]) -> f32 {
    let d = [b[0] - a[0], b[1] - a[1]];
    let len2 = d[0] * d[0] + d[1] * d[1];
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p[0] - a[0] - t * d[0]).hypot(p[1] - a[1] - t * d[1])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thinning_keeps_the_polyline_within_tolerance() {
        let dense: Vec<[f32; 2]> = (0..=1000)
            .map(|i| {
                let t = i as f32 / 1000.0 * std::f32::consts::PI;
                [100.0 * t.cos(), 100.0 * t.sin()]
            })
            .collect();
        let thin = thin(&dense, 0.05);
        assert!(thin.len() < 200, "{}", thin.len());
        assert_eq!(thin.first(), dense.first());
        assert_eq!(thin.last(), dense.last());
        for p in &dense {
            let d = thin
                .windows(2)
                .map(|w| distance_to_segment(*p, w[0], w[1]))
                .fold(f32::INFINITY, f32::min);
            assert!(d <= 0.05 + 1e-4, "{d}");
        }
    }
}
