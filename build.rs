//! Compresses the release binary's debug sections where the linker can (Linux, GNU
//! toolchains), so that it stays small with its line tables.
//!
//! `[profile.release]` keeps line tables for rprpr's own code, so that its backtraces name
//! lines, and none for the dependencies (Cargo.toml). zlib-compressed, those tables take a
//! third of the room; the standard library's backtraces, `addr2line` and the debuggers read
//! them as they are. Only the `rprpr` binary is linked so: test and bench binaries, and other
//! targets' builds (Windows, macOS, the web page), are left as they were.

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    let var = |name: &str| std::env::var(name).unwrap_or_default();
    let linux_gnu = var("CARGO_CFG_TARGET_OS") == "linux" && var("CARGO_CFG_TARGET_ENV") == "gnu";
    if linux_gnu && var("PROFILE") == "release" {
        println!("cargo::rustc-link-arg-bin=rprpr=-Wl,--compress-debug-sections=zlib");
    }
}
