//! Actuator command generation: from a body-torque command `T_c,body` (the torque to
//! apply to the body, from [`crate::laws`]) to wheel, magnetic-torquer and thruster
//! commands.
//!
//! - [`wheels`]: minimum-norm distribution over up to [`MAX_WHEELS`] wheels (§7.3.4),
//!   failures, saturation; the wheel momentum-rate command is `-T_c,body` distributed.
//! - [`magnetic`]: rods plus one wheel (§7.4), [`bdot`]: detumbling.
//! - [`thrusters`]: torque arms and on-times for up to [`MAX_THRUSTERS`] paired thrusters
//!   (§9.2), [`four_thrusters`]: the four-thruster set (§9.5).
//! - [`pwpf`] (§9.3.2) and [`pwm`] (§9.4): single-axis pulse modulators.
//!
//! Pseudo-inverses are computed once, at construction ([`right_pseudo_inverse`]); no
//! `step` does more than a few small matrix products.

pub mod bdot;
pub mod four_thrusters;
mod linalg;
pub mod magnetic;
pub mod pwm;
pub mod pwpf;
pub mod thrusters;
pub mod wheels;

pub use bdot::{Bdot, BdotCommand, BdotConfig};
pub use four_thrusters::{FourThrusterConfig, FourThrusterControl};
pub use linalg::{SINGULARITY_TOLERANCE, inverse3, right_pseudo_inverse};
pub use magnetic::{
    MagneticCommand, MagneticControl, MagneticControlConfig, WheelAxis, dipole_for_torque, dipole_torque,
};
pub use pwm::{Pwm, PwmConfig, PwmLaw, PwmPulse};
pub use pwpf::{Pwpf, PwpfConfig, PwpfOutput};
pub use thrusters::{MAX_THRUSTERS, Thruster, ThrusterCommand, ThrusterSelection, ThrusterSetConfig, thrust_direction};
pub use wheels::{MAX_WHEELS, WheelCommand, WheelDistribution, WheelSaturation, WheelSetConfig};
