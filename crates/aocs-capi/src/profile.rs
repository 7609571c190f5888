//! The methods a mode flies (`aocs_mode_rules.profile`) and their parameters
//! (`aocs_fsw_config.profile_parameters`): attitude law, attitude and rate source and
//! actuation of Sidi §7.2, §7.2.6 and §7.6, and the thruster modulation of §9.3-§9.5.

use crate::abi::aocs_real;
use crate::convert::out_of_range;
use aocs_fsw::ConfigError;
use aocs_fsw::actuation::PwmLaw;
use aocs_fsw::attitude::EulerSequence;
use aocs_fsw::estimation::{RateEstimatorConfig, VectorRateConfig};
use aocs_fsw::fsw::ProfileParameters;
use aocs_fsw::laws::{FilteredPdConfig, IntegralConfig, LawChoice};
use aocs_fsw::modes::{Actuation, AttitudeSource, ModeProfile, ThrusterModulation};

/// An attitude law (`aocs_mode_profile.law`).
pub type aocs_law = u8;
/// Quaternion error law (Eq. 7.2.15), the default.
pub const AOCS_LAW_QUATERNION: aocs_law = 0;
/// Euler-angle error law (Eq. 7.2.2) in `aocs_mode_profile.euler_sequence`.
pub const AOCS_LAW_EULER_ANGLE: aocs_law = 1;
/// Direction-cosine error-matrix law (Eq. 7.2.10).
pub const AOCS_LAW_DCM: aocs_law = 2;
/// Euler-axis law (Eq. 7.2.12).
pub const AOCS_LAW_EULER_AXIS: aocs_law = 3;
/// The quaternion law with integral action (Eq. 5.2.1).
pub const AOCS_LAW_PID: aocs_law = 4;
/// Per-axis quasi-time-optimal law (§7.6; needs `slew.time_optimal`).
pub const AOCS_LAW_TIME_OPTIMAL: aocs_law = 5;
/// The PD and noise-filter network of the PWM loop (Eq. 9.4.5) with its optional
/// integrator (`aocs_profile_parameters.filter_time_constant`, `integrator_zero`).
pub const AOCS_LAW_FILTERED_PD: aocs_law = 6;

/// An attitude and rate source (`aocs_mode_profile.source`).
pub type aocs_attitude_source = u8;
/// The MEKF on the gyros and attitude sensors, the default.
pub const AOCS_SOURCE_MEKF: aocs_attitude_source = 0;
/// The star tracker and the rate estimated from it (§7.2.6).
pub const AOCS_SOURCE_GYROLESS: aocs_attitude_source = 1;
/// The star tracker and the gyro as measured.
pub const AOCS_SOURCE_DIRECT: aocs_attitude_source = 2;

/// The actuators of a three-axis torque (`aocs_mode_profile.actuation`).
pub type aocs_actuation = u8;
/// The reaction wheels when fitted, else the thrusters, the default.
pub const AOCS_ACTUATION_AUTO: aocs_actuation = 0;
/// The reaction wheels.
pub const AOCS_ACTUATION_WHEELS: aocs_actuation = 1;
/// The thrusters.
pub const AOCS_ACTUATION_THRUSTERS: aocs_actuation = 2;

/// How the thrusters realise a three-axis torque (`aocs_mode_profile.thrusters`).
pub type aocs_thruster_modulation = u8;
/// The PWPF of `aocs_thrusters_config` when present (§9.3.2), else on-times straight
/// from the torque, then the paired-set selection (§9.2.2); the default.
pub const AOCS_THRUSTERS_PWPF: aocs_thruster_modulation = 0;
/// One pulse per axis and sample (§9.4, `aocs_profile_parameters.pwm_law`), then the
/// paired-set selection.
pub const AOCS_THRUSTERS_PWM: aocs_thruster_modulation = 1;
/// The selection by region of exactly four thrusters (§9.5).
pub const AOCS_THRUSTERS_FOUR_THRUSTER: aocs_thruster_modulation = 2;

/// A pulse-width law (`aocs_profile_parameters.pwm_law`).
pub type aocs_pwm_law = u8;
/// `tp = T_sam tor/(F Δ)` (Eq. 9.4.6), the default.
pub const AOCS_PWM_MOMENTUM_MATCHED: aocs_pwm_law = 0;
/// `tp = tor/(F Δ)` (Eq. 9.4.4).
pub const AOCS_PWM_UNIT_IMPULSE: aocs_pwm_law = 1;

/// The methods one mode flies; all zero is the default profile.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct aocs_mode_profile {
    /// `AOCS_LAW_X`.
    pub law: aocs_law,
    /// Rotation sequence of `AOCS_LAW_EULER_ANGLE`: 0..5 for 123, 132, 213, 231, 312, 321
    /// (ignored by the other laws).
    pub euler_sequence: u8,
    /// `AOCS_SOURCE_X`.
    pub source: aocs_attitude_source,
    /// `AOCS_ACTUATION_X`.
    pub actuation: aocs_actuation,
    /// `AOCS_THRUSTERS_X`.
    pub thrusters: aocs_thruster_modulation,
}

/// Parameters of the methods the profiles choose.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_profile_parameters {
    /// Zero of the PI network of `AOCS_LAW_PID`, `K_i = K ω_z` [rad/s].
    pub integral_zero: aocs_real,
    /// Bound on each axis' integral torque, fraction of the torque limit, in (0, 1].
    pub integral_limit_fraction: aocs_real,
    /// Bandwidth of the `AOCS_SOURCE_GYROLESS` rate filter [rad/s].
    pub rate_filter_bandwidth: aocs_real,
    /// Longest star-tracker gap before that filter restarts \[s\].
    pub rate_filter_max_gap: aocs_real,
    /// Bandwidth of the `AOCS_SOURCE_GYROLESS` rate from the measured directions
    /// (magnetometer, sun), flown while the star tracker does not track [rad/s].
    pub vector_rate_bandwidth: aocs_real,
    /// Longest gap without a direction before that rate restarts \[s\].
    pub vector_rate_max_gap: aocs_real,
    /// Noise-filter time constant τ of `AOCS_LAW_FILTERED_PD` (Eq. 9.4.5) \[s\].
    pub filter_time_constant: aocs_real,
    /// Integrator zero ω_z of `AOCS_LAW_FILTERED_PD` [rad/s]; 0 for no integrator.
    pub integrator_zero: aocs_real,
    /// `AOCS_PWM_X`: the pulse-width law of `AOCS_THRUSTERS_PWM`.
    pub pwm_law: aocs_pwm_law,
}

impl TryFrom<&aocs_mode_profile> for ModeProfile {
    type Error = ConfigError;

    fn try_from(p: &aocs_mode_profile) -> Result<Self, ConfigError> {
        let sequence = || EulerSequence::ALL.get(usize::from(p.euler_sequence)).copied();
        let law = match p.law {
            AOCS_LAW_QUATERNION => LawChoice::Quaternion,
            AOCS_LAW_EULER_ANGLE => LawChoice::EulerAngle(sequence().ok_or(out_of_range("profile.euler_sequence"))?),
            AOCS_LAW_DCM => LawChoice::Dcm,
            AOCS_LAW_EULER_AXIS => LawChoice::EulerAxis,
            AOCS_LAW_PID => LawChoice::Pid,
            AOCS_LAW_TIME_OPTIMAL => LawChoice::TimeOptimal,
            AOCS_LAW_FILTERED_PD => LawChoice::FilteredPd,
            _ => return Err(out_of_range("profile.law")),
        };
        let source = match p.source {
            AOCS_SOURCE_MEKF => AttitudeSource::Mekf,
            AOCS_SOURCE_GYROLESS => AttitudeSource::Gyroless,
            AOCS_SOURCE_DIRECT => AttitudeSource::Direct,
            _ => return Err(out_of_range("profile.source")),
        };
        let actuation = match p.actuation {
            AOCS_ACTUATION_AUTO => Actuation::Auto,
            AOCS_ACTUATION_WHEELS => Actuation::Wheels,
            AOCS_ACTUATION_THRUSTERS => Actuation::Thrusters,
            _ => return Err(out_of_range("profile.actuation")),
        };
        let thrusters = match p.thrusters {
            AOCS_THRUSTERS_PWPF => ThrusterModulation::Pwpf,
            AOCS_THRUSTERS_PWM => ThrusterModulation::Pwm,
            AOCS_THRUSTERS_FOUR_THRUSTER => ThrusterModulation::FourThruster,
            _ => return Err(out_of_range("profile.thrusters")),
        };
        Ok(Self { law, source, actuation, thrusters })
    }
}

impl From<&ModeProfile> for aocs_mode_profile {
    fn from(p: &ModeProfile) -> Self {
        let euler_sequence = match p.law {
            LawChoice::EulerAngle(s) => EulerSequence::ALL.iter().position(|x| *x == s).unwrap_or(0),
            _ => 0,
        };
        Self {
            law: p.law.code(),
            euler_sequence: u8::try_from(euler_sequence).unwrap_or(0),
            source: p.source as u8,
            actuation: p.actuation as u8,
            thrusters: p.thrusters as u8,
        }
    }
}

impl TryFrom<&aocs_profile_parameters> for ProfileParameters {
    type Error = ConfigError;

    fn try_from(p: &aocs_profile_parameters) -> Result<Self, ConfigError> {
        let pwm = match p.pwm_law {
            AOCS_PWM_MOMENTUM_MATCHED => PwmLaw::MomentumMatched,
            AOCS_PWM_UNIT_IMPULSE => PwmLaw::UnitImpulse,
            _ => return Err(out_of_range("profile_parameters.pwm_law")),
        };
        Ok(Self {
            integral: IntegralConfig { zero: p.integral_zero, limit_fraction: p.integral_limit_fraction },
            rate_filter: RateEstimatorConfig { bandwidth: p.rate_filter_bandwidth, max_gap: p.rate_filter_max_gap },
            vector_rate: VectorRateConfig { bandwidth: p.vector_rate_bandwidth, max_gap: p.vector_rate_max_gap },
            filtered_pd: FilteredPdConfig {
                filter_time_constant: p.filter_time_constant,
                integrator_zero: (p.integrator_zero != 0.0).then_some(p.integrator_zero),
            },
            pwm,
        })
    }
}

impl From<&ProfileParameters> for aocs_profile_parameters {
    fn from(p: &ProfileParameters) -> Self {
        Self {
            integral_zero: p.integral.zero,
            integral_limit_fraction: p.integral.limit_fraction,
            rate_filter_bandwidth: p.rate_filter.bandwidth,
            rate_filter_max_gap: p.rate_filter.max_gap,
            vector_rate_bandwidth: p.vector_rate.bandwidth,
            vector_rate_max_gap: p.vector_rate.max_gap,
            filter_time_constant: p.filtered_pd.filter_time_constant,
            integrator_zero: p.filtered_pd.integrator_zero.unwrap_or(0.0),
            pwm_law: p.pwm as u8,
        }
    }
}
