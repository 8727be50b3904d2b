//! `rprpr link`: the link that opens a scene in the web page (`index.html#scene=...`), so that
//! a lecturer can prepare links for slides or mail without opening the page.

use super::args::SceneSource;
use super::{CliError, CliResult};
use crate::model::Design;
use crate::scene::link;
use clap::Args;

/// The most characters `--base` may have (the page's address; the scene comes after it).
const BASE_LIMIT: usize = 2048;

/// Arguments of `rprpr link`.
#[derive(Debug, Args)]
pub struct LinkArgs {
    #[command(flatten)]
    scene: SceneSource,
    /// The page's address, without a fragment: where the page built by scripts/web is hosted
    /// (index.html, or its folder with a final /).
    #[arg(long, value_name = "URL", default_value = link::DEFAULT_BASE)]
    base: String,
}

/// `rprpr link`: prints the link on standard output.
pub fn run(design: Option<Design>, a: LinkArgs) -> CliResult {
    let base = checked_base(&a.base)?;
    let mut scene = a.scene.load()?;
    if let Some(d) = design {
        scene = scene.with_design(d)?;
    }
    crate::outln!("{}", link::url(base, &scene)?);
    Ok(())
}

/// `base` if it is an http or https address with no fragment, spaces or control characters.
fn checked_base(base: &str) -> Result<&str, CliError> {
    let lower = base.get(..8).unwrap_or(base).to_ascii_lowercase();
    if !(lower.starts_with("http://") || lower.starts_with("https://")) {
        return Err(CliError(format!(
            "--base {base:?} is not a web address: give the page's address, starting with http:// or https:// (e.g. https://example.org/rprpr/index.html)"
        )));
    }
    if base.chars().count() > BASE_LIMIT {
        return Err(CliError(format!(
            "--base is {} characters long, more than {BASE_LIMIT}: give the page's address alone",
            base.chars().count()
        )));
    }
    if base.contains('#') {
        return Err(CliError(format!(
            "--base {base:?} has a fragment (#...), where the link puts its scene: give the page's address without it"
        )));
    }
    if base.chars().any(|c| c.is_whitespace() || c.is_control()) {
        return Err(CliError(format!(
            "--base {base:?} holds a space or a control character: write a space as %20"
        )));
    }
    Ok(base)
}
