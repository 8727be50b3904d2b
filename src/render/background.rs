//! [`Background`]: the frame's background colour as a texture of the target's size, copied
//! into the target at the start of each frame instead of clearing it.
//!
//! On a CPU rasteriser (lavapipe) a clear is a fill of every tile, row by row: at 1920x1080
//! about 3 ms, most of what a clear-only frame costs. A texture-to-texture copy of an image
//! filled once is a plain memory copy, and submitted before the frame is prepared it runs on
//! the driver's queue thread while the CPU builds the frame. On a GPU both cost microseconds.
//! The pixels are the clear's: the image was filled by a clear to the same colour, in the same
//! format.

/// A texture filled with one colour, remade when the size, format or colour changes.
#[derive(Debug, Default)]
pub struct Background {
    image: Option<(wgpu::Texture, wgpu::Color)>,
}

impl Background {
    /// No image yet.
    pub fn new() -> Self {
        Background::default()
    }

    /// Submits a copy of `colour` over the whole of `target` (which must allow `COPY_DST`), at
    /// once: queued work runs in submission order, so it lands before anything submitted
    /// after it.
    pub fn fill(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        target: &wgpu::Texture,
        colour: wgpu::Color,
    ) {
        let size = target.size();
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("background"),
        });
        let fits = self.image.as_ref().is_some_and(|(image, c)| {
            image.size() == size && image.format() == target.format() && *c == colour
        });
        if !fits {
            let image = device.create_texture(&wgpu::TextureDescriptor {
                label: Some("background"),
                size,
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: target.format(),
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                view_formats: &[],
            });
            let view = image.create_view(&wgpu::TextureViewDescriptor::default());
            drop(super::begin_clear_pass(&mut encoder, &view, colour));
            self.image = Some((image, colour));
        }
        if let Some((image, _)) = &self.image {
            encoder.copy_texture_to_texture(image.as_image_copy(), target.as_image_copy(), size);
        }
        queue.submit([encoder.finish()]);
    }
}
