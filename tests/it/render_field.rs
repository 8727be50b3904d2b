//! The shader's joint-space field against the CPU: `render --bare` must classify the pixels as
//! `model::singular::real_count` (and `rprpr field`) does, on at least 99.5 % of them.

use crate::common;

use common::{FIG7B, PAPER, channel_distance, pixel, renderer};
use rprpr::model::{Design, singular};
use rprpr::render::{BareColours, Frame, Layout, Panel, Range2, ViewRange};
use std::process::Command;

const INSIDE: [u8; 3] = [0x3a, 0x7b, 0xd5];
const OUTSIDE: [u8; 3] = [0x14, 0x18, 0x20];

/// Renders the bare field of `design` over `range` and returns the fraction of pixels whose
/// class agrees with the CPU at the pixel centre. Every pixel must be exactly one of the two
/// colours.
fn agreement(design: Design, range: Range2, width: u32, height: u32) -> f64 {
    let mut frame = Frame::at_joints(design, 1.0, 1.0);
    frame.ranges.joint = ViewRange {
        range,
        equal_aspect: true, // ignored when bare: the image covers exactly `range`
    };
    frame.bare = Some(BareColours {
        inside: INSIDE,
        outside: OUTSIDE,
    });
    let mut r = renderer();
    let pixels = r
        .render(&frame, &Layout::single(Panel::Joint, width, height))
        .expect("render");
    let (dx, dy) = (
        range.width() / f64::from(width),
        range.height() / f64::from(height),
    );
    let mut agree = 0usize;
    let mut inside = 0usize;
    for y in 0..height {
        let l2 = range.y_max - (f64::from(y) + 0.5) * dy;
        for x in 0..width {
            let l1 = range.x_min + (f64::from(x) + 0.5) * dx;
            let p = pixel(&pixels, width, x, y);
            assert!(
                p == INSIDE || p == OUTSIDE,
                "pixel ({x}, {y}) is {p:?}, neither of the two bare colours"
            );
            let cpu = singular::real_count(&design, l1, l2) == 4;
            agree += usize::from((p == INSIDE) == cpu);
            inside += usize::from(cpu);
        }
    }
    let total = (width * height) as usize;
    // A view that is all one class would test nothing.
    assert!(
        inside > total / 20 && inside < total * 19 / 20,
        "{design:?}: R4 covers {inside} of {total} pixels; choose a view with both classes"
    );
    agree as f64 / total as f64
}

fn assert_agrees(design: Design, range: Range2) {
    let a = agreement(design, range, 480, 360);
    assert!(
        a >= 0.995,
        "{design:?} over {range:?}: GPU and CPU agree on only {:.3} % of the pixels",
        100.0 * a
    );
}

#[test]
fn paper_design_agrees_with_cpu() {
    assert_agrees(PAPER, Range2::new(0.0, 2.5, 0.0, 2.0));
}

#[test]
fn fig7b_agrees_with_cpu() {
    assert_agrees(FIG7B, Range2::new(0.0, 3.5, 0.0, 2.5));
}

#[test]
fn a1_close_to_a2_agrees_with_cpu() {
    // Fig. 7d: both quadruple points (nearly) on the curve; Q = 2 b1 b2 (a1 - a2)/K is tiny.
    let design = Design::new(-0.19, -0.2, 0.6, 0.5).unwrap();
    assert_agrees(design, Range2::new(0.0, 2.0, 0.0, 2.0));
    let closer = Design::new(-0.1999, -0.2, 0.6, 0.5).unwrap();
    assert_agrees(closer, Range2::new(0.0, 2.0, 0.0, 2.0));
}

#[test]
fn other_scales_and_views_agree_with_cpu() {
    // A large robot (tens of metres) and a small one (millimetres): f32 must not overflow.
    assert_agrees(
        Design::new(40.0, -20.0, 60.0, 50.0).unwrap(),
        Range2::new(0.0, 250.0, 0.0, 200.0),
    );
    assert_agrees(
        Design::new(0.004, -0.002, 0.006, 0.005).unwrap(),
        Range2::new(0.0, 0.025, 0.0, 0.02),
    );
    // A view with negative lengths and a non-square aspect.
    assert_agrees(PAPER, Range2::new(-1.0, 3.0, -0.5, 1.5));
}

/// `rprpr render --bare` and `rprpr field --out` over the same view and size give the same
/// picture (the two programs share nothing but the model).
#[test]
fn render_bare_matches_rprpr_field() {
    let dir = std::env::temp_dir().join(format!("rprpr-bare-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for design in ["0.4,-0.2,0.6,0.5", "-1,-0.2,0.6,0.5", "-0.19,-0.2,0.6,0.5"] {
        let cpu = dir.join("cpu.png");
        let gpu = dir.join("gpu.png");
        let run = |args: &[&str]| {
            let out = Command::new(env!("CARGO_BIN_EXE_rprpr"))
                .arg(format!("--design={design}"))
                .args(args)
                .env("NODEVICE_SELECT", "1")
                .output()
                .expect("run rprpr");
            assert!(
                out.status.success(),
                "rprpr {args:?} failed: {}",
                String::from_utf8_lossy(&out.stderr)
            );
        };
        let (view, size) = ("0.05,2.45,0.05,1.85", "360x270");
        run(&[
            "field",
            "--view",
            view,
            "--size",
            size,
            "--out",
            cpu.to_str().unwrap(),
        ]);
        run(&[
            "render",
            "--panel",
            "joint",
            "--bare",
            "--view",
            view,
            "--size",
            size,
            "--out",
            gpu.to_str().unwrap(),
        ]);
        let a = image::open(&cpu).unwrap().into_rgb8();
        let b = image::open(&gpu).unwrap().into_rgb8();
        assert_eq!(a.dimensions(), b.dimensions());
        let same = a
            .pixels()
            .zip(b.pixels())
            .filter(|(p, q)| channel_distance(p.0, q.0) == 0)
            .count();
        let fraction = same as f64 / f64::from(a.width() * a.height());
        assert!(
            fraction >= 0.995,
            "design {design}: only {:.3} % of pixels identical",
            100.0 * fraction
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
