//! CSV shapes of the command line's output (`--csv`): a header row, then one record per line,
//! numbers written so that they read back exactly (docs/cli.md, "Data as CSV", lists the columns
//! and their units).

use crate::model::{Design, Solution};
use std::io::Write;

/// A number as the shortest decimal that parses back to the same `f64` (as the JSON output
/// writes it), with negative zero written as `0.0`; very large or small values get an
/// exponent (`1e-12`), which every CSV reader accepts.
pub fn num(v: f64) -> String {
    format!("{:?}", if v == 0.0 { 0.0 } else { v })
}

/// Appends `v` exactly as [`num`] writes it (Rust's `{:?}`), without allocating.
///
/// The shortest round-trip digits come from `zmij` (the formatter of the JSON output, four
/// times faster than `{:?}`), whose text is the same as `{:?}`'s wherever both write plain
/// decimals, and both write them for `1e-4 <= |v| < 1e16`. Two shortest digit strings can be
/// equally close to `v`, where `zmij` rounds the tie to even and `{:?}` up: that, numbers
/// outside the range, and non-finite ones go through `{:?}` itself.
pub fn write_num(out: &mut Vec<u8>, v: f64) {
    if v == 0.0 {
        out.extend_from_slice(b"0.0");
        return;
    }
    let abs = v.abs();
    if (1e-4..1e16).contains(&abs) {
        let mut buffer = zmij::Buffer::new();
        let text = buffer.format_finite(v).as_bytes();
        if !text.contains(&b'e') && !may_be_a_tie(v, text) {
            out.extend_from_slice(text);
            return;
        }
    }
    // Writing into a Vec cannot fail.
    let _ = write!(out, "{v:?}");
}

/// Whether `v`'s exact value could lie halfway between two shortest decimals, one of them
/// `text` (a plain decimal): the exact binary value `m 2^k` (`m` odd) has its last non-zero
/// decimal digit at `10^-f` for `f = -k > 0` (`m 5^f / 10^f`), or at `10^0` or above for an
/// integer; a tie puts it exactly one place after the last digit of `text`.
fn may_be_a_tie(v: f64, text: &[u8]) -> bool {
    let bits = v.to_bits();
    let (field, fraction) = ((bits >> 52) & 0x7ff, bits & ((1 << 52) - 1));
    let (k, m) = if field == 0 {
        (-1074, fraction)
    } else {
        (field as i64 - 1075, fraction | (1 << 52))
    };
    let f = -(k + i64::from(m.trailing_zeros()));
    // Most values have far more binary places than a 17-digit decimal from 1e-4 up can end at
    // (10^-21 at the lowest): no tie without reading the text.
    if f > 21 {
        return false;
    }
    // The power of ten of text's last significant digit.
    let point = text.iter().position(|&b| b == b'.').unwrap_or(text.len());
    let last = text
        .iter()
        .rposition(|&b| b.is_ascii_digit() && b != b'0')
        .unwrap_or(0);
    let last_power = if last < point {
        (point - last) as i64 - 1
    } else {
        point as i64 - last as i64
    };
    if f > 0 {
        -f == last_power - 1
    } else {
        last_power >= 1
    }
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
    let mut start = Vec::new();
    for field in prefix {
        start.extend_from_slice(field.as_bytes());
        start.push(b',');
    }
    let mut out = Vec::new();
    write_fk_records(&mut out, &start, design, l1, l2);
    // Only ASCII was written.
    String::from_utf8(out).unwrap_or_default()
}

/// [`fk_records`] appended to `out`, each record starting with the bytes `start` (the prefix's
/// fields, each followed by its comma): the given values are formatted once for all six.
pub fn write_fk_records(out: &mut Vec<u8>, start: &[u8], design: &Design, l1: f64, l2: f64) {
    write_solved_records(out, start, design, &crate::model::fk::solve(design, l1, l2));
}

/// [`write_fk_records`] of solutions solved already (`r`, at the lengths it holds).
pub fn write_solved_records(
    out: &mut Vec<u8>,
    start: &[u8],
    design: &Design,
    r: &crate::model::ForwardKinematics,
) {
    let (l1, l2) = (r.l1, r.l2);
    let mut given = Vec::with_capacity(160);
    given.extend_from_slice(start);
    for v in [design.a1, design.a2, design.b1, design.b2, l1, l2] {
        write_num(&mut given, v);
        given.push(b',');
    }
    for (i, s) in r.solutions.iter().enumerate() {
        out.extend_from_slice(&given);
        out.push(b'1' + i as u8);
        out.push(b',');
        out.extend_from_slice(flag(s.real).as_bytes());
        for v in [s.y.re, s.y.im, s.phi.re, s.phi.im] {
            out.push(b',');
            write_num(out, v);
        }
        out.push(b'\n');
    }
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

    /// `write_num` against `num` (Rust's `{:?}`) on `v`.
    fn same_as_debug(v: f64) {
        let mut out = Vec::new();
        write_num(&mut out, v);
        assert_eq!(String::from_utf8(out).unwrap(), num(v), "{:e}", v);
    }

    #[test]
    fn write_num_writes_what_num_writes() {
        // Every power of ten and its neighbours (the layouts switch at 1e-4 and 1e16).
        for e in -324..=308 {
            let p: f64 = format!("1e{e}").parse().unwrap();
            for v in [
                p,
                p * 1.5,
                p * 0.999_999_999_999,
                p * 1.000_000_000_1,
                -p,
                9.99 * p,
            ] {
                same_as_debug(v);
            }
        }
        for v in [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.1,
            1e-4,
            9.999_999_999_999_999e-5,
            1e16,
            9_999_999_999_999_998.0,
            123_456_789.0,
            0.000_123,
            5e-324,
            f64::MIN_POSITIVE,
            f64::MAX,
            -f64::MAX,
            std::f64::consts::PI,
            1.0 / 3.0,
            100.0,
            120.5,
            1e15,
            1e21,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ] {
            same_as_debug(v);
        }
        // Random bit patterns: every magnitude, and digits of every length.
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        for _ in 0..300_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            same_as_debug(f64::from_bits(state));
            // And numbers of the size the solutions have.
            same_as_debug((state >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0);
        }
    }

    #[test]
    fn records_are_the_fields_joined() {
        let d = Design::default();
        for (l1, l2) in [(1.0, 0.7), (0.2, 0.05), (2.0, 1.4), (0.0, 0.0)] {
            let r = crate::model::fk::solve(&d, l1, l2);
            let given = [d.a1, d.a2, d.b1, d.b2, l1, l2].map(num);
            let want: String = r
                .solutions
                .iter()
                .enumerate()
                .map(|(i, s)| {
                    let prefix = ["17".to_string()];
                    record(
                        prefix
                            .iter()
                            .chain(&given)
                            .chain(&solution_fields(i + 1, s)),
                    )
                })
                .collect();
            assert_eq!(fk_records(&["17".to_string()], &d, l1, l2), want);
        }
    }
}
