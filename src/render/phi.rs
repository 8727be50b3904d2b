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
//!
//! The parts: `projection` (the camera maths, shared with picking), `pipelines` (the GPU
//! pipelines), `scene` (the CPU lists of spheres and lines), `labels` (the 2D layer over it).

use std::f32::consts::{FRAC_PI_2, FRAC_PI_4, TAU};

use glam::Vec3;

use super::axes;
use super::background::PixelRect;
use super::error::RenderError;
use super::field_cache::FieldCache;
use super::frame::Frame;
use super::instances::InstanceBuffer;
use super::layout::{Panel, Rect};
use super::overlay::{Overlay, PrepareContext};
use super::palette::{Palette, Rgba};
use super::pipeline::{self, instance_layout};
use super::text::{CAP_HEIGHT, HAlign, Span, VAlign};
use super::view::{Setup, View};
mod labels;
mod pipelines;
mod projection;
mod scene;

use pipelines::ScenePipelines;
use projection::RULER_ROOM;
pub use projection::{
    HALF_HEIGHT, IM_SCALE, Projection, RADIUS, SPHERE_RADIUS, height_of, point_on_cylinder,
    project_solution, scene_rect, solution_centre,
};
use scene::SceneColours;

/// Segments of every circle drawn on the tube: at least this many...
const MIN_SEGMENTS: u32 = 48;
/// ...at most this many...
const MAX_SEGMENTS: u32 = 192;
/// ...and enough that a chord strays from the circle by at most this many pixels (its
/// sagitta): every segment is a quad the rasteriser sets up, so on a CPU rasteriser the
/// circles' segments cost more than the walls they are drawn on.
const MAX_SAGITTA_PX: f32 = 0.15;
/// Segments of the tube's walls: their shading is smooth whatever the count, and at 96 the
/// outline strays from the true circle by under a thousandth of the radius.
const WALL_SEGMENTS: u32 = 96;
/// The values of `Im(phi)` with a height line.
const HEIGHT_LINES: [f64; 6] = [2.0, 1.0, 0.5, -0.5, -1.0, -2.0];
/// Points between a selected sphere's outline and its ring.
const RING_GAP: f32 = 5.0;
/// Length of the ticks at multiples of pi/2 (radii); the others are shorter.
const MAJOR_TICK: f32 = 0.11;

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

/// The phi cylinder view.
#[derive(Debug)]
pub struct PhiView {
    /// The five pipelines and the uniform block.
    gpu: ScenePipelines,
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
    /// The layer that depends only on the camera, the size and the theme: the walls and the
    /// lines on the far half. Not redrawn while only the solutions move.
    walls: FieldCache,
    /// The whole scene: a copy of `walls`, then the spheres and the near lines, with depth.
    cache: FieldCache,
    overlay: Overlay,
}

impl PhiView {
    /// Compiles `phi_cylinder.wgsl` for targets of `format`.
    pub fn new(s: &Setup<'_>) -> Result<Self, RenderError> {
        pipeline::validated(s.device, || Self::make(s))
    }

    /// The view, made inside [`PhiView::new`]'s error scope.
    fn make(s: &Setup<'_>) -> Self {
        let (device, format, pipelines) = (s.device, s.format, s.pipelines);
        PhiView {
            gpu: ScenePipelines::new(device, format),
            spheres: InstanceBuffer::new(device, "phi spheres", 8),
            lines: InstanceBuffer::new(device, "phi lines", 2048),
            line_list: Vec::new(),
            sphere_list: Vec::new(),
            back_lines: 0,
            walls_key: Vec::new(),
            key: Vec::new(),
            walls: FieldCache::new(device, &pipelines.blit),
            cache: FieldCache::with_depth(device, &pipelines.blit),
            overlay: Overlay::new(device, pipelines),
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
            .write_buffer(&self.gpu.uniforms, 0, bytemuck::bytes_of(&u));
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
            pass.set_bind_group(0, &self.gpu.bind_group, &[]);
            pass.set_pipeline(&self.gpu.wall_back);
            pass.draw(0..2 * (WALL_SEGMENTS + 1), 0..1);
            pass.set_pipeline(&self.gpu.back_lines);
            pass.set_vertex_buffer(0, self.lines.slice());
            pass.draw(0..4, 0..n_back);
            pass.set_pipeline(&self.gpu.wall_front);
            pass.draw(0..2 * (WALL_SEGMENTS + 1), 0..1);
        });
        self.cache
            .prepare_over(cx, scene, &self.key, &self.walls, |pass| {
                pass.set_bind_group(0, &self.gpu.bind_group, &[]);
                if n_spheres > 0 {
                    pass.set_pipeline(&self.gpu.spheres);
                    pass.set_vertex_buffer(0, self.spheres.slice());
                    pass.draw(0..4, 0..n_spheres);
                }
                pass.set_pipeline(&self.gpu.lines);
                pass.set_vertex_buffer(0, self.lines.slice());
                pass.draw(0..4, n_back..n_lines);
            });

        self.overlay_for(cx, frame, viewport, &projection);
        self.overlay.upload(cx);
        Ok(())
    }

    fn overlay(&self) -> Option<&Overlay> {
        Some(&self.overlay)
    }

    fn copy_cached(&mut self, encoder: &mut wgpu::CommandEncoder, target: &wgpu::Texture) {
        self.cache.copy_into(encoder, target);
    }

    fn copy_regions(&self, width: u32, height: u32, regions: &mut Vec<PixelRect>) {
        regions.extend(self.cache.copy_region(width, height));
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

#[cfg(test)]
mod tests {
    use super::projection::LABEL_RADIUS;
    use super::*;
    use crate::camera::CylinderCamera;
    use crate::model::Solution;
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
    fn circles_have_as_many_segments_as_their_size_needs() {
        let camera = CylinderCamera::default();
        let segments = |w: f32, h: f32| {
            scene::circle_segments(&Projection::new(&camera, Rect::new(0.0, 0.0, w, h)))
        };
        let mut last = 0;
        for (w, h) in [
            (120.0, 80.0),
            (611.0, 424.0),
            (1222.0, 848.0),
            (3000.0, 2000.0),
        ] {
            let n = segments(w, h);
            assert!(
                n % 8 == 0 && (MIN_SEGMENTS..=MAX_SEGMENTS).contains(&n),
                "{n}"
            );
            assert!(n >= last, "a larger view got fewer segments: {n} < {last}");
            last = n;
        }
        // At the window's 1080p size the chords stay within the bound of the true circle
        // (the real circle, radius in pixels measured on the image).
        let p = Projection::new(&camera, Rect::new(0.0, 0.0, 611.0, 424.0));
        let n = scene::circle_segments(&p);
        let a = p.to_screen(Vec3::new(RADIUS, 0.0, 0.0)).unwrap();
        let b = p.to_screen(Vec3::new(-RADIUS, 0.0, 0.0)).unwrap();
        let r = 0.5 * (a[0] - b[0]).hypot(a[1] - b[1]);
        assert!(r > 50.0, "{r}");
        assert!(r * (1.0 - (std::f32::consts::PI / n as f32).cos()) <= MAX_SAGITTA_PX);
        assert!(n < MAX_SEGMENTS, "{n} segments for a radius of {r} px");
        assert_eq!(segments(0.0, 0.0), MIN_SEGMENTS);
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
