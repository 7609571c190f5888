//! `aocs_fsw_config`: the flight software's `FswConfig` as C structs, filled field by
//! field. Conventions, the same everywhere:
//!
//! - every Rust `Option` field `x` is the pair `uint8_t has_x` (0: absent) and `x`,
//!   which is ignored while `has_x` is 0;
//! - in arrays of optional items (the transitions of a mode) each item has `used`;
//! - flags are `uint8_t`, any non-zero value true; counts and indices `uint32_t`;
//! - enumerations are integer codes (`AOCS_*` constants); an unknown code is rejected
//!   by `aocs_fsw_init` with `AOCS_PROBLEM_OUT_OF_RANGE`;
//! - vectors are `aocs_real[3]` in body axes unless the field says otherwise,
//!   quaternions `aocs_real[4]` scalar last (Sidi Eq. A.4.2).
//!
//! Every configuration the flight software accepts can be written this way; the
//! examples (`aocs_fsw_config_example_three_axis()` and the others) round-trip exactly
//! (`tests/config_round_trip.rs`).

use crate::abi::{AOCS_MAX_WHEELS, aocs_real};
use crate::convert::{byte, c3, count, flag, index, optional, out_of_range, present, quat, v3};
use crate::mission::{aocs_engine_config, aocs_momentum_wheel_config, aocs_spin_config, aocs_thrusters_config};
use crate::profile::aocs_profile_parameters;
use crate::sequence::aocs_sequence_config;
use aocs_fsw::actuation::{BdotConfig, WheelSaturation, WheelSetConfig};
use aocs_fsw::estimation::MekfConfig;
use aocs_fsw::fsw::{
    EstimatorConfig, InputLimits, PointingConfig, RateDampingConfig, SlewLimits, SunPointingConfig, UnloadingConfig,
    WheelsConfig,
};
use aocs_fsw::modes::SensorStatus;
use aocs_fsw::modes::fdir::{DropoutConfig, FdirConfig, MonitorConfig};
use aocs_fsw::momentum::{MagneticUnloadingConfig, NullSpaceTarget, UnloadTriggerConfig};
use aocs_fsw::slew::ThreeAxisTimeOptimalConfig;
use aocs_fsw::{ConfigError, FswConfig};

/// Everything `aocs_fsw_init` needs (the Rust `FswConfig`), checked once there.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_fsw_config {
    /// FSW cycle period \[s\]: call `aocs_fsw_step` this often.
    pub period: aocs_real,
    /// Principal moments of inertia [kg·m²], for gain design.
    pub inertia: [aocs_real; 3],
    /// The mission sequence: modes, transitions, timeouts, fault fallbacks.
    pub sequence: aocs_sequence_config,
    /// Plausibility limits of the input checks.
    pub input_limits: aocs_input_limits,
    /// Which sensors are fitted: faults of sensors that are not fitted are not raised.
    pub fitted_sensors: aocs_sensor_set,
    /// Attitude determination.
    pub estimator: aocs_estimator_config,
    /// Whether reaction wheels are fitted.
    pub has_wheels: u8,
    /// Reaction wheels.
    pub wheels: aocs_wheels_config,
    /// Whether magnetic torquers are fitted.
    pub has_max_dipole: u8,
    /// Saturation dipole of each magnetic torquer [A·m²].
    pub max_dipole: aocs_real,
    /// Whether magnetic unloading runs (needs wheels and torquers).
    pub has_unloading: u8,
    /// Magnetic unloading of the wheels (Sidi §7.5).
    pub unloading: aocs_unloading_config,
    /// Three-axis pointing law (Sidi Eq. 7.2.15).
    pub pointing: aocs_pointing_config,
    /// Rate damping.
    pub rate_damping: aocs_rate_damping_config,
    /// Sun pointing (sun acquisition, sun pointing and safe modes).
    pub sun_pointing: aocs_sun_pointing_config,
    /// Slews.
    pub slew: aocs_slew_limits,
    /// Initial inertial pointing target of fine pointing (reference -> body),
    /// scalar last.
    pub initial_target: [aocs_real; 4],
    /// Whether reaction thrusters are fitted (the GEO and spinning missions).
    pub has_thrusters: u8,
    /// Reaction thrusters.
    pub thrusters: aocs_thrusters_config,
    /// Whether an apogee boost motor is fitted.
    pub has_engine: u8,
    /// Apogee boost motor.
    pub engine: aocs_engine_config,
    /// Whether a momentum wheel with the bias loops of normal mode is fitted.
    pub has_momentum_wheel: u8,
    /// Momentum wheel and bias loops.
    pub momentum_wheel: aocs_momentum_wheel_config,
    /// Whether the spin-stabilised modes are configured.
    pub has_spin: u8,
    /// Spin-stabilised modes (Sidi Ch. 6).
    pub spin: aocs_spin_config,
    /// Fault detectors.
    pub fdir: aocs_fdir_config,
    /// Parameters of the laws and sources the modes' profiles choose.
    pub profile_parameters: aocs_profile_parameters,
}

/// Plausibility limits of the input checks.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_input_limits {
    /// Largest believable gyro rate per axis [rad/s].
    pub max_gyro_rate: aocs_real,
    /// Largest believable wheel speed [rad/s].
    pub max_wheel_speed: aocs_real,
    /// Largest deviation of a star-tracker quaternion's norm from 1.
    pub quaternion_norm_tolerance: aocs_real,
    /// Largest believable time between two frames, in FSW periods; a longer forward jump
    /// raises `AOCS_FAULT_TIME_JUMP` and the cycle uses one nominal period.
    pub max_time_step: aocs_real,
}

/// One flag per sensor (fitted sensors).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct aocs_sensor_set {
    /// Rate gyro.
    pub gyro: u8,
    /// Star tracker.
    pub star_tracker: u8,
    /// Fine sun sensor.
    pub sun: u8,
    /// Coarse sun sensors.
    pub coarse_sun: u8,
    /// Infrared earth sensor.
    pub earth: u8,
    /// Magnetometer.
    pub magnetometer: u8,
}

/// The multiplicative extended Kalman filter's gyro noise, initial uncertainty and gate.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_mekf_config {
    /// Gyro angle random walk σ_v [rad/√s] (rate white-noise density).
    pub gyro_angle_random_walk: aocs_real,
    /// Gyro rate (bias) random walk σ_u [rad/s^1.5].
    pub gyro_rate_random_walk: aocs_real,
    /// Initial 1-σ attitude uncertainty per axis \[rad\].
    pub initial_attitude_sigma: aocs_real,
    /// Initial 1-σ gyro-bias uncertainty per axis [rad/s].
    pub initial_bias_sigma: aocs_real,
    /// Innovation gate: updates whose normalised innovation squared exceeds this
    /// chi-square value (3 degrees of freedom) are rejected (16.3 for 99.9 %).
    pub innovation_gate: aocs_real,
}

/// Attitude determination: the filter and the noise of each attitude sensor.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_estimator_config {
    /// The filter.
    pub mekf: aocs_mekf_config,
    /// Star-tracker 1-σ noise per axis \[rad\].
    pub star_tracker_sigma: aocs_real,
    /// Fine sun sensor 1-σ noise per axis \[rad\].
    pub sun_sigma: aocs_real,
    /// Coarse sun sensor 1-σ noise per axis \[rad\].
    pub coarse_sun_sigma: aocs_real,
    /// Earth sensor 1-σ noise per axis \[rad\].
    pub earth_sigma: aocs_real,
    /// Magnetometer direction 1-σ noise per axis \[rad\].
    pub magnetometer_sigma: aocs_real,
}

/// How wheel torques beyond their limits are brought back (`aocs_wheel_set_config`).
pub type aocs_wheel_saturation = u8;
/// Scale the whole wheel-torque vector by one factor: the body torque keeps its
/// direction and no null-space momentum is injected (Sidi Eq. 7.3.24 kept).
pub const AOCS_SATURATION_SCALE_VECTOR: aocs_wheel_saturation = 0;
/// Clip each wheel to its limit separately (Sidi §7.3.5), loading the null space.
pub const AOCS_SATURATION_CLIP_EACH: aocs_wheel_saturation = 1;

/// The reaction-wheel geometry, torque limits and saturation policy (Sidi §7.3.4).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_wheel_set_config {
    /// Number of wheels fitted, 3 ..= `AOCS_MAX_WHEELS`; slots beyond it are ignored.
    pub count: u32,
    /// Saturation handling (`AOCS_SATURATION_*`).
    pub saturation: aocs_wheel_saturation,
    /// Spin axis of each wheel in body axes (normalised at construction).
    pub axes: [[aocs_real; 3]; AOCS_MAX_WHEELS],
    /// Motor torque limit of each wheel [N·m].
    pub max_torque: [aocs_real; AOCS_MAX_WHEELS],
}

/// What the null-space momentum of a redundant wheel set is driven to (Sidi §7.3.5).
pub type aocs_null_space_kind = u8;
/// Zero: minimum wheel-momentum norm for the body momentum (Sidi Eq. 7.3.27).
pub const AOCS_NULL_SPACE_ZERO: aocs_null_space_kind = 0;
/// The null-space part of `bias_speed` (wheels idling at a bias, away from zero speed).
pub const AOCS_NULL_SPACE_BIAS_SPEED: aocs_null_space_kind = 1;

/// Null-space target of the wheel momentum.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_null_space_target {
    /// `AOCS_NULL_SPACE_*`.
    pub kind: aocs_null_space_kind,
    /// For `AOCS_NULL_SPACE_BIAS_SPEED`: wheel speeds [rad/s] whose null-space part is
    /// the target, e.g. `b·(1, -1, 1, -1)` for the book's set.
    pub bias_speed: [aocs_real; AOCS_MAX_WHEELS],
}

/// The reaction-wheel assembly as the flight software knows it.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_wheels_config {
    /// Geometry, torque limits and saturation policy (Sidi §7.3.4).
    pub set: aocs_wheel_set_config,
    /// Spin inertia of each wheel [kg·m²] (slots beyond `set.count` unused).
    pub inertia: [aocs_real; AOCS_MAX_WHEELS],
    /// Whether the null-space momentum is managed.
    pub has_null_space_gain: u8,
    /// Decay rate of the null-space momentum of redundant sets [1/s] (Sidi §7.3.5).
    pub null_space_gain: aocs_real,
    /// What the null-space momentum is driven to.
    pub null_space_target: aocs_null_space_target,
}

/// The cross-product law of magnetic unloading (Sidi Eq. 7.5.1).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_magnetic_unloading_config {
    /// Unloading gain `k` of Eq. 7.5.1 [1/s] (N·m per N·m·s).
    pub gain: aocs_real,
    /// Nominal (bias) wheel momentum `h_N` in body axes [N·m·s].
    pub nominal_momentum: [aocs_real; 3],
    /// Saturation dipole of each rod [A·m²]; the whole dipole vector is scaled to it.
    pub max_dipole: aocs_real,
    /// Smallest usable field magnitude \[T\]; below it the rods are switched off.
    pub min_field: aocs_real,
}

/// Hysteresis trigger on an excess momentum.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_unload_trigger_config {
    /// Excess momentum above which unloading starts [N·m·s].
    pub start: aocs_real,
    /// Excess momentum below which unloading stops [N·m·s]; below `start`.
    pub stop: aocs_real,
}

/// Magnetic unloading of the wheels (Sidi §7.5) with its hysteresis trigger.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_unloading_config {
    /// Cross-product law (gain, nominal momentum, dipole limit).
    pub law: aocs_magnetic_unloading_config,
    /// Start/stop thresholds on the excess momentum norm [N·m·s].
    pub trigger: aocs_unload_trigger_config,
}

/// The three-axis pointing law (Sidi Eq. 7.2.15) and its loop shape.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_pointing_config {
    /// Closed-loop natural frequency ωn [rad/s] (gains from Sidi Eq. 7.6.7).
    pub natural_frequency: aocs_real,
    /// Damping ratio ζ.
    pub damping: aocs_real,
    /// Per-axis torque limit of the law [N·m]; the vector is scaled as a whole.
    pub torque_limit: [aocs_real; 3],
}

/// B-dot rate damping with the magnetic torquers, `M = -k Ḃ`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_bdot_config {
    /// Gain `k` [A·m²·s/T].
    pub gain: aocs_real,
    /// Saturation dipole of each rod [A·m²]; the whole vector is scaled to it.
    pub max_dipole: aocs_real,
}

/// Rate damping after separation or tumbling.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_rate_damping_config {
    /// Whether B-dot runs (needs torquers).
    pub has_bdot: u8,
    /// B-dot with the magnetic torquers.
    pub bdot: aocs_bdot_config,
    /// Whether the wheels damp the rate.
    pub has_wheel_gain: u8,
    /// Rate-feedback gain of the wheels, `T = -K_d ω` [N·m·s/rad].
    pub wheel_gain: [aocs_real; 3],
}

/// Sun pointing (sun acquisition, sun pointing and safe modes, Sidi Table 1.1 events 5-6).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_sun_pointing_config {
    /// Body axis to point at the sun (Sidi §1.2: -X_B), unit vector.
    pub body_axis: [aocs_real; 3],
    /// Roll rate about the sun line once pointed [rad/s] (Table 1.1: 0.5 deg/s).
    pub roll_rate: aocs_real,
    /// Body rate commanded while the sun is not seen (sun search) [rad/s].
    pub search_rate: [aocs_real; 3],
}

/// The per-axis quasi-time-optimal slew law of Sidi §7.6 (switching curve Eq. 7.6.21,
/// delay compensation Eq. 7.6.23, linear near the target).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_time_optimal_config {
    /// Principal inertias [kg·m²], each > 0.
    pub inertia: [aocs_real; 3],
    /// Nominal maximum torque per axis [N·m], each > 0.
    pub torque_max: [aocs_real; 3],
    /// Linear-range natural frequency ωn [rad/s], > 0.
    pub wn: aocs_real,
    /// Linear-range damping ratio ξ, > 0.
    pub zeta: aocs_real,
    /// Margin factor p, < 1.
    pub margin: aocs_real,
    /// Maximum loop delay Δt \[s\], >= 0.
    pub delay: aocs_real,
}

/// How the slew mode turns to its target: a profiled eigen-axis slew within rate and
/// acceleration limits, or the time-optimal law of Sidi §7.6.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_slew_limits {
    /// Eigen-axis rate limit [rad/s].
    pub max_rate: aocs_real,
    /// Eigen-axis acceleration limit [rad/s²].
    pub max_acceleration: aocs_real,
    /// Whether the per-axis time-optimal law flies instead of the profile.
    pub has_time_optimal: u8,
    /// The time-optimal law.
    pub time_optimal: aocs_time_optimal_config,
}

/// The residual filter, threshold and persistence of one fault detector.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_monitor_config {
    /// Threshold on the norm of the filtered residual [unit of the residual].
    pub threshold: aocs_real,
    /// Time constant τ of the residual filter \[s\].
    pub time_constant: aocs_real,
    /// Time the filtered residual must stay above the threshold \[s\].
    pub persistence: aocs_real,
}

/// Largest gaps without a valid reading before the dropout fault \[s\].
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_dropout_config {
    /// Whether the gyro is monitored.
    pub has_gyro: u8,
    /// Rate gyro \[s\].
    pub gyro: aocs_real,
    /// Whether the star tracker is monitored.
    pub has_star_tracker: u8,
    /// Star tracker \[s\].
    pub star_tracker: aocs_real,
    /// Whether the sun sensors are monitored.
    pub has_sun: u8,
    /// Sun sensors, fine or coarse, outside predicted eclipses \[s\].
    pub sun: aocs_real,
    /// Whether the earth sensor is monitored.
    pub has_earth: u8,
    /// Earth sensor \[s\].
    pub earth: aocs_real,
    /// Whether the magnetometer is monitored.
    pub has_magnetometer: u8,
    /// Magnetometer \[s\].
    pub magnetometer: aocs_real,
}

/// Fault detection beyond the per-frame input checks; an absent detector is off.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct aocs_fdir_config {
    /// Whether the gyro is checked against the star tracker.
    pub has_gyro_check: u8,
    /// Gyro minus star-tracker rate; threshold [rad/s]. Recovery: bias re-estimated.
    pub gyro_check: aocs_monitor_config,
    /// Whether the wheels are checked.
    pub has_wheel_check: u8,
    /// Commanded wheel torque minus `J ΔΩ/Δt`; threshold [N·m]. Recovery: the wheel is
    /// isolated (Sidi §7.3.4).
    pub wheel_check: aocs_monitor_config,
    /// Whether the thrusters are checked.
    pub has_thruster_check: u8,
    /// Commanded thruster torque minus `I ω̇ + ω × h`; threshold [N·m]. Recovery: the
    /// redundant branch (Sidi §1.2.1).
    pub thruster_check: aocs_monitor_config,
    /// Largest gaps without valid readings.
    pub dropout: aocs_dropout_config,
    /// Whether a rejected star tracker re-initialises the estimator.
    pub has_reacquire_after: u8,
    /// Time a valid star tracker may be rejected by the estimator before it is
    /// re-initialised from it \[s\].
    pub reacquire_after: aocs_real,
}

impl TryFrom<&aocs_fsw_config> for FswConfig {
    type Error = ConfigError;

    /// The Rust configuration (enumeration codes checked; values are checked by
    /// `Fsw::try_new`).
    fn try_from(c: &aocs_fsw_config) -> Result<Self, ConfigError> {
        Ok(FswConfig {
            period: c.period,
            inertia: v3(&c.inertia),
            sequence: (&c.sequence).try_into()?,
            input_limits: InputLimits {
                max_gyro_rate: c.input_limits.max_gyro_rate,
                max_wheel_speed: c.input_limits.max_wheel_speed,
                quaternion_norm_tolerance: c.input_limits.quaternion_norm_tolerance,
                max_time_step: c.input_limits.max_time_step,
            },
            fitted_sensors: sensor_status(&c.fitted_sensors),
            estimator: estimator(&c.estimator),
            wheels: optional(c.has_wheels, &c.wheels, wheels)?,
            max_dipole: flag(c.has_max_dipole).then_some(c.max_dipole),
            unloading: flag(c.has_unloading).then(|| unloading(&c.unloading)),
            pointing: PointingConfig {
                natural_frequency: c.pointing.natural_frequency,
                damping: c.pointing.damping,
                torque_limit: v3(&c.pointing.torque_limit),
            },
            rate_damping: RateDampingConfig {
                bdot: flag(c.rate_damping.has_bdot).then_some(BdotConfig {
                    gain: c.rate_damping.bdot.gain,
                    max_dipole: c.rate_damping.bdot.max_dipole,
                }),
                wheel_gain: flag(c.rate_damping.has_wheel_gain).then(|| v3(&c.rate_damping.wheel_gain)),
            },
            sun_pointing: SunPointingConfig {
                body_axis: v3(&c.sun_pointing.body_axis),
                roll_rate: c.sun_pointing.roll_rate,
                search_rate: v3(&c.sun_pointing.search_rate),
            },
            slew: SlewLimits {
                max_rate: c.slew.max_rate,
                max_acceleration: c.slew.max_acceleration,
                time_optimal: flag(c.slew.has_time_optimal).then(|| time_optimal(&c.slew.time_optimal)),
            },
            initial_target: quat(&c.initial_target),
            thrusters: optional(c.has_thrusters, &c.thrusters, |t| t.try_into())?,
            engine: flag(c.has_engine).then(|| (&c.engine).into()),
            momentum_wheel: flag(c.has_momentum_wheel).then(|| (&c.momentum_wheel).into()),
            spin: optional(c.has_spin, &c.spin, |s| s.try_into())?,
            fdir: fdir(&c.fdir),
            profile_parameters: (&c.profile_parameters).try_into()?,
        })
    }
}

impl From<&FswConfig> for aocs_fsw_config {
    fn from(c: &FswConfig) -> Self {
        let (has_wheels, wheels) = present(&c.wheels, wheels_c);
        let (has_max_dipole, max_dipole) = present(&c.max_dipole, |&m| m);
        let (has_unloading, unloading) = present(&c.unloading, unloading_c);
        let (has_bdot, bdot) =
            present(&c.rate_damping.bdot, |b| aocs_bdot_config { gain: b.gain, max_dipole: b.max_dipole });
        let (has_wheel_gain, wheel_gain) = present(&c.rate_damping.wheel_gain, c3);
        let (has_time_optimal, time_optimal) = present(&c.slew.time_optimal, time_optimal_c);
        let (has_thrusters, thrusters) = present(&c.thrusters, |x| aocs_thrusters_config::from(x));
        let (has_engine, engine) = present(&c.engine, |x| aocs_engine_config::from(x));
        let (has_momentum_wheel, momentum_wheel) = present(&c.momentum_wheel, |x| aocs_momentum_wheel_config::from(x));
        let (has_spin, spin) = present(&c.spin, |x| aocs_spin_config::from(x));
        aocs_fsw_config {
            period: c.period,
            inertia: c3(&c.inertia),
            sequence: (&c.sequence).into(),
            input_limits: aocs_input_limits {
                max_gyro_rate: c.input_limits.max_gyro_rate,
                max_wheel_speed: c.input_limits.max_wheel_speed,
                quaternion_norm_tolerance: c.input_limits.quaternion_norm_tolerance,
                max_time_step: c.input_limits.max_time_step,
            },
            fitted_sensors: sensor_set(&c.fitted_sensors),
            estimator: estimator_c(&c.estimator),
            has_wheels,
            wheels,
            has_max_dipole,
            max_dipole,
            has_unloading,
            unloading,
            pointing: aocs_pointing_config {
                natural_frequency: c.pointing.natural_frequency,
                damping: c.pointing.damping,
                torque_limit: c3(&c.pointing.torque_limit),
            },
            rate_damping: aocs_rate_damping_config { has_bdot, bdot, has_wheel_gain, wheel_gain },
            sun_pointing: aocs_sun_pointing_config {
                body_axis: c3(&c.sun_pointing.body_axis),
                roll_rate: c.sun_pointing.roll_rate,
                search_rate: c3(&c.sun_pointing.search_rate),
            },
            slew: aocs_slew_limits {
                max_rate: c.slew.max_rate,
                max_acceleration: c.slew.max_acceleration,
                has_time_optimal,
                time_optimal,
            },
            initial_target: c.initial_target.q,
            has_thrusters,
            thrusters,
            has_engine,
            engine,
            has_momentum_wheel,
            momentum_wheel,
            has_spin,
            spin,
            fdir: fdir_c(&c.fdir),
            profile_parameters: (&c.profile_parameters).into(),
        }
    }
}

pub(crate) fn sensor_status(s: &aocs_sensor_set) -> SensorStatus {
    SensorStatus {
        gyro: flag(s.gyro),
        star_tracker: flag(s.star_tracker),
        sun: flag(s.sun),
        coarse_sun: flag(s.coarse_sun),
        earth: flag(s.earth),
        magnetometer: flag(s.magnetometer),
    }
}

pub(crate) fn sensor_set(s: &SensorStatus) -> aocs_sensor_set {
    aocs_sensor_set {
        gyro: byte(s.gyro),
        star_tracker: byte(s.star_tracker),
        sun: byte(s.sun),
        coarse_sun: byte(s.coarse_sun),
        earth: byte(s.earth),
        magnetometer: byte(s.magnetometer),
    }
}

fn estimator(e: &aocs_estimator_config) -> EstimatorConfig {
    let m = &e.mekf;
    EstimatorConfig {
        mekf: MekfConfig {
            gyro_angle_random_walk: m.gyro_angle_random_walk,
            gyro_rate_random_walk: m.gyro_rate_random_walk,
            initial_attitude_sigma: m.initial_attitude_sigma,
            initial_bias_sigma: m.initial_bias_sigma,
            innovation_gate: m.innovation_gate,
        },
        star_tracker_sigma: e.star_tracker_sigma,
        sun_sigma: e.sun_sigma,
        coarse_sun_sigma: e.coarse_sun_sigma,
        earth_sigma: e.earth_sigma,
        magnetometer_sigma: e.magnetometer_sigma,
    }
}

fn estimator_c(e: &EstimatorConfig) -> aocs_estimator_config {
    let m = &e.mekf;
    aocs_estimator_config {
        mekf: aocs_mekf_config {
            gyro_angle_random_walk: m.gyro_angle_random_walk,
            gyro_rate_random_walk: m.gyro_rate_random_walk,
            initial_attitude_sigma: m.initial_attitude_sigma,
            initial_bias_sigma: m.initial_bias_sigma,
            innovation_gate: m.innovation_gate,
        },
        star_tracker_sigma: e.star_tracker_sigma,
        sun_sigma: e.sun_sigma,
        coarse_sun_sigma: e.coarse_sun_sigma,
        earth_sigma: e.earth_sigma,
        magnetometer_sigma: e.magnetometer_sigma,
    }
}

fn wheels(w: &aocs_wheels_config) -> Result<WheelsConfig, ConfigError> {
    let saturation = match w.set.saturation {
        AOCS_SATURATION_SCALE_VECTOR => WheelSaturation::ScaleVector,
        AOCS_SATURATION_CLIP_EACH => WheelSaturation::ClipEach,
        _ => return Err(out_of_range("wheels.set.saturation")),
    };
    let null_space_target = match w.null_space_target.kind {
        AOCS_NULL_SPACE_ZERO => NullSpaceTarget::Zero,
        AOCS_NULL_SPACE_BIAS_SPEED => NullSpaceTarget::BiasSpeed(w.null_space_target.bias_speed),
        _ => return Err(out_of_range("wheels.null_space_target.kind")),
    };
    Ok(WheelsConfig {
        set: WheelSetConfig {
            count: index(w.set.count),
            axes: w.set.axes.map(|a| v3(&a)),
            max_torque: w.set.max_torque,
            saturation,
        },
        inertia: w.inertia,
        null_space_gain: flag(w.has_null_space_gain).then_some(w.null_space_gain),
        null_space_target,
    })
}

fn wheels_c(w: &WheelsConfig) -> aocs_wheels_config {
    let (has_null_space_gain, null_space_gain) = present(&w.null_space_gain, |&g| g);
    let null_space_target = match w.null_space_target {
        NullSpaceTarget::Zero => aocs_null_space_target::default(),
        NullSpaceTarget::BiasSpeed(bias_speed) => {
            aocs_null_space_target { kind: AOCS_NULL_SPACE_BIAS_SPEED, bias_speed }
        }
    };
    aocs_wheels_config {
        set: aocs_wheel_set_config {
            count: count(w.set.count),
            saturation: match w.set.saturation {
                WheelSaturation::ScaleVector => AOCS_SATURATION_SCALE_VECTOR,
                WheelSaturation::ClipEach => AOCS_SATURATION_CLIP_EACH,
            },
            axes: w.set.axes.map(|a| c3(&a)),
            max_torque: w.set.max_torque,
        },
        inertia: w.inertia,
        has_null_space_gain,
        null_space_gain,
        null_space_target,
    }
}

fn unloading(u: &aocs_unloading_config) -> UnloadingConfig {
    UnloadingConfig {
        law: MagneticUnloadingConfig {
            gain: u.law.gain,
            nominal_momentum: v3(&u.law.nominal_momentum),
            max_dipole: u.law.max_dipole,
            min_field: u.law.min_field,
        },
        trigger: trigger(&u.trigger),
    }
}

fn unloading_c(u: &UnloadingConfig) -> aocs_unloading_config {
    aocs_unloading_config {
        law: aocs_magnetic_unloading_config {
            gain: u.law.gain,
            nominal_momentum: c3(&u.law.nominal_momentum),
            max_dipole: u.law.max_dipole,
            min_field: u.law.min_field,
        },
        trigger: trigger_c(&u.trigger),
    }
}

pub(crate) fn trigger(t: &aocs_unload_trigger_config) -> UnloadTriggerConfig {
    UnloadTriggerConfig { start: t.start, stop: t.stop }
}

pub(crate) fn trigger_c(t: &UnloadTriggerConfig) -> aocs_unload_trigger_config {
    aocs_unload_trigger_config { start: t.start, stop: t.stop }
}

fn time_optimal(t: &aocs_time_optimal_config) -> ThreeAxisTimeOptimalConfig {
    ThreeAxisTimeOptimalConfig {
        inertia: v3(&t.inertia),
        torque_max: v3(&t.torque_max),
        wn: t.wn,
        zeta: t.zeta,
        margin: t.margin,
        delay: t.delay,
    }
}

fn time_optimal_c(t: &ThreeAxisTimeOptimalConfig) -> aocs_time_optimal_config {
    aocs_time_optimal_config {
        inertia: c3(&t.inertia),
        torque_max: c3(&t.torque_max),
        wn: t.wn,
        zeta: t.zeta,
        margin: t.margin,
        delay: t.delay,
    }
}

fn monitor(m: &aocs_monitor_config) -> MonitorConfig {
    MonitorConfig { threshold: m.threshold, time_constant: m.time_constant, persistence: m.persistence }
}

fn monitor_c(m: &MonitorConfig) -> aocs_monitor_config {
    aocs_monitor_config { threshold: m.threshold, time_constant: m.time_constant, persistence: m.persistence }
}

fn fdir(f: &aocs_fdir_config) -> FdirConfig {
    let d = &f.dropout;
    FdirConfig {
        gyro_check: flag(f.has_gyro_check).then(|| monitor(&f.gyro_check)),
        wheel_check: flag(f.has_wheel_check).then(|| monitor(&f.wheel_check)),
        thruster_check: flag(f.has_thruster_check).then(|| monitor(&f.thruster_check)),
        dropout: DropoutConfig {
            gyro: flag(d.has_gyro).then_some(d.gyro),
            star_tracker: flag(d.has_star_tracker).then_some(d.star_tracker),
            sun: flag(d.has_sun).then_some(d.sun),
            earth: flag(d.has_earth).then_some(d.earth),
            magnetometer: flag(d.has_magnetometer).then_some(d.magnetometer),
        },
        reacquire_after: flag(f.has_reacquire_after).then_some(f.reacquire_after),
    }
}

fn fdir_c(f: &FdirConfig) -> aocs_fdir_config {
    let d = &f.dropout;
    let (has_gyro_check, gyro_check) = present(&f.gyro_check, monitor_c);
    let (has_wheel_check, wheel_check) = present(&f.wheel_check, monitor_c);
    let (has_thruster_check, thruster_check) = present(&f.thruster_check, monitor_c);
    let (has_gyro, gyro) = present(&d.gyro, |&x| x);
    let (has_star_tracker, star_tracker) = present(&d.star_tracker, |&x| x);
    let (has_sun, sun) = present(&d.sun, |&x| x);
    let (has_earth, earth) = present(&d.earth, |&x| x);
    let (has_magnetometer, magnetometer) = present(&d.magnetometer, |&x| x);
    let (has_reacquire_after, reacquire_after) = present(&f.reacquire_after, |&x| x);
    aocs_fdir_config {
        has_gyro_check,
        gyro_check,
        has_wheel_check,
        wheel_check,
        has_thruster_check,
        thruster_check,
        dropout: aocs_dropout_config {
            has_gyro,
            gyro,
            has_star_tracker,
            star_tracker,
            has_sun,
            sun,
            has_earth,
            earth,
            has_magnetometer,
            magnetometer,
        },
        has_reacquire_after,
        reacquire_after,
    }
}
