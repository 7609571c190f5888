//! Thrusters (Sidi C.2): on-time commands become impulses with a minimum on-time and an
//! on-time quantum, along a possibly misaligned direction, with stuck-on and stuck-off
//! faults and propellant from I_sp (dm = F t/(g₀ I_sp), Eq. C.2.1).
//!
//! The pulse is rectangular (rise and tail-off neglected). A commanded on-time below the
//! minimum on-time gives no impulse; longer ones are rounded down to a whole number of
//! quanta (the valve driver's clock) and clipped to the step.

use crate::error::{PlantConfigError, finite3, non_negative, positive, unit3};
use nalgebra::{Rotation3, Vector3};

/// A thruster fault.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum ThrusterFailure {
    /// Healthy.
    #[default]
    Nominal,
    /// Valve stuck open: fires for the whole step whatever the command.
    StuckOn,
    /// Valve stuck closed: never fires.
    StuckOff,
}

/// Configuration of a [`Thruster`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThrusterConfig {
    /// Point of application, body axes [m] (relative to the body-frame origin).
    pub position: Vector3<f64>,
    /// Nominal thrust direction (the force on the spacecraft), body axes (normalised).
    pub direction: Vector3<f64>,
    /// Misalignment, a small rotation vector applied to the nominal direction, body axes
    /// [rad].
    pub misalignment: Vector3<f64>,
    /// Thrust while open [N] (Sidi L9216: 0.1-25 N LT, 200-500 N HT).
    pub force: f64,
    /// Specific impulse [s] (catalytic hydrazine 235 s, L9206).
    pub isp: f64,
    /// Gravity of the I_sp definition [m/s²].
    pub g0: f64,
    /// Minimum on-time [s] (default 10 ms, the order of Fig. C.2.6's rise time).
    pub min_on_time: f64,
    /// On-time quantum [s]; 0 for none (default 1 ms, project assumption).
    pub on_time_quantum: f64,
    /// Fault state at start.
    pub failure: ThrusterFailure,
}

impl Default for ThrusterConfig {
    /// A 10 N, 235 s hydrazine thruster at the body origin pushing along +X_B; a scenario
    /// sets the position and direction of each thruster of its layout.
    fn default() -> Self {
        Self {
            position: Vector3::zeros(),
            direction: Vector3::x(),
            misalignment: Vector3::zeros(),
            force: 10.0,
            isp: 235.0,
            g0: super::STANDARD_GRAVITY,
            min_on_time: 0.01,
            on_time_quantum: 0.001,
            failure: ThrusterFailure::Nominal,
        }
    }
}

/// What a thruster delivered over one step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ThrusterPulse {
    /// Actual on-time [s].
    pub on_time: f64,
    /// Mean force over the step, body axes [N] (impulse / dt).
    pub force: Vector3<f64>,
    /// Impulse, body axes [N·s].
    pub impulse: Vector3<f64>,
    /// Point of application, body axes [m].
    pub position: Vector3<f64>,
    /// Propellant used [kg].
    pub propellant: f64,
}

impl ThrusterPulse {
    /// Mean torque about `centre_of_mass` (body axes [m]): (p − c) × F [N·m].
    pub fn torque_about(&self, centre_of_mass: &Vector3<f64>) -> Vector3<f64> {
        (self.position - centre_of_mass).cross(&self.force)
    }
}

/// A thruster.
#[derive(Debug, Clone)]
pub struct Thruster {
    config: ThrusterConfig,
    direction: Vector3<f64>,
    total_impulse: f64,
    total_propellant: f64,
    pulses: u64,
}

impl Thruster {
    /// Builds the thruster.
    ///
    /// # Errors
    /// Non-finite position or misalignment, a zero direction, or non-positive force, I_sp
    /// or g₀, or a negative minimum on-time or quantum.
    pub fn try_new(mut config: ThrusterConfig) -> Result<Self, PlantConfigError> {
        finite3("position", &config.position)?;
        config.direction = unit3("direction", &config.direction)?;
        finite3("misalignment", &config.misalignment)?;
        positive("force", config.force)?;
        positive("isp", config.isp)?;
        positive("g0", config.g0)?;
        non_negative("min_on_time", config.min_on_time)?;
        non_negative("on_time_quantum", config.on_time_quantum)?;
        let direction = Rotation3::new(config.misalignment) * config.direction;
        Ok(Self { config, direction, total_impulse: 0.0, total_propellant: 0.0, pulses: 0 })
    }

    /// Actual (misaligned) unit thrust direction, body axes.
    pub fn direction(&self) -> Vector3<f64> {
        self.direction
    }

    /// Sets the fault state.
    pub fn set_failure(&mut self, failure: ThrusterFailure) {
        self.config.failure = failure;
    }

    /// Total impulse delivered so far [N·s].
    pub fn total_impulse(&self) -> f64 {
        self.total_impulse
    }

    /// Total propellant used so far [kg].
    pub fn total_propellant(&self) -> f64 {
        self.total_propellant
    }

    /// Number of pulses fired.
    pub fn pulses(&self) -> u64 {
        self.pulses
    }

    /// The on-time the valve actually opens for a command of `command` [s] in a step of
    /// `dt` [s].
    pub fn actual_on_time(&self, command: f64, dt: f64) -> f64 {
        let c = &self.config;
        let dt = if dt.is_finite() { dt.max(0.0) } else { 0.0 };
        match c.failure {
            ThrusterFailure::StuckOn => dt,
            ThrusterFailure::StuckOff => 0.0,
            ThrusterFailure::Nominal => {
                let command = if command.is_finite() { command.clamp(0.0, dt) } else { 0.0 };
                let quantised = if c.on_time_quantum > 0.0 {
                    // The small epsilon keeps an exact multiple from rounding down.
                    (command / c.on_time_quantum + 1e-9).floor() * c.on_time_quantum
                } else {
                    command
                };
                if quantised < c.min_on_time || quantised <= 0.0 { 0.0 } else { quantised.min(dt) }
            }
        }
    }

    /// Fires for `command` [s] within a step of `dt` [s].
    pub fn fire(&mut self, command: f64, dt: f64) -> ThrusterPulse {
        let on_time = self.actual_on_time(command, dt);
        let c = &self.config;
        let impulse = self.direction * (c.force * on_time);
        let propellant = c.force * on_time / (c.g0 * c.isp);
        self.total_impulse += c.force * on_time;
        self.total_propellant += propellant;
        self.pulses += u64::from(on_time > 0.0);
        let force = if dt > 0.0 && dt.is_finite() { impulse / dt } else { Vector3::zeros() };
        ThrusterPulse { on_time, force, impulse, position: c.position, propellant }
    }
}
