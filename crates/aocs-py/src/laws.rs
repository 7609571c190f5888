//! The attitude error laws of Sidi §7.2 and the PID controller as Python classes.
//!
//! Each error law is built from keyword arguments with the validation of the Rust
//! `ErrorLawConfig` (a bad gain raises `aocs.ConfigError` naming the argument) and
//! stepped with quaternions (scalar last, reference -> body, Sidi Eq. A.4.15).

use aocs_fsw::attitude::{EulerAngles, EulerSequence, Quaternion};
use aocs_fsw::laws::{
    DcmLaw, ErrorLawConfig, EulerAngleLaw, EulerAngleLawConfig, EulerAxisLaw, FeedForward, LawOutput, LawStatus,
    PdGains, Pid as RustPid, PidConfig, PidStatus, QuaternionLaw, RateInput,
};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{np3, quaternion, scalar_or_vec3, vec3, vec3_or_zero};
use crate::convert::{real_number, real_or_none};
use crate::errors::{config_error, from_fsw, from_fsw_renamed};

/// The Python names of the Rust `ErrorLawConfig` parameters.
const LAW_NAMES: [(&str, &str); 2] = [("gains.k", "k"), ("gains.kd", "kd")];

fn feed_forward(py: Python<'_>, name: &str) -> PyResult<FeedForward> {
    match name {
        "none" => Ok(FeedForward::None),
        "rate" => Ok(FeedForward::Rate),
        "rate_and_acceleration" => Ok(FeedForward::RateAndAcceleration),
        _ => Err(config_error(py, "feed_forward", "must be \"none\", \"rate\" or \"rate_and_acceleration\"")),
    }
}

/// The shared law configuration from the constructor's keyword arguments.
fn law_config(
    k: &Bound<'_, PyAny>,
    kd: &Bound<'_, PyAny>,
    inertia: &Bound<'_, PyAny>,
    torque_limit: Option<&Bound<'_, PyAny>>,
    feed_forward_name: &str,
) -> PyResult<ErrorLawConfig> {
    let py = k.py();
    let config = ErrorLawConfig {
        gains: PdGains { k: scalar_or_vec3(k, "k")?, kd: scalar_or_vec3(kd, "kd")? },
        inertia: scalar_or_vec3(inertia, "inertia")?,
        feed_forward: feed_forward(py, feed_forward_name)?,
        torque_limit: torque_limit.map(|t| scalar_or_vec3(t, "torque_limit")).transpose()?,
    };
    config.validate().map_err(|e| from_fsw_renamed(py, e, &LAW_NAMES))?;
    Ok(config)
}

fn rate_input(
    body_rate: &Bound<'_, PyAny>,
    reference_rate: Option<&Bound<'_, PyAny>>,
    command_rate: Option<&Bound<'_, PyAny>>,
    command_acceleration: Option<&Bound<'_, PyAny>>,
) -> PyResult<RateInput> {
    Ok(RateInput {
        body_rate: vec3(body_rate, "body_rate")?,
        reference_rate: vec3_or_zero(reference_rate, "reference_rate")?,
        command_rate: vec3_or_zero(command_rate, "command_rate")?,
        command_acceleration: vec3_or_zero(command_acceleration, "command_acceleration")?,
    })
}

fn law_status(s: LawStatus) -> &'static str {
    match s {
        LawStatus::Nominal => "nominal",
        LawStatus::Saturated => "saturated",
        LawStatus::HeldNonFinite => "held_non_finite",
    }
}

/// Every term of a law step as a dict of numpy arrays (body axes, SI).
pub fn law_output<'py>(py: Python<'py>, o: &LawOutput) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (key, v) in [
        ("error", &o.error),
        ("relative_rate", &o.relative_rate),
        ("proportional", &o.proportional),
        ("derivative", &o.derivative),
        ("rate_feed_forward", &o.rate_feed_forward),
        ("acceleration_feed_forward", &o.acceleration_feed_forward),
        ("integral", &o.integral),
        ("unsaturated", &o.unsaturated),
        ("torque", &o.torque),
    ] {
        d.set_item(key, np3(py, v))?;
    }
    d.set_item("error_angle", o.error_angle)?;
    d.set_item("scale", o.scale)?;
    d.set_item("status", law_status(o.status))?;
    Ok(d)
}

/// Getters shared by the error-law classes.
fn gains_of(config: &ErrorLawConfig) -> (aocs_fsw::Vector3, aocs_fsw::Vector3) {
    (config.gains.k, config.gains.kd)
}

macro_rules! quaternion_driven_law {
    ($(#[$doc:meta])* $py_name:ident, $name:literal, $rust:ty, |$law:ident, $s:ident, $t:ident, $r:ident| $step:expr) => {
        $(#[$doc])*
        #[pyclass(module = "aocs", name = $name)]
                pub struct $py_name {
            law: $rust,
        }

        #[pymethods]
        impl $py_name {
            /// Builds the law. ``k`` [N m/rad] > 0, ``kd`` [N m s/rad] >= 0 and ``inertia``
            /// [kg m^2] > 0 are numbers or per-axis 3-vectors (design them with
            /// :func:`aocs.pd_gains`); ``torque_limit`` [N m] per axis or ``None``;
            /// ``feed_forward`` is ``"none"``, ``"rate"`` or ``"rate_and_acceleration"``
            /// (Sidi §7.3.2). Raises ``aocs.ConfigError`` naming the bad argument.
            #[new]
            #[pyo3(signature = (*, k, kd, inertia, torque_limit = None, feed_forward = "none"))]
            fn new(
                k: &Bound<'_, PyAny>,
                kd: &Bound<'_, PyAny>,
                inertia: &Bound<'_, PyAny>,
                torque_limit: Option<&Bound<'_, PyAny>>,
                feed_forward: &str,
            ) -> PyResult<Self> {
                let py = k.py();
                let config = law_config(k, kd, inertia, torque_limit, feed_forward)?;
                Ok(Self { law: <$rust>::try_new(config).map_err(|e| from_fsw_renamed(py, e, &LAW_NAMES))? })
            }

            /// One step from the spacecraft attitude and the target attitude (scalar-last
            /// quaternions from the same reference frame), the measured inertial body
            /// rate [rad/s], and optionally the reference-frame rate (reference axes), the
            /// commanded rate (target axes) [rad/s] and acceleration [rad/s^2]. Returns the
            /// law's terms as a dict; ``"torque"`` [N m] is the command. Non-finite inputs
            /// hold the last output (``status == "held_non_finite"``).
            #[pyo3(signature = (attitude, target, body_rate, reference_rate = None, command_rate = None, command_acceleration = None))]
            fn step<'py>(
                &mut self,
                attitude: &Bound<'py, PyAny>,
                target: &Bound<'py, PyAny>,
                body_rate: &Bound<'py, PyAny>,
                reference_rate: Option<&Bound<'py, PyAny>>,
                command_rate: Option<&Bound<'py, PyAny>>,
                command_acceleration: Option<&Bound<'py, PyAny>>,
            ) -> PyResult<Bound<'py, PyDict>> {
                let $s = quaternion(attitude, "attitude")?;
                let $t = quaternion(target, "target")?;
                let $r = rate_input(body_rate, reference_rate, command_rate, command_acceleration)?;
                let $law = &mut self.law;
                let out: LawOutput = $step;
                law_output(attitude.py(), &out)
            }

            /// Proportional gain per axis [N m/rad].
            #[getter]
            fn k<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
                np3(py, &gains_of(self.law.config()).0)
            }

            /// Derivative gain per axis [N m s/rad].
            #[getter]
            fn kd<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
                np3(py, &gains_of(self.law.config()).1)
            }

            /// Principal inertias [kg m^2].
            #[getter]
            fn inertia<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
                np3(py, &self.law.config().inertia)
            }

            fn __repr__(&self) -> String {
                let c = self.law.config();
                format!("{}(k={:?}, kd={:?}, inertia={:?})", $name, c.gains.k.as_slice(), c.gains.kd.as_slice(), c.inertia.as_slice())
            }
        }
    };
}

quaternion_driven_law!(
    /// Quaternion error law, Sidi Eq. 7.2.15 with the stabilising rate sign:
    /// ``T = 2 K q_vec,E q4,E - K_d w_BR`` (+ feed-forward), scaled as a whole into the
    /// torque limits (§7.4.3). Does not unwind (the error is the same for ``q`` and ``-q``).
    QuaternionPd, "QuaternionPd", QuaternionLaw, |law, s, t, r| law.step(&s, &t, &r)
);

quaternion_driven_law!(
    /// Direction-cosine error-matrix law, Sidi Eq. 7.2.10 (stabilising rate sign); the
    /// attitudes are given as quaternions and converted to DCMs.
    DcmPd, "DcmPd", DcmLaw, |law, s, t, r| law.step(&s.dcm(), &t.dcm(), &r)
);

quaternion_driven_law!(
    /// Euler-axis law, Sidi Eq. 7.2.12 (stabilising rate sign): ``T = K e sin(alpha) - K_d w``;
    /// the attitudes are given as quaternions and converted to DCMs.
    EulerAxisPd, "EulerAxisPd", EulerAxisLaw, |law, s, t, r| law.step(&s.dcm(), &t.dcm(), &r)
);

fn sequence(py: Python<'_>, name: &str) -> PyResult<EulerSequence> {
    let names = ["123", "132", "213", "231", "312", "321"];
    names.iter().zip(EulerSequence::ALL).find(|(n, _)| **n == name).map(|(_, s)| s).ok_or_else(|| {
        config_error(py, "sequence", "must be one of \"123\", \"132\", \"213\", \"231\", \"312\", \"321\"")
    })
}

/// Euler-angle law, Sidi Eq. 7.2.2 (stabilising rate sign), for small angles away from
/// the sequence's singularity (§7.2.5). Angles are roll, pitch, yaw \[rad\] of the
/// ``sequence`` (``"213"`` is the book's θ→φ→ψ).
#[pyclass(module = "aocs", name = "EulerAnglePd")]
pub struct EulerAnglePd {
    law: EulerAngleLaw,
}

#[pymethods]
impl EulerAnglePd {
    /// Builds the law; arguments as :class:`QuaternionPd` plus the Euler ``sequence``.
    #[new]
    #[pyo3(signature = (*, k, kd, inertia, sequence = "321", torque_limit = None, feed_forward = "none"))]
    fn new(
        k: &Bound<'_, PyAny>,
        kd: &Bound<'_, PyAny>,
        inertia: &Bound<'_, PyAny>,
        sequence: &str,
        torque_limit: Option<&Bound<'_, PyAny>>,
        feed_forward: &str,
    ) -> PyResult<Self> {
        let py = k.py();
        let law = law_config(k, kd, inertia, torque_limit, feed_forward)?;
        let config = EulerAngleLawConfig { law, sequence: self::sequence(py, sequence)? };
        Ok(Self { law: EulerAngleLaw::try_new(config).map_err(|e| from_fsw_renamed(py, e, &LAW_NAMES))? })
    }

    /// One step from the measured and commanded Euler angles ``[roll, pitch, yaw]`` [rad]
    /// and the rates as in :meth:`QuaternionPd.step`.
    #[pyo3(signature = (angles, command, body_rate, reference_rate = None, command_rate = None, command_acceleration = None))]
    fn step<'py>(
        &mut self,
        angles: &Bound<'py, PyAny>,
        command: &Bound<'py, PyAny>,
        body_rate: &Bound<'py, PyAny>,
        reference_rate: Option<&Bound<'py, PyAny>>,
        command_rate: Option<&Bound<'py, PyAny>>,
        command_acceleration: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let euler = |v: [f64; 3]| EulerAngles::new(v[0], v[1], v[2]);
        let state = euler(crate::convert::array::<3>(angles, "angles")?);
        let command = euler(crate::convert::array::<3>(command, "command")?);
        let rates = rate_input(body_rate, reference_rate, command_rate, command_acceleration)?;
        law_output(angles.py(), &self.law.step(&state, &command, &rates))
    }

    /// The Euler angles ``[roll, pitch, yaw]`` [rad] of a scalar-last quaternion in this
    /// law's sequence.
    fn angles_of<'py>(&self, attitude: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let q: Quaternion = quaternion(attitude, "attitude")?;
        let a = self.law.angles_of(&q);
        Ok(crate::convert::np1(attitude.py(), &[a.roll, a.pitch, a.yaw]))
    }
}

fn pid_status(s: PidStatus) -> &'static str {
    match s {
        PidStatus::Nominal => "nominal",
        PidStatus::Saturated => "saturated",
        PidStatus::Restarted => "restarted",
        PidStatus::HeldNonFinite => "held_non_finite",
    }
}

/// Single-axis PID ``u = kp e + ki ∫e dt - kd dy/dt`` with ``e = setpoint - measurement``:
/// derivative on the measurement, clamping anti-windup, output limit.
#[pyclass(module = "aocs", name = "Pid")]
pub struct Pid {
    pid: RustPid,
}

#[pymethods]
impl Pid {
    /// ``kp``, ``ki``, ``kd`` >= 0; ``output_limit`` finite and > 0; ``integral_limit``
    /// in ``[0, output_limit]`` (defaults to ``output_limit``). Raises
    /// ``aocs.ConfigError`` naming the bad argument.
    #[new]
    #[pyo3(signature = (*, kp, ki = 0.0, kd = 0.0, output_limit, integral_limit = None))]
    fn new(
        py: Python<'_>,
        #[pyo3(from_py_with = real_number)] kp: f64,
        #[pyo3(from_py_with = real_number)] ki: f64,
        #[pyo3(from_py_with = real_number)] kd: f64,
        #[pyo3(from_py_with = real_number)] output_limit: f64,
        #[pyo3(from_py_with = real_or_none)] integral_limit: Option<f64>,
    ) -> PyResult<Self> {
        let config = PidConfig { kp, ki, kd, output_limit, integral_limit: integral_limit.unwrap_or(output_limit) };
        Ok(Self { pid: RustPid::try_new(config).map_err(|e| from_fsw(py, e))? })
    }

    /// One step over ``dt`` [s]; returns the terms (``"output"`` is the command) and the
    /// ``"status"`` (``"nominal"``, ``"saturated"``, ``"restarted"``, ``"held_non_finite"``).
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        #[pyo3(from_py_with = real_number)] setpoint: f64,
        #[pyo3(from_py_with = real_number)] measurement: f64,
        #[pyo3(from_py_with = real_number)] dt: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let o = self.pid.step(setpoint, measurement, dt);
        let d = PyDict::new(py);
        d.set_item("proportional", o.proportional)?;
        d.set_item("integral", o.integral)?;
        d.set_item("derivative", o.derivative)?;
        d.set_item("unsaturated", o.unsaturated)?;
        d.set_item("output", o.output)?;
        d.set_item("status", pid_status(o.status))?;
        Ok(d)
    }

    /// Clears the integrator and the derivative memory.
    fn reset(&mut self) {
        self.pid.reset();
    }
}
