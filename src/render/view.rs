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

    /// Records the draws prepared last into `pass`. The pass's viewport and scissor cover the
    /// whole target when this is called and must be left so.
    fn draw(&self, pass: &mut wgpu::RenderPass<'_>);
}
