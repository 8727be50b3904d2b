//! The [`View`] trait: one per panel, each owning its pipelines and buffers.

use super::error::RenderError;
use super::frame::Frame;
use super::layout::{Panel, Rect};
use super::overlay::PrepareContext;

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

    /// Records, before the frame's render pass, copies of cached images into `target` (the
    /// renderer calls it only when `target` allows `COPY_DST`); whatever is copied here `draw`
    /// must then skip. Views without cached images keep the default, which does nothing.
    fn copy_cached(&mut self, encoder: &mut wgpu::CommandEncoder, target: &wgpu::Texture) {
        let _ = (encoder, target);
    }

    /// Whether [`View::copy_cached`] has anything to copy this frame.
    fn has_cached(&self) -> bool {
        false
    }

    /// Forgets cached images, so the next `prepare` draws them again (for timing the cost of
    /// a frame whose field changed, and after device loss).
    fn invalidate_cache(&mut self) {}

    /// How many times this view has redrawn its cached images so far.
    fn cache_redraws(&self) -> usize {
        0
    }

    /// Records the draws prepared last into `pass`. The pass's viewport and scissor cover the
    /// whole target when this is called and must be left so.
    fn draw(&self, pass: &mut wgpu::RenderPass<'_>);
}
