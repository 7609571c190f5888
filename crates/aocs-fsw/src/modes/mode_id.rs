//! Mode identifiers, with fixed discriminants for telemetry.

/// A flight-software mode: a fixed control configuration (which estimator, pointing
/// target, law and actuators are in charge). The discriminants are telemetry values and
/// never change; the snake_case names are the identifiers used by scenarios, summaries
/// and the Python API.
///
/// The geostationary sequence of Sidi §1.2 / Table 1.1 runs `standby` (launcher),
/// `rate_damping`, `sun_acquisition`, `sun_pointing`, `gyro_calibration`,
/// `earth_acquisition`, `apogee_boost` (repeated per boost), `geo_earth_acquisition`,
/// `wheel_run_up`, `station_keeping`, `normal`; `safe` is the fault fallback.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[repr(u8)]
pub enum ModeId {
    /// AOCS off (on the launcher, or waiting): no actuator commands.
    #[default]
    Standby = 0,
    /// Body-rate damping after separation (gyros + thrusters, or B-dot / wheels).
    RateDamping = 1,
    /// Bring -X_B to the sun (Table 1.1 event 5).
    SunAcquisition = 2,
    /// Sun pointing with a slow roll about the sun line (Table 1.1 event 6, 0.5 deg/s).
    SunPointing = 3,
    /// Gyro calibration against sun and earth sensors (Table 1.1 events 9-10).
    GyroCalibration = 4,
    /// Point +Z_B to the earth in the apogee-boost attitude (Table 1.1 event 11).
    EarthAcquisition = 5,
    /// Hold attitude with modulated thrusters during the apogee engine burn (events 13-14).
    ApogeeBoost = 6,
    /// Spin up about Z_B for a spin-stabilised burn (Sidi §6.2).
    SpinUp = 7,
    /// Spin-stabilised delta-V burn with active nutation control (Sidi §6.3).
    SpinDeltaV = 8,
    /// Despin (Sidi §6.5).
    Despin = 9,
    /// Denutation after despin (Sidi §6.5).
    Denutation = 10,
    /// Earth pointing in GEO: +Z_B to the earth, Y_B normal to the orbit (event 31).
    GeoEarthAcquisition = 11,
    /// Momentum-wheel run-up to the nominal bias (events 33-34).
    WheelRunUp = 12,
    /// Station keeping (event 35).
    StationKeeping = 13,
    /// Normal mode: pitch by the momentum wheel, roll/yaw by WHECON, momentum management.
    Normal = 14,
    /// Three-axis fine pointing with the quaternion law and reaction wheels.
    FinePointing = 15,
    /// Large-angle slew (time-optimal or profiled).
    Slew = 16,
    /// Precession of a spinning spacecraft by gas-jet kicks (Reasenberg TM98-05).
    SpinPrecession = 17,
    /// Fault fallback: sun pointing on coarse sensors and thrusters.
    Safe = 18,
}

impl ModeId {
    /// Number of modes.
    pub const COUNT: usize = 19;

    /// All modes in discriminant order.
    pub const ALL: [ModeId; Self::COUNT] = [
        Self::Standby,
        Self::RateDamping,
        Self::SunAcquisition,
        Self::SunPointing,
        Self::GyroCalibration,
        Self::EarthAcquisition,
        Self::ApogeeBoost,
        Self::SpinUp,
        Self::SpinDeltaV,
        Self::Despin,
        Self::Denutation,
        Self::GeoEarthAcquisition,
        Self::WheelRunUp,
        Self::StationKeeping,
        Self::Normal,
        Self::FinePointing,
        Self::Slew,
        Self::SpinPrecession,
        Self::Safe,
    ];

    /// The snake_case identifier used by scenarios, summaries and Python.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Standby => "standby",
            Self::RateDamping => "rate_damping",
            Self::SunAcquisition => "sun_acquisition",
            Self::SunPointing => "sun_pointing",
            Self::GyroCalibration => "gyro_calibration",
            Self::EarthAcquisition => "earth_acquisition",
            Self::ApogeeBoost => "apogee_boost",
            Self::SpinUp => "spin_up",
            Self::SpinDeltaV => "spin_delta_v",
            Self::Despin => "despin",
            Self::Denutation => "denutation",
            Self::GeoEarthAcquisition => "geo_earth_acquisition",
            Self::WheelRunUp => "wheel_run_up",
            Self::StationKeeping => "station_keeping",
            Self::Normal => "normal",
            Self::FinePointing => "fine_pointing",
            Self::Slew => "slew",
            Self::SpinPrecession => "spin_precession",
            Self::Safe => "safe",
        }
    }

    /// The mode with this snake_case identifier.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.iter().copied().find(|m| m.name() == name)
    }

    /// The mode with this telemetry discriminant.
    pub fn from_index(index: u8) -> Option<Self> {
        Self::ALL.get(usize::from(index)).copied()
    }

    /// Position of this mode in [`ModeId::ALL`] (its discriminant).
    pub const fn index(self) -> usize {
        self as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_discriminants_round_trip() {
        for (i, m) in ModeId::ALL.iter().enumerate() {
            assert_eq!(m.index(), i);
            assert_eq!(ModeId::from_index(i as u8), Some(*m));
            assert_eq!(ModeId::from_name(m.name()), Some(*m));
        }
        assert_eq!(ModeId::from_index(19), None);
        assert_eq!(ModeId::from_name("Normal"), None);
        assert_eq!(ModeId::Safe as u8, 18);
    }
}
