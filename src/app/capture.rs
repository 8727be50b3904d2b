//! Reading back what the window shows: a copy of the frame's texture into a buffer, mapped and
//! turned into tightly packed RGBA8 (for recording the screen).

use crate::render::GpuContext;

/// A readback buffer for textures of one size and format.
pub struct FrameCapture {
    buffer: wgpu::Buffer,
    width: u32,
    height: u32,
    padded_row: u32,
    format: wgpu::TextureFormat,
}

impl FrameCapture {
    /// Whether frames of `format` can be captured (8-bit RGBA or BGRA).
    pub fn supports(format: wgpu::TextureFormat) -> bool {
        use wgpu::TextureFormat as F;
        matches!(
            format,
            F::Rgba8Unorm | F::Rgba8UnormSrgb | F::Bgra8Unorm | F::Bgra8UnormSrgb
        )
    }

    /// A readback buffer for `width` x `height` textures of `format`.
    pub fn new(gpu: &GpuContext, width: u32, height: u32, format: wgpu::TextureFormat) -> Self {
        let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let padded_row = (width * 4).div_ceil(align) * align;
        let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("window capture"),
            size: padded_row as u64 * height as u64,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        FrameCapture {
            buffer,
            width,
            height,
            padded_row,
            format,
        }
    }

    /// Whether this buffer fits textures of this size.
    pub fn fits(&self, width: u32, height: u32) -> bool {
        (self.width, self.height) == (width, height)
    }

    /// Records the copy of `texture` into the buffer; submit `encoder`, then call
    /// [`FrameCapture::read`].
    pub fn copy(&self, encoder: &mut wgpu::CommandEncoder, texture: &wgpu::Texture) {
        encoder.copy_texture_to_buffer(
            texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &self.buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(self.padded_row),
                    rows_per_image: Some(self.height),
                },
            },
            wgpu::Extent3d {
                width: self.width,
                height: self.height,
                depth_or_array_layers: 1,
            },
        );
    }

    /// Waits for the copy and returns the pixels as RGBA8 rows without padding.
    pub fn read(&self, gpu: &GpuContext) -> Option<Vec<u8>> {
        let slice = self.buffer.slice(..);
        let (sender, receiver) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = sender.send(r);
        });
        let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
        receiver.recv().ok()?.ok()?;
        let mut out = Vec::with_capacity((self.width * self.height * 4) as usize);
        {
            let data = slice.get_mapped_range().ok()?;
            for row in data.chunks_exact(self.padded_row as usize) {
                out.extend_from_slice(&row[..(self.width * 4) as usize]);
            }
        }
        self.buffer.unmap();
        if matches!(
            self.format,
            wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb
        ) {
            for p in out.chunks_exact_mut(4) {
                p.swap(0, 2);
            }
        }
        // The window may be composited with alpha; a recording is opaque.
        for p in out.chunks_exact_mut(4) {
            p[3] = 255;
        }
        Some(out)
    }
}
