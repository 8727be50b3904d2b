//! The design map: `rprpr design-map --bare` against `rprpr singular` at sampled points (many
//! of them next to the class boundaries), the GPU view's field against the CPU grid, a snapshot
//! of the view, the command's errors, and the window's hook (click in the map, keep b1, b2).

use crate::common;

use common::{PAPER, channel_distance, check_snapshot, pixel, renderer, rprpr};
use rprpr::app::input::Pointer;
use rprpr::app::state::AppState;
use rprpr::model::Design;
use rprpr::model::design_map::{DesignClass, DesignRect, classify_grid};
use rprpr::render::design_map::{BARE_COLOURS, bare_colour, mapping, plot_and_legend};
use rprpr::render::frame::default_joint_point;
use rprpr::render::{BareColours, Frame, Layout, Panel, Range2, Rect, ViewRange};
use serde_json::Value;
use std::path::PathBuf;

fn temp_dir(tag: &str) -> PathBuf {
    common::temp_dir(&format!("dmap-{tag}"))
}

fn ok_stdout(args: &[&str]) -> String {
    let out = rprpr(args);
    assert!(
        out.status.success(),
        "{args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("utf-8")
}

/// The class `rprpr singular --design A1,A2,B1,B2 --json` reports: lambda_pi if it is
/// enclosable, else lambda_0 if that is, else neither; invalid if the design is refused.
fn singular_class(a1: f64, a2: f64, b1: f64, b2: f64) -> DesignClass {
    // `{:?}` prints the shortest decimal that parses back to the same f64.
    let design = format!("--design={a1:?},{a2:?},{b1:?},{b2:?}");
    let out = rprpr(&["singular", &design, "--json"]);
    if !out.status.success() {
        return DesignClass::Invalid;
    }
    let v: Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let pi = v["lambda_pi"]["enclosable"].as_bool().expect("bool");
    let zero = v["lambda_0"]["enclosable"].as_bool().expect("bool");
    assert!(!(pi && zero), "both enclosable at {design}");
    if pi {
        DesignClass::LambdaPi
    } else if zero {
        DesignClass::Lambda0
    } else {
        DesignClass::Neither
    }
}

fn class_of_colour(c: [u8; 3]) -> DesignClass {
    let i = BARE_COLOURS
        .iter()
        .position(|b| *b == c)
        .unwrap_or_else(|| panic!("{c:?} is none of the bare colours"));
    DesignClass::ALL[i]
}

#[test]
fn bare_png_agrees_with_rprpr_singular_at_sampled_points() {
    let dir = temp_dir("bare");
    let (b1, b2) = (0.6, 0.5);
    let rect = DesignRect {
        a1_min: -1.5,
        a1_max: 1.3,
        a2_min: -1.4,
        a2_max: 1.2,
    };
    let (w, h) = (280usize, 260usize);
    let out = dir.join("bare.png");
    ok_stdout(&[
        "--design=0.4,-0.2,0.6,0.5",
        "design-map",
        "--bare",
        "--range=-1.5,1.3,-1.4,1.2",
        "--size",
        "280x260",
        "--out",
        out.to_str().unwrap(),
    ]);
    let image = image::open(&out).unwrap().into_rgb8();
    assert_eq!(image.dimensions(), (w as u32, h as u32));
    let class_at =
        |col: usize, row: usize| class_of_colour(image.get_pixel(col as u32, row as u32).0);

    let mut samples: Vec<(usize, usize)> = Vec::new();
    // The three named designs' pixels.
    let dx = (rect.a1_max - rect.a1_min) / w as f64;
    let dy = (rect.a2_max - rect.a2_min) / h as f64;
    let pixel_of = |a1: f64, a2: f64| {
        (
            ((a1 - rect.a1_min) / dx) as usize,
            ((rect.a2_max - a2) / dy) as usize,
        )
    };
    for ((a1, a2), want) in [
        ((0.4, -0.2), DesignClass::LambdaPi),
        ((-1.0, -0.2), DesignClass::Lambda0),
        ((1.0, 0.8), DesignClass::Neither),
    ] {
        let (c, r) = pixel_of(a1, a2);
        assert_eq!(class_at(c, r), want, "pixel of ({a1}, {a2})");
        samples.push((c, r));
    }
    // Pixels on both sides of every kind of class boundary, spread over the rows.
    let mut boundary_kinds = std::collections::HashSet::new();
    let mut boundary = 0;
    for row in (0..h).step_by(13) {
        for col in 1..w {
            let (l, r) = (class_at(col - 1, row), class_at(col, row));
            if l != r {
                samples.push((col - 1, row));
                samples.push((col, row));
                boundary_kinds.insert((l.index().min(r.index()), l.index().max(r.index())));
                boundary += 1;
            }
        }
    }
    assert!(boundary >= 20, "only {boundary} boundary crossings sampled");
    // lambda_pi | neither and lambda_0 | neither both occur.
    assert!(boundary_kinds.contains(&(0, 2)) && boundary_kinds.contains(&(1, 2)));
    // And some pixels anywhere.
    let mut seed = 12345u64;
    for _ in 0..25 {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1);
        let col = (seed >> 33) as usize % w;
        let row = (seed >> 17) as usize % h;
        samples.push((col, row));
    }
    for (col, row) in samples {
        let [a1, a2] = rect.pixel_centre(w, h, col, row);
        assert_eq!(
            class_at(col, row),
            singular_class(a1, a2, b1, b2),
            "pixel ({col}, {row}) = design ({a1:?}, {a2:?}, {b1}, {b2})"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn json_summary_names_the_designs_class_and_the_rule_of_thumb() {
    let dir = temp_dir("json");
    let out = dir.join("m.png");
    let out = out.to_str().unwrap();
    for (design, want) in [
        ("0.4,-0.2,0.6,0.5", "lambda_pi"),
        ("-1.0,-0.2,0.6,0.5", "lambda_0"),
        ("1.0,0.8,0.6,0.5", "neither"),
    ] {
        let text = ok_stdout(&[
            &format!("--design={design}"),
            "design-map",
            "--bare",
            "--size",
            "200x200",
            "--json",
            "--out",
            out,
        ]);
        let v: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(v["design"]["class"], want, "{design}");
        let shares = &v["shares"];
        let total: f64 = ["lambda_pi", "lambda_0", "neither", "invalid"]
            .iter()
            .map(|k| shares[k].as_f64().unwrap())
            .sum();
        assert!((total - 1.0).abs() < 1e-9);
        let fails = v["a1_greater_than_a2"]["rule_of_thumb_fails_share"]
            .as_f64()
            .unwrap();
        // The rule of thumb is wrong on a real part of the half-plane, not all of it.
        assert!(fails > 0.05 && fails < 0.95, "{fails}");
    }
    // --b1/--b2 override the design's; the map scales with b, so the shares over a range
    // scaled with b are the same.
    let shares = |args: &[&str]| -> f64 {
        let mut all = vec![
            "design-map",
            "--bare",
            "--size",
            "300x300",
            "--json",
            "--out",
            out,
        ];
        all.extend_from_slice(args);
        let v: Value = serde_json::from_str(&ok_stdout(&all)).unwrap();
        v["shares"]["lambda_pi"].as_f64().unwrap()
    };
    let small = shares(&["--b1", "0.6", "--b2", "0.5", "--range=-1.01,1.2,-0.9,1.3"]);
    let large = shares(&["--b1", "6", "--b2", "5", "--range=-10.1,12,-9,13"]);
    assert!((small - large).abs() < 2e-3, "{small} vs {large}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The GPU's bare map against the CPU grid over `range` for `design`'s b1, b2.
fn gpu_agreement(design: Design, range: Range2, width: u32, height: u32) -> f64 {
    let mut frame = Frame::at_joints(design, 1.0, 1.0);
    frame.ranges.design_map = ViewRange {
        range,
        equal_aspect: true, // ignored when bare
    };
    frame.bare = Some(BareColours {
        inside: [0; 3],
        outside: [0; 3],
    });
    let pixels = renderer()
        .render(&frame, &Layout::single(Panel::DesignMap, width, height))
        .expect("render");
    let rect = DesignRect {
        a1_min: range.x_min,
        a1_max: range.x_max,
        a2_min: range.y_min,
        a2_max: range.y_max,
    };
    let (w, h) = (width as usize, height as usize);
    let cpu = classify_grid(&rect, design.b1, design.b2, w, h);
    let mut counts = [0usize; 4];
    let mut agree = 0usize;
    for (i, class) in cpu.iter().enumerate() {
        let p = pixel(&pixels, width, (i % w) as u32, (i / w) as u32);
        let gpu = class_of_colour(p);
        agree += usize::from(gpu == *class);
        counts[class.index()] += 1;
    }
    for c in [
        DesignClass::LambdaPi,
        DesignClass::Lambda0,
        DesignClass::Neither,
    ] {
        assert!(
            counts[c.index()] > w * h / 20,
            "{design:?} {range:?}: {c:?} covers only {} pixels; pick a view with all classes",
            counts[c.index()]
        );
    }
    agree as f64 / (w * h) as f64
}

#[test]
fn gpu_field_agrees_with_the_cpu_grid() {
    for (design, range) in [
        (PAPER, Range2::new(-1.3, 1.1, -1.25, 1.05)),
        // Other b's, and a large and a small robot: the shader scales by max(b1, b2).
        (
            Design::new(0.1, -0.3, 0.9, 0.25).unwrap(),
            Range2::new(-2.0, 1.5, -1.2, 1.9),
        ),
        (
            Design::new(40.0, -20.0, 60.0, 50.0).unwrap(),
            Range2::new(-130.0, 110.0, -125.0, 105.0),
        ),
        (
            Design::new(0.004, -0.002, 0.006, 0.005).unwrap(),
            Range2::new(-0.013, 0.011, -0.0125, 0.0105),
        ),
    ] {
        let a = gpu_agreement(design, range, 480, 360);
        assert!(
            a >= 0.995,
            "{design:?} over {range:?}: GPU and CPU agree on only {:.3} % of the pixels",
            100.0 * a
        );
    }
}

fn paper_map_frame() -> Frame {
    let [l1, l2] = default_joint_point(&PAPER);
    Frame::at_joints(PAPER, l1, l2)
}

#[test]
fn the_legend_stays_inside_the_panel_and_off_the_plot_at_every_size() {
    // Panels from a corner of a 1024 x 768 projector to a 4K picture, at three scales.
    for ppp in [0.67_f32, 1.0, 2.0] {
        for w in (160..=2400).step_by(37) {
            for h in (120..=1400).step_by(41) {
                let viewport = Rect::new(5.0, 7.0, w as f32, h as f32);
                let (plot, legend) = plot_and_legend(viewport, ppp);
                let a = legend.area;
                if legend.scale == 0.0 {
                    continue;
                }
                assert!(
                    a.x >= viewport.x - 0.5
                        && a.y >= viewport.y - 0.5
                        && a.x + a.w <= viewport.x + viewport.w + 0.5
                        && a.y + legend.height(ppp) <= viewport.y + viewport.h + 0.5,
                    "{w}x{h} at {ppp}: legend {a:?} leaves the panel {viewport:?}"
                );
                let beside = a.x >= plot.x + plot.w;
                let below = a.y >= plot.y + plot.h + 40.0 * ppp;
                assert!(
                    beside || below,
                    "{w}x{h} at {ppp}: legend {a:?} over the plot {plot:?} or its axis"
                );
                assert!(legend.scale >= 0.6 && plot.w > 0.0 && plot.h > 0.0);
            }
        }
    }
    // The window's 1280 x 720 and 1024 x 768 layouts (their task panel, about 446 x 325 and
    // 356 x 345 pixels) keep the legend at a readable size.
    for (w, h) in [(446.0, 325.0), (356.0, 345.0)] {
        let (_, legend) = plot_and_legend(Rect::new(0.0, 0.0, w, h), 1.0);
        assert!(legend.scale >= 0.6, "{w}x{h}: {legend:?}");
    }
}

#[test]
fn the_design_map_draws_nothing_outside_its_panel_in_the_window() {
    // In the window the map replaces the task space; with a short panel its legend used to
    // run down over the complex y plane below.
    let frame = paper_map_frame();
    for (w, h) in [(1024_u32, 768_u32), (1280, 720)] {
        let mut with_map = Layout::full(w, h, false);
        with_map.pixels_per_point = rprpr::render::layout::default_pixels_per_point(w, h);
        with_map.replace_panel(Panel::Task, Panel::DesignMap);
        let map = with_map.rect_of(Panel::DesignMap).unwrap();
        let mut without = with_map.clone();
        without.panels.retain(|(p, _)| *p != Panel::DesignMap);
        let mut r = renderer();
        let a = r.render(&frame, &with_map).expect("render");
        let b = r.render(&frame, &without).expect("render");
        let spilled = common::differing_outside(&a, &b, w, h, map, 2.0);
        assert_eq!(
            spilled, 0,
            "{w}x{h}: the design map spills over {spilled} pixels"
        );
    }
}

#[test]
fn snapshot_design_map_dark() {
    let (w, h) = (800, 500);
    let frame = paper_map_frame();
    let layout = Layout::single(Panel::DesignMap, w, h);
    let pixels = renderer().render(&frame, &layout).expect("render");
    check_snapshot("design_map_paper", w, h, &pixels);

    // Deep inside each region the view shows that region's colour (off the grid lines).
    let m = mapping(&frame, Rect::new(0.0, 0.0, w as f32, h as f32), 1.0);
    let at = |a1: f64, a2: f64| {
        let p = m.to_px(a1, a2);
        pixel(&pixels, w, p[0] as u32, p[1] as u32)
    };
    assert!(channel_distance(at(0.93, -0.87), bare_colour(DesignClass::LambdaPi)) <= 3);
    assert!(channel_distance(at(-0.93, 0.87), bare_colour(DesignClass::Lambda0)) <= 3);
    // The design's marker is drawn white at (a1, a2).
    let p = m.to_px(PAPER.a1, PAPER.a2 + 0.02);
    let marker = pixel(&pixels, w, p[0].round() as u32, p[1].round() as u32);
    assert!(marker.iter().all(|&v| v > 200), "{marker:?}");
    // The rule-of-thumb failure is hatched in orange: a1 > a2 just below the diagonal, far
    // from the origin, in the neither region.
    let hatch = (0..40).any(|k| {
        let t = 0.8 + 0.005 * f64::from(k);
        let c = at(t, t - 0.15);
        c[0] > 150 && c[1] > 90 && c[2] < 60
    });
    assert!(
        hatch,
        "no orange hatching where a1 > a2 but lambda_pi is not enclosable"
    );
}

/// The light theme (a bright lecture hall): the snapshot, and text darker than its ground.
#[test]
fn snapshot_design_map_light() {
    let (w, h) = (800, 500);
    let mut frame = paper_map_frame();
    frame.theme = rprpr::render::Theme::Light;
    let layout = Layout::single(Panel::DesignMap, w, h);
    let pixels = renderer().render(&frame, &layout).expect("render");
    check_snapshot("design_map_paper_light", w, h, &pixels);
    // The panel's ground is light and the title's glyphs are dark.
    let ground = pixel(&pixels, w, 4, h - 4);
    assert!(ground.iter().all(|&v| v > 200), "ground {ground:?}");
    let darkest = (8..40)
        .flat_map(|y| (8..200).map(move |x| (x, y)))
        .map(|(x, y)| {
            pixel(&pixels, w, x, y)
                .iter()
                .map(|&v| v as u32)
                .sum::<u32>()
        })
        .min()
        .unwrap();
    assert!(darkest < 200, "no dark title text: darkest sum {darkest}");
}

#[test]
fn cli_errors_are_clear() {
    let dir = temp_dir("errors");
    let out = dir.join("m.png");
    let out = out.to_str().unwrap();
    let fails = |args: &[&str], needle: &str| {
        let o = rprpr(args);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{args:?} should fail");
        assert!(o.stdout.is_empty(), "{args:?} printed on stdout");
        assert!(
            stderr.to_lowercase().contains(&needle.to_lowercase()),
            "{args:?}: stderr does not mention '{needle}': {stderr}"
        );
        assert!(!stderr.contains("panicked"), "{args:?} panicked: {stderr}");
    };
    fails(&["design-map", "--b1", "-0.5", "--out", out], "positive");
    fails(
        &["design-map", "--b2", "0", "--out", out, "--bare"],
        "positive",
    );
    fails(&["design-map", "--range=1,1,0,1", "--out", out], "empty");
    fails(&["design-map", "--range=0,1,2,-1", "--out", out], "empty");
    fails(
        &["design-map", "--range=0,1,x,2", "--out", out],
        "not a number",
    );
    fails(
        &["design-map", "--size", "0x10", "--out", out],
        "at least 1",
    );
    fails(
        &["design-map", "--bare", "--out", "/nonexistent-dir/m.png"],
        "does not exist",
    );
    fails(
        &["design-map", "--bare", "--out", dir.to_str().unwrap()],
        "directory",
    );
    fails(&["design-map"], "--out");
    assert!(
        !std::path::Path::new(out).exists(),
        "a failed run wrote a file"
    );
    // `render --panel design-map` draws the same view.
    ok_stdout(&[
        "render",
        "--panel",
        "design-map",
        "--size",
        "640x400",
        "--out",
        out,
    ]);
    let image = image::open(out).unwrap().into_rgb8();
    assert_eq!(image.dimensions(), (640, 400));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn window_shows_the_map_for_the_task_space_and_a_click_sets_a1_a2() {
    let mut state = AppState::default();
    let layout = rprpr::app::frame::layout(&state, 1920, 1080);
    assert!(layout.rect_of(Panel::DesignMap).is_none());
    state.show_design_map = true;
    let layout = rprpr::app::frame::layout(&state, 1920, 1080);
    assert!(layout.rect_of(Panel::Task).is_none());
    let rect = layout
        .rect_of(Panel::DesignMap)
        .expect("design map laid out");
    let m = mapping(&state.frame(), rect, layout.pixels_per_point);
    let mut pointer = Pointer::default();
    pointer.press(&mut state, &layout, m.to_px(-0.5, 0.6));
    let d = state.design();
    assert!(
        (d.a1 + 0.5).abs() < 0.01 && (d.a2 - 0.6).abs() < 0.01,
        "{d:?}"
    );
    assert_eq!((d.b1, d.b2), (PAPER.b1, PAPER.b2));
    // A drag follows; the map's framing does not move under the pointer.
    let m2 = mapping(&state.frame(), rect, layout.pixels_per_point);
    assert_eq!(m, m2);
    pointer.moved(&mut state, &layout, m.to_px(0.7, -0.3));
    pointer.release();
    let d = state.design();
    assert!(
        (d.a1 - 0.7).abs() < 0.01 && (d.a2 + 0.3).abs() < 0.01,
        "{d:?}"
    );
}
