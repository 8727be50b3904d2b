//! How a scene is played for `rprpr record` and for `rprpr render --time/--frame`: the
//! command line's choices combined with the scene's `[animation]` table, the same for both so
//! that `render --frame N` draws frame N of `record`; and the application's starting state,
//! the same for `rprpr window` and `rprpr render --panel all`.

use super::CliError;
use super::args::{PanelArg, SceneSource, SizeArg, ThemeArg};
use crate::app::AppState;
use crate::app::offscreen::PanelChoice;
use crate::model::Design;
use crate::render::Theme;
use crate::scene::Scene;
use std::str::FromStr;

/// How a scene is recorded: the settings after the command line and the scene are combined.
#[derive(Debug, Clone)]
pub(crate) struct Settings {
    pub width: u32,
    pub height: u32,
    pub fps: u32,
    pub duration: f64,
    pub choice: PanelChoice,
    pub theme: Theme,
}

/// Combines the command line's choices with the scene's `[animation]` table.
pub(crate) fn settings(
    scene: &Scene,
    size: Option<SizeArg>,
    fps: Option<u32>,
    panel: Option<&PanelArg>,
    duration: Option<f64>,
    theme: Option<ThemeArg>,
) -> Result<Settings, CliError> {
    let a = &scene.animation;
    let [width, height] = size
        .map(|s| [s.width, s.height])
        .or(a.size)
        .unwrap_or([1280, 720]);
    let fps = fps.or(a.fps).unwrap_or(30);
    if !(1..=120).contains(&fps) {
        return Err(CliError(format!(
            "--fps {fps} must be 1 to 120 frames per second"
        )));
    }
    let duration = duration.unwrap_or(scene.duration);
    if !(0.0..=3600.0).contains(&duration) {
        return Err(CliError(format!(
            "--duration {duration} must be 0 to 3600 seconds"
        )));
    }
    let panel = match (panel, &a.panels) {
        (Some(p), _) => p.clone(),
        (None, Some(names)) => PanelArg::from_str(&names.join(",")).map_err(CliError)?,
        (None, None) => PanelArg::All,
    };
    let choice = match panel {
        PanelArg::All => PanelChoice::Window,
        PanelArg::Some(panels) => PanelChoice::Panels(panels),
    };
    let theme = match (theme, a.theme.as_deref()) {
        (Some(ThemeArg::Light), _) | (None, Some("light")) => Theme::Light,
        _ => Theme::Dark,
    };
    Ok(Settings {
        width,
        height,
        fps,
        duration,
        choice,
        theme,
    })
}

/// The application's starting state for these arguments.
pub(crate) fn initial_state(
    design: Option<Design>,
    source: &SceneSource,
) -> Result<AppState, CliError> {
    let mut state = AppState::new(design.unwrap_or_default());
    let scene_path = source.file();
    if source.given() {
        let mut scene = source.load()?;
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
