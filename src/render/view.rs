//! The [`View`] trait: one per panel, each owning its pipelines and buffers.
//!
//! # Adding a view
//!
//! 1. Write `shaders/NAME.wgsl` if the view needs a shader of its own (the robot and the time
//!    plots need none: shapes and text do it all).
//! 2. Write `src/render/NAME.rs` with a struct holding its field or pipeline (if any) and an
//!    [`Overlay`](super::overlay::Overlay) made with `Overlay::new(device, pipelines)`, and
//!    implement [`View`] for it:
//!    - `panel()` returns its [`Panel`];
//!    - `prepare()` reads the [`Frame`] only. Use [`axes::plot_area`](super::axes::plot_area)
//!      for the plot rectangle inside `viewport` and expose the view's [`axes::Mapping`] as a
//!      `pub fn mapping(frame, viewport, ppp)` that `prepare` and the app's picking both use;
//!      call `overlay.begin()`, then [`axes::draw_panel_frame`] for the border and title and
//!      [`axes::draw_axes`] for the axes, both on `&mut overlay.painter(cx)`; add shapes
//!      (`overlay.shapes`, pixel positions, sizes times `cx.ppp`) and text (`overlay.text`,
//!      with `cx.glyphs`), then `overlay.upload(cx)`. A per-pixel field is a
//!      [`FieldLayer`](super::field_layer::FieldLayer) (its WGSL starts where
//!      `shaders/grid.wgsl` ends), returned from `caches`/`caches_mut` and drawn first.
//!      Colours come from `cx.palette` (solution `i` is always `palette.solutions[i]`). Write
//!      uniforms with `cx.queue.write_buffer`; create nothing per frame.
//!    - `draw()` restricts any per-pixel pipeline to its own rectangle with
//!      [`restrict_to`](super::overlay::restrict_to) / `unrestrict` (a 3D view sets its own
//!      viewport and uses a depth texture it owns, made at the panel's size when that
//!      changes), then calls `overlay.draw(pass)`.
//! 3. Add `pub mod NAME;` to `src/render/mod.rs` and push `Box::new(NAME::NameView::new(..)?)`
//!    onto `views` in [`Renderer::new`](super::Renderer::new). A new panel also needs its
//!    variant in [`Panel`] and a place in [`Layout`](super::layout::Layout) (see
//!    `docs/ARCHITECTURE.md`, "Recipes").
//! 4. Add snapshot tests in `tests/render_snapshots.rs` (both designs; `UPDATE_SNAPSHOTS=1`
//!    writes them; look at them) and a pixel-property test in `tests/render_properties.rs`.
//!
//! [`axes::draw_panel_frame`]: super::axes::draw_panel_frame
//! [`axes::draw_axes`]: super::axes::draw_axes
//! [`axes::Mapping`]: super::axes::Mapping

use super::error::RenderError;
use super::field_cache::FieldCache;
use super::frame::Frame;
use super::layout::{Panel, Rect};
use super::overlay::{Overlay, PrepareContext};

/// A panel's renderer. `prepare` runs before the render pass and writes everything the view
/// needs into its own buffers (in place: no GPU allocation once warmed up); `draw` records the
/// view's draws into the pass. The renderer calls `prepare` for every laid-out panel, then opens
/// one pass and calls `draw` for each.
pub trait View {
    /// The panel this view draws.
    fn panel(&self) -> Panel;

    /// Prepares this frame's drawing into the target rectangle `viewport` (the whole panel,
    /// including its margins, in target pixels).
    fn prepare(
        &mut self,
        cx: &mut PrepareContext<'_>,
        frame: &Frame,
        viewport: Rect,
    ) -> Result<(), RenderError>;

    /// The view's shapes and text, for vector figures (`render::vector`); `None` for a view
    /// that draws no overlay.
    fn overlay(&self) -> Option<&Overlay> {
        None
    }

    /// The cached images this view draws from (each field's texture), if any. A view that
    /// returns them gets the four cache methods below for free.
    fn caches(&self) -> Vec<&FieldCache> {
        Vec::new()
    }

    /// The same caches, to update.
    fn caches_mut(&mut self) -> Vec<&mut FieldCache> {
        Vec::new()
    }

    /// Records, before the frame's render pass, copies of cached images into `target` (the
    /// renderer calls it only when `target` allows `COPY_DST`); whatever is copied here `draw`
    /// must then skip.
    fn copy_cached(&mut self, encoder: &mut wgpu::CommandEncoder, target: &wgpu::Texture) {
        for cache in self.caches_mut() {
            cache.copy_into(encoder, target);
        }
    }

    /// Whether [`View::copy_cached`] has anything to copy this frame.
    fn has_cached(&self) -> bool {
        !self.caches().is_empty()
    }

    /// Forgets cached images, so the next `prepare` draws them again (for timing the cost of
    /// a frame whose field changed, and after device loss).
    fn invalidate_cache(&mut self) {
        for cache in self.caches_mut() {
            cache.invalidate();
        }
    }

    /// How many times this view has redrawn its cached images so far.
    fn cache_redraws(&self) -> usize {
        self.caches().iter().map(|c| c.redraws()).sum()
    }

    /// Records the draws prepared last into `pass`. The pass's viewport and scissor cover the
    /// whole target when this is called and must be left so.
    fn draw(&self, pass: &mut wgpu::RenderPass<'_>);
}
