//! Scenarios from Python: `aocs.load_scenario`, `Scenario.with_overrides` and
//! `aocs.ScenarioError`, on the runner's own parser and validation (`aocs::scenario`).

use aocs::scenario::path::Segment;
use aocs::scenario::schema::lookup;
use aocs::scenario::{self, KeyPath, Scenario as RustScenario, ScenarioError as RustError};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyString};

use crate::convert::plain;

pyo3::create_exception!(
    aocs,
    ScenarioError,
    PyValueError,
    "A scenario that cannot be read, parsed or validated (also a ValueError).\n\n\
     The message is the CLI's ``file:line:col: dotted.key message``; attributes ``file``,\n\
     ``line``, ``col`` (0 when the file could not be read), ``key`` and ``message``."
);

/// The runner's scenario error as an `aocs.ScenarioError`.
pub fn scenario_error(py: Python<'_>, e: &RustError) -> PyErr {
    let err = ScenarioError::new_err(e.to_string());
    let v = err.value(py);
    // Attributes on a fresh exception instance; the message carries everything anyway.
    let _ = v.setattr("file", &e.file);
    let _ = v.setattr("line", e.line);
    let _ = v.setattr("col", e.col);
    let _ = v.setattr("key", &e.key);
    let _ = v.setattr("message", &e.message);
    err
}

/// A scenario error about `key` of `file` that has no position in the text.
fn key_error(py: Python<'_>, file: &str, key: &str, message: &str) -> PyErr {
    let e =
        RustError { file: file.to_owned(), line: 0, col: 0, key: key.to_owned(), message: format!("{key} {message}") };
    scenario_error(py, &e)
}

/// A validated scenario (``aocs.load_scenario``); immutable, ``with_overrides`` returns a
/// changed copy.
#[pyclass(module = "aocs", name = "Scenario", frozen)]
pub struct Scenario {
    /// The parsed, validated scenario.
    pub inner: RustScenario,
}

/// Loads and validates a scenario from a path, the name of a shipped one
/// (``"leo_rw_slew"``, :func:`scenarios`; found as ``aocs run NAME`` finds it), or TOML
/// text (a string with a newline). Raises ``aocs.ScenarioError`` with the CLI's
/// ``file:line:col`` message.
#[pyfunction]
pub fn load_scenario(py: Python<'_>, path_or_toml_text: &Bound<'_, PyAny>) -> PyResult<Scenario> {
    let text_or_path: std::path::PathBuf = path_or_toml_text
        .extract()
        .map_err(|_| PyTypeError::new_err("load_scenario takes a path or the TOML text of a scenario"))?;
    let as_text = text_or_path.to_str().filter(|s| s.contains('\n'));
    let loaded = match as_text {
        Some(text) => scenario::parse("<string>", text),
        None => match aocs::shipped::find(&text_or_path) {
            Ok(source) => source.load_with(&[]),
            Err(message) => Err(RustError::file(&text_or_path.display().to_string(), message)),
        },
    };
    checked(loaded).map(|inner| Scenario { inner }).map_err(|e| scenario_error(py, &e))
}

/// A parsed scenario that also resolves (every variant): what `aocs check` accepts.
fn checked(parsed: Result<RustScenario, RustError>) -> Result<RustScenario, RustError> {
    let s = parsed?;
    aocs::resolve::check(&s)?;
    Ok(s)
}

/// A Python value as a TOML value.
fn toml_value(v: &Bound<'_, PyAny>, key: &str) -> PyResult<toml::Value> {
    let v = plain(v)?;
    if v.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(v.extract()?));
    }
    if v.is_instance_of::<PyInt>() {
        return Ok(toml::Value::Integer(v.extract()?));
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(v.extract()?));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(toml::Value::String(v.extract()?));
    }
    if let Ok(d) = v.cast::<PyDict>() {
        let mut t = toml::Table::new();
        for (k, item) in d.iter() {
            let k: String = k.extract()?;
            let value = toml_value(&item, &format!("{key}.{k}"))?;
            t.insert(k, value);
        }
        return Ok(toml::Value::Table(t));
    }
    if let Ok(items) = v.try_iter() {
        let values: PyResult<Vec<toml::Value>> = items.map(|i| toml_value(&i?, key)).collect();
        return Ok(toml::Value::Array(values?));
    }
    Err(PyTypeError::new_err(format!("override {key}: a number, bool, string, list or dict, got {}", v.get_type())))
}

/// Whether `path` names a scenario key (array elements of a vector key included).
fn known(path: &KeyPath) -> bool {
    let mut pattern = path.pattern();
    loop {
        if lookup(&pattern).is_some() {
            return true;
        }
        match pattern.strip_suffix("[]") {
            Some(shorter) => pattern = shorter.to_owned(),
            None => return false,
        }
    }
}

/// Sets `path` in the document, creating missing tables; array elements must exist.
fn set(doc: &mut toml::Table, path: &KeyPath, value: toml::Value) -> Result<(), String> {
    let Some((last, parents)) = path.0.split_last() else { return Err("is empty".to_owned()) };
    let mut node = toml::Value::Table(std::mem::take(doc));
    let result = (|| {
        let mut cur = &mut node;
        for seg in parents {
            cur = match (seg, cur) {
                (Segment::Key(k), toml::Value::Table(t)) => {
                    t.entry(k.clone()).or_insert_with(|| toml::Value::Table(toml::Table::new()))
                }
                (Segment::Index(i), toml::Value::Array(a)) => {
                    a.get_mut(*i).ok_or_else(|| format!("has no element {i} in the scenario"))?
                }
                _ => return Err("does not match the structure of the scenario".to_owned()),
            };
        }
        match (last, cur) {
            (Segment::Key(k), toml::Value::Table(t)) => {
                t.insert(k.clone(), value);
                Ok(())
            }
            (Segment::Index(i), toml::Value::Array(a)) => {
                let slot = a.get_mut(*i).ok_or_else(|| format!("has no element {i} in the scenario"))?;
                *slot = value;
                Ok(())
            }
            _ => Err("does not match the structure of the scenario".to_owned()),
        }
    })();
    if let toml::Value::Table(t) = node {
        *doc = t;
    }
    result
}

impl Scenario {
    /// A copy with `overrides` (dotted key -> value) applied and validated again.
    pub fn overridden(&self, overrides: &Bound<'_, PyDict>) -> PyResult<Scenario> {
        let py = overrides.py();
        let file = &self.inner.file;
        let mut doc: toml::Table =
            toml::from_str(&self.inner.text).map_err(|e| PyValueError::new_err(e.to_string()))?;
        for (k, v) in overrides.iter() {
            let key: String = k.extract().map_err(|_| PyTypeError::new_err("override keys must be strings"))?;
            let path = KeyPath::parse(&key);
            if !known(&path) || path.to_string() != key {
                return Err(key_error(py, file, &key, "is not a scenario key (see `aocs schema`)"));
            }
            set(&mut doc, &path, toml_value(&v, &key)?).map_err(|m| key_error(py, file, &key, &m))?;
        }
        let text = toml::to_string(&doc).map_err(|e| PyValueError::new_err(e.to_string()))?;
        let inner = checked(scenario::parse(file, &text)).map_err(|e| scenario_error(py, &e))?;
        Ok(Scenario { inner })
    }
}

#[pymethods]
impl Scenario {
    /// A changed, validated copy: ``overrides`` maps dotted keys of the schema
    /// (``"fsw.pointing.damping"``, ``"spacecraft.wheels[0].max_torque_nm"``) to values.
    /// An unknown key or an invalid value raises ``aocs.ScenarioError``.
    fn with_overrides(&self, overrides: &Bound<'_, PyDict>) -> PyResult<Scenario> {
        self.overridden(overrides)
    }

    /// The scenario's name.
    #[getter]
    fn name(&self) -> &str {
        &self.inner.edge.name
    }

    /// The file it was read from (``"<string>"`` for text).
    #[getter]
    fn file(&self) -> &str {
        &self.inner.file
    }

    /// The TOML text (after overrides, the regenerated document).
    #[getter]
    fn text(&self) -> &str {
        &self.inner.text
    }

    /// Whether the scenario has a ``[ci]`` variant.
    #[getter]
    fn has_ci(&self) -> bool {
        self.inner.edge.ci.is_some()
    }

    fn __repr__(&self) -> String {
        format!("Scenario(name={:?}, file={:?})", self.inner.edge.name, self.inner.file)
    }
}
