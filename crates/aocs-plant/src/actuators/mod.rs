//! Actuator models (Sidi App. C): what torque, force and propellant each device delivers
//! for a command. They do not integrate the body: the dynamics receives their outputs.
//!
//! - [`ReactionWheel`]: motor torque and speed limits, viscous and Coulomb friction,
//!   torque noise and failures (C.4.2, §7.3.1); the output is the net axial torque on the
//!   rotor (the dynamics' wheel input; the body feels its reaction).
//! - [`Thruster`]: position, direction, misalignment, force, minimum on-time, on-time
//!   quantisation, stuck-on/stuck-off faults and propellant from I_sp (C.2).
//! - [`MagneticTorquer`]: command to dipole with saturation and a residual dipole (C.5);
//!   the torque is m × B with the true field.
//! - [`ApogeeMotor`]: the apogee boost motor's thrust and propellant over a burn (§6.2,
//!   C.2, Table C.2.2); its direction and misalignment torque are the engine geometry of
//!   the environment model.

mod apogee_motor;
mod thruster;
mod torquer;
mod wheel;

pub use apogee_motor::{ApogeeMotor, ApogeeMotorConfig, BurnOutput, MotorKind};
pub use thruster::{Thruster, ThrusterConfig, ThrusterFailure, ThrusterPulse};
pub use torquer::{MagneticTorquer, MagneticTorquerConfig};
pub use wheel::{ReactionWheel, ReactionWheelConfig, WheelFailure, WheelTorque};

/// Standard gravity g₀ of the I_sp definition [m/s²].
pub const STANDARD_GRAVITY: f64 = 9.80665;
