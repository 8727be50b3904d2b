//! What a scene scripts for a recording or a lecture: how it moves, which panels it shows,
//! the phi cylinder's camera path and timed captions (the `[animation]` table of a scene file).

use super::SceneError;
use crate::panel::Panel;

/// How a scene moves in time.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Motion {
    /// Kinematic: the joints follow the `[[reference]]` path exactly, in time, with the six
    /// solutions tracked continuously.
    Path,
    /// Dynamic: the PD controller pulls the joints towards the `[[reference]]`, and the
    /// simulated robot moves (it may pass through a singularity).
    Dynamics,
}

impl Motion {
    /// The name used in scene files.
    pub fn name(self) -> &'static str {
        match self {
            Motion::Path => "path",
            Motion::Dynamics => "dynamics",
        }
    }
}

/// A line of text shown on the frame from `from` to `to` seconds.
#[derive(Debug, Clone, PartialEq)]
pub struct Caption {
    /// First time shown, s.
    pub from: f64,
    /// Last time shown, s.
    pub to: f64,
    /// The text.
    pub text: String,
}

/// The phi cylinder's camera at time `t`; between keys the camera moves linearly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CameraKey {
    /// Time, s.
    pub t: f64,
    /// Azimuth, radians (see `CylinderCamera::yaw`).
    pub yaw: f64,
    /// Elevation, radians.
    pub pitch: f64,
    /// Magnification, 1 = fit.
    pub zoom: f64,
}

/// The colour themes a scene may name.
pub const THEME_NAMES: &[&str] = &["dark", "light"];

/// The scripted presentation of a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Animation {
    /// Kinematic or dynamic.
    pub motion: Motion,
    /// Panels to show, by name (see [`Panel::names`]); `None` is the whole window, controls
    /// included.
    pub panels: Option<Vec<String>>,
    /// Timed captions.
    pub captions: Vec<Caption>,
    /// Camera keys of the phi cylinder, in increasing time; empty keeps the default camera.
    pub camera: Vec<CameraKey>,
    /// Frames per second of a recording (default 30).
    pub fps: Option<u32>,
    /// Size of a recording in pixels (default 1280x720).
    pub size: Option<[u32; 2]>,
    /// Colour theme, `dark` or `light` (default dark).
    pub theme: Option<String>,
    /// What the window showed when the scene was saved from it (the `[view]` table).
    pub view: super::SavedView,
}

impl Animation {
    /// An animation with nothing scripted but the motion.
    pub fn plain(motion: Motion) -> Self {
        Animation {
            motion,
            panels: None,
            captions: Vec::new(),
            camera: Vec::new(),
            fps: None,
            size: None,
            theme: None,
            view: super::SavedView::default(),
        }
    }

    /// The captions shown at time `t`, joined by " · " when several overlap.
    pub fn caption_at(&self, t: f64) -> Option<String> {
        let shown: Vec<&str> = self
            .captions
            .iter()
            .filter(|c| c.from <= t && t <= c.to)
            .map(|c| c.text.as_str())
            .collect();
        (!shown.is_empty()).then(|| shown.join(" · "))
    }

    /// The camera `(yaw, pitch, zoom)` at time `t`, interpolated linearly between keys and held
    /// before the first and after the last; `None` without keys.
    pub fn camera_at(&self, t: f64) -> Option<[f64; 3]> {
        let keys = &self.camera;
        let first = keys.first()?;
        let last = keys.last()?;
        let at = |k: &CameraKey| [k.yaw, k.pitch, k.zoom];
        if t <= first.t {
            return Some(at(first));
        }
        if t >= last.t {
            return Some(at(last));
        }
        let i = keys.partition_point(|k| k.t <= t);
        let (a, b) = (&keys[i - 1], &keys[i]);
        let s = (t - a.t) / (b.t - a.t);
        let (pa, pb) = (at(a), at(b));
        Some([0, 1, 2].map(|j| pa[j] + s * (pb[j] - pa[j])))
    }

    /// Checks every scripted value; errors name the key as written in a scene file.
    pub fn validate(&self) -> Result<(), SceneError> {
        let bad = |key: &str, message: String| SceneError::Value {
            key: key.into(),
            message,
        };
        if let Some(panels) = &self.panels {
            if panels.is_empty() {
                return Err(bad(
                    "[animation] panels",
                    "is empty: name at least one panel, or leave it out for the whole window"
                        .into(),
                ));
            }
            for p in panels {
                if let Err(unknown) = p.parse::<Panel>() {
                    return Err(bad(
                        "[animation] panels",
                        format!(
                            "{unknown}: use {} (or leave panels out for the whole window)",
                            Panel::names().collect::<Vec<_>>().join(", ")
                        ),
                    ));
                }
            }
        }
        for (i, c) in self.captions.iter().enumerate() {
            let key = format!("[[animation.caption]] {}", i + 1);
            if !(c.from.is_finite() && c.to.is_finite() && c.from <= c.to) {
                return Err(bad(
                    &key,
                    format!(
                        "from = {} and to = {} must be finite times with from <= to",
                        c.from, c.to
                    ),
                ));
            }
            if let Err(problem) = check_caption(&c.text) {
                return Err(bad(&key, format!("text {problem}")));
            }
        }
        let mut previous: Option<f64> = None;
        for (i, k) in self.camera.iter().enumerate() {
            let key = format!("[[animation.camera]] {}", i + 1);
            if ![k.t, k.yaw, k.pitch, k.zoom].iter().all(|v| v.is_finite()) {
                return Err(bad(
                    &key,
                    "t, yaw, pitch and zoom must be finite numbers".into(),
                ));
            }
            if !(k.zoom > 0.0) {
                return Err(bad(&key, format!("zoom = {} must be positive", k.zoom)));
            }
            if let Some(p) = previous
                && k.t <= p
            {
                return Err(bad(
                    &key,
                    format!(
                        "t = {} is not after the previous key's t = {p}; keys must be in increasing time",
                        k.t
                    ),
                ));
            }
            previous = Some(k.t);
        }
        if let Some(fps) = self.fps
            && !(1..=120).contains(&fps)
        {
            return Err(bad(
                "[animation] fps",
                format!("{fps} must be 1 to 120 frames per second"),
            ));
        }
        if let Some([w, h]) = self.size
            && (w == 0 || h == 0 || w > 16384 || h > 16384)
        {
            return Err(bad(
                "[animation] size",
                format!("{w}x{h} must be 1 to 16384 pixels a side"),
            ));
        }
        if let Some(t) = &self.theme
            && !THEME_NAMES.contains(&t.as_str())
        {
            return Err(bad(
                "[animation] theme",
                format!("unknown theme '{t}': use dark or light"),
            ));
        }
        Ok(())
    }
}

/// The most characters of a caption.
pub const MAX_CAPTION: usize = 200;

/// Checks a caption's text: one line of 1 to [`MAX_CAPTION`] printable characters (a control
/// character such as a newline would be drawn as a box). Used for scene captions and for
/// `rprpr render --caption`; the error says what is wrong.
pub fn check_caption(text: &str) -> Result<(), String> {
    if text.trim().is_empty() {
        return Err("is empty".into());
    }
    if let Some(ch) = text.chars().find(|ch| ch.is_control()) {
        return Err(format!(
            "contains the control character {ch:?}; a caption is one line of printable text: for several lines give several [[animation.caption]] entries"
        ));
    }
    let n = text.chars().count();
    if n > MAX_CAPTION {
        return Err(format!(
            "has {n} characters, over the limit of {MAX_CAPTION}; a caption is one line"
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn camera_interpolates_and_holds() {
        let mut a = Animation::plain(Motion::Path);
        assert_eq!(a.camera_at(1.0), None);
        a.camera = vec![
            CameraKey {
                t: 1.0,
                yaw: 0.0,
                pitch: 0.2,
                zoom: 1.0,
            },
            CameraKey {
                t: 3.0,
                yaw: 1.0,
                pitch: 0.4,
                zoom: 2.0,
            },
        ];
        assert_eq!(a.camera_at(0.0), Some([0.0, 0.2, 1.0]));
        let mid = a.camera_at(2.0).unwrap();
        assert!((mid[0] - 0.5).abs() < 1e-12 && (mid[1] - 0.3).abs() < 1e-12);
        assert_eq!(a.camera_at(9.0), Some([1.0, 0.4, 2.0]));
    }

    #[test]
    fn captions_overlap_and_end() {
        let mut a = Animation::plain(Motion::Path);
        a.captions = vec![
            Caption {
                from: 0.0,
                to: 2.0,
                text: "one".into(),
            },
            Caption {
                from: 1.0,
                to: 3.0,
                text: "two".into(),
            },
        ];
        assert_eq!(a.caption_at(0.5).as_deref(), Some("one"));
        assert_eq!(a.caption_at(1.5).as_deref(), Some("one · two"));
        assert_eq!(a.caption_at(3.5), None);
    }
}
