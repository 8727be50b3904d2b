//! `rprpr fk --batch`: JSON Lines in, one answer line per input line out.

use super::{CliError, CliResult, csv, json_line};
use crate::model::{Design, ForwardKinematics, fk, fk_lanes};
use rayon::prelude::*;
use serde::Deserialize;
use serde_json::json;
use std::io::{BufRead, BufReader, Read, Write};
use std::ops::Range;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Request {
    design: Option<[f64; 4]>,
    l1: f64,
    l2: f64,
}

/// Parses and checks one request: the design and lengths to solve, or the reason the line
/// cannot be answered.
fn answer(default: &Design, line: &str) -> Result<(Design, f64, f64), String> {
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

/// The most bytes of one input line that are read; a longer line is answered with an error
/// (and the rest of it skipped), so a file without newlines cannot exhaust memory.
pub const MAX_LINE: usize = 1 << 20;

/// How `fk --batch` answers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Answers {
    /// One JSON line per input line: the `fk --json` object, or `{"error": "line N: .."}`.
    JsonLines,
    /// A CSV table: a header, then the six solutions of each good line as records that start
    /// with the line's number; a bad line is reported on stderr instead.
    Csv,
}

/// Lines read before they are answered together (on every core), at most: enough to keep the
/// cores busy, few enough to bound the memory.
const CHUNK_LINES: usize = 16_384;
/// Bytes of input read before they are answered together, at most (a line may pass it).
const CHUNK_BYTES: usize = 8 << 20;
/// Bytes read from the input at a time: a file gives this much at once, a pipe what it holds.
const INPUT_BUFFER: usize = 1 << 20;
/// Lines one task answers: a few hundred microseconds of work, so splitting costs little.
const TASK_LINES: usize = 256;

/// Whether reading the input can wait on another program, or never does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// A pipe or a terminal: a read may wait for a program that waits for our answers.
    MayWait,
    /// A file or memory: a read never waits on anyone, so the next chunk is read while this
    /// one is answered.
    NeverWaits,
}

/// Reads requests from `input` until it ends, writing one line per input line; never stops
/// early: a line that is not UTF-8, too long or malformed gets an `"error"` line with its
/// number. A UTF-8 byte-order mark before line 1 is skipped, and a CR before the LF dropped.
/// Fails at the end (exit status 1) if any line was bad.
///
/// The lines are answered in chunks, together on all cores, and written (and flushed) in their
/// order; while one chunk's answers are written, the next chunk is being answered on the other
/// cores. From a source that may wait, a chunk is the lines already waiting in `input`'s
/// buffer, and it never waits for more input while it holds unanswered lines, so a program
/// that writes one request and waits for its answer gets it. From a source that never waits,
/// the chunk after is read meanwhile too.
pub fn fk_lines(
    default: &Design,
    input: impl Read,
    mut output: impl Write,
    answers: Answers,
    source: Source,
) -> CliResult {
    let mut input = BufReader::with_capacity(INPUT_BUFFER, input);
    if answers == Answers::Csv {
        output
            .write_all(csv::fk_header(&["line"]).as_bytes())
            .map_err(write_failed)?;
    }
    let never_waits = source == Source::NeverWaits;
    let mut bad = 0usize;
    let mut total = 0usize;
    let (mut chunk, mut next) = (Chunk::default(), Chunk::default());
    // Two sets of output buffers: one being written while the other is filled.
    let mut filling = Answered::default();
    let mut written = Answered::default();
    let mut read = chunk.read(&mut input, never_waits);
    loop {
        let first = total + 1;
        // Answer this chunk on the pool while this thread writes the previous one (and,
        // from a source that never waits, reads the next).
        let mut chunk_bad = 0;
        let mut write_result = Ok(());
        let mut read_ahead = None;
        rayon::in_place_scope(|scope| {
            scope.spawn(|_| {
                chunk_bad = filling.answer(default, &chunk.text, &chunk.lines, first, answers);
            });
            write_result = written.write(&mut output);
            if never_waits && !read.ended && read.failed.is_none() {
                read_ahead = Some(next.read(&mut input, true));
            }
        });
        write_result?;
        bad += chunk_bad;
        total += chunk.lines.len();
        std::mem::swap(&mut filling, &mut written);
        if let Some(e) = read.failed {
            written.write(&mut output)?;
            return Err(CliError(format!(
                "cannot read standard input after line {total}: {e}"
            )));
        }
        if read.ended {
            break;
        }
        read = match read_ahead {
            Some(read) => read,
            None => {
                // Answers still unwritten must go out before anything could wait for input.
                if written.tasks > 0 && !holds_a_line(&input) {
                    written.write(&mut output)?;
                }
                next.read(&mut input, never_waits)
            }
        };
        std::mem::swap(&mut chunk, &mut next);
    }
    written.write(&mut output)?;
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

/// One chunk of input lines: their bytes, and each line's range in them with whether it was
/// cut at [`MAX_LINE`]. Kept from chunk to chunk, so that its buffers are not made again.
#[derive(Default)]
struct Chunk {
    text: Vec<u8>,
    lines: Vec<(Range<usize>, bool)>,
}

/// How reading a chunk ended: with the input's end, or with an error after its lines.
struct ReadEnd {
    ended: bool,
    failed: Option<std::io::Error>,
}

impl Chunk {
    /// Reads the next chunk: at most [`CHUNK_LINES`] lines or [`CHUNK_BYTES`] bytes, and,
    /// unless the input `never_waits`, no more than `input`'s buffer holds once it has a line
    /// (another read could wait for input while these lines are unanswered).
    fn read(&mut self, input: &mut BufReader<impl Read>, never_waits: bool) -> ReadEnd {
        self.text.clear();
        self.lines.clear();
        let mut end = ReadEnd {
            ended: false,
            failed: None,
        };
        while self.lines.len() < CHUNK_LINES && self.text.len() < CHUNK_BYTES {
            if !never_waits && !self.lines.is_empty() && input.buffer().is_empty() {
                break;
            }
            let start = self.text.len();
            match read_line(input, &mut self.text) {
                Ok((true, _)) if self.text.len() == start => end.ended = true,
                Ok((ended, too_long)) => {
                    self.lines.push((start..self.text.len(), too_long));
                    end.ended = ended;
                }
                Err(e) => end.failed = Some(e),
            }
            if end.ended || end.failed.is_some() {
                break;
            }
        }
        end
    }
}

/// Whether `input`'s buffer holds a whole line, so that reading it cannot wait for input.
fn holds_a_line(input: &BufReader<impl Read>) -> bool {
    input.buffer().contains(&b'\n')
}

/// The answers of one chunk: an output buffer and the error messages of each task, kept from
/// chunk to chunk (fresh buffers would cost a page fault per 4 KiB written).
#[derive(Default)]
struct Answered {
    buffers: Vec<(Vec<u8>, Vec<String>)>,
    /// How many of `buffers` hold answers not yet written.
    tasks: usize,
}

impl Answered {
    /// Answers the `lines` of `text` (the first is line number `first`) on every core;
    /// returns how many were bad.
    fn answer(
        &mut self,
        default: &Design,
        text: &[u8],
        lines: &[(Range<usize>, bool)],
        first: usize,
        answers: Answers,
    ) -> usize {
        self.tasks = lines.len().div_ceil(TASK_LINES);
        if self.buffers.len() < self.tasks {
            self.buffers.resize_with(self.tasks, Default::default);
        }
        lines
            .par_chunks(TASK_LINES)
            .zip(self.buffers.par_iter_mut())
            .enumerate()
            .map(|(k, (task, (out, errors)))| {
                out.clear();
                errors.clear();
                let mut writer = json_line::FkWriter::default();
                // Every line parsed first, then the good ones solved together (four at a time,
                // `fk_lanes`), then the answers written in order.
                let requests: Vec<Result<(Design, f64, f64), String>> = task
                    .iter()
                    .enumerate()
                    .map(|(i, (range, too_long))| {
                        let number = first + k * TASK_LINES + i;
                        parse_line(default, &text[range.clone()], *too_long, number)
                    })
                    .collect();
                let good: Vec<(Design, f64, f64)> = requests
                    .iter()
                    .filter_map(|r| r.as_ref().ok().copied())
                    .collect();
                let mut solved = Vec::with_capacity(good.len());
                fk_lanes::solve_each(good.len(), |i| good[i], &mut solved);
                let mut solutions = solved.iter();
                let mut bad = 0;
                for (i, request) in requests.iter().enumerate() {
                    let number = first + k * TASK_LINES + i;
                    let sinks = Sinks {
                        out,
                        errors,
                        writer: &mut writer,
                    };
                    let answer = if request.is_ok() {
                        solutions.next()
                    } else {
                        None
                    };
                    match (request, answer) {
                        (Ok((design, _, _)), Some(r)) => {
                            write_answer(design, r, number, answers, sinks)
                        }
                        (Err(e), _) => {
                            write_error(e, number, answers, sinks);
                            bad += 1;
                        }
                        (Ok(_), None) => unreachable!("one answer for every good request"),
                    }
                }
                bad
            })
            .sum::<usize>()
    }

    /// Writes the answers held (errors on stderr), flushes, and holds none after.
    fn write(&mut self, output: &mut impl Write) -> CliResult {
        if self.tasks == 0 {
            return Ok(());
        }
        for (bytes, errors) in &self.buffers[..self.tasks] {
            for e in errors {
                crate::errln!("{e}");
            }
            output.write_all(bytes).map_err(write_failed)?;
        }
        self.tasks = 0;
        output.flush().map_err(write_failed)
    }
}

/// The error of a failed write on standard output, noted for the exit status.
fn write_failed(e: std::io::Error) -> CliError {
    let message = format!("cannot write standard output: {e}");
    crate::io::stdout::note(e);
    CliError(message)
}

/// Where a task's answers go: its output bytes, its error messages (CSV), and what its JSON
/// Lines writer keeps from line to line.
struct Sinks<'a> {
    out: &'a mut Vec<u8>,
    errors: &'a mut Vec<String>,
    writer: &'a mut json_line::FkWriter,
}

/// Parses and checks input line `number` (its bytes with their LF, if any, and whether it
/// was cut at [`MAX_LINE`]): the request, or what is wrong with it.
fn parse_line(
    default: &Design,
    line: &[u8],
    too_long: bool,
    number: usize,
) -> Result<(Design, f64, f64), String> {
    let mut text = line;
    if number == 1 {
        text = text.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(text);
    }
    let text = text.strip_suffix(b"\n").unwrap_or(text);
    let text = text.strip_suffix(b"\r").unwrap_or(text);
    if too_long {
        return Err(format!(
            "the line is longer than {MAX_LINE} bytes; one request is a short JSON object"
        ));
    }
    match std::str::from_utf8(text) {
        Ok(line) => answer(default, line),
        Err(e) => Err(format!(
            "not UTF-8 text (invalid byte at column {}); write the request as UTF-8 JSON",
            e.valid_up_to() + 1
        )),
    }
}

/// Writes the answer `r` to line `number` into `sinks.out`: as JSON Lines the solutions with a
/// newline, as CSV the six records.
fn write_answer(
    design: &Design,
    r: &ForwardKinematics,
    number: usize,
    answers: Answers,
    sinks: Sinks,
) {
    if answers == Answers::Csv {
        // "NUMBER," without an allocation: at most 20 digits and the comma.
        let mut start = [0u8; 24];
        let room = start.len();
        let mut cursor = &mut start[..];
        let _ = write!(cursor, "{number},");
        let used = room - cursor.len();
        csv::write_solved_records(sinks.out, &start[..used], design, r);
        return;
    }
    json_line::write_fk_with(sinks.out, sinks.writer, design, r);
    sinks.out.push(b'\n');
}

/// Reports what is wrong with line `number`: as JSON Lines an `"error"` line in `sinks.out`,
/// as CSV a message in `sinks.errors`.
fn write_error(e: &str, number: usize, answers: Answers, sinks: Sinks) {
    if answers == Answers::Csv {
        sinks.errors.push(format!("error: line {number}: {e}"));
        return;
    }
    let error = json!({"error": format!("line {number}: {e}")});
    // Serialising a string map into a Vec cannot fail.
    let _ = serde_json::to_writer(&mut *sinks.out, &error);
    sinks.out.push(b'\n');
}

/// Reads one line (with its LF) into `out`, keeping at most [`MAX_LINE`] bytes of it; returns
/// whether the input ended and whether the line was cut.
fn read_line(input: &mut impl BufRead, out: &mut Vec<u8>) -> std::io::Result<(bool, bool)> {
    let mut too_long = false;
    let start = out.len();
    loop {
        let available = match input.fill_buf() {
            Ok(b) => b,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e),
        };
        if available.is_empty() {
            return Ok((true, too_long));
        }
        // memchr's vectorised search: a byte-by-byte scan was most of this thread's reading.
        let (take, done) = match memchr::memchr(b'\n', available) {
            Some(i) => (i + 1, true),
            None => (available.len(), false),
        };
        let room = MAX_LINE.saturating_sub(out.len() - start);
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Gives its bytes in reads of 1 to 997 bytes, as a pipe gives what it holds.
    struct Trickle<'a> {
        bytes: &'a [u8],
        step: usize,
    }

    impl Read for Trickle<'_> {
        fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
            self.step = (self.step * 31 + 7) % 997;
            let n = (self.step + 1).min(buf.len()).min(self.bytes.len());
            buf[..n].copy_from_slice(&self.bytes[..n]);
            self.bytes = &self.bytes[n..];
            Ok(n)
        }
    }

    /// Reading ahead (a source that never waits) answers exactly as reading only what is
    /// there (one that may wait, here in short reads): the same bytes and the same error, over
    /// several chunks, as JSON Lines and as CSV.
    #[test]
    fn reading_ahead_answers_as_reading_what_is_there() {
        let mut input = String::new();
        for i in 0..(2 * CHUNK_LINES + 123) {
            let l1 = 0.05 + 1.9 * ((i * 7919) % 5000) as f64 / 5000.0;
            input += &if i % 777 == 5 {
                "{\"l1\": 1.0}\n".to_string()
            } else {
                format!("{{\"l1\": {l1}, \"l2\": 0.6}}\n")
            };
        }
        let design = Design::default();
        for answers in [Answers::JsonLines, Answers::Csv] {
            let mut ahead = Vec::new();
            let ahead_result = fk_lines(
                &design,
                input.as_bytes(),
                &mut ahead,
                answers,
                Source::NeverWaits,
            );
            let mut there = Vec::new();
            let trickle = Trickle {
                bytes: input.as_bytes(),
                step: 1,
            };
            let there_result = fk_lines(&design, trickle, &mut there, answers, Source::MayWait);
            assert!(ahead == there, "{answers:?}: the answers differ");
            let (Err(a), Err(b)) = (ahead_result, there_result) else {
                panic!("the bad lines must fail both");
            };
            assert_eq!(a.0, b.0);
            assert!(
                a.0.starts_with("43 of 32891 input lines were bad"),
                "{}",
                a.0
            );
        }
    }
}
