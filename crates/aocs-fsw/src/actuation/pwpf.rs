//! Pulse-width pulse-frequency (PWPF) modulator (Sidi §9.3.2, Eqs. 9.3.1-9.3.10).
//!
//! `e = In - U_m y`, first-order filter `τ V̇ + V = K e` (Eq. 9.3.2), Schmitt trigger:
//! `y` goes to ±1 when `|V|` reaches `U_on` and back to 0 when it falls to `U_off`
//! (the two-sided trigger of common practice). The output `U_m y` is the thruster
//! command. Between switches `In` and `y` are constant, so the filter follows its
//! analytic solution `V(t) = V_∞ + (V(0) - V_∞) e^(-t/τ)`, `V_∞ = K e` (Eq. 9.3.4), and
//! each switching time is the exact crossing of that solution with the threshold, however
//! long the step: no fine time steps are needed.

use crate::error::{ConfigError, Problem, non_negative, positive};

/// Most switches resolved inside one step; beyond it the rest of the step is advanced
/// without switching and flagged.
pub const MAX_SWITCHES_PER_STEP: usize = 64;

/// PWPF parameters (the book's K, τ, U_on, U_off, U_m).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PwpfConfig {
    /// Filter gain `K` [-] (per unit of the input).
    pub gain: f64,
    /// Filter time constant `τ` \[s\].
    pub time_constant: f64,
    /// Trigger on-threshold `U_on` [input units].
    pub u_on: f64,
    /// Trigger off-threshold `U_off`, `0 <= U_off < U_on` [input units].
    pub u_off: f64,
    /// Output level `U_m` fed back while firing [input units].
    pub u_max: f64,
}

impl PwpfConfig {
    /// The integrating modulator of the momentum-bias loops: `K/τ = 1 /s` with
    /// τ = 10⁶ s makes the filter the integral of the impulse error; it fires one `bit`
    /// [N·m·s] of a `torque` [N·m] thruster at a time (the modulators of
    /// `fsw::MomentumWheelConfig::modulator`).
    pub const fn impulse_bit(bit: f64, torque: f64) -> Self {
        Self { gain: 1.0e6, time_constant: 1.0e6, u_on: bit, u_off: 0.0, u_max: torque }
    }
}

/// Output of one modulator step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[must_use]
pub struct PwpfOutput {
    /// Signed firing time inside the step \[s\]: positive for the `+` thruster, negative for
    /// the `-` one (a step may contain both).
    pub on_time: f64,
    /// Trigger state at the end of the step, -1, 0 or +1.
    pub state: i8,
    /// Number of switches inside the step.
    pub switches: usize,
    /// The input or the step was not usable (state held), or more than
    /// [`MAX_SWITCHES_PER_STEP`] switches were due.
    pub invalid: bool,
}

/// PWPF modulator with exact switching.
#[derive(Debug, Clone)]
pub struct Pwpf {
    config: PwpfConfig,
    filter: f64,
    state: i8,
}

impl Pwpf {
    /// Checks the parameters.
    ///
    /// # Errors
    /// `gain`, `time_constant`, `u_on`, `u_max` not positive; `u_off` negative or not
    /// below `u_on` ([`Problem::Inconsistent`]).
    pub fn try_new(config: PwpfConfig) -> Result<Self, ConfigError> {
        positive("gain", config.gain)?;
        positive("time_constant", config.time_constant)?;
        positive("u_on", config.u_on)?;
        positive("u_max", config.u_max)?;
        if non_negative("u_off", config.u_off)? >= config.u_on {
            return Err(ConfigError::new("u_off", Problem::Inconsistent));
        }
        Ok(Self { config, filter: 0.0, state: 0 })
    }

    /// Smallest input that ever fires, `U_on/K` (Eq. 9.3.1) [input units].
    pub fn dead_zone(&self) -> f64 {
        self.config.u_on / self.config.gain
    }

    /// Input at and above which the thruster, once on, never switches off,
    /// `U_m + U_off/K` [input units].
    pub fn saturation_input(&self) -> f64 {
        self.config.u_max + self.config.u_off / self.config.gain
    }

    /// Filter output `V` [input units] and trigger state.
    pub fn state(&self) -> (f64, i8) {
        (self.filter, self.state)
    }

    /// Time \[s\] until the next switch for a constant input `input`, from the analytic
    /// filter solution; `None` if the trigger never switches.
    pub fn time_to_switch(&self, input: f64) -> Option<f64> {
        let c = &self.config;
        let target = c.gain * (input - c.u_max * f64::from(self.state));
        let v = self.filter;
        // Signed threshold to cross and the side it is approached from.
        let threshold = match self.state {
            0 if target > c.u_on => c.u_on,
            0 if target < -c.u_on => -c.u_on,
            0 => return None,
            s => {
                let off = c.u_off * f64::from(s);
                if (target - off) * f64::from(s) >= 0.0 {
                    return None;
                }
                off
            }
        };
        let ratio = (v - target) / (threshold - target);
        Some(if ratio <= 1.0 { 0.0 } else { c.time_constant * libm::log(ratio) })
    }

    fn advance(&mut self, input: f64, dt: f64) {
        let c = &self.config;
        let target = c.gain * (input - c.u_max * f64::from(self.state));
        self.filter = target + (self.filter - target) * libm::exp(-dt / c.time_constant);
    }

    fn coast(&mut self, input: f64, dt: f64, out: &mut PwpfOutput) {
        self.advance(input, dt);
        out.on_time += dt * f64::from(self.state);
    }

    fn toggle(&mut self) {
        self.state = if self.state != 0 {
            0
        } else if self.filter > 0.0 {
            1
        } else {
            -1
        };
    }

    /// Advances the modulator by `dt` \[s\] with the input `input` held constant, switching
    /// at the exact crossings.
    pub fn step(&mut self, input: f64, dt: f64) -> PwpfOutput {
        if !(input.is_finite() && dt.is_finite() && dt >= 0.0) {
            return PwpfOutput { state: self.state, invalid: true, ..PwpfOutput::default() };
        }
        let mut out = PwpfOutput::default();
        let mut remaining = dt;
        loop {
            match self.time_to_switch(input).filter(|t| *t <= remaining) {
                Some(t) if out.switches < MAX_SWITCHES_PER_STEP => {
                    self.coast(input, t, &mut out);
                    remaining -= t;
                    self.toggle();
                    out.switches += 1;
                }
                due => {
                    out.invalid = due.is_some();
                    self.coast(input, remaining, &mut out);
                    break;
                }
            }
        }
        out.state = self.state;
        out
    }
}

#[cfg(test)]
mod tests;
