//! What the window showed when a scene was saved from it (Ctrl S): the `[view]` table of a
//! scene file. Every key is optional; a scene without the table opens with the defaults.
//!
//! ```toml
//! [view]
//! shown = 2                            # the solution in the robot view, 1 to 6
//! joint_range = [0.2, 1.6, 0.1, 1.4]   # l1 min, l1 max, l2 min, l2 max of the joint view, m
//! y_range = [-1.2, 1.2, -0.6, 0.6]     # Re y min, max, Im y min, max of the y plane, m
//! robot_range = [-1.5, 1.5, -1, 1.2]   # x min, max, y min, max of the robot view, m
//! numbering = [1, 2, 3, 4, 6, 5]       # solution k here is the solver's numbering[k]
//! tab = "control"                      # "kinematics", "geometry" or "control"
//! plots = true                         # the time plots
//! design_map = false                   # the design map instead of the task space
//! ```

use super::SceneError;

/// The tabs a scene may name in `[view] tab`.
pub const TAB_NAMES: &[&str] = &["kinematics", "geometry", "control"];

/// The saved view of the window.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SavedView {
    /// The solution shown in the robot view, 1 to 6, in the view's numbering (`numbering`,
    /// or the solver's order at the start's joints without it).
    pub shown: Option<usize>,
    /// The joint view's range `[l1_min, l1_max, l2_min, l2_max]`, m.
    pub joint_range: Option<[f64; 4]>,
    /// The complex y plane's range `[re_min, re_max, im_min, im_max]`, m.
    pub y_range: Option<[f64; 4]>,
    /// The robot view's range `[x_min, x_max, y_min, y_max]`, m.
    pub robot_range: Option<[f64; 4]>,
    /// How the window numbered (and coloured) the six solutions: solution `k` (1 to 6) of the
    /// view is solution `numbering[k - 1]` of the solver's own order at the start's joints.
    /// Tracking along a loop permutes the numbering; this keeps it on reopening.
    pub numbering: Option<[usize; 6]>,
    /// The controls' tab, by name (see [`TAB_NAMES`]).
    pub tab: Option<String>,
    /// Whether the time plots are shown.
    pub plots: Option<bool>,
    /// Whether the design map replaces the task space.
    pub design_map: Option<bool>,
}

fn value_error(key: &str, message: impl Into<String>) -> SceneError {
    SceneError::Value {
        key: format!("[view] {key}"),
        message: message.into(),
    }
}

impl SavedView {
    /// Checks every value; the error names the key and says what it may be.
    pub fn validate(&self) -> Result<(), SceneError> {
        if let Some(k) = self.shown
            && !(1..=6).contains(&k)
        {
            return Err(value_error(
                "shown",
                format!("{k} must be 1, 2, 3, 4, 5 or 6"),
            ));
        }
        for (key, range, axes) in [
            (
                "joint_range",
                self.joint_range,
                "l1_min, l1_max, l2_min, l2_max",
            ),
            ("y_range", self.y_range, "re_min, re_max, im_min, im_max"),
            (
                "robot_range",
                self.robot_range,
                "x_min, x_max, y_min, y_max",
            ),
        ] {
            if let Some([a, b, c, d]) = range {
                let ok = [a, b, c, d].iter().all(|v| v.is_finite() && v.abs() <= 1e3)
                    && b - a > 1e-3
                    && d - c > 1e-3;
                if !ok {
                    return Err(value_error(
                        key,
                        format!(
                            "[{a}, {b}, {c}, {d}] must be [{axes}] in metres, finite, within ±1000, with each max over its min by more than 0.001"
                        ),
                    ));
                }
            }
        }
        if let Some(n) = self.numbering {
            let mut seen = [false; 6];
            for &k in &n {
                if (1..=6).contains(&k) {
                    seen[k - 1] = true;
                }
            }
            if seen.contains(&false) {
                return Err(value_error(
                    "numbering",
                    format!("{n:?} must list 1, 2, 3, 4, 5 and 6, each once"),
                ));
            }
        }
        if let Some(tab) = &self.tab
            && !TAB_NAMES.contains(&tab.as_str())
        {
            return Err(value_error(
                "tab",
                format!("unknown tab '{tab}': use one of {}", TAB_NAMES.join(", ")),
            ));
        }
        Ok(())
    }

    /// Whether nothing is set.
    pub fn is_empty(&self) -> bool {
        *self == SavedView::default()
    }
}
