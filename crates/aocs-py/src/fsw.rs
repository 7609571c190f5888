//! `aocs.Fsw`: the flight software (`aocs_fsw::fsw::Fsw`) stepped from Python.
//!
//! The configuration is the serde form of `FswConfig` (SI units, the Rust field names;
//! `Fsw.example_config()` returns a complete one to start from), checked by
//! `Fsw::try_new`; unknown keys are rejected.

use aocs::resolve::{Overrides, resolve};
use aocs_fsw::attitude::Quaternion;
use aocs_fsw::capacity::MAX_WHEELS;
use aocs_fsw::fsw::{Commands, Fsw as RustFsw, FswConfig, StepOutput as RustStepOutput, Telecommand, Telemetry};
use aocs_fsw::modes::Fault;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::convert::{np1, np3, quaternion};
use crate::errors::from_fsw;
use crate::laws::law_output;
use crate::run::{check_ci, scenario_of};
use crate::scenario::scenario_error;
use crate::sensor_frame::sensor_frame;
use crate::strict::{decode, encode};

/// The flight software: estimators, guidance, laws, actuator logic and the mode manager.
///
/// ``Fsw(config=None)`` builds it from a configuration dict (the serde form of the Rust
/// ``FswConfig``, SI units; see :meth:`example_config`), or from the example three-axis
/// spacecraft when ``config`` is ``None``. Invalid values and unknown keys raise
/// ``aocs.ConfigError``, values of the wrong type ``TypeError``.
#[pyclass(module = "aocs", name = "Fsw")]
pub struct Fsw {
    fsw: RustFsw,
}

/// What one :meth:`Fsw.step` returns: ``commands`` (actuator commands) and ``telemetry``
/// (what the cycle estimated and decided), both dicts.
#[pyclass(module = "aocs", name = "StepOutput", frozen)]
pub struct StepOutput {
    /// Actuator commands: ``wheel_torque`` [N m] per configured wheel (the wheel momentum
    /// rate), ``thruster_on_time`` [s] per thruster slot, ``dipole`` [A m^2] body axes,
    /// ``engine_on``, ``thruster_branch`` (``"primary"`` or ``"redundant"``: the
    /// branch whose latch valve is open).
    #[pyo3(get)]
    commands: Py<PyDict>,
    /// Telemetry: ``time`` [s], ``mode`` (snake_case), ``time_in_mode`` [s], ``profile``
    /// (the mode's ``law``, ``source``, ``actuation``, ``thrusters``), ``sub_state``, the estimate
    /// (``attitude`` scalar-last inertial -> body, ``rate`` [rad/s], ``gyro_bias``
    /// [rad/s], ``attitude_sigma`` [rad], ``gyro_bias_sigma`` [rad/s]), ``target``,
    /// ``error_quaternion``, ``attitude_error`` [rad], ``error_angle`` [rad], ``law`` (the
    /// law's terms), ``torque_command`` [N m], ``wheels_saturated``, ``wheel_momentum``
    /// [N m s], ``faults`` (names) and ``events`` (dicts).
    #[pyo3(get)]
    telemetry: Py<PyDict>,
}

#[pymethods]
impl StepOutput {
    fn __repr__(&self, py: Python<'_>) -> String {
        let mode = self.telemetry.bind(py).get_item("mode").ok().flatten().map_or_else(String::new, |m| m.to_string());
        format!("StepOutput(mode={mode}, commands=..., telemetry=...)")
    }
}

fn telecommand(item: &Bound<'_, PyAny>) -> PyResult<Telecommand> {
    let d = item.cast::<PyDict>().map_err(|_| {
        PyTypeError::new_err(
            "a telecommand is a dict with one key: go_to_mode, point_at, set_wheel_health, select_thruster_branch or \
             load_parameters",
        )
    })?;
    if d.len() != 1 {
        return Err(PyValueError::new_err("a telecommand dict has exactly one key"));
    }
    // `point_at` takes the quaternion itself rather than serde's `{"q": [...]}`.
    if let Some(q) = d.get_item("point_at")? {
        return Ok(Telecommand::PointAt(quaternion(&q, "point_at")?));
    }
    decode(item, "telecommand")
}

fn fault_names(flags: aocs_fsw::modes::FaultFlags) -> Vec<&'static str> {
    Fault::ALL.iter().filter(|f| flags.contains(**f)).map(|f| f.name()).collect()
}

fn commands_dict<'py>(py: Python<'py>, c: &Commands, wheels: usize) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("wheel_torque", np1(py, c.wheel_torque.get(..wheels).unwrap_or(&[])))?;
    d.set_item("thruster_on_time", np1(py, &c.thruster_on_time))?;
    d.set_item("dipole", np3(py, &c.dipole))?;
    d.set_item("engine_on", c.engine_on)?;
    d.set_item("thruster_branch", c.thruster_branch.name())?;
    Ok(d)
}

fn q<'py>(py: Python<'py>, q: &Quaternion) -> Bound<'py, numpy::PyArray1<f64>> {
    np1(py, &q.q)
}

fn telemetry_dict<'py>(py: Python<'py>, t: &Telemetry, wheels: usize) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("time", t.time)?;
    d.set_item("mode", t.mode.name())?;
    d.set_item("time_in_mode", t.time_in_mode)?;
    d.set_item("profile", encode(py, &t.profile)?)?;
    d.set_item("sub_state", t.sub_state.name())?;
    d.set_item("estimator_initialised", t.estimator_initialised)?;
    d.set_item("attitude", q(py, &t.attitude))?;
    d.set_item("rate", np3(py, &t.rate))?;
    d.set_item("gyro_bias", np3(py, &t.gyro_bias))?;
    d.set_item("attitude_sigma", np3(py, &t.attitude_sigma))?;
    d.set_item("gyro_bias_sigma", np3(py, &t.gyro_bias_sigma))?;
    let u = PyDict::new(py);
    u.set_item("star_tracker", t.updates.star_tracker)?;
    u.set_item("sun", t.updates.sun)?;
    u.set_item("earth", t.updates.earth)?;
    u.set_item("magnetometer", t.updates.magnetometer)?;
    u.set_item("gated", t.updates.gated)?;
    d.set_item("updates", u)?;
    d.set_item("target", q(py, &t.target))?;
    d.set_item("error_quaternion", q(py, &t.error_quaternion))?;
    d.set_item("attitude_error", np3(py, &t.attitude_error))?;
    d.set_item("error_angle", t.error_angle)?;
    d.set_item("law", law_output(py, &t.law)?)?;
    d.set_item("torque_command", np3(py, &t.torque_command))?;
    d.set_item("wheels_saturated", t.wheels_saturated)?;
    d.set_item("wheel_momentum", np1(py, t.wheel_momentum.get(..wheels).unwrap_or(&[])))?;
    d.set_item("faults", fault_names(t.faults))?;
    let events: PyResult<Vec<_>> = t.events.iter().map(|e| encode(py, e)).collect();
    d.set_item("events", PyList::new(py, events?)?)?;
    d.set_item("events_dropped", t.events.dropped)?;
    Ok(d)
}

impl Fsw {
    fn wheels(&self) -> usize {
        self.fsw.config().wheels.map_or(0, |w| w.set.count.min(MAX_WHEELS))
    }

    fn output(&self, py: Python<'_>, out: &RustStepOutput) -> PyResult<StepOutput> {
        let wheels = self.wheels();
        Ok(StepOutput {
            commands: commands_dict(py, &out.commands, wheels)?.unbind(),
            telemetry: telemetry_dict(py, &out.telemetry, wheels)?.unbind(),
        })
    }
}

#[pymethods]
impl Fsw {
    #[new]
    #[pyo3(signature = (config = None))]
    fn new(py: Python<'_>, config: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let config = match config {
            None => FswConfig::example_three_axis(),
            Some(c) => decode::<FswConfig>(c, "config")?,
        };
        Ok(Self { fsw: RustFsw::try_new(config).map_err(|e| from_fsw(py, e))? })
    }

    /// The flight software of a scenario, built as ``aocs run`` builds it (the runner's
    /// ``aocs::resolve::resolve``): ``scenario`` is an :class:`aocs.Scenario`, a path, the
    /// name of a shipped scenario or TOML text; ``ci`` selects its ``[ci]`` variant. Raises
    /// ``aocs.ScenarioError`` for a scenario the runner rejects.
    #[staticmethod]
    #[pyo3(signature = (scenario, ci = false))]
    fn from_scenario(py: Python<'_>, scenario: &Bound<'_, PyAny>, ci: bool) -> PyResult<Self> {
        let s = scenario_of(py, scenario)?;
        check_ci(py, s.get(), ci)?;
        let overrides = Overrides { ci, ..Overrides::default() };
        let resolved = resolve(&s.get().inner, &overrides).map_err(|e| scenario_error(py, &e))?;
        Ok(Self { fsw: resolved.fsw })
    }

    /// The example configuration (a small three-axis LEO spacecraft with four pyramid
    /// wheels, torquers and a star tracker, 10 Hz) as a dict to edit and pass to ``Fsw``.
    #[staticmethod]
    fn example_config(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
        encode(py, &FswConfig::example_three_axis())
    }

    /// One FSW cycle. ``sensors`` is a dict (or an object with the same attributes) of
    /// ``time`` [s] and the readings (``gyro``, ``star_tracker``, ``sun``, ``coarse_sun``,
    /// ``earth``, ``magnetometer``, ``wheel_speed``, ``navigation``; absent or ``None`` =
    /// no valid reading). ``telecommands`` is a sequence of one-key dicts such as
    /// ``{"go_to_mode": "slew"}``, ``{"point_at": [q1, q2, q3, q4]}``,
    /// ``{"set_wheel_health": {"wheel": 0, "healthy": False}}``,
    /// ``{"select_thruster_branch": "redundant"}``.
    #[pyo3(signature = (sensors, telecommands = None))]
    fn step(&mut self, sensors: &Bound<'_, PyAny>, telecommands: Option<&Bound<'_, PyAny>>) -> PyResult<StepOutput> {
        let py = sensors.py();
        let frame = sensor_frame(sensors)?;
        let tcs: Vec<Telecommand> = match telecommands {
            None => Vec::new(),
            Some(seq) => seq
                .try_iter()
                .map_err(|_| PyTypeError::new_err("telecommands must be a sequence of dicts"))?
                .map(|item| telecommand(&item?))
                .collect::<PyResult<_>>()?,
        };
        let out = self.fsw.step(&frame, &tcs);
        self.output(py, &out)
    }

    /// The mode in charge (snake_case name, e.g. ``"fine_pointing"``).
    #[getter]
    fn mode(&self) -> &'static str {
        self.fsw.mode().name()
    }

    /// FSW cycle period [s].
    #[getter]
    fn period(&self) -> f64 {
        self.fsw.config().period
    }

    /// The configuration it was built from, as a dict.
    #[getter]
    fn config<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        encode(py, self.fsw.config())
    }

    fn __repr__(&self) -> String {
        format!("Fsw(mode={:?}, period={})", self.fsw.mode().name(), self.fsw.config().period)
    }
}
