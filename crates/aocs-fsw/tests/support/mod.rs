//! Configurations shared by the flight-software integration tests.
#![allow(dead_code, clippy::unwrap_used)]

use aocs_fsw::fsw::{Fsw, FswConfig};
use aocs_fsw::modes::{ModeId, ModeRules};

/// `c` with every mode it can fly enabled: the extra ones terminal, falling back to
/// `safe` on the rate limit of its first mode (a mode is kept when `Fsw::try_new` accepts
/// it, i.e. its actuators and sections are configured).
pub fn all_modes(mut c: FswConfig) -> FswConfig {
    let fallback = c.sequence.rules(c.sequence.initial);
    let fallback = ModeRules { max_rate: fallback.max_rate.or(Some(0.2)), ..fallback };
    for m in ModeId::ALL {
        let before = c.sequence.rules(m);
        if before.enabled {
            continue;
        }
        *c.sequence.rules_mut(m).unwrap() =
            ModeRules { enabled: true, terminal: true, transitions: [None; 4], timeout: None, ..fallback };
        if Fsw::try_new(c).is_err() {
            *c.sequence.rules_mut(m).unwrap() = before;
        }
    }
    c
}

/// The configurations the cases run: the three example missions as documented, and each
/// with every mode it can fly enabled (the three-axis one with an earth sensor fitted).
pub fn configs() -> Vec<FswConfig> {
    let mut three_axis = FswConfig::example_three_axis();
    three_axis.fitted_sensors.earth = true;
    let mut spinner = FswConfig::example_spinner();
    spinner.engine = FswConfig::example_geo().engine;
    vec![
        FswConfig::example_three_axis(),
        all_modes(three_axis),
        FswConfig::example_geo(),
        all_modes(FswConfig::example_geo()),
        FswConfig::example_spinner(),
        all_modes(spinner),
    ]
}
