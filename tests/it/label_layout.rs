//! Issue 28: no label over another, none cut off at its panel's edge, none over a marker, in
//! any view, state, window size, text scale or theme. The boxes are read from what is drawn:
//! each view's `TextList` and `ShapeList` (what the SVG writer writes), after the renderer has
//! prepared the whole window's frame.
//!
//! A seeded loop over random states (presets at random times, joint points, selections, time
//! plots and the design map on or off), every window size README.md and docs/ name, three text
//! scales and both themes.

use crate::common;

use rprpr::app::frame::layout_scaled;
use rprpr::app::state::AppState;
use rprpr::render::phi::{project_solution, scene_rect};
use rprpr::render::shapes::{ShapeInstance, ShapeKind};
use rprpr::render::text::{Glyphs, HAlign, TextList, VAlign};
use rprpr::render::{Frame, Layout, OffscreenRenderer, Panel, Rect, Theme};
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

/// Every fault of one drawn frame, as lines of a report.
fn faults(r: &OffscreenRenderer, glyphs: &Glyphs, layout: &Layout, frame: &Frame) -> Vec<String> {
    let mut out = Vec::new();
    for (panel, o) in r.renderer.overlays() {
        if let Some(rect) = layout.rect_of(panel) {
            let m = markers(panel, rect, frame, o, layout.pixels_per_point);
            out.extend(panel_faults(panel, rect, &o.text, &m, glyphs));
        }
    }
    out
}

/// Draws the random states and returns how many faults each kind of state had, with the first
/// lines of each.
fn survey(seed: u64, states: usize) -> (usize, Vec<String>) {
    let mut r = common::renderer();
    let glyphs = Glyphs::new().expect("the font loads");
    let mut rng = Rng(seed);
    let (mut count, mut report) = (0, Vec::new());
    for k in 0..states {
        let (state, what) = random_state(&mut rng, k);
        let (w, h) = SIZES[(k / 6) % SIZES.len()];
        let layout = layout_scaled(&state, w, h, 1.0);
        let frame = state.frame();
        r.renderer
            .prepare(&r.gpu, &frame, &layout)
            .expect("the frame prepares");
        let found = faults(&r, &glyphs, &layout, &frame);
        if !found.is_empty() {
            count += found.len();
            report.push(format!("state {k}: {w}x{h}, {what}:"));
            report.extend(found.into_iter().map(|f| format!("    {f}")));
        }
    }
    (count, report)
}

#[test]
fn no_label_covers_another_leaves_its_panel_or_covers_a_marker() {
    let (count, report) = survey(28, STATES);
    assert!(
        count == 0,
        "{count} faults in {STATES} states:\n{}",
        report.join("\n")
    );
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
