//! [`Panel`]: the application's panels (paper Fig. 2, the time plots and the design map), with
//! the one list of their names that scene files and the command line share. Plain data, used
//! by the scenes, the renderer's layout, the application and the command line alike.

use std::fmt;
use std::str::FromStr;

/// One of the application's panels.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Panel {
    /// p1: the robot.
    Robot,
    /// p2: the joint space `(l1, l2)`.
    Joint,
    /// p3: the controls (drawn by the window's UI, not by the renderer).
    Controls,
    /// p4: the task space `(phi, y)`.
    Task,
    /// p5: the complex angles on a cylinder.
    Phi,
    /// p6: the complex y plane.
    YPlane,
    /// The time plots of the dynamics.
    Plots,
    /// The design map: which quadruple point can be encircled over the `(a1, a2)` plane (not
    /// part of the paper's frame; the window shows it instead of the task space on request).
    DesignMap,
}

impl Panel {
    /// Every panel, in the order of the paper's numbering, plots, then the design map last.
    pub const ALL: [Panel; 8] = [
        Panel::Robot,
        Panel::Joint,
        Panel::Controls,
        Panel::Task,
        Panel::Phi,
        Panel::YPlane,
        Panel::Plots,
        Panel::DesignMap,
    ];

    /// The panels a scene (`[animation] panels`) or `--panel` may name: all but the controls,
    /// in the order of [`Panel::ALL`].
    pub const NAMED: [Panel; 7] = [
        Panel::Robot,
        Panel::Joint,
        Panel::Task,
        Panel::Phi,
        Panel::YPlane,
        Panel::Plots,
        Panel::DesignMap,
    ];

    /// The name a scene file and the command line use (`"y"` for the y plane).
    pub fn name(self) -> &'static str {
        match self {
            Panel::Robot => "robot",
            Panel::Joint => "joint",
            Panel::Controls => "controls",
            Panel::Task => "task",
            Panel::Phi => "phi",
            Panel::YPlane => "y",
            Panel::Plots => "plots",
            Panel::DesignMap => "design-map",
        }
    }

    /// The names of [`Panel::NAMED`], in order.
    pub fn names() -> impl Iterator<Item = &'static str> {
        Panel::NAMED.into_iter().map(Panel::name)
    }

    /// Title shown at the panel's top-left corner.
    pub fn title(self) -> &'static str {
        match self {
            Panel::Robot => "Robot",
            Panel::Joint => "Joint space",
            Panel::Controls => "Controls",
            Panel::Task => "Task space",
            Panel::Phi => "\u{3c6} cylinder",
            Panel::YPlane => "Complex position y",
            Panel::Plots => "Actuator lengths over time",
            Panel::DesignMap => "Design map",
        }
    }
}

impl fmt::Display for Panel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A panel name that is not one of [`Panel::names`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnknownPanel(pub String);

impl fmt::Display for UnknownPanel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "unknown panel '{}'", self.0)
    }
}

impl std::error::Error for UnknownPanel {}

impl FromStr for Panel {
    type Err = UnknownPanel;

    /// One of [`Panel::names`], exactly (the controls cannot be named: the UI draws them).
    fn from_str(name: &str) -> Result<Self, Self::Err> {
        Panel::NAMED
            .into_iter()
            .find(|p| p.name() == name)
            .ok_or_else(|| UnknownPanel(name.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for p in Panel::NAMED {
            assert_eq!(p.to_string().parse::<Panel>(), Ok(p));
        }
        assert!("controls".parse::<Panel>().is_err());
        assert!("Robot".parse::<Panel>().is_err());
    }
}
