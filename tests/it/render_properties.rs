//! Properties of rendered pixels: markers where the model puts them, task-space tint by the
//! sign of det J, determinism, no state carried between frames, clear errors.

use crate::common;

use common::{FIG7B, PAPER, channel_distance, differing_pixels, pixel, renderer, srgb};
use rprpr::model::{ik, singular};
use rprpr::render::axes::{Mapping, plot_area};
use rprpr::render::frame::default_joint_point;
use rprpr::render::joint::shown_range;
use rprpr::render::{Frame, Layout, OffscreenTarget, Palette, Panel, Range2, Rect, Theme};

const W: u32 = 800;
const H: u32 = 500;

fn joint_mapping(frame: &Frame) -> Mapping {
    let plot = plot_area(Rect::new(0.0, 0.0, W as f32, H as f32), 1.0);
    Mapping {
        rect: plot,
        range: shown_range(frame, plot),
    }
}

#[test]
fn joint_markers_sit_where_the_model_says() {
    for theme in [Theme::Dark, Theme::Light] {
        let [l1, l2] = default_joint_point(&PAPER);
        let mut frame = Frame::at_joints(PAPER, l1, l2);
        frame.theme = theme;
        let palette = Palette::of(theme);
        let pixels = renderer()
            .render(&frame, &Layout::single(Panel::Joint, W, H))
            .unwrap();
        let map = joint_mapping(&frame);
        let at = |p: [f32; 2]| pixel(&pixels, W, p[0] as u32, p[1] as u32);

        // The joint point: a white square.
        let j = map.to_px(l1, l2);
        assert_eq!(at(j), [255, 255, 255], "{theme:?}: joint point");
        // lambda_0: a ring of radius 9 px in the lambda_0 colour (check its right-hand side).
        let q0 = singular::lambda_0(&PAPER);
        let c = map.to_px(q0.l1, q0.l2);
        assert!(
            channel_distance(at([c[0] + 9.0, c[1]]), srgb(palette.lambda_0)) <= 30,
            "{theme:?}: lambda_0 ring is {:?}",
            at([c[0] + 9.0, c[1]])
        );
        // lambda_pi: a square of half-side 8 px in the lambda_pi colour.
        let qpi = singular::lambda_pi(&PAPER);
        let c = map.to_px(qpi.l1, qpi.l2);
        assert!(
            channel_distance(at([c[0] + 8.0, c[1] + 3.0]), srgb(palette.lambda_pi)) <= 30,
            "{theme:?}: lambda_pi square is {:?}",
            at([c[0] + 8.0, c[1] + 3.0])
        );
        // Half-way between the two lambda points (deep inside R4 for this design) the field is
        // the R4 colour.
        let mid = map.to_px(0.5 * (q0.l1 + qpi.l1) + 0.1, 0.5 * (q0.l2 + qpi.l2) + 0.25);
        assert_eq!(singular::real_count(&PAPER, 0.7, 0.75), 4);
        assert!(
            channel_distance(at(mid), srgb(palette.r4)) <= 2,
            "{theme:?}: R4 at {mid:?} is {:?}",
            at(mid)
        );
    }
}

#[test]
fn task_tint_follows_the_sign_of_det_j() {
    for design in [PAPER, FIG7B] {
        let frame = Frame::at_joints(design, 1.0, 1.0);
        let palette = Palette::of(Theme::Dark);
        let pixels = renderer()
            .render(&frame, &Layout::single(Panel::Task, W, H))
            .unwrap();
        let plot = plot_area(Rect::new(0.0, 0.0, W as f32, H as f32), 1.0);
        let [y0, y1] = frame.ranges.task_y;
        let map = Mapping {
            rect: plot,
            range: Range2::new(-std::f64::consts::PI, std::f64::consts::PI, y0, y1),
        };
        let (pos, neg) = (srgb(palette.task_positive), srgb(palette.task_negative));
        let mut checked = 0;
        for i in 0..25 {
            for k in 0..15 {
                let phi = -3.0 + 6.0 * f64::from(i) / 24.0;
                let y = y0 + (y1 - y0) * (0.05 + 0.9 * f64::from(k) / 14.0);
                let det = ik::jacobian_det_numerator(&design, y, phi);
                // Skip points within 8 px of the curve (first-order distance |f| / |grad f| with
                // the gradient per pixel, by central differences) and of the lambda markers.
                let f = |phi: f64, y: f64| ik::jacobian_det_numerator(&design, y, phi);
                let [sx, sy] = map.scale();
                let h = 1e-6;
                let gx = (f(phi + h, y) - f(phi - h, y)) / (2.0 * h) / sx;
                let gy = (f(phi, y + h) - f(phi, y - h)) / (2.0 * h) / sy;
                if det.abs() / gx.hypot(gy) < 8.0 || (phi.abs() < 0.3 && y.abs() < 0.3) {
                    continue;
                }
                let p = map.to_px(phi, y);
                // ... and of the solution markers and their labels.
                let near_marker = frame.solutions.iter().filter(|s| s.real).any(|s| {
                    let m = map.to_px(s.phi.re, s.y.re);
                    (m[0] - p[0]).abs() < 30.0 && (m[1] - p[1]).abs() < 30.0
                });
                if near_marker {
                    continue;
                }
                let (x, yy) = (p[0].floor() as u32 + 2, p[1].floor() as u32 + 2);
                let got = pixel(&pixels, W, x, yy);
                let (want, other) = if det > 0.0 { (pos, neg) } else { (neg, pos) };
                // Grid lines brighten both tints alike: the right one must stay the nearer.
                let d2 = |a: [u8; 3], b: [u8; 3]| {
                    (0..3)
                        .map(|i| (i32::from(a[i]) - i32::from(b[i])).pow(2))
                        .sum::<i32>()
                };
                assert!(
                    d2(got, want) < d2(got, other),
                    "{design:?}: at phi {phi:.2}, y {y:.2} (det J numerator {det:.3}) the tint \
                     is {got:?}, expected {want:?}"
                );
                checked += 1;
            }
        }
        assert!(checked > 100, "only {checked} points checked");
    }
}

#[test]
fn frames_are_deterministic_and_independent() {
    let mut r = renderer();
    let layout = Layout::subset(960, 540, false, &[Panel::Joint, Panel::Task, Panel::YPlane]);
    let a = Frame::at_joints(PAPER, 1.0, 0.5);
    let [l1, l2] = default_joint_point(&FIG7B);
    let mut b = Frame::at_joints(FIG7B, l1, l2);
    b.theme = Theme::Light;
    let first = r.render(&a, &layout).unwrap();
    let other = r.render(&b, &layout).unwrap();
    let again = r.render(&a, &layout).unwrap();
    assert!(first == again, "the same frame rendered twice differs");
    assert!(first != other, "two different frames gave the same pixels");
    // A fresh renderer gives the same bytes as a used one.
    let fresh = renderer().render(&a, &layout).unwrap();
    assert!(first == fresh, "a fresh renderer draws differently");
}

#[test]
fn a_changed_layout_leaves_nothing_of_the_previous_frame() {
    // The background is copied only outside the rectangles the cached fields covered in the
    // previous frame; when the layout moves them, the pixels must still be those of a fresh
    // renderer drawing the new layout alone.
    let frame = Frame::at_joints(PAPER, 1.0, 0.5);
    let mut light = frame.clone();
    light.theme = Theme::Light;
    let layouts = [
        Layout::subset(960, 540, false, &[Panel::Joint, Panel::Task, Panel::YPlane]),
        Layout::subset(960, 540, false, &[Panel::Robot, Panel::Phi]),
        Layout::subset(960, 540, false, &[Panel::Task, Panel::Joint]),
        Layout::single(Panel::Robot, 960, 540),
        Layout::subset(700, 500, false, &[Panel::YPlane, Panel::Joint]),
    ];
    let mut r = renderer();
    for (k, layout) in layouts.iter().chain(layouts.iter().rev()).enumerate() {
        let frame = if k % 3 == 2 { &light } else { &frame };
        let used = r.render(frame, layout).unwrap();
        let fresh = renderer().render(frame, layout).unwrap();
        assert_eq!(
            differing_pixels(&used, &fresh),
            0,
            "frame {k} of the sequence"
        );
    }
}

#[test]
fn missing_views_and_bad_targets_are_clear_errors() {
    let mut r = renderer();
    let frame = Frame::at_joints(PAPER, 1.0, 0.5);
    // Every panel has a view now: the full layout renders.
    r.render(&frame, &Layout::full(640, 360, false)).unwrap();
    let max = r.gpu.max_texture_side();
    let e = OffscreenTarget::new(&r.gpu.device, max + 1, 16)
        .err()
        .expect("oversized target must fail");
    assert!(
        e.to_string().contains("exceeds what this device allows"),
        "{e}"
    );
    let e = OffscreenTarget::new(&r.gpu.device, 0, 16)
        .err()
        .expect("empty");
    assert!(e.to_string().contains("at least 1x1"), "{e}");
}

#[test]
fn fields_are_redrawn_only_when_their_inputs_change() {
    let mut r = renderer();
    let layout = Layout::subset(960, 540, false, &[Panel::Joint, Panel::Task, Panel::YPlane]);
    let mut frame = Frame::at_joints(PAPER, 1.0, 0.5);
    r.render(&frame, &layout).unwrap();
    let after_first = r.renderer.cache_redraws();
    assert_eq!(
        after_first, 3,
        "the joint and task fields and the y-plane ground are drawn once"
    );
    // Moving the joint point (and the selection) changes no field, as long as the ranges stay
    // (the caller owns them: an app keeps the y plane's range steady while the point moves).
    let ranges = frame.ranges;
    for k in 0..5 {
        frame = Frame::at_joints(PAPER, 1.0 + 0.02 * f64::from(k), 0.5);
        frame.ranges = ranges;
        frame.selected = k as usize % 6;
        r.render(&frame, &layout).unwrap();
    }
    assert_eq!(r.renderer.cache_redraws(), after_first);
    // A new design changes both; a new theme too.
    let [l1, l2] = default_joint_point(&FIG7B);
    let mut other = Frame::at_joints(FIG7B, l1, l2);
    r.render(&other, &layout).unwrap();
    assert_eq!(r.renderer.cache_redraws(), after_first + 3);
    other.theme = Theme::Light;
    r.render(&other, &layout).unwrap();
    assert_eq!(r.renderer.cache_redraws(), after_first + 6);
}

#[test]
fn the_single_pass_path_gives_the_same_pixels() {
    // Window surfaces may not allow copies into them: the renderer then draws the cached
    // fields with a copy shader inside the one pass. Same pixels either way.
    let layout = Layout::subset(960, 540, false, &[Panel::Joint, Panel::Task, Panel::YPlane]);
    let frame = Frame::at_joints(PAPER, 1.0, 0.5);
    let mut r = renderer();
    let copied = r.render(&frame, &layout).unwrap();
    r.set_target_copy_dst(false);
    let drawn = r.render(&frame, &layout).unwrap();
    assert!(copied == drawn, "the copy and the single-pass paths differ");
}

#[test]
fn grid_lines_drawn_in_their_own_bands_are_the_pixels_of_one_pass() {
    // Each per-pixel field (joint, task, the y plane's and the plots' grounds, the design
    // map) draws its grid in a second pass over bands around the lines: the same pixels as
    // one pass in which every pixel looks for its line. Fractional scales give fractional
    // line widths, whose coverage reaches furthest from the line.
    let mut state = rprpr::app::AppState::default();
    state
        .load_scene(&rprpr::scene::presets::preset("singular-transition").unwrap())
        .unwrap();
    state.run();
    for _ in 0..90 {
        state.tick(1.0 / 60.0);
    }
    let frame = state.frame();
    assert!(!frame.samples.is_empty());
    let panels = [
        Panel::Joint,
        Panel::Task,
        Panel::YPlane,
        Panel::Plots,
        Panel::DesignMap,
    ];
    let mut r = renderer();
    for (width, height, ppp) in [(1600, 900, 1.0), (1400, 1000, 1.25), (2200, 1400, 1.75)] {
        let mut layout = Layout::subset(width, height, true, &panels);
        layout.pixels_per_point = ppp;
        r.renderer.set_grid_in_one_pass(false);
        let bands = r.render(&frame, &layout).unwrap();
        r.renderer.set_grid_in_one_pass(true);
        let one_pass = r.render(&frame, &layout).unwrap();
        assert_eq!(
            differing_pixels(&bands, &one_pass),
            0,
            "{width}x{height} at {ppp} px/pt"
        );
    }
}

#[test]
fn render_rgba_covers_the_requested_size() {
    let frame = Frame::at_joints(PAPER, 1.0, 0.5);
    let pixels = rprpr::render::render_rgba(&frame, 321, 123, Some(Panel::YPlane)).unwrap();
    assert_eq!(pixels.len(), 321 * 123 * 4);
    // The full layout (every view; the controls area is left to the window's UI).
    let full = rprpr::render::render_rgba(&frame, 320, 200, None).unwrap();
    assert_eq!(full.len(), 320 * 200 * 4);
}
