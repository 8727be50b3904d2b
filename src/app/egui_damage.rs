//! Where two tessellations of the controls differ: the pixel rectangles that must be redrawn
//! when the cached image of the controls is brought up to date, so that a changing number
//! repaints its own few hundred pixels instead of the whole panel.
//!
//! A mesh is a sequence of triangles drawn in order. If the new and the old sequence are equal
//! except for some triangles, every pixel outside those triangles (old and new) is covered by
//! the same triangles in the same order, so it keeps its value: redrawing everything clipped to
//! the bounding boxes of the differing triangles reproduces a full repaint exactly.

use egui::epaint::{ClippedPrimitive, Mesh, Primitive, Vertex};

/// A rectangle of whole pixels, `[x0, x1) x [y0, y1)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PixelRect {
    /// Left edge.
    pub x0: u32,
    /// Top edge.
    pub y0: u32,
    /// Right edge (exclusive).
    pub x1: u32,
    /// Bottom edge (exclusive).
    pub y1: u32,
}

impl PixelRect {
    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.x1 - self.x0
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.y1 - self.y0
    }

    /// Number of pixels.
    pub fn area(&self) -> u64 {
        u64::from(self.width()) * u64::from(self.height())
    }

    /// Whether `self` and `other`, each grown by `gap` pixels, overlap.
    fn near(&self, other: &PixelRect, gap: u32) -> bool {
        self.x0 <= other.x1 + gap
            && other.x0 <= self.x1 + gap
            && self.y0 <= other.y1 + gap
            && other.y0 <= self.y1 + gap
    }

    /// The smallest rectangle holding both.
    fn union(&self, other: &PixelRect) -> PixelRect {
        PixelRect {
            x0: self.x0.min(other.x0),
            y0: self.y0.min(other.y0),
            x1: self.x1.max(other.x1),
            y1: self.y1.max(other.y1),
        }
    }

    /// The rectangle in egui points (`pixels_per_point` pixels each).
    pub fn to_points(&self, pixels_per_point: f32) -> egui::Rect {
        let p = pixels_per_point;
        egui::Rect::from_min_max(
            egui::pos2(self.x0 as f32 / p, self.y0 as f32 / p),
            egui::pos2(self.x1 as f32 / p, self.y1 as f32 / p),
        )
    }
}

/// What has to be redrawn to turn the picture of `old` into the picture of `new`.
#[derive(Debug, Clone, PartialEq)]
pub enum Damage {
    /// Nothing: the pictures are the same.
    None,
    /// These disjoint rectangles (and nothing outside them).
    Rects(Vec<PixelRect>),
    /// Everything (the primitives differ in structure, or the rectangles would cover most of
    /// the picture anyway).
    All,
}

/// Rectangles closer than this many pixels are merged: one slightly larger rectangle costs
/// less than a second pass over the meshes.
const MERGE_GAP: u32 = 8;

/// Beyond this many rectangles the damage is drawn as one.
const MAX_RECTS: usize = 16;

/// Where `new` differs from `old`, both tessellated at `pixels_per_point` into a picture of
/// `size` pixels.
pub fn damage(
    old: &[ClippedPrimitive],
    new: &[ClippedPrimitive],
    pixels_per_point: f32,
    size: [u32; 2],
) -> Damage {
    if old.len() != new.len() {
        return Damage::All;
    }
    let mut boxes: Vec<egui::Rect> = Vec::new();
    for (a, b) in old.iter().zip(new) {
        if a.clip_rect != b.clip_rect {
            return Damage::All;
        }
        let (Primitive::Mesh(ma), Primitive::Mesh(mb)) = (&a.primitive, &b.primitive) else {
            return Damage::All;
        };
        if ma.texture_id != mb.texture_id {
            return Damage::All;
        }
        let before = boxes.len();
        changed_triangles(ma, mb, &mut boxes);
        // Only what the clip rectangle lets through is drawn.
        for r in &mut boxes[before..] {
            *r = r.intersect(a.clip_rect);
        }
    }
    let mut rects: Vec<PixelRect> = boxes
        .iter()
        .filter(|r| r.is_positive())
        .filter_map(|r| to_pixels(*r, pixels_per_point, size))
        .collect();
    if rects.is_empty() {
        return Damage::None;
    }
    merge(&mut rects);
    let covered: u64 = rects.iter().map(PixelRect::area).sum();
    let total = u64::from(size[0]) * u64::from(size[1]);
    if 2 * covered > total {
        Damage::All
    } else {
        Damage::Rects(rects)
    }
}

/// Pushes onto `out` the bounding boxes (points) of the triangles in which `a` and `b` differ.
///
/// With equal triangle counts the sequences are compared triangle by triangle; otherwise the
/// common beginning and end are skipped and everything between, in both, counts as changed.
fn changed_triangles(a: &Mesh, b: &Mesh, out: &mut Vec<egui::Rect>) {
    if bytemuck::cast_slice::<Vertex, u8>(&a.vertices)
        == bytemuck::cast_slice::<Vertex, u8>(&b.vertices)
        && a.indices == b.indices
    {
        return;
    }
    let (na, nb) = (a.indices.len() / 3, b.indices.len() / 3);
    let same = |i: usize, j: usize| {
        (0..3).all(|k| {
            let va = a.vertices.get(a.indices[3 * i + k] as usize);
            let vb = b.vertices.get(b.indices[3 * j + k] as usize);
            match (va, vb) {
                (Some(va), Some(vb)) => bytemuck::bytes_of(va) == bytemuck::bytes_of(vb),
                _ => false,
            }
        })
    };
    if na == nb {
        let mut run: Option<egui::Rect> = None;
        for t in 0..na {
            if same(t, t) {
                if let Some(r) = run.take() {
                    out.push(r);
                }
            } else {
                // Neighbouring changed triangles (one glyph, one number) share a box.
                let r = triangle_box(a, t).union(triangle_box(b, t));
                run = Some(run.map_or(r, |s| s.union(r)));
            }
        }
        out.extend(run);
        return;
    }
    let common = na.min(nb);
    let prefix = (0..common).take_while(|&t| same(t, t)).count();
    let suffix = (0..common - prefix)
        .take_while(|&k| same(na - 1 - k, nb - 1 - k))
        .count();
    let changed = |m: &Mesh, n: usize| {
        (prefix..n - suffix)
            .map(|t| triangle_box(m, t))
            .reduce(|r, s| r.union(s))
    };
    out.extend(changed(a, na));
    out.extend(changed(b, nb));
}

/// The bounding box of triangle `t` of `mesh`, in points.
fn triangle_box(mesh: &Mesh, t: usize) -> egui::Rect {
    let mut r = egui::Rect::NOTHING;
    for k in 0..3 {
        if let Some(v) = mesh.vertices.get(mesh.indices[3 * t + k] as usize) {
            r.extend_with(v.pos);
        }
    }
    r
}

/// The whole pixels `r` (points) touches, with a pixel of margin for rounding, clipped to the
/// picture; `None` when nothing is left.
fn to_pixels(r: egui::Rect, pixels_per_point: f32, [w, h]: [u32; 2]) -> Option<PixelRect> {
    let p = pixels_per_point;
    let clamp = |v: f32, limit: u32| v.clamp(0.0, limit as f32) as u32;
    let rect = PixelRect {
        x0: clamp((r.min.x * p).floor() - 1.0, w),
        y0: clamp((r.min.y * p).floor() - 1.0, h),
        x1: clamp((r.max.x * p).ceil() + 1.0, w),
        y1: clamp((r.max.y * p).ceil() + 1.0, h),
    };
    (rect.x1 > rect.x0 && rect.y1 > rect.y0).then_some(rect)
}

/// Merges rectangles that overlap or nearly touch until none do (so the result is disjoint),
/// and all of them into one if there are still more than [`MAX_RECTS`].
fn merge(rects: &mut Vec<PixelRect>) {
    let mut merged = true;
    while merged {
        merged = false;
        let mut i = 0;
        while i < rects.len() {
            let mut j = i + 1;
            while j < rects.len() {
                if rects[i].near(&rects[j], MERGE_GAP) {
                    rects[i] = rects[i].union(&rects[j]);
                    rects.swap_remove(j);
                    merged = true;
                } else {
                    j += 1;
                }
            }
            i += 1;
        }
    }
    if rects.len() > MAX_RECTS
        && let Some(all) = rects.iter().copied().reduce(|a, b| a.union(&b))
    {
        *rects = vec![all];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use egui::epaint::{Color32, TextureId};

    fn quad(mesh: &mut Mesh, x: f32, y: f32, color: Color32) {
        mesh.add_colored_rect(
            egui::Rect::from_min_size(egui::pos2(x, y), egui::vec2(10.0, 10.0)),
            color,
        );
    }

    fn primitive(mesh: Mesh) -> ClippedPrimitive {
        ClippedPrimitive {
            clip_rect: egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(400.0, 400.0)),
            primitive: Primitive::Mesh(mesh),
        }
    }

    fn mesh_of(quads: &[(f32, f32, Color32)]) -> Mesh {
        let mut m = Mesh::with_texture(TextureId::default());
        for &(x, y, c) in quads {
            quad(&mut m, x, y, c);
        }
        m
    }

    const SIZE: [u32; 2] = [400, 400];

    /// The damage between one mesh of the quads `a` and one of the quads `b`.
    fn quads_damage(
        a: &[(f32, f32, Color32)],
        b: &[(f32, f32, Color32)],
        pixels_per_point: f32,
        size: [u32; 2],
    ) -> Damage {
        damage(
            &[primitive(mesh_of(a))],
            &[primitive(mesh_of(b))],
            pixels_per_point,
            size,
        )
    }

    #[test]
    fn equal_meshes_need_nothing() {
        let a = vec![primitive(mesh_of(&[(0.0, 0.0, Color32::RED)]))];
        assert_eq!(damage(&a, &a.clone(), 1.0, SIZE), Damage::None);
    }

    #[test]
    fn a_changed_quad_damages_its_own_pixels_only() {
        let a = [(0.0, 0.0, Color32::RED), (100.0, 100.0, Color32::RED)];
        let mut b = a;
        b[1].2 = Color32::BLUE;
        let d = quads_damage(&a, &b, 1.0, SIZE);
        let want = PixelRect {
            x0: 99,
            y0: 99,
            x1: 111,
            y1: 111,
        };
        assert_eq!(d, Damage::Rects(vec![want]));
        // At 2 pixels per point the same quad covers twice the pixels.
        let d2 = quads_damage(&a, &b, 2.0, [800, 800]);
        assert_eq!(
            d2,
            Damage::Rects(vec![PixelRect {
                x0: 199,
                y0: 199,
                x1: 221,
                y1: 221
            }])
        );
    }

    #[test]
    fn a_moved_quad_damages_where_it_was_and_where_it_is() {
        let a = [(0.0, 0.0, Color32::RED), (100.0, 100.0, Color32::RED)];
        let mut b = a;
        b[1].0 = 200.0;
        let Damage::Rects(rects) = quads_damage(&a, &b, 1.0, SIZE) else {
            panic!("expected rectangles");
        };
        let covers = |x: u32, y: u32| {
            rects
                .iter()
                .any(|r| r.x0 <= x && x < r.x1 && r.y0 <= y && y < r.y1)
        };
        assert!(covers(105, 105) && covers(205, 105));
        assert!(
            !covers(5, 5),
            "the unchanged quad is not redrawn: {rects:?}"
        );
    }

    #[test]
    fn distant_changes_stay_separate_rectangles() {
        let a = [
            (0.0, 0.0, Color32::RED),
            (150.0, 150.0, Color32::RED),
            (300.0, 300.0, Color32::RED),
        ];
        let mut b = a;
        b[0].2 = Color32::GREEN;
        b[2].2 = Color32::GREEN;
        let Damage::Rects(rects) = quads_damage(&a, &b, 1.0, SIZE) else {
            panic!("expected rectangles");
        };
        assert_eq!(rects.len(), 2, "{rects:?}");
    }

    #[test]
    fn an_inserted_quad_damages_from_the_first_difference_to_the_last() {
        let a = [(0.0, 0.0, Color32::RED), (300.0, 300.0, Color32::RED)];
        let b = [
            (0.0, 0.0, Color32::RED),
            (150.0, 150.0, Color32::GREEN),
            (300.0, 300.0, Color32::RED),
        ];
        let d = quads_damage(&a, &b, 1.0, SIZE);
        let Damage::Rects(rects) = d else {
            panic!("expected rectangles, got {d:?}");
        };
        assert_eq!(
            rects,
            vec![PixelRect {
                x0: 149,
                y0: 149,
                x1: 161,
                y1: 161
            }]
        );
    }

    #[test]
    fn structural_changes_and_large_damage_repaint_everything() {
        let one = vec![primitive(mesh_of(&[(0.0, 0.0, Color32::RED)]))];
        let two = vec![one[0].clone(), one[0].clone()];
        assert_eq!(damage(&one, &two, 1.0, SIZE), Damage::All);
        let mut moved_clip = one.clone();
        moved_clip[0].clip_rect = moved_clip[0].clip_rect.shrink(1.0);
        assert_eq!(damage(&one, &moved_clip, 1.0, SIZE), Damage::All);
        let big = |c| {
            let mut m = Mesh::with_texture(TextureId::default());
            m.add_colored_rect(
                egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(390.0, 390.0)),
                c,
            );
            vec![primitive(m)]
        };
        assert_eq!(
            damage(&big(Color32::RED), &big(Color32::BLUE), 1.0, SIZE),
            Damage::All
        );
    }
}
