//! The `[pass]` criteria (or `[ci.pass]` for the `[ci]` variant) in SI.

use super::units::{deg, rpm};
use crate::scenario::edge::{Pass, ScenarioFile};

/// The criteria of `s`'s full run, or of its `[ci]` variant when `ci` (the full run's
/// when it has none).
pub fn of(s: &ScenarioFile, ci: bool) -> Criteria {
    match (&s.ci, ci) {
        (Some(c), true) => Criteria::from(&c.pass),
        _ => Criteria::from(&s.pass),
    }
}

/// Settle time when `[pass]` gives no `settle_s` \[s\]: the time a mode's error
/// statistics wait after the target changes. Five minutes covers the large-angle
/// transients of the shipped scenarios' pointing laws (leo_rw_slew's fine pointing takes
/// about 200 s from a 92 deg target switch to 0.1 deg), so a mode's peak error is its
/// pointing once converged, not the switch.
pub const DEFAULT_SETTLE_S: f64 = 300.0;

/// Pass criteria, SI.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Criteria {
    /// Required final mode.
    pub final_mode: Option<String>,
    /// Modes to pass through in this order.
    pub mode_sequence: Option<Vec<String>>,
    /// Largest attitude error on any axis \[rad\] after `pointing_after` \[s\].
    pub max_pointing_error: Option<f64>,
    /// Start of the pointing window \[s\].
    pub pointing_after: f64,
    /// Time after each target change left out of the modes' error statistics \[s\].
    pub settle: f64,
    /// Largest final body rate magnitude [rad/s].
    pub max_final_rate: Option<f64>,
    /// Largest wheel speed [rad/s].
    pub max_wheel_speed: Option<f64>,
    /// Largest total thruster on-time \[s\].
    pub max_thruster_on_time: Option<f64>,
    /// Smallest angle between body +Z at the start and at the end \[rad\].
    pub min_spin_axis_travel: Option<f64>,
    /// Largest angle between body +Z at the start and at the end \[rad\].
    pub max_spin_axis_travel: Option<f64>,
}

impl From<&Pass> for Criteria {
    fn from(p: &Pass) -> Self {
        Self {
            final_mode: p.final_mode.clone(),
            mode_sequence: p.mode_sequence.clone(),
            max_pointing_error: p.max_pointing_error_deg.map(deg),
            pointing_after: p.pointing_after_s,
            settle: p.settle_s.unwrap_or(DEFAULT_SETTLE_S),
            max_final_rate: p.max_final_rate_deg_s.map(deg),
            max_wheel_speed: p.max_wheel_speed_rpm.map(rpm),
            max_thruster_on_time: p.max_thruster_on_time_s,
            min_spin_axis_travel: p.min_spin_axis_travel_deg.map(deg),
            max_spin_axis_travel: p.max_spin_axis_travel_deg.map(deg),
        }
    }
}
