//! Guidance: what the attitude laws point at.
//!
//! Every target produces a [`Reference`]: the target attitude from the **inertial**
//! frame, its angular rate and acceleration in target axes. Feed it to a law with an
//! inertial reference frame (state quaternion inertial -> body, gyro rate ω_BI) through
//! [`Reference::rate_input`], which supplies the laws' feed-forward (§7.3.2).
//!
//! - [`Guidance`] runs one [`PointingTarget`] (inertial, nadir/orbit frame of §4.7.2,
//!   sun pointing with a roll about the sun line, sun-safe search, target vector, or an
//!   eigen-axis slew).
//! - [`SlewProfile`] is the rest-to-rest eigen-axis slew with rate and acceleration
//!   limits.

mod orbit_frame;
mod pointing;
mod slew_profile;
mod sun;

pub use orbit_frame::orbit_frame;
pub use pointing::{Guidance, GuidanceConfig, GuidanceInput, GuidanceOutput, GuidanceStatus, PointingTarget};
pub use slew_profile::{SlewProfile, SlewProfileConfig};
pub use sun::sun_pointing;

use crate::Vector3;
use crate::attitude::Quaternion;
use crate::laws::RateInput;

/// A reference attitude with its motion.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Reference {
    /// Target attitude: quaternion inertial -> target frame.
    pub attitude: Quaternion,
    /// Angular rate of the target frame relative to inertial space, target axes [rad/s].
    pub rate: Vector3,
    /// Angular acceleration of the target frame, target axes [rad/s²].
    pub acceleration: Vector3,
}

impl Reference {
    /// A fixed inertial attitude (zero rate and acceleration).
    pub fn fixed(attitude: Quaternion) -> Self {
        Self { attitude, ..Self::default() }
    }

    /// Law input for an inertial reference frame: the measured body rate ω_BI [rad/s]
    /// and this reference's rate and acceleration as the commanded motion.
    pub fn rate_input(&self, body_rate: Vector3) -> RateInput {
        RateInput {
            body_rate,
            reference_rate: Vector3::zeros(),
            command_rate: self.rate,
            command_acceleration: self.acceleration,
        }
    }

    fn is_finite(&self) -> bool {
        self.attitude.is_finite() && self.rate.iter().chain(self.acceleration.iter()).all(|x| x.is_finite())
    }
}
