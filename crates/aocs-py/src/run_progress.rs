//! `aocs.run(progress=...)`: the run's time and mode ([`aocs::progress::Watch`], set by
//! the run at most every 200 ms) passed to a Python callable by the thread that waits for
//! the run, with the GIL, each time it changed.

use std::sync::Arc;

use aocs::progress::{Sample, Watch};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyBool;

/// A progress callable fed from a run's [`Watch`].
pub struct Reporter {
    watch: Arc<Watch>,
    callback: Py<PyAny>,
    /// Whether `callback` is the package's own bar, closed at the end.
    owned: bool,
    last: Option<Sample>,
}

impl Reporter {
    /// The reporter `progress` asks for: none for `None` or `False`, the package's bar
    /// (`aocs._progress.Bar`: tqdm, or a line on stderr) for `True`, else the callable.
    ///
    /// # Errors
    /// `TypeError` for anything else.
    pub fn new(progress: Option<&Bound<'_, PyAny>>) -> PyResult<Option<Self>> {
        let Some(p) = progress.filter(|p| !p.is_none()) else { return Ok(None) };
        let (callback, owned) = match p.cast::<PyBool>() {
            Ok(b) if !b.is_true() => return Ok(None),
            Ok(_) => (p.py().import("aocs._progress")?.getattr("Bar")?.call0()?, true),
            Err(_) if p.is_callable() => (p.clone(), false),
            Err(_) => {
                return Err(PyTypeError::new_err(
                    "progress is True, False, None or a callable(sim_time_s, duration_s, mode)",
                ));
            }
        };
        Ok(Some(Self { watch: Arc::default(), callback: callback.unbind(), owned, last: None }))
    }

    /// The watch the run keeps up to date.
    pub fn watch(&self) -> Arc<Watch> {
        Arc::clone(&self.watch)
    }

    /// Calls the callable with the latest sample, if it changed since the last call.
    ///
    /// # Errors
    /// The exception the callable raised.
    pub fn report(&mut self, py: Python<'_>) -> PyResult<()> {
        let latest = self.watch.latest();
        match latest.filter(|s| self.last != Some(*s)) {
            Some(s) => {
                self.last = latest;
                self.callback.call1(py, (s.time, s.duration, s.mode)).map(drop)
            }
            None => Ok(()),
        }
    }

    /// The final report, then closes the package's own bar.
    ///
    /// # Errors
    /// The exception the callable or the bar's `close` raised.
    pub fn finish(mut self, py: Python<'_>) -> PyResult<()> {
        let reported = self.report(py);
        if self.owned {
            self.callback.call_method0(py, "close")?;
        }
        reported
    }
}
