//! Reading an input file whole, with a bound (docs/ranges.md, "Input
//! files"): every file rprpr reads whole (scene files from the command line, `window FILE`,
//! Ctrl O or a drop; loop CSVs) goes through [`read_text`], so that an endless input
//! (`/dev/zero`, a FIFO that is never closed) or a huge file given by mistake (a video instead
//! of a scene) is refused with a clear message once the limit is reached, and memory never
//! holds more than the limit while it is refused.

use std::io::Read;
use std::path::Path;

/// The most a scene file may hold: about 3,000 times the largest preset, room for hundreds of
/// thousands of reference keyframes.
pub const SCENE_LIMIT: u64 = 16 << 20;

/// The most a loop CSV (`track --loop`) may hold: about three million `l1,l2` lines, more
/// than the tracker's 10,000,000 steps a loop could follow at useful spacing.
pub const LOOP_LIMIT: u64 = 64 << 20;

/// The size of one read: memory grows by at most this much beyond what has been read.
const CHUNK: usize = 1 << 20;

/// Why an input file could not be read.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ReadError {
    /// The path names a folder.
    #[error("{path} is a folder, not a {what}: give the path of a {what} inside it")]
    Folder {
        /// The path given.
        path: String,
        /// What the file should have been ("scene file", "loop CSV").
        what: &'static str,
    },
    /// A regular file larger than the limit (refused before reading it).
    #[error(
        "{path} is {size}, more than the {limit} a {what} may hold: is it the right file? ({hint})"
    )]
    TooLarge {
        /// The path given.
        path: String,
        /// What the file should have been.
        what: &'static str,
        /// The file's size, written for people.
        size: String,
        /// The limit, written for people.
        limit: String,
        /// What a file of this kind usually looks like.
        hint: &'static str,
    },
    /// A device, pipe or growing file that gave more than the limit without ending.
    #[error(
        "{path} gave more than {limit} without ending, more than a {what} may hold: it looks like a device or a pipe that never closes; give a regular {what} ({hint})"
    )]
    Endless {
        /// The path given.
        path: String,
        /// What the file should have been.
        what: &'static str,
        /// The limit, written for people.
        limit: String,
        /// What a file of this kind usually looks like.
        hint: &'static str,
    },
    /// The bytes are not UTF-8 text.
    #[error("{path} is not text (not UTF-8): a {what} is a text file ({hint})")]
    NotText {
        /// The path given.
        path: String,
        /// What the file should have been.
        what: &'static str,
        /// What a file of this kind usually looks like.
        hint: &'static str,
    },
    /// The operating system refused (missing file, no permission, ...).
    #[error("cannot read {what} {path}: {message}")]
    Os {
        /// The path given.
        path: String,
        /// What the file should have been.
        what: &'static str,
        /// The operating system's message.
        message: String,
    },
}

/// What kind of input a file is: its name in messages, its limit and a hint of its shape.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct InputKind {
    /// How messages name it ("scene file").
    pub what: &'static str,
    /// The most bytes it may hold.
    pub limit: u64,
    /// What such a file usually looks like, for the messages.
    pub hint: &'static str,
}

/// A scene file (`.toml`).
pub const SCENE: InputKind = InputKind {
    what: "scene file",
    limit: SCENE_LIMIT,
    hint: "a scene is a TOML file of a few kB, as `rprpr presets NAME --toml` prints",
};

/// A loop CSV (`l1,l2` lines).
pub const LOOP_CSV: InputKind = InputKind {
    what: "loop CSV",
    limit: LOOP_LIMIT,
    hint: "a loop is a CSV file with the header `l1,l2` and one joint point a line",
};

/// `bytes` for people: "16 MiB", "1.5 GiB", "812 bytes".
pub fn human_size(bytes: u64) -> String {
    const UNITS: [&str; 4] = ["KiB", "MiB", "GiB", "TiB"];
    if bytes < 1024 {
        return format!("{bytes} bytes");
    }
    let mut value = bytes as f64 / 1024.0;
    let mut unit = 0;
    while value >= 1024.0 && unit + 1 < UNITS.len() {
        value /= 1024.0;
        unit += 1;
    }
    if (value - value.round()).abs() < 0.05 {
        format!("{:.0} {}", value.round(), UNITS[unit])
    } else {
        format!("{value:.1} {}", UNITS[unit])
    }
}

/// Reads the file at `path` whole as UTF-8 text, refusing it once it holds more than
/// `kind.limit` bytes. A regular file is measured first and refused without a read; a device,
/// a FIFO or a file that grows is read in chunks and refused as soon as the limit is passed,
/// so memory holds at most the limit plus one chunk.
pub fn read_text(path: &Path, kind: InputKind) -> Result<String, ReadError> {
    let shown = path.display().to_string();
    let os = |e: std::io::Error| ReadError::Os {
        path: shown.clone(),
        what: kind.what,
        message: e.to_string(),
    };
    let too_large = |size: u64| {
        let (mut size_text, limit) = (human_size(size), human_size(kind.limit));
        // Just over the limit, both round alike: then say the bytes.
        if size_text == limit {
            size_text = format!("{size} bytes");
        }
        ReadError::TooLarge {
            path: shown.clone(),
            what: kind.what,
            size: size_text,
            limit,
            hint: kind.hint,
        }
    };
    let metadata = std::fs::metadata(path).map_err(os)?;
    if metadata.is_dir() {
        return Err(ReadError::Folder {
            path: shown,
            what: kind.what,
        });
    }
    if metadata.is_file() && metadata.len() > kind.limit {
        return Err(too_large(metadata.len()));
    }
    let file = std::fs::File::open(path).map_err(os)?;
    let bytes = read_at_most(file, kind.limit).map_err(os)?;
    let Some(bytes) = bytes else {
        // A regular file that grew past the limit since it was measured reads as too large;
        // anything else (a device, a pipe) as endless.
        return Err(if metadata.is_file() {
            too_large(kind.limit + 1)
        } else {
            ReadError::Endless {
                path: shown,
                what: kind.what,
                limit: human_size(kind.limit),
                hint: kind.hint,
            }
        });
    };
    String::from_utf8(bytes).map_err(|_| ReadError::NotText {
        path: shown,
        what: kind.what,
        hint: kind.hint,
    })
}

/// Reads `source` to its end if that comes within `limit` bytes; `None` if it holds more.
/// Reads in chunks of [`CHUNK`], so memory holds at most `limit + CHUNK` bytes.
pub fn read_at_most(mut source: impl Read, limit: u64) -> std::io::Result<Option<Vec<u8>>> {
    let mut bytes = Vec::new();
    let mut chunk = vec![0u8; CHUNK];
    loop {
        let n = match source.read(&mut chunk) {
            Ok(0) => return Ok(Some(bytes)),
            Ok(n) => n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e),
        };
        if bytes.len() as u64 + n as u64 > limit {
            return Ok(None);
        }
        // Grow exactly (never doubling past the limit): the reserve is what was read.
        bytes.reserve_exact(n);
        bytes.extend_from_slice(&chunk[..n]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_up_to_the_limit_and_refuses_one_byte_more() {
        let data = vec![b'a'; 3000];
        assert_eq!(read_at_most(&data[..], 3000).unwrap().unwrap().len(), 3000);
        assert_eq!(read_at_most(&data[..], 2999).unwrap(), None);
        assert_eq!(read_at_most(&data[..0], 0).unwrap().unwrap().len(), 0);
    }

    #[test]
    fn an_endless_source_is_refused_with_memory_bounded() {
        // std::io::repeat never ends: the read must stop at the limit.
        let limit = 5 * CHUNK as u64 + 7;
        assert_eq!(read_at_most(std::io::repeat(0), limit).unwrap(), None);
    }

    #[test]
    fn sizes_read_for_people() {
        assert_eq!(human_size(812), "812 bytes");
        assert_eq!(human_size(SCENE_LIMIT), "16 MiB");
        assert_eq!(human_size(LOOP_LIMIT), "64 MiB");
        assert_eq!(human_size(3 << 29), "1.5 GiB");
    }

    #[test]
    fn folders_large_files_and_binary_files_get_their_own_messages() {
        let dir = std::env::temp_dir().join(format!("rprpr-bounded-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let small = InputKind {
            what: "scene file",
            limit: 10,
            hint: "hint",
        };
        let folder = read_text(&dir, small).unwrap_err();
        assert!(matches!(folder, ReadError::Folder { .. }), "{folder}");
        assert!(folder.to_string().contains("is a folder"), "{folder}");

        let big = dir.join("big.toml");
        std::fs::write(&big, [b'#'; 11]).unwrap();
        let refused = read_text(&big, small).unwrap_err();
        assert!(matches!(refused, ReadError::TooLarge { .. }), "{refused}");
        assert!(
            refused.to_string().contains("11 bytes, more than the 10"),
            "{refused}"
        );
        std::fs::write(&big, [b'#'; 10]).unwrap();
        assert_eq!(read_text(&big, small).unwrap(), "##########");

        std::fs::write(&big, [0xff, 0xfe]).unwrap();
        let binary = read_text(&big, small).unwrap_err();
        assert!(matches!(binary, ReadError::NotText { .. }), "{binary}");

        let missing = read_text(&dir.join("missing.toml"), small).unwrap_err();
        assert!(matches!(missing, ReadError::Os { .. }), "{missing}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
