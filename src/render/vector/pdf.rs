//! PDF from the figure's SVG through usvg and svg2pdf (typst's converter): paths stay paths,
//! text stays text (with the renderer's fonts embedded as subsets), images stay images.

/// The renderer's fonts (Ubuntu Light, Hack) as usvg options' font database, so that the
/// figure's text is set in them without any system font.
pub fn options() -> usvg::Options<'static> {
    let mut options = usvg::Options::default();
    let fonts = options.fontdb_mut();
    fonts.load_font_data(epaint_default_fonts::UBUNTU_LIGHT.to_vec());
    fonts.load_font_data(epaint_default_fonts::HACK_REGULAR.to_vec());
    fonts.set_sans_serif_family("Ubuntu");
    options
}

/// A one-page PDF of `svg`, one SVG pixel being one CSS pixel (1/96 inch, 0.75 pt).
pub fn from_svg(svg: &str) -> Result<Vec<u8>, String> {
    let tree = usvg::Tree::from_str(svg, &options())
        .map_err(|e| format!("the figure's SVG did not parse: {e}"))?;
    svg2pdf::to_pdf(
        &tree,
        svg2pdf::ConversionOptions::default(),
        svg2pdf::PageOptions { dpi: 96.0 },
    )
    .map_err(|e| format!("converting the figure to PDF failed: {e}"))
}
