//! Environment and actuator-interaction models: gravity-gradient torque, geomagnetic field
//! and torquer torque, solar radiation pressure, aerodynamic drag and engine misalignment.
//!
//! Each is a pure function (or a small validated model) of the geometry that the caller
//! supplies in body axes, so the top-level plant evaluates them at every integrator stage.

pub mod drag;
pub mod engine;
pub mod gravity_gradient;
pub mod magnetic;
pub mod solar_pressure;
pub mod surface;

pub use drag::{
    EARTH_ROTATION_RATE, ExponentialAtmosphere, circular_orbit_decay_rate, drag, velocity_relative_to_atmosphere,
};
pub use engine::{Engine, EngineConfig};
pub use gravity_gradient::gravity_gradient_torque;
pub use magnetic::{TiltedDipole, TiltedDipoleConfig, magnetic_torque, quasi_constant_field_orbit};
pub use solar_pressure::solar_pressure;
pub use surface::{ForceTorque, Surface};
