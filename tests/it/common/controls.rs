//! The controls panel replayed in the test: the same egui code the window runs
//! ([`frame::run_ui`]), on an [`AppState`] and [`Layout`] of the test's own, fed the same clicks
//! the test sends the real window. It says where a widget's text is drawn (so that the click
//! lands on it) and what the controls show after the clicks (so that the test knows what the
//! window must show).
#![allow(dead_code)]

use rprpr::app::{AppState, frame};

/// A text the controls draw, and its rectangle in target pixels.
#[derive(Debug, Clone)]
pub struct DrawnText {
    pub text: String,
    /// Left, top, right, bottom.
    pub rect: [f32; 4],
}

impl DrawnText {
    /// The middle of the text, in whole pixels (where a click on it lands).
    pub fn centre(&self) -> [f32; 2] {
        [
            ((self.rect[0] + self.rect[2]) / 2.0).round(),
            ((self.rect[1] + self.rect[3]) / 2.0).round(),
        ]
    }
}

/// The controls of `state` in a window of a given size, run frame after frame as the window
/// runs them.
pub struct Controls {
    ctx: egui::Context,
    pub state: AppState,
    /// The window's size in pixels (scale factor 1); the layout follows the state (the time
    /// plots, a caption) as the window's does.
    size: [u32; 2],
    /// What the last frame drew.
    texts: Vec<DrawnText>,
}

impl Controls {
    /// The controls of `state` in a `width` x `height` window at scale factor 1, after the
    /// frames egui takes to settle its layout.
    pub fn new(state: AppState, width: u32, height: u32) -> Self {
        let ctx = egui::Context::default();
        rprpr::app::ui::install_fonts(&ctx);
        let mut controls = Controls {
            ctx,
            state,
            size: [width, height],
            texts: Vec::new(),
        };
        for _ in 0..3 {
            controls.frame(Vec::new());
        }
        controls
    }

    /// Runs one frame with `events` (positions in target pixels) and records what it drew.
    /// Fails if a text has a character that none of its fonts can draw (egui would show an
    /// empty box for it).
    pub fn frame(&mut self, events: Vec<egui::Event>) {
        let input = egui::RawInput {
            events,
            ..Default::default()
        };
        let layout = frame::layout(&self.state, self.size[0], self.size[1]);
        let (output, _) = frame::run_ui(&self.ctx, &mut self.state, &layout, input, 1.0);
        let ppp = layout.pixels_per_point;
        self.texts.clear();
        let mut missing = Vec::new();
        for clipped in &output.shapes {
            let egui::Shape::Text(t) = &clipped.shape else {
                continue;
            };
            let text = t.galley.text().to_string();
            for section in &t.galley.job.sections {
                let range = section.byte_range.start.0..section.byte_range.end.0;
                let part = &t.galley.job.text[range];
                let font = &section.format.font_id;
                if !self.ctx.fonts_mut(|f| f.has_glyphs(font, part)) {
                    missing.push(part.to_string());
                }
            }
            let r = t.visual_bounding_rect();
            self.texts.push(DrawnText {
                text,
                rect: [r.min.x * ppp, r.min.y * ppp, r.max.x * ppp, r.max.y * ppp],
            });
        }
        assert!(
            missing.is_empty(),
            "the controls draw characters their fonts lack: {missing:?}"
        );
    }

    /// A press and a release of the primary button at `at` (target pixels), in two frames as
    /// a person's click comes, then a frame in which the click's effect is drawn.
    pub fn click(&mut self, at: [f32; 2]) {
        let pos = egui::pos2(at[0], at[1]);
        let button = |pressed| egui::Event::PointerButton {
            pos,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        };
        self.frame(vec![egui::Event::PointerMoved(pos), button(true)]);
        self.frame(vec![button(false)]);
        self.frame(Vec::new());
    }

    /// Typing `text` and pressing Enter, as egui-winit delivers them (a text event, then the
    /// key), then a frame in which the effect is drawn.
    pub fn type_and_enter(&mut self, text: &str) {
        let enter = |pressed| egui::Event::Key {
            key: egui::Key::Enter,
            physical_key: None,
            pressed,
            repeat: false,
            modifiers: egui::Modifiers::NONE,
        };
        self.frame(vec![egui::Event::Text(text.to_string()), enter(true)]);
        self.frame(vec![enter(false)]);
        self.frame(Vec::new());
    }

    /// `clicks` turns of the wheel down with the pointer at `at`, then the frames egui's
    /// smooth scrolling takes. Scrolling as far as the content goes gives the window's scroll
    /// whatever the size of its wheel steps (winit 0.30 reports each XTEST wheel click twice).
    pub fn wheel_down(&mut self, at: [f32; 2], clicks: u32) {
        let pos = egui::pos2(at[0], at[1]);
        self.frame(vec![
            egui::Event::PointerMoved(pos),
            egui::Event::MouseWheel {
                unit: egui::MouseWheelUnit::Line,
                delta: egui::vec2(0.0, -(clicks as f32)),
                phase: egui::TouchPhase::Move,
                source: egui::MouseWheelSource::Wheel,
                modifiers: egui::Modifiers::NONE,
            },
        ]);
        self.settle();
    }

    /// Two seconds of frames at 60 Hz with no input: long enough for egui's animations
    /// (scrolling, fading) to end.
    pub fn settle(&mut self) {
        for _ in 0..120 {
            self.frame(Vec::new());
        }
    }

    /// Every text the last frame drew.
    pub fn texts(&self) -> &[DrawnText] {
        &self.texts
    }

    /// The text the last frame drew that is exactly `text`; fails, listing what was drawn, if
    /// there is none or more than one.
    pub fn find(&self, text: &str) -> DrawnText {
        let found: Vec<&DrawnText> = self.texts.iter().filter(|t| t.text == text).collect();
        match found.as_slice() {
            [one] => (*one).clone(),
            _ => panic!(
                "{} texts '{text}' in the controls; they show {:?}",
                found.len(),
                self.texts.iter().map(|t| &t.text).collect::<Vec<_>>()
            ),
        }
    }

    /// The nearest text to the right of the label `label` on the same row: the number box
    /// of a slider row such as `a1`.
    pub fn right_of(&self, label: &str) -> DrawnText {
        let l = self.find(label);
        let row = (l.rect[1] + l.rect[3]) / 2.0;
        self.texts
            .iter()
            .filter(|t| t.rect[0] > l.rect[2] && t.text.trim() != "m")
            .filter(|t| (t.rect[1] <= row) && (row <= t.rect[3]))
            .min_by(|a, b| a.rect[0].total_cmp(&b.rect[0]))
            .cloned()
            .unwrap_or_else(|| panic!("nothing to the right of '{label}'"))
    }

    /// Runs frames (as the window does while something is pending, such as a plan computed on
    /// its own thread) until a drawn text satisfies `wanted`, for at most `limit`; returns it.
    pub fn wait_for_text(
        &mut self,
        limit: std::time::Duration,
        wanted: impl Fn(&str) -> bool,
    ) -> DrawnText {
        let until = std::time::Instant::now() + limit;
        loop {
            if let Some(t) = self.texts.iter().find(|t| wanted(&t.text)) {
                return t.clone();
            }
            assert!(
                std::time::Instant::now() < until,
                "no such text in the controls within {limit:?}; they show {:?}",
                self.texts.iter().map(|t| &t.text).collect::<Vec<_>>()
            );
            std::thread::sleep(std::time::Duration::from_millis(10));
            self.frame(Vec::new());
        }
    }
}
