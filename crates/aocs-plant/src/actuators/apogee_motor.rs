//! Apogee boost motor (Sidi §6.2, C.2, Table C.2.2): thrust and propellant over a burn.
//!
//! A solid motor burns at constant thrust from ignition until its propellant is gone and
//! cannot be stopped; a liquid apogee engine fires while commanded and can restart. The
//! mass flow is F/(g₀ I_sp) (Eq. C.2.1), so the total impulse is m_p g₀ I_sp. The thrust
//! direction and the misalignment torque are the engine geometry
//! (`environment::Engine`, Sidi Eq. 6.2.1): multiply its unit direction by
//! [`BurnOutput::thrust`].

use crate::error::{PlantConfigError, non_negative, positive};

/// Solid or liquid motor.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MotorKind {
    /// Burns to depletion once ignited.
    Solid,
    /// Fires while commanded.
    Liquid,
}

/// Configuration of an [`ApogeeMotor`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ApogeeMotorConfig {
    /// Thrust while burning [N].
    pub thrust: f64,
    /// Specific impulse [s] (solid 285-300 s, Table C.2.2; biprop ≈ 320 s).
    pub isp: f64,
    /// Gravity of the I_sp definition [m/s²].
    pub g0: f64,
    /// Propellant loaded [kg].
    pub propellant: f64,
    /// Solid or liquid.
    pub kind: MotorKind,
}

/// What the motor delivered over one step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BurnOutput {
    /// Mean thrust over the step [N].
    pub thrust: f64,
    /// Time burning within the step [s].
    pub burn_time: f64,
    /// Impulse [N·s].
    pub impulse: f64,
    /// Propellant used [kg].
    pub propellant: f64,
}

/// An apogee boost motor.
#[derive(Debug, Clone)]
pub struct ApogeeMotor {
    config: ApogeeMotorConfig,
    remaining: f64,
    ignited: bool,
}

impl ApogeeMotor {
    /// Builds the motor.
    ///
    /// # Errors
    /// Non-positive thrust, I_sp or g₀; negative propellant.
    pub fn try_new(config: ApogeeMotorConfig) -> Result<Self, PlantConfigError> {
        positive("thrust", config.thrust)?;
        positive("isp", config.isp)?;
        positive("g0", config.g0)?;
        non_negative("propellant", config.propellant)?;
        Ok(Self { config, remaining: config.propellant, ignited: false })
    }

    /// Propellant left [kg].
    pub fn remaining_propellant(&self) -> f64 {
        self.remaining
    }

    /// Mass flow while burning F/(g₀ I_sp) [kg/s].
    pub fn mass_flow(&self) -> f64 {
        self.config.thrust / (self.config.g0 * self.config.isp)
    }

    /// True while a solid motor is burning or after a liquid engine was commanded on.
    pub fn ignited(&self) -> bool {
        self.ignited
    }

    /// Advances one step of `dt` [s] with the fire command `fire`.
    pub fn step(&mut self, fire: bool, dt: f64) -> BurnOutput {
        if !(dt.is_finite() && dt > 0.0) {
            return BurnOutput::default();
        }
        self.ignited = match self.config.kind {
            MotorKind::Solid => self.ignited || fire,
            MotorKind::Liquid => fire,
        };
        if !self.ignited || self.remaining <= 0.0 {
            return BurnOutput::default();
        }
        let burn_time = dt.min(self.remaining / self.mass_flow());
        let propellant = (self.mass_flow() * burn_time).min(self.remaining);
        self.remaining -= propellant;
        let impulse = self.config.thrust * burn_time;
        BurnOutput { thrust: impulse / dt, burn_time, impulse, propellant }
    }
}
