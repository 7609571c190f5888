//! What the flight software commands each cycle: the actuator bus frame.

use crate::Vector3;
use crate::capacity::{MAX_THRUSTERS, MAX_WHEELS};

/// Actuator commands of one cycle.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Commands {
    /// Motor torque on each wheel about its spin axis [N·m], i.e. the wheel momentum
    /// rate; the body receives the opposite torque (Sidi Eq. 7.3.2). Unused slots are 0.
    pub wheel_torque: [f64; MAX_WHEELS],
    /// On-time of each thruster from the start of this cycle [s], in [0, cycle period].
    pub thruster_on_time: [f64; MAX_THRUSTERS],
    /// Magnetic torquer dipole, body axes [A·m²].
    pub dipole: Vector3,
    /// Apogee boost motor on.
    pub engine_on: bool,
}
