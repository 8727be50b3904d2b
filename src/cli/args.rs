//! Parsers for the command line's composite values, and the arguments several commands share
//! (where a scene comes from).

use super::CliError;
use crate::model::Design;
use crate::panel::Panel;
use crate::render::Theme;
use crate::scene::{Scene, presets::PRESETS};
use clap::ValueEnum;
use clap::builder::{PossibleValue, TypedValueParser};
use std::ffi::OsStr;
use std::path::PathBuf;
use std::str::FromStr;

/// Where a scene comes from, the same for every command that takes one (`window`, `render`,
/// `record`, `simulate`): a file, given as `SCENE.toml` or `--scene SCENE.toml` (the two are
/// one argument), or `--preset NAME`.
#[derive(Debug, Clone, Default, clap::Args)]
pub(crate) struct SceneSource {
    /// Scene file (TOML); the same as --scene.
    #[arg(value_name = "SCENE.toml", conflicts_with_all = ["scene", "preset"])]
    scene_file: Option<PathBuf>,
    /// Scene file (TOML); the same as the positional SCENE.toml.
    #[arg(long, value_name = "SCENE.toml", conflicts_with = "preset")]
    scene: Option<PathBuf>,
    /// A preset scene instead of a file (`rprpr presets` describes them).
    #[arg(long, value_name = "NAME", value_parser = PresetName)]
    preset: Option<String>,
}

impl SceneSource {
    /// The scene file given, either way.
    pub fn file(&self) -> Option<&PathBuf> {
        self.scene_file.as_ref().or(self.scene.as_ref())
    }

    /// The preset's name given.
    pub fn preset(&self) -> Option<&str> {
        self.preset.as_deref()
    }

    /// Whether a scene was given at all.
    pub fn given(&self) -> bool {
        self.file().is_some() || self.preset.is_some()
    }

    /// Reads the file or builds the preset; fails, saying how to give one, when neither was
    /// given.
    pub fn load(&self) -> Result<Scene, CliError> {
        super::load_scene(self.file(), self.preset())
    }
}

/// The value parser of a preset's name: only the names of [`PRESETS`], which completions and
/// `--help` list.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PresetName;

impl TypedValueParser for PresetName {
    type Value = String;

    fn parse_ref(
        &self,
        cmd: &clap::Command,
        _arg: Option<&clap::Arg>,
        value: &OsStr,
    ) -> Result<String, clap::Error> {
        let name = value.to_string_lossy();
        if PRESETS.iter().any(|(n, _)| *n == name) {
            return Ok(name.into_owned());
        }
        let names: Vec<&str> = PRESETS.iter().map(|(n, _)| *n).collect();
        let message = format!(
            "unknown preset '{name}': use one of {} (`rprpr presets` describes them)",
            names.join(", ")
        );
        let mut cmd = cmd.clone();
        Err(cmd.error(clap::error::ErrorKind::InvalidValue, message))
    }

    fn possible_values(&self) -> Option<Box<dyn Iterator<Item = PossibleValue> + '_>> {
        Some(Box::new(
            PRESETS.iter().map(|(n, _)| PossibleValue::new(*n)),
        ))
    }
}

/// `--design A1,A2,B1,B2`.
#[derive(Debug, Clone, Copy)]
pub struct DesignArg(pub Design);

/// Parses `n` comma-separated plain decimals.
pub fn numbers<const N: usize>(text: &str, what: &str) -> Result<[f64; N], String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != N {
        return Err(format!(
            "{what} needs {N} comma-separated numbers, got {} in '{text}'",
            parts.len()
        ));
    }
    let mut out = [0.0; N];
    for (slot, part) in out.iter_mut().zip(&parts) {
        *slot = number(part).map_err(|e| format!("{what}: {e}"))?;
    }
    Ok(out)
}

/// Parses one plain decimal, rejecting NaN and infinities.
pub fn number(text: &str) -> Result<f64, String> {
    let v: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("'{text}' is not a number"))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("'{text}' is not a finite number"))
    }
}

impl FromStr for DesignArg {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let [a1, a2, b1, b2] = numbers::<4>(s, "--design A1,A2,B1,B2")?;
        Design::new(a1, a2, b1, b2)
            .map(DesignArg)
            .map_err(|e| e.to_string())
    }
}

/// `--view L1MIN,L1MAX,L2MIN,L2MAX`: a rectangle of the joint plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewArg {
    /// Left edge (l1).
    pub l1_min: f64,
    /// Right edge (l1).
    pub l1_max: f64,
    /// Bottom edge (l2).
    pub l2_min: f64,
    /// Top edge (l2).
    pub l2_max: f64,
}

impl FromStr for ViewArg {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let [l1_min, l1_max, l2_min, l2_max] = numbers::<4>(s, "--view L1MIN,L1MAX,L2MIN,L2MAX")?;
        if !(l1_min < l1_max && l2_min < l2_max) {
            return Err(format!("--view {s}: needs L1MIN < L1MAX and L2MIN < L2MAX"));
        }
        Ok(ViewArg {
            l1_min,
            l1_max,
            l2_min,
            l2_max,
        })
    }
}

impl ViewArg {
    /// Checks that every edge is within the joint lengths' range for `design`, widened to
    /// negative values (docs/ranges.md, "Valid ranges"): beyond it the field would be computed
    /// at lengths where the forward kinematics has no correct digit left.
    pub fn check(&self, design: &Design) -> Result<(), String> {
        let limit = crate::model::limits::lengths(design.scale()).max;
        let range = crate::model::limits::Range {
            min: -limit,
            max: limit,
            unit: "m",
        };
        for v in [self.l1_min, self.l1_max, self.l2_min, self.l2_max] {
            range.check("--view edge", v).map_err(|e| e.to_string())?;
        }
        Ok(())
    }
}

/// `--size WxH` in pixels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SizeArg {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

/// The largest accepted side, in pixels.
pub const MAX_SIDE: u32 = 16384;

impl FromStr for SizeArg {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let bad = || format!("--size '{s}' must be WIDTHxHEIGHT in pixels, like 1920x1080");
        let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
        let width: u32 = w.trim().parse().map_err(|_| bad())?;
        let height: u32 = h.trim().parse().map_err(|_| bad())?;
        if width == 0 || height == 0 {
            return Err(format!(
                "--size {s}: width and height must be at least 1 pixel"
            ));
        }
        if width > MAX_SIDE || height > MAX_SIDE {
            return Err(format!("--size {s}: at most {MAX_SIDE} pixels a side"));
        }
        Ok(SizeArg { width, height })
    }
}

/// `--theme`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub(crate) enum ThemeArg {
    Dark,
    Light,
}

impl From<ThemeArg> for Theme {
    fn from(t: ThemeArg) -> Theme {
        match t {
            ThemeArg::Dark => Theme::Dark,
            ThemeArg::Light => Theme::Light,
        }
    }
}

/// `--panel`: the full frame or a list of panels.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum PanelArg {
    All,
    Some(Vec<Panel>),
}

impl FromStr for PanelArg {
    type Err = String;
    /// `all`, or panel names ([`Panel::names`]) separated by commas; repeats are dropped.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        if s.trim() == "all" {
            return Ok(PanelArg::All);
        }
        let mut panels = Vec::new();
        for name in s.split(',').map(str::trim) {
            let panel = name.parse::<Panel>().map_err(|unknown| {
                let names: Vec<&str> = Panel::names().collect();
                let (last, rest) = names.split_last().unwrap_or((&"", &[]));
                format!(
                    "{unknown}: use all, {} or {last} (several separated by commas)",
                    rest.join(", ")
                )
            })?;
            if !panels.contains(&panel) {
                panels.push(panel);
            }
        }
        Ok(PanelArg::Some(panels))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn panel_lists_parse() {
        assert_eq!("all".parse::<PanelArg>(), Ok(PanelArg::All));
        assert_eq!(
            "joint, y,joint".parse::<PanelArg>(),
            Ok(PanelArg::Some(vec![Panel::Joint, Panel::YPlane]))
        );
        let e = "joints".parse::<PanelArg>().unwrap_err();
        assert!(e.contains("unknown panel 'joints'"), "{e}");
        assert!(
            e.ends_with("use all, robot, joint, task, phi, y, plots or design-map (several separated by commas)"),
            "{e}"
        );
    }
}
