//! Pulse-width pulse-frequency (PWPF) modulator (Sidi §9.3.2, Eqs. 9.3.1-9.3.10).
//!
//! `e = In - U_m y`, first-order filter `τ V̇ + V = K e` (Eq. 9.3.2), Schmitt trigger:
//! `y` goes to ±1 when `|V|` reaches `U_on` and back to 0 when it falls to `U_off`
//! (the two-sided trigger of common practice). The output `U_m y` is the thruster
//! command. Between switches `In` and `y` are constant, so the filter follows its
//! analytic solution `V(t) = V_∞ + (V(0) - V_∞) e^(-t/τ)`, `V_∞ = K e` (Eq. 9.3.4), and
//! each switching time is the exact crossing of that solution with the threshold, however
//! long the step: no fine time steps are needed. At a crossing the filter is set to the
//! threshold it reached, so that with the input held the on- and off-phases of a step
//! repeat bit for bit and their durations (a `log` each) are computed once.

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
    step_decay: StepDecay,
    /// The last on-phase and off-phase crossing ratios and their durations.
    on_phase: PhaseTime,
    off_phase: PhaseTime,
}

/// `τ ln(ratio)` \[s\] kept for the last `ratio` of one phase of the trigger.
#[derive(Debug, Clone, Copy)]
struct PhaseTime {
    ratio: f64,
    time: f64,
}

/// The filter's decay over a whole step, kept while the step length stays the same
/// (the flight software's fixed period): `e^(-Δt/τ)` and the crossing ratio beyond
/// which no switch falls inside the step, so that a step without a switch needs
/// neither `exp` nor `log`.
#[derive(Debug, Clone, Copy)]
struct StepDecay {
    /// The step `Δt` \[s\] (NaN before the first step).
    dt: f64,
    /// `e^(-Δt/τ)`, as [`Pwpf::step`] computes it for any coast.
    decay: f64,
    /// `e^(Δt/τ) (1 + 10⁻⁹)`: a ratio above it has `τ ln(ratio) > Δt` however
    /// `exp` and `log` round (their errors are about 10⁻¹⁶), so the switch is not in the
    /// step.
    no_switch_ratio: f64,
}

impl StepDecay {
    const NONE: Self = Self { dt: f64::NAN, decay: f64::NAN, no_switch_ratio: f64::NAN };

    fn of(dt: f64, time_constant: f64) -> Self {
        let no_switch_ratio = libm::exp(dt / time_constant) * (1.0 + 1e-9);
        Self { dt, decay: libm::exp(-dt / time_constant), no_switch_ratio }
    }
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
        let phase = PhaseTime { ratio: f64::NAN, time: f64::NAN };
        Ok(Self { config, filter: 0.0, state: 0, step_decay: StepDecay::NONE, on_phase: phase, off_phase: phase })
    }

    /// Returns the filter and the trigger to rest (`V = 0`, off), as constructed.
    pub fn reset(&mut self) {
        (self.filter, self.state) = (0.0, 0);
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
        self.crossing(input).map(|(ratio, _)| switch_time(ratio, self.config.time_constant))
    }

    /// The next crossing for a constant `input` (`None` if the trigger never switches):
    /// `(V − V_∞) / (threshold − V_∞)`, the switch `τ ln(ratio)` away, and the signed
    /// threshold.
    fn crossing(&self, input: f64) -> Option<(f64, f64)> {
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
        Some(((v - target) / (threshold - target), threshold))
    }

    /// [`switch_time`] of `ratio`, kept per phase of the trigger.
    fn phase_time(&mut self, ratio: f64) -> f64 {
        let phase = if self.state == 0 { &mut self.off_phase } else { &mut self.on_phase };
        if phase.ratio.to_bits() != ratio.to_bits() {
            *phase = PhaseTime { ratio, time: switch_time(ratio, self.config.time_constant) };
        }
        phase.time
    }

    fn advance(&mut self, input: f64, dt: f64) {
        let c = &self.config;
        let target = c.gain * (input - c.u_max * f64::from(self.state));
        let decay = if dt == self.step_decay.dt { self.step_decay.decay } else { libm::exp(-dt / c.time_constant) };
        self.filter = target + (self.filter - target) * decay;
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
        if dt != self.step_decay.dt {
            self.step_decay = StepDecay::of(dt, self.config.time_constant);
        }
        let mut out = PwpfOutput::default();
        let mut remaining = dt;
        loop {
            // `remaining <= dt`: a ratio past the whole step's is not inside the rest.
            let due = self.crossing(input).filter(|(r, _)| *r <= self.step_decay.no_switch_ratio);
            match due.map(|(r, threshold)| (self.phase_time(r), threshold)).filter(|(t, _)| *t <= remaining) {
                Some((t, threshold)) if out.switches < MAX_SWITCHES_PER_STEP => {
                    // V(t) = threshold (Eq. 9.3.4 at the crossing); a ratio <= 1 is a
                    // filter already past it, held.
                    if t > 0.0 {
                        self.filter = threshold;
                    }
                    out.on_time += t * f64::from(self.state);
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

/// Time \[s\] to a crossing of ratio `ratio` with the time constant `time_constant`
/// \[s\]: `τ ln(ratio)`, zero for a filter already at or past the threshold.
fn switch_time(ratio: f64, time_constant: f64) -> f64 {
    if ratio <= 1.0 { 0.0 } else { time_constant * libm::log(ratio) }
}

#[cfg(test)]
mod tests;
