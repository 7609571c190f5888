//! Gain design helpers: PD gains from the loop shape (Sidi Eq. 7.6.7) and back.

use aocs_fsw::laws::{LoopShape, PdGains};
use numpy::PyArray1;
use pyo3::prelude::*;

use crate::convert::{np3, scalar_or_vec3};
use crate::errors::from_fsw;

type Pair<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

/// PD gains ``(k, kd)`` per body axis from the loop shape, Sidi Eq. 7.6.7:
/// ``K = I wn**2`` [N m/rad], ``K_d = 2 zeta wn I`` [N m s/rad].
///
/// ``inertia`` [kg m^2], ``wn`` [rad/s] and ``zeta`` [-] are each a number (the same on
/// every axis) or three per-axis values. Raises ``aocs.ConfigError`` naming ``inertia``,
/// ``wn`` or ``zeta`` when one is not finite, or not > 0 (``zeta`` >= 0).
#[pyfunction]
#[pyo3(signature = (inertia, wn, zeta))]
pub fn pd_gains<'py>(
    py: Python<'py>,
    inertia: &Bound<'py, PyAny>,
    wn: &Bound<'py, PyAny>,
    zeta: &Bound<'py, PyAny>,
) -> PyResult<Pair<'py>> {
    let shape = LoopShape { wn: scalar_or_vec3(wn, "wn")?, zeta: scalar_or_vec3(zeta, "zeta")? };
    let g = PdGains::design(&scalar_or_vec3(inertia, "inertia")?, &shape).map_err(|e| from_fsw(py, e))?;
    Ok((np3(py, &g.k), np3(py, &g.kd)))
}

/// The loop shape ``(wn, zeta)`` per axis of PD gains, the inverse of :func:`pd_gains`:
/// ``wn = sqrt(K/I)`` [rad/s], ``zeta = K_d / (2 sqrt(K I))`` [-].
///
/// Raises ``aocs.ConfigError`` naming ``inertia``, ``k`` or ``kd`` when invalid.
#[pyfunction]
#[pyo3(signature = (inertia, k, kd))]
pub fn loop_shape<'py>(
    py: Python<'py>,
    inertia: &Bound<'py, PyAny>,
    k: &Bound<'py, PyAny>,
    kd: &Bound<'py, PyAny>,
) -> PyResult<Pair<'py>> {
    let gains = PdGains { k: scalar_or_vec3(k, "k")?, kd: scalar_or_vec3(kd, "kd")? };
    let names = [("gains.k", "k"), ("gains.kd", "kd")];
    let shape = gains
        .loop_shape(&scalar_or_vec3(inertia, "inertia")?)
        .map_err(|e| crate::errors::from_fsw_renamed(py, e, &names))?;
    Ok((np3(py, &shape.wn), np3(py, &shape.zeta)))
}
