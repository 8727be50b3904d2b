//! The markers of the vector figures, checked on their own, as the curves and the text are in
//! `tests/it/vector.rs`: their count, kind (disc, ring, square) and position against the model.
//! Then the test of the test: the pixel check that `tests/it/vector.rs` makes of every figure
//! (`common/vector_compare.rs`) must fail when any one marker or label is taken out of the
//! SVG, so that a figure that loses one cannot pass it.

use crate::common;
use crate::common::vector_compare;

use common::rprpr;
use rprpr::model::{Design, fk, singular};
use rprpr::render::layout::default_pixels_per_point;
use rprpr::render::vector::svg::hex;
use rprpr::render::{Frame, Palette, Rect, Theme, frame};
use std::path::{Path, PathBuf};
use vector_compare::Likeness;

/// The figures' size.
const W: u32 = 640;
const H: u32 = 480;
const SIZE: &str = "640x480";

fn temp(name: &str) -> PathBuf {
    common::temp_in("vector-markers", name)
}

/// `rprpr render --panel PANEL --size SIZE --theme dark --out OUT`, which must succeed.
fn render(panel: &str, out: &Path) {
    let o = rprpr(&[
        "render",
        "--panel",
        panel,
        "--size",
        SIZE,
        "--theme",
        "dark",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        o.status.success(),
        "render --panel {panel} --out {}: {}",
        out.display(),
        String::from_utf8_lossy(&o.stderr)
    );
}

/// One element of the SVG text (`<circle .../>`, `<rect .../>`, `<text>...</text>`): where it
/// is in the text, and its attributes.
#[derive(Clone, Debug)]
struct Element {
    /// Byte range in the SVG text, the whole element.
    span: std::ops::Range<usize>,
    attrs: Vec<(String, String)>,
}

impl Element {
    fn get(&self, name: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    /// A number attribute (missing: NaN, which no comparison accepts).
    fn num(&self, name: &str) -> f32 {
        self.get(name)
            .map_or(f32::NAN, |v| v.parse().unwrap_or(f32::NAN))
    }

    /// The centre of a `<circle>` or an untransformed `<rect>`.
    fn centre(&self, svg: &str) -> [f32; 2] {
        if svg[self.span.clone()].starts_with("<circle") {
            [self.num("cx"), self.num("cy")]
        } else {
            assert!(self.get("transform").is_none(), "a transformed rect");
            [
                self.num("x") + 0.5 * self.num("width"),
                self.num("y") + 0.5 * self.num("height"),
            ]
        }
    }
}

/// The attributes `name="value"` of the tag that starts at `s` (after its name).
fn attributes(s: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut rest = s;
    while let Some(eq) = rest.find("=\"") {
        let name = rest[..eq].trim().to_string();
        let after = &rest[eq + 2..];
        let Some(close) = after.find('"') else { break };
        out.push((name, after[..close].to_string()));
        rest = &after[close + 1..];
    }
    out
}

/// The markers' circles: every `<circle>` but the discs drawn over the singularity curves'
/// isolated points (which double the curve's own round-capped dot there).
fn marker_circles(svg: &str) -> Vec<Element> {
    elements(svg, "circle")
        .into_iter()
        .filter(|c| c.get("class") != Some(rprpr::render::vector::svg::POINT_CLASS))
        .collect()
}

/// Every `<TAG ...>` element of `svg` (self-closed, or up to its `</TAG>`).
fn elements(svg: &str, tag: &str) -> Vec<Element> {
    let open = format!("<{tag} ");
    let mut out = Vec::new();
    let mut from = 0;
    while let Some(i) = svg[from..].find(&open) {
        let start = from + i;
        let head_end = start + svg[start..].find('>').unwrap();
        let self_closed = svg[..head_end].ends_with('/');
        let end = if self_closed {
            head_end + 1
        } else {
            let close = format!("</{tag}>");
            let j = svg[head_end..].find(&close).unwrap();
            head_end + j + close.len()
        };
        let head = &svg[start + open.len()..head_end];
        out.push(Element {
            span: start..end,
            attrs: attributes(head.trim_end_matches('/')),
        });
        from = end;
    }
    out
}

/// The text of a `<text>` element: its runs' characters.
fn text_of(svg: &str, e: &Element) -> String {
    let body = &svg[e.span.clone()];
    let mut out = String::new();
    let mut rest = body;
    while let Some(i) = rest.find("<tspan") {
        let after = &rest[i..];
        let s = after.find('>').unwrap() + 1;
        let t = after.find("</tspan>").unwrap();
        out.push_str(&after[s..t]);
        rest = &after[t..];
    }
    out
}

/// Where the first run of a `<text>` element starts (its pen position).
fn text_origin(svg: &str, e: &Element) -> [f32; 2] {
    let body = &svg[e.span.clone()];
    let i = body.find("<tspan ").unwrap() + "<tspan ".len();
    let tspan = Element {
        span: 0..0,
        attrs: attributes(&body[i..i + body[i..].find('>').unwrap()]),
    };
    [tspan.num("x"), tspan.num("y")]
}

/// `svg` without `elements`.
fn without(svg: &str, elements: &[&Element]) -> String {
    let mut spans: Vec<_> = elements.iter().map(|e| e.span.clone()).collect();
    spans.sort_by_key(|r| std::cmp::Reverse(r.start));
    let mut out = svg.to_string();
    for r in spans {
        out.replace_range(r, "");
    }
    out
}

/// usvg options with the renderer's fonts and no system font, as in `tests/it/vector.rs`.
fn options() -> resvg::usvg::Options<'static> {
    let mut o = resvg::usvg::Options::default();
    let db = o.fontdb_mut();
    db.load_font_data(epaint_default_fonts::UBUNTU_LIGHT.to_vec());
    db.load_font_data(epaint_default_fonts::HACK_REGULAR.to_vec());
    o
}

/// The SVG text rasterised by resvg at its own size, RGBA8.
fn rasterise(svg: &str) -> Vec<u8> {
    let tree = resvg::usvg::Tree::from_str(svg, &options()).unwrap_or_else(|e| panic!("{e}"));
    let size = tree.size().to_int_size();
    assert_eq!((size.width(), size.height()), (W, H));
    let mut pixmap = resvg::tiny_skia::Pixmap::new(W, H).unwrap();
    resvg::render(
        &tree,
        resvg::tiny_skia::Transform::default(),
        &mut pixmap.as_mut(),
    );
    pixmap.data().to_vec()
}

/// The PNG and the SVG of one panel, rendered by the command line.
fn png_and_svg(panel: &str) -> (Vec<u8>, String) {
    let (p, s) = (temp(&format!("{panel}.png")), temp(&format!("{panel}.svg")));
    render(panel, &p);
    render(panel, &s);
    let png = image::open(&p).unwrap().into_rgba8();
    assert_eq!(png.dimensions(), (W, H));
    (png.into_raw(), std::fs::read_to_string(&s).unwrap())
}

/// The frame `render --panel ...` draws with no scene: the default design at its default
/// joint point, solution 1 selected (`cli/render.rs`, `frame_for`).
fn cli_frame() -> (Frame, f32, Rect) {
    let design = Design::default();
    let [l1, l2] = frame::default_joint_point(&design);
    (
        Frame::at_joints(design, l1, l2),
        default_pixels_per_point(W, H),
        Rect::new(0.0, 0.0, W as f32, H as f32),
    )
}

/// Within the SVG's rounding (two decimals) of `want`.
fn at(p: [f32; 2], want: [f32; 2]) -> bool {
    (p[0] - want[0]).abs() <= 0.011 && (p[1] - want[1]).abs() <= 0.011
}

/// SVG's number for `v`, as the writer rounds it.
fn same_number(a: f32, b: f32) -> bool {
    (a - b).abs() <= 0.011
}

#[test]
fn the_y_plane_shows_six_solution_discs_where_the_model_puts_them() {
    let (_, svg) = png_and_svg("y");
    let (f, ppp, viewport) = cli_frame();
    let p = Palette::of(Theme::Dark);
    let map = rprpr::render::yplane::mapping(&f, viewport, ppp);
    // The model's six solutions, solved here (not taken from the frame).
    let [l1, l2] = f.joints;
    let solutions = fk::solve(&f.design, l1, l2).solutions;
    let circles = marker_circles(&svg);
    assert_eq!(
        circles.len(),
        6,
        "the y plane has {} circles, one per solution expected",
        circles.len()
    );
    let mut colours = Vec::new();
    for c in &circles {
        let centre = c.centre(&svg);
        assert!(same_number(c.num("r"), 7.0 * ppp), "disc radius: {c:?}");
        assert_eq!(c.get("stroke"), Some(hex(p.background).as_str()), "{c:?}");
        let near = solutions
            .iter()
            .position(|s| at(centre, map.to_px(s.y.re, s.y.im)));
        let Some(k) = near else {
            panic!("a disc at {centre:?} is at no solution of the model")
        };
        // Solution k in its own colour.
        assert_eq!(c.get("fill"), Some(hex(p.solutions[k]).as_str()), "{c:?}");
        colours.push(k);
    }
    colours.sort();
    assert_eq!(
        colours,
        [0, 1, 2, 3, 4, 5],
        "every solution has exactly one disc"
    );
    // The selected solution (1) in the paper's rounded square: a dark underlay and the white
    // square, both centred on its disc.
    let half = 7.0 * ppp + 5.0 * ppp;
    let selected = map.to_px(solutions[f.selected].y.re, solutions[f.selected].y.im);
    let squares: Vec<_> = elements(&svg, "rect")
        .into_iter()
        .filter(|r| r.get("rx").is_some() && same_number(r.num("width"), 2.0 * half))
        .collect();
    let strokes: Vec<_> = squares.iter().map(|r| r.get("stroke").unwrap()).collect();
    assert_eq!(
        strokes,
        [hex(p.marker_outline), hex(p.marker)],
        "the selection square"
    );
    for r in &squares {
        assert!(at(r.centre(&svg), selected), "{r:?} not at {selected:?}");
    }
    // Each disc's number beside it, inside the plot (the tick labels are outside): "1" to
    // "6", once each.
    let mut numbers: Vec<String> = elements(&svg, "text")
        .iter()
        .filter(|t| map.rect.contains(text_origin(&svg, t)))
        .map(|t| text_of(&svg, t))
        .collect();
    numbers.sort();
    assert_eq!(numbers, ["1", "2", "3", "4", "5", "6"]);
}

#[test]
fn the_joint_space_shows_its_quadruple_points_and_joint_point_where_the_model_puts_them() {
    let (_, svg) = png_and_svg("joint");
    let (f, ppp, viewport) = cli_frame();
    let p = Palette::of(Theme::Dark);
    let map = rprpr::render::joint::mapping(&f, viewport, ppp);
    let q0 = singular::lambda_0(&f.design);
    let qpi = singular::lambda_pi(&f.design);
    // Both lie in the default view, where the labels are drawn.
    for q in [q0, qpi] {
        assert!(map.rect.contains(map.to_px(q.l1, q.l2)), "{q:?}");
    }
    let circles = marker_circles(&svg);
    let rects = elements(&svg, "rect");
    let stroked = |list: &[Element], c: rprpr::render::palette::Rgba| -> Vec<Element> {
        list.iter()
            .filter(|e| e.get("stroke") == Some(hex(c).as_str()))
            .cloned()
            .collect()
    };
    // lambda_0: one ring (of radius 9 points) in its colour, at (|b1 - a1|, |b2 + a2|).
    let ring = stroked(&circles, p.lambda_0);
    assert_eq!(ring.len(), 1, "lambda_0 rings: {ring:?}");
    assert_eq!(ring[0].get("fill"), Some("none"));
    assert!(same_number(ring[0].num("r"), 9.0 * ppp));
    let c0 = map.to_px(q0.l1, q0.l2);
    assert!(at(ring[0].centre(&svg), c0), "lambda_0 at {c0:?}: {ring:?}");
    assert!(
        (c0[0] - map.to_px((f.design.b1 - f.design.a1).abs(), 0.0)[0]).abs() < 1e-3
            && (c0[1] - map.to_px(0.0, (f.design.b2 + f.design.a2).abs())[1]).abs() < 1e-3,
        "lambda_0 is not (|b1 - a1|, |b2 + a2|)"
    );
    // lambda_pi: one square (16 points a side) in its colour, at (|a1 + b1|, |b2 - a2|).
    let square = stroked(&rects, p.lambda_pi);
    assert_eq!(square.len(), 1, "lambda_pi squares: {square:?}");
    assert!(same_number(square[0].num("width"), 16.0 * ppp));
    assert!(same_number(square[0].num("height"), 16.0 * ppp));
    let cpi = map.to_px(
        (f.design.a1 + f.design.b1).abs(),
        (f.design.b2 - f.design.a2).abs(),
    );
    assert!(
        at(square[0].centre(&svg), cpi),
        "lambda_pi at {cpi:?}: {square:?}"
    );
    // Each circled by its halo in the outside colour, so it shows over any field.
    let halos = stroked(&[circles.clone(), rects.clone()].concat(), p.outside);
    assert_eq!(halos.len(), 2, "halos: {halos:?}");
    assert!(halos.iter().any(|h| at(h.centre(&svg), c0)));
    assert!(halos.iter().any(|h| at(h.centre(&svg), cpi)));
    // The joint point: one filled square (12 points a side) at (l1, l2).
    let joint: Vec<_> = rects
        .iter()
        .filter(|r| r.get("fill") == Some(hex(p.marker).as_str()))
        .collect();
    assert_eq!(joint.len(), 1, "joint points: {joint:?}");
    assert!(same_number(joint[0].num("width"), 12.0 * ppp));
    let j = map.to_px(f.joints[0], f.joints[1]);
    assert!(
        at(joint[0].centre(&svg), j),
        "joint point at {j:?}: {joint:?}"
    );
    // Each quadruple point's label.
    let texts: Vec<String> = elements(&svg, "text")
        .iter()
        .map(|t| text_of(&svg, t))
        .collect();
    for label in ["\u{3bb}0", "\u{3bb}\u{3c0}"] {
        assert_eq!(
            texts.iter().filter(|t| *t == label).count(),
            1,
            "{label} in {texts:?}"
        );
    }
}

/// Asserts that the figure `svg`, which passes the pixel check against `png`, fails it once
/// `marker` (its elements; described by `what`) is taken out.
fn check_fails_without(what: &str, png: &[u8], svg: &str, marker: &[&Element]) {
    let gone = without(svg, marker);
    let likeness = Likeness::of(W, H, png, &rasterise(&gone));
    eprintln!("without {what}: {likeness:?}");
    assert!(
        likeness.verdict().is_err(),
        "the pixel check passes a figure without {what}: {likeness:?}"
    );
}

#[test]
fn the_pixel_check_fails_when_one_marker_or_label_is_missing() {
    let p = Palette::of(Theme::Dark);
    for panel in ["y", "joint"] {
        let (png, svg) = png_and_svg(panel);
        // The whole figure passes...
        let whole = Likeness::of(W, H, &png, &rasterise(&svg));
        eprintln!("{panel}: {whole:?}");
        whole
            .verdict()
            .unwrap_or_else(|e| panic!("{panel}: the whole figure fails: {e}"));
        // ...and none passes with one marker less: each marker's elements together (a marker
        // and the halo or underlay drawn under it, found by their shared centre)...
        let circles = marker_circles(&svg);
        let squares: Vec<Element> = elements(&svg, "rect")
            .into_iter()
            .filter(|r| r.get("stroke").is_some() || r.get("fill") == Some(&hex(p.marker)))
            .collect();
        let shapes: Vec<&Element> = circles.iter().chain(&squares).collect();
        let mut markers: Vec<Vec<&Element>> = Vec::new();
        for e in shapes {
            let c = e.centre(&svg);
            let kind = &svg[e.span.start..e.span.start + 5];
            match markers.iter_mut().find(|m| {
                at(m[0].centre(&svg), c) && &svg[m[0].span.start..m[0].span.start + 5] == kind
            }) {
                Some(m) => m.push(e),
                None => markers.push(vec![e]),
            }
        }
        // (y: six discs and the selection square; joint: lambda_0, lambda_pi and the joint
        // point.)
        assert_eq!(
            markers.len(),
            if panel == "y" { 7 } else { 3 },
            "{panel}: markers {markers:?}"
        );
        for m in &markers {
            let what = format!("{panel}: the marker at {:?}", m[0].centre(&svg));
            check_fails_without(&what, &png, &svg, m);
        }
        // ...or one label less: every text of the figure (the markers' numbers and names, the
        // title, the axes' titles and ticks).
        let texts = elements(&svg, "text");
        assert!(texts.len() > 8, "{panel}: {} texts", texts.len());
        for t in &texts {
            let what = format!("{panel}: the text {:?}", text_of(&svg, t));
            check_fails_without(&what, &png, &svg, &[t]);
        }
    }
}
