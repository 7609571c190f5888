//! `aocs.run` and `aocs.read_mcap`: a scenario run closed loop by the runner the CLI uses
//! (`aocs::run::execute` on `aocs::closed_loop::ClosedLoop`), without the GIL, and its
//! arrays read back from the MCAP log it wrote.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use aocs::closed_loop::ClosedLoop;
use aocs::interrupt::Interrupt;
use aocs::run::{Exit, MCAP_FILE, RunOptions, SUMMARY_FILE, execute};
use aocs::scenario::ScenarioError as RustError;
use aocs::scenario::si::Overrides;
use numpy::PyArray2;
use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::convert::{np1, np2};
use crate::mcap_read::{self, RunData};
use crate::scenario::{Scenario, load_scenario, scenario_error};

/// The time histories and summary of a run, one row per log sample. Arrays are numpy
/// ``float64``; SI unless the name carries a unit.
#[pyclass(module = "aocs", name = "Run", frozen)]
pub struct Run {
    /// Log times [s] (N).
    #[pyo3(get)]
    t: Py<PyAny>,
    /// True attitude, inertial -> body, scalar last (N x 4).
    #[pyo3(get)]
    quaternion: Py<PyAny>,
    /// True inertial body rate, body axes [rad/s] (N x 3).
    #[pyo3(get)]
    body_rate: Py<PyAny>,
    /// True attitude error roll, pitch, yaw against the FSW's target [deg] (N x 3).
    #[pyo3(get)]
    attitude_error_deg: Py<PyAny>,
    /// Wheel speeds [rpm] (N x wheels).
    #[pyo3(get)]
    wheel_speed_rpm: Py<PyAny>,
    /// Commanded thruster on-time of the current FSW cycle [s] (N x thrusters).
    #[pyo3(get)]
    thruster_on_time: Py<PyAny>,
    /// Flight-software mode per sample (snake_case names, N).
    #[pyo3(get)]
    mode: Py<PyAny>,
    /// Events (mode transitions, faults, telecommands) as dicts with ``time_s``.
    #[pyo3(get)]
    events: Py<PyAny>,
    /// The summary, the same dict as the CLI's ``summary.json`` (``None`` from a file
    /// without a ``summary.json`` beside it).
    #[pyo3(get)]
    summary: Py<PyAny>,
    /// The CLI's exit code for this run (0 passed, 1 a criterion failed); ``None`` for a
    /// file read back.
    #[pyo3(get)]
    exit_code: Option<i32>,
}

#[pymethods]
impl Run {
    fn __repr__(&self, py: Python<'_>) -> String {
        let n = self.mode.bind(py).len().unwrap_or(0);
        match self.exit_code {
            Some(code) => format!("Run(samples={n}, exit_code={code})"),
            None => format!("Run(samples={n})"),
        }
    }
}

fn rows<'py>(py: Python<'py>, rows: &[Vec<f64>]) -> PyResult<Bound<'py, PyAny>> {
    match rows.first().map_or(0, Vec::len) {
        0 => Ok(PyArray2::<f64>::zeros(py, [rows.len(), 0], false).into_any()),
        _ => PyArray2::from_vec2(py, rows).map(Bound::into_any).map_err(|e| PyValueError::new_err(e.to_string())),
    }
}

fn json_loads<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (text,))
}

fn to_python(py: Python<'_>, d: &RunData, summary: Option<&str>, exit_code: Option<i32>) -> PyResult<Run> {
    let events: PyResult<Vec<Bound<'_, PyAny>>> =
        d.events.iter().map(|e| json_loads(py, &serde_json::Value::Object(e.clone()).to_string())).collect();
    Ok(Run {
        t: np1(py, &d.t).into_any().unbind(),
        quaternion: np2(py, &d.quaternion).into_any().unbind(),
        body_rate: np2(py, &d.body_rate).into_any().unbind(),
        attitude_error_deg: np2(py, &d.attitude_error_deg).into_any().unbind(),
        wheel_speed_rpm: rows(py, &d.wheel_speed_rpm)?.unbind(),
        thruster_on_time: rows(py, &d.thruster_on_time)?.unbind(),
        mode: PyList::new(py, &d.mode)?.into_any().unbind(),
        events: PyList::new(py, events?)?.into_any().unbind(),
        summary: summary.map_or_else(|| Ok(py.None().into_bound(py)), |s| json_loads(py, s))?.unbind(),
        exit_code,
    })
}

/// A fresh, empty directory for one run's files.
fn scratch_dir() -> std::io::Result<PathBuf> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let nanos = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos());
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("aocs-py-{}-{n}-{nanos}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    Ok(dir)
}

/// Why a run produced no result.
enum Failure {
    Scenario(RustError),
    Io(String),
    Runtime(String),
}

struct Outcome {
    exit: Exit,
    data: RunData,
    summary: String,
}

fn read_outputs(dir: &Path) -> Result<(RunData, String), Failure> {
    let bytes = std::fs::read(dir.join(MCAP_FILE)).map_err(|e| Failure::Io(format!("{MCAP_FILE}: {e}")))?;
    let data = mcap_read::read(&bytes).map_err(Failure::Runtime)?;
    let summary =
        std::fs::read_to_string(dir.join(SUMMARY_FILE)).map_err(|e| Failure::Io(format!("{SUMMARY_FILE}: {e}")))?;
    Ok((data, summary))
}

/// The whole run, GIL-free: build, execute into a scratch directory, read back, tidy up.
fn run_in_scratch(scenario: &Scenario, overrides: Overrides, mcap: Option<&Path>) -> Result<Outcome, Failure> {
    let s = &scenario.inner;
    let mut sim = ClosedLoop::try_new(s, &overrides).map_err(|e| Failure::Scenario(RustError::file(&s.file, e)))?;
    let dir = scratch_dir().map_err(|e| Failure::Io(format!("cannot create a scratch directory: {e}")))?;
    let options = RunOptions { overrides, force: true, quiet: true, ..RunOptions::default() };
    let exit = execute(s, &options, &dir, &mut sim, &Interrupt::default());
    let result = read_outputs(&dir).and_then(|(data, summary)| {
        if let Some(target) = mcap {
            std::fs::copy(dir.join(MCAP_FILE), target)
                .map_err(|e| Failure::Io(format!("{}: {e}", target.display())))?;
        }
        Ok(Outcome { exit, data, summary })
    });
    // The scratch files are ours; failing to remove them loses nothing.
    let _ = std::fs::remove_dir_all(&dir);
    result
}

/// `scenario` as an `aocs.Scenario`: itself, or loaded from a path or TOML text.
///
/// # Errors
/// `aocs.ScenarioError` from [`load_scenario`].
pub fn scenario_of(py: Python<'_>, scenario: &Bound<'_, PyAny>) -> PyResult<Py<Scenario>> {
    match scenario.cast::<Scenario>() {
        Ok(s) => Ok(s.clone().unbind()),
        Err(_) => Py::new(py, load_scenario(py, scenario)?),
    }
}

/// Runs a scenario closed loop, as ``aocs run`` does, without holding the GIL.
///
/// ``scenario`` is an :class:`aocs.Scenario`, a path or TOML text; ``overrides`` maps
/// dotted keys to values (:meth:`Scenario.with_overrides`); ``seed``, ``ci`` and
/// ``duration`` [s] are the CLI's ``--seed``, ``--ci`` and ``--duration``; ``mcap`` is a
/// path to keep the MCAP log at. Returns a :class:`Run`. Raises ``aocs.ScenarioError`` for
/// a scenario the runner rejects, ``ValueError`` for a bad ``duration``, ``OSError`` for
/// a file that cannot be written, ``RuntimeError`` when the simulation fails.
#[pyfunction]
#[pyo3(signature = (scenario, overrides = None, *, seed = None, ci = false, duration = None, mcap = None))]
pub fn run(
    py: Python<'_>,
    scenario: &Bound<'_, PyAny>,
    overrides: Option<&Bound<'_, PyDict>>,
    seed: Option<u64>,
    ci: bool,
    duration: Option<f64>,
    mcap: Option<PathBuf>,
) -> PyResult<Run> {
    let mut s = scenario_of(py, scenario)?;
    if let Some(o) = overrides {
        s = Py::new(py, s.get().overridden(o)?)?;
    }
    let sc = s.get();
    if ci && sc.inner.edge.ci.is_none() {
        return Err(scenario_error(py, &RustError::file(&sc.inner.file, "--ci needs a [ci] table in the scenario")));
    }
    if let Some(d) = duration.filter(|d| !(d.is_finite() && *d > 0.0)) {
        return Err(PyValueError::new_err(format!("duration must be finite and > 0 s, got {d}")));
    }
    let overrides = Overrides { ci, duration, seed };
    let outcome = py.detach(|| run_in_scratch(sc, overrides, mcap.as_deref()));
    match outcome {
        Ok(o) if o.exit == Exit::Runtime => {
            Err(PyRuntimeError::new_err(format!("{}: the run failed (see the summary's exit_reason)", sc.inner.file)))
        }
        Ok(o) => to_python(py, &o.data, Some(&o.summary), Some(o.exit as i32)),
        Err(Failure::Scenario(e)) => Err(scenario_error(py, &e)),
        Err(Failure::Io(e)) => Err(PyOSError::new_err(e)),
        Err(Failure::Runtime(e)) => Err(PyRuntimeError::new_err(e)),
    }
}

/// The arrays of a run from an MCAP file written by ``aocs run`` or :func:`run`, with
/// the ``summary.json`` beside it when there is one. Raises ``OSError`` for a file that
/// cannot be read and ``ValueError`` for one that is not a complete run log.
#[pyfunction]
pub fn read_mcap(py: Python<'_>, path: PathBuf) -> PyResult<Run> {
    let (data, summary) = py.detach(|| -> PyResult<(RunData, Option<String>)> {
        let bytes = std::fs::read(&path).map_err(|e| PyOSError::new_err(format!("{}: {e}", path.display())))?;
        let data = mcap_read::read(&bytes).map_err(|e| PyValueError::new_err(format!("{}: {e}", path.display())))?;
        let summary = path.parent().and_then(|d| std::fs::read_to_string(d.join(SUMMARY_FILE)).ok());
        Ok((data, summary))
    })?;
    to_python(py, &data, summary.as_deref(), None)
}
