//! `rprpr track --loop FILE.csv`.

use super::{CliError, CliResult, csv, json};
use crate::model::{Design, fk, tracking::Tracker};
use clap::Args;
use serde_json::json;
use std::path::{Path, PathBuf};

/// Arguments of `rprpr track`.
#[derive(Debug, Args)]
pub struct TrackArgs {
    /// CSV file with header `l1,l2` and one joint point per line: a closed polyline (the last
    /// point may repeat the first).
    #[arg(long = "loop", value_name = "FILE.csv")]
    loop_file: PathBuf,
    /// Print one JSON document (solutions and permutation entries numbered from 1).
    #[arg(long, conflicts_with = "csv")]
    json: bool,
    /// Print every solution at every vertex along the loop as a CSV table (docs/cli.md, "Data
    /// as CSV").
    #[arg(long)]
    csv: bool,
}

/// Reads a `l1,l2` CSV polyline (at most [`crate::io::bounded::LOOP_LIMIT`] bytes), reporting
/// every bad line.
pub fn read_polyline(design: &Design, path: &Path) -> Result<Vec<[f64; 2]>, CliError> {
    let text = crate::io::bounded::read_text(path, crate::io::bounded::LOOP_CSV)
        .map_err(|e| CliError(e.to_string()))?;
    parse_polyline(design, &text).map_err(|e| CliError(format!("{}: {e}", path.display())))
}

/// Parses a `l1,l2` CSV polyline; all bad lines are listed in the error.
pub fn parse_polyline(design: &Design, text: &str) -> Result<Vec<[f64; 2]>, String> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let Some((_, header)) = lines.next() else {
        return Err(
            "the file is empty; expected a header line `l1,l2` and at least 3 points".into(),
        );
    };
    let columns: Vec<&str> = header.split(',').map(str::trim).collect();
    if columns != ["l1", "l2"] {
        return Err(format!("line 1 is '{header}', expected the header `l1,l2`"));
    }
    let mut points = Vec::new();
    let mut errors = Vec::new();
    for (index, line) in lines {
        match super::args::numbers::<2>(line, "a point") {
            Ok([l1, l2]) => match fk::check_lengths(design, l1, l2) {
                Ok(()) => points.push([l1, l2]),
                Err(e) => errors.push(format!("line {}: {e}", index + 1)),
            },
            Err(e) => errors.push(format!("line {}: {e}", index + 1)),
        }
    }
    if !errors.is_empty() {
        return Err(errors.join("; "));
    }
    if points.len() > 1 && points.first() == points.last() {
        points.pop();
    }
    if points.len() < 3 {
        return Err(format!(
            "a loop needs at least 3 distinct points, got {}",
            points.len()
        ));
    }
    Ok(points)
}

/// `rprpr track`.
pub fn run(design: &Design, a: TrackArgs) -> CliResult {
    let points = read_polyline(design, &a.loop_file)?;
    let started = std::time::Instant::now();
    let result = Tracker::around_loop(*design, &points)?;
    let elapsed = started.elapsed().as_secs_f64() * 1e3;
    if a.csv {
        csv::print(&along_loop_csv(design, &points));
        return Ok(());
    }
    if a.json {
        json::print(&json!({
            "numbering": "1-based: permutation entries count solutions from 1, as in `rprpr plan --json`",
            "design": json::design(design),
            "start": json::solutions(&result.start),
            "end": json::solutions(&result.end),
            "permutation": result.permutation.map(|p| p + 1),
            "changed": result.changed,
            "vertices": points.len(),
            "steps": result.steps,
            "forced_steps": result.forced_steps,
            "elapsed_ms": elapsed,
        }));
        return Ok(());
    }
    crate::outln!(
        "tracked {} vertices in {} steps ({elapsed:.2} ms)",
        points.len(),
        result.steps
    );
    for (i, p) in result.permutation.iter().enumerate() {
        let s = &result.start[i];
        crate::outln!(
            "  solution {} (phi = {:+.6}{:+.6}j, {}) -> ends as solution {}",
            i + 1,
            s.phi.re,
            s.phi.im,
            if s.real { "real" } else { "complex" },
            p + 1
        );
    }
    crate::outln!(
        "{}",
        if result.changed {
            "the loop permutes the solutions: assembly modes changed"
        } else {
            "every solution returns to itself"
        }
    );
    if result.forced_steps > 0 {
        crate::outln!(
            "note: the loop passes through a singularity {} time(s), where two solutions meet",
            result.forced_steps
        );
    }
    Ok(())
}

/// `track --csv`: `step,l1,l2,solution,real,y_re,y_im,phi_re,phi_im`. Step 0 is the first
/// vertex, step k the vertex k + 1, and the last step the first vertex again; `solution` is
/// the number (from 1) of the solution each tracked branch starts as, so its record at the
/// last step is where that solution ends (`permutation` of `--json`).
fn along_loop_csv(design: &Design, points: &[[f64; 2]]) -> String {
    let header = ["step", "l1", "l2"]
        .into_iter()
        .chain(csv::SOLUTION_COLUMNS);
    let mut table = csv::record(header);
    let mut records = |step: usize, tracker: &Tracker| {
        let [l1, l2] = tracker.joints();
        for (i, s) in tracker.solutions().iter().enumerate() {
            let at = [step.to_string(), csv::num(l1), csv::num(l2)];
            table += &csv::record(at.into_iter().chain(csv::solution_fields(i + 1, s)));
        }
    };
    // The same moves as `Tracker::around_loop`: from the first vertex round and back to it.
    let mut tracker = Tracker::new(*design, points[0][0], points[0][1]);
    records(0, &tracker);
    let closing = points.iter().skip(1).chain(std::iter::once(&points[0]));
    for (k, &[l1, l2]) in closing.enumerate() {
        tracker.move_to(l1, l2);
        records(k + 1, &tracker);
    }
    table
}
