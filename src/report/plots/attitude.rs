//! Attitude plots: the error per axis (linear, and |error| on a log axis to read fine
//! pointing and convergence) over the attitude itself against its target, where a slew
//! shows as the angles moving from one target to the next; and the true body rates.

use super::chart::{Panel, figure};
use super::data::RunData;

/// Value-axis label of the attitude error panel.
pub const ERROR_LABEL: &str = "attitude error [deg]";
/// Value-axis label of the log panel.
pub const ABS_ERROR_LABEL: &str = "|attitude error| [deg]";
/// Value-axis label of the attitude panel.
pub const ATTITUDE_LABEL: &str = "attitude, 3-2-1 Euler angles [deg]";
/// Value-axis label of the body-rate plot.
pub const RATE_LABEL: &str = "body rate [deg/s]";

/// Roll, pitch and yaw error of the flight software's target frame against the true
/// attitude (`/truth/attitude_error`, Sidi Eq. 7.2.13), linear and log of |error|, and
/// the true attitude's Euler angles over the target's.
///
/// # Errors
/// A plotting failure.
pub fn attitude_error(title: &str, data: &RunData) -> Result<String, String> {
    let series = &data.attitude_error_deg;
    let note = "no attitude error logged";
    figure(
        &format!("{title}: attitude error"),
        data.end_time,
        &[
            Panel { y_label: ERROR_LABEL, series, log_abs: false, empty_note: note },
            Panel { y_label: ABS_ERROR_LABEL, series, log_abs: true, empty_note: note },
            Panel {
                y_label: ATTITUDE_LABEL,
                series: &data.attitude_deg,
                log_abs: false,
                empty_note: "no attitude logged",
            },
        ],
    )
}

/// True body rate relative to inertial, body axes (`/truth/attitude`).
///
/// # Errors
/// A plotting failure.
pub fn body_rate(title: &str, data: &RunData) -> Result<String, String> {
    let panel =
        Panel { y_label: RATE_LABEL, series: &data.body_rate_deg_s, log_abs: false, empty_note: "no attitude logged" };
    figure(&format!("{title}: body rate"), data.end_time, &[panel])
}
