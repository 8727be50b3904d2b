//! Issue 28: no label over another, none cut off at its panel's edge, none over a marker, in
//! any view, state, window size, text scale or theme. The boxes are read from what is drawn:
//! each view's `TextList` and `ShapeList` (what the SVG writer writes), after the renderer has
//! prepared the whole window's frame.
//!
//! A seeded loop over random states (presets at random times, joint points, selections, time
//! plots and the design map on or off), every window size README.md and docs/ name, three text
//! scales and both themes; and every frame of the README's recordings, as `rprpr record` draws
//! them.
//!
//! Besides: no label of the robot view crosses the lines that draw the ground (the base line
//! and its hatching), the slider's rails, the shown pose's actuators, platform and carriage,
//! read from the view's `ShapeList`; none of the phi cylinder crosses its Im φ ruler; and every
//! solution number lies within [`NEAR`] points of the edge of the marker it names.

use std::sync::OnceLock;

use crate::common;

use glam::Vec2;
use rprpr::app::frame::layout_scaled;
use rprpr::app::state::AppState;
use rprpr::render::labels::{Importance, Record};
use rprpr::render::overlay::Overlay;
use rprpr::render::phi::{project_solution, scene_rect};
use rprpr::render::robot::{self, size};
use rprpr::render::shapes::{ShapeInstance, ShapeKind};
use rprpr::render::text::{Glyphs, HAlign, TextList, VAlign};
use rprpr::render::{Frame, Layout, OffscreenRenderer, Palette, Panel, Rect, Theme};
use rprpr::scene::presets::{PRESETS, preset};

/// The window sizes README.md and docs/ name (the window's default, the recordings', projectors').
const SIZES: [(u32, u32); 7] = [
    (800, 450),
    (960, 540),
    (1024, 768),
    (1280, 720),
    (1280, 800),
    (1600, 900),
    (1920, 1080),
];
/// Ctrl - once, the default, Ctrl + twice.
const SCALES: [f32; 3] = [0.9, 1.0, 1.21];
/// How many random states (each drawn at one size, scale and theme).
const STATES: usize = 336;
/// Overlaps and crossings up to this many pixels are allowed (antialiasing, rounding).
const SLACK: f32 = 1.0;
/// A solution's number lies within this many points (times the pixels per point) of its
/// marker's edge: farther, it reads as nobody's.
const NEAR: f32 = 12.0;

/// A small deterministic generator (SplitMix64), so that a failure names a state to rerun.
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// One random state of the window and what it is, for the report.
fn random_state(rng: &mut Rng, k: usize) -> (AppState, String) {
    let theme = if k.is_multiple_of(2) {
        Theme::Dark
    } else {
        Theme::Light
    };
    let (name, _) = PRESETS[rng.below(PRESETS.len())];
    let scene = preset(name).expect("every preset builds");
    let mut state = AppState::at_scene_start(&scene, theme).expect("every preset opens");
    let t = rng.unit() * 6.0;
    state.advance_to(t);
    let mut what = format!("{name} at t = {t:.2} s");
    if rng.below(3) == 0 {
        let (l1, l2) = (0.3 + 1.3 * rng.unit(), 0.3 + 1.3 * rng.unit());
        state.set_joints(l1, l2);
        what += &format!(", joints ({l1:.3}, {l2:.3})");
    }
    let selected = rng.below(6);
    state.select(selected);
    state.show_plots = rng.below(2) == 0;
    state.show_design_map = rng.below(5) == 0;
    state.ui_scale = SCALES[(k / 2) % SCALES.len()];
    what += &format!(
        ", solution {} shown, plots {}, design map {}, text x{}, {theme:?}",
        selected + 1,
        state.show_plots,
        state.show_design_map,
        state.ui_scale
    );
    (state, what)
}

/// Whether two boxes share more than [`SLACK`] pixels both ways.
fn overlap(a: &Rect, b: &Rect) -> bool {
    let w = a.right().min(b.right()) - a.x.max(b.x);
    let h = a.bottom().min(b.bottom()) - a.y.max(b.y);
    w > SLACK && h > SLACK
}

/// Whether `b` crosses the edge of `panel` by more than [`SLACK`].
fn crosses(b: &Rect, panel: &Rect) -> bool {
    b.x < panel.x - SLACK
        || b.y < panel.y - SLACK
        || b.right() > panel.right() + SLACK
        || b.bottom() > panel.bottom() + SLACK
}

/// The centres of the markers of a panel: the filled discs and squares of its shape list
/// (solutions, joints, the joint point; not the veils behind labels, which are translucent,
/// nor rings and lines) that no opaque card drawn later hides, and the phi cylinder's spheres.
fn markers(
    panel: Panel,
    rect: Rect,
    frame: &Frame,
    o: &rprpr::render::overlay::Overlay,
    ppp: f32,
) -> Vec<[f32; 2]> {
    let all = o.shapes.instances();
    let opaque = |s: &ShapeInstance| s.paint().fill.a >= 0.9;
    let hidden = |k: usize, c: [f32; 2]| {
        all[k + 1..].iter().any(|s| {
            let (p0, half, _, _) = s.geometry();
            s.kind() == ShapeKind::Box
                && opaque(s)
                && half[0].min(half[1]) > 12.0 * ppp
                && (c[0] - p0[0]).abs() < half[0]
                && (c[1] - p0[1]).abs() < half[1]
        })
    };
    let mut out: Vec<[f32; 2]> = all
        .iter()
        .enumerate()
        .filter(|&(k, s)| {
            let (p0, p1, radius, _) = s.geometry();
            let marker = match s.kind() {
                ShapeKind::Circle => radius >= 2.0 && radius <= 16.0 * ppp,
                ShapeKind::Box => p1[0].max(p1[1]) >= 2.0 && p1[0].max(p1[1]) <= 12.0 * ppp,
                _ => false,
            };
            marker && opaque(s) && !hidden(k, p0)
        })
        .map(|(_, s)| s.geometry().0)
        .collect();
    if panel == Panel::Phi {
        let scene = scene_rect(rect, ppp);
        out.extend(
            frame
                .solutions
                .iter()
                .filter_map(|s| project_solution(&frame.camera, scene, s)),
        );
    }
    out
}

/// Every fault of one panel's text and markers, as lines of a report.
fn panel_faults(
    panel: Panel,
    rect: Rect,
    text: &TextList,
    markers: &[[f32; 2]],
    glyphs: &Glyphs,
) -> Vec<String> {
    let mut out = Vec::new();
    let boxes = text.row_boxes(glyphs);
    for (i, (a, ta)) in boxes.iter().enumerate() {
        if crosses(a, &rect) {
            out.push(format!("{panel:?}: {ta:?} {a:?} leaves the panel {rect:?}"));
        }
        for (b, tb) in &boxes[i + 1..] {
            if overlap(a, b) {
                out.push(format!("{panel:?}: {ta:?} {a:?} over {tb:?} {b:?}"));
            }
        }
    }
    for &m in markers {
        for (a, ta) in &boxes {
            let inner = a.inset(SLACK, SLACK, SLACK, SLACK);
            if inner.w > 0.0 && inner.h > 0.0 && inner.contains(m) {
                out.push(format!(
                    "{panel:?}: {ta:?} {a:?} covers the marker at {m:?}"
                ));
            }
        }
    }
    out
}

/// A drawn line a label must not cross: a capsule (a segment and its half-width, round ends)
/// or a convex polygon (bars, bands, the carriage).
#[derive(Clone, Debug)]
enum Line {
    Capsule(Vec2, Vec2, f32),
    Polygon(Vec<Vec2>),
}

impl Line {
    /// The rectangle along `a`-`b`, `half` to each side, flat at its ends (a bar).
    fn bar(a: Vec2, b: Vec2, half: f32) -> Line {
        let n = (b - a).normalize_or_zero().perp() * half;
        Line::Polygon(vec![a + n, b + n, b - n, a - n])
    }

    /// An axis-aligned rectangle.
    fn rect(x0: f32, y0: f32, x1: f32, y1: f32) -> Line {
        Line::Polygon(vec![
            Vec2::new(x0, y0),
            Vec2::new(x1, y0),
            Vec2::new(x1, y1),
            Vec2::new(x0, y1),
        ])
    }

    /// Whether the line shares interior points with `b`.
    fn meets(&self, b: &Rect) -> bool {
        let corners = [
            Vec2::new(b.x, b.y),
            Vec2::new(b.right(), b.y),
            Vec2::new(b.right(), b.bottom()),
            Vec2::new(b.x, b.bottom()),
        ];
        match self {
            Line::Capsule(p, q, r) => segment_box_distance(*p, *q, b, &corners) < *r,
            Line::Polygon(poly) => {
                // Separating axes: the box's two and the polygon's edge normals.
                let mut axes = vec![Vec2::X, Vec2::Y];
                for (k, &v) in poly.iter().enumerate() {
                    let w = poly[(k + 1) % poly.len()];
                    if let Some(n) = (w - v).perp().try_normalize() {
                        axes.push(n);
                    }
                }
                axes.iter().all(|&n| {
                    let span = |pts: &[Vec2]| {
                        pts.iter()
                            .map(|p| p.dot(n))
                            .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), d| {
                                (lo.min(d), hi.max(d))
                            })
                    };
                    let (a0, a1) = span(poly);
                    let (b0, b1) = span(&corners);
                    a0 < b1 && b0 < a1
                })
            }
        }
    }
}

/// The distance from the segment `p`-`q` to the box `b` (0 where it crosses it).
fn segment_box_distance(p: Vec2, q: Vec2, b: &Rect, corners: &[Vec2; 4]) -> f32 {
    let in_box = |v: Vec2| v.x >= b.x && v.x <= b.right() && v.y >= b.y && v.y <= b.bottom();
    let to_box = |v: Vec2| {
        let dx = (b.x - v.x).max(v.x - b.right()).max(0.0);
        let dy = (b.y - v.y).max(v.y - b.bottom()).max(0.0);
        dx.hypot(dy)
    };
    let to_segment = |v: Vec2| {
        let d = q - p;
        let t = if d.length_squared() > 0.0 {
            ((v - p).dot(d) / d.length_squared()).clamp(0.0, 1.0)
        } else {
            0.0
        };
        v.distance(p + d * t)
    };
    // Crosses an edge of the box?
    let cross = |a: Vec2, b2: Vec2, c: Vec2, d: Vec2| {
        let o = |u: Vec2, v: Vec2, w: Vec2| (v - u).perp_dot(w - u);
        o(a, b2, c) * o(a, b2, d) < 0.0 && o(c, d, a) * o(c, d, b2) < 0.0
    };
    if in_box(p) || in_box(q) || (0..4).any(|k| cross(p, q, corners[k], corners[(k + 1) % 4])) {
        return 0.0;
    }
    corners
        .iter()
        .map(|&c| to_segment(c))
        .chain([to_box(p), to_box(q)])
        .fold(f32::INFINITY, f32::min)
}

/// What draws the robot view's ground (the base line and its hatching), the slider's rails,
/// the shown pose's actuators (housings, rods and glands), its platform and carriage: read
/// from the view's shapes, told apart from the ghosts, joints and the scale bar by where the
/// view's public geometry puts them.
fn robot_lines(rect: Rect, frame: &Frame, o: &Overlay, ppp: f32) -> Vec<(&'static str, Line)> {
    let map = robot::mapping(frame, rect, ppp);
    let u = robot::part_unit(&map, &frame.design, ppp);
    let [x_axis, y0] = map.to_px(0.0, 0.0);
    let line = size::BASE_LINE * u;
    let gap = size::GUIDE_HALF_GAP * u;
    let pose = robot::pose_pixels(frame, rect, ppp);
    let near = |a: f32, b: f32| (a - b).abs() < 0.01;
    let mut out = Vec::new();
    let mut hatching = false;
    for s in o.shapes.instances() {
        let (p0, p1, r, _) = s.geometry();
        let (a, b) = (Vec2::from(p0), Vec2::from(p1));
        let reach = r + 0.5 * s.paint().stroke_width;
        match s.kind() {
            ShapeKind::Segment => {
                if let Some(c) = s.clip()
                    && near(c[1], y0 + 0.5 * line)
                    && !hatching
                {
                    hatching = true;
                    out.push(("the hatching", Line::rect(c[0], c[1], c[2], c[3])));
                } else if near(a.y, y0) && near(b.y, y0) && near(r, 0.5 * line) {
                    out.push(("the base line", Line::Capsule(a, b, reach)));
                } else if near(a.x, b.x)
                    && (near(a.x, x_axis - gap) || near(a.x, x_axis + gap))
                    && near(r, 1.25 * u)
                {
                    out.push(("a rail", Line::Capsule(a, b, reach)));
                } else if let Some(p) = pose
                    && a.distance(p.b2.into()) < 0.01
                    && b.distance(p.b1.into()) < 0.01
                    && s.paint().stroke_width > 0.0
                {
                    out.push(("the platform", Line::Capsule(a, b, reach)));
                }
            }
            ShapeKind::Bar => out.push(("an actuator", Line::bar(a, b, reach))),
            ShapeKind::Box => {
                let [cw, ch] = size::CARRIAGE;
                if let Some(p) = pose
                    && a.distance(p.pivot.into()) < 0.01
                    && near(b.x, cw * u)
                    && near(b.y, ch * u)
                {
                    let (hx, hy) = (
                        b.x + 0.5 * s.paint().stroke_width,
                        b.y + 0.5 * s.paint().stroke_width,
                    );
                    out.push((
                        "the carriage",
                        Line::rect(a.x - hx, a.y - hy, a.x + hx, a.y + hy),
                    ));
                }
            }
            ShapeKind::Circle => {}
        }
    }
    out
}

/// The phi cylinder's Im φ ruler: the one upright segment of the axis colour away from the
/// panel's border.
fn phi_ruler(rect: Rect, o: &Overlay, palette: &Palette) -> Vec<(&'static str, Line)> {
    o.shapes
        .instances()
        .iter()
        .filter(|s| s.kind() == ShapeKind::Segment && s.paint().fill == palette.axis)
        .filter_map(|s| {
            let (p0, p1, r, _) = s.geometry();
            let (a, b) = (Vec2::from(p0), Vec2::from(p1));
            let upright = (a.x - b.x).abs() < 0.01 && (a.y - b.y).abs() > 10.0;
            let inside = a.x > rect.x + 3.0 && a.x < rect.right() - 3.0;
            (upright && inside).then_some(("the Im \u{3c6} ruler", Line::Capsule(a, b, r)))
        })
        .collect()
}

/// The opaque cards of a panel (a notice's), which hide the lines under them.
fn cards(o: &Overlay, ppp: f32) -> Vec<Rect> {
    o.shapes
        .instances()
        .iter()
        .filter(|s| s.kind() == ShapeKind::Box && s.paint().fill.a >= 0.9)
        .filter_map(|s| {
            let (c, half, _, _) = s.geometry();
            (half[0].min(half[1]) > 12.0 * ppp)
                .then(|| Rect::new(c[0] - half[0], c[1] - half[1], 2.0 * half[0], 2.0 * half[1]))
        })
        .collect()
}

/// Every text box of a panel, but those on an opaque card of `cards`, that crosses one of
/// `lines` by more than [`SLACK`].
fn line_faults(
    panel: Panel,
    text: &TextList,
    lines: &[(&str, Line)],
    cards: &[Rect],
    glyphs: &Glyphs,
) -> Vec<String> {
    let mut out = Vec::new();
    for (a, ta) in text.row_boxes(glyphs) {
        let inner = a.inset(SLACK, SLACK, SLACK, SLACK);
        let on_card = cards.iter().any(|c| {
            a.x >= c.x && a.y >= c.y && a.right() <= c.right() && a.bottom() <= c.bottom()
        });
        if inner.w <= 0.0 || inner.h <= 0.0 || on_card {
            continue;
        }
        for (name, line) in lines {
            if line.meets(&inner) {
                out.push(format!("{panel:?}: {ta:?} {a:?} crosses {name}"));
            }
        }
    }
    out
}

/// Every solution number (a placed label of [`Importance::Number`] naming a marker) whose
/// drawn text lies farther than [`NEAR`] points from its marker's edge.
fn far_faults(
    panel: Panel,
    text: &TextList,
    placed: &[Record],
    ppp: f32,
    glyphs: &Glyphs,
) -> Vec<String> {
    let boxes = text.row_boxes(glyphs);
    let mut out = Vec::new();
    for rec in placed.iter().filter(|r| r.importance == Importance::Number) {
        let Some((c, radius)) = rec.owner else {
            continue;
        };
        let grown = rec.rect.inset(-SLACK, -SLACK, -SLACK, -SLACK);
        let drawn = boxes.iter().find(|(b, t)| {
            *t == rec.text
                && b.x >= grown.x
                && b.y >= grown.y
                && b.right() <= grown.right()
                && b.bottom() <= grown.bottom()
        });
        let Some((b, _)) = drawn else {
            out.push(format!(
                "{panel:?}: number {:?} placed at {:?} is not drawn",
                rec.text, rec.rect
            ));
            continue;
        };
        let dx = (b.x - c.x).max(c.x - b.right()).max(0.0);
        let dy = (b.y - c.y).max(c.y - b.bottom()).max(0.0);
        let gap = dx.hypot(dy) - radius;
        if gap > NEAR * ppp + SLACK {
            out.push(format!(
                "{panel:?}: number {:?} {b:?} is {gap:.1} px from its marker at {c:?} (radius {radius:.1})",
                rec.text
            ));
        }
    }
    out
}

/// The kinds of fault the survey counts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Fault {
    /// Two text boxes overlap, one leaves its panel, or one covers a marker's centre.
    Text,
    /// A robot label crosses the ground, a rail, an actuator, the platform or the carriage.
    RobotLine,
    /// A phi label crosses the Im φ ruler.
    Ruler,
    /// A solution number lies far from its marker.
    Far,
}

/// Every fault of one drawn frame, by kind, as lines of a report.
fn faults(
    r: &OffscreenRenderer,
    glyphs: &Glyphs,
    layout: &Layout,
    frame: &Frame,
) -> Vec<(Fault, String)> {
    let mut out = Vec::new();
    let ppp = layout.pixels_per_point;
    let palette = Palette::of(frame.theme);
    for (panel, o) in r.renderer.overlays() {
        if let Some(rect) = layout.rect_of(panel) {
            let m = markers(panel, rect, frame, o, ppp);
            let tag = |kind: Fault| move |f: String| (kind, f);
            out.extend(
                panel_faults(panel, rect, &o.text, &m, glyphs)
                    .into_iter()
                    .map(tag(Fault::Text)),
            );
            if panel == Panel::Robot {
                let lines = robot_lines(rect, frame, o, ppp);
                out.extend(
                    line_faults(panel, &o.text, &lines, &cards(o, ppp), glyphs)
                        .into_iter()
                        .map(tag(Fault::RobotLine)),
                );
            }
            if panel == Panel::Phi {
                let lines = phi_ruler(rect, o, &palette);
                out.extend(
                    line_faults(panel, &o.text, &lines, &cards(o, ppp), glyphs)
                        .into_iter()
                        .map(tag(Fault::Ruler)),
                );
            }
            out.extend(
                far_faults(panel, &o.text, o.labels.placed(), ppp, glyphs)
                    .into_iter()
                    .map(tag(Fault::Far)),
            );
        }
    }
    out
}

/// Draws the random states and lists their faults.
fn survey(seed: u64, states: usize) -> Vec<(Option<Fault>, String)> {
    let mut r = common::renderer();
    let glyphs = Glyphs::new().expect("the font loads");
    let mut rng = Rng(seed);
    let mut found = Vec::new();
    // LABEL_LAYOUT_DUMP=DIR: the whole window of each state with a fault, as DIR/state-K.png.
    let dump = std::env::var_os("LABEL_LAYOUT_DUMP");
    let mut app = None;
    for k in 0..states {
        let (state, what) = random_state(&mut rng, k);
        let (w, h) = SIZES[(k / 6) % SIZES.len()];
        let layout = layout_scaled(&state, w, h, 1.0);
        let frame = state.frame();
        r.renderer
            .prepare(&r.gpu, &frame, &layout)
            .expect("the frame prepares");
        let f = faults(&r, &glyphs, &layout, &frame);
        if let Some(dir) = &dump
            && !f.is_empty()
        {
            let mut state = state.clone();
            let rgba = app
                .get_or_insert_with(|| {
                    rprpr::app::offscreen::AppRenderer::new(
                        rprpr::render::BackendPreference::from_env().unwrap_or_default(),
                    )
                    .expect("an adapter")
                })
                .render(&mut state, w, h)
                .unwrap();
            let path = std::path::Path::new(dir).join(format!("state-{k}.png"));
            image::save_buffer(path, &rgba, w, h, image::ExtendedColorType::Rgba8).unwrap();
        }
        if !f.is_empty() {
            found.push((None, format!("state {k}: {w}x{h}, {what}:")));
            found.extend(f.into_iter().map(|(kind, line)| (Some(kind), line)));
        }
    }
    found
}

/// The README's recordings (`scripts/readme-images`): each preset at the size it is recorded
/// at, 15 frames a second.
const RECORDINGS: [(&str, u32, u32); 7] = [
    ("crossing", 800, 450),
    ("encircle-lambda-pi", 800, 450),
    ("beside-lambda-pi", 800, 450),
    ("design-a1-gt-a2", 800, 450),
    ("design-a1-lt-a2", 800, 450),
    ("design-a1-near-a2", 800, 450),
    ("singular-transition", 960, 540),
];

/// Draws every frame of the README's recordings as `rprpr record` draws them (the scene's
/// panels packed into the picture, its theme) and lists their faults.
fn recordings() -> Vec<(Option<Fault>, String)> {
    let mut r = common::renderer();
    let glyphs = Glyphs::new().expect("the font loads");
    let mut found = Vec::new();
    for (name, w, h) in RECORDINGS {
        let scene = preset(name).expect("every preset builds");
        let a = &scene.animation;
        let theme = a
            .theme
            .as_deref()
            .and_then(Theme::from_name)
            .unwrap_or(Theme::Dark);
        let panels: Vec<Panel> = a
            .panels
            .iter()
            .flatten()
            .map(|n| n.parse().expect("the scene names panels"))
            .collect();
        let mut state = AppState::at_scene_start(&scene, theme).expect("every preset opens");
        for k in 0..rprpr::record::frame_count(scene.duration, 15) {
            state.advance_to(rprpr::record::frame_time(k, 15));
            let layout = if panels.is_empty() {
                layout_scaled(&state, w, h, 1.0)
            } else {
                let mut l = Layout::compact(w, h, &panels, state.has_caption());
                l.panels.retain(|(p, _)| r.renderer.has_view(*p));
                l
            };
            let frame = state.frame();
            r.renderer
                .prepare(&r.gpu, &frame, &layout)
                .expect("the frame prepares");
            let f = faults(&r, &glyphs, &layout, &frame);
            if !f.is_empty() {
                found.push((None, format!("{name} frame {k} ({w}x{h}):")));
                found.extend(f.into_iter().map(|(kind, line)| (Some(kind), line)));
            }
        }
    }
    found
}

/// The survey of issue 28's states, drawn once for the tests that read it.
fn survey_28() -> &'static [(Option<Fault>, String)] {
    static SURVEY: OnceLock<Vec<(Option<Fault>, String)>> = OnceLock::new();
    SURVEY.get_or_init(|| {
        let mut found = survey(28, STATES);
        found.extend(recordings());
        found
    })
}

/// Asserts that the survey found no fault of `kind`.
fn assert_none(kind: Fault) {
    let mut report = Vec::new();
    let mut count = 0;
    let mut state: Option<&String> = None;
    for (k, line) in survey_28() {
        match k {
            None => state = Some(line),
            Some(k) if *k == kind => {
                if let Some(s) = state.take() {
                    report.push(s.clone());
                }
                count += 1;
                report.push(format!("    {line}"));
            }
            Some(_) => {}
        }
    }
    assert!(
        count == 0,
        "{count} faults ({kind:?}) in {STATES} states and the README's recordings:\n{}",
        report.join("\n")
    );
}

#[test]
fn no_label_covers_another_leaves_its_panel_or_covers_a_marker() {
    assert_none(Fault::Text);
}

#[test]
fn no_robot_label_crosses_the_ground_the_rails_or_the_pose() {
    assert_none(Fault::RobotLine);
}

#[test]
fn no_phi_label_crosses_the_im_phi_ruler() {
    assert_none(Fault::Ruler);
}

#[test]
fn every_solution_number_stays_near_its_marker() {
    assert_none(Fault::Far);
}

/// The check itself: one label forced over another, one across the panel's edge and one over
/// a marker, added to what the robot view draws, are each found.
#[test]
fn the_check_finds_a_forced_overlap_crossing_and_covered_marker() {
    let mut r = common::renderer();
    let mut glyphs = Glyphs::new().expect("the font loads");
    let state = AppState::new(rprpr::model::PAPER_DESIGN);
    let layout = layout_scaled(&state, 1600, 900, 1.0);
    let frame = state.frame();
    r.renderer.prepare(&r.gpu, &frame, &layout).unwrap();
    let (panel, o) = r
        .renderer
        .overlays()
        .find(|(p, _)| *p == Panel::Robot)
        .expect("the robot view is drawn");
    let rect = layout.rect_of(panel).unwrap();
    let marks = markers(panel, rect, &frame, o, layout.pixels_per_point);
    assert!(panel_faults(panel, rect, &o.text, &marks, &glyphs).is_empty());
    let white = rprpr::render::Palette::of(Theme::Dark).text;
    let (first, _) = o.text.row_boxes(&glyphs)[0].clone();
    let forced: [(&str, [f32; 2]); 3] = [
        ("over", [first.x + 3.0, first.y]),
        ("leaves", [rect.right() - 5.0, rect.y + 0.5 * rect.h]),
        ("covers", [marks[0][0] - 5.0, marks[0][1] - 5.0]),
    ];
    for (kind, at) in forced {
        let mut text = o.text.clone();
        text.text(
            &mut glyphs,
            "A1",
            at,
            17.0,
            white,
            HAlign::Left,
            VAlign::Top,
        );
        let found = panel_faults(panel, rect, &text, &marks, &glyphs);
        assert!(found.iter().any(|f| f.contains(kind)), "{kind}: {found:?}");
    }
}

/// The line and distance checks themselves: the robot view's lines are all found, a label
/// forced onto each is caught, as is one forced across the Im φ ruler, and a solution number
/// drawn far from its sphere.
#[test]
fn the_check_finds_a_forced_crossing_of_each_line_and_a_far_number() {
    let mut r = common::renderer();
    let mut glyphs = Glyphs::new().expect("the font loads");
    let state = AppState::new(rprpr::model::PAPER_DESIGN);
    let layout = layout_scaled(&state, 1600, 900, 1.0);
    let ppp = layout.pixels_per_point;
    let frame = state.frame();
    r.renderer.prepare(&r.gpu, &frame, &layout).unwrap();
    let palette = Palette::of(Theme::Dark);
    let overlay = |panel: Panel| {
        r.renderer
            .overlays()
            .find(|(p, _)| *p == panel)
            .map(|(_, o)| o)
            .expect("the view is drawn")
    };
    let forced = |text: &TextList, at: Vec2, glyphs: &mut Glyphs| {
        let mut text = text.clone();
        // A small label centred on the point.
        text.text(
            glyphs,
            "A1",
            at.into(),
            13.0,
            palette.text,
            HAlign::Center,
            VAlign::Center,
        );
        text
    };
    let centre = |line: &Line| match line {
        Line::Capsule(a, b, _) => 0.5 * (*a + *b),
        Line::Polygon(p) => p.iter().copied().sum::<Vec2>() / p.len() as f32,
    };

    let rect = layout.rect_of(Panel::Robot).unwrap();
    let o = overlay(Panel::Robot);
    let lines = robot_lines(rect, &frame, o, ppp);
    let names: Vec<&str> = lines.iter().map(|(n, _)| *n).collect();
    for (name, count) in [
        ("the hatching", 1),
        ("the base line", 1),
        ("a rail", 2),
        ("an actuator", 6),
        ("the platform", 1),
        ("the carriage", 1),
    ] {
        assert_eq!(
            names.iter().filter(|n| **n == name).count(),
            count,
            "{name}: {names:?}"
        );
    }
    for (name, line) in &lines {
        let one = [(*name, line.clone())];
        let mut at = centre(line);
        if *name == "the base line" || *name == "the hatching" {
            at.x = rect.x + 0.8 * rect.w;
        }
        let text = forced(&o.text, at, &mut glyphs);
        let found = line_faults(Panel::Robot, &text, &one, &[], &glyphs);
        assert!(found.iter().any(|f| f.contains(name)), "{name}: {found:?}");
    }

    let rect = layout.rect_of(Panel::Phi).unwrap();
    let o = overlay(Panel::Phi);
    let ruler = phi_ruler(rect, o, &palette);
    assert_eq!(ruler.len(), 1, "{ruler:?}");
    assert!(line_faults(Panel::Phi, &o.text, &ruler, &[], &glyphs).is_empty());
    let text = forced(&o.text, centre(&ruler[0].1), &mut glyphs);
    assert_eq!(
        line_faults(Panel::Phi, &text, &ruler, &[], &glyphs).len(),
        1
    );

    // A number's record moved 40 points farther from its sphere, and its text with it.
    let placed = o.labels.placed();
    assert!(far_faults(Panel::Phi, &o.text, placed, ppp, &glyphs).is_empty());
    let number = placed
        .iter()
        .find(|p| p.importance == Importance::Number && p.owner.is_some())
        .expect("a sphere's number")
        .clone();
    let (owner, _) = number.owner.unwrap();
    let r = number.rect;
    let away = (Vec2::new(r.x + 0.5 * r.w, r.y + 0.5 * r.h) - owner).normalize_or(Vec2::X);
    let shift = 40.0 * ppp * away;
    let far = Record {
        rect: Rect::new(r.x + shift.x, r.y + shift.y, r.w, r.h),
        ..number.clone()
    };
    let mut text = o.text.clone();
    let size = axes_label_size(ppp);
    text.text(
        &mut glyphs,
        &far.text,
        [far.rect.x + 0.5 * far.rect.w, far.rect.y + 0.5 * far.rect.h],
        size,
        palette.text,
        HAlign::Center,
        VAlign::Center,
    );
    let found = far_faults(Panel::Phi, &text, &[far], ppp, &glyphs);
    assert!(
        found.iter().any(|f| f.contains("from its marker")),
        "{found:?}"
    );
}

/// The size of the views' small labels (tick labels, numbers) at `ppp`.
fn axes_label_size(ppp: f32) -> f32 {
    (17.0 * ppp).round()
}
