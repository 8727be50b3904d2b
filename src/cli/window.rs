//! `rprpr` with no command, or `rprpr window`: the interactive application.

use super::{CliError, CliResult, load_scene};
use crate::app::AppState;
use crate::app::window::{RecordRequest, WindowOptions};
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
    /// Start the scene's motion at once (its path, or its dynamics).
    #[arg(long)]
    play: bool,
    /// Record the window from the start into FILE (.gif, .png, .mp4, or FOLDER/); Ctrl R
    /// stops and starts recording too.
    #[arg(long, value_name = "FILE")]
    record: Option<PathBuf>,
    /// With --record: stop after this many seconds and close the window once the file is
    /// written (for scripts).
    #[arg(long, value_name = "S", requires = "record")]
    record_seconds: Option<f64>,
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
    let scene_path = scene;
    if scene.is_some() || preset.is_some() {
        let mut scene = load_scene(scene, preset)?;
        if let Some(d) = design {
            scene = scene.with_design(d)?;
        }
        state.open_scene(&scene)?;
        // Ctrl S saves back to the file the window was opened with, as an editor does.
        if let Some(path) = scene_path {
            state.files.save_target = path.display().to_string();
        }
    }
    Ok(state)
}

/// Opens the window.
pub fn run(design: Option<Design>, a: WindowArgs) -> CliResult {
    let mut state = initial_state(design, a.scene.as_ref(), a.preset.as_deref())?;
    if a.play && !state.start_scene() {
        return Err(CliError(
            "--play starts a scene's motion: give a scene file or --preset NAME".into(),
        ));
    }
    let record = match a.record {
        None => None,
        Some(path) => {
            // Say now, not after the window opened, if the file cannot be made.
            let format = crate::record::Format::for_path(&path)?;
            super::output::check_output(&path, format)?;
            if let Some(s) = a.record_seconds
                && !(s.is_finite() && s > 0.0 && s <= 3600.0)
            {
                return Err(CliError(format!(
                    "--record-seconds {s} must be a number of seconds in (0, 3600]"
                )));
            }
            Some(RecordRequest {
                path,
                seconds: a.record_seconds,
            })
        }
    };
    let preference = BackendPreference::from_env().unwrap_or(BackendPreference::Auto);
    let options = WindowOptions {
        size: a.size.map(|s| [s.width, s.height]),
        verbose: a.verbose,
        record,
    };
    crate::app::window::run(state, preference, options).map_err(|e| CliError(e.to_string()))
}
