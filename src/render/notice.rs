//! Notices: a large message centred in a panel, word-wrapped to fit, on a card of its own (the
//! robot view's "cannot be assembled", the plots' empty state). Shapes and text only.

use super::layout::Rect;
use super::palette::Rgba;
use super::shapes::{Paint, ShapeList};
use super::text::{Glyphs, HAlign, TextList, VAlign};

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

/// Draws `message` centred on `centre`, in lines of at most `max_width` pixels at `size`
/// pixels, on a rounded card; returns the card's rectangle. The size shrinks (to no less than
/// 60 %) while the message would need more than three lines.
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
    let pad = 0.9 * size;
    let inner = (max_width - 2.0 * pad).max(size);
    let start = size;
    let mut size = size;
    let mut lines = wrap_words(glyphs, message, size, inner);
    while lines.len() > 3 && 0.9 * size >= (0.6 * start).max(12.0) {
        size *= 0.9;
        lines = wrap_words(glyphs, message, size, inner);
    }
    let line_height = (1.45 * size).round();
    let widest = lines
        .iter()
        .map(|l| glyphs.width(l, size))
        .fold(0.0_f32, f32::max);
    let body = line_height * (lines.len().max(1) as f32 - 1.0) + 0.63 * size;
    let half = [0.5 * widest + pad, 0.5 * body + 0.8 * pad];
    shapes.rounded_rect(
        centre,
        half,
        0.5 * pad,
        Paint::filled_outlined(style.fill, style.border, border_width),
    );
    let top = centre[1] - 0.5 * body;
    for (k, line) in lines.iter().enumerate() {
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
    Rect::new(
        centre[0] - half[0],
        centre[1] - half[1],
        2.0 * half[0],
        2.0 * half[1],
    )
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
}
