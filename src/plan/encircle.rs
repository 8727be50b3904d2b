//! Nonsingular transitions: a loop inside R4 from the start around an enclosable quadruple
//! point and back the same way, verified by the tracker.

use super::region::{self, inside};
use super::{PlanError, real_indices};
use crate::model::singular::{self, QuadrupleKind, QuadruplePoint};
use crate::model::tracking::Tracker;
use crate::model::{Design, math};

/// A planned loop and its verification.
#[derive(Debug, Clone)]
pub struct LoopPlan {
    /// The quadruple point encircled.
    pub point: QuadruplePoint,
    /// Radius of the circle around it, m.
    pub radius: f64,
    /// Largest radius found with every dense sample real (the circle uses a safety factor).
    pub largest_radius: f64,
    /// The smallest radius the window shows ([`visible_radius`]); a smaller loop is returned
    /// verified but with a warning.
    pub visible_radius: f64,
    /// The closed joint polyline: start, approach, the circle once, back the same way, start.
    pub path: Vec<[f64; 2]>,
    /// Vertices of the approach from the start to the circle (start and circle point included).
    pub approach: Vec<[f64; 2]>,
    /// Number of vertices of the circle.
    pub circle_vertices: usize,
    /// Tracker's permutation around `path` (canonical solution indices at the start).
    pub permutation: [usize; 6],
    /// The two assembly modes (1..=4) the loop exchanges.
    pub swapped: [usize; 2],
    /// Tracker steps that had to be forced (0 for an accepted plan).
    pub forced_steps: usize,
    /// Tracker steps.
    pub steps: usize,
}

/// Human name of a quadruple point.
pub fn point_name(kind: QuadrupleKind) -> &'static str {
    match kind {
        QuadrupleKind::Lambda0 => "lambda_0",
        QuadrupleKind::LambdaPi => "lambda_pi",
    }
}

/// Pixels across the joint view of a 1080p window (its height, the joint view at most that).
pub const VIEW_PIXELS: f64 = 1080.0;

/// The smallest circle radius the window can show: a circle whose diameter is one pixel when
/// the default joint view (`render::frame::default_joint_range`) spans [`VIEW_PIXELS`].
pub fn visible_radius(design: &Design) -> f64 {
    let r = crate::render::frame::default_joint_range(design);
    0.5 * (r.x_max - r.x_min).max(r.y_max - r.y_min) / VIEW_PIXELS
}

impl LoopPlan {
    /// Whether the circle is smaller than the window can show ([`visible_radius`]).
    pub fn too_small_to_see(&self) -> bool {
        self.radius < self.visible_radius
    }
}

/// Vertices on the circle: enough that each chord stays within 0.2 % of the radius.
const CIRCLE_VERTICES: usize = 64;

/// Builds and verifies the loop around `point` from `start`; the result says which two modes
/// it swaps, whatever was asked.
pub fn loop_around(
    design: &Design,
    start: [f64; 2],
    point: QuadruplePoint,
) -> Result<LoopPlan, PlanError> {
    let name = point_name(point.kind);
    let c = [point.l1, point.l2];
    let scale = design.scale();
    let start_radius = (0.4 * scale).min(0.9 * c[0]).min(0.9 * c[1]);
    let failed = |why: String| PlanError::LoopFailed { point: name, why };
    let largest =
        region::largest_ring(design, c, start_radius).map_err(|tested| PlanError::TooThin {
            point: name,
            margin: point.margin,
            circles: tested.circles,
            largest: tested.largest,
            smallest: tested.smallest,
            visible: visible_radius(design),
        })?;
    let mut radius = 0.7 * largest;
    while !region::ring_ok(design, c, radius) {
        radius *= 0.8;
    }
    let spacing = region::spacing(design, c, radius / 64.0);
    // Attach the circle at the point facing the start, or at the next angles whose straight
    // segments stay inside; else search a path to the facing point. The first loop the
    // tracker follows without a forced step is taken (a straight approach can pass where
    // the complex pair's angle has a branch point, which the tracker cannot step over).
    let facing = math::atan2(start[1] - c[1], start[0] - c[0]);
    let at = |a: f64| [c[0] + radius * math::cos(a), c[1] + radius * math::sin(a)];
    let mut approaches: Vec<(f64, Vec<[f64; 2]>)> = (0..32_usize)
        .map(|k| {
            let step = std::f64::consts::TAU / 32.0 * k.div_ceil(2) as f64;
            if k % 2 == 0 {
                facing + step
            } else {
                facing - step
            }
        })
        .filter(|&a| region::segment_inside(design, start, at(a), &spacing))
        .map(|a| (a, vec![start, at(a)]))
        .take(8)
        .collect();
    if approaches.is_empty() {
        let searched =
            region::path_inside(design, start, at(facing), &spacing).ok_or_else(|| {
                failed(format!(
                    "no path inside R4 from ({:.4}, {:.4}) to the circle around {name} was found",
                    start[0], start[1]
                ))
            })?;
        approaches.push((facing, searched));
    }
    let mut last_error = None;
    let mut accepted = None;
    for (attach, approach) in approaches {
        let ring = region::circle(c, radius, CIRCLE_VERTICES, attach);
        let mut path = approach.clone();
        path.extend(ring.iter().skip(1).copied());
        path.push(ring[0]);
        path.extend(approach.iter().rev().skip(1).copied());
        if !region::polyline_inside(design, &path, &spacing) {
            last_error = Some("the loop leaves R4 between its vertices".to_string());
            continue;
        }
        debug_assert!(path.iter().all(|&p| inside(design, p)));
        let result = match Tracker::around_loop(*design, &path) {
            Ok(result) => result,
            Err(e) => {
                last_error = Some(e.to_string());
                continue;
            }
        };
        if result.forced_steps > 0 {
            last_error = Some(format!(
                "the tracker forced {} step(s) on every approach tried: the loop passes too close to a point where two solutions meet",
                result.forced_steps
            ));
            continue;
        }
        accepted = Some((approach, path, result));
        break;
    }
    let Some((approach, path, result)) = accepted else {
        return Err(failed(last_error.unwrap_or_default()));
    };
    let real = real_indices(&result.start);
    let moved: Vec<usize> = (0..real.len())
        .filter(|&m| result.permutation[real[m]] != real[m])
        .collect();
    let swapped = match moved.as_slice() {
        [m1, m2]
            if result.permutation[real[*m1]] == real[*m2]
                && result.permutation[real[*m2]] == real[*m1] =>
        {
            [m1 + 1, m2 + 1]
        }
        _ => {
            return Err(failed(format!(
                "the tracker found the permutation {:?} of the real modes, not a swap of two",
                real.iter()
                    .map(|&i| result.permutation[i])
                    .collect::<Vec<_>>()
            )));
        }
    };
    Ok(LoopPlan {
        point,
        radius,
        largest_radius: largest,
        visible_radius: visible_radius(design),
        path,
        approach,
        circle_vertices: CIRCLE_VERTICES,
        permutation: result.permutation,
        swapped,
        forced_steps: result.forced_steps,
        steps: result.steps,
    })
}

/// The enclosable quadruple points of a design.
pub fn enclosable(design: &Design) -> Vec<QuadruplePoint> {
    [singular::lambda_0(design), singular::lambda_pi(design)]
        .into_iter()
        .filter(|p| p.enclosable)
        .collect()
}
