//! Paints egui's output over the views, into the same target and encoder: the window's surface
//! or an offscreen texture alike.

use crate::render::GpuContext;

/// egui's wgpu renderer and the textures it owns.
pub struct EguiLayer {
    renderer: egui_wgpu::Renderer,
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
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: size,
            pixels_per_point: ppp,
        };
        let primitives = ctx.tessellate(output.shapes, ppp);
        let extra =
            self.renderer
                .update_buffers(&gpu.device, &gpu.queue, encoder, &primitives, &screen);
        if !extra.is_empty() {
            gpu.queue.submit(extra);
        }
        {
            let pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("egui"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Load,
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            self.renderer
                .render(&mut pass.forget_lifetime(), &primitives, &screen);
        }
    }
}
