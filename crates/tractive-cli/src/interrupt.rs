//! SIGINT and SIGTERM: the program stops with exit code 130 or 143 and leaves no temporary
//! result behind.
//!
//! While no temporary result exists, a signal ends the program at once (in the handler). While
//! one exists (see [`crate::atomic::ResultDir`]), the signal is only recorded; the next
//! [`checkpoint`] (every solver step, every buffered write, the start of a commit) removes the
//! temporary result and ends the program.

use std::io;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, OnceLock};

use signal_hook::consts::{SIGINT, SIGTERM};

/// The handlers' shared state.
struct Signals {
    /// The number of the last signal received, 0 for none.
    received: Arc<AtomicUsize>,
    /// True while nothing needs cleaning up: the handler itself ends the program.
    exit_at_once: Arc<AtomicBool>,
    /// The temporary result to remove before ending the program.
    temporary: Mutex<Option<PathBuf>>,
}

static SIGNALS: OnceLock<Signals> = OnceLock::new();

/// Exit code of a program ended by `signal`, as a shell reports it.
fn exit_code(signal: usize) -> i32 {
    128 + signal as i32
}

/// Install the handlers for SIGINT and SIGTERM; called once at start-up.
pub fn install() -> io::Result<()> {
    let signals = SIGNALS.get_or_init(|| Signals {
        received: Arc::new(AtomicUsize::new(0)),
        exit_at_once: Arc::new(AtomicBool::new(true)),
        temporary: Mutex::new(None),
    });
    for signal in [SIGINT, SIGTERM] {
        let number = usize::try_from(signal).map_err(io::Error::other)?;
        signal_hook::flag::register_conditional_shutdown(
            signal,
            exit_code(number),
            Arc::clone(&signals.exit_at_once),
        )?;
        signal_hook::flag::register_usize(signal, Arc::clone(&signals.received), number)?;
    }
    Ok(())
}

/// If a signal has arrived: remove the temporary result and end the program.
pub fn checkpoint() {
    let Some(signals) = SIGNALS.get() else {
        return;
    };
    let signal = signals.received.load(Ordering::SeqCst);
    if signal == 0 {
        return;
    }
    let temporary = signals
        .temporary
        .lock()
        .map_or(None, |mut guard| guard.take());
    if let Some(path) = temporary {
        // Ending anyway: a directory that cannot be removed cannot be helped here.
        let _ = std::fs::remove_dir_all(path);
    }
    std::process::exit(exit_code(signal));
}

/// While it lives, a signal is only recorded and handled at the next [`checkpoint`]; make one
/// before creating a temporary result and drop it once the temporary result is gone (moved into
/// place or removed): a signal that arrived meanwhile then ends the program.
pub struct Deferral;

impl Deferral {
    /// Start deferring signals.
    pub fn begin() -> Deferral {
        if let Some(signals) = SIGNALS.get() {
            signals.exit_at_once.store(false, Ordering::SeqCst);
        }
        Deferral
    }

    /// The temporary result that a [`checkpoint`] removes before ending the program.
    pub fn remove_on_signal(&self, temporary: &Path) {
        if let Some(signals) = SIGNALS.get() {
            if let Ok(mut guard) = signals.temporary.lock() {
                *guard = Some(temporary.to_path_buf());
            }
        }
        checkpoint();
    }
}

impl Drop for Deferral {
    fn drop(&mut self) {
        if let Some(signals) = SIGNALS.get() {
            if let Ok(mut guard) = signals.temporary.lock() {
                *guard = None;
            }
            signals.exit_at_once.store(true, Ordering::SeqCst);
        }
        checkpoint();
    }
}
