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

/// The header svg2pdf writes, and the one rprpr's PDFs carry: PDF 1.5, the newest version
/// pdflatex includes without a warning ("found PDF version <1.7>, but at most version <1.5>
/// allowed"). What the figures use is all PDF 1.5 or older: FlateDecode streams, TrueType
/// fonts as CIDFontType2 with `FontFile2` (Ubuntu and Hack have `glyf` outlines, so never the
/// 1.6 `OpenType` font files), transparency groups, soft masks and ICC-based colour (1.4).
/// The one later detail is the version field inside svg2pdf's sRGB profile (ICC 4.2, named
/// in PDF 1.7), which every reader, pdflatex's included, reads as the sRGB it is.
const SVG2PDF_HEADER: &[u8] = b"%PDF-1.7";
const HEADER: &[u8] = b"%PDF-1.5";

/// A one-page PDF of `svg`, one SVG pixel being one CSS pixel (1/96 inch, 0.75 pt), that says
/// it is PDF 1.5 ([`HEADER`]).
pub fn from_svg(svg: &str) -> Result<Vec<u8>, String> {
    let tree = usvg::Tree::from_str(svg, &options())
        .map_err(|e| format!("the figure's SVG did not parse: {e}"))?;
    let mut pdf = svg2pdf::to_pdf(
        &tree,
        svg2pdf::ConversionOptions::default(),
        svg2pdf::PageOptions { dpi: 96.0 },
    )
    .map_err(|e| format!("converting the figure to PDF failed: {e}"))?;
    // The same length, so every byte offset in the cross-reference table stays right.
    if !pdf.starts_with(SVG2PDF_HEADER) {
        return Err("converting the figure to PDF gave an unexpected header".into());
    }
    pdf[..HEADER.len()].copy_from_slice(HEADER);
    Ok(pdf)
}

#[cfg(test)]
mod tests {
    /// A figure with text says PDF 1.5 and uses no font file newer than that.
    #[test]
    fn pdfs_are_version_1_5_with_truetype_fonts() {
        let svg = r##"<svg xmlns="http://www.w3.org/2000/svg" width="120" height="40">
            <rect width="120" height="40" fill="#fff"/>
            <text x="4" y="24" font-family="Ubuntu" font-size="14">φ = π/2</text></svg>"##;
        let pdf = super::from_svg(svg).unwrap();
        assert!(pdf.starts_with(b"%PDF-1.5\n"), "{:?}", &pdf[..12]);
        let text = String::from_utf8_lossy(&pdf);
        assert!(text.contains("/FontFile2"), "the text's font is embedded");
        for newer in ["/OpenType", "/FontFile3", "/AESV", "/ObjStm"] {
            assert!(!text.contains(newer), "{newer} is in the PDF");
        }
        // The cross-reference table still points at each object's first byte.
        let xref = text.rfind("\nxref\n").expect("an xref table");
        let mut lines = text[xref + 6..].lines();
        let count: usize = lines
            .next()
            .unwrap()
            .split(' ')
            .nth(1)
            .unwrap()
            .parse()
            .unwrap();
        let mut checked = 0;
        for line in lines.take(count) {
            if let Some(offset) = line.trim_end().strip_suffix(" 00000 n") {
                let at: usize = offset.parse().unwrap();
                // Offsets count bytes (the text above is lossy past binary streams).
                let object = String::from_utf8_lossy(&pdf[at..(at + 16).min(pdf.len())]);
                assert!(object.contains(" 0 obj"), "offset {at} is at {object:?}");
                checked += 1;
            }
        }
        assert!(checked > 5, "only {checked} objects in the xref table");
    }
}
