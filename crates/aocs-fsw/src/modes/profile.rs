//! What each mode does, in one table: the controller in charge, its guidance target and
//! the way its transitions are judged ([`ModeBehaviour`], fixed per mode by
//! [`ModeBehaviour::of`]), and the methods the mission chooses for it ([`ModeProfile`]:
//! attitude law, attitude and rate source, actuation, thruster modulation; carried by the mode's
//! [`super::ModeRules`]).

use super::ModeId;
pub use crate::laws::LawChoice;

/// Where the attitude and rate a mode's controller uses come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[repr(u8)]
pub enum AttitudeSource {
    /// The MEKF on the gyros and every valid attitude sensor (the default).
    #[default]
    Mekf = 0,
    /// The star tracker's attitude and the rate differentiated from it through the
    /// noise filter of Sidi §7.2.6 (Eqs. 7.2.16-7.2.20): no gyro needed.
    Gyroless = 1,
    /// The star tracker's attitude and the gyro's rate as they come (perfect-sensor
    /// studies).
    Direct = 2,
}

impl AttitudeSource {
    /// The scenario name.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Mekf => "mekf",
            Self::Gyroless => "gyroless",
            Self::Direct => "direct",
        }
    }
}

/// Which actuators realise a three-axis mode's torque.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[repr(u8)]
pub enum Actuation {
    /// The reaction wheels when fitted, else the thrusters (the default).
    #[default]
    Auto = 0,
    /// The reaction wheels, distributed by the pseudo-inverse (Sidi §7.3.4).
    Wheels = 1,
    /// The thrusters through the attitude modulator (Sidi §9.3).
    Thrusters = 2,
}

impl Actuation {
    /// The scenario name.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Auto => "auto",
            Self::Wheels => "wheels",
            Self::Thrusters => "thrusters",
        }
    }
}

/// How the thrusters realise a three-axis mode's torque.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[repr(u8)]
pub enum ThrusterModulation {
    /// The per-axis PWPF of the thruster configuration when configured (Sidi §9.3.2),
    /// else on-times straight from the torque, then the paired-set selection (§9.2.2;
    /// the default).
    #[default]
    Pwpf = 0,
    /// One pulse per axis and sample from the pulse-width modulator (Sidi §9.4, Eq.
    /// 9.4.6 or 9.4.4), then the paired-set selection.
    Pwm = 1,
    /// The four-thruster selection by region (Sidi §9.5, Eqs. 9.5.1-9.5.3) on a set of
    /// exactly four thrusters.
    FourThruster = 2,
}

impl ThrusterModulation {
    /// The scenario name.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Pwpf => "pwpf",
            Self::Pwm => "pwm",
            Self::FourThruster => "four_thruster",
        }
    }
}

/// The methods a mission chooses for one mode. The default reproduces the flight
/// software's behaviour before profiles existed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default))]
pub struct ModeProfile {
    /// Attitude law of the three-axis controller.
    pub law: LawChoice,
    /// Attitude and rate source.
    pub source: AttitudeSource,
    /// Actuation of the three-axis torque.
    pub actuation: Actuation,
    /// Modulation of that torque when the thrusters realise it.
    pub thrusters: ThrusterModulation,
}

/// What a mode's controller is doing within the mode (telemetry; explicit
/// discriminants).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[repr(u8)]
pub enum SubState {
    /// The mode's own controller.
    #[default]
    Nominal = 0,
    /// The sun-sensor law, searching: the sun is not seen.
    SunSearch = 1,
    /// The sun-sensor law, pointing at the sun seen.
    SunHold = 2,
    /// Rolling about the sun line until the earth sensor sees the earth.
    EarthSearch = 3,
}

impl SubState {
    /// The telemetry name.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Nominal => "nominal",
            Self::SunSearch => "sun_search",
            Self::SunHold => "sun_hold",
            Self::EarthSearch => "earth_search",
        }
    }
}

/// The controller in charge of a mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Controller {
    /// No torque.
    Idle,
    /// B-dot and wheel rate feedback.
    RateDamping,
    /// Guidance and the profile's attitude law.
    ThreeAxis,
    /// Three-axis control while the momentum wheel runs up.
    WheelRunUp,
    /// Pitch by the momentum wheel, roll/yaw by WHECON (Sidi Ch. 8).
    MomentumBias,
    /// One of the spinning laws (Sidi Ch. 6).
    Spin(SpinLaw),
    /// The precession kicks of the plan made on entry (Sidi §6.6).
    Precession,
}

/// The spinning-spacecraft laws.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpinLaw {
    /// Spin up about +Z_B.
    SpinUp,
    /// Hold the spin through a burn.
    DeltaV,
    /// Despin.
    Despin,
    /// Active nutation control.
    Denutation,
}

/// The guidance target of a three-axis mode, set on entry.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// The configured sun axis at the sun, no roll.
    SunAcquisition,
    /// The sun axis at the sun, rolling at the configured rate.
    SunPointing,
    /// The earth on +Z_B and the sun as near the sun axis as the geometry allows when an
    /// earth sensor is fitted (Sidi Table 1.1 events 9-10), else sun pointing.
    Calibration,
    /// Sun pointing with the search rotation of safe mode.
    SunSafe,
    /// The orbit frame (+Z_B to nadir).
    Nadir,
    /// The inertial target of the ground's last `point_at`.
    Inertial,
    /// A profiled eigen-axis slew to the inertial target (the inertial target itself
    /// under the time-optimal law).
    Slew,
}

/// What ends a mode's burn guard.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Completion {
    /// The mode has no burn.
    None,
    /// The engine burn's delta-V.
    Burn,
    /// The last precession kick.
    Precession,
}

/// The fixed behaviour of a mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ModeBehaviour {
    /// Controller in charge.
    pub controller: Controller,
    /// Guidance target of the three-axis controller.
    pub target: Target,
    /// Flies the sun-sensor law while entered without an attitude fix (the sun modes).
    pub sun_law_without_fix: bool,
    /// Searches by rolling about the sun line while the earth is not seen (entered
    /// with the earth out of view; Sidi Table 1.1 event 11).
    pub earth_search: bool,
    /// Searches for the earth on the sun law until the estimator has a fix (gyro
    /// calibration with an earth sensor).
    pub earth_search_until_fix: bool,
    /// Fires the engine until the burn is complete.
    pub engine: bool,
    /// What completes the mode's burn.
    pub completion: Completion,
    /// Guards see the inertial rate (not the rate relative to the reference).
    pub inertial_rate_guard: bool,
    /// Guards see the error to the final inertial target (not the moving reference).
    pub final_target_guard: bool,
}

impl ModeBehaviour {
    const THREE_AXIS: Self = Self {
        controller: Controller::ThreeAxis,
        target: Target::Inertial,
        sun_law_without_fix: false,
        earth_search: false,
        earth_search_until_fix: false,
        engine: false,
        completion: Completion::None,
        inertial_rate_guard: false,
        final_target_guard: false,
    };

    const fn controlled_by(controller: Controller) -> Self {
        Self { controller, ..Self::THREE_AXIS }
    }

    const fn pointing(target: Target) -> Self {
        Self { target, ..Self::THREE_AXIS }
    }

    const fn sun(target: Target) -> Self {
        Self { target, sun_law_without_fix: true, ..Self::THREE_AXIS }
    }

    /// The behaviour of `mode` (Sidi §1.2 and Table 1.1 for the sequence, Ch. 6 for the
    /// spinning modes, Ch. 7 for the three-axis modes, Ch. 8 for momentum bias).
    pub const fn of(mode: ModeId) -> Self {
        match mode {
            ModeId::Standby => Self { inertial_rate_guard: true, ..Self::controlled_by(Controller::Idle) },
            ModeId::RateDamping => Self::controlled_by(Controller::RateDamping),
            ModeId::SunAcquisition => Self::sun(Target::SunAcquisition),
            ModeId::SunPointing => Self::sun(Target::SunPointing),
            ModeId::Safe => Self::sun(Target::SunSafe),
            ModeId::GyroCalibration => Self { earth_search_until_fix: true, ..Self::pointing(Target::Calibration) },
            ModeId::EarthAcquisition => Self { earth_search: true, ..Self::pointing(Target::Nadir) },
            ModeId::GeoEarthAcquisition => Self::pointing(Target::Nadir),
            ModeId::ApogeeBoost => Self { engine: true, completion: Completion::Burn, ..Self::pointing(Target::Nadir) },
            ModeId::WheelRunUp => Self { target: Target::Nadir, ..Self::controlled_by(Controller::WheelRunUp) },
            ModeId::StationKeeping | ModeId::Normal => Self::controlled_by(Controller::MomentumBias),
            ModeId::SpinUp => Self::controlled_by(Controller::Spin(SpinLaw::SpinUp)),
            ModeId::SpinDeltaV => Self {
                engine: true,
                completion: Completion::Burn,
                ..Self::controlled_by(Controller::Spin(SpinLaw::DeltaV))
            },
            ModeId::Despin => Self::controlled_by(Controller::Spin(SpinLaw::Despin)),
            ModeId::Denutation => Self::controlled_by(Controller::Spin(SpinLaw::Denutation)),
            ModeId::SpinPrecession => {
                Self { completion: Completion::Precession, ..Self::controlled_by(Controller::Precession) }
            }
            ModeId::FinePointing => Self::THREE_AXIS,
            ModeId::Slew => Self { final_target_guard: true, ..Self::pointing(Target::Slew) },
        }
    }
}
