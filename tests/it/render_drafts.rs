//! Drafts of the per-pixel fields (`render::field_cache`, "Drafts"): while the design keeps
//! changing the joint and task fields may be drawn at a quarter of their pixels, and once it
//! has not changed for `SETTLE_AFTER` they must be drawn in full again, pixel for pixel what a
//! renderer without drafts draws. `render` and `record` never draw drafts.
//!
//! Two offscreen renderers see the same sequence of states, one allowing drafts (as the window
//! does) and one not (as `render` does), so that any difference between their frames is the
//! drafts' alone.

use rprpr::app::offscreen::AppRenderer;
use rprpr::app::{AppState, picking};
use rprpr::model::Design;
use rprpr::render::field_cache::{DRAFT_WITHIN, SETTLE_AFTER};
use rprpr::render::{BackendPreference, Panel, Rect};
use rprpr::scene::presets::preset;

const W: u32 = 1280;
const H: u32 = 720;

fn app_renderer(drafts: bool) -> AppRenderer {
    let mut r = AppRenderer::new(BackendPreference::from_env().unwrap_or_default())
        .unwrap_or_else(|e| panic!("no GPU adapter: {e} (install mesa-vulkan-drivers libvulkan1)"));
    let o = &mut r.offscreen;
    o.renderer.set_drafts(&o.gpu, drafts).unwrap();
    r
}

fn opened(name: &str) -> AppState {
    let mut state = AppState::default();
    state.open_scene(&preset(name).unwrap()).unwrap();
    state
}

/// `state`'s design with a1 moved by `step` design sizes.
fn nudged(state: &AppState, step: f64) -> Design {
    let d = state.design();
    Design::new(d.a1 + step * d.scale(), d.a2, d.b1, d.b2).unwrap()
}

/// The plot rectangles of the joint and the task field in the window's layout.
fn field_rects(r: &AppRenderer, state: &AppState) -> [Rect; 2] {
    let layout = r.layout(state, W, H);
    let ppp = layout.pixels_per_point;
    let frame = state.frame();
    let joint = layout.rect_of(Panel::Joint).unwrap();
    let task = layout.rect_of(Panel::Task).unwrap();
    [
        picking::joint_mapping(&frame, joint, ppp).rect,
        picking::task_mapping(&frame, task, ppp).rect,
    ]
}

fn inside(rect: &Rect, x: u32, y: u32) -> bool {
    let (x, y) = (x as f32 + 0.5, y as f32 + 0.5);
    x >= rect.x && x < rect.right() && y >= rect.y && y < rect.bottom()
}

/// Pixels that differ at all between `a` and `b` (RGBA8, `W` x `H`) inside any of `rects` and
/// outside all of them, and how many inside differ by more than 8 in a channel.
fn differences(a: &[u8], b: &[u8], rects: &[Rect]) -> (usize, usize, usize) {
    let (mut inner, mut outer, mut large) = (0, 0, 0);
    for y in 0..H {
        for x in 0..W {
            let i = 4 * (y * W + x) as usize;
            let (p, q) = (&a[i..i + 4], &b[i..i + 4]);
            if p == q {
                continue;
            }
            if rects.iter().any(|r| inside(r, x, y)) {
                inner += 1;
                if p.iter().zip(q).any(|(u, v)| u.abs_diff(*v) > 8) {
                    large += 1;
                }
            } else {
                outer += 1;
            }
        }
    }
    (inner, outer, large)
}

#[test]
fn a_changing_design_is_drafted_and_settles_to_the_full_picture() {
    let mut window = app_renderer(true);
    let mut render = app_renderer(false);
    let mut state = opened("encircle-lambda-pi");
    let mut frames = Vec::new();
    let quick = 0.5 * DRAFT_WITHIN;
    // (a1's step, the frame's time): a still frame; a change long after the first frame, then
    // one soon after it; the same state again, before and after it has settled; a last change
    // long after.
    let t2 = 2.0 * DRAFT_WITHIN;
    let t3 = t2 + quick;
    let sequence = [
        (0.0, 0.0),
        (0.0, quick),
        (0.01, t2),
        (0.02, t3),
        (0.02, t3 + 0.5 * SETTLE_AFTER),
        (0.02, t3 + SETTLE_AFTER),
        (0.03, t3 + SETTLE_AFTER + DRAFT_WITHIN),
    ];
    for (step, time) in sequence {
        let design = nudged(&opened("encircle-lambda-pi"), step);
        state.set_design(design);
        window.offscreen.renderer.set_clock(time);
        render.offscreen.renderer.set_clock(time);
        let a = window.render(&mut state.clone(), W, H).unwrap();
        let b = render.render(&mut state.clone(), W, H).unwrap();
        frames.push((
            a,
            b,
            window.offscreen.renderer.showing_drafts(),
            render.offscreen.renderer.showing_drafts(),
        ));
    }
    let drafted: Vec<bool> = frames.iter().map(|f| f.2).collect();
    // A change long after the last is drawn in full, one soon after it is a draft, which is
    // kept while the field is unchanged until it has settled, and then drawn in full.
    assert_eq!(
        drafted,
        [false, false, false, true, true, false, false],
        "which frames were drafts"
    );
    assert_eq!(
        window.offscreen.renderer.drafts_settle_at(),
        None,
        "nothing left to settle"
    );
    assert!(
        frames.iter().all(|f| !f.3),
        "a renderer without drafts drew one"
    );
    let rects = field_rects(&window, &state);
    let area: usize = rects.iter().map(|r| (r.w * r.h) as usize).sum();
    for (k, (a, b, _, _)) in frames.iter().enumerate() {
        let (inner, outer, large) = differences(a, b, &rects);
        assert_eq!(outer, 0, "frame {k}: pixels outside the fields differ");
        if drafted[k] {
            // A draft: many pixels differ (each image pixel fills 2 x 2), yet the picture is
            // the same picture: few differ visibly.
            assert!(
                inner > area / 50,
                "frame {k}: only {inner} of {area} differ"
            );
            assert!(
                large < area / 10,
                "frame {k}: {large} of {area} field pixels differ by more than 8 levels"
            );
        } else {
            assert_eq!(inner, 0, "frame {k}: a full frame differs from render's");
        }
    }
}

#[test]
fn a_draft_fills_its_field_in_two_by_two_blocks() {
    // Bare frames hold the field alone, over the whole picture (no axes, no markers): in a
    // draft each image pixel fills a 2 x 2 block of the target.
    let mut window = app_renderer(true);
    let mut state = opened("encircle-lambda-pi");
    let mut last = Vec::new();
    for (step, time) in [(0.0, 0.0), (0.01, 0.05), (0.02, 0.1)] {
        state.set_design(nudged(&opened("encircle-lambda-pi"), step));
        window.offscreen.renderer.set_clock(time);
        let layout = rprpr::render::Layout::compact(W, H, &[Panel::Joint], false);
        let frame = state.frame();
        window
            .offscreen
            .render_into(&frame, &layout, &mut last)
            .unwrap();
    }
    assert_eq!(
        window.offscreen.renderer.drafts_settle_at(),
        Some(0.1 + SETTLE_AFTER),
        "when the draft is due in full"
    );
    let rect = {
        let layout = rprpr::render::Layout::compact(W, H, &[Panel::Joint], false);
        let joint = layout.rect_of(Panel::Joint).unwrap();
        picking::joint_mapping(&state.frame(), joint, layout.pixels_per_point).rect
    };
    let px = |x: u32, y: u32| {
        let i = 4 * (y * W + x) as usize;
        [last[i], last[i + 1], last[i + 2]]
    };
    let (x0, y0) = (rect.x as u32, rect.y as u32);
    let (mut blocks, mut uniform, mut colours) = (0, 0, std::collections::HashSet::new());
    // Blocks well inside the plot, away from where the overlay (axes, markers) draws.
    let mut y = y0 + 40;
    while y + 1 < (rect.bottom() as u32).saturating_sub(40) {
        let mut x = x0 + 40;
        while x + 1 < (rect.right() as u32).saturating_sub(40) {
            let c = px(x, y);
            colours.insert(c);
            blocks += 1;
            if [px(x + 1, y), px(x, y + 1), px(x + 1, y + 1)] == [c, c, c] {
                uniform += 1;
            }
            x += 2;
        }
        y += 2;
    }
    assert!(colours.len() > 3, "the field looks empty");
    // Shapes over the field (the joint point, the loop, labels) break a few blocks.
    assert!(
        uniform * 100 > blocks * 97,
        "{uniform} of {blocks} blocks are uniform"
    );
}

#[test]
fn every_drafted_field_settles_to_the_full_picture() {
    // b1 moves every field that can be drafted: the joint space, the task space and the design
    // map (over a1, a2 for the frame's b1, b2). Each panel alone, with and without drafts.
    for panel in [Panel::Joint, Panel::Task, Panel::DesignMap] {
        let mut window = app_renderer(true);
        let mut render = app_renderer(false);
        let mut state = opened("encircle-lambda-pi");
        let layout = rprpr::render::Layout::compact(W, H, &[panel], false);
        let mut shown = Vec::new();
        for (k, time) in [0.0, 0.05, 0.1, 0.1 + SETTLE_AFTER].into_iter().enumerate() {
            let d = opened("encircle-lambda-pi").design();
            let b1 = d.b1 * (1.0 + 0.02 * (k.min(2) as f64));
            state.set_design(Design::new(d.a1, d.a2, b1, d.b2).unwrap());
            let frame = state.frame();
            let (mut a, mut b) = (Vec::new(), Vec::new());
            for (r, out) in [(&mut window, &mut a), (&mut render, &mut b)] {
                r.offscreen.renderer.set_clock(time);
                r.offscreen.render_into(&frame, &layout, out).unwrap();
            }
            shown.push((window.offscreen.renderer.showing_drafts(), a == b));
        }
        assert_eq!(
            shown,
            [(false, true), (true, false), (true, false), (false, true)],
            "{panel:?}: (draft shown, the same pixels as without drafts) frame by frame"
        );
    }
}
