//! `rprpr` with no command, or `rprpr window`: the interactive application.

use super::args::SceneSource;
use super::{CliError, CliResult};
use crate::app::window::{RecordRequest, WindowOptions};
use crate::model::Design;
use crate::render::BackendPreference;
use clap::Args;
use std::path::PathBuf;

/// Arguments of `rprpr window`.
#[derive(Debug, Args, Default)]
pub struct WindowArgs {
    /// The scene to open with (Ctrl S saves back to its file).
    #[command(flatten)]
    scene: SceneSource,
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
    /// Say which GPU adapter is used, for how many frames the fields were drawn as drafts
    /// while they changed, and what the window asks of winit: each new cursor icon, and
    /// whether the window is full screen after F11 (which a bare X server cannot show).
    #[arg(short, long)]
    verbose: bool,
}

/// Opens the window.
pub fn run(design: Option<Design>, a: WindowArgs) -> CliResult {
    let mut state = super::playback::initial_state(design, &a.scene)?;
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
        workload: None,
    };
    crate::app::window::run(state, preference, options).map_err(|e| CliError(e.to_string()))
}
