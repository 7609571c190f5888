//! Reaction/momentum wheel motor model (Sidi C.4.2, Fig. C.4.1-C.4.2, §7.3.1).
//!
//! In torque mode (the current loop of Eq. 7.3.5, lag neglected) the motor delivers the
//! commanded torque, clipped to ±T_max; at the speed limit it stops accelerating the
//! wheel further in that direction. Bearing friction B ω + T_C sgn(ω) (viscous plus
//! Coulomb, Fig. C.4.2) opposes the relative speed; white torque noise is added to the
//! motor torque. The output is the net axial torque on the rotor, T_m − T_F, which the
//! dynamics integrates (the body feels −T_m + T_F about the axis, Eq. 7.3.2 with friction
//! internal to the wheel).
//!
//! Sidi gives no friction numbers (notes T54). The defaults are project assumptions for a
//! 0.2 N·m, 6,000 rpm wheel: T_C = 2e-3 N·m, B = 2e-5 N·m·s/rad (about 0.015 N·m loss at
//! 6,000 rpm, the 35-cm DRALLRAD row of Table C.4.2), and a Coulomb smoothing speed of
//! 0.01 rad/s (sgn(ω) is replaced by tanh(ω/ω_s) so friction is continuous through zero).

use crate::error::{PlantConfigError, Problem, non_negative, positive};
use crate::rng::NoiseStream;

/// A wheel fault.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum WheelFailure {
    /// Healthy.
    #[default]
    Nominal,
    /// Seized bearing: a brake with time constant `seize_time_constant` stops the wheel
    /// relative to the body and holds it; the motor has no effect.
    Stuck,
    /// Motor off (no drive): the wheel coasts down on friction.
    Off,
}

/// Configuration of a [`ReactionWheel`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReactionWheelConfig {
    /// Rotor spin inertia about its axis [kg·m²].
    pub spin_inertia: f64,
    /// Maximum motor torque T_max [N·m] (Table C.4.2: 0.2-0.6).
    pub max_torque: f64,
    /// Maximum speed relative to the body [rad/s] (DRALLRAD: 6,000 rpm).
    pub max_speed: f64,
    /// Viscous friction coefficient B [N·m·s/rad].
    pub viscous_friction: f64,
    /// Coulomb friction T_C [N·m].
    pub coulomb_friction: f64,
    /// Speed over which Coulomb friction changes sign [rad/s].
    pub coulomb_smoothing_speed: f64,
    /// White motor-torque noise, 1σ per call [N·m] (Table C.4.1 total 8.9e-3 N·m is a
    /// high-frequency spec; default 0).
    pub torque_noise: f64,
    /// Time constant of the seized-bearing brake [s].
    pub seize_time_constant: f64,
    /// Fault state at start.
    pub failure: WheelFailure,
}

impl Default for ReactionWheelConfig {
    /// A 0.2 N·m, 6,000 rpm wheel with the project friction defaults (module doc).
    fn default() -> Self {
        Self {
            spin_inertia: 0.08,
            max_torque: 0.2,
            max_speed: 6000.0 * core::f64::consts::PI / 30.0,
            viscous_friction: 2e-5,
            coulomb_friction: 2e-3,
            coulomb_smoothing_speed: 0.01,
            torque_noise: 0.0,
            seize_time_constant: 1.0,
            failure: WheelFailure::Nominal,
        }
    }
}

/// The torques of one wheel for one step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelTorque {
    /// Motor torque after limits and noise [N·m].
    pub motor: f64,
    /// Friction torque opposing the relative speed [N·m] (positive for positive speed).
    pub friction: f64,
    /// Net axial torque on the rotor, motor − friction [N·m]: the dynamics' wheel input.
    pub axial: f64,
    /// True when the command was clipped by the torque or the speed limit.
    pub saturated: bool,
}

/// A reaction or momentum wheel drive.
#[derive(Debug, Clone)]
pub struct ReactionWheel {
    config: ReactionWheelConfig,
    noise: NoiseStream,
    last: WheelTorque,
}

impl ReactionWheel {
    /// Builds the wheel.
    ///
    /// # Errors
    /// Non-positive inertia, limits, smoothing speed or seize time; negative friction or noise.
    pub fn try_new(config: ReactionWheelConfig, noise: NoiseStream) -> Result<Self, PlantConfigError> {
        positive("spin_inertia", config.spin_inertia)?;
        positive("max_torque", config.max_torque)?;
        positive("max_speed", config.max_speed)?;
        non_negative("viscous_friction", config.viscous_friction)?;
        non_negative("coulomb_friction", config.coulomb_friction)?;
        positive("coulomb_smoothing_speed", config.coulomb_smoothing_speed)?;
        non_negative("torque_noise", config.torque_noise)?;
        positive("seize_time_constant", config.seize_time_constant)?;
        if config.coulomb_friction >= config.max_torque {
            return Err(PlantConfigError::new("coulomb_friction", Problem::Inconsistent));
        }
        Ok(Self { config, noise, last: WheelTorque::default() })
    }

    /// Sets the fault state.
    pub fn set_failure(&mut self, failure: WheelFailure) {
        self.config.failure = failure;
    }

    /// The fault state.
    pub fn failure(&self) -> WheelFailure {
        self.config.failure
    }

    /// Bearing friction at relative speed `speed` [rad/s]: B ω + T_C tanh(ω/ω_s) [N·m].
    pub fn friction(&self, speed: f64) -> f64 {
        let c = &self.config;
        c.viscous_friction * speed + c.coulomb_friction * (speed / c.coulomb_smoothing_speed).tanh()
    }

    /// Torques for a motor torque `command` [N·m] at relative speed `speed` [rad/s].
    /// A non-finite input holds the last output.
    pub fn torque(&mut self, command: f64, speed: f64) -> WheelTorque {
        if !(command.is_finite() && speed.is_finite()) {
            return WheelTorque { saturated: true, ..self.last };
        }
        let c = self.config;
        let friction = self.friction(speed);
        self.last = match c.failure {
            WheelFailure::Stuck => {
                let brake = c.spin_inertia * speed / c.seize_time_constant;
                WheelTorque { motor: 0.0, friction: brake, axial: -brake, saturated: command != 0.0 }
            }
            WheelFailure::Off => WheelTorque { motor: 0.0, friction, axial: -friction, saturated: command != 0.0 },
            WheelFailure::Nominal => {
                let clipped = command.clamp(-c.max_torque, c.max_torque);
                let at_limit = speed.abs() >= c.max_speed && clipped * speed > 0.0;
                let motor = if at_limit { 0.0 } else { clipped + self.noise.normal(c.torque_noise) };
                WheelTorque { motor, friction, axial: motor - friction, saturated: at_limit || clipped != command }
            }
        };
        self.last
    }
}
