//! The phi view's 2D layer over the cached 3D scene: the title and the height-map note, the
//! angle labels round the real circle, the `Im(phi)` ruler, the sphere numbers and the
//! selected solution's ring. Every text goes through the overlay's label placer
//! ([`crate::render::labels`]), the spheres given to it as markers.

use super::*;
use crate::render::labels::{Importance, Label, Obstacle};

/// How far the veil under an angle label reaches beyond its text, points.
const ANGLE_VEIL: f32 = 4.0;

impl PhiView {
    /// Title, note, angle and height labels, sphere numbers and the selected solution's ring.
    pub(super) fn overlay_for(
        &mut self,
        cx: &mut PrepareContext<'_>,
        frame: &Frame,
        viewport: Rect,
        projection: &Projection,
    ) {
        let p = cx.palette;
        let ppp = cx.ppp;
        let scene = projection.viewport();
        let o = &mut self.overlay;
        o.begin(viewport, ppp);
        axes::draw_panel_frame(&mut o.painter(cx), viewport, Panel::Phi.title());
        o.labels.place(cx.glyphs, &mut o.shapes, &mut o.text);
        let label = (axes::size::LABEL * ppp).round();
        let visible = |q: [f32; 2]| scene.contains(q);

        // The height map, as a note under the cylinder: one line, or two in a narrow panel.
        let map = Span::normal("height = (2/\u{3c0})\u{b7}atan(Im \u{3c6})");
        let rims = Span::normal("rims: Im \u{3c6} = \u{b1}\u{221e}");
        let gap = Span::normal("   ");
        let x = viewport.x + 14.0 * ppp;
        let baseline = viewport.bottom() - 14.0 * ppp;
        let one_line = [map, gap, rims];
        // (Queued now, placed with the numbers and the ruler, after the angle labels.)
        let mut notes = Vec::new();
        if cx.glyphs.rich_width(&one_line, label) <= viewport.w - 28.0 * ppp {
            notes.push(
                Label::rich(&one_line, label, p.text_muted, Importance::Note).at(
                    [x, baseline],
                    HAlign::Left,
                    VAlign::Baseline,
                ),
            );
        } else {
            for (span, y) in [(map, baseline - 1.3 * label), (rims, baseline)] {
                notes.push(
                    Label::rich(&[span], label, p.text_muted, Importance::Note).at(
                        [x, y],
                        HAlign::Left,
                        VAlign::Baseline,
                    ),
                );
            }
        }

        // The spheres on screen: centres and radii, by solution.
        let placed: Vec<(usize, [f32; 2], f32)> = frame
            .solutions
            .iter()
            .enumerate()
            .filter_map(|(i, s)| {
                let centre = solution_centre(s)?;
                let q = projection.to_screen(centre).filter(|q| visible(*q))?;
                Some((i, q, SPHERE_RADIUS * projection.pixels_per_unit(centre)))
            })
            .collect();
        // The spheres are the panel's markers (the selected one's ring included).
        for &(i, c, r) in &placed {
            let r = if i == frame.selected {
                r + (RING_GAP + 3.0) * ppp
            } else {
                r
            };
            o.labels.marker(c, r);
        }

        // Angle labels beyond the long ticks, pushed out along the tick's direction on screen
        // until the text clears it, on a veil of the background so they read over the lines.
        let label_size = label + 2.0 * ppp;
        let cap = CAP_HEIGHT * label_size;
        let centre = projection.to_screen(Vec3::ZERO);
        // The left edge of the labels and of the tube, for the ruler.
        let mut leftmost = f32::INFINITY;
        for k in 0..64 {
            let (s, c) = (TAU * k as f32 / 64.0).sin_cos();
            let rim = Vec3::new(RADIUS * c, 0.0, -RADIUS * s);
            for h in [-HALF_HEIGHT, 0.0, HALF_HEIGHT] {
                if let Some(q) = projection.to_screen(rim + Vec3::new(0.0, h, 0.0)) {
                    leftmost = leftmost.min(q[0]);
                }
            }
        }
        // (The angle labels: text, the centres of its places, its half-width.)
        let mut angles: Vec<(&str, Vec<glam::Vec2>, f32)> = Vec::new();
        for (k, text) in [
            (0, "0"),
            (1, "\u{3c0}/2"),
            (2, "\u{3c0}"),
            (3, "\u{2212}\u{3c0}/2"),
        ] {
            let (s, c) = (FRAC_PI_2 * k as f32).sin_cos();
            let dir = Vec3::new(c, 0.0, -s);
            let (Some(centre), Some(foot), Some(tip)) = (
                centre,
                projection.to_screen(dir * RADIUS),
                projection.to_screen(dir * (RADIUS + MAJOR_TICK)),
            ) else {
                continue;
            };
            // (A label goes with its tick: none where the tick is off the scene.)
            if !visible(tip) {
                continue;
            }
            let out = glam::Vec2::from(foot) - glam::Vec2::from(centre);
            let out = out.try_normalize().unwrap_or(glam::Vec2::X);
            let half = glam::Vec2::new(0.5 * cx.glyphs.width(text, label_size), 0.5 * cap);
            // Further out, in steps, while the label would cover a sphere.
            let clearance = out.x.abs() * half.x + out.y.abs() * half.y + 6.0 * ppp;
            let at = |k: f32| glam::Vec2::from(tip) + out * (clearance + k * 8.0 * ppp);
            angles.push((text, (0..6).map(|k| at(k as f32)).collect(), half.x));
        }
        let angle_label = |text: &str, places: &[glam::Vec2]| {
            let mut l = Label::new(text, label_size, p.text, Importance::Name).veil(
                p.background.with_alpha(0.7),
                ANGLE_VEIL * ppp,
                4.0 * ppp,
            );
            for q in places {
                l = l.at((*q).into(), HAlign::Center, VAlign::Center);
            }
            l
        };
        // The ruler goes left of the angle labels (where they would go), and of the tube, as
        // far as the panel leaves room; then it is a wall for every label, and an angle label
        // it would cross, or leave on its far side, goes right of it instead.
        let queued: Vec<Label> = angles
            .iter()
            .map(|(text, places, _)| angle_label(text, places))
            .collect();
        let preview = o.labels.preview(cx.glyphs, &o.shapes, &queued);
        for placed in preview.iter().flatten() {
            leftmost = leftmost.min(placed.rect.x + ANGLE_VEIL * ppp);
        }

        // The Im(phi) ruler, left of everything: its ticks are level with the height lines
        // where they meet the tube's left outline, so the heights read straight across. Not
        // drawn when that outline is off the scene (zoomed in): nothing would line up with it.
        let a = projection.left_outline_angle();
        let (s, c) = a.sin_cos();
        let outline = |h: f32| projection.to_screen(Vec3::new(RADIUS * c, h, -RADIUS * s));
        let x = (leftmost - 18.0 * ppp).max(viewport.x + (RULER_ROOM - 4.0) * ppp);
        let ends = (outline(-HALF_HEIGHT), outline(HALF_HEIGHT));
        let ruler = match ends {
            (Some(bottom), Some(top)) if scene.contains(outline(0.0).unwrap_or(bottom)) => {
                Some((bottom, top))
            }
            _ => None,
        };
        let width = 1.5 * ppp;
        if let Some((bottom, top)) = ruler {
            o.labels
                .wall(Obstacle::new([x, bottom[1]], [x, top[1]], 0.5 * width));
        }
        for (text, places, half) in angles {
            if ruler.is_none() {
                o.labels.add(angle_label(text, &places));
                continue;
            }
            // The places clear of the ruler and its ticks on its right; then, for each of the
            // others, the place level with it just right of them, and a row above or below
            // that (a sphere by the tick leaves no room level with it).
            let right = x + (axes::size::TICK + ANGLE_VEIL + 1.0) * ppp + half;
            let row = cap + (2.0 * ANGLE_VEIL + 3.0) * ppp;
            let (clear, moved): (Vec<glam::Vec2>, Vec<glam::Vec2>) =
                places.iter().partition(|q| q.x >= right);
            let mut l = angle_label(text, &clear);
            for dy in [0.0, -row, row, -2.0 * row, 2.0 * row] {
                for q in &moved {
                    l = l.at([right, q.y + dy], HAlign::Center, VAlign::Center);
                }
            }
            o.labels.add(l);
        }
        o.labels.place(cx.glyphs, &mut o.shapes, &mut o.text);
        for note in notes {
            o.labels.add(note);
        }

        if let Some((bottom, top)) = ruler {
            let (y0, y1) = (bottom[1], top[1]);
            let tick = axes::size::TICK * ppp;
            o.shapes
                .set_clip(scene.inset(-RULER_ROOM * ppp, 0.0, 0.0, 0.0));
            o.shapes.segment([x, y0], [x, y1], width, p.axis);
            // Most telling first; a label is left out where it would touch one placed already
            // (seen from high above the ruler is short).
            let mut ticks: Vec<(String, f32)> = vec![
                ("0".into(), 0.0),
                ("\u{221e}".into(), HALF_HEIGHT),
                ("\u{2212}\u{221e}".into(), -HALF_HEIGHT),
            ];
            ticks.extend(HEIGHT_LINES.iter().map(|&v| {
                let step = if v.fract() == 0.0 { 1.0 } else { 0.1 };
                (axes::format_decimal(v, step), height_of(v))
            }));
            let mut used: Vec<f32> = Vec::with_capacity(ticks.len());
            for (text, h) in &ticks {
                let Some(y) = outline(*h)
                    .map(|q| q[1])
                    .filter(|y| *y >= scene.y && *y <= scene.bottom())
                else {
                    continue;
                };
                if used.iter().any(|u| (u - y).abs() < 1.05 * label) {
                    continue;
                }
                used.push(y);
                o.shapes.segment([x, y], [x + tick, y], 1.5 * ppp, p.axis);
                o.labels
                    .add(Label::new(text, label, p.text, Importance::Tick).at(
                        [x - 5.0 * ppp, y],
                        HAlign::Right,
                        VAlign::Center,
                    ));
            }
            o.shapes.clear_clip();
            // The ruler's title above it, else below it (clamped into the panel).
            let (top, bottom) = (y0.min(y1), y0.max(y1));
            o.labels.add(
                Label::new("Im \u{3c6}", label, p.text, Importance::Title)
                    .at([x, top - 14.0 * ppp], HAlign::Center, VAlign::Baseline)
                    .at([x, bottom + 14.0 * ppp], HAlign::Center, VAlign::Top),
            );
        }

        // Numbers beside the spheres, and the ring around the selected one (the paper's white
        // square of the y plane, round here; black on the light theme, where white would
        // vanish), drawn after every number's veil so that none covers it. A number goes up
        // and to the right of its sphere, else to the first free one of the other three
        // diagonals and the four sides, then just off it in sixteen directions, then the
        // diagonals and sides a little farther out (two spheres close together leave no
        // diagonal of one free); never farther than the placer's `NEAR`.
        // (The real circle, strong and in the text's colour, which a number reads badly on:
        // it goes off the circle where it can.)
        let circle: Vec<Option<[f32; 2]>> = (0..=48)
            .map(|k| {
                let (s, c) = (TAU * k as f32 / 48.0).sin_cos();
                projection.to_screen(Vec3::new(RADIUS * c, 0.0, -RADIUS * s))
            })
            .collect();
        for pair in circle.windows(2) {
            if let [Some(a), Some(b)] = pair {
                o.labels.avoid(Obstacle::new(*a, *b, 2.5 * ppp));
            }
        }
        // (Sixteen directions round a sphere, for a number close to it.)
        let round: Vec<glam::Vec2> = (0..16)
            .map(|k| {
                let (s, c) = (TAU * k as f32 / 16.0).sin_cos();
                glam::Vec2::new(c, -s)
            })
            .collect();
        let mut ring = None;
        for &(i, q, r) in &placed {
            if i == frame.selected {
                ring = Some((q, r + RING_GAP * ppp));
            }
            // Off the sphere, or off the selected one's ring.
            let clear = if i == frame.selected {
                r + (RING_GAP + 2.5) * ppp
            } else {
                r
            };
            let pad = 3.0 * ppp;
            let offset = clear * std::f32::consts::FRAC_1_SQRT_2 + 3.0 * ppp + pad;
            o.labels.add(
                Label::new(&(i + 1).to_string(), label, p.text, Importance::Number)
                    .veil(p.background.with_alpha(0.55), pad, 3.0 * ppp)
                    .of(q)
                    .around(q, offset, offset)
                    .beside(q, &round, clear + ppp)
                    .around(q, offset + 5.0 * ppp, offset + 5.0 * ppp),
            );
            if i == frame.selected {
                o.labels
                    .avoid(Obstacle::new(q, q, r + (RING_GAP + 2.5) * ppp));
            }
        }
        o.labels.place(cx.glyphs, &mut o.shapes, &mut o.text);
        if let Some((q, radius)) = ring {
            if p.background.r > 0.5 {
                o.shapes.ring(q, radius, 2.5 * ppp, p.marker_outline);
            } else {
                o.shapes.ring(q, radius, 5.0 * ppp, p.marker_outline);
                o.shapes.ring(q, radius, 2.5 * ppp, p.marker);
            }
        }
    }
}
