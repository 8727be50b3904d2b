//! `rprpr fk --batch`: JSON Lines in, one answer line per input line out.

use super::kinematics::fk_json;
use super::{CliError, CliResult};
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

/// Answers one line: the forward-kinematics document, or the reason it cannot be answered.
fn answer(default: &Design, line: &str) -> Result<serde_json::Value, String> {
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
    fk::check_lengths(r.l1, r.l2).map_err(|e| e.to_string())?;
    Ok(fk_json(&design, r.l1, r.l2))
}

/// Reads requests from `input` until it ends, writing one line per input line; never stops
/// early. Fails at the end (exit status 1) if any line was bad.
pub fn fk_lines(default: &Design, input: impl BufRead, mut output: impl Write) -> CliResult {
    let mut bad = 0usize;
    let mut total = 0usize;
    for line in input.lines() {
        let line = line.map_err(|e| CliError(format!("cannot read standard input: {e}")))?;
        total += 1;
        let out = match answer(default, &line) {
            Ok(v) => v,
            Err(e) => {
                bad += 1;
                json!({"error": format!("line {total}: {e}")})
            }
        };
        let written = serde_json::to_writer(&mut output, &out)
            .map_err(std::io::Error::from)
            .and_then(|_| output.write_all(b"\n"));
        if let Err(e) = written {
            if e.kind() == std::io::ErrorKind::BrokenPipe {
                return Ok(());
            }
            return Err(CliError(format!("cannot write standard output: {e}")));
        }
    }
    output.flush().ok();
    if bad > 0 {
        return Err(CliError(format!(
            "{bad} of {total} input lines were bad (each answered with an \"error\" line)"
        )));
    }
    Ok(())
}
