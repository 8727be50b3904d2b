//! Ctrl C (SIGINT) and SIGTERM.
//!
//! While nothing is staged ([`super::staged`]) a signal ends the process at once with status
//! `128 + signal` (130 for SIGINT, 143 for SIGTERM): there is nothing to clean up. While an
//! output is staged ([`cooperate`]) the first signal only sets a flag that long loops (the
//! frames of a recording) check between units of work, and that makes every commit refuse, so
//! the run stops, removes its staged files and exits with the same status. A second signal
//! ends the process at once.
//!
//! On Windows the C runtime's `signal` delivers Ctrl C as SIGINT, on a thread of its own, and
//! the same handler serves; SIGTERM is never raised there.

use std::sync::atomic::{AtomicI32, AtomicUsize, Ordering};

/// The first signal received, or 0.
static SIGNAL: AtomicI32 = AtomicI32::new(0);
/// How many [`Cooperative`] guards are alive.
static ACTIVE: AtomicUsize = AtomicUsize::new(0);

#[cfg(any(unix, windows))]
extern "C" fn on_signal(signal: libc::c_int) {
    // Only async-signal-safe work here: atomics, `write` and `_exit`.
    let first = SIGNAL.swap(signal, Ordering::SeqCst) == 0;
    if !first || ACTIVE.load(Ordering::SeqCst) == 0 {
        let message = b"rprpr: interrupted\n";
        // SAFETY: `write` and `_exit` are async-signal-safe; the buffer is valid.
        unsafe {
            libc::write(2, message.as_ptr().cast(), message.len() as _);
            libc::_exit(128 + signal);
        }
    }
}

/// Installs the handler for SIGINT and SIGTERM (call once, early in `main`).
pub fn install() {
    #[cfg(any(unix, windows))]
    // SAFETY: the handler only touches atomics and calls async-signal-safe functions.
    unsafe {
        let handler = on_signal as extern "C" fn(libc::c_int) as libc::sighandler_t;
        libc::signal(libc::SIGINT, handler);
        libc::signal(libc::SIGTERM, handler);
    }
}

/// While alive, a signal is noticed ([`requested`]) instead of ending the process at once.
#[derive(Debug)]
pub struct Cooperative(());

/// Makes signals cooperative until the guard is dropped (see the module).
pub fn cooperate() -> Cooperative {
    ACTIVE.fetch_add(1, Ordering::SeqCst);
    Cooperative(())
}

impl Drop for Cooperative {
    fn drop(&mut self) {
        ACTIVE.fetch_sub(1, Ordering::SeqCst);
    }
}

/// Whether an interruption was requested.
pub fn requested() -> bool {
    SIGNAL.load(Ordering::SeqCst) != 0
}

/// The exit status for the interruption received, `128 + signal`, if any.
pub fn exit_status() -> Option<u8> {
    match SIGNAL.load(Ordering::SeqCst) {
        0 => None,
        s => Some((128 + s).clamp(1, 255) as u8),
    }
}

/// The signal's name for messages.
pub fn name() -> &'static str {
    #[cfg(any(unix, windows))]
    match SIGNAL.load(Ordering::SeqCst) {
        libc::SIGINT => return "SIGINT (Ctrl C)",
        libc::SIGTERM => return "SIGTERM",
        _ => {}
    }
    "a signal"
}
