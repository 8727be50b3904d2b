//! The robot view (paper p1, Fig. 1): the selected real pose drawn as a mechanism, at equal
//! aspect in metres. The ground (the base line, hatched) with the revolute base joints A1 and
//! A2; the Y-axis slider as a vertical guide with its carriage at the pivot `(0, y)`; both
//! linear actuators as two-part cylinders (a housing of fixed length from the base joint and a
//! thinner rod sliding out of it to the platform joint, so a length change shows); the platform
//! bar from B2 to B1; labels; the pose in a corner. The moving parts take the selected
//! solution's colour, as in every other view. The other real assembly modes can be drawn as
//! faint ghosts behind. Where the selected solution is not real, only the base and a large
//! notice are drawn.
//!
//! Everything is shapes and text on the shared pipelines (`shaders/shapes.wgsl`): bars
//! (oriented rounded rectangles) for the cylinders and the platform, discs for the joints.

use glam::Vec2;

use super::axes::{self, Mapping};
use super::error::RenderError;
use super::frame::{Anchor, Frame, Range2, bounds_of, fit_robot};
use super::labels::{Importance, Label, Obstacle};
use super::layout::{Panel, Rect};
use super::notice::{NoticeLayout, NoticeStyle};
use super::overlay::{Painter, PrepareContext};
use super::palette::{Palette, Rgba};
use super::shapes::Paint;
use super::text::{HAlign, Span, VAlign};
use super::view::{Content, Layers, PanelView, Setup};
use crate::model::{Design, ik};

mod drawing;

use drawing::Drawing;

/// Sizes of the mechanism in points at the reference zoom (see [`part_unit`]).
pub mod size {
    /// Width of an actuator's housing.
    pub const HOUSING: f32 = 18.0;
    /// Width of an actuator's rod.
    pub const ROD: f32 = 8.0;
    /// Radius of a platform joint (B1, B2) and of the pivot.
    pub const JOINT: f32 = 7.0;
    /// Radius of a base joint (A1, A2).
    pub const BASE_JOINT: f32 = 9.0;
    /// Half the gap between the slider's two rails.
    pub const GUIDE_HALF_GAP: f32 = 9.0;
    /// Half-size of the slider's carriage.
    pub const CARRIAGE: [f32; 2] = [16.0, 24.0];
    /// Thickness of the base line.
    pub const BASE_LINE: f32 = 4.0;
    /// Depth of the ground hatching below the base line.
    pub const HATCH: f32 = 13.0;
    /// Outline of every part.
    pub const OUTLINE: f32 = 2.0;
}

/// Housing length as a fraction of the platform length `b1 + b2`.
const HOUSING_FRACTION: f64 = 0.3;
/// The housing never covers more than this fraction of an actuator: some rod always shows.
const HOUSING_MAX_SHARE: f64 = 0.7;

/// The notice where no real assembly mode exists at the joint point.
pub const NO_REAL_MESSAGE: &str =
    "No real assembly mode here: the robot cannot be assembled with these lengths";
/// The notice where a complex solution is selected and real ones exist.
pub const COMPLEX_SELECTED_MESSAGE: &str = "The selected solution is complex; pick a real one";

/// The robot view: shapes and text only.
#[derive(Debug)]
pub struct RobotView;

impl RobotView {
    /// The view with its own overlay buffers.
    pub fn new(s: &Setup<'_>) -> PanelView<Self> {
        PanelView::new(s, RobotView, Vec::new())
    }
}

/// The part of the panel the mechanism is drawn in: below the title, above the pose readout,
/// with room around for joints and labels at the edge of the world rectangle.
pub fn drawing_area(viewport: Rect, ppp: f32) -> Rect {
    viewport
        .inset(34.0 * ppp, 50.0 * ppp, 34.0 * ppp, 56.0 * ppp)
        .snapped()
}

/// The selected pose `(y, phi)`, if the selected solution is a real assembly mode.
pub fn selected_pose(frame: &Frame) -> Option<(f64, f64)> {
    frame
        .solutions
        .get(frame.selected)
        .filter(|s| s.real && s.y.re.is_finite() && s.phi.re.is_finite())
        .map(|s| (s.y.re, s.phi.re))
}

/// Indices of the real solutions drawn: the selected one, and the others where ghosts are on.
fn drawn_solutions(frame: &Frame) -> Vec<usize> {
    let Some(_) = selected_pose(frame) else {
        return Vec::new();
    };
    (0..frame.solutions.len())
        .filter(|&i| {
            let s = &frame.solutions[i];
            s.real && (i == frame.selected || frame.ghosts)
        })
        .collect()
}

/// The world rectangle shown (before widening to equal aspect): `frame.ranges.robot` grown to
/// hold every drawn pose with a margin, so nothing is clipped even if the range was fitted to
/// another joint point.
pub fn world_range(frame: &Frame) -> Range2 {
    let design = &frame.design;
    let stored = if frame.ranges.robot.is_valid() {
        frame.ranges.robot
    } else {
        fit_robot(design, &frame.solutions)
    };
    let mut points = vec![[stored.x_min, stored.y_min], [stored.x_max, stored.y_max]];
    let pad = 0.06 * design.scale();
    for i in drawn_solutions(frame) {
        let s = &frame.solutions[i];
        let p = ik::points(design, s.y.re, s.phi.re);
        for q in [p.pivot, p.b1, p.b2] {
            points.push([q[0] - pad, q[1] - pad]);
            points.push([q[0] + pad, q[1] + pad]);
        }
    }
    bounds_of(&points)
}

/// The world-to-pixel mapping of the robot view in `viewport` (equal aspect, centred).
pub fn mapping(frame: &Frame, viewport: Rect, ppp: f32) -> Mapping {
    let rect = drawing_area(viewport, ppp);
    Mapping {
        rect,
        range: world_range(frame).fit_aspect(rect.w, rect.h, Anchor::Centre),
    }
}

/// Screen positions (target pixels) of the base joints A1 and A2 in a robot view drawn into
/// `viewport` at `ppp` pixels per point: where the window lets the user drag them.
pub fn base_joint_positions(frame: &Frame, viewport: Rect, ppp: f32) -> [[f32; 2]; 2] {
    let map = mapping(frame, viewport, ppp);
    [
        map.to_px(frame.design.a1, 0.0),
        map.to_px(frame.design.a2, 0.0),
    ]
}

/// The world point (metres, y up) under the pixel `px` of a robot view drawn into `viewport`
/// at `ppp`: the inverse of the view's mapping (NaN where the view has no area).
pub fn pixel_to_world(frame: &Frame, viewport: Rect, ppp: f32, px: [f32; 2]) -> [f64; 2] {
    let map = mapping(frame, viewport, ppp);
    let (r, range) = (map.rect, map.range);
    let u = f64::from(px[0] - r.x) / f64::from(r.w);
    let v = f64::from(px[1] - r.y) / f64::from(r.h);
    [
        range.x_min + u * range.width(),
        range.y_max - v * range.height(),
    ]
}

/// Length of an actuator's housing for `design`, metres: fixed, so that a change of length
/// shows as the rod sliding out.
pub fn housing_length(design: &Design) -> f64 {
    HOUSING_FRACTION * (design.b1 + design.b2)
}

/// Where the housing of an actuator from `a` (base joint) to `b` (platform joint) ends: `housing`
/// metres along it, but never more than 70 % of the actuator, so some rod
/// always shows; `a` itself for a zero-length actuator.
pub fn housing_end(a: [f64; 2], b: [f64; 2], housing: f64) -> [f64; 2] {
    let d = [b[0] - a[0], b[1] - a[1]];
    let l = d[0].hypot(d[1]);
    if !(l > 0.0 && l.is_finite()) {
        return a;
    }
    let h = housing.clamp(0.0, HOUSING_MAX_SHARE * l);
    [a[0] + d[0] * h / l, a[1] + d[1] * h / l]
}

/// Pixel positions of the selected pose's joints in a robot view.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PosePixels {
    /// Base joint A1.
    pub a1: [f32; 2],
    /// Base joint A2.
    pub a2: [f32; 2],
    /// The pivot on the slider, `(0, y)`.
    pub pivot: [f32; 2],
    /// Platform joint B1 (where actuator 1's rod ends).
    pub b1: [f32; 2],
    /// Platform joint B2 (where actuator 2's rod ends).
    pub b2: [f32; 2],
    /// Where each actuator's housing ends and its rod comes out (actuator 1, then 2).
    pub housing_ends: [[f32; 2]; 2],
}

/// Where the selected pose's joints are drawn in `viewport` at `ppp`; `None` when the selected
/// solution is not real (then no pose is drawn).
pub fn pose_pixels(frame: &Frame, viewport: Rect, ppp: f32) -> Option<PosePixels> {
    let (y, phi) = selected_pose(frame)?;
    let map = mapping(frame, viewport, ppp);
    let p = ik::points(&frame.design, y, phi);
    let h = housing_length(&frame.design);
    let px = |q: [f64; 2]| map.to_px(q[0], q[1]);
    Some(PosePixels {
        a1: px(p.a1),
        a2: px(p.a2),
        pivot: px(p.pivot),
        b1: px(p.b1),
        b2: px(p.b2),
        housing_ends: [
            px(housing_end(p.a1, p.b1, h)),
            px(housing_end(p.a2, p.b2, h)),
        ],
    })
}

/// Pixels per point of the mechanism's parts: the panel's pixels per point, scaled with the
/// zoom (how many pixels the design's size covers) within limits, so that a robot shown small
/// keeps slender parts and a robot shown large gets sturdy ones.
pub fn part_unit(map: &Mapping, design: &Design, ppp: f32) -> f32 {
    let scale_px = (map.scale()[1] * design.scale()) as f32;
    let k = scale_px / (80.0 * ppp);
    if k.is_finite() {
        ppp * k.clamp(0.55, 1.6)
    } else {
        ppp
    }
}

/// Colours of solution `i`'s moving parts: the housings and the platform in the solution's
/// colour, the rods a lighter tint of it (polished steel catching the light).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PartColours {
    /// The actuators' housings and the platform.
    pub body: Rgba,
    /// The actuators' rods.
    pub rod: Rgba,
}

impl PartColours {
    /// The parts of solution `i` (taken modulo 6) in `palette`.
    pub fn of(palette: &Palette, i: usize) -> PartColours {
        let body = palette.solutions[i % palette.solutions.len()];
        PartColours {
            body,
            rod: body.mix(Rgba::hex(0xFFFFFF).linear(), 0.35),
        }
    }
}

/// Colours of the mechanism for a palette.
#[derive(Clone, Copy, Debug)]
struct Colours {
    /// Outlines that separate parts.
    ink: Rgba,
    ground: Rgba,
    hatch: Rgba,
    rail: Rgba,
    channel: Rgba,
    carriage: Rgba,
    joint: Rgba,
}

impl Colours {
    fn of(p: &Palette) -> Colours {
        let dark = p.background.r < 0.5;
        let ink = if dark { p.background } else { p.text };
        Colours {
            ink,
            ground: p.axis,
            hatch: p.axis.mix(p.background, 0.45),
            rail: p.axis.mix(p.background, 0.2),
            channel: p.background.mix(p.axis, 0.07),
            carriage: p.background.mix(p.axis, if dark { 0.42 } else { 0.3 }),
            joint: p.marker,
        }
    }
}

/// A unit vector along `d`, or `fallback` where `d` has no length.
fn unit(d: [f32; 2], fallback: [f32; 2]) -> [f32; 2] {
    let l = d[0].hypot(d[1]);
    if l > 1e-6 && l.is_finite() {
        [d[0] / l, d[1] / l]
    } else {
        fallback
    }
}

fn add(a: [f32; 2], b: [f32; 2], k: f32) -> [f32; 2] {
    [a[0] + k * b[0], a[1] + k * b[1]]
}

impl Content for RobotView {
    const PANEL: Panel = Panel::Robot;

    fn prepare(
        &mut self,
        cx: &mut PrepareContext<'_>,
        layers: &mut Layers,
        frame: &Frame,
        viewport: Rect,
    ) -> Result<(), RenderError> {
        let p = cx.palette;
        let ppp = cx.ppp;
        let o = &mut layers.overlay;
        let map = mapping(frame, viewport, ppp);
        if map.rect.w >= 8.0 && map.rect.h >= 8.0 {
            let mut d = Drawing {
                painter: o.painter(cx),
                colours: Colours::of(p),
                frame,
                map,
                viewport,
                u: part_unit(&map, &frame.design, ppp),
            };
            d.draw();
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::PAPER_DESIGN;
    use crate::render::frame::default_joint_point;

    fn paper_frame() -> Frame {
        let [l1, l2] = default_joint_point(&PAPER_DESIGN);
        Frame::at_joints(PAPER_DESIGN, l1, l2)
    }

    #[test]
    fn pixel_to_world_inverts_the_mapping() {
        let frame = paper_frame();
        let viewport = Rect::new(20.0, 30.0, 700.0, 450.0);
        let map = mapping(&frame, viewport, 1.0);
        for q in [[0.0, 0.0], [0.4, -0.2], [-0.7, 1.3], [0.123, 0.456]] {
            let px = map.to_px(q[0], q[1]);
            let back = pixel_to_world(&frame, viewport, 1.0, px);
            assert!(
                (back[0] - q[0]).abs() < 1e-4 && (back[1] - q[1]).abs() < 1e-4,
                "{q:?} {back:?}"
            );
        }
        // Equal aspect: a metre is as many pixels across as up.
        let [sx, sy] = map.scale();
        assert!((sx - sy).abs() < 1e-6 * sx, "{sx} {sy}");
    }

    #[test]
    fn base_joints_sit_on_the_base_line_in_order() {
        let frame = paper_frame();
        let viewport = Rect::new(0.0, 0.0, 800.0, 500.0);
        let [a1, a2] = base_joint_positions(&frame, viewport, 1.0);
        // a1 = 0.4 right of a2 = -0.2; both on the line y = 0.
        assert!(a1[0] > a2[0]);
        assert!((a1[1] - a2[1]).abs() < 1e-3);
        let w1 = pixel_to_world(&frame, viewport, 1.0, a1);
        let w2 = pixel_to_world(&frame, viewport, 1.0, a2);
        assert!((w1[0] - 0.4).abs() < 1e-4 && w1[1].abs() < 1e-4, "{w1:?}");
        assert!((w2[0] + 0.2).abs() < 1e-4 && w2[1].abs() < 1e-4, "{w2:?}");
        // Both inside the drawing area, which is inside the viewport.
        let area = drawing_area(viewport, 1.0);
        assert!(area.contains(a1) && area.contains(a2));
    }

    #[test]
    fn every_drawn_pose_lies_inside_the_drawing() {
        let frame = paper_frame();
        let viewport = Rect::new(0.0, 0.0, 640.0, 480.0);
        let map = mapping(&frame, viewport, 1.0);
        for s in frame.solutions.iter().filter(|s| s.real) {
            let p = ik::points(&frame.design, s.y.re, s.phi.re);
            for q in [p.a1, p.a2, p.pivot, p.b1, p.b2] {
                assert!(map.rect.contains(map.to_px(q[0], q[1])), "{q:?}");
            }
        }
        // A range fitted elsewhere (too small) is grown to hold the pose.
        let mut shrunk = frame.clone();
        shrunk.ranges.robot = Range2::new(-0.1, 0.1, -0.1, 0.1);
        let pose = pose_pixels(&shrunk, viewport, 1.0).unwrap();
        let area = drawing_area(viewport, 1.0);
        for q in [pose.a1, pose.a2, pose.pivot, pose.b1, pose.b2] {
            assert!(area.contains(q), "{q:?}");
        }
    }

    #[test]
    fn housing_is_fixed_and_clamped() {
        let a = [0.0, 0.0];
        // A long actuator: the housing is its fixed length, the rod the rest.
        let e = housing_end(a, [3.0, 4.0], 1.0);
        assert!((e[0] - 0.6).abs() < 1e-12 && (e[1] - 0.8).abs() < 1e-12);
        // Shorter than the housing: the housing covers 70 %, the rod shows the rest.
        let e = housing_end(a, [0.5, 0.0], 1.0);
        assert!((e[0] - 0.35).abs() < 1e-12);
        // Degenerate input does not panic or produce NaN.
        assert_eq!(housing_end(a, a, 1.0), a);
        assert_eq!(housing_end(a, [f64::NAN, 0.0], 1.0), a);
        assert!((housing_length(&PAPER_DESIGN) - 0.33).abs() < 1e-12);
    }

    #[test]
    fn no_pose_where_the_selected_solution_is_complex() {
        let mut frame = paper_frame();
        let complex = frame.solutions.iter().position(|s| !s.real).unwrap();
        frame.selected = complex;
        assert!(pose_pixels(&frame, Rect::new(0.0, 0.0, 800.0, 500.0), 1.0).is_none());
        // Outside R4: no real solution at all; the mapping still holds the base.
        let frame = Frame::at_joints(PAPER_DESIGN, 0.1, 2.0);
        assert!(frame.solutions.iter().all(|s| !s.real));
        let [a1, a2] = base_joint_positions(&frame, Rect::new(0.0, 0.0, 800.0, 500.0), 1.0);
        assert!(a1.iter().chain(&a2).all(|v| v.is_finite()));
        // An out-of-range selection does not panic either.
        let mut frame = paper_frame();
        frame.selected = 17;
        assert!(selected_pose(&frame).is_none());
    }
}
