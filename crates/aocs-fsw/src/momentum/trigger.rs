//! Hysteresis trigger for momentum unloading: start above a high threshold, stop below a
//! low one (so unloading does not chatter around a single threshold).

use crate::error::{ConfigError, Problem, positive};

/// Thresholds of the unloading trigger.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct UnloadTriggerConfig {
    /// Excess momentum above which unloading starts [N·m·s].
    pub start: f64,
    /// Excess momentum below which unloading stops [N·m·s]; `< start`.
    pub stop: f64,
}

/// Start/stop state of unloading.
#[derive(Debug, Clone)]
pub struct UnloadTrigger {
    config: UnloadTriggerConfig,
    active: bool,
}

impl UnloadTrigger {
    /// Checks the thresholds.
    ///
    /// # Errors
    /// `start` not finite or not positive; `stop` not finite, negative, or not below
    /// `start` ([`Problem::Inconsistent`]).
    pub fn try_new(config: UnloadTriggerConfig) -> Result<Self, ConfigError> {
        positive("start", config.start)?;
        crate::error::non_negative("stop", config.stop)?;
        if config.stop >= config.start {
            return Err(ConfigError::new("stop", Problem::Inconsistent));
        }
        Ok(Self { config, active: false })
    }

    /// Whether unloading is on.
    pub fn active(&self) -> bool {
        self.active
    }

    /// Updates with the magnitude of the excess momentum `excess` [N·m·s] and returns
    /// whether unloading is on. A non-finite input keeps the state.
    pub fn update(&mut self, excess: f64) -> bool {
        let e = libm::fabs(excess);
        if e > self.config.start {
            self.active = true;
        } else if e < self.config.stop {
            self.active = false;
        }
        self.active
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn starts_above_high_stops_below_low_and_holds_between() {
        let mut t = UnloadTrigger::try_new(UnloadTriggerConfig { start: 3.0, stop: 1.0 }).unwrap();
        let seq = [(2.0, false), (3.5, true), (2.0, true), (1.5, true), (0.5, false), (2.5, false), (-3.1, true)];
        for (x, expect) in seq {
            assert_eq!(t.update(x), expect, "excess {x}");
        }
        assert!(t.update(f64::NAN), "NaN keeps the state");
        assert_eq!(
            UnloadTrigger::try_new(UnloadTriggerConfig { start: 1.0, stop: 1.0 }).unwrap_err(),
            ConfigError::new("stop", Problem::Inconsistent)
        );
    }
}
