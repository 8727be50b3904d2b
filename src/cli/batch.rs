//! `rprpr fk --batch`: JSON Lines in, one answer line per input line out (or, with `--csv`, a
//! CSV table with six records per good line).

use super::{CliError, CliResult, csv, json};
use crate::model::{Design, fk};
use serde::Deserialize;
use serde_json::json;
use std::io::{BufRead, Write};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Request {
    design: Option<[f64; 4]>,
    l1: f64,
    l2: f64,
}

/// How `fk --batch` answers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Answers {
    /// One JSON line per input line: the `fk --json` object, or `{"error": "line N: .."}`.
    JsonLines,
    /// A CSV table: a header, then the six solutions of each good line as records that start
    /// with the line's number; a bad line is reported on stderr instead.
    Csv,
}

/// Reads one line: the design and lengths asked for, or the reason it cannot be answered.
fn request(default: &Design, line: &str) -> Result<(Design, f64, f64), String> {
    if line.trim().is_empty() {
        return Err(
            "empty line; expected {\"design\": [a1, a2, b1, b2], \"l1\": .., \"l2\": ..}".into(),
        );
    }
    let r: Request = serde_json::from_str(line).map_err(|e| format!("not a valid request: {e}"))?;
    let design = match r.design {
        Some([a1, a2, b1, b2]) => Design::new(a1, a2, b1, b2).map_err(|e| e.to_string())?,
        None => *default,
    };
    fk::check_lengths(&design, r.l1, r.l2).map_err(|e| e.to_string())?;
    Ok((design, r.l1, r.l2))
}

/// The bytes that answer input line `number`.
fn answer(answers: Answers, number: usize, asked: Result<(Design, f64, f64), String>) -> Vec<u8> {
    match (answers, asked) {
        (Answers::JsonLines, Ok((design, l1, l2))) => json_line(&json::fk(&design, l1, l2)),
        (Answers::JsonLines, Err(e)) => json_line(&json!({"error": format!("line {number}: {e}")})),
        (Answers::Csv, Ok((design, l1, l2))) => {
            csv::fk_records(&[number.to_string()], &design, l1, l2).into_bytes()
        }
        (Answers::Csv, Err(e)) => {
            crate::errln!("error: line {number}: {e}");
            Vec::new()
        }
    }
}

fn json_line(v: &serde_json::Value) -> Vec<u8> {
    let mut bytes = serde_json::to_vec(v).unwrap_or_else(|_| b"null".to_vec());
    bytes.push(b'\n');
    bytes
}

/// The most bytes of one input line that are read; a longer line is answered with an error
/// (and the rest of it skipped), so a file without newlines cannot exhaust memory.
pub const MAX_LINE: usize = 1 << 20;

/// Reads requests from `input` until it ends, answering each line as `answers` says; never
/// stops early: a line that is not UTF-8, too long or malformed gets an error with its number
/// (an `"error"` line, or a message on stderr for CSV). A UTF-8 byte-order mark before line 1
/// is skipped, and a CR before the LF dropped. Fails at the end (exit status 1) if any line was
/// bad.
pub fn fk_lines(
    default: &Design,
    mut input: impl BufRead,
    mut output: impl Write,
    answers: Answers,
) -> CliResult {
    if answers == Answers::Csv {
        write(&mut output, csv::fk_header(&["line"]).as_bytes())?;
    }
    let mut bad = 0usize;
    let mut total = 0usize;
    let mut bytes = Vec::new();
    loop {
        bytes.clear();
        let (ended, too_long) = read_line(&mut input, &mut bytes).map_err(|e| {
            CliError(format!(
                "cannot read standard input after line {total}: {e}"
            ))
        })?;
        if ended && bytes.is_empty() {
            break;
        }
        total += 1;
        let mut text = bytes.as_slice();
        if total == 1 {
            text = text.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(text);
        }
        let text = text.strip_suffix(b"\n").unwrap_or(text);
        let text = text.strip_suffix(b"\r").unwrap_or(text);
        let answered = if too_long {
            Err(format!(
                "the line is longer than {MAX_LINE} bytes; one request is a short JSON object"
            ))
        } else {
            match std::str::from_utf8(text) {
                Ok(line) => request(default, line),
                Err(e) => Err(format!(
                    "not UTF-8 text (invalid byte at column {}); write the request as UTF-8 JSON",
                    e.valid_up_to() + 1
                )),
            }
        };
        bad += usize::from(answered.is_err());
        write(&mut output, &answer(answers, total, answered))?;
        if ended {
            break;
        }
    }
    if let Err(e) = output.flush() {
        let message = format!("cannot write standard output: {e}");
        crate::io::stdout::note(e);
        return Err(CliError(message));
    }
    if bad > 0 {
        let how = match answers {
            Answers::JsonLines => "each answered with an \"error\" line",
            Answers::Csv => "each reported above; the table holds the good ones",
        };
        return Err(CliError(format!(
            "{bad} of {total} input lines were bad ({how})"
        )));
    }
    Ok(())
}

/// Writes `bytes` to the answers' output; a failure is noted for the exit status.
fn write(output: &mut impl Write, bytes: &[u8]) -> CliResult {
    output.write_all(bytes).map_err(|e| {
        let message = format!("cannot write standard output: {e}");
        crate::io::stdout::note(e);
        CliError(message)
    })
}

/// Reads one line (with its LF) into `out`, keeping at most [`MAX_LINE`] bytes of it; returns
/// whether the input ended and whether the line was cut.
fn read_line(input: &mut impl BufRead, out: &mut Vec<u8>) -> std::io::Result<(bool, bool)> {
    let mut too_long = false;
    loop {
        let available = match input.fill_buf() {
            Ok(b) => b,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e),
        };
        if available.is_empty() {
            return Ok((true, too_long));
        }
        let (take, done) = match available.iter().position(|&b| b == b'\n') {
            Some(i) => (i + 1, true),
            None => (available.len(), false),
        };
        let room = MAX_LINE.saturating_sub(out.len());
        if take > room {
            too_long = true;
        }
        out.extend_from_slice(&available[..take.min(room)]);
        input.consume(take);
        if done {
            return Ok((false, too_long));
        }
    }
}
