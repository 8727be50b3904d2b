//! Pixels of the robot view and the time plots where the model puts them: the base joints at
//! `base_joint_positions`, the rods ending at B1 and B2 in the selected solution's colours, the
//! notice instead of a robot outside R4, the plotted lines and the time marker.

use crate::common;

use common::{FIG7B, PAPER, channel_distance, frames, pixel, renderer, srgb};
use rprpr::model::{Design, ik};
use rprpr::render::axes::Mapping;
use rprpr::render::palette::Rgba;
use rprpr::render::plots::{self, Actuator};
use rprpr::render::robot::{self, PartColours};
use rprpr::render::{Frame, Layout, Palette, Panel, Range2, Rect, Theme};

const W: u32 = 800;
const H: u32 = 500;

fn viewport() -> Rect {
    Rect::new(0.0, 0.0, W as f32, H as f32)
}

/// The pose `(y, phi)` with that solution selected, in `theme`.
fn pose_frame(design: Design, y: f64, phi: f64, theme: Theme) -> Frame {
    let mut frame = frames::pose_frame(design, y, phi);
    frame.theme = theme;
    frame
}

fn towards(from: [f32; 2], to: [f32; 2], distance: f32) -> [f32; 2] {
    let d = [to[0] - from[0], to[1] - from[1]];
    let l = d[0].hypot(d[1]);
    [from[0] + d[0] / l * distance, from[1] + d[1] / l * distance]
}

fn midpoint(a: [f32; 2], b: [f32; 2]) -> [f32; 2] {
    [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])]
}

#[test]
fn robot_parts_sit_where_the_model_says() {
    let pi = std::f64::consts::PI;
    let cases = [
        (PAPER, 0.75, 0.3, Theme::Dark),
        (PAPER, 0.75, 0.3, Theme::Light),
        (FIG7B, 0.8, pi - 0.3, Theme::Dark),
    ];
    let mut r = renderer();
    for (design, y, phi, theme) in cases {
        let frame = pose_frame(design, y, phi, theme);
        let palette = Palette::of(theme);
        let colours = PartColours::of(&palette, frame.selected);
        let pixels = r
            .render(&frame, &Layout::single(Panel::Robot, W, H))
            .unwrap();
        let at = |p: [f32; 2]| pixel(&pixels, W, p[0] as u32, p[1] as u32);
        let near = |p: [f32; 2], want: Rgba, what: &str| {
            let got = at(p);
            assert!(
                channel_distance(got, srgb(want)) <= 6,
                "{design:?} {theme:?}: {what} at {p:?} is {got:?}, expected {:?}",
                srgb(want)
            );
        };

        let map = robot::mapping(&frame, viewport(), 1.0);
        let u = robot::part_unit(&map, &design, 1.0);
        let pose = robot::pose_pixels(&frame, viewport(), 1.0).unwrap();
        let [a1, a2] = robot::base_joint_positions(&frame, viewport(), 1.0);
        assert_eq!([a1, a2], [pose.a1, pose.a2]);
        // The base joints: a light disc around a dark pin, right where the helper says.
        let base_r = robot::size::BASE_JOINT * u;
        for a in [a1, a2] {
            near(
                [a[0] + 0.65 * base_r, a[1]],
                palette.marker,
                "base joint disc",
            );
            assert!(
                channel_distance(at(a), srgb(palette.marker)) > 100,
                "{theme:?}: the pin at {a:?} is {:?}",
                at(a)
            );
        }
        // Each actuator: its housing from the base joint in the solution's colour, its rod
        // from the housing's end to the platform joint in the rod colour, and the platform
        // joint's disc at the rod's end.
        let joint_r = robot::size::JOINT * u;
        for (a, e, b) in [
            (pose.a1, pose.housing_ends[0], pose.b1),
            (pose.a2, pose.housing_ends[1], pose.b2),
        ] {
            near(
                towards(
                    a,
                    e,
                    base_r + 0.5 * (e[0] - a[0]).hypot(e[1] - a[1]).min(40.0),
                ),
                colours.body,
                "housing",
            );
            near(midpoint(e, b), colours.rod, "rod");
            // Just outside the platform's rounded end around B, the rod still shows...
            let clear = joint_r + 1.5 * u + robot::size::OUTLINE * u + 4.0;
            near(towards(b, a, clear), colours.rod, "rod near its end");
            // ...and at B is the joint.
            near(
                [b[0] + 0.65 * joint_r, b[1]],
                palette.marker,
                "platform joint disc",
            );
        }
        // The platform between the pivot and B1, clear of the joints.
        near(midpoint(pose.pivot, pose.b1), colours.body, "platform");
    }
}

#[test]
fn a_longer_actuator_shows_more_rod_not_more_housing() {
    // The same platform angle, the pivot higher: both actuators lengthen.
    let mut frame_short = pose_frame(PAPER, 0.6, 0.3, Theme::Dark);
    let mut frame_long = pose_frame(PAPER, 0.9, 0.3, Theme::Dark);
    // The same world rectangle for both (holding both poses, no ghosts), so pixels compare.
    for f in [&mut frame_short, &mut frame_long] {
        f.ranges.robot = Range2::new(-2.0, 2.0, -2.0, 2.0);
        f.ghosts = false;
    }
    assert_eq!(
        robot::mapping(&frame_short, viewport(), 1.0),
        robot::mapping(&frame_long, viewport(), 1.0)
    );
    let short = robot::pose_pixels(&frame_short, viewport(), 1.0).unwrap();
    let long = robot::pose_pixels(&frame_long, viewport(), 1.0).unwrap();
    let len = |a: [f32; 2], b: [f32; 2]| (b[0] - a[0]).hypot(b[1] - a[1]);
    for k in 0..2 {
        let (a_s, b_s) = ([short.a1, short.a2][k], [short.b1, short.b2][k]);
        let (a_l, b_l) = ([long.a1, long.a2][k], [long.b1, long.b2][k]);
        let housing_s = len(a_s, short.housing_ends[k]);
        let housing_l = len(a_l, long.housing_ends[k]);
        assert!(
            (housing_s - housing_l).abs() < 0.5,
            "{housing_s} {housing_l}"
        );
        let rod_s = len(short.housing_ends[k], b_s);
        let rod_l = len(long.housing_ends[k], b_l);
        assert!(
            rod_l > rod_s + 10.0,
            "actuator {}: rod {rod_s} -> {rod_l}",
            k + 1
        );
    }
}

/// How many pixels are within `tolerance` of `colour`.
fn count_near(pixels: &[u8], colour: [u8; 3], tolerance: u8) -> usize {
    pixels
        .chunks_exact(4)
        .filter(|p| channel_distance([p[0], p[1], p[2]], colour) <= tolerance)
        .count()
}

#[test]
fn outside_r4_only_the_base_and_the_notice_are_drawn() {
    let mut r = renderer();
    for theme in [Theme::Dark, Theme::Light] {
        let palette = Palette::of(theme);
        let mut frame = Frame::at_joints(PAPER, 0.3, 1.5);
        frame.theme = theme;
        let pixels = r
            .render(&frame, &Layout::single(Panel::Robot, W, H))
            .unwrap();
        // No part of any solution's robot (nor a ghost) anywhere.
        for i in 0..6 {
            let parts = PartColours::of(&palette, i);
            assert_eq!(count_near(&pixels, srgb(parts.body), 3), 0, "solution {i}");
        }
        // The notice's border, in the reference colour, is long: a card across the panel.
        let border = count_near(&pixels, srgb(palette.reference), 10);
        assert!(border > 1500, "{theme:?}: {border} border pixels");
        // The base joints are still drawn.
        let [a1, _] = robot::base_joint_positions(&frame, viewport(), 1.0);
        let map = robot::mapping(&frame, viewport(), 1.0);
        let base_r = robot::size::BASE_JOINT * robot::part_unit(&map, &PAPER, 1.0);
        let p = pixel(&pixels, W, (a1[0] + 0.65 * base_r) as u32, a1[1] as u32);
        assert!(channel_distance(p, srgb(palette.marker)) <= 6, "{p:?}");
    }
    // A complex solution selected where real ones exist: the notice again, no robot.
    let (l1, l2) = ik::inverse(&PAPER, 0.75, 0.3);
    let mut frame = Frame::at_joints(PAPER, l1, l2);
    frame.selected = frame.solutions.iter().position(|s| !s.real).unwrap();
    let pixels = r
        .render(&frame, &Layout::single(Panel::Robot, W, H))
        .unwrap();
    let palette = Palette::of(Theme::Dark);
    for i in 0..6 {
        let parts = PartColours::of(&palette, i);
        assert_eq!(count_near(&pixels, srgb(parts.body), 3), 0, "solution {i}");
    }
    assert!(count_near(&pixels, srgb(palette.reference), 10) > 1000);
}

#[test]
fn ghosts_follow_the_flag() {
    let mut r = renderer();
    let mut frame = pose_frame(PAPER, 0.75, 0.3, Theme::Dark);
    let layout = Layout::single(Panel::Robot, W, H);
    let with = r.render(&frame, &layout).unwrap();
    frame.ghosts = false;
    let without = r.render(&frame, &layout).unwrap();
    // Halfway along each other real mode's actuators and platform halves, a ghost shows only
    // with the flag (somewhere: the selected robot and the labels cover some of it); the
    // mapping is the same either way (the range holds every real mode).
    let map = robot::mapping(&frame, viewport(), 1.0);
    let mut shown = 0;
    for (i, s) in frame.solutions.iter().enumerate() {
        if !s.real || i == frame.selected {
            continue;
        }
        let p = ik::points(&PAPER, s.y.re, s.phi.re);
        let mid = |a: [f64; 2], b: [f64; 2]| map.to_px(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]));
        let seen = [
            mid(p.pivot, p.b1),
            mid(p.pivot, p.b2),
            mid(p.a1, p.b1),
            mid(p.a2, p.b2),
        ]
        .iter()
        .any(|m| {
            let (a, b) = (
                pixel(&with, W, m[0] as u32, m[1] as u32),
                pixel(&without, W, m[0] as u32, m[1] as u32),
            );
            channel_distance(a, b) > 20
        });
        shown += usize::from(seen);
    }
    assert_eq!(shown, 3, "{shown} of 3 ghosts seen");
    assert!(with != without);
}

fn simulated_frame(preset: &str, time: f64, theme: Theme) -> Frame {
    let mut frame = frames::simulated_frame(preset, time);
    frame.theme = theme;
    frame
}

#[test]
fn plotted_lines_and_the_time_marker_sit_at_the_data() {
    let mut r = renderer();
    for theme in [Theme::Dark, Theme::Light] {
        let palette = Palette::of(theme);
        let frame = simulated_frame("singular-transition", 0.6, theme);
        let pixels = r
            .render(&frame, &Layout::single(Panel::Plots, W, H))
            .unwrap();
        let (rects, _) = plots::plot_rects(viewport(), 1.0);
        let t = plots::time_range(&frame.samples).unwrap();
        for (k, which) in Actuator::BOTH.into_iter().enumerate() {
            let [lo, hi] = plots::length_range(&frame.samples, which).unwrap();
            let map = Mapping {
                rect: rects[k],
                range: Range2::new(t[0], t[1], lo, hi),
            };
            // The actual length is a solid line in the text colour: at every 0.25 s in the
            // flat part (after 1.2 s), the pixel on the line is that colour.
            for step in 0..7 {
                let time = 1.25 + 0.25 * f64::from(step);
                let v = plots::value_at(&frame.samples, time, |s| which.actual(s)).unwrap();
                let p = map.to_px(time, v);
                let got = pixel(&pixels, W, p[0] as u32, p[1] as u32);
                assert!(
                    channel_distance(got, srgb(palette.text)) <= 40,
                    "{theme:?} l{}: at t = {time} the line pixel is {got:?}",
                    k + 1
                );
            }
            // The reference is dashed in the reference colour: along its row between 1.5 s
            // and 2.5 s some pixels are that colour and some are not.
            let v = plots::value_at(&frame.samples, 2.0, |s| which.reference(s)).unwrap();
            let row = map.to_px(2.0, v)[1] as u32;
            let (x0, x1) = (map.to_px(1.5, v)[0] as u32, map.to_px(2.5, v)[0] as u32);
            let red = (x0..x1)
                .filter(|&x| {
                    channel_distance(pixel(&pixels, W, x, row), srgb(palette.reference)) <= 40
                })
                .count();
            let span = (x1 - x0) as usize;
            assert!(
                red > span / 4 && red < span * 9 / 10,
                "{theme:?} l{}: {red} of {span} reference pixels",
                k + 1
            );
            // The time marker: a vertical line at t = 0.6 s down the plot.
            let x = map.to_px(0.6, lo)[0] as u32;
            let y = (rects[k].y + 0.9 * rects[k].h) as u32;
            let got = pixel(&pixels, W, x, y);
            assert!(
                channel_distance(got, srgb(palette.text_muted)) <= 12,
                "{theme:?}: marker pixel {got:?}"
            );
        }
    }
}

#[test]
fn many_samples_are_decimated_and_still_drawn() {
    // 60 000 samples (10 minutes at 100 Hz): the frame draws, with its text. How long it
    // takes is a figure of `cargo bench --bench render` (plots_60000_samples), not a bound
    // here: a test's wall-clock time depends on the machine and its load.
    let frame = frames::long_plots_frame();
    let mut r = renderer();
    let layout = Layout::single(Panel::Plots, W, H);
    r.render(&frame, &layout).unwrap();
    let pixels = r.render(&frame, &layout).unwrap();
    assert!(count_near(&pixels, srgb(Palette::of(Theme::Dark).text), 30) > 2000);
}

#[test]
fn plot_grounds_are_cached_and_both_paths_agree() {
    let layout = Layout::subset(960, 540, true, &[Panel::Robot, Panel::Plots]);
    let mut frame = simulated_frame("singular-transition", 0.5, Theme::Dark);
    let mut r = renderer();
    let copied = r.render(&frame, &layout).unwrap();
    // The two plots' grounds, drawn once; moving the time marker redraws neither.
    assert_eq!(r.renderer.cache_redraws(), 2);
    for k in 0..4 {
        frame.time = Some(0.5 + 0.5 * f64::from(k));
        r.render(&frame, &layout).unwrap();
    }
    assert_eq!(r.renderer.cache_redraws(), 2);
    // Without copies into the target (some window surfaces), the same pixels.
    frame.time = Some(0.5);
    r.set_target_copy_dst(false);
    let drawn = r.render(&frame, &layout).unwrap();
    assert!(copied == drawn, "the copy and the single-pass paths differ");
    // The empty state after a simulation: no stale plot ground is left behind.
    frame.samples.clear();
    r.set_target_copy_dst(true);
    let empty = r.render(&frame, &layout).unwrap();
    let fresh = renderer().render(&frame, &layout).unwrap();
    assert!(
        empty == fresh,
        "a used renderer draws the empty state differently"
    );
}
