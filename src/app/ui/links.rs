//! Copy link (File menu): the current state as a link (`index.html#scene=...`,
//! [`crate::scene::link`]) on the clipboard, so that a lecturer can send exactly what is on the
//! screen. In a page the link points at the page itself and goes through the browser's
//! Clipboard API, which answers later (the answer is looked for each frame); natively it
//! points at [`link::DEFAULT_BASE`], the page `scripts/web --serve` serves, and the window's
//! own clipboard takes it at once.

use super::tell;
use crate::app::state::AppState;
use crate::scene::link;
use std::sync::{Arc, Mutex};

/// Where the browser's answer lands: `Ok` once the link is on the clipboard, or why not.
type Answer = Arc<Mutex<Option<Result<(), String>>>>;

/// The link being copied in a page (its length, and the browser's answer), kept in egui's
/// memory between frames.
#[derive(Clone)]
struct Copying {
    length: usize,
    answer: Answer,
}

fn copying_id() -> egui::Id {
    egui::Id::unique("rprpr-copying-link")
}

/// The link that opens `state`: the page's own address in a page, else [`link::DEFAULT_BASE`].
pub fn link_to(state: &AppState) -> Result<String, String> {
    let scene = state
        .to_scene()
        .map_err(|e| format!("cannot make a link: {e}"))?;
    let base = crate::platform::page_address().unwrap_or_else(|| link::DEFAULT_BASE.into());
    link::url(&base, &scene).map_err(|e| format!("cannot make a link: {e}"))
}

/// Copy link: puts the state's link on the clipboard; the status line says how it went.
pub(super) fn copy_link(ctx: &egui::Context, state: &mut AppState) {
    let link = match link_to(state) {
        Ok(link) => link,
        Err(e) => return tell(state, Err(e)),
    };
    let answer: Answer = Arc::default();
    let (delivered, repaint) = (answer.clone(), ctx.clone());
    let in_page = crate::platform::copy_text(&link, move |outcome| {
        if let Ok(mut a) = delivered.lock() {
            *a = Some(outcome);
        }
        repaint.request_repaint();
    });
    if in_page {
        let length = link.len();
        ctx.data_mut(|d| d.insert_temp(copying_id(), Some(Copying { length, answer })));
        poll_copying(ctx, state);
    } else {
        let length = link.len();
        ctx.copy_text(link);
        tell(
            state,
            Ok(format!(
                "link copied ({length} characters), for the page at {} (scripts/web --serve); `rprpr link SCENE.toml --base URL` makes one for another address",
                link::DEFAULT_BASE
            )),
        );
    }
}

/// Says how a copy in a page went once the browser has answered; until then looks again
/// every 50 ms. Called every frame.
pub(super) fn poll_copying(ctx: &egui::Context, state: &mut AppState) {
    let Some(Some(copying)) = ctx.data(|d| d.get_temp::<Option<Copying>>(copying_id())) else {
        return;
    };
    let answered = copying.answer.lock().ok().and_then(|mut a| a.take());
    let Some(answer) = answered else {
        ctx.request_repaint_after(std::time::Duration::from_millis(50));
        return;
    };
    ctx.data_mut(|d| d.insert_temp::<Option<Copying>>(copying_id(), None));
    let length = copying.length;
    tell(
        state,
        match answer {
            Ok(()) => Ok(format!(
                "link copied ({length} characters): it opens exactly this state"
            )),
            Err(e) => Err(format!(
                "the browser refused to put the link on the clipboard ({e}); allow this page to use the clipboard and try again, or make the link with `rprpr link` from a saved scene"
            )),
        },
    );
}
