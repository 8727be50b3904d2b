//! The `rprpr` binary: see `rprpr --help`.

fn main() -> std::process::ExitCode {
    // First, before any thread starts: the logger and the environment of the GPU probe.
    rprpr::logging::init();
    // SIGPIPE stays ignored (Rust's default), so that a failing `ffmpeg` child is an error we
    // report, not a silent death; a closed standard output is handled in `rprpr::io::stdout`.
    rprpr::io::interrupt::install();
    rprpr::cli::main()
}
