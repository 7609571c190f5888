//! The terminal streams, written without panicking: standard output closed early (a
//! pipe into `head`) ends the output quietly, as `cat` does; any other write failure is
//! an I/O error for the caller; messages on standard error are best effort (there is
//! nowhere else to report a failure to write them).

use std::fmt;
use std::io::Write;

/// Standard output is gone or failing.
#[derive(Debug)]
pub enum OutError {
    /// The reader went away (`EPIPE`): stop writing, exit quietly.
    Closed,
    /// Any other failure, for a message and exit 3.
    Failed(std::io::Error),
}

/// Writes `text` to standard output and flushes it.
///
/// # Errors
/// [`OutError::Closed`] for a closed pipe, else the I/O error.
pub fn out(text: fmt::Arguments<'_>) -> Result<(), OutError> {
    let mut stdout = std::io::stdout().lock();
    stdout.write_fmt(text).and_then(|()| stdout.flush()).map_err(|e| match e.kind() {
        std::io::ErrorKind::BrokenPipe => OutError::Closed,
        _ => OutError::Failed(e),
    })
}

/// `exit`, unless writing standard output failed (`result`): a closed pipe ends quietly
/// with `exit`, another failure is exit 3.
pub fn written(result: Result<(), OutError>, exit: crate::run::Exit) -> crate::run::Exit {
    match result {
        Ok(()) | Err(OutError::Closed) => exit,
        Err(OutError::Failed(e)) => {
            crate::err!("aocs: standard output: {e}");
            crate::run::Exit::Runtime
        }
    }
}

/// Writes a line to standard error, ignoring failure.
pub fn error(text: fmt::Arguments<'_>) {
    let _ = writeln!(std::io::stderr().lock(), "{text}");
}

/// `println!` onto [`out`], returning its result.
#[macro_export]
macro_rules! out {
    ($($arg:tt)*) => { $crate::console::out(format_args!("{}\n", format_args!($($arg)*))) };
}

/// `eprintln!` onto [`error`].
#[macro_export]
macro_rules! err {
    ($($arg:tt)*) => { $crate::console::error(format_args!($($arg)*)) };
}
