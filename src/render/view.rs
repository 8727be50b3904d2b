//! The [`View`] trait: one per panel, each owning its pipelines and buffers; and
//! [`PanelView`], the view every 2D panel is: its own [`Content`] over [`Layers`] (per-pixel
//! fields and an overlay) that the wrapper prepares, caches and draws the same way for all.
//!
//! # Adding a view
//!
//! 1. Write `shaders/NAME.wgsl` if the view needs a per-pixel field (the robot and the time
//!    plots need none: shapes and text do it all). Its source follows `shaders/prelude.wgsl`
//!    and `shaders/grid.wgsl` (see [`FieldLayer`]): it declares `var<uniform> u` with a
//!    `grid: Grid` member and an `fs_main`; the vertex stage is the prelude's.
//! 2. Write `src/render/NAME.rs` with a struct of what the view keeps between frames (often
//!    nothing), a `pub fn new(s: &Setup) -> Result<PanelView<Self>, RenderError>` that makes
//!    its fields with [`FieldLayer::new`] and wraps it with [`PanelView::new`] (or, for one
//!    field of its own, [`PanelView::with_field`]), and `impl Content` for it:
//!    - `PANEL` is its [`Panel`];
//!    - `prepare()` reads the [`Frame`] only. Use [`axes::plot_area`](super::axes::plot_area)
//!      for the plot rectangle inside `viewport` ([`field_plot`] and [`shown_part`] where the
//!      field can be drawn bare) and expose the view's [`axes::Mapping`] as a
//!      `pub fn mapping(frame, viewport, ppp)` that `prepare` and the app's picking both use.
//!      The overlay comes begun, with the panel's border and title drawn (unless the frame is
//!      bare); draw the axes with [`axes::draw_axes`] on `&mut layers.overlay.painter(cx)`,
//!      write each field's uniforms with `layers.fields[k].prepare(cx, rect, &uniforms)`, add
//!      shapes (`overlay.shapes`, pixel positions, sizes times `cx.ppp`) and text
//!      (`overlay.text`, with `cx.glyphs`); the wrapper uploads them. Colours come from
//!      `cx.palette` (solution `i` is always `palette.solutions[i]`). Create nothing per frame.
//!
//!    A 3D view (the phi cylinder) implements [`View`] itself instead: its `draw` sets its own
//!    viewport and uses a depth texture it owns, made at the panel's size when that changes
//!    (see [`restrict_to`](super::overlay::restrict_to) / `unrestrict`).
//! 3. Add `pub mod NAME;` to `src/render/mod.rs` and push `Box::new(NAME::NameView::new(&s)?)`
//!    onto `views` in [`Renderer::new`](super::Renderer::new). A new panel also needs its
//!    variant in [`Panel`] and a place in [`Layout`](super::layout::Layout) (see
//!    `docs/ARCHITECTURE.md`, "Recipes").
//! 4. Add snapshot tests in `tests/it/render_snapshots.rs` (both designs; `UPDATE_SNAPSHOTS=1`
//!    writes them; look at them) and a pixel-property test in `tests/it/render_properties.rs`.
//!
//! [`axes::draw_axes`]: super::axes::draw_axes
//! [`axes::Mapping`]: super::axes::Mapping

use super::axes::{self, Axis, Mapping, TickFormat};
use super::background::PixelRect;
use super::error::RenderError;
use super::field_cache::FieldCache;
use super::field_layer::{FieldLayer, GridFieldUniforms};
use super::frame::{Anchor, Frame, Range2, ViewRange};
use super::layout::{Panel, Rect};
use super::overlay::{Overlay, Painter, Pipelines, PrepareContext};
use super::text::Span;

/// What making a view needs: the device, the format of the targets it will draw into and the
/// pipelines every view shares.
#[derive(Clone, Copy, Debug)]
pub struct Setup<'a> {
    /// The device everything is made on.
    pub device: &'a wgpu::Device,
    /// The colour format of the targets.
    pub format: wgpu::TextureFormat,
    /// The shared shape, text and copy pipelines.
    pub pipelines: &'a Pipelines,
}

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

    /// Adds to `regions` the rectangles of a `width` x `height` target that
    /// [`View::copy_cached`] fills this frame (the frame's background need not go there).
    fn copy_regions(&self, width: u32, height: u32, regions: &mut Vec<PixelRect>) {
        regions.extend(
            self.caches()
                .iter()
                .filter_map(|c| c.copy_region(width, height)),
        );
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

    /// Makes ready whatever drawing drafts of this view's fields needs (their pipelines;
    /// see [`super::Renderer::set_drafts`]); a view that draws none has nothing to do.
    fn enable_drafts(&mut self, _device: &wgpu::Device) -> Result<(), RenderError> {
        Ok(())
    }

    /// When the first of this view's drafts is due to be drawn in full
    /// ([`FieldCache::draft_settles_at`]), if it holds any.
    fn draft_settles_at(&self) -> Option<f64> {
        self.caches()
            .iter()
            .filter_map(|c| c.draft_settles_at())
            .min_by(f64::total_cmp)
    }

    /// Records the draws prepared last into `pass`. The pass's viewport and scissor cover the
    /// whole target when this is called and must be left so.
    fn draw(&self, pass: &mut wgpu::RenderPass<'_>);
}

/// What a 2D view draws with, owned for it by [`PanelView`]: its per-pixel fields (drawn first,
/// in order, each cached) and its overlay of shapes and text (drawn over them).
#[derive(Debug)]
pub struct Layers {
    /// The fields, in the order the view made them.
    pub fields: Vec<FieldLayer>,
    /// This frame's shapes and text.
    pub overlay: Overlay,
}

/// What one 2D view draws of its own; [`PanelView`] does the rest (see the module docs).
pub trait Content {
    /// The panel this view draws.
    const PANEL: Panel;

    /// Prepares this frame into `layers` for the panel rectangle `viewport` (target pixels):
    /// writes each field's uniforms and adds shapes and text. The overlay is begun and holds
    /// the panel's border and title already, unless the frame is bare; the caller uploads it.
    fn prepare(
        &mut self,
        cx: &mut PrepareContext<'_>,
        layers: &mut Layers,
        frame: &Frame,
        viewport: Rect,
    ) -> Result<(), RenderError>;
}

/// A 2D panel's view: its [`Content`] over its [`Layers`].
#[derive(Debug)]
pub struct PanelView<C> {
    content: C,
    layers: Layers,
}

impl<C: Content> PanelView<C> {
    /// `content` over `fields` and an overlay with its own instance buffers.
    pub fn new(s: &Setup<'_>, content: C, fields: Vec<FieldLayer>) -> Self {
        PanelView {
            content,
            layers: Layers {
                fields,
                overlay: Overlay::new(s.device, s.pipelines),
            },
        }
    }

    /// `content` over one per-pixel field of its own, the shader `body` (see [`FieldLayer`])
    /// with the uniform block `U`, allowed to draw drafts: the joint, task and design-map
    /// views.
    pub fn with_field<U: GridFieldUniforms>(
        s: &Setup<'_>,
        content: C,
        label: &'static str,
        body: &str,
    ) -> Result<Self, RenderError> {
        let field = FieldLayer::new::<U>(s, label, body)?.draftable();
        Ok(PanelView::new(s, content, vec![field]))
    }
}

/// The plot of a view whose field can be drawn bare ([`Frame::bare`]): for a bare field the
/// whole panel `viewport`, snapped to whole pixels; otherwise `plot()`.
pub fn field_plot(frame: &Frame, viewport: Rect, plot: impl FnOnce() -> Rect) -> Rect {
    if frame.bare.is_some() {
        viewport.snapped()
    } else {
        plot()
    }
}

/// The part of `shown` that the plot `plot` of such a view shows: for a bare field exactly
/// `shown.range`, pixel for pixel; otherwise `shown` fitted to the plot at `anchor`
/// ([`ViewRange::shown`]).
pub fn shown_part(frame: &Frame, shown: ViewRange, plot: Rect, anchor: Anchor) -> Range2 {
    match frame.bare {
        Some(_) => shown.range,
        None => shown.shown(plot.w, plot.h, anchor),
    }
}

/// Draws the axes of `map` ([`axes::draw_axes`]) with plain titles: `x` and `y` are each an
/// axis' title and how its ticks are written.
pub fn draw_plain_axes(
    painter: &mut Painter<'_>,
    map: &Mapping,
    (x_title, x_format): (&str, TickFormat),
    (y_title, y_format): (&str, TickFormat),
) {
    let (x, y) = ([Span::normal(x_title)], [Span::normal(y_title)]);
    let x = Axis {
        title: &x,
        format: x_format,
    };
    let y = Axis {
        title: &y,
        format: y_format,
    };
    axes::draw_axes(painter, map, x, y);
}

impl<C: Content> View for PanelView<C> {
    fn panel(&self) -> Panel {
        C::PANEL
    }

    fn overlay(&self) -> Option<&Overlay> {
        Some(&self.layers.overlay)
    }

    fn prepare(
        &mut self,
        cx: &mut PrepareContext<'_>,
        frame: &Frame,
        viewport: Rect,
    ) -> Result<(), RenderError> {
        let o = &mut self.layers.overlay;
        o.begin(viewport, cx.ppp);
        // A bare frame is a field alone, pixel for pixel: no border, no title.
        if frame.bare.is_none() {
            axes::draw_panel_frame(&mut o.painter(cx), viewport, C::PANEL.title());
        }
        self.content
            .prepare(cx, &mut self.layers, frame, viewport)?;
        self.layers.overlay.place_labels(cx);
        self.layers.overlay.upload(cx);
        Ok(())
    }

    fn caches(&self) -> Vec<&FieldCache> {
        self.layers.fields.iter().map(FieldLayer::cache).collect()
    }

    fn enable_drafts(&mut self, device: &wgpu::Device) -> Result<(), RenderError> {
        for field in &mut self.layers.fields {
            field.enable_drafts(device)?;
        }
        Ok(())
    }

    fn caches_mut(&mut self) -> Vec<&mut FieldCache> {
        self.layers
            .fields
            .iter_mut()
            .map(FieldLayer::cache_mut)
            .collect()
    }

    fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        for field in &self.layers.fields {
            field.draw(pass);
        }
        self.layers.overlay.draw(pass);
    }
}
