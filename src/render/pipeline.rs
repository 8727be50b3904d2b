//! Making shaders, bindings and render pipelines, in one place: [`validated`] runs the making
//! inside a wgpu validation error scope (so a bad shader or pipeline is a
//! [`RenderError::Validation`], not wgpu's panic), [`shader`] composes a WGSL module (the
//! per-pixel shaders with `shaders/prelude.wgsl` in front, see [`FULLSCREEN_PRELUDE`]), and
//! [`render_pipeline`] builds every pipeline of the renderer from a [`PipelineSpec`]: the
//! overlays' ([`overlay_pipeline`]), the fields' and the copy's ([`fullscreen_pipeline`]) and
//! the phi cylinder's.

use super::error::RenderError;

/// WGSL put in front of every shader drawn on the full-viewport triangle (the fields, the plot
/// grounds, the cache copy): its vertex stage `vs_fullscreen` and the coverage helpers.
pub const FULLSCREEN_PRELUDE: &str = include_str!("../../shaders/prelude.wgsl");

/// Runs `make` (which creates shaders, layouts and pipelines on `device`) inside a validation
/// error scope; the first validation error comes back as [`RenderError::Validation`].
pub fn validated<T>(device: &wgpu::Device, make: impl FnOnce() -> T) -> Result<T, RenderError> {
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let made = make();
    if let Some(error) = scope_error(scope, "a shader or pipeline") {
        return Err(RenderError::Validation(error.to_string()));
    }
    Ok(made)
}

/// The first error `scope` caught. Natively this waits for the GPU's answer; in a browser,
/// where nothing may wait, it is `None` and an error that arrives later goes to the console,
/// saying it was about `what`.
pub fn scope_error(scope: wgpu::ErrorScopeGuard, what: &'static str) -> Option<wgpu::Error> {
    let late = move |error: Option<wgpu::Error>| {
        if let Some(error) = error {
            crate::platform::log(&format!("{what} failed: {error}"));
        }
    };
    crate::platform::now_or_later(scope.pop(), late).flatten()
}

/// A WGSL module from `parts`, joined in order (a prelude, then the shader's own source).
pub fn shader(device: &wgpu::Device, label: &'static str, parts: &[&str]) -> wgpu::ShaderModule {
    device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(label),
        source: wgpu::ShaderSource::Wgsl(parts.concat().into()),
    })
}

/// A uniform buffer holding one `T`, a bind group layout with it at binding 0 visible to
/// `stages`, and the bind group.
pub fn uniform_binding<T: bytemuck::Pod>(
    device: &wgpu::Device,
    label: &'static str,
    stages: wgpu::ShaderStages,
) -> (wgpu::Buffer, wgpu::BindGroupLayout, wgpu::BindGroup) {
    let size = std::mem::size_of::<T>() as u64;
    let buffer = uniform_buffer::<T>(device, label);
    let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some(label),
        entries: &[uniform_entry(0, stages, size)],
    });
    let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some(label),
        layout: &layout,
        entries: &[wgpu::BindGroupEntry {
            binding: 0,
            resource: buffer.as_entire_binding(),
        }],
    });
    (buffer, layout, bind_group)
}

/// A uniform buffer the size of one `T`, written with `queue.write_buffer`.
pub fn uniform_buffer<T: bytemuck::Pod>(
    device: &wgpu::Device,
    label: &'static str,
) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: std::mem::size_of::<T>() as u64,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// The vertex buffer layout of instances of `T`, one `T` per instance, read as `attributes`.
pub fn instance_layout<T: bytemuck::Pod>(
    attributes: &[wgpu::VertexAttribute],
) -> wgpu::VertexBufferLayout<'_> {
    wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<T>() as u64,
        step_mode: wgpu::VertexStepMode::Instance,
        attributes,
    }
}

/// A bind group layout entry for a uniform buffer of `size` bytes.
pub fn uniform_entry(
    binding: u32,
    visibility: wgpu::ShaderStages,
    size: u64,
) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: wgpu::BufferSize::new(size),
        },
        count: None,
    }
}

/// A bind group layout with a uniform `T` at binding 0, visible to `stages`, and a 2D float
/// texture read texel by texel (`textureLoad`, no sampler) at binding 1, visible to the
/// fragment stage: what the glyph atlas and the cache copy bind.
pub fn uniform_texture_layout<T: bytemuck::Pod>(
    device: &wgpu::Device,
    label: &'static str,
    stages: wgpu::ShaderStages,
) -> wgpu::BindGroupLayout {
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some(label),
        entries: &[
            uniform_entry(0, stages, std::mem::size_of::<T>() as u64),
            wgpu::BindGroupLayoutEntry {
                binding: 1,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: false },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                count: None,
            },
        ],
    })
}

/// A pipeline layout with the one bind group layout `layout` at group 0.
pub fn pipeline_layout(
    device: &wgpu::Device,
    label: &'static str,
    layout: &wgpu::BindGroupLayout,
) -> wgpu::PipelineLayout {
    device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(label),
        bind_group_layouts: &[Some(layout)],
        immediate_size: 0,
    })
}

/// What differs between the renderer's pipelines; everything else (one colour target of
/// `format`, no multisampling) they share.
pub struct PipelineSpec<'a> {
    /// The pipeline's label.
    pub label: &'static str,
    /// The module holding both entry points.
    pub shader: &'a wgpu::ShaderModule,
    /// The pipeline layout.
    pub layout: &'a wgpu::PipelineLayout,
    /// The vertex and the fragment entry point.
    pub entries: [&'a str; 2],
    /// The vertex buffer, if any (instances, stepped per instance).
    pub instances: Option<wgpu::VertexBufferLayout<'a>>,
    /// Triangle list (the full-viewport triangle) or strip (a quad per instance).
    pub topology: wgpu::PrimitiveTopology,
    /// Which faces are culled, if any.
    pub cull: Option<wgpu::Face>,
    /// Depth testing and writing, if the pass has a depth attachment.
    pub depth: Option<wgpu::DepthStencilState>,
    /// How fragments blend into the target (`None`: they replace it).
    pub blend: Option<wgpu::BlendState>,
    /// The colour target's format.
    pub format: wgpu::TextureFormat,
    /// Values of the shader's pipeline-overridable constants (`override` in WGSL), by name.
    pub constants: &'a [(&'a str, f64)],
}

impl<'a> PipelineSpec<'a> {
    /// A triangle list without vertex buffers, culling, depth or blending (the full-viewport
    /// triangle); the other cases change what differs (`PipelineSpec { .., ..base }`).
    pub fn new(
        label: &'static str,
        shader: &'a wgpu::ShaderModule,
        layout: &'a wgpu::PipelineLayout,
        entries: [&'a str; 2],
        format: wgpu::TextureFormat,
    ) -> Self {
        PipelineSpec {
            label,
            shader,
            layout,
            entries,
            instances: None,
            topology: wgpu::PrimitiveTopology::TriangleList,
            cull: None,
            depth: None,
            blend: None,
            format,
            constants: &[],
        }
    }
}

/// The render pipeline `spec` describes.
pub fn render_pipeline(device: &wgpu::Device, spec: PipelineSpec<'_>) -> wgpu::RenderPipeline {
    let buffers = [spec.instances];
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(spec.label),
        layout: Some(spec.layout),
        vertex: wgpu::VertexState {
            module: spec.shader,
            entry_point: Some(spec.entries[0]),
            compilation_options: wgpu::PipelineCompilationOptions {
                constants: spec.constants,
                ..Default::default()
            },
            buffers: if buffers[0].is_some() { &buffers } else { &[] },
        },
        primitive: wgpu::PrimitiveState {
            topology: spec.topology,
            cull_mode: spec.cull,
            ..wgpu::PrimitiveState::default()
        },
        depth_stencil: spec.depth,
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: spec.shader,
            entry_point: Some(spec.entries[1]),
            compilation_options: wgpu::PipelineCompilationOptions {
                constants: spec.constants,
                ..Default::default()
            },
            targets: &[Some(wgpu::ColorTargetState {
                format: spec.format,
                blend: spec.blend,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// A pipeline drawing instanced triangle-strip quads (4 vertices per instance) with
/// premultiplied alpha blending; entry points `vs_main` and `fs_main`.
pub fn overlay_pipeline(
    device: &wgpu::Device,
    label: &'static str,
    shader: &wgpu::ShaderModule,
    layout: &wgpu::BindGroupLayout,
    instances: wgpu::VertexBufferLayout<'_>,
    format: wgpu::TextureFormat,
) -> wgpu::RenderPipeline {
    let layout = pipeline_layout(device, label, layout);
    let base = PipelineSpec::new(label, shader, &layout, ["vs_main", "fs_main"], format);
    render_pipeline(
        device,
        PipelineSpec {
            instances: Some(instances),
            topology: wgpu::PrimitiveTopology::TriangleStrip,
            blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
            ..base
        },
    )
}

/// A pipeline drawing one full-viewport triangle (3 vertices, no buffers) without blending;
/// entry points `vs_fullscreen` (from [`FULLSCREEN_PRELUDE`]) and `fs_main`. The fields and
/// the cache copy use it inside their own viewport.
pub fn fullscreen_pipeline(
    device: &wgpu::Device,
    label: &'static str,
    shader: &wgpu::ShaderModule,
    layout: &wgpu::BindGroupLayout,
    format: wgpu::TextureFormat,
) -> wgpu::RenderPipeline {
    let layout = pipeline_layout(device, label, layout);
    let entries = ["vs_fullscreen", "fs_main"];
    render_pipeline(
        device,
        PipelineSpec::new(label, shader, &layout, entries, format),
    )
}
