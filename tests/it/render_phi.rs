//! The phi cylinder's pixels: spheres in their palette colours where `project_solution` puts
//! them, the selected one ringed there, the cached scene redrawn when (and only as) it changes.

use crate::common;

use common::{FIG7B, PAPER, pixel, renderer, srgb};
use rprpr::render::frame::CylinderCamera;
use rprpr::render::phi::{
    Projection, SPHERE_RADIUS, project_solution, scene_rect, solution_centre,
};
use rprpr::render::{Frame, Layout, Palette, Panel, Rect, Theme};

const W: u32 = 800;
const H: u32 = 500;

/// The scene rectangle of a phi panel covering the whole `W` x `H` target (1 pixel per point).
fn scene() -> Rect {
    scene_rect(Rect::new(0.0, 0.0, W as f32, H as f32), 1.0)
}

/// Hue in degrees and saturation (0..1) of sRGB bytes, taken in linear RGB: there, shading
/// (scaling) and fading towards black or white (mixing with a grey) keep the hue exactly.
fn hue_saturation(rgb: [u8; 3]) -> (f32, f32) {
    let lin = |v: u8| {
        let c = f32::from(v) / 255.0;
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    };
    let [r, g, b] = rgb.map(lin);
    let max = r.max(g).max(b);
    let min = r.min(g).min(b);
    let chroma = max - min;
    if chroma < 1e-3 {
        return (0.0, 0.0);
    }
    let h = if max == r {
        ((g - b) / chroma).rem_euclid(6.0)
    } else if max == g {
        (b - r) / chroma + 2.0
    } else {
        (r - g) / chroma + 4.0
    };
    (60.0 * h, chroma / max)
}

fn hue_distance(a: f32, b: f32) -> f32 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

/// Screen centres and radii (pixels) of the spheres of `frame`, by solution index, and
/// whether each is on the half of the cylinder facing the camera.
fn spheres(frame: &Frame) -> Vec<(usize, [f32; 2], f32, bool)> {
    let pr = Projection::new(&frame.camera, scene());
    frame
        .solutions
        .iter()
        .enumerate()
        .filter_map(|(i, s)| {
            let q = project_solution(&frame.camera, scene(), s)?;
            let c = solution_centre(s)?;
            Some((
                i,
                q,
                SPHERE_RADIUS * pr.pixels_per_unit(c),
                pr.faces_camera(c),
            ))
        })
        .collect()
}

#[test]
fn sphere_centres_have_their_palette_hue() {
    let mut r = renderer();
    let layout = Layout::single(Panel::Phi, W, H);
    let inside = Frame::at_joints(PAPER, 1.0, 0.3);
    let outside = Frame::at_joints(FIG7B, 0.6, 1.2);
    assert_eq!(inside.solutions.iter().filter(|s| s.real).count(), 4);
    for (mut frame, theme) in [
        (inside.clone(), Theme::Dark),
        (inside, Theme::Light),
        (outside, Theme::Dark),
    ] {
        frame.theme = theme;
        let palette = Palette::of(theme);
        let pixels = r.render(&frame, &layout).unwrap();
        let all = spheres(&frame);
        let mut checked = 0;
        for &(i, q, radius, near) in &all {
            // Skip a sphere another one may cover.
            if all
                .iter()
                .any(|&(j, p, _, _)| j != i && (p[0] - q[0]).hypot(p[1] - q[1]) < 2.2 * radius)
            {
                continue;
            }
            let got = pixel(&pixels, W, q[0] as u32, q[1] as u32);
            let (hue, saturation) = hue_saturation(got);
            let (want, want_saturation) = hue_saturation(srgb(palette.solutions[i]));
            // Spheres behind fade towards the ground (on white, losing saturation): hue only.
            let least = if near { 0.75 } else { 0.3 } * want_saturation;
            assert!(
                hue_distance(hue, want) < 10.0 && saturation > least,
                "{theme:?} solution {}: centre pixel {got:?} (hue {hue:.0}, saturation \
                 {saturation:.2}), palette hue {want:.0}",
                i + 1
            );
            checked += 1;
        }
        assert!(
            checked >= 4,
            "{theme:?}: only {checked} spheres stand alone"
        );
    }
}

/// Whether the ring of `radius` around `centre` is drawn in `colour`: in each of 16 directions
/// some pixel within 1.5 px of the radius is within 40 of it in every channel.
fn ring_at(pixels: &[u8], centre: [f32; 2], radius: f32, colour: [u8; 3]) -> bool {
    (0..16).all(|k| {
        let a = std::f32::consts::TAU * k as f32 / 16.0;
        [-1.5f32, -0.75, 0.0, 0.75, 1.5].iter().any(|dr| {
            let x = centre[0] + (radius + dr) * a.cos();
            let y = centre[1] + (radius + dr) * a.sin();
            let got = pixel(pixels, W, x.round() as u32, y.round() as u32);
            (0..3).all(|c| got[c].abs_diff(colour[c]) < 40)
        })
    })
}

#[test]
fn the_selected_sphere_is_ringed_where_project_solution_says() {
    let mut r = renderer();
    let layout = Layout::single(Panel::Phi, W, H);
    for (design, l1, l2) in [(PAPER, 1.0, 0.3), (FIG7B, 0.6, 1.2)] {
        for theme in [Theme::Dark, Theme::Light] {
            let mut frame = Frame::at_joints(design, l1, l2);
            frame.theme = theme;
            // The ring: white on the dark theme, black on the light one.
            let ring = match theme {
                Theme::Dark => [255, 255, 255],
                Theme::Light => [0, 0, 0],
            };
            let all = spheres(&frame);
            assert_eq!(all.len(), 6, "every solution of {design:?} is in view");
            for &(i, q, radius, _) in all.iter().take(3) {
                frame.selected = i;
                let pixels = r.render(&frame, &layout).unwrap();
                assert!(
                    ring_at(&pixels, q, radius + 5.0, ring),
                    "{theme:?} {design:?}: no ring around solution {} at {q:?}",
                    i + 1
                );
                // And none around a solution not selected.
                let (_, other, other_radius, _) = all[(i + 3) % 6];
                assert!(
                    !ring_at(&pixels, other, other_radius + 5.0, ring),
                    "{theme:?}: a ring around solution {} too",
                    (i + 3) % 6 + 1
                );
            }
        }
    }
}

#[test]
fn the_cached_scene_follows_the_camera() {
    let mut r = renderer();
    let layout = Layout::single(Panel::Phi, 480, 300);
    let a = Frame::at_joints(PAPER, 1.0, 0.3);
    let mut b = a.clone();
    b.camera.orbit(0.8, -0.2);
    let mut c = a.clone();
    c.camera = CylinderCamera {
        zoom: 1.6,
        ..a.camera
    };
    let first = r.render(&a, &layout).unwrap();
    let turned = r.render(&b, &layout).unwrap();
    let zoomed = r.render(&c, &layout).unwrap();
    let again = r.render(&a, &layout).unwrap();
    assert!(first != turned && first != zoomed && turned != zoomed);
    assert!(
        first == again,
        "the scene was not redrawn for the original camera"
    );
    // Another size (the cache texture is made again) and back.
    let small = Layout::single(Panel::Phi, 320, 240);
    r.render(&a, &small).unwrap();
    assert!(r.render(&a, &layout).unwrap() == first);
}

#[test]
fn layers_are_redrawn_only_when_what_they_show_changes() {
    use rprpr::model::tracking::Tracker;
    let mut r = renderer();
    let layout = Layout::single(Panel::Phi, 480, 300);
    let mut tracker = Tracker::new(PAPER, 1.0, 0.3);
    let mut frame = Frame::with_solutions(PAPER, tracker.joints(), *tracker.solutions());
    r.render(&frame, &layout).unwrap();
    let first = r.renderer.cache_redraws();
    assert_eq!(first, 2, "the walls' layer and the scene, once each");
    // The same frame again: nothing.
    r.render(&frame, &layout).unwrap();
    assert_eq!(r.renderer.cache_redraws(), first);
    // The joint point moves: the scene over the (kept) walls' layer, once a frame.
    for k in 1..=3_usize {
        tracker.move_to(1.0 + 0.01 * k as f64, 0.3);
        frame.solutions = *tracker.solutions();
        frame.joints = tracker.joints();
        r.render(&frame, &layout).unwrap();
        assert_eq!(r.renderer.cache_redraws(), first + k);
    }
    // The camera turns: both layers.
    frame.camera.orbit(0.1, 0.0);
    r.render(&frame, &layout).unwrap();
    assert_eq!(r.renderer.cache_redraws(), first + 5);
    // The selection changes only the overlay's ring.
    frame.selected = (frame.selected + 1) % 6;
    r.render(&frame, &layout).unwrap();
    assert_eq!(r.renderer.cache_redraws(), first + 5);
}

#[test]
fn tiny_and_odd_panels_render_without_error() {
    let mut r = renderer();
    let mut frame = Frame::at_joints(PAPER, 1.0, 0.3);
    frame.camera = CylinderCamera {
        yaw: f32::NAN,
        pitch: 7.0,
        zoom: 1e9,
    };
    for (w, h) in [(1, 1), (40, 30), (90, 600), (1200, 64)] {
        let pixels = r.render(&frame, &Layout::single(Panel::Phi, w, h)).unwrap();
        assert_eq!(pixels.len(), (w * h * 4) as usize);
    }
}
