//! Anti-aliased 2D primitives for every 2D view: line segments with round caps, polylines,
//! circles and rings, (rounded) squares, filled discs; all through ONE instanced pipeline
//! (`shaders/shapes.wgsl`) whose fragment shader computes coverage from a signed distance.
//!
//! A view fills a [`ShapeList`] on the CPU (positions in target pixels), uploads it into its
//! own [`ShapeLayer`], and draws the layer inside the render pass.

use super::error::RenderError;
use super::instances::QuadLayer;
use super::layout::Rect;
use super::palette::Rgba;
use super::pipeline::{self, instance_layout};

const KIND_SEGMENT: u32 = 0;
const KIND_CIRCLE: u32 = 1;
const KIND_BOX: u32 = 2;
const KIND_BAR: u32 = 3;

/// One primitive as the shader reads it (80 bytes).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct ShapeInstance {
    p0: [f32; 2],
    p1: [f32; 2],
    radius: f32,
    stroke_width: f32,
    kind: u32,
    /// Bar: corner radius. Other kinds: unused.
    corner: f32,
    fill: [f32; 4],
    stroke: [f32; 4],
    clip: [f32; 4],
}

/// What a [`ShapeInstance`] is, for writers other than the shader (`render::vector`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ShapeKind {
    /// A capsule from `p0` to `p1` (round ends), `radius` its half-width.
    Segment,
    /// A disc of `radius` around `p0`.
    Circle,
    /// A rectangle of half-size `p1` around `p0`, corners rounded by `radius`.
    Box,
    /// A rectangle along `p0`-`p1` (flat ends there), `radius` its half-width, corners `corner`.
    Bar,
}

impl ShapeInstance {
    /// The primitive's kind, as the shader reads `kind`.
    pub fn kind(&self) -> ShapeKind {
        match self.kind {
            KIND_SEGMENT => ShapeKind::Segment,
            KIND_CIRCLE => ShapeKind::Circle,
            KIND_BOX => ShapeKind::Box,
            _ => ShapeKind::Bar,
        }
    }

    /// `p0`, `p1`, `radius` and `corner` in target pixels (see [`ShapeKind`]).
    pub fn geometry(&self) -> ([f32; 2], [f32; 2], f32, f32) {
        (self.p0, self.p1, self.radius, self.corner)
    }

    /// Fill and outline.
    pub fn paint(&self) -> Paint {
        let c = |v: [f32; 4]| Rgba {
            r: v[0],
            g: v[1],
            b: v[2],
            a: v[3],
        };
        Paint {
            fill: c(self.fill),
            stroke: c(self.stroke),
            stroke_width: self.stroke_width,
        }
    }

    /// The clip rectangle `[x0, y0, x1, y1]`, or `None` for no clipping.
    pub fn clip(&self) -> Option<[f32; 4]> {
        (self.clip != NO_CLIP).then_some(self.clip)
    }
}

/// The fill and outline of a closed shape.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Paint {
    /// Interior colour (alpha 0 for an outline only).
    pub fill: Rgba,
    /// Outline colour, centred on the boundary.
    pub stroke: Rgba,
    /// Outline width in pixels, 0 for none.
    pub stroke_width: f32,
}

impl Paint {
    /// A filled shape without outline.
    pub fn fill(fill: Rgba) -> Paint {
        Paint {
            fill,
            stroke: fill,
            stroke_width: 0.0,
        }
    }

    /// An outline only.
    pub fn stroke(stroke: Rgba, width: f32) -> Paint {
        Paint {
            fill: stroke.with_alpha(0.0),
            stroke,
            stroke_width: width,
        }
    }

    /// A filled shape with an outline.
    pub fn filled_outlined(fill: Rgba, stroke: Rgba, width: f32) -> Paint {
        Paint {
            fill,
            stroke,
            stroke_width: width,
        }
    }
}

/// Primitives collected on the CPU for one layer, in drawing order.
#[derive(Clone, Debug, Default)]
pub struct ShapeList {
    instances: Vec<ShapeInstance>,
    clip: [f32; 4],
}

/// A segment of a dashed line longer than this many periods is drawn solid.
const MAX_DASHES: f32 = 10_000.0;

/// No clipping.
const NO_CLIP: [f32; 4] = [-1e9, -1e9, 1e9, 1e9];

impl ShapeList {
    /// An empty list without clipping.
    pub fn new() -> Self {
        ShapeList {
            instances: Vec::new(),
            clip: NO_CLIP,
        }
    }

    /// Removes every primitive (keeping the allocation) and the clip rectangle.
    pub fn clear(&mut self) {
        self.instances.clear();
        self.clip = NO_CLIP;
    }

    /// Primitives added from now on are cut off outside `rect`.
    pub fn set_clip(&mut self, rect: Rect) {
        self.clip = [rect.x, rect.y, rect.right(), rect.bottom()];
    }

    /// Primitives added from now on are not clipped.
    pub fn clear_clip(&mut self) {
        self.clip = NO_CLIP;
    }

    /// The collected instances.
    pub fn instances(&self) -> &[ShapeInstance] {
        &self.instances
    }

    /// Number of primitives.
    pub fn len(&self) -> usize {
        self.instances.len()
    }

    /// Whether nothing was added.
    pub fn is_empty(&self) -> bool {
        self.instances.is_empty()
    }

    fn push(&mut self, kind: u32, p0: [f32; 2], p1: [f32; 2], radius: f32, paint: Paint) {
        self.push_with_corner(kind, p0, p1, radius, 0.0, paint);
    }

    fn push_with_corner(
        &mut self,
        kind: u32,
        p0: [f32; 2],
        p1: [f32; 2],
        radius: f32,
        corner: f32,
        paint: Paint,
    ) {
        if !(p0.iter().chain(&p1).all(|v| v.is_finite())
            && radius.is_finite()
            && corner.is_finite())
        {
            return;
        }
        self.instances.push(ShapeInstance {
            p0,
            p1,
            radius,
            stroke_width: paint.stroke_width.max(0.0),
            kind,
            corner: corner.max(0.0),
            fill: paint.fill.to_array(),
            stroke: paint.stroke.to_array(),
            clip: self.clip,
        });
    }

    /// A line from `a` to `b`, `width` pixels wide, with round caps.
    pub fn segment(&mut self, a: [f32; 2], b: [f32; 2], width: f32, colour: Rgba) {
        self.push(KIND_SEGMENT, a, b, 0.5 * width, Paint::fill(colour));
    }

    /// A line through `points`, as round-capped segments (round joins follow). Use opaque
    /// colours: where segments overlap at a joint, translucent ones would show darker dots.
    pub fn polyline(&mut self, points: &[[f32; 2]], width: f32, colour: Rgba) {
        for pair in points.windows(2) {
            self.segment(pair[0], pair[1], width, colour);
        }
    }

    /// A dashed line through `points`: dashes `dash` pixels long (round caps included) with
    /// `gap` pixels between them, the pattern running on across vertices. A non-finite point
    /// breaks the line (and restarts the pattern). Falls back to a solid line when the pattern
    /// is degenerate.
    pub fn dashed_polyline(
        &mut self,
        points: &[[f32; 2]],
        width: f32,
        dash: f32,
        gap: f32,
        colour: Rgba,
    ) {
        // Round caps add half the width at each end of a piece, so the drawn part of each
        // period is shortened by the width and the gap lengthened by it.
        let valid = [width, dash, gap].iter().all(|v| v.is_finite()) && dash > 0.0 && gap > 0.0;
        let on = (dash - width).max(0.0);
        let off = gap + width.max(0.0);
        if !valid || on + off < 0.5 {
            self.polyline(points, width, colour);
            return;
        }
        // Where in the period the pen is: `in_dash` and the length left of the current part.
        let (mut in_dash, mut left) = (true, on);
        for pair in points.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            if !(a.iter().chain(&b).all(|v| v.is_finite())) {
                (in_dash, left) = (true, on);
                continue;
            }
            let d = [b[0] - a[0], b[1] - a[1]];
            let length = d[0].hypot(d[1]);
            if length > MAX_DASHES * (on + off) {
                // Far off the target (a runaway point): not worth dashing.
                self.segment(a, b, width, colour);
                continue;
            }
            let mut t = 0.0;
            while t < length {
                let step = left.min(length - t);
                if in_dash {
                    let (t0, t1) = (t / length, (t + step) / length);
                    self.segment(
                        [a[0] + d[0] * t0, a[1] + d[1] * t0],
                        [a[0] + d[0] * t1, a[1] + d[1] * t1],
                        width,
                        colour,
                    );
                }
                t += step;
                left -= step;
                if left <= 0.0 {
                    in_dash = !in_dash;
                    left = if in_dash { on } else { off };
                }
            }
        }
    }

    /// A capsule (a segment with round ends) from `a` to `b`, `width` pixels across, filled and
    /// outlined with `paint`.
    pub fn capsule(&mut self, a: [f32; 2], b: [f32; 2], width: f32, paint: Paint) {
        self.push(KIND_SEGMENT, a, b, 0.5 * width, paint);
    }

    /// A bar: the rectangle along the segment from `a` to `b` (its flat ends exactly at `a` and
    /// `b`), `width` pixels across, corners rounded by `corner`, filled and outlined with
    /// `paint`. Drawn as a cylinder seen from the side.
    pub fn bar(&mut self, a: [f32; 2], b: [f32; 2], width: f32, corner: f32, paint: Paint) {
        self.push_with_corner(KIND_BAR, a, b, 0.5 * width, corner, paint);
    }

    /// A disc of `radius` around `centre`, painted with `paint`.
    pub fn circle(&mut self, centre: [f32; 2], radius: f32, paint: Paint) {
        self.push(KIND_CIRCLE, centre, [0.0; 2], radius, paint);
    }

    /// A ring: the circle of `radius` stroked `width` pixels wide.
    pub fn ring(&mut self, centre: [f32; 2], radius: f32, width: f32, colour: Rgba) {
        self.circle(centre, radius, Paint::stroke(colour, width));
    }

    /// A rectangle of half-size `half` around `centre` with corner radius `corner`.
    pub fn rounded_rect(&mut self, centre: [f32; 2], half: [f32; 2], corner: f32, paint: Paint) {
        self.push(KIND_BOX, centre, half, corner.max(0.0), paint);
    }

    /// A square of side `2 * half` around `centre`.
    pub fn square(&mut self, centre: [f32; 2], half: f32, paint: Paint) {
        self.rounded_rect(centre, [half, half], 0.0, paint);
    }

    /// The outline of `rect` (a frame), `width` pixels wide, inside the rectangle. Drawn as
    /// four thin segments so that only the border's pixels are shaded, not the interior.
    pub fn rect_outline(&mut self, rect: Rect, width: f32, colour: Rgba) {
        let h = 0.5 * width;
        let (x0, y0, x1, y1) = (rect.x + h, rect.y + h, rect.right() - h, rect.bottom() - h);
        // Square ends: each side runs from corner to corner, the caps overlap only there.
        for (a, b) in [
            ([x0, y0], [x1, y0]),
            ([x1, y0], [x1, y1]),
            ([x1, y1], [x0, y1]),
            ([x0, y1], [x0, y0]),
        ] {
            self.segment(a, b, width, colour);
        }
    }
}

/// Vertex attributes of [`ShapeInstance`], in field order (`corner`, the word after `kind`, is
/// shader location 8).
const SHAPE_ATTRIBUTES: [wgpu::VertexAttribute; 9] = wgpu::vertex_attr_array![
    0 => Float32x2, 1 => Float32x2, 2 => Float32, 3 => Float32, 4 => Uint32, 8 => Float32,
    5 => Float32x4, 6 => Float32x4, 7 => Float32x4
];

/// Uniforms of the shape pipeline; matches `Globals` in `shapes.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
struct Globals {
    size: [f32; 2],
    pad: [f32; 2],
}

/// The shape pipeline and its per-frame uniforms, shared by every layer (cheap to clone: the
/// wgpu handles are reference counted).
#[derive(Clone, Debug)]
pub struct ShapePipeline {
    pipeline: wgpu::RenderPipeline,
    globals: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
}

impl ShapePipeline {
    /// A view's own layer of shapes drawn with this pipeline.
    pub fn layer(&self, device: &wgpu::Device) -> ShapeLayer {
        QuadLayer::new(device, "shape instances", &self.pipeline, &self.bind_group)
    }

    /// Compiles `shapes.wgsl` for targets of `format`.
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Result<Self, RenderError> {
        pipeline::validated(device, || {
            let source = include_str!("../../shaders/shapes.wgsl");
            let shader = pipeline::shader(device, "shapes.wgsl", &[source]);
            let (globals, layout, bind_group) = pipeline::uniform_binding::<Globals>(
                device,
                "shape globals",
                wgpu::ShaderStages::VERTEX,
            );
            let pipeline = pipeline::overlay_pipeline(
                device,
                "shape pipeline",
                &shader,
                &layout,
                instance_layout::<ShapeInstance>(&SHAPE_ATTRIBUTES),
                format,
            );
            ShapePipeline {
                pipeline,
                globals,
                bind_group,
            }
        })
    }

    /// Sets the target size for this frame.
    pub fn set_target_size(&self, queue: &wgpu::Queue, width: u32, height: u32) {
        let g = Globals {
            size: [width as f32, height as f32],
            pad: [0.0; 2],
        };
        queue.write_buffer(&self.globals, 0, bytemuck::bytes_of(&g));
    }
}

/// A view's shapes on the GPU: the shared pipeline and the view's own instance buffer.
pub type ShapeLayer = QuadLayer<ShapeInstance>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn instance_is_80_bytes_and_attributes_match_fields() {
        assert_eq!(std::mem::size_of::<ShapeInstance>(), 80);
        let offsets: Vec<u64> = SHAPE_ATTRIBUTES.iter().map(|a| a.offset).collect();
        assert_eq!(offsets, [0, 8, 16, 20, 24, 28, 32, 48, 64]);
    }

    #[test]
    fn dashes_follow_the_pattern_across_vertices() {
        let c = Rgba::from_srgb8([1, 2, 3]);
        let mut list = ShapeList::new();
        // 100 px in two legs, width 2, dash 10 (8 drawn + caps), gap 6 (+2 for caps): a
        // period of 16 px, so dashes start at 0, 16, 32, 48, 64, 80, 96.
        list.dashed_polyline(&[[0.0, 0.0], [50.0, 0.0], [50.0, 50.0]], 2.0, 10.0, 6.0, c);
        let starts: Vec<[f32; 2]> = list
            .instances()
            .iter()
            .map(|i| i.p0)
            .filter(|p| !(p[0] == 50.0 && p[1] == 0.0))
            .collect();
        let expected = [
            [0.0, 0.0],
            [16.0, 0.0],
            [32.0, 0.0],
            [48.0, 0.0],
            [50.0, 14.0],
            [50.0, 30.0],
            [50.0, 46.0],
        ];
        assert_eq!(starts.len(), expected.len(), "{starts:?}");
        for (s, e) in starts.iter().zip(expected) {
            assert!(
                (s[0] - e[0]).abs() < 1e-4 && (s[1] - e[1]).abs() < 1e-4,
                "{s:?} {e:?}"
            );
        }
        // Every piece is at most 8 px long (the drawn part of a dash).
        for i in list.instances() {
            let len = (i.p1[0] - i.p0[0]).hypot(i.p1[1] - i.p0[1]);
            assert!(len <= 8.0 + 1e-4, "{len}");
        }
        // A NaN point breaks the line without panicking; a degenerate pattern draws solid.
        let mut list = ShapeList::new();
        list.dashed_polyline(&[[0.0, 0.0], [f32::NAN, 0.0], [9.0, 0.0]], 2.0, 0.0, 0.0, c);
        assert!(list.is_empty());
        list.dashed_polyline(&[[0.0, 0.0], [30.0, 0.0]], 2.0, f32::NAN, 1.0, c);
        assert_eq!(list.len(), 1);
    }

    #[test]
    fn non_finite_shapes_are_dropped() {
        let mut list = ShapeList::new();
        list.segment(
            [0.0, 0.0],
            [f32::NAN, 1.0],
            1.0,
            Rgba::from_srgb8([1, 2, 3]),
        );
        list.circle([1.0, 1.0], 2.0, Paint::fill(Rgba::from_srgb8([1, 2, 3])));
        assert_eq!(list.len(), 1);
    }
}
