//! `rprpr completions SHELL` and `rprpr man`: the shell completion scripts (clap_complete) and
//! the manual pages (clap_mangen), both generated from the command line's own definition, so
//! they cannot drift from it.

use super::{CliError, CliResult};
use clap::{Args, CommandFactory};
use std::path::PathBuf;

/// Arguments of `rprpr completions`.
#[derive(Debug, Args)]
pub struct CompletionsArgs {
    /// The shell to write the completion script for.
    #[arg(value_enum)]
    shell: clap_complete::Shell,
}

/// Arguments of `rprpr man`.
#[derive(Debug, Args)]
pub struct ManArgs {
    /// Write rprpr.1 and one page per command (rprpr-fk.1, ...) into this existing folder,
    /// instead of printing rprpr.1 on stdout.
    #[arg(short, long, value_name = "DIR")]
    out: Option<PathBuf>,
}

/// `rprpr completions`: the script on stdout.
pub fn completions(a: CompletionsArgs) -> CliResult {
    let mut script = Vec::new();
    clap_complete::generate(a.shell, &mut super::Cli::command(), "rprpr", &mut script);
    print_bytes(&script);
    Ok(())
}

/// `rprpr man`.
pub fn man(a: ManArgs) -> CliResult {
    let mut cmd = super::Cli::command().disable_help_subcommand(true);
    cmd.build(); // gives the commands their page names (rprpr-fk) and the global options
    let Some(dir) = a.out else {
        print_bytes(&page(&cmd)?);
        return Ok(());
    };
    if !dir.is_dir() {
        return Err(CliError(format!(
            "--out {}: not a folder; give an existing folder for the pages (mkdir it first)",
            dir.display()
        )));
    }
    let mut pages = vec![cmd.clone()];
    pages.extend(cmd.get_subcommands().filter(|s| !s.is_hide_set()).cloned());
    for command in &pages {
        let name = clap_mangen::Man::new(command.clone()).get_filename();
        let path = dir.join(&name);
        crate::io::staged::write(&path, &page(command)?)
            .map_err(|e| CliError(format!("cannot write {}: {e}", path.display())))?;
    }
    crate::outln!(
        "wrote {} manual pages into {} (read one with `man -l {}`)",
        pages.len(),
        dir.display(),
        dir.join("rprpr.1").display()
    );
    Ok(())
}

/// The roff text of `command`'s page: clap_mangen's sections, with the `--help` examples
/// (`after_help`) as an EXAMPLES section of unfilled lines in place of its filled EXTRA one.
fn page(command: &clap::Command) -> Result<Vec<u8>, CliError> {
    let man = clap_mangen::Man::new(command.clone());
    let mut out = Vec::new();
    let failed = |e: std::io::Error| CliError(format!("cannot render the manual page: {e}"));
    man.render_title(&mut out).map_err(failed)?;
    man.render_name_section(&mut out).map_err(failed)?;
    man.render_synopsis_section(&mut out).map_err(failed)?;
    man.render_description_section(&mut out).map_err(failed)?;
    man.render_options_section(&mut out).map_err(failed)?;
    if command.has_subcommands() {
        man.render_subcommands_section(&mut out).map_err(failed)?;
    }
    if let Some(help) = command.get_after_help() {
        let text = help.to_string();
        let mut roff = roff::Roff::new();
        roff.control("SH", ["EXAMPLES"]).control("nf", []);
        for line in text.lines().filter(|l| *l != "Examples:") {
            roff.text([roff::roman(line.trim_start())]);
        }
        roff.control("fi", []);
        roff.to_writer(&mut out).map_err(failed)?;
    }
    if command.get_version().is_some() {
        man.render_version_section(&mut out).map_err(failed)?;
    }
    Ok(out)
}

/// Writes generated text on stdout through the checked writer.
fn print_bytes(bytes: &[u8]) {
    crate::io::stdout::with(|w| w.write_all(bytes));
}
