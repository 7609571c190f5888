//! Pulse-width modulation of a sampled torque command into one thruster pulse per sample
//! (Sidi §9.4, Eqs. 9.4.4, 9.4.6, 9.4.12-9.4.15).
//!
//! The control network output `tor` at each sample becomes a pulse of width `tp` at the
//! thruster torque level `F Δ`, fired from the start of the sample. Two widths are
//! offered:
//!
//! - [`PwmLaw::MomentumMatched`] (Eq. 9.4.6, the default and the book's recommendation):
//!   `tp = T_sam tor / (F Δ)`, the momentum a zero-order hold of `tor` would deliver, so
//!   the steady-state error to a disturbance `D` is `D / K` whatever the sample time
//!   (Eqs. 9.4.7-9.4.8);
//! - [`PwmLaw::UnitImpulse`] (Eq. 9.4.4): `tp = tor / (F Δ)` with `tor` read as an
//!   impulse of weight `tor · 1 s`, the impulse model of Eq. 9.4.1, whose steady-state
//!   error `D T_sam / K` depends on the sample time (Eq. 9.4.2, Table 9.4.1).
//!
//! Widths are limited to the sample and pulses shorter than the minimum on-time are not
//! fired (the minimum impulse bit sets the smallest correctable error, Eq. 9.4.15).

use crate::error::{ConfigError, Problem, non_negative, positive};

/// How the pulse width is computed from the torque command.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[repr(u8)]
pub enum PwmLaw {
    /// `tp = T_sam tor / (F Δ)` (Eq. 9.4.6).
    #[default]
    MomentumMatched = 0,
    /// `tp = tor / (F Δ)` with `tor` an impulse of weight `tor · 1 s` (Eq. 9.4.4).
    UnitImpulse = 1,
}

/// PWM configuration for one axis.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PwmConfig {
    /// Thruster torque level `F Δ` about the axis [N·m].
    pub torque_level: f64,
    /// Sample time `T_sam` \[s\].
    pub sample_time: f64,
    /// Minimum pulse width `tp_min` \[s\], `<= sample_time`.
    pub min_pulse: f64,
    /// Width law.
    pub law: PwmLaw,
}

/// One sample's pulse.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PwmPulse {
    /// Signed pulse width \[s\]: positive fires the `+` thruster of the axis, negative the
    /// `-` one; `|width| <= T_sam`.
    pub width: f64,
    /// The width was limited to the sample.
    pub saturated: bool,
    /// The command was not finite: no pulse.
    pub input_invalid: bool,
}

/// Single-axis pulse-width modulator.
#[derive(Debug, Clone)]
pub struct Pwm {
    config: PwmConfig,
}

impl Pwm {
    /// Checks the configuration.
    ///
    /// # Errors
    /// `torque_level`, `sample_time` not positive; `min_pulse` negative or above
    /// `sample_time` ([`Problem::Inconsistent`]).
    pub fn try_new(config: PwmConfig) -> Result<Self, ConfigError> {
        positive("torque_level", config.torque_level)?;
        positive("sample_time", config.sample_time)?;
        if non_negative("min_pulse", config.min_pulse)? > config.sample_time {
            return Err(ConfigError::new("min_pulse", Problem::Inconsistent));
        }
        Ok(Self { config })
    }

    /// Minimum torque impulse bit `MTIB = F Δ tp_min` [N·m·s].
    pub fn minimum_impulse(&self) -> f64 {
        self.config.torque_level * self.config.min_pulse
    }

    /// Smallest attitude error that fires a pulse through a position gain `k` [N·m/rad]:
    /// `e_min = MTIB / (T_sam K)` \[rad\] (Eq. 9.4.15, for the momentum-matched law; the
    /// unit-impulse law reads the command as an impulse over 1 s, `e_min = MTIB / (1 s · K)`).
    pub fn minimum_error(&self, k: f64) -> f64 {
        self.minimum_impulse() / (self.impulse_period() * k)
    }

    /// Time over which a torque command is converted to momentum [s]: `T_sam` for the
    /// momentum-matched law, 1 s for the unit-impulse law.
    fn impulse_period(&self) -> f64 {
        match self.config.law {
            PwmLaw::MomentumMatched => self.config.sample_time,
            PwmLaw::UnitImpulse => 1.0,
        }
    }

    /// Pulse for the torque command `torque` [N·m] of this sample.
    pub fn step(&self, torque: f64) -> PwmPulse {
        if !torque.is_finite() {
            return PwmPulse { input_invalid: true, ..PwmPulse::default() };
        }
        let c = &self.config;
        let width = libm::fabs(torque) * self.impulse_period() / c.torque_level;
        let saturated = width > c.sample_time;
        let width = if width < c.min_pulse { 0.0 } else { width.min(c.sample_time) };
        PwmPulse { width: libm::copysign(width, torque), saturated, input_invalid: false }
    }
}

#[cfg(test)]
mod tests;
