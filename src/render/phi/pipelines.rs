//! The phi cylinder's GPU side: the five pipelines of its scene (two walls, the far lines, the
//! spheres, the near lines; see `shaders/phi_cylinder.wgsl`) over one uniform block.

use super::*;

/// The scene's pipelines, in the order they draw, and its uniform block.
#[derive(Debug)]
pub(super) struct ScenePipelines {
    pub(super) wall_back: wgpu::RenderPipeline,
    pub(super) wall_front: wgpu::RenderPipeline,
    /// Lines in the walls' layer (no depth attachment there).
    pub(super) back_lines: wgpu::RenderPipeline,
    pub(super) spheres: wgpu::RenderPipeline,
    /// Lines in the spheres' layer, depth-tested against them.
    pub(super) lines: wgpu::RenderPipeline,
    pub(super) uniforms: wgpu::Buffer,
    pub(super) bind_group: wgpu::BindGroup,
}

impl ScenePipelines {
    /// Compiles `phi_cylinder.wgsl` for targets of `format` (inside the caller's error scope).
    pub(super) fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let source = include_str!("../../../shaders/phi_cylinder.wgsl");
        let shader = pipeline::shader(device, "phi_cylinder.wgsl", &[source]);
        let (uniforms, layout, bind_group) = pipeline::uniform_binding::<Uniforms>(
            device,
            "phi cylinder uniforms",
            wgpu::ShaderStages::VERTEX_FRAGMENT,
        );
        let pipeline_layout = pipeline::pipeline_layout(device, "phi cylinder", &layout);
        let build = |label: &'static str, stage: Stage<'_>| {
            scene_pipeline(device, label, &shader, &pipeline_layout, format, stage)
        };
        let wall = |cull| Stage {
            entry: "wall",
            buffers: None,
            cull: Some(cull),
            depth: Depth::None,
        };
        let lines = |depth| Stage {
            entry: "line",
            buffers: Some(instance_layout::<LineInstance>(&LINE_ATTRIBUTES)),
            cull: None,
            depth,
        };
        let wall_back = build("phi far wall", wall(wgpu::Face::Front));
        let wall_front = build("phi near wall", wall(wgpu::Face::Back));
        let back_lines_pipeline = build("phi far lines", lines(Depth::None));
        let lines_pipeline = build("phi near lines", lines(Depth::Test));
        let spheres_pipeline = build(
            "phi spheres",
            Stage {
                entry: "sphere",
                buffers: Some(instance_layout::<SphereInstance>(&SPHERE_ATTRIBUTES)),
                cull: None,
                depth: Depth::TestWrite,
            },
        );
        ScenePipelines {
            wall_back,
            wall_front,
            back_lines: back_lines_pipeline,
            spheres: spheres_pipeline,
            lines: lines_pipeline,
            uniforms,
            bind_group,
        }
    }
}

/// What differs between the scene's pipelines.
struct Stage<'a> {
    /// `wall`, `sphere` or `line`: the shader's `vs_`/`fs_` entry points.
    entry: &'static str,
    buffers: Option<wgpu::VertexBufferLayout<'a>>,
    cull: Option<wgpu::Face>,
    depth: Depth,
}

/// How a pipeline uses depth.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Depth {
    /// For the walls' layer, which has no depth attachment.
    None,
    /// Tested against the spheres, not written.
    Test,
    /// Tested and written (the spheres).
    TestWrite,
}

/// A pipeline of the 3D scene: triangle strips, premultiplied alpha blending, depth as
/// `stage.depth` says against the scene cache's depth attachment.
fn scene_pipeline(
    device: &wgpu::Device,
    label: &'static str,
    shader: &wgpu::ShaderModule,
    layout: &wgpu::PipelineLayout,
    format: wgpu::TextureFormat,
    stage: Stage<'_>,
) -> wgpu::RenderPipeline {
    let vs = format!("vs_{}", stage.entry);
    let fs = format!("fs_{}", stage.entry);
    pipeline::render_pipeline(
        device,
        pipeline::PipelineSpec {
            instances: stage.buffers,
            topology: wgpu::PrimitiveTopology::TriangleStrip,
            cull: stage.cull,
            depth: (stage.depth != Depth::None).then(|| wgpu::DepthStencilState {
                format: FieldCache::DEPTH_FORMAT,
                depth_write_enabled: Some(stage.depth == Depth::TestWrite),
                depth_compare: Some(wgpu::CompareFunction::LessEqual),
                stencil: wgpu::StencilState::default(),
                bias: wgpu::DepthBiasState::default(),
            }),
            blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
            ..pipeline::PipelineSpec::new(label, shader, layout, [&vs, &fs], format)
        },
    )
}
