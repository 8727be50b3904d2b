//! `rprpr render`: one frame of the GPU views into a PNG, offscreen, and optionally timings.

use super::args::{PanelArg, SceneSource, SizeArg, ThemeArg, ViewArg};
use super::figure;
use super::output::{
    FIGURE_FORMATS, OUTSIDE_COLOUR, PictureFormat, R4_COLOUR, check_device_size, check_image_path,
    save_png,
};
use super::{CliError, CliResult, json};
use crate::app::workload::WindowState;
use crate::model::{Design, fk, ik, limits};
use crate::render::{
    BackendPreference, BareColours, Frame, Layout, OffscreenRenderer, Panel, Range2, Theme,
    ViewRange, frame,
};
use clap::Args;
use serde_json::json;
use std::path::PathBuf;
use std::time::{Duration, Instant};

/// Arguments of `rprpr render`.
#[derive(Debug, Args)]
pub struct RenderArgs {
    /// Where to write the PNG.
    #[arg(short, long, value_name = "FILE.png")]
    out: PathBuf,
    /// What to draw: `all` (the full frame; the default), one panel (robot, joint, task, phi,
    /// y, plots, design-map), or several separated by commas, packed to fill the picture. With --time or
    /// --frame, the default is the scene's `[animation] panels`.
    #[arg(long, value_name = "PANEL[,PANEL..]")]
    panel: Option<PanelArg>,
    /// Image size in pixels, WIDTHxHEIGHT (default 1920x1080; with --time or --frame, the
    /// scene's `[animation] size` or 1280x720, as `rprpr record`).
    #[arg(long, value_name = "WxH")]
    size: Option<SizeArg>,
    /// Draw the scene (--scene or --preset) as it is this many seconds after its start, its
    /// motion played as `rprpr record` plays it.
    #[arg(long, value_name = "S", conflicts_with = "frame")]
    time: Option<f64>,
    /// Draw frame N of `rprpr record` of the scene (frame 0 is the start): the same pixels.
    #[arg(long, value_name = "N")]
    frame: Option<usize>,
    /// Frames per second used to turn --frame into a time (default: the scene's, or 30).
    #[arg(long, value_name = "N", requires = "frame")]
    fps: Option<u32>,
    /// The scene whose start is drawn.
    #[command(flatten)]
    scene: SceneSource,
    /// Actuator length l1 of the joint point, metres.
    #[arg(long, allow_hyphen_values = true)]
    l1: Option<f64>,
    /// Actuator length l2 of the joint point, metres.
    #[arg(long, allow_hyphen_values = true)]
    l2: Option<f64>,
    /// The selected solution, 1 to 6 (default: the scene's assembly mode, or 1).
    #[arg(long, value_name = "K")]
    select: Option<usize>,
    /// Colour theme.
    #[arg(long, value_enum)]
    theme: Option<ThemeArg>,
    /// Joint panel only: just the field over exactly --view, R4 and the rest in the colours of
    /// `rprpr field --out`, with no axes, labels, markers or margins.
    #[arg(long)]
    bare: bool,
    /// The joint-space rectangle shown, L1MIN,L1MAX,L2MIN,L2MAX in metres (default: framed
    /// from the design).
    #[arg(
        long,
        value_name = "L1MIN,L1MAX,L2MIN,L2MAX",
        allow_hyphen_values = true
    )]
    view: Option<ViewArg>,
    /// A line of text at the top right of the picture.
    #[arg(long)]
    caption: Option<String>,
    /// With --panel all: draw the window as a display with this scale factor shows it (2: a
    /// display set to 200 %, text and lines twice as large), 0.5 to 4.
    #[arg(long, value_name = "F")]
    scale_factor: Option<f32>,
    /// Also render this many frames after warm-up and report the median frame time (fields
    /// cached, as while the joint point moves), the median with the fields redrawn every frame
    /// (as while the design changes), and the median of a clear-only frame of the same size.
    #[arg(long, value_name = "N")]
    frames: Option<usize>,
    /// With --panel all and --frames: time the window in these states instead of one
    /// unchanging frame, each frame changed as the window changes it between two frames
    /// (comma-separated; `all` for every one), each reported with its ratio to clear-only
    /// frames of the same size timed in turn with it.
    #[arg(long, value_name = "STATE", value_delimiter = ',', value_parser = state_names())]
    state: Vec<String>,
    /// With --state: draw a field that changes frame after frame in full every frame, as
    /// `record` does, instead of as the window's drafts on a CPU rasteriser (a quarter of the
    /// pixels until the field settles; a GPU never draws drafts).
    #[arg(long)]
    no_drafts: bool,
    /// Print the timings as one JSON document.
    #[arg(long)]
    json: bool,
    /// Say which GPU adapter is used.
    #[arg(short, long)]
    verbose: bool,
}

/// `--state`'s values: every window state's name, and `all`.
fn state_names() -> clap::builder::PossibleValuesParser {
    let mut names: Vec<&'static str> = WindowState::ALL.iter().map(|s| s.name()).collect();
    names.push("all");
    clap::builder::PossibleValuesParser::new(names)
}

/// Frames rendered untimed before timing starts (shaders compile at the first draw).
const WARM_UP: usize = 3;

/// `rprpr render`.
pub fn run(design: Option<Design>, a: RenderArgs) -> CliResult {
    let format = check_image_path("render", &a.out, FIGURE_FORMATS)?;
    let vector = format != PictureFormat::Png;
    if let Some(f) = a.scale_factor {
        if !(0.5..=4.0).contains(&f) {
            return Err(CliError(format!(
                "--scale-factor {f} is outside its valid range 0.5 to 4 (2 draws what a 200 % display shows)"
            )));
        }
        if a.panel() != PanelArg::All || a.bare || a.time.is_some() || a.frame.is_some() {
            return Err(CliError(
                "--scale-factor applies to the whole window (--panel all, without --bare, --time or --frame)".into(),
            ));
        }
    }
    if let Some(n) = a.frames
        && !(1..=limits::MAX_FRAMES).contains(&n)
    {
        return Err(CliError(format!(
            "--frames {n} is outside its valid range 1 to {}: give at least 1 frame and at most that many",
            limits::MAX_FRAMES
        )));
    }
    if let Some(caption) = &a.caption {
        crate::scene::animation::check_caption(caption)
            .map_err(|problem| CliError(format!("--caption {problem}")))?;
    }
    if !a.state.is_empty() && (a.frames.is_none() || a.panel() != PanelArg::All || a.bare) {
        return Err(CliError(
            "--state times the whole window: give --panel all (without --bare) and --frames N"
                .into(),
        ));
    }
    if a.no_drafts && a.state.is_empty() {
        return Err(CliError(
            "--no-drafts changes how --state times the window: give --state as well".into(),
        ));
    }
    if a.json && a.frames.is_none() {
        return Err(CliError(
            "--json prints timings: give --frames N as well".into(),
        ));
    }
    if vector && (a.frames.is_some() || a.scale_factor.is_some()) {
        return Err(CliError(format!(
            "--frames and --scale-factor time and scale the PNG renderer: leave them out for --out {}",
            a.out.display()
        )));
    }
    if a.time.is_some() || a.frame.is_some() {
        return run_scene_time(design, &a, format);
    }
    if a.panel() == PanelArg::All && !a.bare && !vector {
        return run_full_frame(design, &a);
    }
    let (width, height) = a.size();
    let plots = a.scene.given();
    let mut frame = frame_for(design, &a)?;
    // A packed list keeps a strip along the top for the caption (the scene's name or
    // --caption), so that it does not cover a panel's title.
    let layout = layout_for(&a, width, height, format, plots, frame.caption.is_some())?;
    if layout.rect_of(Panel::Plots).is_some() {
        frame.samples = simulate_scene(design, &a)?;
    }

    let mut r = OffscreenRenderer::new(BackendPreference::from_env().unwrap_or_default())?;
    if a.verbose {
        crate::errln!("adapter: {}", r.gpu.describe());
    }
    check_device_size(&r.gpu, width, height)?;
    figure::write(&mut r, &frame, &layout, format, &a.out)?;
    let mut pixels = Vec::new();

    let Some(n) = a.frames else {
        if a.verbose {
            crate::errln!("wrote {}", a.out.display());
        }
        return Ok(());
    };
    let frame_time = median_time(n, || r.render_into(&frame, &layout, &mut pixels))?;
    // The same frame with every field redrawn, as after a change of design or view.
    let uncached_time = median_time(n, || {
        r.renderer.invalidate_caches();
        r.render_into(&frame, &layout, &mut pixels)
    })?;
    let clear_time = median_time(n, || r.clear_only_into(width, height, &mut pixels))?;
    let (frame_ms, uncached_ms, clear_ms) = (ms(frame_time), ms(uncached_time), ms(clear_time));
    if a.json {
        json::print(&json!({
            "width": width,
            "height": height,
            "panels": layout.panels.iter().map(|(p, _)| format!("{p:?}")).collect::<Vec<_>>(),
            "frames": n,
            "warm_up": WARM_UP,
            "median_frame_ms": frame_ms,
            "median_field_redraw_frame_ms": uncached_ms,
            "median_clear_ms": clear_ms,
            "ratio": frame_ms / clear_ms,
            "adapter": r.gpu.describe(),
        }));
    } else {
        crate::outln!(
            "{width}x{height}, median of {n} frames after {WARM_UP} warm-up (render + readback): \
             frame {frame_ms:.2} ms, with the fields redrawn {uncached_ms:.2} ms, clear-only \
             {clear_ms:.2} ms ({:.2}x) on {}",
            frame_ms / clear_ms,
            r.gpu.describe()
        );
    }
    Ok(())
}

impl RenderArgs {
    fn panel(&self) -> PanelArg {
        self.panel.clone().unwrap_or(PanelArg::All)
    }

    fn size(&self) -> (u32, u32) {
        self.size
            .map(|s| (s.width, s.height))
            .unwrap_or((1920, 1080))
    }

    fn theme(&self) -> Theme {
        self.theme.map_or(Theme::Dark, Theme::from)
    }
}

/// `--time` or `--frame`: the scene at that time, exactly as `rprpr record` draws it.
fn run_scene_time(design: Option<Design>, a: &RenderArgs, format: PictureFormat) -> CliResult {
    if !a.scene.given() {
        return Err(CliError(
            "--time and --frame draw a scene's motion: give --scene SCENE.toml or --preset NAME"
                .into(),
        ));
    }
    for (given, name) in [
        (a.l1.is_some() || a.l2.is_some(), "--l1/--l2"),
        (a.select.is_some(), "--select"),
        (a.bare, "--bare"),
        (a.view.is_some(), "--view"),
        (a.frames.is_some(), "--frames"),
    ] {
        if given {
            return Err(CliError(format!(
                "{name} does not go with --time or --frame: the scene's motion decides the state"
            )));
        }
    }
    let mut scene = a.scene.load()?;
    if let Some(d) = design {
        scene = scene.with_design(d)?;
    }
    let s = super::playback::settings(&scene, a.size, a.fps, a.panel.as_ref(), None, a.theme)?;
    let t = match (a.time, a.frame) {
        (Some(t), _) => t,
        (None, Some(k)) => crate::record::frame_time(k, s.fps),
        (None, None) => 0.0,
    };
    if !(0.0..=3600.0).contains(&t) {
        return Err(CliError(format!(
            "--time {t} (or --frame N / fps) must be 0 to 3600 seconds, the longest a scene may last"
        )));
    }
    let mut state = crate::app::AppState::at_scene_start(&scene, s.theme)?;
    state.advance_to(t);
    if let Some(e) = state.dynamics_failure() {
        return Err(CliError(format!("the scene's dynamics stopped: {e}")));
    }
    // Over the scene's own caption at that time.
    if let Some(caption) = &a.caption {
        state.caption = Some(caption.clone());
    }
    let mut r =
        crate::app::offscreen::AppRenderer::new(BackendPreference::from_env().unwrap_or_default())?;
    if a.verbose {
        crate::errln!("adapter: {}", r.offscreen.gpu.describe());
    }
    check_device_size(&r.offscreen.gpu, s.width, s.height)?;
    if format != PictureFormat::Png {
        // The panels the PNG would show, packed the same way (the whole window: its 2D panels).
        let panels = match &s.choice {
            crate::app::offscreen::PanelChoice::Window => figure::all_vector_panels(true),
            crate::app::offscreen::PanelChoice::Panels(p) => p.clone(),
        };
        figure::check_vector_panels(&panels, format, a.panel.is_none())?;
        let layout = Layout::compact(s.width, s.height, &panels, state.has_caption());
        return figure::write(&mut r.offscreen, &state.frame(), &layout, format, &a.out);
    }
    let mut pixels = Vec::new();
    r.render_choice_into(&mut state, &s.choice, s.width, s.height, &mut pixels)?;
    save_png(&a.out, &pixels, s.width, s.height)
}

fn layout_for(
    a: &RenderArgs,
    width: u32,
    height: u32,
    format: PictureFormat,
    plots: bool,
    caption: bool,
) -> Result<Layout, CliError> {
    if a.bare && a.panel() != PanelArg::Some(vec![Panel::Joint]) {
        return Err(CliError(
            "--bare draws the joint field only: use it with --panel joint".into(),
        ));
    }
    if format != PictureFormat::Png {
        let panels = match a.panel() {
            PanelArg::All => figure::all_vector_panels(plots),
            PanelArg::Some(panels) => panels,
        };
        figure::check_vector_panels(&panels, format, false)?;
        return Ok(match panels.as_slice() {
            [p] => Layout::single(*p, width, height),
            _ => Layout::compact(width, height, &panels, caption),
        });
    }
    Ok(match a.panel() {
        PanelArg::All => Layout::full(width, height, false),
        PanelArg::Some(panels) if panels.len() == 1 => Layout::single(panels[0], width, height),
        PanelArg::Some(panels) => Layout::compact(width, height, &panels, caption),
    })
}

/// The state to draw: the scene's start (or the design's default point), overridden by the
/// command line.
fn frame_for(design: Option<Design>, a: &RenderArgs) -> Result<Frame, CliError> {
    let scene = a.scene.given().then(|| a.scene.load()).transpose()?;
    let design = design
        .or(scene.as_ref().map(|s| s.design))
        .unwrap_or_default();
    let (start, start_pose) = match &scene {
        Some(s) => {
            let state = s.start_state()?;
            let (l1, l2) = ik::inverse(&design, state.y, state.phi);
            ([l1, l2], Some((state.y, state.phi)))
        }
        None => (frame::default_joint_point(&design), None),
    };
    let l1 = a.l1.unwrap_or(start[0]);
    let l2 = a.l2.unwrap_or(start[1]);
    fk::check_lengths(&design, l1, l2)?;
    let mut frame = Frame::at_joints(design, l1, l2);
    frame.selected = match (a.select, start_pose) {
        (Some(k), _) if (1..=6).contains(&k) => k - 1,
        (Some(k), _) => {
            return Err(CliError(format!(
                "--select {k}: there are six solutions, give 1 to 6"
            )));
        }
        // The scene's assembly mode: the solution nearest to its starting pose.
        (None, Some((y, phi))) if a.l1.is_none() && a.l2.is_none() => {
            crate::model::assembly::nearest(&frame.solutions, y, phi)
        }
        _ => 0,
    };
    if let Some(s) = &scene {
        frame.reference_path = s.path();
        frame.caption = Some(format!("scene: {}", s.name));
    }
    frame.theme = a.theme();
    if let Some(v) = a.view {
        v.check(&design).map_err(CliError)?;
        frame.ranges.joint = ViewRange {
            range: Range2::new(v.l1_min, v.l1_max, v.l2_min, v.l2_max),
            equal_aspect: false,
        };
    }
    if a.bare {
        frame.bare = Some(BareColours {
            inside: R4_COLOUR,
            outside: OUTSIDE_COLOUR,
        });
    }
    if a.caption.is_some() {
        frame.caption = a.caption.clone();
    }
    Ok(frame)
}

/// The dynamics of the scene given (`--scene` or `--preset`, with `--design` applied), for the
/// time plots; no samples without a scene.
fn simulate_scene(
    design: Option<Design>,
    a: &RenderArgs,
) -> Result<Vec<crate::model::dynamics::Sample>, CliError> {
    if !a.scene.given() {
        return Ok(Vec::new());
    }
    let mut scene = a.scene.load()?;
    if let Some(d) = design {
        scene = scene.with_design(d)?;
    }
    let start = scene.start_state()?;
    Ok(scene.simulate_from(start, crate::io::interrupt::requested)?)
}

/// Median wall time of `n` calls of `f`, after [`WARM_UP`] untimed ones.
fn median_time(
    n: usize,
    mut f: impl FnMut() -> Result<(), crate::render::RenderError>,
) -> Result<Duration, CliError> {
    for _ in 0..WARM_UP {
        f()?;
    }
    let mut times = Vec::with_capacity(n);
    for _ in 0..n {
        if crate::io::interrupt::requested() {
            return Err(CliError("interrupted".into()));
        }
        let t = Instant::now();
        f()?;
        times.push(t.elapsed());
    }
    Ok(median(&mut times))
}

/// The median of `times` (not empty), the upper one of an even count.
fn median(times: &mut [Duration]) -> Duration {
    times.sort();
    times[times.len() / 2]
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// `--panel all`: the whole application frame, controls included, exactly as the window
/// (`rprpr window` with the same scene or preset) shows it.
fn run_full_frame(design: Option<Design>, a: &RenderArgs) -> CliResult {
    let mut state = super::playback::initial_state(design, &a.scene)?;
    if a.l1.is_some() || a.l2.is_some() {
        let [l1, l2] = state.joints();
        let (l1, l2) = (a.l1.unwrap_or(l1), a.l2.unwrap_or(l2));
        fk::check_lengths(&state.design(), l1, l2)?;
        state.set_joints(l1, l2);
    }
    if let Some(k) = a.select {
        if !(1..=6).contains(&k) {
            return Err(CliError(format!(
                "--select {k}: there are six solutions, give 1 to 6"
            )));
        }
        state.select(k - 1);
    }
    // The scene's theme (`[animation] theme`, saved by the window) unless --theme says.
    if a.theme.is_some() {
        state.theme = a.theme();
    }
    if a.caption.is_some() {
        state.caption = a.caption.clone();
    }
    if a.view.is_some() {
        return Err(CliError(
            "--view applies to --panel joint; the full frame frames the joint space itself".into(),
        ));
    }
    let (width, height) = a.size();
    let mut r =
        crate::app::offscreen::AppRenderer::new(BackendPreference::from_env().unwrap_or_default())?;
    if let Some(f) = a.scale_factor {
        r.scale_factor = f;
    }
    if a.verbose {
        crate::errln!("adapter: {}", r.offscreen.gpu.describe());
    }
    check_device_size(&r.offscreen.gpu, width, height)?;
    let mut pixels = Vec::new();
    r.render_into(&mut state, width, height, &mut pixels)?;
    save_png(&a.out, &pixels, width, height)?;
    let Some(n) = a.frames else {
        return Ok(());
    };
    let size = [width, height];
    if !a.state.is_empty() {
        return time_window_states(&mut r, &state, a, n, size);
    }
    // Without --state: the frame as it is, redrawn unchanged (the idle window).
    let rows = window_timings(&mut r, &state, &[WindowState::Idle], n, size, false)?;
    let Some(&StateTiming {
        frame_ms, clear_ms, ..
    }) = rows.first()
    else {
        return Ok(());
    };
    if a.json {
        json::print(&timing_document(
            &r,
            size,
            n,
            json!({
                "median_frame_ms": frame_ms,
                "median_clear_ms": clear_ms,
                "ratio": frame_ms / clear_ms,
            }),
        ));
    } else {
        crate::outln!(
            "{width}x{height} full frame, median of {n} frames after {WARM_UP} warm-up (render + readback): {frame_ms:.2} ms, clear-only {clear_ms:.2} ms ({:.2}x)",
            frame_ms / clear_ms
        );
    }
    Ok(())
}

/// One window state's timing: the median frame time (ms) and the median clear-only frame time
/// (ms) measured alongside it.
struct StateTiming {
    state: WindowState,
    frame_ms: f64,
    clear_ms: f64,
}

/// The median frame time of the whole window in each of `states` at `size`, each entered
/// afresh from `start` and changed before every frame as the window changes it, with the
/// median clear-only frame of the same size measured alongside: the two kinds of frame take
/// turns, so both see the machine as it is at that moment (a virtual machine's speed drifts
/// by tens of per cent from one second to the next), and the ratio compares like with like.
/// With `drafts` a field that changes frame after frame is drawn as a draft, as the window
/// draws it on a CPU rasteriser.
fn window_timings(
    r: &mut crate::app::offscreen::AppRenderer,
    start: &crate::app::AppState,
    states: &[WindowState],
    n: usize,
    [width, height]: [u32; 2],
    drafts: bool,
) -> Result<Vec<StateTiming>, CliError> {
    let mut pixels = Vec::new();
    let mut rows = Vec::new();
    let o = &mut r.offscreen;
    o.renderer.set_drafts(&o.gpu, drafts)?;
    for &ws in states {
        let mut state = start.clone();
        ws.enter(&mut state);
        let mut k = 0;
        let mut clear = Vec::with_capacity(n);
        let mut frames = Vec::with_capacity(n);
        for i in 0..WARM_UP + n {
            if crate::io::interrupt::requested() {
                return Err(CliError("interrupted".into()));
            }
            let t = Instant::now();
            r.offscreen.clear_only_into(width, height, &mut pixels)?;
            let clear_time = t.elapsed();
            k += 1;
            ws.step(&mut state, start, k);
            // The window's clock at frame k (what decides drafts).
            r.offscreen
                .renderer
                .set_clock(k as f64 * crate::app::workload::FRAME);
            let t = Instant::now();
            r.render_into(&mut state, width, height, &mut pixels)?;
            if i >= WARM_UP {
                clear.push(clear_time);
                frames.push(t.elapsed());
            }
        }
        rows.push(StateTiming {
            state: ws,
            frame_ms: ms(median(&mut frames)),
            clear_ms: ms(median(&mut clear)),
        });
    }
    Ok(rows)
}

/// The JSON document of a full-frame timing: the size and counts, then `fields` (an object),
/// then the adapter.
fn timing_document(
    r: &crate::app::offscreen::AppRenderer,
    [width, height]: [u32; 2],
    n: usize,
    fields: serde_json::Value,
) -> serde_json::Value {
    let mut doc = json!({
        "width": width,
        "height": height,
        "panels": "all",
        "frames": n,
        "warm_up": WARM_UP,
    });
    if let (Some(doc), serde_json::Value::Object(fields)) = (doc.as_object_mut(), fields) {
        doc.extend(fields);
        doc.insert("adapter".into(), json!(r.offscreen.gpu.describe()));
    }
    doc
}

/// `--state`: the median frame time of the whole window in each state asked for, each state
/// entered afresh from the same `start` and changed before every frame as the window changes
/// it, against clear-only frames of the same size timed in turn with it.
fn time_window_states(
    r: &mut crate::app::offscreen::AppRenderer,
    start: &crate::app::AppState,
    a: &RenderArgs,
    n: usize,
    size: [u32; 2],
) -> CliResult {
    let mut states: Vec<WindowState> = Vec::new();
    for ws in a.state.iter().flat_map(|name| {
        WindowState::ALL
            .into_iter()
            .filter(move |ws| name == "all" || ws.name() == name)
    }) {
        if !states.contains(&ws) {
            states.push(ws);
        }
    }
    // As the window does: drafts on a CPU rasteriser only.
    let drafts = !a.no_drafts && r.offscreen.gpu.rasterises_on_the_cpu();
    let rows = window_timings(r, start, &states, n, size, drafts)?;
    let mut clears: Vec<f64> = rows.iter().map(|t| t.clear_ms).collect();
    clears.sort_by(f64::total_cmp);
    let clear_ms = clears.get(clears.len() / 2).copied().unwrap_or(0.0);
    if a.json {
        let list: Vec<_> = rows
            .iter()
            .map(|t| {
                json!({
                    "state": t.state.name(),
                    "median_frame_ms": t.frame_ms,
                    "median_clear_ms": t.clear_ms,
                    "ratio": t.frame_ms / t.clear_ms,
                })
            })
            .collect();
        json::print(&timing_document(
            r,
            size,
            n,
            json!({"median_clear_ms": clear_ms, "drafts": drafts, "states": list}),
        ));
    } else {
        let [width, height] = size;
        let fields = if drafts {
            "changing fields drawn as drafts, as the window draws them on a CPU rasteriser"
        } else {
            "changing fields drawn in full"
        };
        crate::outln!(
            "{width}x{height} full frame, median of {n} frames after {WARM_UP} warm-up (render + readback), each state against the clear-only frames timed in turn with it (median {clear_ms:.2} ms); {fields}"
        );
        for t in rows {
            crate::outln!(
                "  {:<10} {:7.2} ms  ({:.2}x clear, {:.2} ms)",
                t.state.name(),
                t.frame_ms,
                t.frame_ms / t.clear_ms,
                t.clear_ms
            );
        }
    }
    Ok(())
}
