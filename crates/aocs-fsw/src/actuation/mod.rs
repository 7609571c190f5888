//! Actuator command generation: from a body-torque command to wheel, magnetic-torquer
//! and thruster commands.

mod linalg;
pub mod wheels;

pub use linalg::{SINGULARITY_TOLERANCE, inverse3, right_pseudo_inverse};
pub use wheels::{MAX_WHEELS, WheelCommand, WheelDistribution, WheelSaturation, WheelSetConfig};
pub mod bdot;
pub mod magnetic;

pub use bdot::{Bdot, BdotCommand, BdotConfig};
pub use magnetic::{
    MagneticCommand, MagneticControl, MagneticControlConfig, WheelAxis, dipole_for_torque, dipole_torque,
};
pub mod thrusters;

pub use thrusters::{MAX_THRUSTERS, Thruster, ThrusterCommand, ThrusterSelection, ThrusterSetConfig, thrust_direction};
pub mod four_thrusters;

pub use four_thrusters::{FourThrusterConfig, FourThrusterControl};
pub mod pwpf;

pub use pwpf::{Pwpf, PwpfConfig, PwpfOutput};
