//! The mission sequence of `aocs_fsw_config`: for every mode (indexed by `aocs_mode`)
//! whether it is part of the mission, its transitions with their guards, its timeout
//! and its fallbacks to safe (Sidi §1.2, Table 1.1 for the geostationary mission).

use crate::abi::{AOCS_MAX_TRANSITIONS_PER_MODE, AOCS_MODE_COUNT, aocs_real};
use crate::convert::{byte, flag, mode, out_of_range, present};
use crate::ids::{
    AOCS_FAULT_COUNT, AOCS_SENSOR_COARSE_SUN, AOCS_SENSOR_EARTH, AOCS_SENSOR_GYRO, AOCS_SENSOR_MAGNETOMETER,
    AOCS_SENSOR_STAR_TRACKER, AOCS_SENSOR_SUN, aocs_mode, aocs_sensor,
};
use crate::profile::aocs_mode_profile;
use aocs_fsw::modes::{FaultFlags, Guard, ModeRules, Sensor, SequenceConfig, Timeout, Transition};
use aocs_fsw::{ConfigError, ModeId};

/// The condition of a transition (`aocs_guard.kind`).
pub type aocs_guard_kind = u8;
/// Attitude error below `attitude` \[rad\] and rate below `rate` [rad/s].
pub const AOCS_GUARD_ATTITUDE_AND_RATE_BELOW: aocs_guard_kind = 0;
/// Rate below `rate` [rad/s].
pub const AOCS_GUARD_RATE_BELOW: aocs_guard_kind = 1;
/// The sensor `sensor` reports valid data.
pub const AOCS_GUARD_SENSOR_VALID: aocs_guard_kind = 2;
/// At least `time` \[s\] in the mode.
pub const AOCS_GUARD_ELAPSED_IN_MODE: aocs_guard_kind = 3;
/// On-board time at or past `time` \[s\] (a stored schedule, e.g. Table 1.1).
pub const AOCS_GUARD_AT_TIME: aocs_guard_kind = 4;
/// Momentum-wheel momentum at or above `fraction` of the commanded bias.
pub const AOCS_GUARD_WHEEL_AT_SPEED: aocs_guard_kind = 5;
/// The mode's burn (apogee boost, precession plan) is complete.
pub const AOCS_GUARD_BURN_COMPLETE: aocs_guard_kind = 6;

/// A condition on the estimated state and time; the fields a kind does not name are
/// ignored.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_guard {
    /// `AOCS_GUARD_*`.
    pub kind: aocs_guard_kind,
    /// The sensor of `AOCS_GUARD_SENSOR_VALID` (`AOCS_SENSOR_*`).
    pub sensor: aocs_sensor,
    /// Attitude error limit \[rad\] (`AOCS_GUARD_ATTITUDE_AND_RATE_BELOW`).
    pub attitude: aocs_real,
    /// Rate limit [rad/s] (`AOCS_GUARD_ATTITUDE_AND_RATE_BELOW`, `AOCS_GUARD_RATE_BELOW`).
    pub rate: aocs_real,
    /// Time \[s\] (`AOCS_GUARD_ELAPSED_IN_MODE`: in the mode; `AOCS_GUARD_AT_TIME`: on board).
    pub time: aocs_real,
    /// Fraction of the commanded bias (`AOCS_GUARD_WHEEL_AT_SPEED`).
    pub fraction: aocs_real,
}

/// A transition out of a mode: go to `to` once `guard` has held for `hold` \[s\].
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_transition {
    /// Whether this slot holds a transition (slots are evaluated in order; the first
    /// whose guard has held fires, and its slot number is the event's `guard`).
    pub used: u8,
    /// Mode entered.
    pub to: aocs_mode,
    /// Condition.
    pub guard: aocs_guard,
    /// Time the condition must hold without interruption \[s\].
    pub hold: aocs_real,
}

/// A watchdog on a mode's duration: after `after` \[s\] in the mode, go to `fallback`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_timeout {
    /// Maximum time in the mode \[s\].
    pub after: aocs_real,
    /// Mode entered when it expires.
    pub fallback: aocs_mode,
}

/// The rules of one mode.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_mode_rules {
    /// Whether the mode is part of this mission's sequence.
    pub enabled: u8,
    /// A terminal mode needs no way out (e.g. normal, fine pointing).
    pub terminal: u8,
    /// Transitions, evaluated in order.
    pub transitions: [aocs_transition; AOCS_MAX_TRANSITIONS_PER_MODE],
    /// Whether the mode has a timeout.
    pub has_timeout: u8,
    /// Watchdog on the mode's duration.
    pub timeout: aocs_timeout,
    /// Whether an attitude error sends the mode to safe.
    pub has_max_attitude_error: u8,
    /// Attitude error above which the mode falls back to safe \[rad\].
    pub max_attitude_error: aocs_real,
    /// Whether a body rate sends the mode to safe.
    pub has_max_rate: u8,
    /// Body rate above which the mode falls back to safe [rad/s].
    pub max_rate: aocs_real,
    /// Faults that send this mode to safe once they persist for `fault_hold`: bit
    /// `AOCS_FAULT_X` set for each.
    pub safe_on: u32,
    /// Persistence of a fault (or limit violation) before the fallback \[s\].
    pub fault_hold: aocs_real,
    /// The methods the mode flies (all zero: the default profile).
    pub profile: aocs_mode_profile,
}

/// A mission sequence: the initial mode and the rules of every mode.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_sequence_config {
    /// Mode at start-up.
    pub initial: aocs_mode,
    /// Rules, indexed by `aocs_mode`.
    pub rules: [aocs_mode_rules; AOCS_MODE_COUNT],
}

/// The fault bits that name a fault.
const FAULT_BITS: u32 = (1 << AOCS_FAULT_COUNT) - 1;

impl TryFrom<&aocs_sequence_config> for SequenceConfig {
    type Error = ConfigError;

    fn try_from(s: &aocs_sequence_config) -> Result<Self, ConfigError> {
        let mut rules = [ModeRules::default(); ModeId::COUNT];
        for (slot, r) in rules.iter_mut().zip(&s.rules) {
            *slot = mode_rules(r)?;
        }
        Ok(SequenceConfig { initial: mode(s.initial, "sequence.initial")?, rules })
    }
}

impl From<&SequenceConfig> for aocs_sequence_config {
    fn from(s: &SequenceConfig) -> Self {
        aocs_sequence_config { initial: crate::ids::mode_code(s.initial), rules: s.rules.map(|r| mode_rules_c(&r)) }
    }
}

fn mode_rules(r: &aocs_mode_rules) -> Result<ModeRules, ConfigError> {
    let mut transitions = [None; AOCS_MAX_TRANSITIONS_PER_MODE];
    for (slot, t) in transitions.iter_mut().zip(&r.transitions) {
        if flag(t.used) {
            *slot = Some(Transition { to: mode(t.to, "transition.to")?, guard: guard(&t.guard)?, hold: t.hold });
        }
    }
    let timeout = if flag(r.has_timeout) {
        Some(Timeout { after: r.timeout.after, fallback: mode(r.timeout.fallback, "timeout.fallback")? })
    } else {
        None
    };
    if r.safe_on & !FAULT_BITS != 0 {
        return Err(out_of_range("safe_on"));
    }
    Ok(ModeRules {
        enabled: flag(r.enabled),
        terminal: flag(r.terminal),
        transitions,
        timeout,
        max_attitude_error: flag(r.has_max_attitude_error).then_some(r.max_attitude_error),
        max_rate: flag(r.has_max_rate).then_some(r.max_rate),
        safe_on: FaultFlags(r.safe_on),
        fault_hold: r.fault_hold,
        profile: (&r.profile).try_into()?,
    })
}

fn mode_rules_c(r: &ModeRules) -> aocs_mode_rules {
    let (has_timeout, timeout) =
        present(&r.timeout, |t| aocs_timeout { after: t.after, fallback: crate::ids::mode_code(t.fallback) });
    let (has_max_attitude_error, max_attitude_error) = present(&r.max_attitude_error, |&x| x);
    let (has_max_rate, max_rate) = present(&r.max_rate, |&x| x);
    aocs_mode_rules {
        enabled: byte(r.enabled),
        terminal: byte(r.terminal),
        transitions: r.transitions.map(|t| match t {
            Some(t) => {
                aocs_transition { used: 1, to: crate::ids::mode_code(t.to), guard: guard_c(&t.guard), hold: t.hold }
            }
            None => aocs_transition::default(),
        }),
        has_timeout,
        timeout,
        has_max_attitude_error,
        max_attitude_error,
        has_max_rate,
        max_rate,
        safe_on: r.safe_on.0,
        fault_hold: r.fault_hold,
        profile: (&r.profile).into(),
    }
}

fn guard(g: &aocs_guard) -> Result<Guard, ConfigError> {
    Ok(match g.kind {
        AOCS_GUARD_ATTITUDE_AND_RATE_BELOW => Guard::AttitudeAndRateBelow { attitude: g.attitude, rate: g.rate },
        AOCS_GUARD_RATE_BELOW => Guard::RateBelow(g.rate),
        AOCS_GUARD_SENSOR_VALID => Guard::SensorValid(match g.sensor {
            AOCS_SENSOR_GYRO => Sensor::Gyro,
            AOCS_SENSOR_STAR_TRACKER => Sensor::StarTracker,
            AOCS_SENSOR_SUN => Sensor::Sun,
            AOCS_SENSOR_COARSE_SUN => Sensor::CoarseSun,
            AOCS_SENSOR_EARTH => Sensor::Earth,
            AOCS_SENSOR_MAGNETOMETER => Sensor::Magnetometer,
            _ => return Err(out_of_range("guard.sensor")),
        }),
        AOCS_GUARD_ELAPSED_IN_MODE => Guard::ElapsedInMode(g.time),
        AOCS_GUARD_AT_TIME => Guard::AtTime(g.time),
        AOCS_GUARD_WHEEL_AT_SPEED => Guard::WheelAtSpeed(g.fraction),
        AOCS_GUARD_BURN_COMPLETE => Guard::BurnComplete,
        _ => return Err(out_of_range("guard.kind")),
    })
}

fn guard_c(g: &Guard) -> aocs_guard {
    let none = aocs_guard::default();
    match *g {
        Guard::AttitudeAndRateBelow { attitude, rate } => {
            aocs_guard { kind: AOCS_GUARD_ATTITUDE_AND_RATE_BELOW, attitude, rate, ..none }
        }
        Guard::RateBelow(rate) => aocs_guard { kind: AOCS_GUARD_RATE_BELOW, rate, ..none },
        Guard::SensorValid(sensor) => aocs_guard {
            kind: AOCS_GUARD_SENSOR_VALID,
            sensor: match sensor {
                Sensor::Gyro => AOCS_SENSOR_GYRO,
                Sensor::StarTracker => AOCS_SENSOR_STAR_TRACKER,
                Sensor::Sun => AOCS_SENSOR_SUN,
                Sensor::CoarseSun => AOCS_SENSOR_COARSE_SUN,
                Sensor::Earth => AOCS_SENSOR_EARTH,
                Sensor::Magnetometer => AOCS_SENSOR_MAGNETOMETER,
            },
            ..none
        },
        Guard::ElapsedInMode(time) => aocs_guard { kind: AOCS_GUARD_ELAPSED_IN_MODE, time, ..none },
        Guard::AtTime(time) => aocs_guard { kind: AOCS_GUARD_AT_TIME, time, ..none },
        Guard::WheelAtSpeed(fraction) => aocs_guard { kind: AOCS_GUARD_WHEEL_AT_SPEED, fraction, ..none },
        Guard::BurnComplete => aocs_guard { kind: AOCS_GUARD_BURN_COMPLETE, ..none },
    }
}
