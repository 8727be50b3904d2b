//! Names for the files the window writes without asking where: `STEM-N.EXT` in the current
//! directory, for the first N not taken (recordings, scene saves, screenshots).

use std::path::PathBuf;

/// `STEM-N.EXT` for the first N from 1 that names no existing file (`STEM.EXT` if ten thousand
/// are taken).
pub fn first_unused(stem: &str, ext: &str) -> PathBuf {
    (1..10_000)
        .map(|n| PathBuf::from(format!("{stem}-{n}.{ext}")))
        .find(|p| !p.exists())
        .unwrap_or_else(|| PathBuf::from(format!("{stem}.{ext}")))
}
