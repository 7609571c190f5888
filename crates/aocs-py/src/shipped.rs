//! The shipped scenarios and the command line from Python: `aocs.scenarios`,
//! `aocs.scenario_path` and `aocs.cli_main`, on the runner's own [`aocs::shipped`] and
//! [`aocs::cli`].

use std::ffi::OsString;
use std::path::{Path, PathBuf};

use aocs::shipped::{self, Embedded, Source};
use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::prelude::*;

/// The names of the shipped scenarios, sorted: what ``aocs run NAME``,
/// :func:`scenario_path` and :func:`run` accept (those built into the package, and the
/// ``configs/*.toml`` of the working directory when it has that directory).
#[pyfunction]
pub fn scenarios() -> Vec<String> {
    shipped::names()
}

/// The cache directory of this version's scenario copies: ``$XDG_CACHE_HOME/aocs/<version>``
/// (an absolute ``XDG_CACHE_HOME`` only, as the XDG base directory specification says),
/// else ``~/.cache/aocs/<version>``.
fn cache_dir() -> Option<PathBuf> {
    let base = std::env::var_os("XDG_CACHE_HOME")
        .map(PathBuf::from)
        .filter(|p| p.is_absolute())
        .or_else(|| std::env::var_os("HOME").map(|home| Path::new(&home).join(".cache")))?;
    Some(base.join("aocs").join(env!("CARGO_PKG_VERSION")))
}

/// The copy of `e` in the cache directory: kept if it holds `e`'s text, else written
/// (atomically, so a concurrent reader never sees part of it).
fn materialise(e: Embedded) -> std::io::Result<PathBuf> {
    let dir = cache_dir()
        .ok_or_else(|| std::io::Error::other("no cache directory: neither XDG_CACHE_HOME nor HOME is set"))?;
    let name = format!("{}.toml", e.name);
    let path = dir.join(&name);
    let current = || std::fs::read(&path).is_ok_and(|bytes| bytes == e.text.as_bytes());
    if current() {
        return Ok(path);
    }
    std::fs::create_dir_all(&dir)
        .map_err(|err| std::io::Error::new(err.kind(), format!("{}: {err}", dir.display())))?;
    match aocs::output::write_atomic(&dir, &name, e.text.as_bytes()) {
        Ok(()) => Ok(path),
        // Another process wrote it at the same moment.
        Err(_) if current() => Ok(path),
        Err(err) => Err(std::io::Error::new(err.kind(), format!("{}: {err}", path.display()))),
    }
}

/// A file of the shipped scenario ``name`` (``"leo_rw_slew"``), to read or pass to
/// :func:`run`: ``configs/<name>.toml`` when the working directory has it (the file
/// ``aocs run NAME`` runs there), else the copy built into the package, written once
/// into a cache directory of this version (``$XDG_CACHE_HOME/aocs/<version>/``, else
/// ``~/.cache/aocs/<version>/``; written atomically, and again if the file there differs
/// from the built-in text). Raises ``ValueError`` for an unknown name (the message lists
/// :func:`scenarios`) and ``OSError`` when the cache cannot be written.
#[pyfunction]
pub fn scenario_path(name: &str) -> PyResult<PathBuf> {
    match shipped::shipped(name) {
        Some(Source::File(path)) => {
            std::path::absolute(&path).map_err(|e| PyOSError::new_err(format!("{}: {e}", path.display())))
        }
        Some(Source::Embedded(e)) => materialise(e).map_err(|e| PyOSError::new_err(e.to_string())),
        None => Err(PyValueError::new_err(format!(
            "{name:?} is not a shipped scenario (shipped: {})",
            shipped::names().join(", ")
        ))),
    }
}

/// Runs the ``aocs`` command line on ``argv`` (the program name first, as
/// ``sys.argv``) and returns its exit code: the same parser and runner as the ``aocs``
/// binary, so the same options, ``--help`` and ``--version`` text (on stdout, exit 0),
/// usage errors (on stderr, exit 2) and run exit codes. Runs without the GIL; a run
/// installs the runner's handlers of SIGINT, SIGTERM and SIGHUP for the process.
#[pyfunction]
pub fn cli_main(py: Python<'_>, argv: Vec<OsString>) -> u8 {
    py.detach(move || aocs::cli::main_from(argv))
}
