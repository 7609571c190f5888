//! Fault identifiers and the fault flag word of telemetry.

/// A detected fault. The discriminant is its bit in [`FaultFlags`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[repr(u8)]
pub enum Fault {
    /// A sensor reported valid data that was not finite, or the frame time was not finite.
    NonFiniteInput = 0,
    /// The frame time did not advance (stale frame or time going backwards).
    TimeNotAdvancing = 1,
    /// Gyro invalid.
    GyroInvalid = 2,
    /// Star tracker invalid (outage).
    StarTrackerInvalid = 3,
    /// Sun lost by the sun sensors (or eclipse).
    SunLost = 4,
    /// Earth sensor invalid.
    EarthLost = 5,
    /// Magnetometer invalid.
    MagnetometerInvalid = 6,
    /// A wheel tachometer invalid.
    WheelInvalid = 7,
    /// Attitude error beyond the mode's limit.
    AttitudeLimit = 8,
    /// Body rate beyond the mode's limit.
    RateLimit = 9,
    /// A mode outlived its timeout.
    ModeTimeout = 10,
    /// Navigation data invalid.
    NavigationInvalid = 11,
    /// The frame time jumped forward by more than `InputLimits::max_time_step` periods.
    TimeJump = 12,
    /// Gyro rate disagrees with the star tracker (bias jump): the bias was re-estimated.
    GyroDisagreement = 13,
    /// No valid gyro reading for longer than allowed.
    GyroDropout = 14,
    /// No valid star-tracker reading for longer than allowed.
    StarTrackerDropout = 15,
    /// No valid sun-sensor reading outside eclipse for longer than allowed.
    SunDropout = 16,
    /// No valid earth-sensor reading for longer than allowed.
    EarthDropout = 17,
    /// No valid magnetometer reading for longer than allowed.
    MagnetometerDropout = 18,
    /// A wheel was found failed and isolated (until the ground declares it healthy);
    /// with [`Fault::WheelStuck`] when it was found locked rather than coasting.
    WheelFailure = 19,
    /// The estimator rejected a valid star tracker for too long and was re-initialised.
    StarTrackerRejected = 20,
    /// The thrusters' torque disagreed with the measured body acceleration (a thruster
    /// stuck on or off): the branch was isolated and the redundant one selected.
    ThrusterFailure = 21,
    /// The failed wheel is locked: its speed read zero when found (its momentum went to
    /// the body), where a wheel whose drive failed coasts on.
    WheelStuck = 22,
}

impl Fault {
    /// All faults in bit order.
    pub const ALL: [Fault; 23] = [
        Self::NonFiniteInput,
        Self::TimeNotAdvancing,
        Self::GyroInvalid,
        Self::StarTrackerInvalid,
        Self::SunLost,
        Self::EarthLost,
        Self::MagnetometerInvalid,
        Self::WheelInvalid,
        Self::AttitudeLimit,
        Self::RateLimit,
        Self::ModeTimeout,
        Self::NavigationInvalid,
        Self::TimeJump,
        Self::GyroDisagreement,
        Self::GyroDropout,
        Self::StarTrackerDropout,
        Self::SunDropout,
        Self::EarthDropout,
        Self::MagnetometerDropout,
        Self::WheelFailure,
        Self::StarTrackerRejected,
        Self::ThrusterFailure,
        Self::WheelStuck,
    ];

    /// The snake_case identifier used in events and summaries.
    pub const fn name(self) -> &'static str {
        match self {
            Self::NonFiniteInput => "non_finite_input",
            Self::TimeNotAdvancing => "time_not_advancing",
            Self::GyroInvalid => "gyro_invalid",
            Self::StarTrackerInvalid => "star_tracker_invalid",
            Self::SunLost => "sun_lost",
            Self::EarthLost => "earth_lost",
            Self::MagnetometerInvalid => "magnetometer_invalid",
            Self::WheelInvalid => "wheel_invalid",
            Self::AttitudeLimit => "attitude_limit",
            Self::RateLimit => "rate_limit",
            Self::ModeTimeout => "mode_timeout",
            Self::NavigationInvalid => "navigation_invalid",
            Self::TimeJump => "time_jump",
            Self::GyroDisagreement => "gyro_disagreement",
            Self::GyroDropout => "gyro_dropout",
            Self::StarTrackerDropout => "star_tracker_dropout",
            Self::SunDropout => "sun_dropout",
            Self::EarthDropout => "earth_dropout",
            Self::MagnetometerDropout => "magnetometer_dropout",
            Self::WheelFailure => "wheel_failure",
            Self::StarTrackerRejected => "star_tracker_rejected",
            Self::ThrusterFailure => "thruster_failure",
            Self::WheelStuck => "wheel_stuck",
        }
    }

    /// This fault's bit in [`FaultFlags`].
    pub const fn bit(self) -> u32 {
        1 << (self as u32)
    }
}

/// Set of active faults, one bit per [`Fault`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FaultFlags(pub u32);

impl FaultFlags {
    /// Whether `fault` is set.
    pub const fn contains(self, fault: Fault) -> bool {
        self.0 & fault.bit() != 0
    }

    /// Sets or clears `fault`.
    pub fn set(&mut self, fault: Fault, active: bool) {
        if active {
            self.0 |= fault.bit();
        } else {
            self.0 &= !fault.bit();
        }
    }

    /// Whether no fault is set.
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_fault_has_its_own_bit() {
        let mut flags = FaultFlags::default();
        for f in Fault::ALL {
            assert!(!flags.contains(f));
            flags.set(f, true);
            assert!(flags.contains(f));
        }
        assert_eq!(flags.0.count_ones() as usize, Fault::ALL.len());
        flags.set(Fault::SunLost, false);
        assert!(!flags.contains(Fault::SunLost) && flags.contains(Fault::EarthLost));
    }
}
