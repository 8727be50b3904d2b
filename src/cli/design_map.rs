//! `rprpr design-map`: over a rectangle of the `(a1, a2)` plane, for fixed `b1, b2`, which
//! quadruple point can be encircled ([`crate::model::design_map`]); the GPU view rendered
//! offscreen, or with `--bare` the CPU classification one pixel per grid point; and the shares
//! of each class, and of the half `a1 > a2` where the paper's rule of thumb fails.

use super::args::{SizeArg, ThemeArg, numbers};
use super::output::{check_device_size, check_image_path, save_image, save_png};
use super::{CliError, CliResult, json};
use crate::model::Design;
use crate::model::design_map::{self, DesignClass, DesignRect};
use crate::render::design_map::bare_colour;
use crate::render::frame::default_design_map_range;
use crate::render::{
    BackendPreference, Frame, Layout, OffscreenRenderer, Panel, Range2, ViewRange,
};
use clap::Args;
use serde_json::json;
use std::path::PathBuf;
use std::str::FromStr;

/// Arguments of `rprpr design-map`.
#[derive(Debug, Args)]
pub struct DesignMapArgs {
    /// Where to write the PNG.
    #[arg(short, long, value_name = "F.png")]
    out: PathBuf,
    /// Platform length b1 in metres (default: the --design's).
    #[arg(long, allow_hyphen_values = true)]
    b1: Option<f64>,
    /// Platform length b2 in metres (default: the --design's).
    #[arg(long, allow_hyphen_values = true)]
    b2: Option<f64>,
    /// The rectangle of the (a1, a2) plane, A1MIN,A1MAX,A2MIN,A2MAX in metres (default: a
    /// square about the origin of twice the larger b each way, grown to hold the design).
    #[arg(
        long,
        value_name = "A1MIN,A1MAX,A2MIN,A2MAX",
        allow_hyphen_values = true
    )]
    range: Option<RangeArg>,
    /// Image size in pixels, WIDTHxHEIGHT (with --bare: the grid).
    #[arg(long, default_value = "1200x800", value_name = "WxH")]
    size: SizeArg,
    /// Write the CPU classification only, one pixel per grid point over exactly --range:
    /// lambda_pi #009E73, lambda_0 #CC79A7, neither #3C4350, a1 = a2 #FFFFFF.
    #[arg(long)]
    bare: bool,
    /// Colour theme of the view (not of --bare).
    #[arg(long, value_enum, default_value_t = ThemeArg::Dark)]
    theme: ThemeArg,
    /// Print the summary as one JSON document.
    #[arg(long)]
    json: bool,
}

/// `--range A1MIN,A1MAX,A2MIN,A2MAX`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RangeArg(pub DesignRect);

impl FromStr for RangeArg {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let [a1_min, a1_max, a2_min, a2_max] = numbers::<4>(s, "--range A1MIN,A1MAX,A2MIN,A2MAX")?;
        if !(a1_min < a1_max && a2_min < a2_max) {
            return Err(format!(
                "--range {s}: the rectangle is empty; needs A1MIN < A1MAX and A2MIN < A2MAX"
            ));
        }
        for v in [a1_min, a1_max, a2_min, a2_max] {
            crate::model::limits::BASE
                .check("--range edge", v)
                .map_err(|e| e.to_string())?;
        }
        Ok(RangeArg(DesignRect {
            a1_min,
            a1_max,
            a2_min,
            a2_max,
        }))
    }
}

/// The most grid points `--bare` classifies (a 8192 x 8192 grid).
const MAX_BARE_PIXELS: u64 = 1 << 26;

/// Checks one platform length given on the command line.
fn platform_length(name: &str, value: f64) -> Result<f64, CliError> {
    if !value.is_finite() || value <= 0.0 {
        return Err(CliError(format!(
            "--{name} {value}: must be a positive length in metres (the platform's {name})"
        )));
    }
    crate::model::limits::PLATFORM
        .check(&format!("--{name}"), value)
        .map_err(|e| CliError(e.to_string()))
}

/// `rprpr design-map`.
pub fn run(design: &Design, a: DesignMapArgs) -> CliResult {
    check_image_path("design-map", &a.out, super::output::IMAGE_FORMATS)?;
    let b1 = platform_length("b1", a.b1.unwrap_or(design.b1))?;
    let b2 = platform_length("b2", a.b2.unwrap_or(design.b2))?;
    // The design marked on the map: the --design's a1, a2 with these b1, b2.
    let marked = Design::new(design.a1, design.a2, b1, b2)?;
    let rect = a.range.map(|r| r.0).unwrap_or_else(|| {
        let r = default_design_map_range(&marked);
        DesignRect {
            a1_min: r.x_min,
            a1_max: r.x_max,
            a2_min: r.y_min,
            a2_max: r.y_max,
        }
    });
    let (width, height) = (a.size.width, a.size.height);
    if a.bare && u64::from(width) * u64::from(height) > MAX_BARE_PIXELS {
        return Err(CliError(format!(
            "--size {width}x{height}: --bare classifies at most {MAX_BARE_PIXELS} grid points"
        )));
    }

    let started = std::time::Instant::now();
    let (w, h) = (width as usize, height as usize);
    let grid = design_map::classify_grid(&rect, b1, b2, w, h);
    let elapsed_ms = started.elapsed().as_secs_f64() * 1e3;
    let summary = design_map::summarize(&rect, &grid, w, h);

    if a.bare {
        let mut image = image::RgbImage::new(width, height);
        for (pixel, class) in image.pixels_mut().zip(&grid) {
            pixel.0 = bare_colour(*class);
        }
        save_image(
            &a.out,
            image.as_raw(),
            width,
            height,
            image::ExtendedColorType::Rgb8,
        )?;
    } else {
        render_view(&marked, &a, rect, width, height)?;
    }

    let class = design_map::classify(marked.a1, marked.a2, b1, b2);
    if a.json {
        let shares: serde_json::Map<String, serde_json::Value> = DesignClass::ALL
            .iter()
            .map(|c| (c.name().to_string(), json!(summary.share(*c))))
            .collect();
        let counts: serde_json::Map<String, serde_json::Value> = DesignClass::ALL
            .iter()
            .map(|c| (c.name().to_string(), json!(summary.counts[c.index()])))
            .collect();
        let range = [rect.a1_min, rect.a1_max, rect.a2_min, rect.a2_max].map(json::num);
        json::print(&json!({
            "b1": json::num(b1),
            "b2": json::num(b2),
            "range": range,
            "width": width,
            "height": height,
            "shares": shares,
            "counts": counts,
            "a1_greater_than_a2": {
                "points": summary.a1_above,
                "lambda_pi_not_enclosable": summary.rule_fails,
                "rule_of_thumb_fails_share": summary.rule_failure_share(),
            },
            "design": {"a1": json::num(marked.a1), "a2": json::num(marked.a2), "class": class.name()},
            "classify_ms": elapsed_ms,
            "out": a.out.display().to_string(),
            "bare": a.bare,
        }));
    } else {
        let pct = |c: DesignClass| 100.0 * summary.share(c);
        crate::outln!(
            "design map for b1 = {b1} m, b2 = {b2} m over a1 in [{}, {}], a2 in [{}, {}] m, {width}x{height} points:",
            rect.a1_min,
            rect.a1_max,
            rect.a2_min,
            rect.a2_max
        );
        crate::outln!(
            "  lambda_pi can be encircled: {:6.2} %",
            pct(DesignClass::LambdaPi)
        );
        crate::outln!(
            "  lambda_0 can be encircled:  {:6.2} %",
            pct(DesignClass::Lambda0)
        );
        crate::outln!(
            "  neither:                    {:6.2} %",
            pct(DesignClass::Neither)
        );
        if summary.counts[DesignClass::Invalid.index()] > 0 {
            crate::outln!(
                "  on the line a1 = a2 (no robot): {} points",
                summary.counts[DesignClass::Invalid.index()]
            );
        }
        match summary.rule_failure_share() {
            Some(f) => crate::outln!(
                "  of the half a1 > a2, lambda_pi can NOT be encircled on {:.2} % (the rule of thumb fails there)",
                100.0 * f
            ),
            None => crate::outln!("  no point of the rectangle has a1 > a2"),
        }
        crate::outln!(
            "  the design a1 = {}, a2 = {}: {}",
            marked.a1,
            marked.a2,
            class.name()
        );
        crate::outln!(
            "wrote {} (classified in {elapsed_ms:.1} ms)",
            a.out.display()
        );
    }
    Ok(())
}

/// The GPU view of the map, offscreen, into `--out`.
fn render_view(
    design: &Design,
    a: &DesignMapArgs,
    rect: DesignRect,
    width: u32,
    height: u32,
) -> CliResult {
    let l = crate::render::frame::default_joint_point(design);
    let mut frame = Frame::at_joints(*design, l[0], l[1]);
    frame.theme = a.theme.into();
    frame.ranges.design_map = ViewRange {
        range: Range2::new(rect.a1_min, rect.a1_max, rect.a2_min, rect.a2_max),
        // A --range given is shown exactly; the default square keeps equal aspect.
        equal_aspect: a.range.is_none(),
    };
    let mut r = OffscreenRenderer::new(BackendPreference::from_env().unwrap_or_default())?;
    check_device_size(&r.gpu, width, height)?;
    let pixels = r.render(&frame, &Layout::single(Panel::DesignMap, width, height))?;
    save_png(&a.out, &pixels, width, height)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_parse_and_reject_empty_rectangles() {
        let r: RangeArg = "-1,1,-2,2".parse().unwrap();
        assert_eq!(r.0.a2_min, -2.0);
        assert!("1,1,0,2".parse::<RangeArg>().unwrap_err().contains("empty"));
        assert!("0,1,2".parse::<RangeArg>().is_err());
        assert!("0,1,nan,2".parse::<RangeArg>().is_err());
    }
}
