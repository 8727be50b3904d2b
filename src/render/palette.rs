//! Colours for a projector: high contrast on a dark and a light theme, and six solution colours
//! that stay distinguishable under the common colour-vision deficiencies.
//!
//! The solution colours are six of the eight Okabe-Ito colours (Okabe & Ito, "Color Universal
//! Design", 2008), chosen to differ in lightness as well as hue so that deuteranopes, protanopes
//! and tritanopes can still tell them apart; markers also carry their number. On the light
//! theme the hues are darkened (in linear light, hue kept) to WCAG AA against white: markers
//! and lines to at least 3:1, and the text drawn in a solution's colour (its number) to at
//! least 4.5:1, so that a projector's washed-out white still leaves them readable. The
//! contrast of every text and marker colour against what it is drawn on is tested below.

/// A colour in linear RGB with straight (not premultiplied) alpha, as the shaders take it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rgba {
    /// Red, linear, 0..1.
    pub r: f32,
    /// Green, linear, 0..1.
    pub g: f32,
    /// Blue, linear, 0..1.
    pub b: f32,
    /// Opacity, 0..1.
    pub a: f32,
}

/// sRGB transfer function: encoded 0..1 to linear 0..1.
fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

impl Rgba {
    /// An opaque colour from sRGB bytes.
    pub fn from_srgb8([r, g, b]: [u8; 3]) -> Self {
        let f = |v: u8| srgb_to_linear(f32::from(v) / 255.0);
        Rgba {
            r: f(r),
            g: f(g),
            b: f(b),
            a: 1.0,
        }
    }

    /// An opaque colour from `0xRRGGBB`.
    pub const fn hex(rgb: u32) -> Srgb {
        Srgb([(rgb >> 16) as u8, (rgb >> 8) as u8, rgb as u8])
    }

    /// The same colour with opacity `a`.
    pub fn with_alpha(self, a: f32) -> Self {
        Rgba { a, ..self }
    }

    /// Linear interpolation in linear RGB: `t = 0` gives `self`, `1` gives `other`.
    pub fn mix(self, other: Rgba, t: f32) -> Self {
        let l = |x: f32, y: f32| x + (y - x) * t;
        Rgba {
            r: l(self.r, other.r),
            g: l(self.g, other.g),
            b: l(self.b, other.b),
            a: l(self.a, other.a),
        }
    }

    /// As an array `[r, g, b, a]` for GPU buffers.
    pub fn to_array(self) -> [f32; 4] {
        [self.r, self.g, self.b, self.a]
    }

    /// As a wgpu clear colour.
    pub fn to_wgpu(self) -> wgpu::Color {
        wgpu::Color {
            r: f64::from(self.r),
            g: f64::from(self.g),
            b: f64::from(self.b),
            a: f64::from(self.a),
        }
    }
}

/// An sRGB colour as written in design tools; [`Srgb::linear`] converts it for the GPU.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Srgb(pub [u8; 3]);

impl Srgb {
    /// The colour in linear RGB, opaque.
    pub fn linear(self) -> Rgba {
        Rgba::from_srgb8(self.0)
    }
}

/// Dark (the default, for projection in a dimmed room) or light.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Theme {
    /// Light marks on a near-black ground.
    #[default]
    Dark,
    /// Dark marks on white.
    Light,
}

impl Theme {
    /// The name used in scene files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Theme::Dark => "dark",
            Theme::Light => "light",
        }
    }

    /// The theme of a name from [`Theme::name`].
    pub fn from_name(name: &str) -> Option<Theme> {
        [Theme::Dark, Theme::Light]
            .into_iter()
            .find(|t| t.name() == name)
    }
}

/// Every colour the views use, for one theme.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Palette {
    /// Behind everything (the clear colour).
    pub background: Rgba,
    /// Thin border around each panel.
    pub panel_border: Rgba,
    /// Titles and tick labels.
    pub text: Rgba,
    /// Secondary text (axis titles' units, captions).
    pub text_muted: Rgba,
    /// Axis frame and tick marks.
    pub axis: Rgba,
    /// Grid lines at the ticks.
    pub grid: Rgba,
    /// Joint space: inside R4 (four real assembly modes).
    pub r4: Rgba,
    /// Joint space: outside R4 (no real assembly mode).
    pub outside: Rgba,
    /// Singularity curves (joint and task space).
    pub curve: Rgba,
    /// The quadruple point lambda_0 (a circle; magenta as in the paper).
    pub lambda_0: Rgba,
    /// The quadruple point lambda_pi (a square; green as in the paper).
    pub lambda_pi: Rgba,
    /// Fill of the current-point marker (the paper's small white square).
    pub marker: Rgba,
    /// Outline that separates markers from what lies under them.
    pub marker_outline: Rgba,
    /// The joint-space trail of the motion so far.
    pub trail: Rgba,
    /// The PD reference point and path.
    pub reference: Rgba,
    /// Task space: the region where `det J > 0`.
    pub task_positive: Rgba,
    /// Task space: the region where `det J < 0`.
    pub task_negative: Rgba,
    /// Solution `i` is drawn in `solutions[i]` in every view, for as long as it is tracked
    /// (markers, spheres, legs: at least 3:1 against the background).
    pub solutions: [Rgba; 6],
    /// Text in solution `i`'s colour (its number beside a ghost of the robot): the same hue,
    /// at least 4.5:1 against the background.
    pub solution_text: [Rgba; 6],
}

/// Okabe-Ito orange, sky blue, bluish green, yellow, vermillion, reddish purple.
const OKABE_ITO: [Srgb; 6] = [
    Rgba::hex(0xE69F00),
    Rgba::hex(0x56B4E9),
    Rgba::hex(0x009E73),
    Rgba::hex(0xF0E442),
    Rgba::hex(0xD55E00),
    Rgba::hex(0xCC79A7),
];

/// The same hues, darkened where needed for marker contrast (>= 3:1) against white.
const OKABE_ITO_ON_WHITE: [Srgb; 6] = [
    Rgba::hex(0xC08400),
    Rgba::hex(0x2B8CC4),
    Rgba::hex(0x009E73),
    Rgba::hex(0x9A9227),
    Rgba::hex(0xD55E00),
    Rgba::hex(0xB0578C),
];

/// The same hues darkened further for text (>= 4.5:1) against white.
const OKABE_ITO_TEXT_ON_WHITE: [Srgb; 6] = [
    Rgba::hex(0x9B6A00),
    Rgba::hex(0x387AA0),
    Rgba::hex(0x00835F),
    Rgba::hex(0x7C761E),
    Rgba::hex(0xBE5300),
    Rgba::hex(0xA15E83),
];

impl Palette {
    /// The palette of `theme`.
    pub fn of(theme: Theme) -> Palette {
        match theme {
            Theme::Dark => Palette {
                background: Rgba::hex(0x0B0E13).linear(),
                panel_border: Rgba::hex(0x2A323D).linear(),
                text: Rgba::hex(0xF2F4F7).linear(),
                text_muted: Rgba::hex(0xBCC3CE).linear(),
                axis: Rgba::hex(0xC8CED8).linear(),
                grid: Rgba::hex(0xFFFFFF).linear().with_alpha(0.10),
                r4: Rgba::hex(0x1F4F86).linear(),
                outside: Rgba::hex(0x141920).linear(),
                curve: Rgba::hex(0xFFC857).linear(),
                lambda_0: Rgba::hex(0xFF4FD8).linear(),
                lambda_pi: Rgba::hex(0x3EE07A).linear(),
                marker: Rgba::hex(0xFFFFFF).linear(),
                marker_outline: Rgba::hex(0x000000).linear(),
                trail: Rgba::hex(0xE8ECF2).linear().with_alpha(0.85),
                reference: Rgba::hex(0xFF6B6B).linear(),
                task_positive: Rgba::hex(0x1B3A5C).linear(),
                task_negative: Rgba::hex(0x3A2A1C).linear(),
                solutions: OKABE_ITO.map(Srgb::linear),
                solution_text: OKABE_ITO.map(Srgb::linear),
            },
            Theme::Light => Palette {
                background: Rgba::hex(0xFFFFFF).linear(),
                panel_border: Rgba::hex(0xC9CFD8).linear(),
                text: Rgba::hex(0x11151A).linear(),
                text_muted: Rgba::hex(0x47505C).linear(),
                axis: Rgba::hex(0x2B323B).linear(),
                grid: Rgba::hex(0x000000).linear().with_alpha(0.12),
                r4: Rgba::hex(0xA3C8EE).linear(),
                outside: Rgba::hex(0xF3F4F6).linear(),
                curve: Rgba::hex(0xC0392B).linear(),
                lambda_0: Rgba::hex(0xC2189E).linear(),
                lambda_pi: Rgba::hex(0x11883A).linear(),
                marker: Rgba::hex(0xFFFFFF).linear(),
                marker_outline: Rgba::hex(0x000000).linear(),
                trail: Rgba::hex(0x1D232B).linear().with_alpha(0.85),
                reference: Rgba::hex(0xD62828).linear(),
                task_positive: Rgba::hex(0xD3E4F5).linear(),
                task_negative: Rgba::hex(0xF5E3D0).linear(),
                solutions: OKABE_ITO_ON_WHITE.map(Srgb::linear),
                solution_text: OKABE_ITO_TEXT_ON_WHITE.map(Srgb::linear),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// WCAG relative luminance of a linear colour.
    fn luminance(c: Rgba) -> f32 {
        0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b
    }

    fn contrast(a: Rgba, b: Rgba) -> f32 {
        let (la, lb) = (luminance(a), luminance(b));
        (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
    }

    /// WCAG AA in both themes: every text colour at least 4.5:1 against each ground it is
    /// drawn on (the panel's background; titles and tick labels also over the joint space's
    /// and task space's fields), every marker and line colour at least 3:1 against the
    /// background (and the singularity curves against both joint-space fields).
    #[test]
    fn text_and_marks_have_wcag_aa_contrast_in_both_themes() {
        for theme in [Theme::Dark, Theme::Light] {
            let p = Palette::of(theme);
            let fields = [p.r4, p.outside, p.task_positive, p.task_negative];
            let mut texts = vec![("text", p.text), ("muted text", p.text_muted)];
            for (i, c) in p.solution_text.iter().enumerate() {
                texts.push((["1", "2", "3", "4", "5", "6"][i], *c));
            }
            for (name, colour) in &texts {
                let c = contrast(*colour, p.background);
                assert!(c >= 4.5, "{theme:?}: {name} on the background is {c:.2}:1");
            }
            for (name, colour) in [("text", p.text), ("muted text", p.text_muted)] {
                for field in fields {
                    let c = contrast(colour, field);
                    assert!(c >= 4.5, "{theme:?}: {name} on a field is {c:.2}:1");
                }
            }
            let mut marks = vec![
                ("axis", p.axis),
                ("curve", p.curve),
                ("lambda_0", p.lambda_0),
                ("lambda_pi", p.lambda_pi),
                ("reference", p.reference),
            ];
            for (i, c) in p.solutions.iter().enumerate() {
                marks.push((["1", "2", "3", "4", "5", "6"][i], *c));
            }
            for (name, colour) in marks {
                let c = contrast(colour, p.background);
                assert!(c >= 3.0, "{theme:?}: marker {name} is {c:.2}:1");
            }
            for field in [p.r4, p.outside] {
                let c = contrast(p.curve, field);
                assert!(c >= 3.0, "{theme:?}: curve on a field is {c:.2}:1");
            }
        }
    }

    /// The text colours keep their marker's hue (Okabe-Ito stays recognisable): the same
    /// ordering of the channels, only darker or the same.
    #[test]
    fn text_colours_keep_their_hue() {
        for theme in [Theme::Dark, Theme::Light] {
            let p = Palette::of(theme);
            for (m, t) in p.solutions.iter().zip(p.solution_text) {
                let order = |c: Rgba| {
                    let v = [c.r, c.g, c.b];
                    let mut idx = [0, 1, 2];
                    idx.sort_by(|a, b| v[*a].total_cmp(&v[*b]));
                    idx
                };
                assert_eq!(order(*m), order(t), "{theme:?}");
                assert!(luminance(t) <= luminance(*m) + 1e-6, "{theme:?}");
            }
        }
    }

    #[test]
    fn srgb_round_trip_endpoints() {
        assert_eq!(Rgba::from_srgb8([0, 0, 0]).r, 0.0);
        assert!((Rgba::from_srgb8([255, 255, 255]).g - 1.0).abs() < 1e-6);
    }
}
