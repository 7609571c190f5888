//! The configured mission sequence: per-mode transitions, timeouts and fault rules,
//! validated once at construction.

use super::{FaultFlags, Guard, ModeId, ModeProfile};
use crate::capacity::MAX_TRANSITIONS_PER_MODE;
use crate::error::{ConfigError, Problem, non_negative, positive};

/// A transition out of a mode: go to `to` once `guard` has held for `hold` \[s\].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Transition {
    /// Mode entered.
    pub to: ModeId,
    /// Condition.
    pub guard: Guard,
    /// Time the condition must hold without interruption \[s\].
    pub hold: f64,
}

/// A timeout: after `after` \[s\] in the mode, go to `fallback`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Timeout {
    /// Maximum time in the mode \[s\].
    pub after: f64,
    /// Mode entered when it expires.
    pub fallback: ModeId,
}

/// The rules of one mode.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ModeRules {
    /// Whether the mode is part of this mission's sequence.
    pub enabled: bool,
    /// A terminal mode needs no way out (e.g. `normal`, `fine_pointing`).
    pub terminal: bool,
    /// Transitions, evaluated in order; the first whose guard has held fires.
    pub transitions: [Option<Transition>; MAX_TRANSITIONS_PER_MODE],
    /// Watchdog on the mode's duration.
    pub timeout: Option<Timeout>,
    /// Attitude error above which the mode falls back to `safe` \[rad\].
    pub max_attitude_error: Option<f64>,
    /// Body rate above which the mode falls back to `safe` [rad/s].
    pub max_rate: Option<f64>,
    /// Faults that send this mode to `safe` once they persist for `fault_hold`.
    pub safe_on: FaultFlags,
    /// Persistence of a fault (or limit violation) before the fallback \[s\].
    pub fault_hold: f64,
    /// The methods the mode flies (law, attitude source, actuation).
    #[cfg_attr(feature = "serde", serde(default))]
    pub profile: ModeProfile,
}

impl ModeRules {
    /// Whether this mode has any automatic route to `safe`.
    fn falls_back_to_safe(&self) -> bool {
        !self.safe_on.is_empty() || self.max_attitude_error.is_some() || self.max_rate.is_some()
    }

    /// Modes this one can leave to automatically (transitions and the timeout).
    fn successors(&self) -> impl Iterator<Item = ModeId> + '_ {
        self.transitions.iter().flatten().map(|t| t.to).chain(self.timeout.map(|t| t.fallback))
    }

    fn validate(&self, enabled: &[bool; ModeId::COUNT]) -> Result<(), ConfigError> {
        let target_ok = |m: ModeId| enabled.get(m.index()).copied().unwrap_or(false);
        for t in self.transitions.iter().flatten() {
            t.guard.validate()?;
            non_negative("transition.hold", t.hold)?;
            if !target_ok(t.to) {
                return Err(ConfigError::new("transition.to", Problem::Inconsistent));
            }
        }
        if let Some(t) = self.timeout {
            positive("timeout.after", t.after)?;
            if !target_ok(t.fallback) {
                return Err(ConfigError::new("timeout.fallback", Problem::Inconsistent));
            }
        }
        if let Some(a) = self.max_attitude_error {
            positive("max_attitude_error", a)?;
        }
        if let Some(r) = self.max_rate {
            positive("max_rate", r)?;
        }
        non_negative("fault_hold", self.fault_hold)?;
        if !self.terminal && self.successors().next().is_none() {
            return Err(ConfigError::new("mode.transitions", Problem::TooFew));
        }
        Ok(())
    }
}

/// A mission sequence: the initial mode and the rules of every mode.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SequenceConfig {
    /// Mode at start-up.
    pub initial: ModeId,
    /// Rules, indexed by [`ModeId::index`].
    pub rules: [ModeRules; ModeId::COUNT],
}

impl Default for SequenceConfig {
    fn default() -> Self {
        Self { initial: ModeId::Standby, rules: [ModeRules::default(); ModeId::COUNT] }
    }
}

impl SequenceConfig {
    /// The rules of `mode`.
    pub fn rules(&self, mode: ModeId) -> ModeRules {
        self.rules.get(mode.index()).copied().unwrap_or_default()
    }

    /// Mutable rules of `mode`, for building a sequence.
    pub fn rules_mut(&mut self, mode: ModeId) -> Option<&mut ModeRules> {
        self.rules.get_mut(mode.index())
    }

    /// Whether `mode` is part of the sequence.
    pub fn is_enabled(&self, mode: ModeId) -> bool {
        self.rules(mode).enabled
    }

    /// Checks the sequence: every referenced mode exists (is enabled), every
    /// non-terminal mode has a way out, and `safe` is enabled and reachable from every
    /// mode through transitions, timeouts or fault fallbacks.
    ///
    /// # Errors
    /// The first inconsistency found, naming the field.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let enabled = self.rules.map(|r| r.enabled);
        if !self.is_enabled(self.initial) {
            return Err(ConfigError::new("sequence.initial", Problem::Inconsistent));
        }
        if !self.is_enabled(ModeId::Safe) {
            return Err(ConfigError::new("sequence.safe", Problem::TooFew));
        }
        for rules in self.rules.iter().filter(|r| r.enabled) {
            rules.validate(&enabled)?;
        }
        for mode in ModeId::ALL.iter().copied().filter(|&m| self.is_enabled(m)) {
            if !self.reaches_safe(mode) {
                return Err(ConfigError::new("sequence.safe_reachable", Problem::Inconsistent));
            }
        }
        Ok(())
    }

    /// Breadth-first search over automatic edges from `start` to `safe`.
    fn reaches_safe(&self, start: ModeId) -> bool {
        let mut seen = [false; ModeId::COUNT];
        let mut queue = [ModeId::Standby; ModeId::COUNT];
        let (mut head, mut tail) = (0, 0);
        let mut visit = |m: ModeId, queue: &mut [ModeId; ModeId::COUNT], tail: &mut usize| {
            if let Some(s) = seen.get_mut(m.index()).filter(|s| !**s) {
                *s = true;
                if let Some(slot) = queue.get_mut(*tail) {
                    *slot = m;
                    *tail += 1;
                }
            }
        };
        visit(start, &mut queue, &mut tail);
        while let Some(&mode) = queue.get(head).filter(|_| head < tail) {
            head += 1;
            let rules = self.rules(mode);
            if mode == ModeId::Safe || rules.falls_back_to_safe() {
                return true;
            }
            for next in rules.successors() {
                visit(next, &mut queue, &mut tail);
            }
        }
        false
    }
}
