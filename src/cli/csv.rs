//! CSV shapes of the command line's output (`--csv`): a header row, then one record per line,
//! numbers written so that they read back exactly (README "Data as CSV" lists the columns and
//! their units).

use crate::model::{Design, Solution};

/// A number as the shortest decimal that parses back to the same `f64` (as the JSON output
/// writes it), with negative zero written as `0.0`; very large or small values get an
/// exponent (`1e-12`), which every CSV reader accepts.
pub fn num(v: f64) -> String {
    format!("{:?}", if v == 0.0 { 0.0 } else { v })
}

/// A flag as `1` or `0` (spreadsheets and MATLAB read it as a number).
pub fn flag(b: bool) -> &'static str {
    if b { "1" } else { "0" }
}

/// Joins fields into one record with its line end. The fields are numbers or plain words, so
/// none needs quoting.
pub fn record<S: AsRef<str>>(fields: impl IntoIterator<Item = S>) -> String {
    let mut line = String::new();
    for (i, f) in fields.into_iter().enumerate() {
        if i > 0 {
            line.push(',');
        }
        line.push_str(f.as_ref());
    }
    line.push('\n');
    line
}

/// The columns of one solution: `solution` (1 to 6), `real` (1 or 0), `y_re, y_im` (m),
/// `phi_re, phi_im` (rad).
pub const SOLUTION_COLUMNS: [&str; 6] = ["solution", "real", "y_re", "y_im", "phi_re", "phi_im"];

/// The fields of [`SOLUTION_COLUMNS`] for solution number `number` (1-based).
pub fn solution_fields(number: usize, s: &Solution) -> [String; 6] {
    [
        number.to_string(),
        flag(s.real).to_string(),
        num(s.y.re),
        num(s.y.im),
        num(s.phi.re),
        num(s.phi.im),
    ]
}

/// The header of `fk --csv`, after `prefix` (`fk --batch --csv` puts `line` first).
pub fn fk_header(prefix: &[&str]) -> String {
    let design = ["a1", "a2", "b1", "b2", "l1", "l2"];
    record(prefix.iter().chain(&design).chain(&SOLUTION_COLUMNS))
}

/// The six records of one forward-kinematics solve, each after `prefix`: the design and the
/// lengths (m) repeated on each, then [`SOLUTION_COLUMNS`], in the order of `fk --json`.
pub fn fk_records(prefix: &[String], design: &Design, l1: f64, l2: f64) -> String {
    let r = crate::model::fk::solve(design, l1, l2);
    let given = [design.a1, design.a2, design.b1, design.b2, l1, l2].map(num);
    r.solutions
        .iter()
        .enumerate()
        .map(|(i, s)| {
            record(
                prefix
                    .iter()
                    .chain(&given)
                    .chain(&solution_fields(i + 1, s)),
            )
        })
        .collect()
}

/// Prints a whole table (header and records) on stdout.
pub fn print(table: &str) {
    crate::outln!("{}", table.strip_suffix('\n').unwrap_or(table));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_back_exactly() {
        for v in [
            0.1,
            -0.0,
            1.0,
            1e-12,
            -std::f64::consts::PI,
            1.0 / 3.0,
            6.02e23,
        ] {
            let text = num(v);
            let back: f64 = text.parse().unwrap();
            assert_eq!(back, if v == 0.0 { 0.0 } else { v }, "{text}");
            assert!(!text.starts_with('-') || v < 0.0, "{text}");
        }
        assert_eq!(record(["a", "b"]), "a,b\n");
    }
}
