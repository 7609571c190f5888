//! The exceptions of the `aocs` package and the conversions of the Rust errors into them.
//!
//! - `aocs.ConfigError` (a `ValueError`): a configuration value failed its check (a
//!   gain that is NaN, negative or zero, an unknown key, a singular geometry). Its
//!   `parameter` attribute names the offending argument or dotted key, `problem` says
//!   what was wrong.
//! - `TypeError`: a value of the wrong type (a string where a number is expected).
//! - `ValueError`: a value of the right type but the wrong shape (a 2-vector where a
//!   3-vector is expected) or an unknown name (a mode, a sensor key).

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    aocs,
    ConfigError,
    PyValueError,
    "A configuration value failed its check (also a ValueError).\n\n\
     Attributes: ``parameter`` (the argument or dotted key at fault) and ``problem``\n\
     (what was wrong with it, e.g. ``\"must be > 0\"``)."
);

/// A `ConfigError` for `parameter` with the description `problem`.
pub fn config_error(py: Python<'_>, parameter: &str, problem: &str) -> PyErr {
    let err = ConfigError::new_err(format!("{parameter} {problem}"));
    let value = err.value(py);
    // Setting attributes on a fresh exception instance cannot fail in practice; if it
    // did, the message still names the parameter.
    let _ = value.setattr("parameter", parameter);
    let _ = value.setattr("problem", problem);
    err
}

/// The flight software's construction error as a `ConfigError`.
pub fn from_fsw(py: Python<'_>, e: aocs_fsw::ConfigError) -> PyErr {
    config_error(py, e.parameter, e.problem.describe())
}

/// The flight software's construction error, with the argument names the Python API uses.
pub fn from_fsw_renamed(py: Python<'_>, e: aocs_fsw::ConfigError, names: &[(&str, &str)]) -> PyErr {
    let name = names.iter().find(|(rust, _)| *rust == e.parameter).map_or(e.parameter, |(_, py_name)| *py_name);
    config_error(py, name, e.problem.describe())
}

/// The plant's construction error as a `ConfigError` (list items as `name[index]`).
pub fn from_plant(py: Python<'_>, e: aocs_plant::error::PlantConfigError) -> PyErr {
    let parameter = match e.index {
        Some(i) => format!("{}[{i}]", e.parameter),
        None => e.parameter.to_owned(),
    };
    config_error(py, &parameter, e.problem.describe())
}

/// A decoding failure of a configuration mapping at `path`: a `TypeError` for a value of
/// the wrong type, a `ConfigError` for anything else (missing or unknown keys, bad values).
pub fn decode_error(py: Python<'_>, what: &str, path: &str, message: &str) -> PyErr {
    let place = if path.is_empty() || path == "." { what.to_owned() } else { format!("{what}.{path}") };
    // serde's `invalid_type` message, pythonize's for a non-mapping or non-sequence, or a
    // Python TypeError raised while reading a value.
    if ["invalid type", "unexpected type", "TypeError"].iter().any(|p| message.starts_with(p)) {
        PyTypeError::new_err(format!("{place}: {message}"))
    } else {
        config_error(py, &place, message)
    }
}
