//! Every relative link in README.md and `docs/*.md` leads somewhere: the file (or folder) it
//! names exists, and an `#anchor` is a heading of the Markdown file it points into (or of the
//! same file), by GitHub's rule for a heading's anchor. Links to other sites, and anything in
//! code (fenced blocks and `inline code`), are not checked.
//!
//! The code's own citations of the documentation are checked too: every `docs/NAME.md` that a
//! message or comment in src/, tests/, scripts/, ... names exists, and every `README "Section"`
//! (or `README, "Section"`, `README's "Section"`) that one names is a heading of README.md.

use crate::common;

use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// GitHub's anchor of a heading's text: lower case, every character but letters, digits, `-`,
/// `_` and spaces dropped, each space a `-`.
fn anchor(heading: &str) -> String {
    heading
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || matches!(c, '-' | '_' | ' '))
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// Whether `line` opens or closes a fenced code block.
fn is_fence(line: &str) -> bool {
    let t = line.trim_start_matches(' ');
    line.len() - t.len() <= 3 && (t.starts_with("```") || t.starts_with("~~~"))
}

/// The anchors of every heading of a Markdown text, a repeated one numbered as GitHub numbers
/// it (`x`, `x-1`, `x-2`).
fn anchors(text: &str) -> Vec<String> {
    let mut seen: HashMap<String, usize> = HashMap::new();
    let mut out = Vec::new();
    let mut fenced = false;
    for line in text.lines() {
        if is_fence(line) {
            fenced = !fenced;
            continue;
        }
        let hashes = line.len() - line.trim_start_matches('#').len();
        if fenced || !(1..=6).contains(&hashes) || !line[hashes..].starts_with(' ') {
            continue;
        }
        let base = anchor(line[hashes..].trim().trim_end_matches('#').trim());
        let n = seen.entry(base.clone()).or_insert(0);
        out.push(if *n == 0 {
            base.clone()
        } else {
            format!("{base}-{n}")
        });
        *n += 1;
    }
    out
}

/// `text` with its fenced code blocks and inline code spans blanked out (newlines kept, so
/// that line numbers stay), as Markdown shows no links there.
fn without_code(text: &str) -> String {
    let mut prose = String::new();
    let mut fenced = false;
    for line in text.lines() {
        if is_fence(line) {
            fenced = !fenced;
        } else if !fenced {
            prose.push_str(line);
        }
        prose.push('\n');
    }
    // Inline code: a run of n backticks up to the next run of exactly n, within a paragraph.
    let chars: Vec<char> = prose.chars().collect();
    let run = |i: usize| chars[i..].iter().take_while(|&&c| c == '`').count();
    let mut out = String::with_capacity(prose.len());
    let mut i = 0;
    while i < chars.len() {
        if chars[i] != '`' {
            out.push(chars[i]);
            i += 1;
            continue;
        }
        let n = run(i);
        let mut j = i + n;
        let close = loop {
            if j >= chars.len() || (chars[j] == '\n' && chars.get(j + 1) == Some(&'\n')) {
                break None;
            }
            if chars[j] == '`' {
                let m = run(j);
                if m == n {
                    break Some(j + m);
                }
                j += m;
            } else {
                j += 1;
            }
        };
        match close {
            Some(end) => {
                out.extend(
                    chars[i..end]
                        .iter()
                        .map(|&c| if c == '\n' { '\n' } else { ' ' }),
                );
                i = end;
            }
            None => {
                out.extend(&chars[i..i + n]);
                i += n;
            }
        }
    }
    out
}

/// The links of a Markdown text, `[text](target)` and `![alt](target)`, outside code: each
/// with its line number and target.
fn links(text: &str) -> Vec<(usize, String)> {
    let prose = without_code(text);
    let mut out = Vec::new();
    for (i, line) in prose.lines().enumerate() {
        let mut rest = line;
        while let Some(at) = rest.find("](") {
            rest = &rest[at + 2..];
            let target = rest.trim_start_matches('<');
            let end = target
                .find(|c: char| c.is_whitespace() || c == ')' || c == '>')
                .unwrap_or(target.len());
            out.push((i + 1, target[..end].to_string()));
        }
    }
    out
}

/// `path` with its `.` and `..` components resolved, `/`-separated.
fn normalize(path: &str) -> String {
    let mut parts: Vec<&str> = Vec::new();
    for part in path.split('/') {
        match part {
            "" | "." => {}
            ".." => {
                parts.pop();
            }
            p => parts.push(p),
        }
    }
    parts.join("/")
}

/// What is wrong with the relative links of `docs` (each a path from `root` and its text): a
/// line per broken link, naming the file, the line and what is missing. A Markdown target
/// among `docs` is checked against its text; any other is looked for under `root`.
fn broken_links(docs: &[(String, String)], root: &Path) -> Vec<String> {
    let texts: HashMap<&str, &str> = docs.iter().map(|(p, t)| (p.as_str(), t.as_str())).collect();
    let mut wrong = Vec::new();
    for (path, text) in docs {
        let dir = Path::new(path).parent().unwrap_or(Path::new(""));
        for (line, target) in links(text) {
            if target.contains("://") || target.starts_with("mailto:") {
                continue;
            }
            let (file, fragment) = match target.split_once('#') {
                Some((f, a)) => (f, Some(a)),
                None => (target.as_str(), None),
            };
            let resolved = if file.is_empty() {
                path.clone()
            } else {
                normalize(&format!("{}/{file}", dir.to_string_lossy()))
            };
            let on_disk: PathBuf = root.join(&resolved);
            let read;
            let target_text = match texts.get(resolved.as_str()) {
                Some(t) => Some(*t),
                None if on_disk.exists() => {
                    read = std::fs::read_to_string(&on_disk).ok();
                    read.as_deref()
                }
                None => {
                    wrong.push(format!(
                        "{path} line {line}: ({target}): {resolved} does not exist"
                    ));
                    continue;
                }
            };
            let Some(fragment) = fragment else { continue };
            let headings = match target_text {
                Some(t) if resolved.ends_with(".md") => anchors(t),
                _ => {
                    wrong.push(format!(
                        "{path} line {line}: ({target}): #{fragment} points into {resolved}, which is not a Markdown file"
                    ));
                    continue;
                }
            };
            if !headings.iter().any(|h| h == fragment) {
                wrong.push(format!(
                    "{path} line {line}: ({target}): {resolved} has no heading whose anchor is #{fragment}"
                ));
            }
        }
    }
    wrong
}

#[test]
fn anchors_follow_githubs_rule() {
    assert_eq!(anchor("Valid ranges"), "valid-ranges");
    assert_eq!(
        anchor("`rprpr link` — a link that opens a scene in the page"),
        "rprpr-link--a-link-that-opens-a-scene-in-the-page"
    );
    assert_eq!(
        anchor("The paper's phenomena, recorded"),
        "the-papers-phenomena-recorded"
    );
    assert_eq!(
        anchor("The design map: `rprpr design-map`"),
        "the-design-map-rprpr-design-map"
    );
    assert_eq!(anchor("The φ cylinder"), "the-φ-cylinder");
    assert_eq!(
        anchors("# A\n```sh\n# not a heading\n```\n## A\n### B #\n#nope\n"),
        ["a", "a-1", "b"]
    );
}

#[test]
fn links_are_found_outside_code_only() {
    let text = "See [a](x.md) and ![b](img/b.png \"title\").\n\
                `not [c](code.md)`, ``[d](e.md)``; [f](<g.md#h>)\n\
                ```text\n[i](fenced.md)\n```\n\
                `two\nlines [j](k.md)` [l](m.md)\n";
    let expected = [(1, "x.md"), (1, "img/b.png"), (2, "g.md#h"), (7, "m.md")];
    let expected = expected.map(|(l, t)| (l, t.to_string()));
    assert_eq!(links(text), expected);
}

/// The check itself fails on each kind of broken link, and passes the links that are good.
#[test]
fn broken_links_are_reported() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let doc = |p: &str, t: &str| (p.to_string(), t.to_string());
    let docs = [
        doc(
            "README.md",
            "# Top\n[ok](docs/a.md) [ok](docs/a.md#a-heading) [ok](#top) [ok](Cargo.toml)\n\
             [bad](docs/missing.md) [bad](docs/a.md#no-such) [bad](#nowhere) [bad](Cargo.toml#x)\n\
             [web](https://example.org/#x)\n",
        ),
        doc(
            "docs/a.md",
            "# A heading\n[ok](../README.md#top) [ok](images/../a.md) [bad](images/none.png)\n",
        ),
    ];
    let wrong = broken_links(&docs, root);
    assert_eq!(wrong.len(), 5, "{wrong:#?}");
    for (i, needle) in [
        "README.md line 3: (docs/missing.md): docs/missing.md does not exist",
        "README.md line 3: (docs/a.md#no-such): docs/a.md has no heading whose anchor is #no-such",
        "README.md line 3: (#nowhere): README.md has no heading whose anchor is #nowhere",
        "README.md line 3: (Cargo.toml#x): #x points into Cargo.toml, which is not a Markdown file",
        "docs/a.md line 2: (images/none.png): docs/images/none.png does not exist",
    ]
    .iter()
    .enumerate()
    {
        assert_eq!(wrong[i], *needle);
    }
}

#[test]
fn every_relative_link_in_the_docs_resolves() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let docs: Vec<(String, String)> = common::docs::documents()
        .into_iter()
        .map(|d| (d.path, d.text))
        .collect();
    let count: usize = docs.iter().map(|(_, t)| links(t).len()).sum();
    assert!(count >= 50, "only {count} links found");
    let wrong = broken_links(&docs, root);
    assert!(wrong.is_empty(), "broken links:\n{}", wrong.join("\n"));
}

/// Every text file under `dir` (recursively), with its path from `root`.
fn text_files(root: &Path, dir: &str, out: &mut Vec<(String, String)>) {
    let Ok(entries) = std::fs::read_dir(root.join(dir)) else {
        return;
    };
    for entry in entries {
        let entry = entry.unwrap();
        let name = entry.file_name().into_string().unwrap();
        let path = format!("{dir}/{name}");
        if entry.file_type().unwrap().is_dir() {
            if name != "__pycache__" && name != "snapshots" {
                text_files(root, &path, out);
            }
        } else if let Ok(text) = std::fs::read_to_string(entry.path()) {
            out.push((path, text));
        }
    }
}

#[test]
fn the_code_cites_docs_that_exist() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for dir in [
        "src", "shaders", "tests", "examples", "benches", "scripts", "web", ".ci",
    ] {
        text_files(root, dir, &mut files);
    }
    let readme = anchors(&std::fs::read_to_string(root.join("README.md")).unwrap());
    let mut cited = 0;
    let mut wrong = Vec::new();
    // This file's own examples of broken links and citations are not citations.
    let this = "tests/it/doc_links.rs";
    for (path, text) in files.iter().filter(|(p, _)| p != this) {
        for (i, line) in text.lines().enumerate() {
            let mut rest = line;
            while let Some(at) = rest.find("docs/") {
                rest = &rest[at..];
                let end = rest
                    .find(|c: char| !(c.is_ascii_alphanumeric() || "/._-".contains(c)))
                    .unwrap_or(rest.len());
                let name = rest[..end].trim_end_matches('.');
                if name.ends_with(".md") {
                    cited += 1;
                    if !root.join(name).is_file() {
                        wrong.push(format!("{path} line {}: {name} does not exist", i + 1));
                    }
                }
                rest = &rest[end.max(1)..];
            }
            for quote in ["README \"", "README, \"", "README's \""] {
                let mut rest = line;
                while let Some(at) = rest.find(quote) {
                    rest = &rest[at + quote.len()..];
                    let Some(end) = rest.find('"') else { break };
                    let section = &rest[..end];
                    if !readme.contains(&anchor(section)) {
                        wrong.push(format!(
                            "{path} line {}: README.md has no section \"{section}\" (the reference is in docs/)",
                            i + 1
                        ));
                    }
                    rest = &rest[end..];
                }
            }
        }
    }
    assert!(cited >= 3, "only {cited} citations of docs/*.md found");
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}
