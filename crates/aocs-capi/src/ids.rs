//! Enumeration codes. Every code is a fixed-width integer with `#define`d values (never
//! a C `enum` field), so that any value a C caller writes is a defined input: an unknown
//! code is rejected, never undefined behaviour.

use aocs_fsw::events::{Rejection, TransitionCause};
use aocs_fsw::{EventKind, Fault, ModeId};
use core::ffi::CStr;

/// A flight-software mode (the Rust `ModeId` discriminant, a telemetry value that never
/// changes). The geostationary sequence of Sidi §1.2 / Table 1.1 runs standby,
/// rate damping, sun acquisition, sun pointing, gyro calibration, earth acquisition,
/// apogee boost, GEO earth acquisition, wheel run-up, station keeping and normal;
/// safe is the fault fallback.
pub type aocs_mode = u8;
/// AOCS off (on the launcher, or waiting): no actuator commands.
pub const AOCS_MODE_STANDBY: aocs_mode = 0;
/// Body-rate damping after separation (gyros and thrusters, or B-dot and wheels).
pub const AOCS_MODE_RATE_DAMPING: aocs_mode = 1;
/// Bring -X_B to the sun (Table 1.1 event 5).
pub const AOCS_MODE_SUN_ACQUISITION: aocs_mode = 2;
/// Sun pointing with a slow roll about the sun line (Table 1.1 event 6).
pub const AOCS_MODE_SUN_POINTING: aocs_mode = 3;
/// Gyro calibration against sun and earth sensors (Table 1.1 events 9-10).
pub const AOCS_MODE_GYRO_CALIBRATION: aocs_mode = 4;
/// Point +Z_B to the earth in the apogee-boost attitude (Table 1.1 event 11).
pub const AOCS_MODE_EARTH_ACQUISITION: aocs_mode = 5;
/// Hold attitude with modulated thrusters during the apogee burn (events 13-14).
pub const AOCS_MODE_APOGEE_BOOST: aocs_mode = 6;
/// Spin up about Z_B for a spin-stabilised burn (Sidi §6.2).
pub const AOCS_MODE_SPIN_UP: aocs_mode = 7;
/// Spin-stabilised delta-V burn with active nutation control (Sidi §6.3).
pub const AOCS_MODE_SPIN_DELTA_V: aocs_mode = 8;
/// Despin (Sidi §6.5).
pub const AOCS_MODE_DESPIN: aocs_mode = 9;
/// Denutation after despin (Sidi §6.5).
pub const AOCS_MODE_DENUTATION: aocs_mode = 10;
/// Earth pointing in GEO: +Z_B to the earth, Y_B normal to the orbit (event 31).
pub const AOCS_MODE_GEO_EARTH_ACQUISITION: aocs_mode = 11;
/// Momentum-wheel run-up to the nominal bias (events 33-34).
pub const AOCS_MODE_WHEEL_RUN_UP: aocs_mode = 12;
/// Station keeping (event 35).
pub const AOCS_MODE_STATION_KEEPING: aocs_mode = 13;
/// Normal mode: pitch by the momentum wheel, roll/yaw by WHECON (Sidi §8.3.2).
pub const AOCS_MODE_NORMAL: aocs_mode = 14;
/// Three-axis fine pointing with the quaternion law (Sidi Eq. 7.2.15) and wheels.
pub const AOCS_MODE_FINE_POINTING: aocs_mode = 15;
/// Large-angle slew (time-optimal, Sidi §7.6, or profiled).
pub const AOCS_MODE_SLEW: aocs_mode = 16;
/// Precession of a spinning spacecraft by gas-jet kicks (Reasenberg TM98-05).
pub const AOCS_MODE_SPIN_PRECESSION: aocs_mode = 17;
/// Fault fallback: sun pointing on coarse sensors.
pub const AOCS_MODE_SAFE: aocs_mode = 18;

/// A fault: its bit number in the `faults` words (`faults >> AOCS_FAULT_X & 1`).
pub type aocs_fault = u8;
/// A sensor reported valid data that was not finite, or the frame time was not finite.
pub const AOCS_FAULT_NON_FINITE_INPUT: aocs_fault = 0;
/// The frame time did not advance (stale frame or time going backwards).
pub const AOCS_FAULT_TIME_NOT_ADVANCING: aocs_fault = 1;
/// Gyro invalid.
pub const AOCS_FAULT_GYRO_INVALID: aocs_fault = 2;
/// Star tracker invalid (outage).
pub const AOCS_FAULT_STAR_TRACKER_INVALID: aocs_fault = 3;
/// Sun lost by the sun sensors (not in a predicted eclipse).
pub const AOCS_FAULT_SUN_LOST: aocs_fault = 4;
/// Earth sensor invalid.
pub const AOCS_FAULT_EARTH_LOST: aocs_fault = 5;
/// Magnetometer invalid.
pub const AOCS_FAULT_MAGNETOMETER_INVALID: aocs_fault = 6;
/// A wheel tachometer invalid.
pub const AOCS_FAULT_WHEEL_INVALID: aocs_fault = 7;
/// Attitude error beyond the mode's limit.
pub const AOCS_FAULT_ATTITUDE_LIMIT: aocs_fault = 8;
/// Body rate beyond the mode's limit.
pub const AOCS_FAULT_RATE_LIMIT: aocs_fault = 9;
/// A mode outlived its timeout.
pub const AOCS_FAULT_MODE_TIMEOUT: aocs_fault = 10;
/// Navigation data invalid.
pub const AOCS_FAULT_NAVIGATION_INVALID: aocs_fault = 11;
/// The frame time jumped forward by more than `input_limits.max_time_step` periods.
pub const AOCS_FAULT_TIME_JUMP: aocs_fault = 12;
/// Gyro rate disagrees with the star tracker (bias jump): the bias was re-estimated.
pub const AOCS_FAULT_GYRO_DISAGREEMENT: aocs_fault = 13;
/// No valid gyro reading for longer than allowed.
pub const AOCS_FAULT_GYRO_DROPOUT: aocs_fault = 14;
/// No valid star-tracker reading for longer than allowed.
pub const AOCS_FAULT_STAR_TRACKER_DROPOUT: aocs_fault = 15;
/// No valid sun-sensor reading outside eclipse for longer than allowed.
pub const AOCS_FAULT_SUN_DROPOUT: aocs_fault = 16;
/// No valid earth-sensor reading for longer than allowed.
pub const AOCS_FAULT_EARTH_DROPOUT: aocs_fault = 17;
/// No valid magnetometer reading for longer than allowed.
pub const AOCS_FAULT_MAGNETOMETER_DROPOUT: aocs_fault = 18;
/// A wheel was found failed and isolated (until the ground declares it healthy).
pub const AOCS_FAULT_WHEEL_FAILURE: aocs_fault = 19;
/// The estimator rejected a valid star tracker too long and was re-initialised.
pub const AOCS_FAULT_STAR_TRACKER_REJECTED: aocs_fault = 20;
/// The thrusters' torque disagreed with the measured body acceleration: the branch
/// was isolated and the redundant one selected (Sidi §1.2.1).
pub const AOCS_FAULT_THRUSTER_FAILURE: aocs_fault = 21;
/// The failed wheel is locked (its speed read zero when found), where a wheel whose
/// drive failed coasts on.
pub const AOCS_FAULT_WHEEL_STUCK: aocs_fault = 22;
/// Number of faults (bits 0 ..= 22 of a `faults` word).
pub const AOCS_FAULT_COUNT: usize = 23;

/// A sensor a transition guard can test (`AOCS_GUARD_SENSOR_VALID`).
pub type aocs_sensor = u8;
/// Rate gyro.
pub const AOCS_SENSOR_GYRO: aocs_sensor = 0;
/// Star tracker.
pub const AOCS_SENSOR_STAR_TRACKER: aocs_sensor = 1;
/// Fine sun sensor.
pub const AOCS_SENSOR_SUN: aocs_sensor = 2;
/// Coarse sun sensors.
pub const AOCS_SENSOR_COARSE_SUN: aocs_sensor = 3;
/// Infrared earth sensor.
pub const AOCS_SENSOR_EARTH: aocs_sensor = 4;
/// Magnetometer.
pub const AOCS_SENSOR_MAGNETOMETER: aocs_sensor = 5;

/// One of the two thruster sets (Sidi §1.2.1).
pub type aocs_thruster_branch = u8;
/// Set A, flown from start-up.
pub const AOCS_BRANCH_PRIMARY: aocs_thruster_branch = 0;
/// Set B, flown once set A is isolated.
pub const AOCS_BRANCH_REDUNDANT: aocs_thruster_branch = 1;

/// What an `aocs_event` reports.
pub type aocs_event_kind = u8;
/// The mode manager changed mode: `from_mode`, `to_mode`, `cause` (and `guard` or `fault`).
pub const AOCS_EVENT_MODE_TRANSITION: aocs_event_kind = 0;
/// A fault was raised (rising edge): `fault`.
pub const AOCS_EVENT_FAULT_RAISED: aocs_event_kind = 1;
/// A fault cleared (falling edge): `fault`.
pub const AOCS_EVENT_FAULT_CLEARED: aocs_event_kind = 2;
/// A fault detector tripped: `fault`, `unit`, `measured` and `threshold`.
pub const AOCS_EVENT_FAULT_DETECTED: aocs_event_kind = 3;
/// A telecommand was accepted.
pub const AOCS_EVENT_TELECOMMAND_ACCEPTED: aocs_event_kind = 4;
/// A telecommand was rejected and changed nothing: `rejection`.
pub const AOCS_EVENT_TELECOMMAND_REJECTED: aocs_event_kind = 5;
/// A loaded parameter table became active.
pub const AOCS_EVENT_PARAMETERS_ACTIVATED: aocs_event_kind = 6;
/// The orbit predicts the sun behind the earth from now (cylindrical shadow).
pub const AOCS_EVENT_ECLIPSE_ENTERED: aocs_event_kind = 7;
/// The predicted eclipse ended.
pub const AOCS_EVENT_ECLIPSE_EXITED: aocs_event_kind = 8;

/// Why a mode transition happened.
pub type aocs_transition_cause = u8;
/// Guard number `guard` of the mode's transition list held.
pub const AOCS_CAUSE_GUARD: aocs_transition_cause = 0;
/// The mode's timeout expired.
pub const AOCS_CAUSE_TIMEOUT: aocs_transition_cause = 1;
/// A ground telecommand forced it.
pub const AOCS_CAUSE_TELECOMMAND: aocs_transition_cause = 2;
/// Fault detection fell back to safe on `fault`.
pub const AOCS_CAUSE_FAULT: aocs_transition_cause = 3;

/// Why a telecommand was rejected.
pub type aocs_rejection = u8;
/// The commanded mode is not part of the configured sequence.
pub const AOCS_REJECTION_MODE_NOT_IN_SEQUENCE: aocs_rejection = 0;
/// An argument is not finite, out of its range, or an unknown code.
pub const AOCS_REJECTION_INVALID_ARGUMENT: aocs_rejection = 1;
/// A loaded parameter table failed validation.
pub const AOCS_REJECTION_INVALID_TABLE: aocs_rejection = 2;
/// More telecommands arrived in one step than are processed.
pub const AOCS_REJECTION_TOO_MANY: aocs_rejection = 3;

/// Status of the attitude law in one step.
pub type aocs_law_status = u8;
/// The torque is the unsaturated law output.
pub const AOCS_LAW_NOMINAL: aocs_law_status = 0;
/// The torque was scaled into the limits.
pub const AOCS_LAW_SATURATED: aocs_law_status = 1;
/// An input (or the computed torque) was not finite: the last output is held.
pub const AOCS_LAW_HELD_NON_FINITE: aocs_law_status = 2;

// Every code is the flight software's discriminant (checked when compiling).
const _: () = {
    assert!(AOCS_MODE_STANDBY == ModeId::Standby as u8);
    assert!(AOCS_MODE_RATE_DAMPING == ModeId::RateDamping as u8);
    assert!(AOCS_MODE_SUN_ACQUISITION == ModeId::SunAcquisition as u8);
    assert!(AOCS_MODE_SUN_POINTING == ModeId::SunPointing as u8);
    assert!(AOCS_MODE_GYRO_CALIBRATION == ModeId::GyroCalibration as u8);
    assert!(AOCS_MODE_EARTH_ACQUISITION == ModeId::EarthAcquisition as u8);
    assert!(AOCS_MODE_APOGEE_BOOST == ModeId::ApogeeBoost as u8);
    assert!(AOCS_MODE_SPIN_UP == ModeId::SpinUp as u8);
    assert!(AOCS_MODE_SPIN_DELTA_V == ModeId::SpinDeltaV as u8);
    assert!(AOCS_MODE_DESPIN == ModeId::Despin as u8);
    assert!(AOCS_MODE_DENUTATION == ModeId::Denutation as u8);
    assert!(AOCS_MODE_GEO_EARTH_ACQUISITION == ModeId::GeoEarthAcquisition as u8);
    assert!(AOCS_MODE_WHEEL_RUN_UP == ModeId::WheelRunUp as u8);
    assert!(AOCS_MODE_STATION_KEEPING == ModeId::StationKeeping as u8);
    assert!(AOCS_MODE_NORMAL == ModeId::Normal as u8);
    assert!(AOCS_MODE_FINE_POINTING == ModeId::FinePointing as u8);
    assert!(AOCS_MODE_SLEW == ModeId::Slew as u8);
    assert!(AOCS_MODE_SPIN_PRECESSION == ModeId::SpinPrecession as u8);
    assert!(AOCS_MODE_SAFE == ModeId::Safe as u8);
    assert!(AOCS_FAULT_NON_FINITE_INPUT == Fault::NonFiniteInput as u8);
    assert!(AOCS_FAULT_TIME_NOT_ADVANCING == Fault::TimeNotAdvancing as u8);
    assert!(AOCS_FAULT_GYRO_INVALID == Fault::GyroInvalid as u8);
    assert!(AOCS_FAULT_STAR_TRACKER_INVALID == Fault::StarTrackerInvalid as u8);
    assert!(AOCS_FAULT_SUN_LOST == Fault::SunLost as u8);
    assert!(AOCS_FAULT_EARTH_LOST == Fault::EarthLost as u8);
    assert!(AOCS_FAULT_MAGNETOMETER_INVALID == Fault::MagnetometerInvalid as u8);
    assert!(AOCS_FAULT_WHEEL_INVALID == Fault::WheelInvalid as u8);
    assert!(AOCS_FAULT_ATTITUDE_LIMIT == Fault::AttitudeLimit as u8);
    assert!(AOCS_FAULT_RATE_LIMIT == Fault::RateLimit as u8);
    assert!(AOCS_FAULT_MODE_TIMEOUT == Fault::ModeTimeout as u8);
    assert!(AOCS_FAULT_NAVIGATION_INVALID == Fault::NavigationInvalid as u8);
    assert!(AOCS_FAULT_TIME_JUMP == Fault::TimeJump as u8);
    assert!(AOCS_FAULT_GYRO_DISAGREEMENT == Fault::GyroDisagreement as u8);
    assert!(AOCS_FAULT_GYRO_DROPOUT == Fault::GyroDropout as u8);
    assert!(AOCS_FAULT_STAR_TRACKER_DROPOUT == Fault::StarTrackerDropout as u8);
    assert!(AOCS_FAULT_SUN_DROPOUT == Fault::SunDropout as u8);
    assert!(AOCS_FAULT_EARTH_DROPOUT == Fault::EarthDropout as u8);
    assert!(AOCS_FAULT_MAGNETOMETER_DROPOUT == Fault::MagnetometerDropout as u8);
    assert!(AOCS_FAULT_WHEEL_FAILURE == Fault::WheelFailure as u8);
    assert!(AOCS_FAULT_STAR_TRACKER_REJECTED == Fault::StarTrackerRejected as u8);
    assert!(AOCS_FAULT_THRUSTER_FAILURE == Fault::ThrusterFailure as u8);
    assert!(AOCS_FAULT_WHEEL_STUCK == Fault::WheelStuck as u8);
    assert!(AOCS_BRANCH_PRIMARY == aocs_fsw::ThrusterBranch::Primary.index());
    assert!(AOCS_BRANCH_REDUNDANT == aocs_fsw::ThrusterBranch::Redundant.index());
};

pub(crate) fn mode_code(m: ModeId) -> aocs_mode {
    m as u8
}

pub(crate) fn fault_code(f: Fault) -> aocs_fault {
    f as u8
}

pub(crate) fn branch_code(b: aocs_fsw::ThrusterBranch) -> aocs_thruster_branch {
    b.index()
}

pub(crate) const fn event_code(kind: &EventKind) -> aocs_event_kind {
    match kind {
        EventKind::ModeTransition { .. } => AOCS_EVENT_MODE_TRANSITION,
        EventKind::FaultRaised(_) => AOCS_EVENT_FAULT_RAISED,
        EventKind::FaultCleared(_) => AOCS_EVENT_FAULT_CLEARED,
        EventKind::FaultDetected(_) => AOCS_EVENT_FAULT_DETECTED,
        EventKind::TelecommandAccepted => AOCS_EVENT_TELECOMMAND_ACCEPTED,
        EventKind::TelecommandRejected(_) => AOCS_EVENT_TELECOMMAND_REJECTED,
        EventKind::ParametersActivated => AOCS_EVENT_PARAMETERS_ACTIVATED,
        EventKind::EclipseEntered => AOCS_EVENT_ECLIPSE_ENTERED,
        EventKind::EclipseExited => AOCS_EVENT_ECLIPSE_EXITED,
    }
}

pub(crate) const fn cause_code(c: &TransitionCause) -> aocs_transition_cause {
    match c {
        TransitionCause::Guard(_) => AOCS_CAUSE_GUARD,
        TransitionCause::Timeout => AOCS_CAUSE_TIMEOUT,
        TransitionCause::Telecommand => AOCS_CAUSE_TELECOMMAND,
        TransitionCause::Fault(_) => AOCS_CAUSE_FAULT,
    }
}

pub(crate) const fn rejection_code(r: Rejection) -> aocs_rejection {
    match r {
        Rejection::ModeNotInSequence => AOCS_REJECTION_MODE_NOT_IN_SEQUENCE,
        Rejection::InvalidArgument => AOCS_REJECTION_INVALID_ARGUMENT,
        Rejection::InvalidTable => AOCS_REJECTION_INVALID_TABLE,
        Rejection::TooMany => AOCS_REJECTION_TOO_MANY,
    }
}

/// The flight software's snake_case mode identifiers, NUL-terminated, by `aocs_mode`.
const MODE_NAMES: [&CStr; crate::abi::AOCS_MODE_COUNT] = [
    c"standby",
    c"rate_damping",
    c"sun_acquisition",
    c"sun_pointing",
    c"gyro_calibration",
    c"earth_acquisition",
    c"apogee_boost",
    c"spin_up",
    c"spin_delta_v",
    c"despin",
    c"denutation",
    c"geo_earth_acquisition",
    c"wheel_run_up",
    c"station_keeping",
    c"normal",
    c"fine_pointing",
    c"slew",
    c"spin_precession",
    c"safe",
];

/// The fault identifiers, by `aocs_fault`.
const FAULT_NAMES: [&CStr; crate::ids::AOCS_FAULT_COUNT] = [
    c"non_finite_input",
    c"time_not_advancing",
    c"gyro_invalid",
    c"star_tracker_invalid",
    c"sun_lost",
    c"earth_lost",
    c"magnetometer_invalid",
    c"wheel_invalid",
    c"attitude_limit",
    c"rate_limit",
    c"mode_timeout",
    c"navigation_invalid",
    c"time_jump",
    c"gyro_disagreement",
    c"gyro_dropout",
    c"star_tracker_dropout",
    c"sun_dropout",
    c"earth_dropout",
    c"magnetometer_dropout",
    c"wheel_failure",
    c"star_tracker_rejected",
    c"thruster_failure",
    c"wheel_stuck",
];

const EVENT_NAMES: [&CStr; 9] = [
    c"mode_transition",
    c"fault_raised",
    c"fault_cleared",
    c"fault_detected",
    c"telecommand_accepted",
    c"telecommand_rejected",
    c"parameters_activated",
    c"eclipse_entered",
    c"eclipse_exited",
];

const CAUSE_NAMES: [&CStr; 4] = [c"guard", c"timeout", c"telecommand", c"fault"];

const REJECTION_NAMES: [&CStr; 4] = [c"mode_not_in_sequence", c"invalid_argument", c"invalid_table", c"too_many"];

fn lookup<const N: usize>(table: &[&'static CStr; N], code: u8) -> &'static CStr {
    table.get(usize::from(code)).copied().unwrap_or(c"unknown")
}

pub(crate) fn mode_name(code: aocs_mode) -> &'static CStr {
    lookup(&MODE_NAMES, code)
}

pub(crate) fn fault_name(code: aocs_fault) -> &'static CStr {
    lookup(&FAULT_NAMES, code)
}

pub(crate) fn event_kind_name(code: aocs_event_kind) -> &'static CStr {
    lookup(&EVENT_NAMES, code)
}

pub(crate) fn cause_name(code: aocs_transition_cause) -> &'static CStr {
    lookup(&CAUSE_NAMES, code)
}

pub(crate) fn rejection_name(code: aocs_rejection) -> &'static CStr {
    lookup(&REJECTION_NAMES, code)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_and_names_are_the_flight_softwares() {
        for m in ModeId::ALL {
            assert_eq!(mode_name(mode_code(m)).to_str(), Ok(m.name()));
        }
        assert_eq!(mode_code(ModeId::Safe), AOCS_MODE_SAFE);
        assert_eq!(mode_code(ModeId::FinePointing), AOCS_MODE_FINE_POINTING);
        assert_eq!(ModeId::ALL.len(), MODE_NAMES.len());
        for f in Fault::ALL {
            assert_eq!(fault_name(fault_code(f)).to_str(), Ok(f.name()));
        }
        assert_eq!(Fault::ALL.len(), AOCS_FAULT_COUNT);
        assert_eq!(fault_code(Fault::ThrusterFailure), AOCS_FAULT_THRUSTER_FAILURE);
        assert_eq!(mode_name(19).to_str(), Ok("unknown"));
        assert_eq!(fault_name(255).to_str(), Ok("unknown"));
    }
}
