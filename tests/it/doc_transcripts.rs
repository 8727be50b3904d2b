//! The documentation's `$ rprpr ...` transcripts are true: every command shown in a ```text
//! block of README.md and of each `docs/*.md` (with the commands between them, like
//! `$ cat errors.txt`) is run as written, with bash, and its output (stdout and stderr together)
//! must match the lines shown under it. Each file's transcripts run in their order, in a scratch
//! folder of that file's own holding the repository's examples/, so that a later command may
//! read what an earlier one of the same file wrote.
//!
//! In the expected lines, `[..]` stands for any text within a line (timings, which differ from
//! run to run) and a line `...` for any number of lines (a long output cut short).

use crate::common;

/// One transcript: the command after `$ ` and the lines shown under it.
#[derive(Debug)]
struct Transcript {
    line: usize,
    command: String,
    expected: Vec<String>,
}

/// The transcripts of every ```text block of `text`.
fn transcripts(text: &str) -> Vec<Transcript> {
    let mut out: Vec<Transcript> = Vec::new();
    let mut in_text = false;
    let mut current: Option<Transcript> = None;
    for (i, line) in text.lines().enumerate() {
        if line.starts_with("```") {
            in_text = !in_text && line.trim() == "```text";
            out.extend(current.take());
            continue;
        }
        if !in_text {
            continue;
        }
        if let Some(command) = line.strip_prefix("$ ") {
            out.extend(current.take());
            current = Some(Transcript {
                line: i + 1,
                command: command.to_string(),
                expected: Vec::new(),
            });
        } else if let Some(t) = &mut current {
            t.expected.push(line.to_string());
        }
    }
    for t in &mut out {
        while t.expected.last().is_some_and(|l| l.trim().is_empty()) {
            t.expected.pop();
        }
    }
    out
}

/// Whether `actual` is `expected` with each `[..]` standing for any text.
fn line_matches(expected: &str, actual: &str) -> bool {
    let parts: Vec<&str> = expected.split("[..]").collect();
    if parts.len() == 1 {
        return expected == actual;
    }
    let (first, last) = (parts[0], parts[parts.len() - 1]);
    if !actual.starts_with(first) || actual.len() < first.len() + last.len() {
        return false;
    }
    let mut rest = &actual[first.len()..];
    for part in &parts[1..parts.len() - 1] {
        match rest.find(part) {
            Some(i) => rest = &rest[i + part.len()..],
            None => return false,
        }
    }
    rest.ends_with(last)
}

/// Whether the lines `actual` match `expected`, a line `...` standing for any number of lines.
fn lines_match(expected: &[String], actual: &[&str]) -> bool {
    match expected.split_first() {
        None => actual.is_empty(),
        Some((e, rest)) if e.trim() == "..." => {
            (0..=actual.len()).any(|skip| lines_match(rest, &actual[skip..]))
        }
        Some((e, rest)) => actual
            .split_first()
            .is_some_and(|(a, more)| line_matches(e, a) && lines_match(rest, more)),
    }
}

#[test]
fn the_matching_rules_work() {
    assert!(line_matches("tracked 8 in [..] ms", "tracked 8 in 0.31 ms"));
    assert!(!line_matches(
        "tracked 8 in [..] ms",
        "tracked 9 in 0.31 ms"
    ));
    assert!(line_matches("a[..]b[..]c", "a1b2c"));
    assert!(!line_matches("a[..]b[..]c", "a1c"));
    let e = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    assert!(lines_match(&e(&["a", "...", "z"]), &["a", "b", "c", "z"]));
    assert!(lines_match(&e(&["a", "...", "z"]), &["a", "z"]));
    assert!(!lines_match(&e(&["a", "...", "z"]), &["a", "b"]));
}

#[test]
fn transcripts_are_true() {
    let mut count = 0;
    let mut wrong = Vec::new();
    for doc in common::docs::documents() {
        let all = transcripts(&doc.text);
        if all.is_empty() {
            continue;
        }
        count += all.len();
        let tag = format!("transcripts-{}", doc.path.replace(['/', '.'], "-"));
        let scratch = common::Scratch::new(&tag);
        for t in &all {
            let out = scratch.run(&format!("{{ {}\n}} 2>&1", t.command));
            let text = String::from_utf8_lossy(&out.stdout);
            let actual: Vec<&str> = text.trim_end().lines().collect();
            if !lines_match(&t.expected, &actual) {
                wrong.push(format!(
                    "{} line {}: $ {}\n--- expected\n{}\n--- got\n{}",
                    doc.path,
                    t.line,
                    t.command,
                    t.expected.join("\n"),
                    actual.join("\n")
                ));
            }
        }
    }
    assert!(count >= 20, "only {count} transcripts found");
    assert!(wrong.is_empty(), "{}", wrong.join("\n\n"));
}
