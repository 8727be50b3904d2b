//! Touches on the window: a finger that lands on the controls (or on one of egui's popups) is
//! egui's, as a mouse press there is (egui-winit has already handed the touch to egui); the
//! others go through the gesture recogniser ([`crate::app::touch`]) and act as the mouse does.
//!
//! winit reports a touch once, as `WindowEvent::Touch`: its web backend turns pointer events of
//! type "touch" into `Touch` alone (no `CursorMoved` or `MouseInput` for them), X11 drops the
//! pointer events the server emulates from touches, and Windows gets no emulated mouse messages
//! for the pointer messages winit handles. So that no system's emulated mouse counts a touch
//! twice, the window also ignores mouse buttons and motion while a finger is down.

use super::graphics::{Graphics, over_controls};
use crate::app::AppState;
use crate::app::input::Pointer;
use crate::app::touch::{Gesture, Phase, TAP_SLOP_POINTS, Touches};
use winit::event::{Touch, TouchPhase};

/// One touch event from winit, on the window's fingers (`touches`) and pointer.
pub(super) fn handle(
    touches: &mut Touches,
    pointer: &mut Pointer,
    state: &mut AppState,
    g: &Graphics,
    touch: &Touch,
) {
    let pos = [touch.location.x as f32, touch.location.y as f32].map(|v| v.clamp(-1e6, 1e6));
    let phase = match touch.phase {
        TouchPhase::Started => Phase::Started,
        TouchPhase::Moved => Phase::Moved,
        TouchPhase::Ended => Phase::Ended,
        TouchPhase::Cancelled => Phase::Cancelled,
    };
    if phase == Phase::Started && over_controls(g, pos) {
        return;
    }
    let slop = TAP_SLOP_POINTS * g.layout.pixels_per_point;
    let gestures = touches.event(touch.id, phase, pos, slop);
    if gestures.is_empty() {
        return;
    }
    for gesture in gestures {
        match gesture {
            Gesture::Press(at) => pointer.press(state, &g.layout, at),
            Gesture::Move(to) => pointer.moved(state, &g.layout, to),
            Gesture::Release => pointer.release(),
            Gesture::Pinch {
                start,
                from,
                to,
                scale,
            } => pointer.pinch(state, &g.layout, start, from, to, scale),
        }
    }
    g.window.request_redraw();
}
