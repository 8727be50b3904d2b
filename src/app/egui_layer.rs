//! Paints egui's output over the views, into the same target and encoder: the window's surface
//! or an offscreen texture alike.

use super::egui_damage::{self, Damage};
use crate::render::GpuContext;

/// egui's wgpu renderer and the textures it owns.
pub struct EguiLayer {
    renderer: egui_wgpu::Renderer,
    format: wgpu::TextureFormat,
    cache: Option<RegionCache>,
    /// egui changed a texture since the cache was last drawn: its pixels may differ where its
    /// meshes do not, so the cache is redrawn whole.
    textures_changed: bool,
}

/// The controls drawn once into a texture of their own, copied into the frame while they do not
/// change: a copy shades no pixels, which matters on a CPU rasteriser, where drawing egui's many
/// small triangles costs more than all the views together. When they do change, only the
/// rectangles where the new tessellation differs from the last one are redrawn
/// ([`egui_damage`]): a number that changes every frame repaints its own few pixels.
struct RegionCache {
    texture: wgpu::Texture,
    view: wgpu::TextureView,
    /// The region filled with `background` alone, copied over a rectangle before it is redrawn.
    blank: wgpu::Texture,
    size: [u32; 2],
    background: wgpu::Color,
    pixels_per_point: f32,
    /// What `texture` shows, in the region's own coordinates.
    primitives: Vec<egui::ClippedPrimitive>,
}

impl EguiLayer {
    /// A painter for targets of `format`.
    pub fn new(gpu: &GpuContext, format: wgpu::TextureFormat) -> Self {
        EguiLayer {
            renderer: egui_wgpu::Renderer::new(
                &gpu.device,
                format,
                egui_wgpu::RendererOptions::default(),
            ),
            format,
            cache: None,
            textures_changed: false,
        }
    }

    /// Uploads the textures egui created or changed this frame. Must run for every egui frame,
    /// drawn or not (a skipped frame must not lose the font atlas).
    pub fn update_textures(&mut self, gpu: &GpuContext, delta: &egui::TexturesDelta) {
        // A delta placed at a position adds to a texture (new glyphs in the font atlas) and
        // leaves what meshes already sample alone; one without replaces the whole texture.
        self.textures_changed |= delta
            .set
            .iter()
            .any(|(_, deltas)| deltas.iter().any(|d| d.pos.is_none()));
        for (id, deltas) in &delta.set {
            for d in deltas {
                self.renderer
                    .update_texture(&gpu.device, &gpu.queue, *id, d);
            }
        }
    }

    /// Drops the cached image of the controls, so that the next frame draws them whole (to
    /// compare the piecewise updates with, and to let go of its memory).
    pub fn forget_cache(&mut self) {
        self.cache = None;
    }

    /// Frees the textures egui no longer needs (after the frame that last used them).
    pub fn free_textures(&mut self, delta: &egui::TexturesDelta) {
        for id in &delta.free {
            self.renderer.free_texture(id);
        }
    }

    /// Tessellates `output` and records it into `encoder` over `view` (which already holds the
    /// views; it is loaded, not cleared). `size` is the target in pixels. Textures must have
    /// been updated with [`EguiLayer::update_textures`].
    pub fn paint(
        &mut self,
        gpu: &GpuContext,
        ctx: &egui::Context,
        encoder: &mut wgpu::CommandEncoder,
        view: &wgpu::TextureView,
        size: [u32; 2],
        output: egui::FullOutput,
    ) {
        let ppp = output.pixels_per_point;
        let primitives = ctx.tessellate(output.shapes, ppp);
        self.draw(gpu, encoder, view, size, ppp, &primitives, None);
    }

    /// Records `primitives` into `view` (`size` pixels), loading what is there or clearing it to
    /// `clear`.
    #[allow(clippy::too_many_arguments)]
    fn draw(
        &mut self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        view: &wgpu::TextureView,
        size: [u32; 2],
        ppp: f32,
        primitives: &[egui::ClippedPrimitive],
        clear: Option<wgpu::Color>,
    ) {
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: size,
            pixels_per_point: ppp,
        };
        let extra =
            self.renderer
                .update_buffers(&gpu.device, &gpu.queue, encoder, primitives, &screen);
        if !extra.is_empty() {
            gpu.queue.submit(extra);
        }
        let load = match clear {
            Some(c) => wgpu::LoadOp::Clear(c),
            None => wgpu::LoadOp::Load,
        };
        let pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("egui"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load,
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        self.renderer
            .render(&mut pass.forget_lifetime(), primitives, &screen);
    }

    /// Brings `cache` up to date with `primitives` (the region's own coordinates) where it
    /// differs from them: inside `rects`, each refilled with the background and then drawn
    /// with everything that reaches into it, clipped to it, in the original order.
    fn redraw_rects(
        &mut self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        cache: &RegionCache,
        rects: &[egui_damage::PixelRect],
        primitives: &[egui::ClippedPrimitive],
        ppp: f32,
    ) {
        let mut clipped = Vec::new();
        for r in rects {
            crate::render::copy_same_rect(
                encoder,
                &cache.blank,
                &cache.texture,
                [r.x0, r.y0, r.width(), r.height()],
            );
            let clip = r.to_points(ppp);
            clipped.extend(primitives.iter().filter_map(|p| {
                let inside = p.clip_rect.intersect(clip);
                inside.is_positive().then(|| egui::ClippedPrimitive {
                    clip_rect: inside,
                    primitive: p.primitive.clone(),
                })
            }));
        }
        self.draw(gpu, encoder, &cache.view, cache.size, ppp, &clipped, None);
    }

    /// A cache of `size` pixels for a region on `background`, its blank copy cleared in
    /// `encoder`.
    fn new_cache(
        &self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        [w, h]: [u32; 2],
        background: wgpu::Color,
        pixels_per_point: f32,
    ) -> RegionCache {
        let texture = |label| {
            gpu.device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size: wgpu::Extent3d {
                    width: w,
                    height: h,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: self.format,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                    | wgpu::TextureUsages::COPY_SRC
                    | wgpu::TextureUsages::COPY_DST,
                view_formats: &[],
            })
        };
        let (cache, blank) = (texture("controls cache"), texture("controls background"));
        let blank_view = blank.create_view(&wgpu::TextureViewDescriptor::default());
        drop(crate::render::begin_clear_pass(
            encoder,
            &blank_view,
            background,
        ));
        RegionCache {
            view: cache.create_view(&wgpu::TextureViewDescriptor::default()),
            texture: cache,
            blank,
            size: [w, h],
            background,
            pixels_per_point,
            primitives: Vec::new(),
        }
    }

    /// Paints `output`: when everything egui draws lies inside `region` (target pixels; the
    /// controls panel, showing `background` underneath) and `target` accepts copies, from a
    /// cached image of the region that is redrawn only when its content changes; otherwise
    /// directly, as [`EguiLayer::paint`].
    #[allow(clippy::too_many_arguments)]
    pub fn paint_region(
        &mut self,
        gpu: &GpuContext,
        ctx: &egui::Context,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::Texture,
        view: &wgpu::TextureView,
        output: egui::FullOutput,
        region: crate::render::Rect,
        background: wgpu::Color,
    ) {
        let size = [target.width(), target.height()];
        let ppp = output.pixels_per_point;
        // A few pixels of margin take in the frame's outline and anti-aliasing fringe; the
        // layout leaves a gap of background between panels, so nothing else is there.
        let margin = 4.0;
        let r = crate::render::Rect::new(
            (region.x - margin).max(0.0),
            (region.y - margin).max(0.0),
            (region.w + 2.0 * margin).min(size[0] as f32),
            (region.h + 2.0 * margin).min(size[1] as f32),
        )
        .snapped();
        let (x0, y0, w, h) = (r.x as u32, r.y as u32, r.w as u32, r.h as u32);
        let copyable = target.usage().contains(wgpu::TextureUsages::COPY_DST)
            && w > 0
            && h > 0
            && x0 + w <= size[0]
            && y0 + h <= size[1];
        let area = egui::Rect::from_min_size(
            egui::pos2(x0 as f32 / ppp, y0 as f32 / ppp),
            egui::vec2(w as f32 / ppp, h as f32 / ppp),
        );
        let mut primitives = ctx.tessellate(output.shapes, ppp);
        // What a mesh draws lies inside its clip rectangle (a scroll area's content reaches
        // beyond it) and inside its vertices' bounding box.
        let inside = primitives.iter().all(|p| match &p.primitive {
            egui::epaint::Primitive::Mesh(mesh) => {
                let drawn = mesh.calc_bounds().intersect(p.clip_rect);
                !drawn.is_positive() || area.expand(0.5).contains_rect(drawn)
            }
            _ => false,
        });
        if !(copyable && inside) {
            self.draw(gpu, encoder, view, size, ppp, &primitives, None);
            return;
        }
        let offset = -area.min.to_vec2();
        for p in &mut primitives {
            p.clip_rect = p.clip_rect.translate(offset);
            if let egui::epaint::Primitive::Mesh(mesh) = &mut p.primitive {
                mesh.translate(offset);
            }
        }
        let reusable = self.cache.as_ref().filter(|c| {
            c.size == [w, h] && c.background == background && c.pixels_per_point == ppp
        });
        let reuse = reusable.is_some();
        let damage = match reusable {
            Some(c) if !self.textures_changed => {
                egui_damage::damage(&c.primitives, &primitives, ppp, [w, h])
            }
            _ => Damage::All,
        };
        self.textures_changed = false;
        if !reuse {
            self.cache = Some(self.new_cache(gpu, encoder, [w, h], background, ppp));
        }
        let Some(cache) = self.cache.take() else {
            return;
        };
        match &damage {
            Damage::None => {}
            Damage::All => self.draw(
                gpu,
                encoder,
                &cache.view,
                [w, h],
                ppp,
                &primitives,
                Some(background),
            ),
            Damage::Rects(rects) => {
                self.redraw_rects(gpu, encoder, &cache, rects, &primitives, ppp)
            }
        }
        self.cache = Some(RegionCache {
            primitives,
            ..cache
        });
        if let Some(cache) = &self.cache {
            encoder.copy_texture_to_texture(
                cache.texture.as_image_copy(),
                wgpu::TexelCopyTextureInfo {
                    texture: target,
                    mip_level: 0,
                    origin: wgpu::Origin3d { x: x0, y: y0, z: 0 },
                    aspect: wgpu::TextureAspect::All,
                },
                wgpu::Extent3d {
                    width: w,
                    height: h,
                    depth_or_array_layers: 1,
                },
            );
        }
    }
}
