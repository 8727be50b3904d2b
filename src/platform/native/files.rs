//! Files natively: a save is written where its path says, the Open dialog and winit's dropped
//! files open scenes, the window's own clipboard (egui-winit's) copies, and there is no page
//! with an address or a fragment. The web side (`web/files.rs`) has the same functions.

/// What a picked or dropped file gave: its name and text, or why it was refused.
pub type Picked = Result<(String, String), String>;

/// Writes a file the person saves: natively `write(path, bytes)` (the caller's staged write,
/// complete or not at all). Returns the line the window shows.
pub fn save_file(
    path: &std::path::Path,
    _mime: &str,
    bytes: &[u8],
    write: impl FnOnce(&std::path::Path, &[u8]) -> std::io::Result<()>,
) -> Result<String, String> {
    write(path, bytes).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(format!("saved to {}", path.display()))
}

/// The page's address: natively there is no page.
pub fn page_address() -> Option<String> {
    None
}

/// The page's fragment: natively there is no page.
pub fn fragment() -> Option<String> {
    None
}

/// Natively the window's own clipboard copies (egui-winit's): `false` says so, and `done` is
/// not called.
pub fn copy_text(_text: &str, _done: impl FnOnce(Result<(), String>) + 'static) -> bool {
    false
}

/// Natively the window shows its own Open dialog: `false` says so, and `done` is not called.
pub fn pick_file(_accept: &str, _limit: u64, _done: impl FnOnce(Picked) + 'static) -> bool {
    false
}

/// Natively winit reports dropped files itself (`WindowEvent::DroppedFile`): nothing to watch.
pub fn watch_drops(_limit: u64, _on_drop: impl Fn(Picked) + 'static) {}
