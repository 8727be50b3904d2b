//! [`OffscreenTarget`]: a colour texture to render into and a buffer to read it back from.
//!
//! Both are created once and reused for every frame; a frame is
//! `color_attachment` -> draw -> [`OffscreenTarget::encode_readback`] -> submit ->
//! [`OffscreenTarget::read_rgba_into`].

use std::sync::mpsc;

use super::error::RenderError;

/// An sRGB RGBA8 render texture plus a mappable readback buffer of the same image.
pub struct OffscreenTarget {
    texture: wgpu::Texture,
    view: wgpu::TextureView,
    readback: wgpu::Buffer,
    width: u32,
    height: u32,
    /// `width * 4` rounded up to [`wgpu::COPY_BYTES_PER_ROW_ALIGNMENT`] (256).
    padded_bytes_per_row: u32,
}

impl OffscreenTarget {
    /// The texture format. Shaders write linear colour; the hardware encodes sRGB on store.
    pub const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

    /// Creates a `width` x `height` target, checked against the device's texture size limit.
    pub fn new(device: &wgpu::Device, width: u32, height: u32) -> Result<Self, RenderError> {
        Self::with_usage(device, width, height, true)
    }

    /// As [`Self::new`]; `copy_dst` says whether copies into the texture are allowed.
    pub fn with_usage(
        device: &wgpu::Device,
        width: u32,
        height: u32,
        copy_dst: bool,
    ) -> Result<Self, RenderError> {
        if width == 0 || height == 0 {
            return Err(RenderError::EmptyTarget);
        }
        let max = device.limits().max_texture_dimension_2d;
        if width > max || height > max {
            return Err(RenderError::TargetTooLarge { width, height, max });
        }
        let padded_bytes_per_row = padded_row_bytes(width);
        let readback_size = u64::from(padded_bytes_per_row) * u64::from(height);
        if readback_size > device.limits().max_buffer_size {
            return Err(RenderError::TargetTooLarge { width, height, max });
        }

        let scope = device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("offscreen colour"),
            size: wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: Self::FORMAT,
            usage: if copy_dst {
                wgpu::TextureUsages::RENDER_ATTACHMENT
                    | wgpu::TextureUsages::COPY_SRC
                    | wgpu::TextureUsages::COPY_DST
            } else {
                wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC
            },
            view_formats: &[],
        });
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("offscreen readback"),
            size: readback_size,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        if let Some(error) = super::pipeline::scope_error(scope, "an offscreen target") {
            return Err(RenderError::OutOfMemory(format!(
                "a {width}x{height} image and its readback buffer: {error}"
            )));
        }
        Ok(Self {
            texture,
            view,
            readback,
            width,
            height,
            padded_bytes_per_row,
        })
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The texture itself (for copies into it).
    pub fn texture(&self) -> &wgpu::Texture {
        &self.texture
    }

    /// The view to render into.
    pub fn view(&self) -> &wgpu::TextureView {
        &self.view
    }

    /// A colour attachment for this target that clears to `clear` (given in linear RGB) and
    /// stores the result.
    pub fn color_attachment(&self, clear: wgpu::Color) -> wgpu::RenderPassColorAttachment<'_> {
        wgpu::RenderPassColorAttachment {
            view: &self.view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(clear),
                store: wgpu::StoreOp::Store,
            },
        }
    }

    /// Records the copy of the texture into the readback buffer; call after the render pass.
    pub fn encode_readback(&self, encoder: &mut wgpu::CommandEncoder) {
        encoder.copy_texture_to_buffer(
            self.texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &self.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(self.padded_bytes_per_row),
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

    /// Waits for the GPU, then returns the image as tightly packed RGBA8 (sRGB-encoded) rows,
    /// top row first. The commands with [`Self::encode_readback`] must have been submitted.
    pub fn read_rgba(&self, device: &wgpu::Device) -> Result<Vec<u8>, RenderError> {
        let mut out = Vec::new();
        self.read_rgba_into(device, &mut out)?;
        Ok(out)
    }

    /// As [`Self::read_rgba`], into a caller-owned buffer that is resized to `width*height*4`
    /// (no allocation once it has that size).
    pub fn read_rgba_into(
        &self,
        device: &wgpu::Device,
        out: &mut Vec<u8>,
    ) -> Result<(), RenderError> {
        let slice = self.readback.slice(..);
        let (sender, receiver) = mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |result| {
            // The receiver outlives this callback (we block on it below); ignore a closed channel.
            let _ = sender.send(result);
        });
        device.poll(wgpu::PollType::wait_indefinitely())?;
        receiver
            .recv()
            .map_err(|_| RenderError::Map("map callback was never called".into()))?
            .map_err(|e| RenderError::Map(e.to_string()))?;

        let row = self.width as usize * 4;
        out.resize(row * self.height as usize, 0);
        {
            let mapped = slice
                .get_mapped_range()
                .map_err(|e| RenderError::Map(e.to_string()))?;
            let padded = self.padded_bytes_per_row as usize;
            for (dst, src) in out.chunks_exact_mut(row).zip(mapped.chunks_exact(padded)) {
                dst.copy_from_slice(&src[..row]);
            }
        }
        self.readback.unmap();
        Ok(())
    }
}

/// Bytes per row of an RGBA8 image `width` wide, padded as texture-to-buffer copies require.
fn padded_row_bytes(width: u32) -> u32 {
    let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    (width * 4).div_ceil(align) * align
}

#[cfg(test)]
mod tests {
    use super::padded_row_bytes;

    #[test]
    fn rows_are_padded_to_256_bytes() {
        assert_eq!(padded_row_bytes(1), 256);
        assert_eq!(padded_row_bytes(64), 256);
        assert_eq!(padded_row_bytes(65), 512);
        assert_eq!(padded_row_bytes(1920), 7680);
    }
}
