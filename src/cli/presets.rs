//! `rprpr presets`: the preset scenes, listed, or one of them as a scene file to start from.

use super::CliResult;
use super::args::PresetName;
use crate::scene::presets::{PRESETS, preset};
use clap::Args;

/// Arguments of `rprpr presets`.
#[derive(Debug, Args)]
pub struct PresetsArgs {
    /// Only this preset (its one-line description, or with --toml its scene file).
    #[arg(value_name = "NAME", value_parser = PresetName)]
    name: Option<String>,
    /// Print the preset as a scene file (TOML) that reads back to the same scene: save it,
    /// edit the copy, and give it to `window`, `render`, `record` or `simulate`.
    #[arg(long, requires = "name")]
    toml: bool,
}

/// `rprpr presets`.
pub fn run(a: PresetsArgs) -> CliResult {
    let listed = PRESETS
        .iter()
        .filter(|(name, _)| a.name.as_deref().is_none_or(|n| n == *name));
    for (name, description) in listed {
        if a.toml {
            // A comment line first: TOML readers skip it, people read it.
            crate::outln!("# The preset '{name}' of rprpr (`rprpr presets {name} --toml`).");
            let text = crate::scene::to_toml(&preset(name)?);
            crate::outln!("{}", text.trim_end_matches('\n'));
        } else {
            crate::outln!("{name:<22} {description}");
        }
    }
    Ok(())
}
