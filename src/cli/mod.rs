//! The `rprpr` command line: one subcommand per task, each in its own module.

mod args;
mod batch;
mod csv;
/// `fk --batch` on any reader and writer (the benches time it in memory).
pub use batch::{Answers, Source, fk_lines};
mod design_map;
mod examples;
mod field;
mod figure;
mod json;
mod json_line;
mod kinematics;
mod link;
mod manual;
mod output;
mod plan;
mod playback;
mod presets;
mod record;
mod render;
mod simulate;
mod track;
mod window;

use args::DesignArg;
use clap::{Parser, Subcommand};
use std::path::PathBuf;

/// An error for the user: what went wrong and what to do; printed on stderr.
#[derive(Debug)]
pub struct CliError(pub String);

impl<E: std::fmt::Display> From<E> for CliError {
    fn from(e: E) -> Self {
        CliError(e.to_string())
    }
}

/// Result of a command.
pub type CliResult = Result<(), CliError>;

/// rprpr: kinematics, singularities and dynamics of the 2RPR-PR planar parallel robot.
#[derive(Debug, Parser)]
#[command(
    name = "rprpr",
    version,
    about,
    allow_negative_numbers = true,
    after_help = examples::RPRPR
)]
pub struct Cli {
    /// Robot design as A1,A2,B1,B2 in metres (default: the paper's 0.4,-0.2,0.6,0.5).
    #[arg(
        long,
        global = true,
        value_name = "A1,A2,B1,B2",
        allow_hyphen_values = true
    )]
    design: Option<DesignArg>,

    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Forward kinematics: all six complex solutions (y, phi) for actuator lengths (l1, l2).
    #[command(after_help = examples::FK)]
    Fk(kinematics::FkArgs),
    /// Inverse kinematics: actuator lengths (l1, l2) for a pose (y, phi).
    #[command(after_help = examples::IK)]
    Ik(kinematics::IkArgs),
    /// The quadruple points lambda_0 and lambda_pi and whether each can be encircled.
    #[command(after_help = examples::SINGULAR)]
    Singular(kinematics::SingularArgs),
    /// Track the six solutions around a closed joint-space loop and report the permutation.
    #[command(after_help = examples::TRACK)]
    Track(track::TrackArgs),
    /// Count real solutions at every pixel of a joint-space grid (the CPU twin of the GPU field).
    #[command(after_help = examples::FIELD)]
    Field(field::FieldArgs),
    /// Which quadruple point can be encircled over the (a1, a2) plane, for fixed b1, b2.
    #[command(after_help = examples::DESIGN_MAP)]
    DesignMap(design_map::DesignMapArgs),
    /// Simulate the PD-controlled dynamics of a scene.
    #[command(after_help = examples::SIMULATE)]
    Simulate(simulate::SimulateArgs),
    /// Open the interactive window (the default when no command is given).
    #[command(after_help = examples::WINDOW)]
    Window(window::WindowArgs),
    /// Render the GPU views of one state to a PNG (offscreen), optionally timing frames.
    #[command(after_help = examples::RENDER)]
    Render(render::RenderArgs),
    /// Record a scene as an animation: GIF, animated PNG, numbered PNGs or MP4 (offscreen).
    #[command(after_help = examples::RECORD)]
    Record(record::RecordArgs),
    /// Plan a verified change of assembly mode: a loop around a quadruple point, or a crossing.
    #[command(after_help = examples::PLAN)]
    Plan(plan::PlanArgs),
    /// List the preset scenes, or print one as a scene file to start from (--toml).
    #[command(after_help = examples::PRESETS)]
    Presets(presets::PresetsArgs),
    /// Print the link that opens a scene in the web page (index.html#scene=...).
    #[command(after_help = examples::LINK)]
    Link(link::LinkArgs),
    /// Print a shell completion script (bash, zsh, fish, elvish, powershell) on stdout.
    #[command(after_help = examples::COMPLETIONS)]
    Completions(manual::CompletionsArgs),
    /// Print the manual page (roff) on stdout, or write every command's page into a folder.
    #[command(after_help = examples::MAN)]
    Man(manual::ManArgs),
}

/// Parses the process arguments and runs the command; returns the exit status (docs/ranges.md,
/// "Exit statuses"): 0 on success, 1 on any failure (bad input, a failed write, an internal
/// error), 2 for a malformed command line, 130 or 143 when interrupted by SIGINT or SIGTERM, 141
/// when the reader of standard output went away.
pub fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    // A panic is a bug, but it must still end as a failure with a message, after the staged
    // outputs it unwinds through have removed their temporary files.
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| run(cli)))
        .unwrap_or_else(|_| {
            Err(CliError(
                "internal error (a bug in rprpr, reported above); no output was written under its final name"
                    .into(),
            ))
        });
    let stdout = crate::io::stdout::finish();
    if let Some(status) = crate::io::interrupt::exit_status() {
        crate::errln!(
            "error: interrupted by {}; no partial output was left under its final name",
            crate::io::interrupt::name()
        );
        return std::process::ExitCode::from(status);
    }
    match (result, stdout) {
        (_, Err(crate::io::stdout::Failure::Closed)) => std::process::ExitCode::from(141),
        (Err(CliError(message)), _) => {
            crate::errln!("error: {message}");
            std::process::ExitCode::FAILURE
        }
        (Ok(()), Err(crate::io::stdout::Failure::Error(e))) => {
            crate::errln!("error: cannot write standard output: {e}");
            std::process::ExitCode::FAILURE
        }
        (Ok(()), Ok(())) if crate::io::stdout::stderr_failed() => std::process::ExitCode::FAILURE,
        (Ok(()), Ok(())) => std::process::ExitCode::SUCCESS,
    }
}

fn run(cli: Cli) -> CliResult {
    let design = cli.design.map(|d| d.0).unwrap_or_default();
    let command = cli
        .command
        .unwrap_or(Command::Window(window::WindowArgs::default()));
    match command {
        Command::Window(a) => window::run(cli.design.map(|d| d.0), a),
        Command::Fk(a) => kinematics::fk(&design, a),
        Command::Ik(a) => kinematics::ik(&design, a),
        Command::Singular(a) => kinematics::singular(&design, a),
        Command::Track(a) => track::run(&design, a),
        Command::Field(a) => field::run(&design, a),
        Command::DesignMap(a) => design_map::run(&design, a),
        Command::Simulate(a) => simulate::run(cli.design.map(|d| d.0), a),
        Command::Render(a) => render::run(cli.design.map(|d| d.0), a),
        Command::Record(a) => record::run(cli.design.map(|d| d.0), a),
        Command::Plan(a) => plan::run(&design, a),
        Command::Presets(a) => presets::run(a),
        Command::Link(a) => link::run(cli.design.map(|d| d.0), a),
        Command::Completions(a) => manual::completions(a),
        Command::Man(a) => manual::man(a),
    }
}

/// Where a scene comes from: a file or a preset.
pub(crate) fn load_scene(
    file: Option<&PathBuf>,
    preset: Option<&str>,
) -> Result<crate::scene::Scene, CliError> {
    match (file, preset) {
        (Some(path), None) => Ok(crate::scene::read(path)?),
        (None, Some(name)) => Ok(crate::scene::presets::preset(name)?),
        (Some(_), Some(_)) => Err(CliError(
            "give either a scene file or --preset, not both".into(),
        )),
        (None, None) => Err(CliError(
            "give a scene file (SCENE.toml) or --preset NAME; `rprpr presets` lists the presets"
                .into(),
        )),
    }
}
