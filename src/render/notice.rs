//! Notices: a large message centred in a panel, word-wrapped to fit, on a card of its own (the
//! robot view's "cannot be assembled", the plots' empty state). Shapes and text only.

use super::layout::Rect;
use super::palette::Rgba;
use super::shapes::{Paint, ShapeList};
use super::text::{CAP_HEIGHT, Glyphs, HAlign, TextList, VAlign};

/// Splits `text` into lines no wider than `max_width` pixels at `size` pixels, breaking at
/// spaces and after a colon that ends a clause. A word wider than the line stays whole on a
/// line of its own.
pub fn wrap_words(glyphs: &Glyphs, text: &str, size: f32, max_width: f32) -> Vec<String> {
    let mut lines = Vec::new();
    // A colon ends a clause: what follows starts a new line if the whole does not fit.
    let clauses: Vec<String> = if glyphs.width(text, size) <= max_width {
        vec![text.to_string()]
    } else {
        text.split_inclusive(": ")
            .map(|c| c.trim().to_string())
            .collect()
    };
    for clause in clauses {
        let mut line = String::new();
        for word in clause.split_whitespace() {
            let candidate = if line.is_empty() {
                word.to_string()
            } else {
                format!("{line} {word}")
            };
            if line.is_empty() || glyphs.width(&candidate, size) <= max_width {
                line = candidate;
            } else {
                lines.push(std::mem::replace(&mut line, word.to_string()));
            }
        }
        if !line.is_empty() {
            lines.push(line);
        }
    }
    lines
}

/// Colours of a notice card.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NoticeStyle {
    /// The card's fill.
    pub fill: Rgba,
    /// The card's border.
    pub border: Rgba,
    /// The text.
    pub text: Rgba,
}

/// A notice laid out: its lines, text size and the card's half-size.
#[derive(Clone, Debug, PartialEq)]
pub struct NoticeLayout {
    /// The wrapped lines.
    pub lines: Vec<String>,
    /// Text size in pixels.
    pub size: f32,
    /// Half the card's width and height.
    pub half: [f32; 2],
}

impl NoticeLayout {
    /// `message` in lines of at most `max_width` pixels (card included) at `size` pixels. The
    /// size shrinks (to no less than 60 %, and 12 pixels) while the message would need more
    /// than three lines.
    pub fn new(glyphs: &Glyphs, message: &str, max_width: f32, size: f32) -> NoticeLayout {
        let start = size;
        let mut size = size;
        let inner = |size: f32| (max_width - 1.8 * size).max(size);
        let mut lines = wrap_words(glyphs, message, size, inner(size));
        while lines.len() > 3 && 0.9 * size >= (0.6 * start).max(12.0) {
            size *= 0.9;
            lines = wrap_words(glyphs, message, size, inner(size));
        }
        let pad = 0.9 * size;
        let widest = lines
            .iter()
            .map(|l| glyphs.width(l, size))
            .fold(0.0_f32, f32::max);
        let body = Self::line_height(size) * (lines.len().max(1) as f32 - 1.0) + CAP_HEIGHT * size;
        NoticeLayout {
            half: [0.5 * widest + pad, 0.5 * body + 0.8 * pad],
            lines,
            size,
        }
    }

    /// The largest of `sizes` (tried in order) at which the card fits `max_width` x
    /// `max_height` pixels, else the last.
    pub fn fitting(
        glyphs: &Glyphs,
        message: &str,
        max_width: f32,
        max_height: f32,
        sizes: &[f32],
    ) -> NoticeLayout {
        let mut last = None;
        for &size in sizes {
            let layout = NoticeLayout::new(glyphs, message, max_width, size);
            if 2.0 * layout.half[1] <= max_height && 2.0 * layout.half[0] <= max_width {
                return layout;
            }
            last = Some(layout);
        }
        last.unwrap_or_else(|| NoticeLayout::new(glyphs, message, max_width, 12.0))
    }

    fn line_height(size: f32) -> f32 {
        (1.45 * size).round()
    }

    /// The card's rectangle when centred on `centre`.
    pub fn rect_at(&self, centre: [f32; 2]) -> Rect {
        Rect::new(
            centre[0] - self.half[0],
            centre[1] - self.half[1],
            2.0 * self.half[0],
            2.0 * self.half[1],
        )
    }

    /// Draws the card centred on `centre` with a border `border_width` pixels wide.
    #[allow(clippy::too_many_arguments)]
    pub fn draw(
        &self,
        shapes: &mut ShapeList,
        text: &mut TextList,
        glyphs: &mut Glyphs,
        centre: [f32; 2],
        border_width: f32,
        style: NoticeStyle,
    ) {
        let size = self.size;
        shapes.rounded_rect(
            centre,
            self.half,
            0.45 * size,
            Paint::filled_outlined(style.fill, style.border, border_width),
        );
        let line_height = Self::line_height(size);
        let body = line_height * (self.lines.len().max(1) as f32 - 1.0) + CAP_HEIGHT * size;
        let top = centre[1] - 0.5 * body;
        for (k, line) in self.lines.iter().enumerate() {
            text.text(
                glyphs,
                line,
                [centre[0], (top + k as f32 * line_height).round()],
                size,
                style.text,
                HAlign::Center,
                VAlign::Top,
            );
        }
    }
}

/// Draws `message` centred on `centre` on a card at most `max_width` pixels wide, text of
/// `size` pixels (see [`NoticeLayout::new`]); returns the card's rectangle.
#[allow(clippy::too_many_arguments)]
pub fn draw_notice(
    shapes: &mut ShapeList,
    text: &mut TextList,
    glyphs: &mut Glyphs,
    message: &str,
    centre: [f32; 2],
    max_width: f32,
    size: f32,
    border_width: f32,
    style: NoticeStyle,
) -> Rect {
    let layout = NoticeLayout::new(glyphs, message, max_width, size);
    layout.draw(shapes, text, glyphs, centre, border_width, style);
    layout.rect_at(centre)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrapping_keeps_every_word_and_fits() {
        let g = Glyphs::new().unwrap();
        let message =
            "No real assembly mode here: the robot cannot be assembled with these lengths";
        let lines = wrap_words(&g, message, 30.0, 500.0);
        assert!(lines.len() >= 2, "{lines:?}");
        assert_eq!(lines[0], "No real assembly mode here:");
        assert!(lines.iter().all(|l| g.width(l, 30.0) <= 500.0), "{lines:?}");
        assert_eq!(lines.join(" "), message);
        // Wide enough: one line. Too narrow for a word: the word stays whole.
        assert_eq!(wrap_words(&g, "short text", 30.0, 2000.0).len(), 1);
        assert_eq!(wrap_words(&g, "unbreakable", 30.0, 5.0), ["unbreakable"]);
        assert!(wrap_words(&g, "", 30.0, 100.0).is_empty());
    }

    #[test]
    fn a_fitting_notice_fits() {
        let g = Glyphs::new().unwrap();
        let message =
            "No real assembly mode here: the robot cannot be assembled with these lengths";
        let big = NoticeLayout::fitting(&g, message, 1200.0, 400.0, &[30.0, 22.0]);
        assert_eq!(big.size, 30.0);
        let small = NoticeLayout::fitting(&g, message, 480.0, 120.0, &[30.0, 26.0, 22.0, 19.0]);
        assert!(small.size < 30.0);
        assert!(
            2.0 * small.half[1] <= 120.0 && 2.0 * small.half[0] <= 480.0,
            "{small:?}"
        );
        let r = small.rect_at([100.0, 100.0]);
        assert!((r.x + 0.5 * r.w - 100.0).abs() < 1e-3);
    }
}
