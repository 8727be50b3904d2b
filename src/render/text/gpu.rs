//! The text's GPU side: the pipeline drawing [`GlyphInstance`] quads from the glyph atlas (a
//! texture it owns, into which the glyphs [`Glyphs`] rasterises are written), and the
//! [`TextLayer`], one view's instance buffer of glyphs.

use super::*;
use crate::render::instances::QuadLayer;
use crate::render::pipeline::{self, instance_layout};

/// Vertex attributes of [`GlyphInstance`]: `pos`, `size`, `uv`, `exponent`, then `colour` after
/// the pad word (at byte 32).
pub(super) const GLYPH_ATTRIBUTES: [wgpu::VertexAttribute; 5] = {
    let mut a = wgpu::vertex_attr_array![
        0 => Float32x2, 1 => Float32x2, 2 => Float32x2, 3 => Float32, 4 => Float32x4
    ];
    a[4].offset += 4;
    a
};

/// Uniforms of the text pipeline; matches `Globals` in `text.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
struct Globals {
    size: [f32; 2],
    pad: [f32; 2],
}

/// The text pipeline, the atlas texture and the per-frame uniforms, shared by every layer.
#[derive(Clone, Debug)]
pub struct TextPipeline {
    pipeline: wgpu::RenderPipeline,
    globals: wgpu::Buffer,
    atlas: wgpu::Texture,
    bind_group: wgpu::BindGroup,
}

impl TextPipeline {
    /// A view's own layer of glyphs drawn with this pipeline.
    pub fn layer(&self, device: &wgpu::Device) -> TextLayer {
        QuadLayer::new(device, "glyph instances", &self.pipeline, &self.bind_group)
    }

    /// Compiles `text.wgsl` for targets of `format` and creates the (empty) atlas.
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Result<Self, RenderError> {
        pipeline::validated(device, || Self::make(device, format))
    }

    /// The pipeline, atlas and bindings, made inside [`TextPipeline::new`]'s error scope.
    fn make(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let shader = pipeline::shader(
            device,
            "text.wgsl",
            &[include_str!("../../../shaders/text.wgsl")],
        );
        let atlas = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("glyph atlas"),
            size: wgpu::Extent3d {
                width: ATLAS_SIDE,
                height: ATLAS_SIDE,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::R8Unorm,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        });
        let atlas_view = atlas.create_view(&wgpu::TextureViewDescriptor::default());
        let globals = pipeline::uniform_buffer::<Globals>(device, "text globals");
        let layout = pipeline::uniform_texture_layout::<Globals>(
            device,
            "text bind group layout",
            wgpu::ShaderStages::VERTEX,
        );
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("text bind group"),
            layout: &layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: globals.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(&atlas_view),
                },
            ],
        });
        let pipeline = pipeline::overlay_pipeline(
            device,
            "text pipeline",
            &shader,
            &layout,
            instance_layout::<GlyphInstance>(&GLYPH_ATTRIBUTES),
            format,
        );
        TextPipeline {
            pipeline,
            globals,
            atlas,
            bind_group,
        }
    }

    /// Sets the target size and writes the glyphs rasterised since the last call into the
    /// atlas (only their rectangles).
    pub fn prepare(&self, queue: &wgpu::Queue, glyphs: &mut Glyphs, width: u32, height: u32) {
        let g = Globals {
            size: [width as f32, height as f32],
            pad: [0.0; 2],
        };
        queue.write_buffer(&self.globals, 0, bytemuck::bytes_of(&g));
        for upload in glyphs.pending.drain(..) {
            queue.write_texture(
                wgpu::TexelCopyTextureInfo {
                    texture: &self.atlas,
                    mip_level: 0,
                    origin: wgpu::Origin3d {
                        x: upload.origin[0],
                        y: upload.origin[1],
                        z: 0,
                    },
                    aspect: wgpu::TextureAspect::All,
                },
                &upload.coverage,
                wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(upload.size[0]),
                    rows_per_image: Some(upload.size[1]),
                },
                wgpu::Extent3d {
                    width: upload.size[0],
                    height: upload.size[1],
                    depth_or_array_layers: 1,
                },
            );
        }
    }
}

/// A view's text on the GPU: the shared pipeline and the view's own glyph-quad buffer.
pub type TextLayer = QuadLayer<GlyphInstance>;
