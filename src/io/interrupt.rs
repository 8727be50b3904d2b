//! Ctrl C (SIGINT) and SIGTERM: the first one sets a flag that long loops (recording frames,
//! simulating, timing renders) check between units of work, so that they stop, remove their
//! staged outputs and exit with status `128 + signal` (130 for SIGINT, 143 for SIGTERM). A
//! second signal ends the process at once.

use std::sync::atomic::{AtomicI32, Ordering};

/// The first signal received, or 0.
static SIGNAL: AtomicI32 = AtomicI32::new(0);

#[cfg(unix)]
extern "C" fn on_signal(signal: libc::c_int) {
    // Only async-signal-safe work here: an atomic swap, and `_exit` on the second signal.
    if SIGNAL.swap(signal, Ordering::SeqCst) != 0 {
        // SAFETY: `_exit` is async-signal-safe.
        unsafe { libc::_exit(128 + signal) };
    }
}

/// Installs the handler for SIGINT and SIGTERM (call once, early in `main`).
pub fn install() {
    #[cfg(unix)]
    // SAFETY: the handler only touches an atomic and calls the async-signal-safe `_exit`.
    unsafe {
        let handler = on_signal as extern "C" fn(libc::c_int) as libc::sighandler_t;
        libc::signal(libc::SIGINT, handler);
        libc::signal(libc::SIGTERM, handler);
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
    #[cfg(unix)]
    match SIGNAL.load(Ordering::SeqCst) {
        libc::SIGINT => return "SIGINT (Ctrl C)",
        libc::SIGTERM => return "SIGTERM",
        _ => {}
    }
    "a signal"
}
