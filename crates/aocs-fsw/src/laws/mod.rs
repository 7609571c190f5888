//! Attitude control laws of Sidi §7.2, the PID controller and the sampled network of
//! the PWM loop (§9.4, Eq. 9.4.5).
//!
//! The four attitude error laws (Euler angle, direction-cosine error matrix, Euler axis,
//! quaternion) share one structure, [`ErrorLawConfig`] and [`LawOutput`]:
//!
//! `T = K ∘ e − K_d ∘ ω_BR + K_d ∘ ω_com + I ∘ ω̇_com`, scaled as a whole into the torque
//! limits (§7.4.3), where `e` is the law's attitude error signal, `ω_BR` the body rate
//! relative to the reference frame (§4.7.6: `ω_BR = ω_BI − A ω_RI`) and the last two
//! terms the optional feed-forward of the commanded rate and acceleration (§7.3.2,
//! `K1 = K_d`, `K2 = I`). The rate term has the stabilising sign: the book prints
//! `+K_d ω` (Eqs. 7.2.2, 7.2.10, 7.2.12, 7.2.15), which is positive rate feedback.
//!
//! Which law to use: the quaternion law (Eq. 7.2.15) is the default for large angles;
//! the Euler-angle law (Eq. 7.2.2) only for small angles away from the sequence's
//! singularity (§7.2.5 comparison).
//!
//! ```
//! use aocs_fsw::Vector3;
//! use aocs_fsw::attitude::Quaternion;
//! use aocs_fsw::laws::{ErrorLawConfig, FeedForward, LoopShape, PdGains, QuaternionLaw, RateInput};
//!
//! let inertia = Vector3::new(1000.0, 500.0, 700.0); // [kg m^2]
//! let gains = PdGains::design(&inertia, &LoopShape::uniform(1.0, 1.0))?; // ωn = 1 rad/s, ξ = 1
//! let mut law = QuaternionLaw::try_new(ErrorLawConfig {
//!     gains,
//!     inertia,
//!     feed_forward: FeedForward::None,
//!     torque_limit: Some(Vector3::repeat(0.5)), // [N m]
//! })?;
//! let target = Quaternion::from_axis_angle(&Vector3::z(), 0.1);
//! let out = law.step(&Quaternion::IDENTITY, &target, &RateInput::inertial(Vector3::zeros()));
//! assert!(out.torque.z > 0.0 && out.torque.z <= 0.5);
//! # Ok::<(), aocs_fsw::ConfigError>(())
//! ```

mod attitude_law;
mod dcm;
mod error_law;
mod euler_angle;
mod euler_axis;
mod filtered_pd;
mod gains;
mod gyroscopic;
mod pid;
mod quaternion;
mod saturation;
mod sun_vector;

pub use attitude_law::{AttitudeLaw, IntegralConfig, LawChoice, LawParameters, PidLaw};
pub use dcm::DcmLaw;
pub use error_law::{ErrorLawConfig, FeedForward, LawOutput, LawStatus, RateInput};
pub use euler_angle::{EulerAngleLaw, EulerAngleLawConfig};
pub use euler_axis::{EulerAxisLaw, error_matrix, euler_axis_error};
pub use filtered_pd::{FilteredPdConfig, FilteredPdLaw, NetworkCoefficients};
pub use gains::{AxisGains, LoopShape, PdGains};
pub use gyroscopic::gyroscopic_torque;
pub use pid::{Pid, PidConfig, PidOutput, PidStatus};
pub use quaternion::QuaternionLaw;
pub use saturation::{Scaled, scale_into_limits};
pub use sun_vector::{sun_error, sun_vector_law};
