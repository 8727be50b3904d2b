//! Small helpers shared by the pipelines: a uniform buffer with its bind group, and the
//! premultiplied-alpha pipeline that every overlay (shapes, text) uses.

/// A uniform buffer holding one `T`, a bind group layout with it at binding 0 visible to
/// `stages`, and the bind group.
pub fn uniform_binding<T: bytemuck::Pod>(
    device: &wgpu::Device,
    label: &'static str,
    stages: wgpu::ShaderStages,
) -> (wgpu::Buffer, wgpu::BindGroupLayout, wgpu::BindGroup) {
    let size = std::mem::size_of::<T>() as u64;
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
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
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(label),
        bind_group_layouts: &[Some(layout)],
        immediate_size: 0,
    });
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(&pipeline_layout),
        vertex: wgpu::VertexState {
            module: shader,
            entry_point: Some("vs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers: &[Some(instances)],
        },
        primitive: wgpu::PrimitiveState {
            topology: wgpu::PrimitiveTopology::TriangleStrip,
            ..wgpu::PrimitiveState::default()
        },
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: shader,
            entry_point: Some("fs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format,
                blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// A pipeline drawing one full-viewport triangle (3 vertices, no buffers) without blending;
/// entry points `vs_main` and `fs_main`. The field views use it inside their own viewport.
pub fn fullscreen_pipeline(
    device: &wgpu::Device,
    label: &'static str,
    shader: &wgpu::ShaderModule,
    layout: &wgpu::BindGroupLayout,
    format: wgpu::TextureFormat,
) -> wgpu::RenderPipeline {
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(label),
        bind_group_layouts: &[Some(layout)],
        immediate_size: 0,
    });
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(&pipeline_layout),
        vertex: wgpu::VertexState {
            module: shader,
            entry_point: Some("vs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers: &[],
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: shader,
            entry_point: Some("fs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// A per-pixel plot shader (`shaders/grid.wgsl` followed by `body`) on the full-viewport
/// triangle, with its uniform block `U`: the pipeline the joint field, the task field and the
/// plot grounds share. It draws into a [`super::field_cache::FieldCache`], redrawn only when the
/// uniforms change.
#[derive(Debug)]
pub struct GridField {
    pipeline: wgpu::RenderPipeline,
    uniforms: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
}

impl GridField {
    /// Compiles `body` (after the shared grid code) for targets of `format`; validation errors
    /// come back as [`super::RenderError::Validation`].
    pub fn new<U: bytemuck::Pod>(
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
        label: &'static str,
        body: &str,
    ) -> Result<Self, super::RenderError> {
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let source = format!("{}{}", include_str!("../../shaders/grid.wgsl"), body);
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(label),
            source: wgpu::ShaderSource::Wgsl(source.into()),
        });
        let (uniforms, layout, bind_group) =
            uniform_binding::<U>(device, label, wgpu::ShaderStages::FRAGMENT);
        let pipeline = fullscreen_pipeline(device, label, &shader, &layout, format);
        if let Some(error) = pollster::block_on(scope.pop()) {
            return Err(super::RenderError::Validation(error.to_string()));
        }
        Ok(GridField {
            pipeline,
            uniforms,
            bind_group,
        })
    }

    /// Writes `uniforms` and redraws `cache` over `rect` if they changed since its last redraw.
    pub fn prepare<U: bytemuck::Pod>(
        &self,
        cx: &super::overlay::PrepareContext<'_>,
        cache: &mut super::field_cache::FieldCache,
        rect: super::layout::Rect,
        uniforms: &U,
    ) {
        let bytes = bytemuck::bytes_of(uniforms);
        cx.queue.write_buffer(&self.uniforms, 0, bytes);
        cache.prepare(cx, rect, bytes, |pass| {
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &self.bind_group, &[]);
            pass.draw(0..3, 0..1);
        });
    }
}
