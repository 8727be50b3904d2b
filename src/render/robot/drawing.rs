//! The robot view's drawing of one frame: the ground and the guide, the mechanism of the
//! selected solution (and, faintly, the other real ones), the base joints, the labels placed
//! inside the panel, the pose or joint readout and the scale bar.

use super::*;
use crate::render::labels::NEAR;

/// One frame's drawing of the robot view.
pub(super) struct Drawing<'a> {
    /// The view's shapes and text, glyphs, palette and pixels per point.
    pub(super) painter: Painter<'a>,
    pub(super) colours: Colours,
    pub(super) frame: &'a Frame,
    pub(super) map: Mapping,
    pub(super) viewport: Rect,
    /// Pixels per point of the parts ([`part_unit`]).
    pub(super) u: f32,
}

impl Drawing<'_> {
    fn px(&self, q: [f64; 2]) -> [f32; 2] {
        self.map.to_px(q[0], q[1])
    }

    pub(super) fn draw(&mut self) {
        let pose = selected_pose(self.frame);
        let notice = match pose {
            Some(_) => None,
            None => Some(self.place_notice()),
        };
        // Everything of the mechanism stays inside the panel (labels are placed inside).
        self.painter
            .shapes
            .set_clip(self.viewport.inset(1.0, 1.0, 1.0, 1.0));
        self.ground();
        self.guide();
        if let Some((y, phi)) = pose {
            if self.frame.ghosts {
                for i in drawn_solutions(self.frame) {
                    if i != self.frame.selected {
                        self.ghost(i);
                    }
                }
            }
            self.robot(y, phi);
        }
        self.base_joints();
        self.painter.shapes.clear_clip();
        self.labels(pose, notice.as_ref().map(|(layout, c)| layout.rect_at(*c)));
        let readout_end = match pose {
            Some((y, phi)) => self.pose_readout(y, phi),
            None => self.joint_readout(),
        };
        self.scale_bar(readout_end);
        if let Some((layout, centre)) = notice {
            let fill = self
                .painter
                .palette
                .background
                .mix(self.painter.palette.text, 0.03)
                .with_alpha(0.97);
            layout.draw(
                self.painter.shapes,
                self.painter.text,
                self.painter.glyphs,
                centre,
                3.0 * self.painter.ppp,
                NoticeStyle {
                    fill,
                    border: self.painter.palette.reference,
                    text: self.painter.palette.text,
                },
            );
        }
    }

    /// Where no pose is drawn: the notice saying why, as large as fits above or below the
    /// ground (whichever has more room), so that it covers neither the base joints nor their
    /// labels; in the middle, smallest, where neither has room.
    fn place_notice(&mut self) -> (NoticeLayout, [f32; 2]) {
        let (u, ppp, v) = (self.u, self.painter.ppp, self.viewport);
        let r = self.map.rect;
        let any_real = self.frame.solutions.iter().any(|s| s.real);
        let message = if any_real {
            COMPLEX_SELECTED_MESSAGE
        } else {
            NO_REAL_MESSAGE
        };
        let base = self.px([0.0, 0.0])[1];
        // The ground's band: the base joints above the line, the hatching and the labels
        // below it.
        let band_top = base - size::BASE_JOINT * u - 8.0 * ppp;
        let band_bottom =
            base + (size::HATCH + size::BASE_LINE) * u + (axes::size::LABEL + 22.0) * ppp;
        let above = [v.y + 44.0 * ppp, band_top];
        let below = [band_bottom, v.bottom() - 50.0 * ppp];
        let region = if above[1] - above[0] >= below[1] - below[0] {
            above
        } else {
            below
        };
        let sizes = [30.0, 26.0, 22.0, 19.0].map(|s| (s * ppp).round());
        let max_width = (v.w - 40.0 * ppp).min(36.0 * sizes[0]);
        let layout = NoticeLayout::fitting(
            self.painter.glyphs,
            message,
            max_width,
            region[1] - region[0],
            &sizes,
        );
        let fits = 2.0 * layout.half[1] <= region[1] - region[0];
        let centre_y = if fits {
            0.5 * (region[0] + region[1])
        } else {
            r.y + 0.5 * r.h
        };
        (layout, [v.x + 0.5 * v.w, centre_y])
    }

    /// The base line across the drawing with hatching below it: the fixed ground.
    fn ground(&mut self) {
        let u = self.u;
        let v = self.viewport;
        let y0 = self.px([0.0, 0.0])[1];
        let (x0, x1) = (
            v.x + 8.0 * self.painter.ppp,
            v.right() - 8.0 * self.painter.ppp,
        );
        let line = size::BASE_LINE * u;
        let depth = size::HATCH * u;
        let spacing = 0.8 * depth;
        let top = y0 + 0.5 * line;
        // Diagonal strokes down to the left, cut to the band [x0, x1].
        self.painter
            .shapes
            .set_clip(Rect::new(x0, top, x1 - x0, depth));
        let mut x = x0;
        while x < x1 + depth {
            self.painter.shapes.segment(
                [x, top],
                [x - depth, top + depth],
                1.6 * u,
                self.colours.hatch,
            );
            x += spacing;
        }
        self.painter
            .shapes
            .set_clip(self.viewport.inset(1.0, 1.0, 1.0, 1.0));
        self.painter
            .shapes
            .segment([x0, y0], [x1, y0], line, self.colours.ground);
        // No label crosses the line or the hatching where it can help it.
        let labels = &mut *self.painter.labels;
        labels.wall(Obstacle::new([x0, y0], [x1, y0], 0.5 * line));
        labels.wall(Obstacle::rect(Rect::new(x0, top, x1 - x0, depth)));
    }

    /// The Y-axis slider: a channel between two rails along x = 0, over the whole drawing.
    fn guide(&mut self) {
        let u = self.u;
        let v = self.viewport;
        let x = self.px([0.0, 0.0])[0];
        let gap = size::GUIDE_HALF_GAP * u;
        let (top, bottom) = (
            v.y + 48.0 * self.painter.ppp,
            v.bottom() - 54.0 * self.painter.ppp,
        );
        self.painter.shapes.rounded_rect(
            [x, 0.5 * (top + bottom)],
            [gap, 0.5 * (bottom - top)],
            0.0,
            Paint::fill(self.colours.channel),
        );
        for side in [-1.0, 1.0] {
            let xr = x + side * gap;
            self.painter
                .shapes
                .segment([xr, top], [xr, bottom], 2.5 * u, self.colours.rail);
            self.painter
                .labels
                .wall(Obstacle::new([xr, top], [xr, bottom], 1.25 * u));
        }
    }

    /// A faint ghost of real assembly mode `i`: actuators and platform as thin lines.
    fn ghost(&mut self, i: usize) {
        let s = &self.frame.solutions[i];
        let p = ik::points(&self.frame.design, s.y.re, s.phi.re);
        let fade = if self.painter.palette.background.r < 0.5 {
            0.66
        } else {
            0.4
        };
        let colour = self.painter.palette.solutions[i].mix(self.painter.palette.background, fade);
        let u = self.u;
        let (a1, a2, b1, b2, pivot) = (
            self.px(p.a1),
            self.px(p.a2),
            self.px(p.b1),
            self.px(p.b2),
            self.px(p.pivot),
        );
        self.painter.shapes.segment(a1, b1, 2.5 * u, colour);
        self.painter.shapes.segment(a2, b2, 2.5 * u, colour);
        self.painter.shapes.segment(b2, b1, 5.0 * u, colour);
        for q in [b1, b2, pivot] {
            self.painter.shapes.circle(
                q,
                3.5 * u,
                Paint::filled_outlined(self.painter.palette.background, colour, 2.0 * u),
            );
        }
        // The solution's number beside the ghost's B1 end, in its colour, off its legs; then
        // a little farther, as far as a number may be from its marker.
        let out = unit([b1[0] - pivot[0], b1[1] - pivot[1]], [1.0, 0.0]);
        let ppp = self.painter.ppp;
        let size = (axes::size::LABEL * ppp).round();
        let (near, far) = (8.0 * u, 3.5 * u + (NEAR - 1.0) * ppp);
        let within = self.mechanism_bounds();
        let labels = &mut *self.painter.labels;
        for (a, b, w) in [(a1, b1, 2.5), (a2, b2, 2.5), (b2, b1, 5.0)] {
            labels.avoid(Obstacle::new(a, b, (0.5 * w + 1.0) * u));
        }
        let mut label = Label::new(
            &(i + 1).to_string(),
            size,
            self.painter.palette.solution_text[i],
            Importance::Number,
        )
        .of(b1)
        .beside(b1, &turns(out), near)
        .within(within);
        if far > near + 2.0 * ppp {
            label = label.beside(b1, &turns(out), far);
        }
        labels.add(label);
    }

    /// The selected pose: actuators (rod, then housing over it), the carriage, the platform
    /// and its joints.
    fn robot(&mut self, y: f64, phi: f64) {
        let design = self.frame.design;
        let p = ik::points(&design, y, phi);
        let PartColours { body: colour, rod } =
            PartColours::of(self.painter.palette, self.frame.selected);
        let ink = self.colours.ink;
        let u = self.u;
        let outline = size::OUTLINE * u;
        let housing = housing_length(&design);

        // What is drawn here is a wall for the labels, to the outer edge of its outline.
        let rim = 0.5 * outline;
        for (a, b) in [(p.a1, p.b1), (p.a2, p.b2)] {
            let (pa, pb) = (self.px(a), self.px(b));
            let pe = self.px(housing_end(a, b, housing));
            let dir = unit([pb[0] - pa[0], pb[1] - pa[1]], [0.0, -1.0]);
            // The rod starts inside the housing so that no gap shows between them.
            let rod_start = add(pe, dir, -0.5 * size::HOUSING * u);
            let labels = &mut *self.painter.labels;
            labels.wall(Obstacle::bar(rod_start, pb, 0.5 * size::ROD * u + rim));
            labels.wall(Obstacle::bar(pa, pe, 0.5 * size::HOUSING * u + rim));
            labels.wall(Obstacle::bar(
                add(pe, dir, -4.0 * u),
                pe,
                0.5 * (size::HOUSING + 3.0) * u + rim,
            ));
            self.painter.shapes.bar(
                rod_start,
                pb,
                size::ROD * u,
                1.5 * u,
                Paint::filled_outlined(rod, ink, outline),
            );
            self.painter.shapes.bar(
                pa,
                pe,
                size::HOUSING * u,
                3.0 * u,
                Paint::filled_outlined(colour, ink, outline),
            );
            // The gland at the housing's open end, where the rod comes out.
            self.painter.shapes.bar(
                add(pe, dir, -4.0 * u),
                pe,
                size::HOUSING * u + 3.0 * u,
                1.5 * u,
                Paint::filled_outlined(colour.mix(ink, 0.45), ink, outline),
            );
        }

        // The carriage rides on the slider at the pivot.
        let pivot = self.px(p.pivot);
        let [cw, ch] = size::CARRIAGE;
        self.painter.shapes.rounded_rect(
            pivot,
            [cw * u, ch * u],
            4.0 * u,
            Paint::filled_outlined(self.colours.carriage, ink, outline),
        );
        let (hx, hy) = (cw * u + rim, ch * u + rim);
        self.painter.labels.wall(Obstacle::rect(Rect::new(
            pivot[0] - hx,
            pivot[1] - hy,
            2.0 * hx,
            2.0 * hy,
        )));
        // The platform: a link from B2 to B1, its rounded ends around the joints.
        let (b1, b2) = (self.px(p.b1), self.px(p.b2));
        let width = 2.0 * size::JOINT * u + 3.0 * u;
        self.painter
            .shapes
            .capsule(b2, b1, width, Paint::filled_outlined(colour, ink, outline));
        self.painter
            .labels
            .wall(Obstacle::new(b2, b1, 0.5 * width + rim));
        for q in [b1, b2, pivot] {
            self.joint(q, size::JOINT * u);
        }
    }

    /// A revolute joint: a light disc with an outline and a pin.
    fn joint(&mut self, centre: [f32; 2], radius: f32) {
        let u = self.u;
        self.painter.shapes.circle(
            centre,
            radius,
            Paint::filled_outlined(self.colours.joint, self.colours.ink, size::OUTLINE * u),
        );
        self.painter
            .shapes
            .circle(centre, 0.3 * radius, Paint::fill(self.colours.ink));
    }

    /// A1 and A2 on the base line.
    fn base_joints(&mut self) {
        let d = self.frame.design;
        for a in [d.a1, d.a2] {
            let c = self.px([a, 0.0]);
            self.joint(c, size::BASE_JOINT * self.u);
        }
    }

    /// A label of `spans` on a pill of the background colour, so that it reads over anything
    /// drawn below, kept to the mechanism's part of the panel.
    fn pill(&self, spans: &[Span<'_>], size: f32, importance: Importance) -> Label {
        let ppp = self.painter.ppp;
        Label::rich(spans, size, self.painter.palette.text, importance)
            .veil(
                self.painter.palette.background.with_alpha(0.8),
                5.0 * ppp,
                4.0 * ppp,
            )
            .within(self.mechanism_bounds())
    }

    /// Where the mechanism's labels go: the panel less its title and its readout row.
    fn mechanism_bounds(&self) -> Rect {
        let ppp = self.painter.ppp;
        self.viewport.inset(0.0, 40.0 * ppp, 0.0, 46.0 * ppp)
    }

    /// "A1" and "A2" by the base joints (below the ground where there is room); with a pose,
    /// "l1 = ..." beside each actuator and "B1", "B2" beside the platform's ends. Each is
    /// queued with its places in order of preference; the panel's labels
    /// ([`crate::render::labels`]) put it at the first that crosses none of the walls (the
    /// ground and its hatching, the rails, the pose's actuators, platform and carriage, given
    /// where they are drawn) and covers the least of the rest (the ghosts and the slider's
    /// channel, given to `avoid`), or leave it out where every place would cross a wall.
    fn labels(&mut self, pose: Option<(f64, f64)>, notice: Option<Rect>) {
        let design = self.frame.design;
        let u = self.u;
        let ppp = self.painter.ppp;
        let v = self.viewport;
        let base = self.px([0.0, 0.0]);
        let line = size::BASE_LINE * u;
        let hatch = size::HATCH * u;
        let small = (axes::size::LABEL * ppp).round();
        let points = pose.map(|(y, phi)| ik::points(&design, y, phi));
        if let Some(n) = notice {
            self.painter.labels.keep_clear(n);
        }
        // The slider's channel, which labels would rather leave clear (the lines themselves,
        // the ground, the rails and the pose, are walls: drawn with them).
        self.painter.labels.avoid(Obstacle::new(
            [base[0], v.y],
            [base[0], v.bottom()],
            size::GUIDE_HALF_GAP * u,
        ));

        // A1, A2: below the hatching first, then beside the joint.
        let diagonal = std::f32::consts::FRAC_1_SQRT_2;
        for (a, sub) in [(design.a1, "1"), (design.a2, "2")] {
            let c = self.px([a, 0.0]);
            let spans = [Span::normal("A"), Span::sub(sub)];
            let below = [c[0], c[1] + 0.5 * line + hatch - size::BASE_JOINT * u];
            let gap = size::BASE_JOINT * u + 3.0 * ppp;
            let label = self
                .pill(&spans, small, Importance::Name)
                .beside(
                    below,
                    &[
                        Vec2::new(0.0, 1.0),
                        Vec2::new(-diagonal, diagonal),
                        Vec2::new(diagonal, diagonal),
                    ],
                    gap,
                )
                .beside(
                    c,
                    &[
                        Vec2::new(-diagonal, -diagonal),
                        Vec2::new(diagonal, -diagonal),
                        Vec2::new(0.0, -1.0),
                    ],
                    gap,
                );
            // Then along the ground, a step at a time to either side, below it and above it,
            // where the slider or an actuator leaves no room by the joint.
            let step = 1.25 * small;
            let mut label = label;
            for k in 1..=3 {
                for side in [-1.0, 1.0] {
                    let dx = side * k as f32 * step;
                    label = label
                        .beside([below[0] + dx, below[1]], &[Vec2::new(0.0, 1.0)], gap)
                        .beside([c[0] + dx, c[1]], &[Vec2::new(0.0, -1.0)], gap);
                }
            }
            self.painter.labels.add(label);
        }
        let Some(p) = points else { return };
        let [a1, a2, b1, b2, pivot] = [p.a1, p.a2, p.b1, p.b2, p.pivot].map(|q| self.px(q));
        let (l1, l2) = (
            (p.b1[0] - p.a1[0]).hypot(p.b1[1] - p.a1[1]),
            (p.b2[0] - p.a2[0]).hypot(p.b2[1] - p.a2[1]),
        );
        let size = (19.0 * ppp).round();
        let actuators = [(a1, b1), (a2, b2)].map(|(a, b)| (Vec2::from(a), Vec2::from(b)));
        for (k, (pa, pb, l, sub)) in [(a1, b1, l1, "1"), (a2, b2, l2, "2")]
            .into_iter()
            .enumerate()
        {
            let value = format!(" = {} m", axes::format_decimal(l, 0.001));
            let spans = [Span::normal("l"), Span::sub(sub), Span::normal(&value)];
            let dir = unit([pb[0] - pa[0], pb[1] - pa[1]], [0.0, -1.0]);
            let n = Vec2::new(-dir[1], dir[0]);
            // Beside the actuator at a few points along it, on either side, the middle first.
            let gap = 0.5 * size::HOUSING * u + 6.0 * ppp;
            // (Never nearer the other actuator, which it would seem to measure.)
            let mut label =
                self.pill(&spans, size, Importance::Length)
                    .of_line(pa, pb, &[actuators[1 - k]]);
            // Then the same farther out, where the near places are all taken.
            for reach in [gap, 2.5 * gap + size] {
                for t in [0.5, 0.62, 0.38, 0.75, 0.25, 0.86, 0.14] {
                    let at = [pa[0] + (pb[0] - pa[0]) * t, pa[1] + (pb[1] - pa[1]) * t];
                    label = label.beside(at, &[n, -n], reach);
                }
            }
            // Last, beyond either end of it (on along it, and turned from that by 30 and 60
            // degrees either way), where it lies across the slider or the ground.
            let d = Vec2::from(dir);
            let ends = [0.0_f32, 30.0, -30.0, 60.0, -60.0].map(|deg| {
                let (s, c) = deg.to_radians().sin_cos();
                Vec2::new(c * d.x - s * d.y, s * d.x + c * d.y)
            });
            let beyond = size::BASE_JOINT * u + 6.0 * ppp;
            label = label
                .beside(pb, &ends, beyond)
                .beside(pa, &ends.map(|e| -e), beyond);
            self.painter.labels.add(label);
        }
        for (pb, pa, sub) in [(b1, a1, "1"), (b2, a2, "2")] {
            let out = unit([pb[0] - pivot[0], pb[1] - pivot[1]], [1.0, 0.0]);
            let on = unit([pb[0] - pa[0], pb[1] - pa[1]], out);
            // First between "along the platform, outwards" and "on along the actuator", then
            // turning away from that by steps of 45 degrees.
            let first = unit([out[0] + on[0], out[1] + on[1]], out);
            let spans = [Span::normal("B"), Span::sub(sub)];
            // Round the joint, then a little farther out, twice.
            let gap = (size::JOINT + 1.0) * u;
            let label = self
                .pill(&spans, small, Importance::Name)
                .beside(pb, &turns(first), gap)
                .beside(pb, &turns(first), gap + 8.0 * ppp)
                .beside(pb, &turns(first), gap + 16.0 * ppp);
            self.painter.labels.add(label);
        }
    }

    /// The baseline of the readout row at the bottom of the panel.
    fn readout_baseline(&self) -> f32 {
        (self.viewport.bottom() - 20.0 * self.painter.ppp).round()
    }

    /// Bottom left: the selected solution (a disc of its colour and its number) and the pose,
    /// shortened where the panel is narrow; returns where the text ends.
    fn pose_readout(&mut self, y: f64, phi: f64) -> f32 {
        let size = (axes::size::AXIS_TITLE * self.painter.ppp).round();
        let base = self.readout_baseline();
        let x = self.viewport.x + 16.0 * self.painter.ppp;
        let colour = self.painter.palette.solutions[self.frame.selected];
        let r = 0.42 * size;
        self.painter.shapes.circle(
            [x + r, base - 0.32 * size],
            r,
            Paint::filled_outlined(colour, self.colours.ink, 1.5 * self.painter.ppp),
        );
        let number = self.frame.selected + 1;
        let y = axes::format_decimal(y, 0.001);
        let rad = axes::format_decimal(phi, 0.001);
        let degrees = axes::format_decimal(phi.to_degrees(), 0.1);
        let x_text = x + 2.0 * r + 8.0 * self.painter.ppp;
        let room = self.viewport.right() - 16.0 * self.painter.ppp - x_text;
        // Every form gives phi in radians and in degrees (in every state alike); where even
        // the shortest does not fit, its text shrinks (to 60 % at the least).
        let texts = [
            format!("Solution {number}    y = {y} m    \u{3c6} = {rad} rad ({degrees}\u{b0})"),
            format!("Solution {number}   y = {y} m   \u{3c6} = {rad} rad ({degrees}\u{b0})"),
            format!("{number}:  y = {y} m   \u{3c6} = {rad} rad ({degrees}\u{b0})"),
        ];
        let (text, size) = match texts
            .iter()
            .find(|t| self.painter.glyphs.width(t, size) <= room)
        {
            Some(t) => (t, size),
            None => {
                let w = self.painter.glyphs.width(&texts[2], size).max(1.0);
                (&texts[2], (size * room / w).max(0.6 * size).floor())
            }
        };
        let w = self.painter.glyphs.width(text, size);
        self.painter.labels.add(
            Label::new(text, size, self.painter.palette.text, Importance::Title).at(
                [x_text, base],
                HAlign::Left,
                VAlign::Baseline,
            ),
        );
        x_text + w
    }

    /// Bottom left, where no pose is drawn: the joint lengths; returns where the text ends.
    fn joint_readout(&mut self) -> f32 {
        let size = (axes::size::AXIS_TITLE * self.painter.ppp).round();
        let [l1, l2] = self.frame.joints;
        let v1 = format!(" = {} m    ", axes::format_decimal(l1, 0.001));
        let v2 = format!(" = {} m", axes::format_decimal(l2, 0.001));
        let x = self.viewport.x + 16.0 * self.painter.ppp;
        let spans = [
            Span::normal("l"),
            Span::sub("1"),
            Span::normal(&v1),
            Span::normal("l"),
            Span::sub("2"),
            Span::normal(&v2),
        ];
        let w = self.painter.glyphs.rich_width(&spans, size);
        self.painter.labels.add(
            Label::rich(&spans, size, self.painter.palette.text, Importance::Title).at(
                [x, self.readout_baseline()],
                HAlign::Left,
                VAlign::Baseline,
            ),
        );
        x + w
    }

    /// Bottom right: a bar of a round length in metres, for the scale.
    /// Drawn only where it fits right of `after`, the end of the readout.
    fn scale_bar(&mut self, after: f32) {
        let px_per_m = self.map.scale()[0];
        if !(px_per_m.is_finite() && px_per_m > 0.0) {
            return;
        }
        // About a sixth of the drawing's width, rounded to 1, 2 or 5 times a power of ten.
        let world = f64::from(self.map.rect.w) / px_per_m;
        let (_, step) = axes::nice_ticks(0.0, world, 6);
        let len = (step * px_per_m) as f32;
        let base = self.readout_baseline();
        let x1 = self.viewport.right() - 18.0 * self.painter.ppp;
        let x0 = x1 - len;
        let y = base - 4.0 * self.painter.ppp;
        let colour = self.painter.palette.text_muted;
        let w = 2.0 * self.painter.ppp;
        let label = format!("{} m", axes::format_decimal(step, step));
        let size = (axes::size::LABEL * self.painter.ppp).round();
        if x0 - 10.0 * self.painter.ppp - self.painter.glyphs.width(&label, size)
            < after + 24.0 * self.painter.ppp
        {
            return;
        }
        self.painter.shapes.segment([x0, y], [x1, y], w, colour);
        for x in [x0, x1] {
            self.painter.shapes.segment(
                [x, y - 6.0 * self.painter.ppp],
                [x, y + 3.0 * self.painter.ppp],
                w,
                colour,
            );
        }
        self.painter
            .labels
            .add(Label::new(&label, size, colour, Importance::Note).at(
                [x0 - 10.0 * self.painter.ppp, base],
                HAlign::Right,
                VAlign::Baseline,
            ));
    }
}

/// `first` and the directions turning away from it by steps of 45 degrees, both ways.
fn turns(first: [f32; 2]) -> [Vec2; 8] {
    [0.0_f32, 45.0, -45.0, 90.0, -90.0, 135.0, -135.0, 180.0].map(|deg| {
        let (s, c) = deg.to_radians().sin_cos();
        Vec2::new(c * first[0] - s * first[1], s * first[0] + c * first[1])
    })
}
