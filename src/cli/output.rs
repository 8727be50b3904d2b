//! Checks that an output can be written before any work is done (and which picture format its
//! extension asks for), and the PNG writer and the field colours the image commands share
//! (`render`, `record`, `field`, `design-map`, `window --record`).

use super::{CliError, CliResult};
use crate::record::Format;
use crate::render::GpuContext;
use std::path::Path;

/// Colour of a pixel with four real solutions in `field --out` and `render --bare`.
pub const R4_COLOUR: [u8; 3] = [0x3a, 0x7b, 0xd5];
/// Colour of a pixel with no real solution in `field --out` and `render --bare`.
pub const OUTSIDE_COLOUR: [u8; 3] = [0x14, 0x18, 0x20];

/// Fails early, before any rendering, if the PNG could not be written where asked.
pub(crate) fn check_output_path(path: &Path) -> Result<(), CliError> {
    if path.is_dir() {
        return Err(CliError(format!(
            "--out {} is a directory; give a file name like frame.png",
            path.display()
        )));
    }
    check_parent_dir(path)
}

/// The formats of a raster picture (`design-map`, `field`), by extension.
pub(crate) const IMAGE_FORMATS: &[&str] = &["png"];

/// The formats of a figure (`render`): PNG, or the vector formats SVG and PDF.
pub(crate) const FIGURE_FORMATS: &[&str] = &["png", "svg", "pdf"];

/// What a picture is written as, decided by its extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum PictureFormat {
    /// PNG pixels.
    Png,
    /// An SVG document (`render::vector`).
    Svg,
    /// A PDF made from the SVG.
    Pdf,
}

/// Fails early unless `path` names one of `formats` (its extension decides, in any case) or
/// is a device or pipe (`/dev/stdout`), which gets PNG bytes; then as [`check_output_path`].
/// `command` names the command in the message. Returns the format to write.
pub(crate) fn check_image_path(
    command: &str,
    path: &Path,
    formats: &[&str],
) -> Result<PictureFormat, CliError> {
    if path.is_dir() {
        check_output_path(path)?; // says it is a directory
    }
    let special = std::fs::metadata(path).is_ok_and(|m| !m.is_file() && !m.is_dir());
    let extension = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    let known = extension.as_deref().filter(|e| formats.contains(e));
    let format = match (known, special) {
        (Some("svg"), _) => PictureFormat::Svg,
        (Some("pdf"), _) => PictureFormat::Pdf,
        (Some(_), _) | (None, true) => PictureFormat::Png,
        (None, false) => {
            let named = match &extension {
                Some(e) => format!("'.{e}' is not a format it writes"),
                None => "it has no extension to choose the format by".to_string(),
            };
            let vector = if formats.contains(&"svg") {
                ""
            } else if matches!(extension.as_deref(), Some("svg" | "pdf")) {
                "; vector figures: `rprpr render --panel PANEL --out FILE.svg|.pdf`"
            } else {
                ""
            };
            return Err(CliError(format!(
                "--out {}: {named}. `rprpr {command}` writes {} pictures: give --out FILE.{} (animations: `rprpr record --out FILE.gif|.png|.mp4|FOLDER/`){vector}",
                path.display(),
                formats
                    .iter()
                    .map(|f| format!(".{f}"))
                    .collect::<Vec<_>>()
                    .join(", "),
                formats.join("|.")
            )));
        }
    };
    check_output_path(path)?;
    Ok(format)
}

/// Writes `bytes` (a finished file: SVG or PDF) through a staged file, like [`save_png`].
pub(crate) fn save_bytes(path: &Path, bytes: &[u8]) -> CliResult {
    crate::io::staged::write(path, bytes)
        .map_err(|e| CliError(format!("cannot write {}: {e}", path.display())))?;
    Ok(())
}

/// Fails if the directory that would hold `path` does not exist.
pub(crate) fn check_parent_dir(path: &Path) -> Result<(), CliError> {
    let parent = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    if !parent.is_dir() {
        return Err(CliError(format!(
            "cannot write {}: the directory {} does not exist",
            path.display(),
            parent.display()
        )));
    }
    Ok(())
}

/// Fails when this device cannot draw a `width` x `height` picture.
pub(crate) fn check_device_size(gpu: &GpuContext, width: u32, height: u32) -> CliResult {
    let max = gpu.max_texture_side();
    if width > max || height > max {
        return Err(CliError(format!(
            "--size {width}x{height}: this device ({}) allows at most {max} pixels a side",
            gpu.adapter_info.name
        )));
    }
    Ok(())
}

/// Writes tightly packed RGBA8 pixels as a PNG file, staged beside it and renamed into place
/// only when every byte is on disk.
pub(crate) fn save_png(path: &Path, pixels: &[u8], width: u32, height: u32) -> CliResult {
    save_image(path, pixels, width, height, image::ExtendedColorType::Rgba8)
}

/// Writes pixels of `colour` as a PNG file through a staged file (see [`save_png`]).
pub(crate) fn save_image(
    path: &Path,
    pixels: &[u8],
    width: u32,
    height: u32,
    colour: image::ExtendedColorType,
) -> CliResult {
    let mut bytes = Vec::new();
    image::write_buffer_with_format(
        &mut std::io::Cursor::new(&mut bytes),
        pixels,
        width,
        height,
        colour,
        image::ImageFormat::Png,
    )
    .map_err(|e| CliError(format!("cannot encode {}: {e}", path.display())))?;
    crate::io::staged::write(path, &bytes)
        .map_err(|e| CliError(format!("cannot write {}: {e}", path.display())))?;
    Ok(())
}

/// Fails before any rendering if the output cannot be written where asked.
pub(crate) fn check_output(path: &Path, format: Format) -> Result<(), CliError> {
    if format != Format::PngFolder {
        return check_output_path(path);
    }
    // A folder is created if needed, but not its parents.
    check_parent_dir(path)
}
