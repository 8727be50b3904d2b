//! Paints egui's output over the views, into the same target and encoder: the window's surface
//! or an offscreen texture alike.

use crate::render::GpuContext;

/// egui's wgpu renderer and the textures it owns.
pub struct EguiLayer {
    renderer: egui_wgpu::Renderer,
    format: wgpu::TextureFormat,
    cache: Option<RegionCache>,
}

/// The controls drawn once into a texture of their own, copied into the frame while they do not
/// change: a copy shades no pixels, which matters on a CPU rasteriser, where drawing egui's many
/// small triangles costs more than all the views together.
struct RegionCache {
    texture: wgpu::Texture,
    view: wgpu::TextureView,
    size: [u32; 2],
    key: u64,
}

/// What a painted region shows: its meshes, clip rectangles, textures and background.
fn region_key(
    primitives: &[egui::ClippedPrimitive],
    size: [u32; 2],
    background: wgpu::Color,
) -> u64 {
    // FNV-1a over the bytes that determine the pixels.
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |bytes: &[u8]| {
        for b in bytes {
            h ^= u64::from(*b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    };
    eat(bytemuck::cast_slice(&size));
    eat(bytemuck::cast_slice(&[
        background.r,
        background.g,
        background.b,
        background.a,
    ]));
    for p in primitives {
        let c = p.clip_rect;
        eat(bytemuck::cast_slice(&[c.min.x, c.min.y, c.max.x, c.max.y]));
        if let egui::epaint::Primitive::Mesh(mesh) = &p.primitive {
            eat(format!("{:?}", mesh.texture_id).as_bytes());
            eat(bytemuck::cast_slice(&mesh.indices));
            eat(bytemuck::cast_slice(&mesh.vertices));
        } else {
            eat(b"callback");
        }
    }
    h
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
        }
    }

    /// Uploads the textures egui created or changed this frame. Must run for every egui frame,
    /// drawn or not (a skipped frame must not lose the font atlas).
    pub fn update_textures(&mut self, gpu: &GpuContext, delta: &egui::TexturesDelta) {
        for (id, deltas) in &delta.set {
            for d in deltas {
                self.renderer
                    .update_texture(&gpu.device, &gpu.queue, *id, d);
            }
        }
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
        let inside = primitives.iter().all(|p| match &p.primitive {
            egui::epaint::Primitive::Mesh(mesh) => mesh
                .vertices
                .iter()
                .all(|v| area.expand(0.5).contains(v.pos)),
            _ => false,
        });
        if !(copyable && inside) {
            self.draw(gpu, encoder, view, size, ppp, &primitives, None);
            return;
        }
        let key = region_key(&primitives, [w, h], background);
        let stale = self
            .cache
            .as_ref()
            .is_none_or(|c| c.size != [w, h] || c.key != key);
        if stale {
            if self.cache.as_ref().is_none_or(|c| c.size != [w, h]) {
                let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
                    label: Some("controls cache"),
                    size: wgpu::Extent3d {
                        width: w,
                        height: h,
                        depth_or_array_layers: 1,
                    },
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format: self.format,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                    view_formats: &[],
                });
                let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
                self.cache = Some(RegionCache {
                    texture,
                    view,
                    size: [w, h],
                    key,
                });
            }
            let offset = -area.min.to_vec2();
            for p in &mut primitives {
                p.clip_rect = p.clip_rect.translate(offset);
                if let egui::epaint::Primitive::Mesh(mesh) = &mut p.primitive {
                    mesh.translate(offset);
                }
            }
            if let Some(cache) = &mut self.cache {
                cache.key = key;
                let cache_view = cache.view.clone();
                self.draw(
                    gpu,
                    encoder,
                    &cache_view,
                    [w, h],
                    ppp,
                    &primitives,
                    Some(background),
                );
            }
        }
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
