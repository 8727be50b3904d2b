//! [`Frame`]: the plain description of one picture. Built by the CLI or the app from the
//! model's state; the renderer reads it and knows nothing else about the world.

use super::palette::Theme;
pub use crate::camera::CylinderCamera;
use crate::model::dynamics::Sample;
use crate::model::{Design, Solution, fk, ik, singular};

/// An axis-aligned rectangle of a data plane: `x` from `x_min` to `x_max` (left to right) and
/// `y` from `y_min` to `y_max` (bottom to top).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range2 {
    /// Left edge.
    pub x_min: f64,
    /// Right edge.
    pub x_max: f64,
    /// Bottom edge.
    pub y_min: f64,
    /// Top edge.
    pub y_max: f64,
}

impl Range2 {
    /// `[x_min, x_max, y_min, y_max]` in `f32`, as the field shaders' `range` uniforms take it.
    pub fn to_f32(&self) -> [f32; 4] {
        [self.x_min, self.x_max, self.y_min, self.y_max].map(|v| v as f32)
    }

    /// The rectangle `[x_min, x_max] x [y_min, y_max]`.
    pub const fn new(x_min: f64, x_max: f64, y_min: f64, y_max: f64) -> Self {
        Range2 {
            x_min,
            x_max,
            y_min,
            y_max,
        }
    }

    /// Width in data units.
    pub fn width(&self) -> f64 {
        self.x_max - self.x_min
    }

    /// Height in data units.
    pub fn height(&self) -> f64 {
        self.y_max - self.y_min
    }

    /// Whether both spans are finite and positive.
    pub fn is_valid(&self) -> bool {
        [self.x_min, self.x_max, self.y_min, self.y_max]
            .iter()
            .all(|v| v.is_finite())
            && self.width() > 0.0
            && self.height() > 0.0
    }

    /// This rectangle grown along one axis so that one data unit spans as many pixels
    /// horizontally as vertically on a `width_px` x `height_px` plot (equal aspect); it grows
    /// about its centre, or away from its minimum corner with [`Anchor::Min`].
    pub fn fit_aspect(&self, width_px: f32, height_px: f32, anchor: Anchor) -> Range2 {
        if !(width_px > 0.0 && height_px > 0.0) {
            return *self;
        }
        let want = f64::from(width_px) / f64::from(height_px);
        let have = self.width() / self.height();
        let (cx, cy) = (
            0.5 * (self.x_min + self.x_max),
            0.5 * (self.y_min + self.y_max),
        );
        if have < want {
            let span = self.height() * want;
            let x0 = match anchor {
                Anchor::Centre => cx - 0.5 * span,
                Anchor::Min => self.x_min,
            };
            Range2::new(x0, x0 + span, self.y_min, self.y_max)
        } else {
            let span = self.width() / want;
            let y0 = match anchor {
                Anchor::Centre => cy - 0.5 * span,
                Anchor::Min => self.y_min,
            };
            Range2::new(self.x_min, self.x_max, y0, y0 + span)
        }
    }
}

/// Which point of a rectangle stays put when [`Range2::fit_aspect`] widens it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Anchor {
    /// The centre (for planes centred on 0, like the complex y plane).
    Centre,
    /// The minimum corner (for the joint plane, which starts near zero length).
    Min,
}

/// The data rectangle a view shows and whether it is widened to equal aspect.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewRange {
    /// The rectangle that must be visible.
    pub range: Range2,
    /// Grow `range` (about its centre) so that both axes have the same scale. Without it the
    /// rectangle fills the plot exactly.
    pub equal_aspect: bool,
}

impl ViewRange {
    /// The rectangle shown on a `width_px` x `height_px` plot: `range`, grown to equal aspect
    /// (see [`Range2::fit_aspect`]) when `equal_aspect` asks for it.
    pub fn shown(&self, width_px: f32, height_px: f32, anchor: Anchor) -> Range2 {
        if self.equal_aspect {
            self.range.fit_aspect(width_px, height_px, anchor)
        } else {
            self.range
        }
    }
}

/// What each view shows of its plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewRanges {
    /// Joint space: `x = l1`, `y = l2`, metres.
    pub joint: ViewRange,
    /// Task space: `phi` always spans `[-pi, pi]`; this is the span of `y`, metres.
    pub task_y: [f64; 2],
    /// The complex `y` plane: `x = Re y`, `y = Im y`, metres.
    pub y_plane: ViewRange,
    /// The robot's plane (x right, y up, metres). The robot view always shows it at equal
    /// aspect, grown where needed so the drawn poses stay inside; keep it fixed while the robot
    /// moves so the picture does not zoom.
    pub robot: Range2,
    /// The design map: `x = a1`, `y = a2`, metres; widened about its centre to equal aspect.
    pub design_map: ViewRange,
}

impl ViewRanges {
    /// Ranges that frame the design well: both quadruple points with the part of R4 around
    /// them in joint space, the task-space curves, and the solutions in the y plane.
    pub fn for_design(design: &Design, solutions: &[Solution; 6]) -> ViewRanges {
        let scale = design.scale();
        ViewRanges {
            joint: ViewRange {
                range: default_joint_range(design),
                equal_aspect: true,
            },
            task_y: [-2.0 * scale, 2.0 * scale],
            y_plane: ViewRange {
                range: fit_y_plane(solutions, scale),
                equal_aspect: true,
            },
            robot: fit_robot(design, solutions),
            design_map: ViewRange {
                range: default_design_map_range(design),
                equal_aspect: true,
            },
        }
    }
}

/// A square of the `(a1, a2)` plane centred on the origin: `[-2, 2]` times the larger platform
/// length (the map's regions scale with `b1, b2`), grown where needed so that the design lies
/// well inside. It depends on `a1, a2` only when they fall outside, so dragging the design
/// about inside the map does not reframe it.
pub fn default_design_map_range(design: &Design) -> Range2 {
    let b = design.b1.max(design.b2);
    let a = design.a1.abs().max(design.a2.abs());
    let mut half = 2.0 * b;
    if a > 0.9 * half {
        // A round number of platform lengths above 1.25 |a|.
        half = (1.25 * a / b).ceil() * b;
    }
    Range2::new(-half, half, -half, half)
}

/// A rectangle of the robot's plane that holds the base joints, the slider's origin and every
/// real assembly mode of `solutions` (pivot and both platform joints), with a margin of 6 % of
/// the design's scale; without a real mode, the platform's reach around the origin.
pub fn fit_robot(design: &Design, solutions: &[Solution; 6]) -> Range2 {
    let scale = design.scale();
    let reach = design.b1.max(design.b2);
    let mut points = vec![[design.a1, 0.0], [design.a2, 0.0], [0.0, 0.0]];
    for s in solutions.iter().filter(|s| s.real) {
        let p = ik::points(design, s.y.re, s.phi.re);
        points.extend([p.pivot, p.b1, p.b2]);
    }
    if points.len() == 3 {
        points.extend([[-reach, -reach], [reach, reach]]);
    }
    let bounds = bounds_of(&points);
    let pad = 0.06 * scale;
    // At least the platform's reach above and below the base, so that a pose near y = 0 does
    // not fill the panel edge to edge.
    Range2::new(
        bounds.x_min - pad,
        bounds.x_max + pad,
        bounds.y_min.min(-0.5 * reach) - pad,
        bounds.y_max.max(0.5 * reach) + pad,
    )
}

/// The smallest rectangle holding every finite point of `points` (the unit square about the
/// origin when there is none).
pub fn bounds_of(points: &[[f64; 2]]) -> Range2 {
    let mut r = Range2::new(
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for p in points
        .iter()
        .filter(|p| p[0].is_finite() && p[1].is_finite())
    {
        r.x_min = r.x_min.min(p[0]);
        r.x_max = r.x_max.max(p[0]);
        r.y_min = r.y_min.min(p[1]);
        r.y_max = r.y_max.max(p[1]);
    }
    if r.x_min > r.x_max {
        return Range2::new(-0.5, 0.5, -0.5, 0.5);
    }
    r
}

/// A square of the joint plane from near 0 to well beyond the farther quadruple point: R4 is a
/// band along the diagonal `l1 ~ l2`, and both lambda points and the curve's corners near them
/// are what a student looks at.
pub fn default_joint_range(design: &Design) -> Range2 {
    let Design { a1, a2, b1, b2 } = *design;
    let lambda = [
        (b1 - a1).abs(),
        (b2 + a2).abs(),
        (a1 + b1).abs(),
        (b2 - a2).abs(),
    ];
    let far = lambda.iter().fold(0.0_f64, |m, v| m.max(*v));
    let hi = 1.45 * far + 0.25 * design.scale();
    Range2::new(0.0, hi, 0.0, hi)
}

/// A point inside R4 near the quadruple point that can be encircled (or, where neither can,
/// the joint point of a generic real pose), so that the default picture shows what matters.
///
/// Of 16 points on a circle around the quadruple point, the one whose own neighbourhood lies
/// most inside R4 (most of 12 points on a small ring around it have four real solutions) wins,
/// so the default point keeps clear of the singularity curve.
pub fn default_joint_point(design: &Design) -> [f64; 2] {
    use std::f64::consts::{FRAC_PI_2, TAU};
    let scale = design.scale();
    let (r, probe) = (0.25 * scale, 0.12 * scale);
    let inside =
        |l1: f64, l2: f64| l1 > 0.0 && l2 > 0.0 && singular::real_count(design, l1, l2) == 4;
    for q in [singular::lambda_pi(design), singular::lambda_0(design)] {
        if !q.enclosable {
            continue;
        }
        let mut best: Option<([f64; 2], usize)> = None;
        for k in 0..16 {
            let a = -FRAC_PI_2 + TAU * f64::from(k) / 16.0;
            let (l1, l2) = (q.l1 + r * a.cos(), q.l2 + r * a.sin());
            if !inside(l1, l2) {
                continue;
            }
            let depth = (0..12)
                .filter(|&j| {
                    let b = TAU * f64::from(j) / 12.0;
                    inside(l1 + probe * b.cos(), l2 + probe * b.sin())
                })
                .count();
            if best.is_none_or(|(_, d)| depth > d) {
                best = Some(([l1, l2], depth));
            }
        }
        if let Some((point, _)) = best {
            return point;
        }
    }
    let (l1, l2) = ik::inverse(design, 0.8 * scale, 0.4);
    [l1, l2]
}

/// A square about 0 of the complex y plane that holds all six solutions with a margin of at
/// least a quarter, its half side a round number ([`round_up`]): a small change of the design
/// or the joints leaves it (and the y plane's cached ground) as it is.
pub fn fit_y_plane(solutions: &[Solution; 6], scale: f64) -> Range2 {
    let reach = solutions
        .iter()
        .map(|s| s.y.re.abs().max(s.y.im.abs()))
        .filter(|v| v.is_finite())
        .fold(0.5 * scale, f64::max);
    let half = round_up(1.25 * reach);
    Range2::new(-half, half, -half, half)
}

/// The smallest of 1, 1.25, 1.5, 2, 2.5, 3, 4, 5, 6, 8 times a power of ten that is at least
/// `v` (`v` itself where it is not a positive finite number).
pub fn round_up(v: f64) -> f64 {
    const STEPS: [f64; 10] = [1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0];
    if !(v.is_finite() && v > 0.0) {
        return v;
    }
    let decade = 10f64.powf(v.log10().floor());
    STEPS
        .iter()
        .chain(&[10.0])
        .map(|m| m * decade)
        // The decade from log10 may be off by a rounding: take the first step that holds v.
        .find(|&c| c >= v * (1.0 - 1e-12))
        .unwrap_or(v)
}

/// Everything one picture shows. Plain data: no GPU types.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// The robot's design.
    pub design: Design,
    /// The current joint point `(l1, l2)`, metres.
    pub joints: [f64; 2],
    /// The six solutions, tracked: index `i` is the same continuously varying solution from
    /// frame to frame, and is drawn in colour `i` in every view.
    pub solutions: [Solution; 6],
    /// Index (0..6) of the selected solution, the one the robot view shows.
    pub selected: usize,
    /// Joint points visited so far, oldest first.
    pub trail: Vec<[f64; 2]>,
    /// The PD controller's current reference `(l1, l2)`, when the dynamics run.
    pub reference: Option<[f64; 2]>,
    /// The reference path (the keyframes joined), drawn faintly in joint space.
    pub reference_path: Vec<[f64; 2]>,
    /// Recorded dynamics samples, for the time plots.
    pub samples: Vec<Sample>,
    /// Current simulation time, s, when there is one.
    pub time: Option<f64>,
    /// Dark or light.
    pub theme: Theme,
    /// What each view shows of its plane.
    pub ranges: ViewRanges,
    /// The phi cylinder's camera.
    pub camera: CylinderCamera,
    /// Draw the other real assembly modes faintly behind the selected one in the robot view.
    pub ghosts: bool,
    /// A line of text shown at the top right of the picture.
    pub caption: Option<String>,
    /// Draw the joint view bare: only the field over exactly `ranges.joint.range` (no equal
    /// aspect, no margins, axes, labels or markers), R4 and the rest in these two colours.
    pub bare: Option<BareColours>,
}

/// The two colours of a bare joint field, as sRGB bytes (they come out exactly).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BareColours {
    /// Pixels with four real solutions.
    pub inside: [u8; 3],
    /// Pixels with none.
    pub outside: [u8; 3],
}

impl Frame {
    /// A frame at joint point `(l1, l2)` with the solutions of [`fk::solve`], solution 0
    /// selected, default ranges and the dark theme.
    pub fn at_joints(design: Design, l1: f64, l2: f64) -> Frame {
        let solutions = fk::solve(&design, l1, l2).solutions;
        Frame::with_solutions(design, [l1, l2], solutions)
    }

    /// A frame with the given (tracked) solutions, solution 0 selected, default ranges.
    pub fn with_solutions(design: Design, joints: [f64; 2], solutions: [Solution; 6]) -> Frame {
        Frame {
            design,
            joints,
            solutions,
            selected: 0,
            trail: Vec::new(),
            reference: None,
            reference_path: Vec::new(),
            samples: Vec::new(),
            time: None,
            theme: Theme::Dark,
            ranges: ViewRanges::for_design(&design, &solutions),
            camera: CylinderCamera::default(),
            ghosts: true,
            caption: None,
            bare: None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fit_aspect_grows_the_short_side() {
        let r = Range2::new(0.0, 2.0, 0.0, 2.0).fit_aspect(200.0, 100.0, Anchor::Centre);
        assert_eq!(r, Range2::new(-1.0, 3.0, 0.0, 2.0));
        let r = Range2::new(0.0, 2.0, 0.0, 2.0).fit_aspect(100.0, 200.0, Anchor::Centre);
        assert_eq!(r, Range2::new(0.0, 2.0, -1.0, 3.0));
        let r = Range2::new(0.0, 2.0, 0.0, 2.0).fit_aspect(200.0, 100.0, Anchor::Min);
        assert_eq!(r, Range2::new(0.0, 4.0, 0.0, 2.0));
    }

    #[test]
    fn camera_orbit_and_zoom_stay_in_range() {
        let mut c = CylinderCamera::default();
        c.orbit(10.0, 5.0);
        assert!(c.yaw > -std::f32::consts::PI && c.yaw <= std::f32::consts::PI);
        assert_eq!(c.pitch, CylinderCamera::PITCH_LIMIT);
        c.orbit(f32::NAN, -100.0);
        assert_eq!(c.pitch, -CylinderCamera::PITCH_LIMIT);
        c.zoom_by(1e9);
        assert_eq!(c.zoom, CylinderCamera::ZOOM_MAX);
        c.zoom_by(-1.0);
        assert_eq!(c.zoom, CylinderCamera::ZOOM_MAX);
        let bad = CylinderCamera {
            yaw: f32::INFINITY,
            pitch: f32::NAN,
            zoom: 0.0,
        };
        let s = bad.sanitized();
        assert_eq!(s.yaw, CylinderCamera::default().yaw);
        assert_eq!(s.pitch, CylinderCamera::default().pitch);
        assert_eq!(s.zoom, CylinderCamera::ZOOM_MIN);
    }

    #[test]
    fn default_point_is_inside_r4() {
        for d in [
            crate::model::PAPER_DESIGN,
            Design::new(-1.0, -0.2, 0.6, 0.5).unwrap(),
            Design::new(-0.19, -0.2, 0.6, 0.5).unwrap(),
        ] {
            let [l1, l2] = default_joint_point(&d);
            assert_eq!(singular::real_count(&d, l1, l2), 4, "{d:?}");
        }
    }

    #[test]
    fn design_map_range_holds_the_design_and_ignores_small_moves() {
        let d = crate::model::PAPER_DESIGN;
        let r = default_design_map_range(&d);
        assert_eq!(r, Range2::new(-1.2, 1.2, -1.2, 1.2));
        let moved = Design::new(-0.9, 0.7, 0.6, 0.5).unwrap();
        assert_eq!(default_design_map_range(&moved), r);
        let far = Design::new(3.0, -0.2, 0.6, 0.5).unwrap();
        let r = default_design_map_range(&far);
        assert!(
            r.x_max > 3.5 && r.x_min < -3.5 && r.width() == r.height(),
            "{r:?}"
        );
    }

    #[test]
    fn default_joint_range_holds_both_quadruple_points() {
        for design in [
            crate::model::PAPER_DESIGN,
            Design::new(-1.0, -0.2, 0.6, 0.5).unwrap(),
        ] {
            let r = default_joint_range(&design);
            let q0 = crate::model::singular::lambda_0(&design);
            let qpi = crate::model::singular::lambda_pi(&design);
            for (l1, l2) in [(q0.l1, q0.l2), (qpi.l1, qpi.l2)] {
                assert!(l1 > r.x_min && l1 < r.x_max && l2 > r.y_min && l2 < r.y_max);
            }
        }
    }

    #[test]
    fn y_plane_sizes_are_round_and_hold_the_solutions() {
        assert_eq!(round_up(0.9), 1.0);
        assert_eq!(round_up(1.0), 1.0);
        assert_eq!(round_up(1.01), 1.25);
        assert_eq!(round_up(0.0071), 0.008);
        assert_eq!(round_up(8.5), 10.0);
        assert_eq!(round_up(123.0), 125.0);
        for k in 0..2000 {
            let v = 1e-3 * 1.0037f64.powi(k);
            let r = round_up(v);
            assert!(r >= v && r <= 4.0 / 3.0 * v * (1.0 + 1e-12), "{v} -> {r}");
        }
        // A design that changes a little keeps its y plane.
        let d = crate::model::design::PAPER_DESIGN;
        let a = ViewRanges::for_design(&d, &fk::solve(&d, 1.2, 0.5).solutions);
        let d2 = Design::new(d.a1 * 1.001, d.a2, d.b1, d.b2).unwrap();
        let b = ViewRanges::for_design(&d2, &fk::solve(&d2, 1.2, 0.5).solutions);
        assert_eq!(a.y_plane, b.y_plane);
        for s in fk::solve(&d, 1.2, 0.5).solutions {
            assert!(s.y.re.abs().max(s.y.im.abs()) * 1.25 <= a.y_plane.range.x_max);
        }
    }
}
