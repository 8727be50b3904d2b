//! `rprpr render --out FIG.svg|FIG.pdf` from the outside: the SVG parses (usvg), rasterised
//! (resvg) it looks like the PNG render of the same panel (FLIP, as the snapshots), the PDF
//! opens (`pdftoppm`) and looks the same, the singularity curves lie on the model's, the text
//! is real text, and bad requests are refused clearly.

use crate::common;
use crate::common::vector_compare;

use common::{PAPER, fails_with, rprpr};
use rprpr::model::singular;
use rprpr::render::layout::default_pixels_per_point;
use rprpr::render::vector::curves::distance_to_segment;
use rprpr::render::{Frame, Rect, frame};
use std::path::{Path, PathBuf};
use vector_compare::Likeness;

fn temp(name: &str) -> PathBuf {
    common::temp_in("vector", name)
}

/// Runs `rprpr render ARGS --out OUT` and fails the test on an error.
fn render(args: &[&str], out: &Path) {
    let o = rprpr(&[&["render"], args, &["--out", out.to_str().unwrap()]].concat());
    assert!(
        o.status.success(),
        "render {args:?} --out {}: {}",
        out.display(),
        String::from_utf8_lossy(&o.stderr)
    );
}

/// usvg options with the renderer's fonts (taken from egui's font crate, as the renderer
/// does) and no system font, so the raster does not depend on the machine.
fn options() -> resvg::usvg::Options<'static> {
    let mut o = resvg::usvg::Options::default();
    let db = o.fontdb_mut();
    db.load_font_data(epaint_default_fonts::UBUNTU_LIGHT.to_vec());
    db.load_font_data(epaint_default_fonts::HACK_REGULAR.to_vec());
    o
}

fn parse(svg: &str) -> resvg::usvg::Tree {
    resvg::usvg::Tree::from_str(svg, &options()).unwrap_or_else(|e| panic!("usvg: {e}"))
}

/// The SVG at `path` rasterised by resvg at its own size: width, height, RGBA8 (not
/// premultiplied: the figures are opaque).
fn rasterise(path: &Path) -> (u32, u32, Vec<u8>) {
    let tree = parse(&std::fs::read_to_string(path).unwrap());
    let size = tree.size().to_int_size();
    let mut pixmap = resvg::tiny_skia::Pixmap::new(size.width(), size.height()).unwrap();
    resvg::render(
        &tree,
        resvg::tiny_skia::Transform::default(),
        &mut pixmap.as_mut(),
    );
    (size.width(), size.height(), pixmap.data().to_vec())
}

fn png(path: &Path) -> (u32, u32, Vec<u8>) {
    let img = image::open(path).unwrap().into_rgba8();
    let (w, h) = img.dimensions();
    (w, h, img.into_raw())
}

/// Compares the vector raster with the PNG (`common/vector_compare.rs`: over the whole
/// picture and square by square, so that one missing marker or label fails, as
/// `tests/it/vector_markers.rs` shows); keeps both (and says where) on a mismatch.
fn assert_looks_alike(what: &str, png_path: &Path, raster: (u32, u32, Vec<u8>)) {
    let (w, h, reference) = png(png_path);
    assert_eq!((raster.0, raster.1), (w, h), "{what}: size");
    let likeness = Likeness::of(w, h, &reference, &raster.2);
    eprintln!("{what}: {likeness:?}");
    let kept = png_path.with_extension(format!("{what}.raster.png"));
    image::save_buffer(&kept, &raster.2, w, h, image::ExtendedColorType::Rgba8).unwrap();
    if let Err(e) = likeness.verdict() {
        panic!(
            "{what}: {e}; compare {} with {}",
            kept.display(),
            png_path.display()
        );
    }
}

#[test]
fn every_2d_panel_as_svg_looks_like_its_png() {
    for (name, args) in [
        ("robot", &["--panel", "robot"][..]),
        ("joint", &["--panel", "joint", "--theme", "light"][..]),
        ("task", &["--panel", "task", "--select", "2"][..]),
        ("y", &["--panel", "y"][..]),
        ("design-map", &["--panel", "design-map"][..]),
        ("plots", &["--panel", "plots", "--preset", "crossing"][..]),
        (
            "packed",
            &["--panel", "joint,task,robot", "--preset", "crossing"][..],
        ),
        (
            "scene-time",
            &[
                "--preset",
                "crossing",
                "--time",
                "2.5",
                "--panel",
                "task,y,plots",
            ][..],
        ),
    ] {
        let size = ["--size", "640x480"];
        let args = [args, &size[..]].concat();
        let (p, s) = (temp(&format!("{name}.png")), temp(&format!("{name}.svg")));
        render(&args, &p);
        render(&args, &s);
        assert_looks_alike(name, &p, rasterise(&s));
    }
}

#[test]
fn the_pdf_opens_and_looks_like_the_png() {
    let args = ["--panel", "joint,task", "--size", "640x360"];
    let (p, pdf) = (temp("pdf.png"), temp("figure.pdf"));
    render(&args, &p);
    render(&args, &pdf);
    let bytes = std::fs::read(&pdf).unwrap();
    // PDF 1.5, which pdflatex includes without its version warning (issue 24).
    assert!(bytes.starts_with(b"%PDF-1.5\n"), "not a PDF 1.5 file");
    // pdftoppm (poppler-utils, installed by scripts/test) at 96 dpi: one PDF point per 0.75
    // SVG pixel, so the page comes out at the figure's pixel size.
    let prefix = temp("pdf-page");
    let o = std::process::Command::new("pdftoppm")
        .args(["-r", "96", "-png", "-singlefile"])
        .arg(&pdf)
        .arg(&prefix)
        .output()
        .expect("pdftoppm (apt-get install poppler-utils) must be installed for this test");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let page = png(&prefix.with_extension("png"));
    assert_looks_alike("pdf", &p, page);
}

/// The points of every `<polyline class="singularity-curve">` in `svg`.
fn svg_curves(svg: &str) -> Vec<Vec<[f32; 2]>> {
    svg.split("<polyline class=\"singularity-curve\" points=\"")
        .skip(1)
        .map(|rest| {
            rest.split('"')
                .next()
                .unwrap()
                .split(' ')
                .map(|xy| {
                    let (x, y) = xy.split_once(',').unwrap();
                    [x.parse().unwrap(), y.parse().unwrap()]
                })
                .collect()
        })
        .collect()
}

fn distance_to_polylines(p: [f32; 2], lines: &[Vec<[f32; 2]>]) -> f32 {
    lines
        .iter()
        .flat_map(|line| line.windows(2))
        .map(|w| distance_to_segment(p, w[0], w[1]))
        .fold(f32::INFINITY, f32::min)
}

#[test]
fn the_singularity_curves_lie_on_the_model_s() {
    let (w, h) = (800u32, 600u32);
    let [l1, l2] = frame::default_joint_point(&PAPER);
    let f = Frame::at_joints(PAPER, l1, l2);
    let viewport = Rect::new(0.0, 0.0, w as f32, h as f32);
    let ppp = default_pixels_per_point(w, h);
    for panel in ["joint", "task"] {
        let out = temp(&format!("curve-{panel}.svg"));
        render(&["--panel", panel, "--size", "800x600"], &out);
        let svg = std::fs::read_to_string(&out).unwrap();
        let drawn = svg_curves(&svg);
        assert!(
            !drawn.is_empty(),
            "{panel}: no singularity curve in the SVG"
        );
        let (map, model) = if panel == "joint" {
            let map = rprpr::render::joint::mapping(&f, viewport, ppp);
            (map, singular::joint_space_curves(&PAPER, 3000))
        } else {
            let map = rprpr::render::task::mapping(&f, viewport, ppp);
            (map, singular::task_space_curves(&PAPER, 3000))
        };
        // Model points inside the plot (away from the markers, where the curve is hidden):
        // each within a pixel of the drawn curve...
        // The quadruple points (images of (0, 0) and (+-pi, 0) in the task space), where the
        // task curve is hidden under the markers and the joint curve has isolated points.
        let marker = 12.0 * ppp;
        let markers = if panel == "joint" {
            [singular::lambda_0(&PAPER), singular::lambda_pi(&PAPER)]
                .map(|q| map.to_px(q.l1, q.l2))
                .to_vec()
        } else {
            [0.0, std::f64::consts::PI, -std::f64::consts::PI]
                .map(|phi| map.to_px(phi, 0.0))
                .to_vec()
        };
        let off_markers = |p: &[f32; 2]| {
            markers
                .iter()
                .all(|m| (p[0] - m[0]).hypot(p[1] - m[1]) > marker)
        };
        let model_px: Vec<Vec<[f32; 2]>> = model
            .iter()
            .map(|c| c.iter().map(|q| map.to_px(q[0], q[1])).collect())
            .collect();
        let mut checked = 0;
        for p in model_px.iter().flatten() {
            let inside = map.rect.contains(*p) && (panel == "joint" || off_markers(p));
            if inside {
                let d = distance_to_polylines(*p, &drawn);
                assert!(
                    d < 1.0,
                    "{panel}: model point {p:?} is {d} px off the SVG curve"
                );
                checked += 1;
            }
        }
        assert!(
            checked > 500,
            "{panel}: only {checked} model points in the plot"
        );
        // ...and each drawn vertex within a pixel of the model's curve.
        let near = Rect::new(
            map.rect.x - 1.0,
            map.rect.y - 1.0,
            map.rect.w + 2.0,
            map.rect.h + 2.0,
        );
        let on_plot = drawn.iter().flatten().filter(|p| near.contains(**p));
        for p in on_plot.filter(|p| off_markers(p)) {
            let d = distance_to_polylines(*p, &model_px);
            assert!(
                d < 1.0,
                "{panel}: SVG vertex {p:?} is {d} px off the model's curve"
            );
        }
    }
}

/// Every text string of a parsed SVG.
fn texts(group: &resvg::usvg::Group, out: &mut Vec<String>) {
    for node in group.children() {
        match node {
            resvg::usvg::Node::Group(g) => texts(g, out),
            resvg::usvg::Node::Text(t) => {
                out.push(t.chunks().iter().map(|c| c.text()).collect::<String>())
            }
            _ => {}
        }
    }
}

#[test]
fn the_text_is_real_text_in_the_renderer_s_font() {
    let out = temp("text.svg");
    render(&["--panel", "joint", "--size", "640x480"], &out);
    let svg = std::fs::read_to_string(&out).unwrap();
    assert!(
        svg.contains("@font-face { font-family: 'Ubuntu'"),
        "font not embedded"
    );
    let mut strings = Vec::new();
    texts(parse(&svg).root(), &mut strings);
    // The panel title, the axis titles (with their subscripts) and tick labels.
    for expected in [
        "Joint space",
        "l1  (m)",
        "l2  (m)",
        "0.5",
        "\u{3bb}0",
        "\u{3bb}\u{3c0}",
    ] {
        assert!(
            strings.iter().any(|s| s == expected),
            "no text {expected:?} in {strings:?}"
        );
    }
}

#[test]
fn the_whole_frame_as_svg_and_pdf_holds_every_2d_panel() {
    let (svg, pdf) = (temp("all.svg"), temp("all.pdf"));
    render(&["--preset", "crossing", "--size", "960x540"], &svg);
    render(&["--preset", "crossing", "--size", "960x540"], &pdf);
    let doc = std::fs::read_to_string(&svg).unwrap();
    let mut strings = Vec::new();
    texts(parse(&doc).root(), &mut strings);
    for title in ["Robot", "Joint space", "Task space"] {
        assert!(
            strings.iter().any(|s| s == title),
            "{title} missing: {strings:?}"
        );
    }
    assert!(std::fs::read(&pdf).unwrap().starts_with(b"%PDF-1.5\n"));
}

#[test]
fn requests_a_vector_figure_cannot_meet_are_refused_clearly() {
    let out = temp("refused.svg");
    let o = out.to_str().unwrap();
    let eps = temp("fig.eps");
    for (args, says) in [
        (&["--panel", "phi"][..], "no vector form (it is 3D)"),
        (
            &["--panel", "joint,phi"],
            "robot, joint, task, y, plots, design-map",
        ),
        // A scene whose own panels include the phi cylinder says so.
        (
            &["--preset", "crossing", "--time", "1"],
            "the scene's panels",
        ),
        (&["--panel", "joint", "--frames", "3"], "leave them out"),
    ] {
        fails_with(&[&["render"], args, &["--out", o]].concat(), says);
    }
    fails_with(
        &["render", "--panel", "joint", "--out", eps.to_str().unwrap()],
        ".png, .svg, .pdf",
    );
    fails_with(
        &["design-map", "--out", o],
        "rprpr render --panel PANEL --out FILE.svg|.pdf",
    );
    assert!(!out.exists());
}
