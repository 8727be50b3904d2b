//! Where the panels go: pixel rectangles of the target for each view.
//!
//! The full frame follows the paper's Fig. 2: the robot (p1) top left, the joint space (p2) and
//! the task space (p4) beside it, the control area (p3) bottom left (left empty here: the
//! window's UI draws it), the phi cylinder (p5) and the complex y plane (p6) beside that, and
//! optionally a strip of time plots along the bottom.

/// A rectangle in target pixels, origin at the top-left corner, `y` down.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    /// Left edge.
    pub x: f32,
    /// Top edge.
    pub y: f32,
    /// Width.
    pub w: f32,
    /// Height.
    pub h: f32,
}

impl Rect {
    /// The rectangle with top-left corner `(x, y)` and size `w` x `h`.
    pub const fn new(x: f32, y: f32, w: f32, h: f32) -> Self {
        Rect { x, y, w, h }
    }

    /// Right edge.
    pub fn right(&self) -> f32 {
        self.x + self.w
    }

    /// Bottom edge.
    pub fn bottom(&self) -> f32 {
        self.y + self.h
    }

    /// The rectangle shrunk by `left`, `top`, `right`, `bottom` (never below zero size).
    pub fn inset(&self, left: f32, top: f32, right: f32, bottom: f32) -> Rect {
        Rect {
            x: self.x + left,
            y: self.y + top,
            w: (self.w - left - right).max(0.0),
            h: (self.h - top - bottom).max(0.0),
        }
    }

    /// Shrunk to whole pixels, so that scissor rectangles and the pixels a view covers agree
    /// exactly.
    pub fn snapped(&self) -> Rect {
        let x0 = self.x.ceil();
        let y0 = self.y.ceil();
        let x1 = self.right().floor().max(x0);
        let y1 = self.bottom().floor().max(y0);
        Rect::new(x0, y0, x1 - x0, y1 - y0)
    }

    /// The part of this rectangle inside a `width` x `height` target, in whole pixels, as
    /// `(x, y, w, h)` for `set_scissor_rect`; `None` if nothing is left.
    pub fn scissor(&self, width: u32, height: u32) -> Option<(u32, u32, u32, u32)> {
        let s = self.snapped();
        let x0 = s.x.clamp(0.0, width as f32) as u32;
        let y0 = s.y.clamp(0.0, height as f32) as u32;
        let x1 = s.right().clamp(0.0, width as f32) as u32;
        let y1 = s.bottom().clamp(0.0, height as f32) as u32;
        (x1 > x0 && y1 > y0).then_some((x0, y0, x1 - x0, y1 - y0))
    }

    /// Whether the point lies inside.
    pub fn contains(&self, p: [f32; 2]) -> bool {
        p[0] >= self.x && p[0] <= self.right() && p[1] >= self.y && p[1] <= self.bottom()
    }
}

pub use crate::panel::Panel;

/// Height of the caption strip, points: one line of large text (`CAPTION_SIZE` in render).
const CAPTION_STRIP: f32 = 44.0;

/// Where each panel goes on a target of a given size.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// Target width in pixels.
    pub width: u32,
    /// Target height in pixels.
    pub height: u32,
    /// Pixels per logical point: text and line widths scale with it (1 at 1080p, 2 at 4K).
    pub pixels_per_point: f32,
    /// The panels drawn and their rectangles.
    pub panels: Vec<(Panel, Rect)>,
    /// A strip kept free for the caption, drawn there large and centred (recordings); without
    /// one the caption goes small at the top right.
    pub caption_strip: Option<Rect>,
}

/// The pixels per point that make a `width` x `height` target look like 1080p: 1 up to
/// 1920x1080, proportionally more above (2 at 3840x2160).
pub fn default_pixels_per_point(width: u32, height: u32) -> f32 {
    let s = (width as f32 / 1920.0).min(height as f32 / 1080.0);
    s.clamp(1.0, 4.0)
}

impl Layout {
    /// One panel covering the whole target.
    pub fn single(panel: Panel, width: u32, height: u32) -> Layout {
        Layout {
            width,
            height,
            pixels_per_point: default_pixels_per_point(width, height),
            panels: vec![(panel, Rect::new(0.0, 0.0, width as f32, height as f32))],
            caption_strip: None,
        }
    }

    /// The full application frame (paper Fig. 2), with the time-plot strip if `plots`.
    pub fn full(width: u32, height: u32, plots: bool) -> Layout {
        let ppp = default_pixels_per_point(width, height);
        let rects = full_rects(width as f32, height as f32, ppp, plots);
        Layout {
            width,
            height,
            pixels_per_point: ppp,
            panels: rects,
            caption_strip: None,
        }
    }

    /// Only the listed panels, each where the full frame puts it.
    pub fn subset(width: u32, height: u32, plots: bool, panels: &[Panel]) -> Layout {
        let mut layout = Layout::full(width, height, plots);
        layout.panels.retain(|(p, _)| panels.contains(p));
        layout
    }

    /// Only the listed panels, packed in a grid that fills the target (for recordings and
    /// slides): the time plots, if listed, as a strip along the bottom; the others in the grid
    /// whose cells come closest to a 4:3 landscape shape, in the order given.
    ///
    /// With `caption`, a strip along the top is kept for the caption.
    pub fn compact(width: u32, height: u32, panels: &[Panel], caption: bool) -> Layout {
        let ppp = default_pixels_per_point(width, height);
        let (w, full_h) = (width as f32, height as f32);
        let gap = (8.0 * ppp).round();
        let strip_h = if caption {
            (CAPTION_STRIP * ppp).round()
        } else {
            0.0
        };
        let h = full_h - strip_h;
        let plots = panels.contains(&Panel::Plots);
        let grid: Vec<Panel> = panels
            .iter()
            .copied()
            .filter(|p| *p != Panel::Plots && *p != Panel::Controls)
            .collect();
        let strip = match (plots, grid.is_empty()) {
            (false, _) => 0.0,
            (true, true) => h,
            // The plots need about 200 points of height to show their curves.
            (true, false) => (0.3 * h).max(200.0 * ppp).min(0.5 * h).round(),
        };
        let grid_h = (h - strip).max(0.0);
        let mut rects = Vec::new();
        let n = grid.len();
        if n > 0 {
            let (cols, rows) = (1..=n)
                .map(|rows| (n.div_ceil(rows), rows))
                .min_by(|a, b| {
                    let score = |&(cols, rows): &(usize, usize)| {
                        let aspect = (w / cols as f32) / (grid_h / rows as f32);
                        (aspect / (4.0 / 3.0)).ln().abs() + 0.6 * (cols * rows - n) as f32
                    };
                    score(a).total_cmp(&score(b))
                })
                .unwrap_or((1, 1));
            let cell_w = (w - gap * (cols as f32 + 1.0)) / cols as f32;
            let cell_h = (grid_h - gap * (rows as f32 + 1.0)) / rows as f32;
            for (i, p) in grid.iter().enumerate() {
                let (c, r) = (i % cols, i / cols);
                let x = gap + c as f32 * (cell_w + gap);
                let y = strip_h + gap + r as f32 * (cell_h + gap);
                rects.push((*p, Rect::new(x, y, cell_w, cell_h).snapped()));
            }
        }
        if plots {
            let top = if n > 0 { grid_h } else { gap };
            rects.push((
                Panel::Plots,
                Rect::new(gap, strip_h + top, w - 2.0 * gap, h - top - gap).snapped(),
            ));
        }
        Layout {
            width,
            height,
            pixels_per_point: ppp,
            panels: rects,
            caption_strip: caption.then(|| Rect::new(0.0, 0.0, w, strip_h + gap)),
        }
    }

    /// Keeps a strip along the top for the caption (see [`Layout::caption_strip`]), moving
    /// and shrinking every panel into the rest of the height.
    pub fn with_caption_strip(mut self) -> Layout {
        if self.caption_strip.is_some() {
            return self;
        }
        let ppp = self.pixels_per_point;
        let h = self.height as f32;
        let strip = (CAPTION_STRIP * ppp).round().min(0.25 * h);
        let scale = (h - strip) / h;
        for (_, r) in &mut self.panels {
            *r = Rect::new(r.x, strip + r.y * scale, r.w, r.h * scale).snapped();
        }
        let gap = (8.0 * ppp).round();
        self.caption_strip = Some(Rect::new(0.0, 0.0, self.width as f32, strip + gap));
        self
    }

    /// Puts `to` where `from` is laid out (the window shows the design map in the task space's
    /// place); does nothing if `from` is not laid out.
    pub fn replace_panel(&mut self, from: Panel, to: Panel) {
        for (p, _) in &mut self.panels {
            if *p == from {
                *p = to;
            }
        }
    }

    /// The rectangle of `panel`, if it is laid out.
    pub fn rect_of(&self, panel: Panel) -> Option<Rect> {
        self.panels
            .iter()
            .find(|(p, _)| *p == panel)
            .map(|(_, r)| *r)
    }
}

/// Rectangles of the full frame: two rows of three panels over an optional plot strip, with a
/// gap of 8 points between panels and around the edge.
fn full_rects(w: f32, h: f32, ppp: f32, plots: bool) -> Vec<(Panel, Rect)> {
    let gap = (8.0 * ppp).round();
    let strip = if plots { (0.24 * h).round() } else { 0.0 };
    let rows_h = h - strip - if plots { gap } else { 0.0 };
    // The left column (robot, controls) is a little narrower than the two plot columns.
    let inner_w = w - 4.0 * gap;
    let col = [0.28 * inner_w, 0.36 * inner_w, 0.36 * inner_w];
    let x = [gap, 2.0 * gap + col[0], 3.0 * gap + col[0] + col[1]];
    let row_h = (rows_h - 3.0 * gap) / 2.0;
    let y = [gap, 2.0 * gap + row_h];
    let cell = |c: usize, r: usize| Rect::new(x[c], y[r], col[c], row_h).snapped();
    let mut out = vec![
        (Panel::Robot, cell(0, 0)),
        (Panel::Joint, cell(1, 0)),
        (Panel::Controls, cell(0, 1)),
        (Panel::Task, cell(2, 0)),
        (Panel::Phi, cell(1, 1)),
        (Panel::YPlane, cell(2, 1)),
    ];
    if plots {
        out.push((
            Panel::Plots,
            Rect::new(gap, rows_h, w - 2.0 * gap, strip - gap).snapped(),
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn overlap(a: &Rect, b: &Rect) -> bool {
        a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom()
    }

    #[test]
    fn full_layout_panels_are_disjoint_and_inside() {
        for plots in [false, true] {
            let l = Layout::full(1920, 1080, plots);
            assert_eq!(l.panels.len(), if plots { 7 } else { 6 });
            for (i, (_, a)) in l.panels.iter().enumerate() {
                assert!(a.x >= 0.0 && a.y >= 0.0 && a.right() <= 1920.0 && a.bottom() <= 1080.0);
                assert!(a.w > 100.0 && a.h > 100.0, "{a:?}");
                for (_, b) in &l.panels[i + 1..] {
                    assert!(!overlap(a, b), "{a:?} overlaps {b:?}");
                }
            }
        }
    }

    #[test]
    fn compact_layouts_fill_the_target_without_overlap() {
        for panels in [
            vec![Panel::Robot],
            vec![Panel::Robot, Panel::Joint, Panel::Phi],
            vec![Panel::Robot, Panel::Joint, Panel::Task, Panel::Plots],
            vec![Panel::Plots],
        ] {
            let l = Layout::compact(1280, 720, &panels, panels.len() == 3);
            assert_eq!(l.panels.len(), panels.len());
            let area: f32 = l.panels.iter().map(|(_, r)| r.w * r.h).sum();
            assert!(area > 0.75 * 1280.0 * 720.0, "{panels:?}: {area}");
            for (i, (_, a)) in l.panels.iter().enumerate() {
                assert!(a.x >= 0.0 && a.y >= 0.0 && a.right() <= 1280.0 && a.bottom() <= 720.0);
                for (_, b) in &l.panels[i + 1..] {
                    assert!(!overlap(a, b), "{a:?} overlaps {b:?}");
                }
            }
        }
        // Three panels on a landscape frame sit side by side.
        let l = Layout::compact(1280, 720, &[Panel::Robot, Panel::Joint, Panel::Phi], true);
        let strip = l.caption_strip.unwrap();
        assert!(l.panels.iter().all(|(_, r)| r.y >= strip.bottom() - 8.0));
        assert!(
            l.panels
                .iter()
                .all(|(_, r)| (r.y - l.panels[0].1.y).abs() < 1.0)
        );
    }

    #[test]
    fn scissor_clips_to_the_target() {
        let r = Rect::new(-5.5, 10.2, 100.0, 2000.0);
        assert_eq!(r.scissor(50, 100), Some((0, 11, 50, 89)));
        assert_eq!(Rect::new(60.0, 0.0, 5.0, 5.0).scissor(50, 50), None);
    }
}
