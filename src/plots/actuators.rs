//! Thruster and magnetic-torquer command plots (`/fsw/commands`).
//!
//! Both are sampled at the log rate: a firing or a dipole command in an FSW cycle that
//! was not logged does not appear (the summary's on-time totals count every cycle).

use super::chart::{Panel, figure};
use super::data::RunData;

/// Value-axis label of the thruster plot.
pub const ON_TIME_LABEL: &str = "on-time per FSW cycle [ms]";
/// Value-axis label of the torquer plot.
pub const DIPOLE_LABEL: &str = "commanded dipole [A·m²]";

/// Thruster on-time of each thruster in the logged cycles.
///
/// # Errors
/// A plotting failure.
pub fn thrusters(title: &str, data: &RunData) -> Result<String, String> {
    let panel = Panel {
        y_label: ON_TIME_LABEL,
        series: &data.thruster_on_time_ms,
        log_abs: false,
        empty_note: "no thrusters in this run",
    };
    figure(&format!("{title}: thruster firings"), data.end_time, &[panel])
}

/// Commanded torquer dipole, body axes.
///
/// # Errors
/// A plotting failure.
pub fn torquers(title: &str, data: &RunData) -> Result<String, String> {
    let panel = Panel {
        y_label: DIPOLE_LABEL,
        series: &data.dipole_am2,
        log_abs: false,
        empty_note: "no torquer commands logged",
    };
    figure(&format!("{title}: magnetic torquers"), data.end_time, &[panel])
}
