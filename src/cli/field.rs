//! `rprpr field`: the real-solution count over a joint-space grid, on all cores.

use super::args::{SizeArg, ViewArg};
use super::output::{OUTSIDE_COLOUR, R4_COLOUR};
use super::{CliError, CliResult, json};
use crate::model::{Design, singular};
use clap::Args;
use rayon::prelude::*;
use serde_json::json;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// Arguments of `rprpr field`.
#[derive(Debug, Args)]
pub struct FieldArgs {
    /// The joint-space rectangle, L1MIN,L1MAX,L2MIN,L2MAX in metres.
    #[arg(
        long,
        value_name = "L1MIN,L1MAX,L2MIN,L2MAX",
        allow_hyphen_values = true
    )]
    view: ViewArg,
    /// Grid size in pixels, WIDTHxHEIGHT.
    #[arg(long, value_name = "WxH")]
    size: SizeArg,
    /// Print one JSON document.
    #[arg(long, conflicts_with = "csv")]
    json: bool,
    /// Print the histogram as a CSV table `real_solutions,pixels,share` (docs/cli.md, "Data
    /// as CSV"; the grid itself is --out's picture).
    #[arg(long)]
    csv: bool,
    /// Also write the grid as a PNG (R4 in one colour, the rest in another).
    #[arg(short, long, value_name = "F.png")]
    out: Option<PathBuf>,
}

/// Real-solution counts at the pixel centres, row by row from the top (x = l1 left to right,
/// y = l2 bottom to top).
pub fn counts(design: &Design, view: &ViewArg, size: &SizeArg) -> Vec<u8> {
    let (w, h) = (size.width as usize, size.height as usize);
    let dx = (view.l1_max - view.l1_min) / w as f64;
    let dy = (view.l2_max - view.l2_min) / h as f64;
    let mut out = vec![0u8; w * h];
    out.par_chunks_mut(w).enumerate().for_each(|(row, line)| {
        let l2 = view.l2_max - (row as f64 + 0.5) * dy;
        for (col, cell) in line.iter_mut().enumerate() {
            let l1 = view.l1_min + (col as f64 + 0.5) * dx;
            *cell = singular::real_count(design, l1, l2);
        }
    });
    out
}

/// `rprpr field`.
pub fn run(design: &Design, a: FieldArgs) -> CliResult {
    let started = std::time::Instant::now();
    a.view.check(design).map_err(CliError)?;
    if let Some(path) = &a.out {
        super::output::check_image_path("field", path, super::output::IMAGE_FORMATS)?;
    }
    let grid = counts(design, &a.view, &a.size);
    let mut histogram: BTreeMap<String, usize> = BTreeMap::new();
    let mut tally = [0usize; 5];
    for &c in &grid {
        tally[c as usize] += 1;
    }
    for (count, &n) in tally.iter().enumerate() {
        if n > 0 || count == 0 || count == 4 {
            histogram.insert(count.to_string(), n);
        }
    }
    let elapsed = started.elapsed().as_secs_f64() * 1e3;
    if let Some(path) = &a.out {
        let mut image = image::RgbImage::new(a.size.width, a.size.height);
        for (pixel, &c) in image.pixels_mut().zip(&grid) {
            pixel.0 = if c == 4 { R4_COLOUR } else { OUTSIDE_COLOUR };
        }
        super::output::save_image(
            path,
            image.as_raw(),
            a.size.width,
            a.size.height,
            image::ExtendedColorType::Rgb8,
        )?;
    }
    if a.csv {
        let total = grid.len() as f64;
        let mut table = super::csv::record(["real_solutions", "pixels", "share"]);
        for (k, &n) in &histogram {
            table +=
                &super::csv::record([k.clone(), n.to_string(), super::csv::num(n as f64 / total)]);
        }
        super::csv::print(&table);
    } else if a.json {
        json::print(
            &json!({"real_count_histogram": histogram, "width": a.size.width, "height": a.size.height, "elapsed_ms": elapsed}),
        );
    } else {
        let total = grid.len() as f64;
        for (k, n) in &histogram {
            crate::outln!(
                "{k} real solutions: {n} pixels ({:.2} %)",
                100.0 * *n as f64 / total
            );
        }
    }
    Ok(())
}
