//! Python bindings (`aocs._aocs`), built with maturin.
//!
//! The `aocs` Python package re-exports everything defined here. Conventions at this
//! edge: quaternions are scalar last `[q1, q2, q3, q4]` and map reference (inertial)
//! components into body components (Sidi Eq. A.4.15); arrays are SI unless their name
//! carries a unit suffix; mode names are the snake_case identifiers of `ModeId::name`.
//! Bad inputs raise `aocs.ConfigError` (a `ValueError`), `TypeError` or `ValueError`
//! as documented in [`errors`]; no input crashes the interpreter.

pub mod convert;
pub mod design;
pub mod errors;
pub mod fsw;
pub mod laws;
pub mod mcap_read;
pub mod plant;
pub mod plant_config;
pub mod pwpf;
pub mod run;
pub mod run_progress;
pub mod scenario;
pub mod sensor_frame;
pub mod shipped;
pub mod slew;
pub mod strict;
pub mod whecon;
pub mod wheels;

use pyo3::prelude::*;

/// The native module behind the `aocs` Python package.
#[pymodule]
fn _aocs(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("ConfigError", py.get_type::<errors::ConfigError>())?;
    m.add_function(wrap_pyfunction!(design::pd_gains, m)?)?;
    m.add_function(wrap_pyfunction!(design::loop_shape, m)?)?;
    m.add_class::<laws::QuaternionPd>()?;
    m.add_class::<laws::DcmPd>()?;
    m.add_class::<laws::EulerAxisPd>()?;
    m.add_class::<laws::EulerAnglePd>()?;
    m.add_class::<laws::Pid>()?;
    m.add_class::<slew::TimeOptimalAxis>()?;
    m.add_class::<slew::TimeOptimalSlew>()?;
    m.add_class::<whecon::Whecon>()?;
    m.add_class::<pwpf::Pwpf>()?;
    m.add_class::<wheels::WheelDistribution>()?;
    m.add_class::<fsw::Fsw>()?;
    m.add_class::<fsw::StepOutput>()?;
    m.add_class::<plant::Plant>()?;
    m.add("ScenarioError", py.get_type::<scenario::ScenarioError>())?;
    m.add_class::<scenario::Scenario>()?;
    m.add_function(wrap_pyfunction!(scenario::load_scenario, m)?)?;
    m.add_class::<run::Run>()?;
    m.add_function(wrap_pyfunction!(run::run, m)?)?;
    m.add_function(wrap_pyfunction!(run::read_mcap, m)?)?;
    m.add_function(wrap_pyfunction!(shipped::scenarios, m)?)?;
    m.add_function(wrap_pyfunction!(shipped::scenario_path, m)?)?;
    m.add_function(wrap_pyfunction!(shipped::cli_main, m)?)?;
    Ok(())
}
