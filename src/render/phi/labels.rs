//! The phi view's 2D layer over the cached 3D scene: the title and the height-map note, the
//! angle labels round the real circle, the `Im(phi)` ruler, the sphere numbers (placed so that
//! they do not collide) and the selected solution's ring.

use super::*;
use crate::render::labels::{boxes_overlap, choose, clash, disc_meets_box};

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
        o.begin();
        self.taken.clear();
        axes::draw_panel_frame(&mut o.painter(cx), viewport, Panel::Phi.title());
        let label = (axes::size::LABEL * ppp).round();
        let visible = |q: [f32; 2]| scene.contains(q);

        // The height map, as a note under the cylinder: one line, or two in a narrow panel.
        let map = Span::normal("height = (2/\u{3c0})\u{b7}atan(Im \u{3c6})");
        let rims = Span::normal("rims: Im \u{3c6} = \u{b1}\u{221e}");
        let gap = Span::normal("   ");
        let x = viewport.x + 14.0 * ppp;
        let baseline = viewport.bottom() - 14.0 * ppp;
        let one_line = [map, gap, rims];
        if cx.glyphs.rich_width(&one_line, label) <= viewport.w - 28.0 * ppp {
            o.text.rich(
                cx.glyphs,
                &one_line,
                [x, baseline],
                label,
                p.text_muted,
                HAlign::Left,
                VAlign::Baseline,
            );
        } else {
            for (span, y) in [(map, baseline - 1.3 * label), (rims, baseline)] {
                o.text.rich(
                    cx.glyphs,
                    &[span],
                    [x, y],
                    label,
                    p.text_muted,
                    HAlign::Left,
                    VAlign::Baseline,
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
        // Whether a box on screen touches another sphere than `own`'s (or its ring).
        let hits_sphere = |b: &Rect, own: Option<usize>| {
            placed.iter().any(|&(j, c, r)| {
                let r = if j == frame.selected {
                    r + (RING_GAP + 3.0) * ppp
                } else {
                    r
                };
                own != Some(j) && disc_meets_box(c.into(), r, b)
            })
        };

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
            let out = glam::Vec2::from(foot) - glam::Vec2::from(centre);
            let out = out.try_normalize().unwrap_or(glam::Vec2::X);
            let half = glam::Vec2::new(0.5 * cx.glyphs.width(text, label_size), 0.5 * cap);
            // Further out, in steps, while the label would cover a sphere.
            let clearance = out.x.abs() * half.x + out.y.abs() * half.y + 6.0 * ppp;
            let at = |k: f32| glam::Vec2::from(tip) + out * (clearance + k * 8.0 * ppp);
            let boxed = |q: glam::Vec2| {
                // The veil and a little air.
                let h = half + glam::Vec2::splat(6.0 * ppp);
                Rect::new(q.x - h.x, q.y - h.y, 2.0 * h.x, 2.0 * h.y)
            };
            let steps = (0..6).map(|k| at(k as f32));
            let scored = steps.map(|q| (q, clash(hits_sphere(&boxed(q), None))));
            let q = choose(scored, 0.0).unwrap_or(at(0.0));
            if !visible(q.into()) {
                continue;
            }
            leftmost = leftmost.min(q.x - half.x);
            let pad = glam::Vec2::splat(4.0 * ppp);
            let corner = q - half - pad;
            let size = 2.0 * (half + pad);
            self.taken
                .push(Rect::new(corner.x, corner.y, size.x, size.y));
            o.shapes.rounded_rect(
                q.into(),
                (half + glam::Vec2::splat(4.0 * ppp)).into(),
                4.0 * ppp,
                Paint::fill(p.background.with_alpha(0.7)),
            );
            o.text.text(
                cx.glyphs,
                text,
                q.into(),
                label_size,
                p.text,
                HAlign::Center,
                VAlign::Center,
            );
        }

        // The Im(phi) ruler, left of everything: its ticks are level with the height lines
        // where they meet the tube's left outline, so the heights read straight across. Not
        // drawn when that outline is off the scene (zoomed in): nothing would line up with it.
        let a = projection.left_outline_angle();
        let (s, c) = a.sin_cos();
        let outline = |h: f32| projection.to_screen(Vec3::new(RADIUS * c, h, -RADIUS * s));
        let x = (leftmost - 18.0 * ppp).max(viewport.x + (RULER_ROOM - 4.0) * ppp);
        let ends = (outline(-HALF_HEIGHT), outline(HALF_HEIGHT));
        if let (Some(bottom), Some(top)) = ends
            && scene.contains(outline(0.0).unwrap_or(bottom))
        {
            let (y0, y1) = (bottom[1], top[1]);
            let tick = axes::size::TICK * ppp;
            o.shapes
                .set_clip(scene.inset(-RULER_ROOM * ppp, 0.0, 0.0, 0.0));
            o.shapes.segment([x, y0], [x, y1], 1.5 * ppp, p.axis);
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
                // Kept clear by the spheres' numbers placed below.
                let w = cx.glyphs.width(text, label);
                self.taken
                    .push(Rect::new(x - 5.0 * ppp - w, y - 0.5 * label, w, label));
                o.shapes.segment([x, y], [x + tick, y], 1.5 * ppp, p.axis);
                o.text.text(
                    cx.glyphs,
                    text,
                    [x - 5.0 * ppp, y],
                    label,
                    p.text,
                    HAlign::Right,
                    VAlign::Center,
                );
            }
            o.shapes.clear_clip();
            let title_y = y0.min(y1) - 14.0 * ppp;
            if title_y - label >= scene.y - 8.0 * ppp {
                let w = cx.glyphs.width("Im \u{3c6}", label);
                self.taken
                    .push(Rect::new(x - 0.5 * w, title_y - label, w, 1.2 * label));
                o.text.text(
                    cx.glyphs,
                    "Im \u{3c6}",
                    [x, title_y],
                    label,
                    p.text,
                    HAlign::Center,
                    VAlign::Baseline,
                );
            }
        }

        // Numbers beside the spheres, and the ring around the selected one (the paper's white
        // square of the y plane, round here; black on the light theme, where white would
        // vanish), drawn after every number's veil so that none covers it. A number goes up
        // and to the right of its sphere unless that covers an angle label, the ruler's labels,
        // a sphere or an earlier number; then to the first free one of the other three
        // diagonals, the four sides, and the diagonals farther out.
        let mut ring = None;
        for &(i, q, r) in &placed {
            if i == frame.selected {
                ring = Some((q, r + RING_GAP * ppp));
            }
            let number = (i + 1).to_string();
            let half = [
                0.5 * cx.glyphs.width(&number, label) + 3.0 * ppp,
                0.31 * label + 3.0 * ppp,
            ];
            // Off the sphere, or off the selected one's ring.
            let clear = if i == frame.selected {
                r + (RING_GAP + 2.5) * ppp
            } else {
                r
            };
            let offset = clear * std::f32::consts::FRAC_1_SQRT_2 + 3.0 * ppp;
            let boxed = |sx: f32, sy: f32| {
                let c = [
                    q[0] + sx * (offset + half[0]),
                    q[1] + sy * (offset + half[1]),
                ];
                Rect::new(c[0] - half[0], c[1] - half[1], 2.0 * half[0], 2.0 * half[1])
            };
            // The four diagonals, then the four sides, then the diagonals twice as far out
            // (two spheres close together leave no diagonal of one free).
            let candidates = [
                (1.0, -1.0),
                (-1.0, -1.0),
                (1.0, 1.0),
                (-1.0, 1.0),
                (1.4, 0.0),
                (-1.4, 0.0),
                (0.0, -1.4),
                (0.0, 1.4),
                (2.0, -2.0),
                (-2.0, -2.0),
                (2.0, 2.0),
                (-2.0, 2.0),
            ]
            .map(|(x, y)| boxed(x, y));
            // Kept a little apart too, so that a number does not read as part of a label.
            let apart = 4.0 * ppp;
            let free = |b: &Rect| {
                let b = b.inset(-apart, -apart, -apart, -apart);
                // (The offset keeps the box off this sphere's own disc.)
                !self.taken.iter().any(|t| boxes_overlap(t, &b)) && !hits_sphere(&b, Some(i))
            };
            let scored = candidates.iter().map(|b| (*b, clash(!free(b))));
            let b = choose(scored, 0.0).unwrap_or(candidates[0]);
            self.taken.push(b);
            let c = [b.x + 0.5 * b.w, b.y + 0.5 * b.h];
            o.shapes.rounded_rect(
                c,
                half,
                3.0 * ppp,
                Paint::fill(p.background.with_alpha(0.55)),
            );
            o.text.text(
                cx.glyphs,
                &number,
                c,
                label,
                p.text,
                HAlign::Center,
                VAlign::Center,
            );
        }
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
