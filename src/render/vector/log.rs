//! [`VectorLog`]: what the per-pixel fields leave out while a vector figure is made (their grid
//! lines and singularity curves), noted by the views so the figure draws them as paths; and
//! the two hooks the views call where they fill a field's uniforms.

use super::super::axes::GridUniform;
use super::super::layout::Rect;
use super::super::overlay::PrepareContext;
use super::super::palette::Rgba;

/// A set of polylines drawn with one stroke, cut off outside `clip`.
#[derive(Clone, Debug, PartialEq)]
pub struct Curves {
    /// The polylines, in target pixels.
    pub lines: Vec<Vec<[f32; 2]>>,
    /// Stroke width in pixels.
    pub width: f32,
    /// Stroke colour.
    pub colour: Rgba,
    /// The plot rectangle the curves are clipped to.
    pub clip: Rect,
}

/// What the fields of one frame left for the vector figure to draw, in the order noted.
#[derive(Clone, Debug, Default)]
pub struct VectorLog {
    /// Grid lines and the plot rectangle they belong to (positions relative to its corner).
    pub grids: Vec<(Rect, GridUniform)>,
    /// Singularity curves traced from the model.
    pub curves: Vec<Curves>,
}

/// The grid a field shader should draw over `plot`: `grid` itself, or while a vector figure is
/// made none, the lines being noted for the figure instead.
pub fn plot_grid(cx: &PrepareContext<'_>, plot: Rect, grid: GridUniform) -> GridUniform {
    match cx.vector {
        Some(log) => {
            log.borrow_mut().grids.push((plot, grid));
            GridUniform::none()
        }
        None => grid,
    }
}

/// The width a field shader should draw its singularity curve with: `width`, or while a vector
/// figure is made a negative one (which the shaders' `line_coverage` turns into no line at all),
/// the curve being traced by `trace` and noted for the figure instead.
pub fn field_curve(
    cx: &PrepareContext<'_>,
    width: f32,
    colour: Rgba,
    clip: Rect,
    trace: impl FnOnce() -> Vec<Vec<[f32; 2]>>,
) -> f32 {
    match cx.vector {
        Some(log) => {
            let lines = trace();
            if !lines.is_empty() {
                log.borrow_mut().curves.push(Curves {
                    lines,
                    width,
                    colour,
                    clip,
                });
            }
            -1.0
        }
        None => width,
    }
}
