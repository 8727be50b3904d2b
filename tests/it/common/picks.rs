//! Which solution a test clicks: one a click picks surely. Shared by the window tests and
//! `examples/pointer_expectations` (the browser tests' expectations), so that both choose
//! alike.

use rprpr::app::AppState;
use rprpr::render::Rect;

/// The real solutions other than the shown one whose point (of `points`, one per solution, in
/// window pixels) lies in `rect` and more than 30 pixels from every other solution's point,
/// in the order of their numbers.
pub fn standing_apart<'a>(
    state: &AppState,
    points: &'a [[f32; 2]],
    rect: Rect,
) -> impl Iterator<Item = usize> + 'a {
    let solutions = state.frame().solutions;
    let shown = state.selected();
    (0..6)
        .filter(move |&k| k != shown && solutions[k].real)
        .filter(move |&k| {
            rect.contains(points[k])
                && (0..6).filter(|&j| j != k).all(|j| {
                    (points[j][0] - points[k][0]).hypot(points[j][1] - points[k][1]) > 30.0
                })
        })
}
