//! SIGINT handling: the first Ctrl-C asks the run to stop; the runner then finishes the
//! MCAP file, writes the summary with `complete = false`, and exits 130.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// A flag raised by SIGINT (or by the test hook).
#[derive(Debug, Clone, Default)]
pub struct Interrupt(Arc<AtomicBool>);

impl Interrupt {
    /// A flag that SIGINT raises. Installing the handler can fail only if another
    /// handler is installed already (in-process tests); the flag then still works
    /// through [`Interrupt::raise`].
    pub fn install() -> Self {
        let flag = Self::default();
        let inner = Arc::clone(&flag.0);
        let _ = ctrlc::set_handler(move || inner.store(true, Ordering::SeqCst));
        flag
    }

    /// Raises the flag.
    pub fn raise(&self) {
        self.0.store(true, Ordering::SeqCst);
    }

    /// Whether the flag is raised.
    pub fn raised(&self) -> bool {
        self.0.load(Ordering::SeqCst)
    }
}
