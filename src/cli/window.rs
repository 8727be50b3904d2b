//! `rprpr` with no command, or `rprpr window`: the interactive application.

use super::{CliError, CliResult, load_scene};
use crate::app::AppState;
use crate::model::Design;
use crate::render::BackendPreference;
use clap::Args;
use std::path::PathBuf;

/// Arguments of `rprpr window`.
#[derive(Debug, Args, Default)]
pub struct WindowArgs {
    /// Open with this scene file loaded.
    #[arg(value_name = "SCENE.toml")]
    scene: Option<PathBuf>,
    /// Open with this preset loaded (see `rprpr presets`).
    #[arg(long, conflicts_with = "scene")]
    preset: Option<String>,
    /// Initial size of the window's drawing area in pixels, WIDTHxHEIGHT (default 1600x900
    /// logical pixels).
    #[arg(long, value_name = "WxH")]
    size: Option<super::args::SizeArg>,
    /// Say which GPU adapter is used.
    #[arg(long)]
    verbose: bool,
}

/// The application's starting state for these arguments.
pub fn initial_state(
    design: Option<Design>,
    scene: Option<&PathBuf>,
    preset: Option<&str>,
) -> Result<AppState, CliError> {
    let mut state = AppState::new(design.unwrap_or_default());
    if scene.is_some() || preset.is_some() {
        let mut scene = load_scene(scene, preset)?;
        if let Some(d) = design {
            scene.design = d;
        }
        state.open_scene(&scene)?;
    }
    Ok(state)
}

/// Opens the window.
pub fn run(design: Option<Design>, a: WindowArgs) -> CliResult {
    let state = initial_state(design, a.scene.as_ref(), a.preset.as_deref())?;
    let preference = BackendPreference::from_env().unwrap_or(BackendPreference::Auto);
    let size = a.size.map(|s| [s.width, s.height]);
    crate::app::window::run(state, preference, size, a.verbose).map_err(|e| CliError(e.to_string()))
}
