//! Unit conversions at the edge: the only place degrees, rpm and arcseconds become SI.

use aocs_fsw::attitude::{EulerAngles, EulerSequence, Quaternion};

/// Gravity of the specific-impulse definition, the same for the plant's propellant
/// flow and the flight software's burn model [m/s²].
pub const STANDARD_GRAVITY_M_S2: f64 = 9.81;

/// Mean motion `n = √(μ/a³)` of an orbit of semi-major axis `a` \[m\] about the plant's
/// earth [rad/s].
pub fn mean_motion(a: f64) -> f64 {
    (aocs_plant::orbit::CentralBody::SIDI.mu / a.powi(3)).sqrt()
}

/// Degrees to radians.
pub fn deg(v: f64) -> f64 {
    v.to_radians()
}

/// Revolutions per minute to rad/s.
pub fn rpm(v: f64) -> f64 {
    v * core::f64::consts::TAU / 60.0
}

/// rad/s to revolutions per minute (for the summary's rpm keys).
pub fn to_rpm(v: f64) -> f64 {
    v * 60.0 / core::f64::consts::TAU
}

/// Arcseconds to radians.
pub fn arcsec(v: f64) -> f64 {
    (v / 3600.0).to_radians()
}

/// Degrees per root hour (an angle random walk) to rad/√s: 1 deg/√h = (π/180)/60 rad/√s.
pub fn deg_per_rt_h(v: f64) -> f64 {
    deg(v) / 60.0
}

/// Degrees per hour (a drift rate) to rad/s.
pub fn deg_per_h(v: f64) -> f64 {
    deg(v) / 3600.0
}

/// Degrees per hour per root hour (a rate random walk) to rad/s^1.5:
/// 1 deg/h/√h = (π/180)/(3600·60) rad/s^1.5.
pub fn deg_per_h_rt_h(v: f64) -> f64 {
    deg_per_h(v) / 60.0
}

/// Parts per million to a ratio [-].
pub fn ppm(v: f64) -> f64 {
    v * 1e-6
}

/// Nanotesla to tesla.
pub fn nanotesla(v: f64) -> f64 {
    v * 1e-9
}

/// The quaternion (body from inertial) of roll, pitch, yaw \[rad\] in the 3-2-1 sequence.
pub fn quaternion_321(euler: [f64; 3]) -> Quaternion {
    quaternion_euler(euler, EulerSequence::S321)
}

/// The quaternion (body from reference) of the angles about X, Y, Z (roll, pitch, yaw)
/// \[rad\] applied in `sequence` (Sidi §A.3).
pub fn quaternion_euler(euler: [f64; 3], sequence: EulerSequence) -> Quaternion {
    let [roll, pitch, yaw] = euler;
    EulerAngles { roll, pitch, yaw }.dcm(sequence).to_quaternion()
}
