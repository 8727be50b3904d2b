//! Standard output for the command line, with every write checked.
//!
//! `println!` panics when standard output fails (a full disk, `> /dev/full`). Here the first
//! failure is kept, later output is skipped, and [`finish`] reports it so that the program
//! ends with a message and status 1. A reader that went away (`rprpr simulate | head`, a
//! broken pipe) ends the program quietly with status 141, as a shell tool killed by SIGPIPE
//! would; SIGPIPE itself stays ignored so that a failing `ffmpeg` child cannot kill rprpr.

use std::io::Write;
use std::sync::Mutex;

/// How standard output ended.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Failure {
    /// The reader closed the pipe.
    Closed,
    /// Any other write error, with the operating system's message.
    Error(String),
}

static FAILURE: Mutex<Option<Failure>> = Mutex::new(None);

fn record(e: std::io::Error) {
    let failure = if e.kind() == std::io::ErrorKind::BrokenPipe {
        Failure::Closed
    } else {
        Failure::Error(e.to_string())
    };
    let mut slot = FAILURE.lock().unwrap_or_else(|p| p.into_inner());
    slot.get_or_insert(failure);
}

/// Whether an earlier write failed (later output is then skipped).
pub fn failed() -> bool {
    FAILURE.lock().map(|f| f.is_some()).unwrap_or(true)
}

/// Writes formatted text and a newline; a failure is kept for [`finish`].
pub fn line(args: std::fmt::Arguments<'_>) {
    if failed() {
        return;
    }
    let mut out = std::io::stdout().lock();
    if let Err(e) = out.write_fmt(args).and_then(|()| out.write_all(b"\n")) {
        record(e);
    }
}

/// Writes with `write`, keeping a failure for [`finish`]; returns whether it succeeded.
pub fn with(write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>) -> bool {
    if failed() {
        return false;
    }
    let mut out = std::io::stdout().lock();
    match write(&mut out) {
        Ok(()) => true,
        Err(e) => {
            record(e);
            false
        }
    }
}

/// Keeps a failure seen by a writer of its own (like `fk --batch`).
pub fn note(e: std::io::Error) {
    record(e);
}

/// Flushes standard output and says how it ended: `Ok` if every write succeeded.
pub fn finish() -> Result<(), Failure> {
    if let Err(e) = std::io::stdout().lock().flush() {
        record(e);
    }
    match FAILURE.lock().unwrap_or_else(|p| p.into_inner()).clone() {
        None => Ok(()),
        Some(f) => Err(f),
    }
}

/// `println!` with the write checked (see the module).
#[macro_export]
macro_rules! outln {
    () => { $crate::io::stdout::line(format_args!("")) };
    ($($arg:tt)*) => { $crate::io::stdout::line(format_args!($($arg)*)) };
}

static STDERR_FAILED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Writes a line on standard error; a failure (nowhere left to report it) makes the program
/// end with status 1 ([`stderr_failed`]) instead of panicking as `eprintln!` would.
pub fn error_line(args: std::fmt::Arguments<'_>) {
    let mut err = std::io::stderr().lock();
    if err
        .write_fmt(args)
        .and_then(|()| err.write_all(b"\n"))
        .is_err()
    {
        STDERR_FAILED.store(true, std::sync::atomic::Ordering::SeqCst);
    }
}

/// Whether a write to standard error failed.
pub fn stderr_failed() -> bool {
    STDERR_FAILED.load(std::sync::atomic::Ordering::SeqCst)
}

/// `eprintln!` with the write checked (see [`error_line`]).
#[macro_export]
macro_rules! errln {
    ($($arg:tt)*) => { $crate::io::stdout::error_line(format_args!($($arg)*)) };
}
