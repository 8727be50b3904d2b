//! The `rprpr` binary: see `rprpr --help`.

fn main() -> std::process::ExitCode {
    rprpr::cli::main()
}
