//! What the window showed when a scene was saved from it (Ctrl S): the `[view]` table of a
//! scene file. Every key is optional; a scene without the table opens with the defaults.
//!
//! ```toml
//! [view]
//! shown = 2                            # the solution in the robot view, 1 to 6
//! joint_range = [0.2, 1.6, 0.1, 1.4]   # l1 min, l1 max, l2 min, l2 max of the joint view, m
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
    /// The solution shown in the robot view, 1 to 6, numbered as the solver orders the six
    /// solutions at the start's joints.
    pub shown: Option<usize>,
    /// The joint view's range `[l1_min, l1_max, l2_min, l2_max]`, m.
    pub joint_range: Option<[f64; 4]>,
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
            return Err(value_error("shown", format!("{k} must be 1, 2, 3, 4, 5 or 6")));
        }
        if let Some([a, b, c, d]) = self.joint_range {
            let ok = [a, b, c, d].iter().all(|v| v.is_finite() && v.abs() <= 1e3)
                && b - a > 1e-3
                && d - c > 1e-3;
            if !ok {
                return Err(value_error(
                    "joint_range",
                    format!(
                        "[{a}, {b}, {c}, {d}] must be [l1_min, l1_max, l2_min, l2_max] in metres, finite, within ±1000, with each max over its min by more than 0.001"
                    ),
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
