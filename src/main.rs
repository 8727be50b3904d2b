//! The `rprpr` binary: see `rprpr --help`.

fn main() -> std::process::ExitCode {
    // SIGPIPE stays ignored (Rust's default), so that a failing `ffmpeg` child is an error we
    // report, not a silent death; a closed standard output is handled in `rprpr::io::stdout`.
    rprpr::io::interrupt::install();
    rprpr::cli::main()
}
