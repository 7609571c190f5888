//! Python bindings (`aocs._aocs`), built with maturin.
use pyo3::prelude::*;

/// The native module behind the `aocs` Python package.
#[pymodule]
fn _aocs(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
