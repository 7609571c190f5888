//! The fixed-size telemetry record of one FSW cycle.

use super::{BurnStatus, Commands, UpdatesUsed};
use crate::Vector3;
use crate::attitude::Quaternion;
use crate::capacity::MAX_WHEELS;
use crate::events::EventList;
use crate::laws::LawOutput;
use crate::modes::{FaultFlags, ModeId, ModeProfile, SubState};

/// What one cycle estimated, decided and commanded.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Telemetry {
    /// On-board time of the cycle \[s\].
    pub time: f64,
    /// Mode in charge after this cycle's transitions.
    pub mode: ModeId,
    /// Time in that mode \[s\].
    pub time_in_mode: f64,
    /// The methods the mode in charge this cycle flew (law, source, actuation, thrusters).
    pub profile: ModeProfile,
    /// What its controller was doing within the mode.
    pub sub_state: SubState,
    /// Whether the attitude estimate has been initialised by an absolute fix.
    pub estimator_initialised: bool,
    /// Estimated attitude, inertial -> body.
    pub attitude: Quaternion,
    /// Estimated (bias-corrected) inertial body rate [rad/s].
    pub rate: Vector3,
    /// Estimated gyro bias [rad/s].
    pub gyro_bias: Vector3,
    /// 1-σ attitude knowledge per body axis \[rad\].
    pub attitude_sigma: Vector3,
    /// 1-σ of the gyro-bias estimate per axis [rad/s].
    pub gyro_bias_sigma: Vector3,
    /// Sensors used by the estimator this cycle.
    pub updates: UpdatesUsed,
    /// Reference attitude of the mode, inertial -> target.
    pub target: Quaternion,
    /// Error quaternion from the estimate to the target (q4 >= 0).
    pub error_quaternion: Quaternion,
    /// Roll, pitch and yaw error, `2 q_vec,E` (command minus estimate) \[rad\].
    pub attitude_error: Vector3,
    /// Euler-axis error angle \[rad\].
    pub error_angle: f64,
    /// Every term of the attitude law (zero in modes that do not run it).
    pub law: LawOutput,
    /// Body torque requested from the actuators [N·m].
    pub torque_command: Vector3,
    /// Whether a wheel's limit was reached (the distribution scaled or clipped the
    /// command) this cycle (Sidi §7.3.4).
    pub wheels_saturated: bool,
    /// Wheel momentum from the tachometers [N·m·s] (reaction wheels and the momentum
    /// wheel).
    pub wheel_momentum: [f64; MAX_WHEELS],
    /// The apogee burn: delta-V delivered and commanded, time, on-board mass.
    pub burn: BurnStatus,
    /// Faults active this cycle.
    pub faults: FaultFlags,
    /// Events raised this cycle.
    pub events: EventList,
}

/// What `Fsw::step` returns.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[must_use = "the actuator commands of the cycle are in it"]
pub struct StepOutput {
    /// Actuator commands, finite and within their limits.
    pub commands: Commands,
    /// The telemetry record.
    pub telemetry: Telemetry,
}
