//! `aocs.run` and `aocs.read_mcap`: a scenario run closed loop by the runner the CLI uses
//! (`aocs::resolve` then `aocs::run::execute` on the harness), without the GIL, and its
//! arrays read back from the MCAP log it wrote.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use aocs::interrupt::Interrupt;
use aocs::output::{MCAP_FILE, SUMMARY_FILE};
use aocs::progress::Watch;
use aocs::resolve::{Overrides, resolve};
use aocs::run::{DEFAULT_MAX_OUTPUT, Exit, RunOptions, check_room, execute};
use aocs::scenario::ScenarioError as RustError;
use numpy::PyArray2;
use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::convert::np1;
use crate::convert::{count_or_none, real_or_none};
use crate::mcap_read::{self, Column, Columns, RunData};
use crate::run_progress::Reporter;
use crate::scenario::{Scenario, load_scenario, scenario_error};

/// The time histories and summary of a run. Arrays are numpy ``float64``; SI unless the
/// name carries a unit. Each array has one row per message of the channel it comes from
/// (channel groups can be logged at different rates, ``[sim.log]``); ``channels`` holds
/// every channel whole.
#[pyclass(module = "aocs", name = "Run", frozen)]
pub struct Run {
    /// Log times of ``/truth/attitude`` [s] (N).
    #[pyo3(get)]
    t: Py<PyAny>,
    /// True attitude, inertial -> body, scalar last (N x 4, ``/truth/attitude``).
    #[pyo3(get)]
    quaternion: Py<PyAny>,
    /// True inertial body rate, body axes [rad/s] (N x 3, ``/truth/attitude``).
    #[pyo3(get)]
    body_rate: Py<PyAny>,
    /// True attitude error roll, pitch, yaw against the FSW's target [deg] (N x 3,
    /// ``/truth/attitude_error``).
    #[pyo3(get)]
    attitude_error_deg: Py<PyAny>,
    /// Wheel speeds [rpm] (rows x wheels, ``/wheels``).
    #[pyo3(get)]
    wheel_speed_rpm: Py<PyAny>,
    /// Valve-open time of each thruster summed over every step of each log interval [s]
    /// (rows x thrusters, ``/actuators/applied``): over a run it adds up to the
    /// summary's ``thruster_on_time_s``.
    #[pyo3(get)]
    thruster_on_time: Py<PyAny>,
    /// Flight-software mode per sample (snake_case names, ``/fsw/mode``).
    #[pyo3(get)]
    mode: Py<PyAny>,
    /// Events (mode transitions, faults, telecommands) as dicts with ``time_s``.
    #[pyo3(get)]
    events: Py<PyAny>,
    /// Every channel by topic (``"/fsw/law"``): a dict of its fields (nested ones joined
    /// with ``.``) as numpy arrays (N, or N x k for a vector or a list per actuator;
    /// ``bool`` arrays for flags, lists for texts) and its log times under ``t``.
    #[pyo3(get)]
    channels: Py<PyAny>,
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

fn column<'py>(py: Python<'py>, c: &Column) -> PyResult<Bound<'py, PyAny>> {
    match c {
        Column::Numbers(v) => Ok(np1(py, v).into_any()),
        Column::Rows(r) => rows(py, r),
        Column::Flags(v) => Ok(numpy::PyArray1::from_slice(py, v).into_any()),
        Column::FlagRows(r) => {
            numpy::PyArray2::from_vec2(py, r).map(Bound::into_any).map_err(|e| PyValueError::new_err(e.to_string()))
        }
        Column::Texts(v) => Ok(PyList::new(py, v)?.into_any()),
    }
}

fn channel_dict<'py>(
    py: Python<'py>,
    channels: &std::collections::BTreeMap<String, Columns>,
) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    for (topic, columns) in channels {
        let d = PyDict::new(py);
        for (name, c) in columns {
            d.set_item(name, column(py, c)?)?;
        }
        out.set_item(topic, d)?;
    }
    Ok(out)
}

fn to_python(py: Python<'_>, d: &RunData, summary: Option<&str>, exit_code: Option<i32>) -> PyResult<Run> {
    let events: PyResult<Vec<Bound<'_, PyAny>>> =
        d.events.iter().map(|e| json_loads(py, &serde_json::Value::Object(e.clone()).to_string())).collect();
    Ok(Run {
        t: np1(py, &d.t).into_any().unbind(),
        quaternion: rows(py, &d.quaternion)?.unbind(),
        body_rate: rows(py, &d.body_rate)?.unbind(),
        attitude_error_deg: rows(py, &d.attitude_error_deg)?.unbind(),
        wheel_speed_rpm: rows(py, &d.wheel_speed_rpm)?.unbind(),
        thruster_on_time: rows(py, &d.thruster_on_time)?.unbind(),
        mode: PyList::new(py, &d.mode)?.into_any().unbind(),
        events: PyList::new(py, events?)?.into_any().unbind(),
        channels: channel_dict(py, &d.channels)?.into_any().unbind(),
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
fn run_in_scratch(
    scenario: &Scenario,
    overrides: Overrides,
    mcap: Option<&Path>,
    watch: Option<Arc<Watch>>,
    interrupt: &Interrupt,
) -> Result<Outcome, Failure> {
    let resolved = resolve(&scenario.inner, &overrides).map_err(Failure::Scenario)?;
    let dir = scratch_dir().map_err(|e| Failure::Io(format!("cannot create a scratch directory: {e}")))?;
    check_room(&resolved.rates, &dir, DEFAULT_MAX_OUTPUT)
        .map_err(|e| Failure::Runtime(format!("{}: {e}", scenario.inner.file)))?;
    let options = RunOptions { force: true, quiet: true, watch, ..RunOptions::default() };
    let exit = execute(resolved, &options, &dir, interrupt);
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

/// Runs `work` on a thread of its own without the GIL, checking for Python signals and
/// giving `reporter` the run's progress every 50 ms: on Ctrl-C (`KeyboardInterrupt`, or
/// any exception a signal handler or the progress callable raises) the run is asked to
/// stop, finishes its files as the CLI does on SIGINT, and the exception is raised.
///
/// # Errors
/// The exception the signal handler or the progress callable raised.
fn run_interruptibly<T: Send>(
    py: Python<'_>,
    mut reporter: Option<&mut Reporter>,
    work: impl FnOnce(&Interrupt) -> T + Send,
) -> PyResult<T> {
    let interrupt = Interrupt::default();
    std::thread::scope(|scope| {
        let (tx, rx) = std::sync::mpsc::channel();
        let flag = &interrupt;
        scope.spawn(move || {
            // The receiver outlives the thread (the scope joins it), so this cannot fail.
            let _ = tx.send(work(flag));
        });
        let mut rx = rx;
        loop {
            // The receiver is not Sync: it moves into the GIL-free closure and back.
            let (received, back) = py.detach(move || (rx.recv_timeout(std::time::Duration::from_millis(50)), rx));
            rx = back;
            match received {
                Ok(result) => return Ok(result),
                Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => {
                    return Err(PyRuntimeError::new_err("the run's thread ended without a result"));
                }
                Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {
                    let reported = reporter.as_deref_mut().map_or(Ok(()), |r| r.report(py));
                    if let Err(e) = py.check_signals().and(reported) {
                        interrupt.raise();
                        let _ = py.detach(move || rx.recv());
                        return Err(e);
                    }
                }
            }
        }
    })
}

/// `scenario` as an `aocs.Scenario`: itself, or loaded from a path, a shipped name or
/// TOML text.
///
/// # Errors
/// `aocs.ScenarioError` from [`load_scenario`].
pub fn scenario_of(py: Python<'_>, scenario: &Bound<'_, PyAny>) -> PyResult<Py<Scenario>> {
    match scenario.cast::<Scenario>() {
        Ok(s) => Ok(s.clone().unbind()),
        Err(_) => Py::new(py, load_scenario(py, scenario)?),
    }
}

/// `aocs.ScenarioError` when `ci` asks for the `[ci]` variant of a scenario without one.
///
/// # Errors
/// That error.
pub fn check_ci(py: Python<'_>, scenario: &Scenario, ci: bool) -> PyResult<()> {
    if ci && scenario.inner.edge.ci.is_none() {
        return Err(scenario_error(
            py,
            &RustError::file(&scenario.inner.file, "--ci needs a [ci] table in the scenario"),
        ));
    }
    Ok(())
}

/// Runs a scenario closed loop, as ``aocs run`` does, without holding the GIL.
///
/// ``scenario`` is an :class:`aocs.Scenario`, a path, the name of a shipped scenario
/// (``"leo_rw_slew"``, :func:`aocs.scenarios`) or TOML text; ``overrides`` maps
/// dotted keys to values (:meth:`Scenario.with_overrides`); ``seed``, ``ci`` and
/// ``duration`` \[s\] are the CLI's ``--seed``, ``--ci`` and ``--duration``; ``mcap`` is a
/// path to keep the MCAP log at; ``progress=True`` shows a progress bar (tqdm if
/// installed, else a line on stderr), ``progress=callable`` calls
/// ``callable(sim_time_s, duration_s, mode)`` up to five times a second and once at the
/// end (an exception it raises stops the run and is raised). Returns a :class:`Run`.
/// Raises ``aocs.ScenarioError`` for a scenario the runner rejects, ``ValueError`` for a
/// bad ``duration``, ``OSError`` for a file that cannot be written, ``RuntimeError`` when
/// the simulation fails.
// One parameter per keyword argument of the Python function.
#[allow(clippy::too_many_arguments)]
#[pyfunction]
#[pyo3(signature = (scenario, overrides = None, *, seed = None, ci = false, duration = None, mcap = None, progress = None))]
pub fn run(
    py: Python<'_>,
    scenario: &Bound<'_, PyAny>,
    overrides: Option<&Bound<'_, PyDict>>,
    #[pyo3(from_py_with = count_or_none)] seed: Option<u64>,
    ci: bool,
    #[pyo3(from_py_with = real_or_none)] duration: Option<f64>,
    mcap: Option<PathBuf>,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<Run> {
    let mut s = scenario_of(py, scenario)?;
    if let Some(o) = overrides {
        s = Py::new(py, s.get().overridden(o)?)?;
    }
    let sc = s.get();
    check_ci(py, sc, ci)?;
    if let Some(d) = duration.filter(|d| !(d.is_finite() && *d > 0.0)) {
        return Err(PyValueError::new_err(format!("duration must be finite and > 0 s, got {d}")));
    }
    let overrides = Overrides { ci, duration, seed };
    let mut reporter = Reporter::new(progress)?;
    let watch = reporter.as_ref().map(Reporter::watch);
    let outcome = run_interruptibly(py, reporter.as_mut(), |interrupt| {
        run_in_scratch(sc, overrides, mcap.as_deref(), watch, interrupt)
    })?;
    if let Some(r) = reporter {
        r.finish(py)?;
    }
    match outcome {
        Ok(o) if o.exit == Exit::Runtime => {
            Err(PyRuntimeError::new_err(format!("{}: the run failed (see the summary's exit_reason)", sc.inner.file)))
        }
        Ok(o) => to_python(py, &o.data, Some(&o.summary), Some(i32::from(o.exit.code()))),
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
