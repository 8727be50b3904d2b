//! Saving the window's state as a scene file (Ctrl S) and opening one (Ctrl O, or a `.toml`
//! dropped on the window). Plain files and [`AppState`]: no window types, so the window and the
//! tests share the same code.

use super::state::AppState;
use crate::scene::Scene;
use std::path::{Path, PathBuf};

/// `rprpr-scene-N.toml` in the current directory, for the first N not taken.
pub fn default_save_path() -> PathBuf {
    super::numbered::first_unused("rprpr-scene", "toml")
}

/// Writes the state as a scene to `path` (natively complete or not at all:
/// [`crate::io::staged`]; in a page, a download named after `path`'s file name). Returns the
/// line the window shows.
pub fn save(state: &AppState, path: &Path) -> Result<String, String> {
    let scene = state
        .to_scene()
        .map_err(|e| format!("cannot save the scene: {e}"))?;
    let text = crate::scene::to_toml(&scene);
    let write = |path: &Path, bytes: &[u8]| crate::io::staged::write(path, bytes).map(|_| ());
    crate::platform::save_file(path, "application/toml", text.as_bytes(), write)
        .map(|saved| format!("scene {saved}"))
        .map_err(|e| format!("cannot save the scene: {e}"))
}

/// Reads the scene file at `path` and opens it as the Presets menu does. The window reads on
/// a thread of its own ([`read`] there, [`apply`] back on the window's), so that a slow or
/// endless file never freezes it; this does both at once.
pub fn open(state: &mut AppState, path: &Path) -> Result<String, String> {
    let scene = read(path)?;
    apply(state, &scene, path)
}

/// Reads and checks the scene file at `path`: a `.toml`, at most
/// [`crate::io::bounded::SCENE_LIMIT`] bytes, a valid scene. Plain data in and out, so it can
/// run away from the window's thread.
pub fn read(path: &Path) -> Result<Scene, String> {
    let is_toml = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("toml"));
    if !is_toml {
        return Err(format!(
            "{} is not a scene file: open a .toml scene (see `rprpr presets NAME --toml` or the scene format in docs/scenes.md)",
            path.display()
        ));
    }
    crate::scene::read(path).map_err(|e| format!("cannot open the scene: {e}"))
}

/// Checks the text of a scene file named `name` that the browser read (a file picked or
/// dropped on the page, at most [`crate::io::bounded::SCENE_LIMIT`] bytes), as [`read`] checks
/// a file.
pub fn parse_named(name: &str, text: &str) -> Result<Scene, String> {
    let path = Path::new(name);
    let is_toml = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("toml"));
    if !is_toml {
        return Err(format!(
            "{name} is not a scene file: open a .toml scene (see `rprpr presets NAME --toml` or the scene format in docs/scenes.md)"
        ));
    }
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    crate::scene::parse(text, &stem).map_err(|e| match e {
        crate::scene::SceneError::Syntax(m) => format!("cannot open the scene: {name}: {m}"),
        other => format!("cannot open the scene: {other}"),
    })
}

/// Opens a scene read by [`read`] from `path`: the state changes only if the scene is valid
/// for it, and `path` becomes the save target.
pub fn apply(state: &mut AppState, scene: &Scene, path: &Path) -> Result<String, String> {
    state
        .open_scene(scene)
        .map_err(|e| format!("cannot open the scene: {e}"))?;
    state.files.save_target = path.display().to_string();
    Ok(format!("opened {}", path.display()))
}

/// The scene files (`*.toml`) in `dir`, sorted by name, at most `limit` of them.
pub fn scene_files_in(dir: &Path, limit: usize) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.is_file()
                && p.extension()
                    .is_some_and(|e| e.eq_ignore_ascii_case("toml"))
        })
        .collect();
    files.sort();
    files.truncate(limit);
    files
}
