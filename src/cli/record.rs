//! `rprpr record`: a scene rendered frame by frame offscreen into an animation (GIF, animated
//! PNG, a folder of PNGs, or MP4 through ffmpeg).

use super::args::{PanelArg, SceneSource, SizeArg, ThemeArg};
use super::output::{check_device_size, check_output};
use super::{CliError, CliResult, json, playback};
use crate::app::AppState;
use crate::app::offscreen::AppRenderer;
use crate::model::Design;
use crate::record::{self, Format};
use crate::render::BackendPreference;
use clap::Args;
use serde_json::json;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `rprpr record`.
#[derive(Debug, Args)]
pub struct RecordArgs {
    /// The scene to record.
    #[command(flatten)]
    scene: SceneSource,
    /// Output: FILE.gif, FILE.png (animated PNG), FILE.mp4 (needs ffmpeg), or FOLDER/ for
    /// numbered PNG files.
    #[arg(short, long, value_name = "FILE")]
    out: PathBuf,
    /// Picture size, WIDTHxHEIGHT (default: the scene's `[animation] size`, or 1280x720).
    #[arg(long, value_name = "WxH")]
    size: Option<SizeArg>,
    /// Frames per second, 1 to 120 (default: the scene's `[animation] fps`, or 30).
    #[arg(long, value_name = "N")]
    fps: Option<u32>,
    /// What to show: `all` (the whole window, controls included) or views separated by commas
    /// (robot, joint, task, phi, y, plots, design-map), packed to fill the picture (default: the scene's
    /// `[animation] panels`, or all).
    #[arg(long, value_name = "PANEL[,PANEL..]")]
    panel: Option<PanelArg>,
    /// Seconds recorded (default: the scene's duration).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    duration: Option<f64>,
    /// Colour theme (default: the scene's `[animation] theme`, or dark).
    #[arg(long, value_enum)]
    theme: Option<ThemeArg>,
    /// No progress bar.
    #[arg(short, long)]
    quiet: bool,
    /// Print what was written, with timings, as one JSON document.
    #[arg(long)]
    json: bool,
    /// Say which GPU adapter is used.
    #[arg(short, long)]
    verbose: bool,
}

/// The progress bar on the terminal (drawn only when stderr is a terminal).
fn progress(frames: usize, quiet: bool) -> indicatif::ProgressBar {
    if quiet {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::with_draw_target(
        Some(frames as u64),
        indicatif::ProgressDrawTarget::stderr(),
    );
    if let Ok(style) =
        indicatif::ProgressStyle::with_template("{msg} [{wide_bar}] {pos}/{len} frames, {eta} left")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

/// `rprpr record`.
pub fn run(design: Option<Design>, a: RecordArgs) -> CliResult {
    let format = Format::for_path(&a.out)?;
    check_output(&a.out, format)?;
    let mut scene = a.scene.load()?;
    if let Some(d) = design {
        scene = scene.with_design(d)?;
    }
    let s = playback::settings(&scene, a.size, a.fps, a.panel.as_ref(), a.duration, a.theme)?;
    let mut state = AppState::at_scene_start(&scene, s.theme)?;
    let mut renderer = AppRenderer::new(BackendPreference::from_env().unwrap_or_default())?;
    if a.verbose {
        crate::errln!("adapter: {}", renderer.offscreen.gpu.describe());
    }
    check_device_size(&renderer.offscreen.gpu, s.width, s.height)?;
    let frames = record::frame_count(s.duration, s.fps);
    let mut sink = record::open(&a.out, format, s.width, s.height, s.fps, frames)?;
    let bar = progress(frames, a.quiet || a.json);
    bar.set_message(format!("recording {}", scene.name));
    let started = Instant::now();
    let mut render_seconds = 0.0;

    // Frames are encoded on a second thread while the next ones render.
    // `None` says that every frame was sent: only then is the file completed. Without it (an
    // error, an interruption) the sink is dropped and its staged file removed.
    let (sender, receiver) = std::sync::mpsc::sync_channel::<Option<Vec<u8>>>(2);
    let (result, encode_seconds) = std::thread::scope(|scope| {
        let encoder = scope.spawn(move || {
            let mut seconds = 0.0;
            let mut complete = false;
            for message in receiver {
                let Some(frame) = message else {
                    complete = true;
                    break;
                };
                let t = Instant::now();
                sink.push(&frame)?;
                seconds += t.elapsed().as_secs_f64();
            }
            if !complete {
                return Err(record::RecordError::Encode(
                    "the recording was abandoned".into(),
                ));
            }
            let t = Instant::now();
            let summary = sink.finish()?;
            seconds += t.elapsed().as_secs_f64();
            Ok::<_, record::RecordError>((summary, seconds))
        });
        let mut render_error = None;
        for k in 0..frames {
            if crate::io::interrupt::requested() {
                render_error = Some(CliError("interrupted".into()));
                break;
            }
            let t = Instant::now();
            state.advance_to(record::frame_time(k, s.fps));
            if let Some(e) = state.dynamics_failure() {
                render_error = Some(CliError(format!("the scene's dynamics stopped: {e}")));
                break;
            }
            let mut pixels = Vec::new();
            if let Err(e) =
                renderer.render_choice_into(&mut state, &s.choice, s.width, s.height, &mut pixels)
            {
                render_error = Some(CliError::from(e));
                break;
            }
            render_seconds += t.elapsed().as_secs_f64();
            if sender.send(Some(pixels)).is_err() {
                break; // the encoder stopped: its error is reported below
            }
            bar.inc(1);
        }
        if render_error.is_none() && crate::io::interrupt::requested() {
            render_error = Some(CliError("interrupted".into()));
        }
        if render_error.is_none() {
            let _ = sender.send(None);
        }
        drop(sender);
        let encoded = encoder
            .join()
            .unwrap_or_else(|_| Err(record::RecordError::Encode("the encoder crashed".into())));
        match (render_error, encoded) {
            (Some(e), _) => (Err(e), 0.0),
            (None, Err(e)) => (Err(CliError::from(e)), 0.0),
            (None, Ok((summary, seconds))) => (Ok(summary), seconds),
        }
    });
    bar.finish_and_clear();
    let summary = result?;
    let total = started.elapsed().as_secs_f64();
    let per_frame = |seconds: f64| seconds * 1e3 / frames.max(1) as f64;
    if a.json {
        json::print(&json!({
            "out": summary.path.display().to_string(),
            "format": format.name(),
            "frames": summary.frames,
            "stored_frames": summary.stored_frames,
            "width": s.width,
            "height": s.height,
            "fps": s.fps,
            "duration_s": s.duration,
            "bytes": summary.bytes,
            "seconds": total,
            "output_fps": summary.frames as f64 / total.max(1e-9),
            "mean_render_ms": per_frame(render_seconds),
            "mean_encode_ms": per_frame(encode_seconds),
            "adapter": renderer.offscreen.gpu.describe(),
        }));
    } else {
        let stored = summary
            .stored_frames
            .filter(|&n| n != summary.frames)
            .map(|n| format!(" ({n} stored; unchanged frames merged)"))
            .unwrap_or_default();
        crate::outln!(
            "wrote {} ({}): {} frames{stored}, {}x{} at {} fps, {:.2} s, {:.1} KiB in {:.1} s ({:.1} ms/frame rendering, {:.1} ms/frame encoding)",
            summary.path.display(),
            format.name(),
            summary.frames,
            s.width,
            s.height,
            s.fps,
            s.duration,
            summary.bytes as f64 / 1024.0,
            total,
            per_frame(render_seconds),
            per_frame(encode_seconds),
        );
    }
    Ok(())
}
