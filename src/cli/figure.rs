//! `render --out FIG.svg|FIG.pdf`: which panels a vector figure shows, and writing a frame in
//! the format its extension asked for (PNG pixels, or the SVG of `render::vector` and the PDF
//! made from it).

use super::output::{PictureFormat, save_bytes, save_png};
use super::{CliError, CliResult};
use crate::render::vector::{VECTOR_PANELS, pdf};
use crate::render::{Frame, Layout, OffscreenRenderer, Panel};
use std::path::Path;

/// The panels `--panel all` stands for in a vector figure: those of the full frame that have
/// a vector form (the controls and the phi cylinder left out), the time plots only when there
/// is motion to plot.
pub(crate) fn all_vector_panels(plots: bool) -> Vec<Panel> {
    let mut panels = vec![Panel::Robot, Panel::Joint, Panel::Task, Panel::YPlane];
    if plots {
        panels.push(Panel::Plots);
    }
    panels
}

/// Fails unless every panel of `panels` has a vector form; `from_scene` when the scene chose
/// them (no `--panel`).
pub(crate) fn check_vector_panels(
    panels: &[Panel],
    format: PictureFormat,
    from_scene: bool,
) -> CliResult {
    if let Some(p) = panels.iter().find(|p| !VECTOR_PANELS.contains(p)) {
        let why = if *p == Panel::Phi { " (it is 3D)" } else { "" };
        let (asked, fix) = if from_scene {
            ("the scene's panels include ", "choose others with --panel")
        } else {
            ("--panel ", "leave it out")
        };
        return Err(CliError(format!(
            "{asked}{}: this panel has no vector form{why}; {} figures show the panels {}: {fix}, or write it as --out FILE.png",
            p.name(),
            if format == PictureFormat::Pdf {
                "PDF"
            } else {
                "SVG"
            },
            VECTOR_PANELS.map(|p| p.name()).join(", ")
        )));
    }
    Ok(())
}

/// Draws `frame` laid out by `layout` and writes it to `path` as `format`.
pub(crate) fn write(
    r: &mut OffscreenRenderer,
    frame: &Frame,
    layout: &Layout,
    format: PictureFormat,
    path: &Path,
) -> CliResult {
    match format {
        PictureFormat::Png => {
            let mut pixels = Vec::new();
            r.render_into(frame, layout, &mut pixels)?;
            save_png(path, &pixels, layout.width, layout.height)
        }
        PictureFormat::Svg => save_bytes(path, r.render_svg(frame, layout, true)?.as_bytes()),
        PictureFormat::Pdf => {
            let svg = r.render_svg(frame, layout, false)?;
            save_bytes(path, &pdf::from_svg(&svg).map_err(CliError)?)
        }
    }
}
