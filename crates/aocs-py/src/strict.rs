//! Python mappings to and from serde types, with unknown keys rejected.
//!
//! The Rust configuration types derive serde without `deny_unknown_fields`, so a typo in
//! a key would silently fall back to nothing; here every key that the target type does
//! not read is an error naming its dotted path.

use pyo3::prelude::*;
use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::convert::plain;
use crate::errors::{config_error, decode_error};

/// `obj` (dicts, lists, numbers, strings, None, numpy arrays) decoded into `T`. `what`
/// prefixes the dotted key in errors (e.g. `"config"` gives `config.pointing.damping`).
///
/// # Errors
/// `TypeError` for a value of the wrong type; `aocs.ConfigError` for a missing or unknown
/// key or an invalid value.
pub fn decode<T: DeserializeOwned>(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<T> {
    let py = obj.py();
    let plain = plain(obj)?;
    let mut unknown = Vec::new();
    let result: Result<T, _> = {
        let mut de = pythonize::Depythonizer::from_object(&plain);
        let mut note = |path: serde_ignored::Path<'_>| unknown.push(path.to_string());
        serde_path_to_error::deserialize(serde_ignored::Deserializer::new(&mut de, &mut note))
    };
    let value = result.map_err(|e| {
        let path = e.path().to_string();
        decode_error(py, what, &path, &e.into_inner().to_string())
    })?;
    match unknown.first() {
        Some(key) => Err(config_error(py, &format!("{what}.{key}"), "is not a known key")),
        None => Ok(value),
    }
}

/// `value` as plain Python dicts, lists and numbers.
///
/// # Errors
/// A value that Python cannot represent (none of the project's types).
pub fn encode<'py, T: Serialize>(py: Python<'py>, value: &T) -> PyResult<Bound<'py, PyAny>> {
    pythonize::pythonize(py, value).map_err(PyErr::from)
}
