//! The phi cylinder (paper p5, Fig. 4a): the six complex angles `phi` in cylindrical
//! coordinates, a real 3D view drawn by `shaders/phi_cylinder.wgsl`.
//!
//! The angle around the cylinder is `Re(phi)`; the height is a compressive map of `Im(phi)`,
//! which is unbounded:
//!
//! ```text
//! height = (2/pi) atan(Im(phi) / s) * HALF_HEIGHT,   s = IM_SCALE = 1 rad,
//! ```
//!
//! so real angles lie on the circle at height 0, `Im(phi) = ±1` at half the half-height, and the
//! rims stand for `Im(phi) = ±infinity` (see [`height_of`]). The view shows the map as a note
//! under the cylinder.
//!
//! What is drawn: a translucent, open tube; the circle of real angles at zero height, strong,
//! with ticks every pi/4 and labels at 0, pi/2, pi and -pi/2; faint height lines at
//! `Im(phi) = ±0.5, ±1, ±2` and the rims, read off an `Im(phi)` ruler beside the tube's left
//! outline; the six solutions as lit spheres in their palette colours, numbered as in the y
//! plane, those on the far side fading a little; the selected one ringed.
//!
//! **Depth.** The scene is drawn into a colour + depth texture of its own, the size of the
//! scene's rectangle ([`FieldCache::with_depth`]), created once and again only when that size
//! changes, and then copied into the frame (a texture copy, or the blit shader where the target
//! cannot be copied into) before the labels are drawn over it. So the frame's own pass needs no
//! depth buffer, and the 3D work covers only this panel. It is drawn in two cached layers: the
//! walls and the lines behind them, which depend only on the camera, the size and the theme,
//! and over a copy of those (with depth) the spheres and the near lines; so while the joint
//! point moves only the cheap second layer is redrawn, and an unchanged frame redraws nothing.
//! Lines are anti-aliased analytically at a constant width on screen; spheres are ray-cast
//! impostors that write their true depth; no MSAA.
//!
//! [`project_solution`] gives, without the GPU, where a solution's sphere appears, so that the
//! window can hit-test clicks.

use std::f32::consts::{FRAC_PI_2, FRAC_PI_4, TAU};

use glam::{Mat4, Vec3, Vec4Swizzles};

use super::axes;
use super::error::RenderError;
use super::field_cache::FieldCache;
use super::frame::{CylinderCamera, Frame};
use super::instances::InstanceBuffer;
use super::layout::{Panel, Rect};
use super::overlay::{Overlay, Pipelines, PrepareContext};
use super::palette::{Palette, Rgba};
use super::shapes::Paint;
use super::text::{CAP_HEIGHT, HAlign, Span, VAlign};
use super::view::View;
use crate::model::Solution;

/// Radius of the cylinder, world units.
pub const RADIUS: f32 = 1.0;
/// Half the cylinder's height, world units: the rims, `Im(phi) = ±infinity`, are at `±HALF_HEIGHT`.
pub const HALF_HEIGHT: f32 = 0.9;
/// The scale `s` of the height map [`height_of`], radians: `Im(phi) = ±s` is drawn at half the
/// half-height.
pub const IM_SCALE: f64 = 1.0;
/// Radius of a solution's sphere, world units.
pub const SPHERE_RADIUS: f32 = 0.1;

/// Distance from the camera to the cylinder's centre, in radii: far enough for a mild
/// perspective that still says which side is near.
const EYE_DISTANCE: f32 = 5.5;
/// Segments of every circle drawn on the tube.
const SEGMENTS: u32 = 192;
/// Segments of the tube's walls: their shading is smooth whatever the count, and at 96 the
/// outline strays from the true circle by under a thousandth of the radius.
const WALL_SEGMENTS: u32 = 96;
/// The values of `Im(phi)` with a height line.
const HEIGHT_LINES: [f64; 6] = [2.0, 1.0, 0.5, -0.5, -1.0, -2.0];
/// Tick labels sit about this far from the axis (radii); the fit leaves room for them.
const LABEL_RADIUS: f32 = 1.2;
/// Points between a selected sphere's outline and its ring.
const RING_GAP: f32 = 5.0;
/// Length of the ticks at multiples of pi/2 (radii); the others are shorter.
const MAJOR_TICK: f32 = 0.11;

/// The height at which `Im(phi) = im` is drawn: `(2/pi) atan(im / IM_SCALE)` times
/// [`HALF_HEIGHT`]. Odd, increasing, 0 at 0, `±HALF_HEIGHT/2` at `±IM_SCALE`, tending to
/// `±HALF_HEIGHT` (the rims) as `im` tends to `±infinity`, so every complex angle fits.
pub fn height_of(im: f64) -> f32 {
    (std::f64::consts::FRAC_2_PI * (im / IM_SCALE).atan()) as f32 * HALF_HEIGHT
}

/// The world point of the complex angle `re + j im`: angle `re` around the axis (`+y`),
/// [`height_of`]`(im)` up. Angles grow counter-clockwise seen from above.
pub fn point_on_cylinder(re: f64, im: f64) -> Vec3 {
    let re = re as f32;
    Vec3::new(RADIUS * re.cos(), height_of(im), -RADIUS * re.sin())
}

/// Where a solution's sphere is centred, or `None` if `Re(phi)` is not finite or `Im(phi)` is
/// NaN (an infinite `Im(phi)` sits on a rim).
pub fn solution_centre(solution: &Solution) -> Option<Vec3> {
    let phi = solution.phi;
    (phi.re.is_finite() && !phi.im.is_nan()).then(|| point_on_cylinder(phi.re, phi.im))
}

/// The rectangle of a phi panel the 3D scene is drawn into: below the title, above the note,
/// right of room for the `Im(phi)` ruler's labels.
pub fn scene_rect(panel: Rect, ppp: f32) -> Rect {
    panel
        .inset(RULER_ROOM * ppp, 44.0 * ppp, 12.0 * ppp, 38.0 * ppp)
        .snapped()
}

/// Points left of the scene kept free for the ruler's labels.
const RULER_ROOM: f32 = 56.0;

/// The camera of one picture: glam matrices from a [`CylinderCamera`] and the scene rectangle
/// they map onto. Pure CPU; the GPU draws with the same matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection {
    view: Mat4,
    view_proj: Mat4,
    eye: Vec3,
    up: Vec3,
    /// Tangent of half the vertical field of view.
    tan_half: f32,
    viewport: Rect,
}

impl Projection {
    /// The camera `camera` (sanitised: never fails) looking at the cylinder's centre, its field
    /// of view fitted so that the cylinder, its spheres and its labels fill `viewport` at zoom 1
    /// whatever the orbit.
    pub fn new(camera: &CylinderCamera, viewport: Rect) -> Projection {
        let c = camera.sanitized();
        let (sy, cy) = c.yaw.sin_cos();
        let (sp, cp) = c.pitch.sin_cos();
        // Above the real circle's point at angle `yaw`, in the direction of point_on_cylinder.
        let eye = EYE_DISTANCE * Vec3::new(cp * cy, sp, -cp * sy);
        let view = Mat4::look_at_rh(eye, Vec3::ZERO, Vec3::Y);
        let aspect = if viewport.w > 0.0 && viewport.h > 0.0 {
            viewport.w / viewport.h
        } else {
            1.0
        };
        // Fit: with a field of view of 90 degrees a view-space point (x, y, z) lands at
        // (x / aspect, y) / -z in normalised coordinates; narrowing the field by a factor
        // scales those by it, and shifting the picture adds a constant. So take the box of
        // the points around everything drawn (the tube with spheres on its rims, the ring of
        // angle labels) at 90 degrees, then the field that makes the box fill 96 % of the
        // viewport (divided by the zoom) and the shift that centres it. Seen from above the
        // near bottom rim is lower than the far top rim is high: centring the box, not the
        // cylinder's centre, uses the room.
        let (mut lo, mut hi) = (
            glam::Vec2::splat(f32::INFINITY),
            glam::Vec2::splat(-f32::INFINITY),
        );
        let mut reach = |p: Vec3| {
            let p = view.transform_point3(p);
            let q = glam::Vec2::new(p.x / aspect, p.y) / (-p.z).max(1e-3);
            lo = lo.min(q);
            hi = hi.max(q);
        };
        let (tube, top, labels) = (
            RADIUS + SPHERE_RADIUS,
            HALF_HEIGHT + SPHERE_RADIUS,
            LABEL_RADIUS + 0.1,
        );
        for k in 0..64 {
            let (s, c) = (TAU * k as f32 / 64.0).sin_cos();
            reach(Vec3::new(tube * c, top, tube * s));
            reach(Vec3::new(tube * c, -top, tube * s));
            reach(Vec3::new(labels * c, 0.0, labels * s));
        }
        let half = (0.5 * (hi - lo)).max_element().max(1e-3);
        let tan_half = half / 0.96 / c.zoom;
        let centre = 0.5 * (lo + hi) / tan_half;
        let near = EYE_DISTANCE - 2.5;
        let far = EYE_DISTANCE + 2.5;
        let proj = Mat4::from_translation(Vec3::new(-centre.x, -centre.y, 0.0))
            * Mat4::perspective_rh(2.0 * tan_half.atan(), aspect, near, far);
        // The camera's up: the world's up made perpendicular to the line of sight.
        let forward = -eye.normalize();
        let up = forward.cross(Vec3::Y).cross(forward).normalize();
        Projection {
            view,
            view_proj: proj * view,
            eye,
            up,
            tan_half,
            viewport,
        }
    }

    /// The camera's position.
    pub fn eye(&self) -> Vec3 {
        self.eye
    }

    /// The rectangle the scene is mapped onto.
    pub fn viewport(&self) -> Rect {
        self.viewport
    }

    /// Pixel position (target pixels, `y` down) of the world point `p`, or `None` if it is
    /// not finite, behind the camera, or the viewport is empty. Points outside the viewport
    /// are returned too (the caller decides).
    pub fn to_screen(&self, p: Vec3) -> Option<[f32; 2]> {
        if !(p.is_finite() && self.viewport.w > 0.0 && self.viewport.h > 0.0) {
            return None;
        }
        let clip = self.view_proj * p.extend(1.0);
        if clip.w <= 1e-4 {
            return None;
        }
        let ndc = clip.xy() / clip.w;
        let v = self.viewport;
        let px = [
            v.x + (0.5 + 0.5 * ndc.x) * v.w,
            v.y + (0.5 - 0.5 * ndc.y) * v.h,
        ];
        px.iter().all(|c| c.is_finite()).then_some(px)
    }

    /// How many pixels one world unit spans at the depth of `p` (across the line of sight).
    pub fn pixels_per_unit(&self, p: Vec3) -> f32 {
        let depth = -self.view.transform_point3(p).z;
        0.5 * self.viewport.h / (self.tan_half * depth.max(1e-3))
    }

    /// Whether the world point `p` of the tube (or just outside it) is on its half that faces
    /// the camera.
    pub fn faces_camera(&self, p: Vec3) -> bool {
        let outward = Vec3::new(p.x, 0.0, p.z);
        outward.length_squared() < 1e-12 || outward.dot(self.eye - p) > 0.0
    }

    /// The angle of the point where the tube's outline (the tangent from the eye) is leftmost
    /// on screen: the ruler reads heights off it.
    fn left_outline_angle(&self) -> f32 {
        let eye_xz = Vec3::new(self.eye.x, 0.0, self.eye.z);
        let yaw = (-eye_xz.z).atan2(eye_xz.x);
        // The tangent from a point at horizontal distance d to a circle of radius r touches it
        // acos(r / d) away from the point's own direction.
        let spread = (RADIUS / eye_xz.length().max(1e-6)).min(1.0).acos();
        let screen_x = |a: f32| {
            self.to_screen(Vec3::new(RADIUS * a.cos(), 0.0, -RADIUS * a.sin()))
                .map_or(f32::INFINITY, |p| p[0])
        };
        let (a, b) = (yaw + spread, yaw - spread);
        if screen_x(a) <= screen_x(b) { a } else { b }
    }
}

/// Screen position (target pixels) of the centre of `solution`'s sphere in a phi view whose
/// scene is drawn into `viewport` (the panel's [`scene_rect`]) with `camera`; `None` if the
/// solution is not finite or falls outside the viewport. For hit-testing clicks.
pub fn project_solution(
    camera: &CylinderCamera,
    viewport: Rect,
    solution: &Solution,
) -> Option<[f32; 2]> {
    let projection = Projection::new(camera, viewport);
    let p = projection.to_screen(solution_centre(solution)?)?;
    viewport.contains(p).then_some(p)
}

/// Uniform block; layout matches `Uniforms` in `phi_cylinder.wgsl` (192 bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
struct Uniforms {
    view_proj: [[f32; 4]; 4],
    eye: [f32; 4],
    up: [f32; 4],
    viewport: [f32; 4],
    wall: [f32; 4],
    wall_params: [f32; 4],
    outline: [f32; 4],
    light: [f32; 4],
    haze: [f32; 4],
}

/// One sphere as the shader reads it (32 bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
struct SphereInstance {
    centre: [f32; 3],
    radius: f32,
    colour: [f32; 4],
}

const CAP_START: u32 = 1;
const CAP_END: u32 = 2;

/// One 3D line segment as the shader reads it (48 bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
struct LineInstance {
    p0: [f32; 3],
    width: f32,
    p1: [f32; 3],
    caps: u32,
    colour: [f32; 4],
}

const SPHERE_ATTRIBUTES: [wgpu::VertexAttribute; 2] =
    wgpu::vertex_attr_array![0 => Float32x4, 1 => Float32x4];
const LINE_ATTRIBUTES: [wgpu::VertexAttribute; 5] = wgpu::vertex_attr_array![
    0 => Float32x3, 1 => Float32, 2 => Float32x3, 3 => Uint32, 4 => Float32x4
];

/// The colours of the scene for one theme.
struct SceneColours {
    wall: Rgba,
    wall_alpha: f32,
    wall_grazing: f32,
    circle: Rgba,
    faint: Rgba,
    rim: Rgba,
    outline: Rgba,
    specular: f32,
    /// How far spheres on the far half fade towards the background, and at most how much
    /// further for the near wall in front of them.
    haze: f32,
    haze_wall: f32,
}

impl SceneColours {
    fn of(p: &Palette) -> SceneColours {
        let dark = p.background.r < 0.5;
        if dark {
            SceneColours {
                wall: Rgba::hex(0x8DB8E8).linear(),
                wall_alpha: 0.06,
                wall_grazing: 0.36,
                circle: p.text,
                faint: p.axis.with_alpha(0.30),
                rim: p.axis.with_alpha(0.55),
                outline: p.background,
                specular: 0.55,
                haze: 0.22,
                haze_wall: 0.15,
            }
        } else {
            SceneColours {
                wall: Rgba::hex(0x2A5A94).linear(),
                wall_alpha: 0.07,
                wall_grazing: 0.5,
                circle: p.text,
                faint: p.axis.with_alpha(0.32),
                rim: p.axis.with_alpha(0.55),
                outline: Rgba::hex(0x1D232B).linear(),
                specular: 0.45,
                haze: 0.12,
                haze_wall: 0.1,
            }
        }
    }
}

/// The phi cylinder view.
#[derive(Debug)]
pub struct PhiView {
    wall_back: wgpu::RenderPipeline,
    wall_front: wgpu::RenderPipeline,
    /// Lines in the walls' layer (no depth attachment there).
    back_lines_pipeline: wgpu::RenderPipeline,
    spheres_pipeline: wgpu::RenderPipeline,
    /// Lines in the spheres' layer, depth-tested against them.
    lines_pipeline: wgpu::RenderPipeline,
    uniforms: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    spheres: InstanceBuffer<SphereInstance>,
    lines: InstanceBuffer<LineInstance>,
    /// This frame's lines, those on the far half first; reused from frame to frame.
    line_list: Vec<LineInstance>,
    sphere_list: Vec<SphereInstance>,
    /// How many of `line_list` are on the far half.
    back_lines: u32,
    /// What the cached walls and the cached scene were drawn from; reused.
    walls_key: Vec<u8>,
    key: Vec<u8>,
    /// Boxes of this frame's labels and spheres on screen, for placing the numbers; reused.
    taken: Vec<Rect>,
    /// The layer that depends only on the camera, the size and the theme: the walls and the
    /// lines on the far half. Not redrawn while only the solutions move.
    walls: FieldCache,
    /// The whole scene: a copy of `walls`, then the spheres and the near lines, with depth.
    cache: FieldCache,
    overlay: Overlay,
}

impl PhiView {
    /// Compiles `phi_cylinder.wgsl` for targets of `format`.
    pub fn new(
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
        pipelines: &Pipelines,
    ) -> Result<Self, RenderError> {
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("phi_cylinder.wgsl"),
            source: wgpu::ShaderSource::Wgsl(
                include_str!("../../shaders/phi_cylinder.wgsl").into(),
            ),
        });
        let (uniforms, layout, bind_group) = super::util::uniform_binding::<Uniforms>(
            device,
            "phi cylinder uniforms",
            wgpu::ShaderStages::VERTEX_FRAGMENT,
        );
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("phi cylinder"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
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
            buffers: Some(wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<LineInstance>() as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &LINE_ATTRIBUTES,
            }),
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
                buffers: Some(wgpu::VertexBufferLayout {
                    array_stride: std::mem::size_of::<SphereInstance>() as u64,
                    step_mode: wgpu::VertexStepMode::Instance,
                    attributes: &SPHERE_ATTRIBUTES,
                }),
                cull: None,
                depth: Depth::TestWrite,
            },
        );
        if let Some(error) = pollster::block_on(scope.pop()) {
            return Err(RenderError::Validation(error.to_string()));
        }
        Ok(PhiView {
            wall_back,
            wall_front,
            back_lines_pipeline,
            spheres_pipeline,
            lines_pipeline,
            uniforms,
            bind_group,
            spheres: InstanceBuffer::new(device, "phi spheres", 8),
            lines: InstanceBuffer::new(device, "phi lines", 2048),
            line_list: Vec::new(),
            sphere_list: Vec::new(),
            back_lines: 0,
            walls_key: Vec::new(),
            key: Vec::new(),
            taken: Vec::new(),
            walls: FieldCache::new(device, &pipelines.blit),
            cache: FieldCache::with_depth(device, &pipelines.blit),
            overlay: Overlay::new(device, pipelines),
        })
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
    let buffers = [stage.buffers];
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: shader,
            entry_point: Some(&vs),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers: if buffers[0].is_some() { &buffers } else { &[] },
        },
        primitive: wgpu::PrimitiveState {
            topology: wgpu::PrimitiveTopology::TriangleStrip,
            cull_mode: stage.cull,
            ..wgpu::PrimitiveState::default()
        },
        depth_stencil: (stage.depth != Depth::None).then(|| wgpu::DepthStencilState {
            format: FieldCache::DEPTH_FORMAT,
            depth_write_enabled: Some(stage.depth == Depth::TestWrite),
            depth_compare: Some(wgpu::CompareFunction::LessEqual),
            stencil: wgpu::StencilState::default(),
            bias: wgpu::DepthBiasState::default(),
        }),
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: shader,
            entry_point: Some(&fs),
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

/// Whether two rectangles share interior points.
fn overlaps(a: &Rect, b: &Rect) -> bool {
    a.x < b.right() && b.x < a.right() && a.y < b.bottom() && b.y < a.bottom()
}

/// Collects the scene's lines on the CPU (world space).
struct LineBuilder<'a> {
    out: &'a mut Vec<LineInstance>,
}

impl LineBuilder<'_> {
    fn segment(&mut self, a: Vec3, b: Vec3, width: f32, colour: Rgba, caps: u32) {
        self.out.push(LineInstance {
            p0: a.to_array(),
            width,
            p1: b.to_array(),
            caps,
            colour: colour.to_array(),
        });
    }

    /// The horizontal circle of `radius` at `height`, as joined segments.
    fn circle(&mut self, height: f32, radius: f32, width: f32, colour: Rgba) {
        let at = |k: u32| {
            let a = TAU * k as f32 / SEGMENTS as f32;
            Vec3::new(radius * a.cos(), height, -radius * a.sin())
        };
        for k in 0..SEGMENTS {
            self.segment(at(k), at(k + 1), width, colour, 0);
        }
    }
}

impl View for PhiView {
    fn panel(&self) -> Panel {
        Panel::Phi
    }

    fn prepare(
        &mut self,
        cx: &mut PrepareContext<'_>,
        frame: &Frame,
        viewport: Rect,
    ) -> Result<(), RenderError> {
        let p = cx.palette;
        let ppp = cx.ppp;
        let scene = scene_rect(viewport, ppp);
        let projection = Projection::new(&frame.camera, scene);
        let colours = SceneColours::of(p);
        self.build_scene(frame, &projection, &colours, p, ppp);

        let eye = projection.eye();
        let forward = -eye.normalize();
        let right = forward.cross(projection.up).normalize();
        // The key light: above, a little to the left, from the viewer's side.
        let light = (-0.45 * right + 0.75 * projection.up - 0.5 * forward).normalize();
        let u = Uniforms {
            view_proj: projection.view_proj.to_cols_array_2d(),
            eye: eye
                .extend(2.0 * projection.tan_half / scene.h.max(1.0))
                .to_array(),
            up: projection.up.extend(colours.haze_wall).to_array(),
            viewport: [scene.w, scene.h, 1.5 * ppp, 0.02],
            wall: colours.wall.with_alpha(colours.wall_alpha).to_array(),
            wall_params: [
                colours.wall_grazing,
                RADIUS,
                HALF_HEIGHT,
                WALL_SEGMENTS as f32,
            ],
            outline: colours.outline.with_alpha(colours.specular).to_array(),
            light: light.extend(0.0).to_array(),
            haze: p.background.with_alpha(colours.haze).to_array(),
        };
        cx.queue
            .write_buffer(&self.uniforms, 0, bytemuck::bytes_of(&u));
        self.spheres.upload(cx.device, cx.queue, &self.sphere_list);
        self.lines.upload(cx.device, cx.queue, &self.line_list);

        // The keys: what each layer is drawn from. The walls' layer depends on the uniforms
        // (camera, size, colours) and the far lines; the scene on those and the rest.
        let clear = p.background;
        let (n_lines, n_back) = (self.line_list.len() as u32, self.back_lines);
        let n_spheres = self.sphere_list.len() as u32;
        self.walls_key.clear();
        self.walls_key.extend_from_slice(bytemuck::bytes_of(&u));
        self.walls_key
            .extend_from_slice(bytemuck::cast_slice(&self.line_list[..n_back as usize]));
        self.walls_key
            .extend_from_slice(bytemuck::cast_slice(&clear.to_array()));
        self.key.clear();
        self.key.extend_from_slice(&self.walls_key);
        self.key
            .extend_from_slice(bytemuck::cast_slice(&self.sphere_list));
        self.key
            .extend_from_slice(bytemuck::cast_slice(&self.line_list[n_back as usize..]));
        self.walls.set_clear(clear.to_wgpu());
        self.cache.set_clear(clear.to_wgpu());
        // The five draws, back to front (see phi_cylinder.wgsl): three into the walls' layer,
        // then two over a copy of it, with depth.
        self.walls.prepare(cx, scene, &self.walls_key, |pass| {
            pass.set_bind_group(0, &self.bind_group, &[]);
            pass.set_pipeline(&self.wall_back);
            pass.draw(0..2 * (WALL_SEGMENTS + 1), 0..1);
            pass.set_pipeline(&self.back_lines_pipeline);
            pass.set_vertex_buffer(0, self.lines.slice());
            pass.draw(0..4, 0..n_back);
            pass.set_pipeline(&self.wall_front);
            pass.draw(0..2 * (WALL_SEGMENTS + 1), 0..1);
        });
        self.cache
            .prepare_over(cx, scene, &self.key, &self.walls, |pass| {
                pass.set_bind_group(0, &self.bind_group, &[]);
                if n_spheres > 0 {
                    pass.set_pipeline(&self.spheres_pipeline);
                    pass.set_vertex_buffer(0, self.spheres.slice());
                    pass.draw(0..4, 0..n_spheres);
                }
                pass.set_pipeline(&self.lines_pipeline);
                pass.set_vertex_buffer(0, self.lines.slice());
                pass.draw(0..4, n_back..n_lines);
            });

        self.overlay_for(cx, frame, viewport, &projection);
        self.overlay.upload(cx);
        Ok(())
    }

    fn copy_cached(&mut self, encoder: &mut wgpu::CommandEncoder, target: &wgpu::Texture) {
        self.cache.copy_into(encoder, target);
    }

    fn has_cached(&self) -> bool {
        true
    }

    fn invalidate_cache(&mut self) {
        self.walls.invalidate();
        self.cache.invalidate();
    }

    /// The walls' layer's redraws plus the whole scene's.
    fn cache_redraws(&self) -> usize {
        self.walls.redraws() + self.cache.redraws()
    }

    fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        self.cache.draw(pass);
        self.overlay.draw(pass);
    }
}

impl PhiView {
    /// This frame's spheres and lines (CPU lists), lines on the far half first.
    fn build_scene(
        &mut self,
        frame: &Frame,
        projection: &Projection,
        colours: &SceneColours,
        p: &Palette,
        ppp: f32,
    ) {
        self.sphere_list.clear();
        for (i, s) in frame.solutions.iter().enumerate() {
            if let Some(c) = solution_centre(s) {
                self.sphere_list.push(SphereInstance {
                    centre: c.to_array(),
                    radius: SPHERE_RADIUS,
                    colour: p.solutions[i].to_array(),
                });
            }
        }

        self.line_list.clear();
        let mut lines = LineBuilder {
            out: &mut self.line_list,
        };
        for v in HEIGHT_LINES {
            lines.circle(height_of(v), RADIUS, 1.2 * ppp, colours.faint);
        }
        for h in [-HALF_HEIGHT, HALF_HEIGHT] {
            lines.circle(h, RADIUS, 1.5 * ppp, colours.rim);
        }
        // Meridians at the labelled angles: they make the tube read as a tube.
        for k in 0..4 {
            let a = FRAC_PI_2 * k as f32;
            let (s, c) = a.sin_cos();
            lines.segment(
                Vec3::new(RADIUS * c, -HALF_HEIGHT, -RADIUS * s),
                Vec3::new(RADIUS * c, HALF_HEIGHT, -RADIUS * s),
                1.2 * ppp,
                colours.faint,
                CAP_START | CAP_END,
            );
        }
        // The real circle, strong, and its ticks pointing outwards: long ones at multiples of
        // pi/2, short ones between.
        lines.circle(0.0, RADIUS, 3.0 * ppp, colours.circle);
        for k in 0..8 {
            let a = FRAC_PI_4 * k as f32;
            let major = k % 2 == 0;
            let (s, c) = a.sin_cos();
            let dir = Vec3::new(c, 0.0, -s);
            let length = if major { MAJOR_TICK } else { 0.6 * MAJOR_TICK };
            lines.segment(
                dir * RADIUS,
                dir * (RADIUS + length),
                if major { 2.5 } else { 2.0 } * ppp,
                colours.circle,
                CAP_START | CAP_END,
            );
        }
        // Far half first: drawn before the near wall, which then veils it.
        let facing = |l: &LineInstance| {
            let mid = 0.5 * (Vec3::from(l.p0) + Vec3::from(l.p1));
            projection.faces_camera(mid)
        };
        self.line_list.sort_by_key(facing);
        self.back_lines = self.line_list.iter().filter(|l| !facing(l)).count() as u32;
    }

    /// Title, note, angle and height labels, sphere numbers and the selected solution's ring.
    fn overlay_for(
        &mut self,
        cx: &mut PrepareContext<'_>,
        frame: &Frame,
        viewport: Rect,
        projection: &Projection,
    ) {
        let p = cx.palette;
        let ppp = cx.ppp;
        let scene = projection.viewport();
        let o = &mut self.overlay;
        o.begin();
        self.taken.clear();
        axes::draw_panel_frame(&mut o.painter(cx), viewport, Panel::Phi.title());
        let label = (axes::size::LABEL * ppp).round();
        let visible = |q: [f32; 2]| scene.contains(q);

        // The height map, as a note under the cylinder: one line, or two in a narrow panel.
        let map = Span::normal("height = (2/\u{3c0})\u{b7}atan(Im \u{3c6})");
        let rims = Span::normal("rims: Im \u{3c6} = \u{b1}\u{221e}");
        let gap = Span::normal("   ");
        let x = viewport.x + 14.0 * ppp;
        let baseline = viewport.bottom() - 14.0 * ppp;
        let one_line = [map, gap, rims];
        if cx.glyphs.rich_width(&one_line, label) <= viewport.w - 28.0 * ppp {
            o.text.rich(
                cx.glyphs,
                &one_line,
                [x, baseline],
                label,
                p.text_muted,
                HAlign::Left,
                VAlign::Baseline,
            );
        } else {
            for (span, y) in [(map, baseline - 1.3 * label), (rims, baseline)] {
                o.text.rich(
                    cx.glyphs,
                    &[span],
                    [x, y],
                    label,
                    p.text_muted,
                    HAlign::Left,
                    VAlign::Baseline,
                );
            }
        }

        // The spheres on screen: centres and radii, by solution.
        let placed: Vec<(usize, [f32; 2], f32)> = frame
            .solutions
            .iter()
            .enumerate()
            .filter_map(|(i, s)| {
                let centre = solution_centre(s)?;
                let q = projection.to_screen(centre).filter(|q| visible(*q))?;
                Some((i, q, SPHERE_RADIUS * projection.pixels_per_unit(centre)))
            })
            .collect();
        // Whether a box on screen touches another sphere than `own`'s (or its ring).
        let hits_sphere = |b: &Rect, own: Option<usize>| {
            placed.iter().any(|&(j, c, r)| {
                let r = if j == frame.selected {
                    r + (RING_GAP + 3.0) * ppp
                } else {
                    r
                };
                // A disc meets a box where its point nearest the centre lies within r.
                let nx = c[0].clamp(b.x, b.right());
                let ny = c[1].clamp(b.y, b.bottom());
                own != Some(j) && (nx - c[0]).hypot(ny - c[1]) < r
            })
        };

        // Angle labels beyond the long ticks, pushed out along the tick's direction on screen
        // until the text clears it, on a veil of the background so they read over the lines.
        let label_size = label + 2.0 * ppp;
        let cap = CAP_HEIGHT * label_size;
        let centre = projection.to_screen(Vec3::ZERO);
        // The left edge of the labels and of the tube, for the ruler.
        let mut leftmost = f32::INFINITY;
        for k in 0..64 {
            let (s, c) = (TAU * k as f32 / 64.0).sin_cos();
            let rim = Vec3::new(RADIUS * c, 0.0, -RADIUS * s);
            for h in [-HALF_HEIGHT, 0.0, HALF_HEIGHT] {
                if let Some(q) = projection.to_screen(rim + Vec3::new(0.0, h, 0.0)) {
                    leftmost = leftmost.min(q[0]);
                }
            }
        }
        for (k, text) in [
            (0, "0"),
            (1, "\u{3c0}/2"),
            (2, "\u{3c0}"),
            (3, "\u{2212}\u{3c0}/2"),
        ] {
            let (s, c) = (FRAC_PI_2 * k as f32).sin_cos();
            let dir = Vec3::new(c, 0.0, -s);
            let (Some(centre), Some(foot), Some(tip)) = (
                centre,
                projection.to_screen(dir * RADIUS),
                projection.to_screen(dir * (RADIUS + MAJOR_TICK)),
            ) else {
                continue;
            };
            let out = glam::Vec2::from(foot) - glam::Vec2::from(centre);
            let out = out.try_normalize().unwrap_or(glam::Vec2::X);
            let half = glam::Vec2::new(0.5 * cx.glyphs.width(text, label_size), 0.5 * cap);
            // Further out, in steps, while the label would cover a sphere.
            let clearance = out.x.abs() * half.x + out.y.abs() * half.y + 6.0 * ppp;
            let at = |k: f32| glam::Vec2::from(tip) + out * (clearance + k * 8.0 * ppp);
            let boxed = |q: glam::Vec2| {
                // The veil and a little air.
                let h = half + glam::Vec2::splat(6.0 * ppp);
                Rect::new(q.x - h.x, q.y - h.y, 2.0 * h.x, 2.0 * h.y)
            };
            let q = (0..6)
                .map(|k| at(k as f32))
                .find(|q| !hits_sphere(&boxed(*q), None))
                .unwrap_or(at(0.0));
            if !visible(q.into()) {
                continue;
            }
            leftmost = leftmost.min(q.x - half.x);
            let pad = glam::Vec2::splat(4.0 * ppp);
            let corner = q - half - pad;
            let size = 2.0 * (half + pad);
            self.taken
                .push(Rect::new(corner.x, corner.y, size.x, size.y));
            o.shapes.rounded_rect(
                q.into(),
                (half + glam::Vec2::splat(4.0 * ppp)).into(),
                4.0 * ppp,
                Paint::fill(p.background.with_alpha(0.7)),
            );
            o.text.text(
                cx.glyphs,
                text,
                q.into(),
                label_size,
                p.text,
                HAlign::Center,
                VAlign::Center,
            );
        }

        // The Im(phi) ruler, left of everything: its ticks are level with the height lines
        // where they meet the tube's left outline, so the heights read straight across. Not
        // drawn when that outline is off the scene (zoomed in): nothing would line up with it.
        let a = projection.left_outline_angle();
        let (s, c) = a.sin_cos();
        let outline = |h: f32| projection.to_screen(Vec3::new(RADIUS * c, h, -RADIUS * s));
        let x = (leftmost - 18.0 * ppp).max(viewport.x + (RULER_ROOM - 4.0) * ppp);
        let ends = (outline(-HALF_HEIGHT), outline(HALF_HEIGHT));
        if let (Some(bottom), Some(top)) = ends
            && scene.contains(outline(0.0).unwrap_or(bottom))
        {
            let (y0, y1) = (bottom[1], top[1]);
            let tick = axes::size::TICK * ppp;
            o.shapes
                .set_clip(scene.inset(-RULER_ROOM * ppp, 0.0, 0.0, 0.0));
            o.shapes.segment([x, y0], [x, y1], 1.5 * ppp, p.axis);
            // Most telling first; a label is left out where it would touch one placed already
            // (seen from high above the ruler is short).
            let mut ticks: Vec<(String, f32)> = vec![
                ("0".into(), 0.0),
                ("\u{221e}".into(), HALF_HEIGHT),
                ("\u{2212}\u{221e}".into(), -HALF_HEIGHT),
            ];
            ticks.extend(HEIGHT_LINES.iter().map(|&v| {
                let step = if v.fract() == 0.0 { 1.0 } else { 0.1 };
                (axes::format_decimal(v, step), height_of(v))
            }));
            let mut used: Vec<f32> = Vec::with_capacity(ticks.len());
            for (text, h) in &ticks {
                let Some(y) = outline(*h)
                    .map(|q| q[1])
                    .filter(|y| *y >= scene.y && *y <= scene.bottom())
                else {
                    continue;
                };
                if used.iter().any(|u| (u - y).abs() < 1.05 * label) {
                    continue;
                }
                used.push(y);
                o.shapes.segment([x, y], [x + tick, y], 1.5 * ppp, p.axis);
                o.text.text(
                    cx.glyphs,
                    text,
                    [x - 5.0 * ppp, y],
                    label,
                    p.text,
                    HAlign::Right,
                    VAlign::Center,
                );
            }
            o.shapes.clear_clip();
            let title_y = y0.min(y1) - 14.0 * ppp;
            if title_y - label >= scene.y - 8.0 * ppp {
                o.text.text(
                    cx.glyphs,
                    "Im \u{3c6}",
                    [x, title_y],
                    label,
                    p.text,
                    HAlign::Center,
                    VAlign::Baseline,
                );
            }
        }

        // Numbers beside the spheres, and the ring around the selected one (the paper's white
        // square of the y plane, round here; black on the light theme, where white would
        // vanish), drawn after every number's veil so that none covers it. A number goes up
        // and to the right of its sphere unless that covers an angle label, a sphere or an
        // earlier number; then to the first free one of the other three diagonals.
        let mut ring = None;
        for &(i, q, r) in &placed {
            if i == frame.selected {
                ring = Some((q, r + RING_GAP * ppp));
            }
            let number = (i + 1).to_string();
            let half = [
                0.5 * cx.glyphs.width(&number, label) + 3.0 * ppp,
                0.31 * label + 3.0 * ppp,
            ];
            // Off the sphere, or off the selected one's ring.
            let clear = if i == frame.selected {
                r + (RING_GAP + 2.5) * ppp
            } else {
                r
            };
            let offset = clear * std::f32::consts::FRAC_1_SQRT_2 + 3.0 * ppp;
            let boxed = |sx: f32, sy: f32| {
                let c = [
                    q[0] + sx * (offset + half[0]),
                    q[1] + sy * (offset + half[1]),
                ];
                Rect::new(c[0] - half[0], c[1] - half[1], 2.0 * half[0], 2.0 * half[1])
            };
            let candidates =
                [(1.0, -1.0), (-1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)].map(|(x, y)| boxed(x, y));
            // Kept a little apart too, so that a number does not read as part of a label.
            let apart = 4.0 * ppp;
            let free = |b: &Rect| {
                let b = b.inset(-apart, -apart, -apart, -apart);
                // (The offset keeps the box off this sphere's own disc.)
                !self.taken.iter().any(|t| overlaps(t, &b)) && !hits_sphere(&b, Some(i))
            };
            let b = candidates
                .iter()
                .copied()
                .find(free)
                .unwrap_or(candidates[0]);
            self.taken.push(b);
            let c = [b.x + 0.5 * b.w, b.y + 0.5 * b.h];
            o.shapes.rounded_rect(
                c,
                half,
                3.0 * ppp,
                Paint::fill(p.background.with_alpha(0.55)),
            );
            o.text.text(
                cx.glyphs,
                &number,
                c,
                label,
                p.text,
                HAlign::Center,
                VAlign::Center,
            );
        }
        if let Some((q, radius)) = ring {
            if p.background.r > 0.5 {
                o.shapes.ring(q, radius, 2.5 * ppp, p.marker_outline);
            } else {
                o.shapes.ring(q, radius, 5.0 * ppp, p.marker_outline);
                o.shapes.ring(q, radius, 2.5 * ppp, p.marker);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_complex::Complex64;

    fn solution(re: f64, im: f64) -> Solution {
        let phi = Complex64::new(re, im);
        Solution {
            y: Complex64::new(0.0, 0.0),
            phi,
            cos_phi: phi.cos(),
            sin_phi: phi.sin(),
            real: im == 0.0,
        }
    }

    #[test]
    fn height_map_is_odd_monotone_and_bounded() {
        assert_eq!(height_of(0.0), 0.0);
        assert!((height_of(IM_SCALE) - 0.5 * HALF_HEIGHT).abs() < 1e-6);
        assert!((height_of(f64::INFINITY) - HALF_HEIGHT).abs() < 1e-6);
        assert!((height_of(f64::NEG_INFINITY) + HALF_HEIGHT).abs() < 1e-6);
        let mut last = -HALF_HEIGHT;
        for k in -100..=100 {
            let v = f64::from(k) * 0.1;
            let h = height_of(v);
            assert!(h > last && h.abs() < HALF_HEIGHT, "{v}: {h}");
            assert!((h + height_of(-v)).abs() < 1e-6);
            last = h;
        }
    }

    #[test]
    fn the_default_camera_fits_and_faces_its_yaw() {
        let camera = CylinderCamera::default();
        let viewport = Rect::new(10.0, 20.0, 700.0, 400.0);
        let pr = Projection::new(&camera, viewport);
        // The real point at the camera's yaw is nearest the eye and in the middle column.
        let front = point_on_cylinder(f64::from(camera.yaw), 0.0);
        let q = pr.to_screen(front).unwrap();
        assert!(
            (q[0] - (viewport.x + 0.5 * viewport.w)).abs() < 0.5,
            "{q:?}"
        );
        assert!(pr.faces_camera(front));
        assert!(!pr.faces_camera(-front));
        // Larger angles lie to the right of the front.
        let right = point_on_cylinder(f64::from(camera.yaw) + 0.5, 0.0);
        assert!(pr.to_screen(right).unwrap()[0] > q[0]);
        // Seen from above: the top rim's front point is above the circle's, the circle's
        // front point below the centre of the picture.
        let top = point_on_cylinder(f64::from(camera.yaw), f64::INFINITY);
        assert!(pr.to_screen(top).unwrap()[1] < q[1]);
        assert!(q[1] > viewport.y + 0.5 * viewport.h);
        // Every rim point and label lies inside the viewport, with a margin.
        for k in 0..32 {
            let a = TAU * k as f32 / 32.0;
            for h in [-HALF_HEIGHT, HALF_HEIGHT] {
                let w = Vec3::new(LABEL_RADIUS * a.cos(), h, -LABEL_RADIUS * a.sin());
                let s = pr.to_screen(w).unwrap();
                let inner = Rect::new(
                    viewport.x + 5.0,
                    viewport.y + 5.0,
                    viewport.w - 10.0,
                    viewport.h - 10.0,
                );
                assert!(inner.contains(s), "{w:?} -> {s:?}");
            }
        }
    }

    #[test]
    fn project_solution_matches_the_projection_and_handles_bad_input() {
        let camera = CylinderCamera {
            yaw: 0.3,
            pitch: 0.5,
            zoom: 1.3,
        };
        let viewport = Rect::new(0.0, 0.0, 640.0, 480.0);
        let s = solution(2.0, -0.7);
        let q = project_solution(&camera, viewport, &s).unwrap();
        let expected = Projection::new(&camera, viewport)
            .to_screen(point_on_cylinder(2.0, -0.7))
            .unwrap();
        assert_eq!(q, expected);
        // Im phi = -0.7 is below the real circle's point of the same angle.
        let on_circle = project_solution(&camera, viewport, &solution(2.0, 0.0)).unwrap();
        assert!(q[1] > on_circle[1]);
        assert!(project_solution(&camera, viewport, &solution(f64::NAN, 0.0)).is_none());
        assert!(project_solution(&camera, Rect::new(0.0, 0.0, 0.0, 0.0), &s).is_none());
        // A zoom far in puts most of the cylinder outside the viewport.
        let close = CylinderCamera {
            zoom: CylinderCamera::ZOOM_MAX,
            ..camera
        };
        assert!(
            project_solution(&close, viewport, &solution(camera.yaw as f64 + 1.5, 0.9)).is_none()
        );
        // A broken camera is drawn (and projected) as the default one.
        let broken = CylinderCamera {
            yaw: f32::NAN,
            pitch: f32::INFINITY,
            zoom: f32::NAN,
        };
        assert_eq!(
            project_solution(&broken, viewport, &s),
            project_solution(&CylinderCamera::default(), viewport, &s)
        );
    }

    #[test]
    fn sizes_match_the_shader() {
        assert_eq!(std::mem::size_of::<Uniforms>(), 192);
        assert_eq!(std::mem::size_of::<SphereInstance>(), 32);
        assert_eq!(std::mem::size_of::<LineInstance>(), 48);
        let offsets: Vec<u64> = LINE_ATTRIBUTES.iter().map(|a| a.offset).collect();
        assert_eq!(offsets, [0, 12, 16, 28, 32]);
    }
}
