//! Edge types of the `[fsw]` table: the flight software's gains, limits and mission
//! sequence, in the file's units (converted by [`crate::resolve::fsw_config`]). Keys
//! are described as in [`super::edge`].

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::edge::SensorKind;
use super::edge_mission::{ApogeeBoost, MomentumWheel, Spin, Thrusters};
use super::names;
use super::schema::{closed, ge, gt, half_open};

/// `[fsw]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Fsw {
    /// Mode the flight software starts in (a mode name).
    #[serde(default = "default_initial_mode")]
    #[schemars(transform = names::modes)]
    pub initial_mode: String,
    /// Initial pointing target, body from inertial, roll-pitch-yaw of the 3-2-1
    /// sequence \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = closed(-180.0, 180.0))]
    pub initial_target_euler_deg: [f64; 3],
    /// Attitude determination (MEKF) and the sensor noise it assumes.
    #[serde(default)]
    pub estimator: Estimator,
    /// Three-axis quaternion law (Sidi Eq. 7.2.15), gains from Eq. 7.6.7.
    #[serde(default)]
    pub pointing: Pointing,
    /// Rate damping after separation or tumbling.
    #[serde(default)]
    pub rate_damping: RateDamping,
    /// Sun acquisition, sun pointing and safe mode.
    #[serde(default)]
    pub sun_pointing: SunPointing,
    /// Slews: profiled eigen-axis limits, and the time-optimal law's parameters.
    #[serde(default)]
    pub slew: Slew,
    /// The integral action of modes flying the `pid` law.
    #[serde(default)]
    pub pid: Pid,
    /// The rate estimator of modes flying the `gyroless` source.
    #[serde(default)]
    pub gyroless: Gyroless,
    /// The network of modes flying the `filtered_pd` law.
    #[serde(default)]
    pub filtered_pd: FilteredPd,
    /// Wheel management (3 or more `spacecraft.wheels`).
    #[serde(default)]
    pub wheels: Wheels,
    /// Magnetic unloading (Sidi §7.5; absent: none).
    #[serde(default)]
    pub unloading: Option<Unloading>,
    /// The flight software's use of `spacecraft.thrusters`, selected as in Sidi §9.2.2
    /// (absent: none).
    #[serde(default)]
    pub thrusters: Option<Thrusters>,
    /// The apogee burn ended by its delta-V (absent: none; needs `[spacecraft.engine]`,
    /// the mass is `spacecraft.mass_kg`).
    #[serde(default)]
    pub apogee_boost: Option<ApogeeBoost>,
    /// The momentum wheel and the bias loops of normal mode (Sidi §1.2, Ch. 8; absent:
    /// none).
    #[serde(default)]
    pub momentum_wheel: Option<MomentumWheel>,
    /// The spin-stabilised modes about +Z_B (Sidi Ch. 6; absent: none; needs
    /// `[fsw.thrusters]`).
    #[serde(default)]
    pub spin: Option<Spin>,
    /// Fault detection: each detector is on when its threshold or gap is given.
    #[serde(default)]
    pub fdir: Fdir,
    /// The mission sequence: the rules of every mode used (`safe` is added, terminal,
    /// when not listed).
    #[serde(default)]
    pub modes: Vec<ModeRules>,
}

impl Default for Fsw {
    fn default() -> Self {
        Self {
            initial_mode: default_initial_mode(),
            initial_target_euler_deg: [0.0; 3],
            estimator: Estimator::default(),
            pointing: Pointing::default(),
            rate_damping: RateDamping::default(),
            sun_pointing: SunPointing::default(),
            slew: Slew::default(),
            pid: Pid::default(),
            gyroless: Gyroless::default(),
            filtered_pd: FilteredPd::default(),
            wheels: Wheels::default(),
            unloading: None,
            thrusters: None,
            apogee_boost: None,
            momentum_wheel: None,
            spin: None,
            fdir: Fdir::default(),
            modes: Vec::new(),
        }
    }
}

fn default_initial_mode() -> String {
    "standby".to_owned()
}

macro_rules! defaults {
    ($ty:ident { $($field:ident : $value:expr),* $(,)? }) => {
        impl Default for $ty {
            fn default() -> Self {
                Self { $($field: $value),* }
            }
        }
    };
}

/// `[fsw.estimator]`: the multiplicative extended Kalman filter and sensor noise.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Estimator {
    /// Gyro angle random walk [deg/√s].
    #[schemars(extend("x-unit" = "deg/√s"), transform = gt(0.0))]
    pub gyro_arw_deg_rt_s: f64,
    /// Gyro rate random walk [deg/s^1.5].
    #[schemars(extend("x-unit" = "deg/s^1.5"), transform = gt(0.0))]
    pub gyro_rrw_deg_s_rt_s: f64,
    /// Initial attitude 1-σ per axis \[deg\].
    #[schemars(extend("x-unit" = "deg"), transform = gt(0.0))]
    pub initial_attitude_sigma_deg: f64,
    /// Initial gyro-bias 1-σ per axis [deg/s].
    #[schemars(extend("x-unit" = "deg/s"), transform = gt(0.0))]
    pub initial_bias_sigma_deg_s: f64,
    /// Innovation gate (chi-square, 3 degrees of freedom) [-].
    #[schemars(extend("x-unit" = "-"), transform = gt(0.0))]
    pub innovation_gate: f64,
    /// Star-tracker 1-σ per axis \[arcsec\].
    #[schemars(extend("x-unit" = "arcsec"), transform = gt(0.0))]
    pub star_tracker_sigma_arcsec: f64,
    /// Fine sun sensor 1-σ \[deg\].
    #[schemars(extend("x-unit" = "deg"), transform = gt(0.0))]
    pub sun_sigma_deg: f64,
    /// Coarse sun sensor 1-σ \[deg\].
    #[schemars(extend("x-unit" = "deg"), transform = gt(0.0))]
    pub coarse_sun_sigma_deg: f64,
    /// Earth sensor 1-σ \[deg\].
    #[schemars(extend("x-unit" = "deg"), transform = gt(0.0))]
    pub earth_sigma_deg: f64,
    /// Magnetometer direction 1-σ \[deg\].
    #[schemars(extend("x-unit" = "deg"), transform = gt(0.0))]
    pub magnetometer_sigma_deg: f64,
}

defaults!(Estimator {
    gyro_arw_deg_rt_s: 5.7e-4,
    gyro_rrw_deg_s_rt_s: 5.7e-7,
    initial_attitude_sigma_deg: 3.0,
    initial_bias_sigma_deg_s: 0.003,
    innovation_gate: 1000.0,
    star_tracker_sigma_arcsec: 5.0,
    sun_sigma_deg: 0.05,
    coarse_sun_sigma_deg: 1.0,
    earth_sigma_deg: 0.1,
    magnetometer_sigma_deg: 1.0,
});

/// `[fsw.pointing]`: the quaternion error law (Sidi Eq. 7.2.15).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Pointing {
    /// Closed-loop natural frequency [rad/s].
    #[schemars(extend("x-unit" = "rad/s"), transform = gt(0.0))]
    pub natural_frequency_rad_s: f64,
    /// Damping ratio [-].
    #[schemars(extend("x-unit" = "-"), transform = gt(0.0))]
    pub damping: f64,
    /// Per-axis torque limit of the law [N·m].
    #[schemars(extend("x-unit" = "N·m"), transform = gt(0.0))]
    pub torque_limit_nm: [f64; 3],
}

defaults!(Pointing { natural_frequency_rad_s: 0.1, damping: 0.9, torque_limit_nm: [0.2; 3] });

/// `[fsw.rate_damping]`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct RateDamping {
    /// B-dot gain (needs `spacecraft.torquers`; absent: no B-dot) [A·m²·s/T].
    #[schemars(extend("x-unit" = "A·m²·s/T"), transform = gt(0.0))]
    pub bdot_gain_am2_s_t: Option<f64>,
    /// Wheel rate-feedback gain per axis (absent: none) [N·m·s/rad].
    #[schemars(extend("x-unit" = "N·m·s/rad"), transform = ge(0.0))]
    pub wheel_gain_nms: Option<[f64; 3]>,
}

/// `[fsw.sun_pointing]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct SunPointing {
    /// Body axis pointed at the sun [-].
    #[schemars(extend("x-unit" = "-"))]
    pub body_axis: [f64; 3],
    /// Roll rate about the sun line once pointed [deg/s].
    #[schemars(extend("x-unit" = "deg/s"))]
    pub roll_rate_deg_s: f64,
    /// Body rate of the sun search [deg/s].
    #[schemars(extend("x-unit" = "deg/s"))]
    pub search_rate_deg_s: [f64; 3],
}

defaults!(SunPointing { body_axis: [-1.0, 0.0, 0.0], roll_rate_deg_s: 0.0, search_rate_deg_s: [0.0, 0.0, 0.5] });

/// `[fsw.slew]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Slew {
    /// Eigen-axis rate limit [deg/s].
    #[schemars(extend("x-unit" = "deg/s"), transform = gt(0.0))]
    pub max_rate_deg_s: f64,
    /// Eigen-axis acceleration limit [deg/s²].
    #[schemars(extend("x-unit" = "deg/s²"), transform = gt(0.0))]
    pub max_acceleration_deg_s2: f64,
    /// Margin factor p of the switching curve (Eq. 7.6.23) [-].
    #[schemars(extend("x-unit" = "-"), transform = half_open(-1.0, 1.0))]
    pub time_optimal_margin: f64,
    /// Largest loop delay Δt compensated (Eq. 7.6.23) \[s\].
    #[schemars(extend("x-unit" = "s"), transform = ge(0.0))]
    pub time_optimal_delay_s: f64,
}

defaults!(Slew {
    max_rate_deg_s: 1.0,
    max_acceleration_deg_s2: 0.05,
    time_optimal_margin: 0.0,
    time_optimal_delay_s: 0.0,
});

/// Wheel saturation handling (Sidi §7.3.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Saturation {
    /// Scale the whole torque vector.
    #[default]
    ScaleVector,
    /// Clip each wheel.
    ClipEach,
}

/// `[fsw.wheels]`: how the flight software manages the wheels of `[spacecraft]`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Wheels {
    /// Saturation handling (Sidi §7.3.4).
    pub saturation: Saturation,
    /// Null-space momentum decay rate (Sidi §7.3.5; absent: no management) [1/s].
    #[schemars(extend("x-unit" = "1/s"), transform = gt(0.0))]
    pub null_space_gain_per_s: Option<f64>,
    /// Null-space bias speed per wheel (absent: drive the null space to zero) \[rpm\].
    #[schemars(extend("x-unit" = "rpm"))]
    pub bias_speed_rpm: Option<Vec<f64>>,
}

/// `[fsw.unloading]`: magnetic unloading (Sidi §7.5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Unloading {
    /// Gain of Eq. 7.5.1 [1/s].
    #[schemars(extend("x-unit" = "1/s"), transform = gt(0.0))]
    pub gain_per_s: f64,
    /// Nominal wheel momentum, body axes [N·m·s].
    #[serde(default)]
    #[schemars(extend("x-unit" = "N·m·s"))]
    pub nominal_momentum_nms: [f64; 3],
    /// Smallest usable field \[T\].
    #[serde(default = "default_min_field_t")]
    #[schemars(extend("x-unit" = "T"), transform = gt(0.0))]
    pub min_field_t: f64,
    /// Excess momentum that starts unloading [N·m·s].
    #[schemars(extend("x-unit" = "N·m·s"), transform = gt(0.0))]
    pub start_nms: f64,
    /// Excess momentum that stops it (below `start_nms`) [N·m·s].
    #[schemars(extend("x-unit" = "N·m·s"), transform = ge(0.0))]
    pub stop_nms: f64,
}

fn default_min_field_t() -> f64 {
    1e-6
}

/// `[[fsw.modes]]`: the rules of one mode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ModeRules {
    /// The mode (a mode name).
    #[schemars(transform = names::modes)]
    pub mode: String,
    /// Transitions out of the mode, evaluated in order (at most 4).
    #[serde(default)]
    pub transitions: Vec<Transition>,
    /// Watchdog on the mode's duration \[s\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub timeout_s: Option<f64>,
    /// Mode entered when the watchdog expires.
    #[serde(default)]
    #[schemars(transform = names::modes)]
    pub timeout_to: Option<String>,
    /// Attitude error that sends the mode to `safe` \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = gt(0.0))]
    pub max_attitude_error_deg: Option<f64>,
    /// Body rate that sends the mode to `safe` [deg/s].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg/s"), transform = gt(0.0))]
    pub max_rate_deg_s: Option<f64>,
    /// Faults (names) that send the mode to `safe`.
    #[serde(default)]
    #[schemars(transform = names::faults)]
    pub safe_on: Vec<String>,
    /// Persistence of a fault or limit violation before the fallback \[s\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "s"), transform = ge(0.0))]
    pub fault_hold_s: f64,
    /// Attitude law of a three-axis mode (Sidi §7.2, §7.6).
    #[serde(default)]
    pub law: Law,
    /// Rotation sequence of the `euler_angle` law, axes in the order applied (required
    /// with it).
    #[serde(default)]
    pub euler_sequence: Option<Sequence>,
    /// Where the mode's attitude and rate come from.
    #[serde(default)]
    pub estimator: Source,
    /// Actuators of a three-axis mode's torque.
    #[serde(default)]
    pub actuation: Actuation,
    /// Modulation of a three-axis mode's torque on the thrusters.
    #[serde(default)]
    pub thrusters: ThrusterModulation,
}

/// An attitude law.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Law {
    /// Quaternion error law (Eq. 7.2.15).
    #[default]
    Quaternion,
    /// Euler-angle error law (Eq. 7.2.2) in `euler_sequence`, relative to the target.
    EulerAngle,
    /// Direction-cosine error-matrix law (Eq. 7.2.10).
    Dcm,
    /// Euler-axis law (Eq. 7.2.12).
    EulerAxis,
    /// The quaternion law with integral action (`[fsw.pid]`, Eq. 5.2.1).
    Pid,
    /// Per-axis quasi-time-optimal law (§7.6; `[fsw.slew]` margin and delay).
    TimeOptimal,
    /// The PD and noise-filter network of the PWM loop on the attitude error alone
    /// (Eq. 9.4.5, `[fsw.filtered_pd]`, with the integrator of Example 9.4.1).
    FilteredPd,
}

/// An Euler rotation sequence, axes in the order applied (1 = X, 2 = Y, 3 = Z).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
pub enum Sequence {
    /// X, Y, Z.
    #[serde(rename = "123")]
    S123,
    /// X, Z, Y.
    #[serde(rename = "132")]
    S132,
    /// Y, X, Z (the §7.2.5 comparison).
    #[serde(rename = "213")]
    S213,
    /// Y, Z, X.
    #[serde(rename = "231")]
    S231,
    /// Z, X, Y.
    #[serde(rename = "312")]
    S312,
    /// Z, Y, X (yaw, pitch, roll).
    #[serde(rename = "321")]
    S321,
}

/// An attitude and rate source.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Source {
    /// The MEKF on the gyros and the attitude sensors.
    #[default]
    Mekf,
    /// The star tracker and the rate estimated from it (Sidi §7.2.6, `[fsw.gyroless]`).
    Gyroless,
    /// The star tracker and the gyro as measured.
    Direct,
}

/// The actuators of a three-axis torque.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Actuation {
    /// The reaction wheels when fitted, else the thrusters.
    #[default]
    Auto,
    /// The reaction wheels (Sidi §7.3.4).
    Wheels,
    /// The thrusters through `[fsw.thrusters]`' modulator (Sidi §9.3).
    Thrusters,
}

/// How the thrusters realise a three-axis torque.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ThrusterModulation {
    /// `[fsw.thrusters.pwpf]` per axis when given (Sidi §9.3.2), else on-times straight
    /// from the torque, then the paired-set selection (§9.2.2).
    #[default]
    Pwpf,
    /// One pulse per axis and sample (Sidi §9.4, `[fsw.thrusters.pwm]`), then the
    /// paired-set selection.
    Pwm,
    /// The selection by region of exactly four thrusters (Sidi §9.5), their torques
    /// from `spacecraft.thrusters`.
    FourThruster,
}

/// `[fsw.filtered_pd]`: the network of the `filtered_pd` law, `(K + K_d s)/(1 + τ s)`
/// by Tustin (Sidi Eq. 9.4.5) with `K`, `K_d` from `[fsw.pointing]`, times the optional
/// integrator `1 + ω_z/s` (exact Tustin, zero at ω_z).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct FilteredPd {
    /// Noise-filter time constant τ \[s\].
    #[schemars(extend("x-unit" = "s"), transform = ge(0.0))]
    pub filter_time_constant_s: f64,
    /// Integrator zero ω_z, well below the crossover (absent: no integrator) [rad/s].
    #[schemars(extend("x-unit" = "rad/s"), transform = gt(0.0))]
    pub integrator_zero_rad_s: Option<f64>,
}

defaults!(FilteredPd { filter_time_constant_s: 0.3, integrator_zero_rad_s: None });

/// `[fsw.pid]`: the integral action of the `pid` law.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Pid {
    /// Zero of the PI network `K (1 + ω_z/s)`, below the crossover [rad/s].
    #[schemars(extend("x-unit" = "rad/s"), transform = gt(0.0))]
    pub integral_zero_rad_s: f64,
    /// Bound on each axis' integral torque, fraction of the torque limit [-].
    #[schemars(extend("x-unit" = "-"), transform = closed(0.0, 1.0))]
    pub integral_limit_fraction: f64,
}

defaults!(Pid { integral_zero_rad_s: 0.01, integral_limit_fraction: 0.5 });

/// `[fsw.gyroless]`: the rate estimator of the `gyroless` source (Sidi §7.2.6).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Gyroless {
    /// Bandwidth of the two-stage noise filter [rad/s].
    #[schemars(extend("x-unit" = "rad/s"), transform = gt(0.0))]
    pub bandwidth_rad_s: f64,
    /// Longest star-tracker gap before the estimate restarts \[s\].
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub max_gap_s: f64,
    /// Bandwidth of the two-stage filter of the rate from the magnetometer's and the sun's
    /// directions, flown while the star tracker does not track [rad/s].
    #[schemars(extend("x-unit" = "rad/s"), transform = gt(0.0))]
    pub direction_bandwidth_rad_s: f64,
}

defaults!(Gyroless { bandwidth_rad_s: 1.0, max_gap_s: 1.0, direction_bandwidth_rad_s: 0.1 });

/// A guard kind.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum GuardKind {
    /// `attitude_deg` and `rate_deg_s`.
    AttitudeAndRateBelow,
    /// `rate_deg_s`.
    RateBelow,
    /// `sensor`.
    SensorValid,
    /// `elapsed_s`.
    ElapsedInMode,
    /// `at_s`.
    AtTime,
    /// `wheel_fraction`.
    WheelAtSpeed,
    /// No argument.
    BurnComplete,
}

/// `[[fsw.modes.transitions]]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Transition {
    /// Mode entered.
    #[schemars(transform = names::modes)]
    pub to: String,
    /// Condition.
    pub guard: GuardKind,
    /// Time the guard must hold \[s\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "s"), transform = ge(0.0))]
    pub hold_s: f64,
    /// Attitude-error limit (`attitude_and_rate_below`) \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = gt(0.0))]
    pub attitude_deg: Option<f64>,
    /// Rate limit (`attitude_and_rate_below`, `rate_below`) [deg/s].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg/s"), transform = gt(0.0))]
    pub rate_deg_s: Option<f64>,
    /// Sensor that must be valid (`sensor_valid`).
    #[serde(default)]
    pub sensor: Option<SensorKind>,
    /// Time in mode (`elapsed_in_mode`) \[s\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "s"), transform = ge(0.0))]
    pub elapsed_s: Option<f64>,
    /// On-board time (`at_time`) \[s\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "s"))]
    pub at_s: Option<f64>,
    /// Wheel momentum fraction of the bias (`wheel_at_speed`) [-].
    #[serde(default)]
    #[schemars(extend("x-unit" = "-"), transform = gt(0.0))]
    pub wheel_fraction: Option<f64>,
}

/// `[fsw.fdir]`: fault detection, isolation and recovery. A detector is on when its
/// threshold (or allowed gap) is given.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct Fdir {
    /// Gyro against star-tracker rate: threshold [deg/s].
    #[schemars(extend("x-unit" = "deg/s"), transform = gt(0.0))]
    pub gyro_check_deg_s: Option<f64>,
    /// Time constant of the gyro check's residual filter \[s\].
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub gyro_check_time_constant_s: f64,
    /// Persistence of the gyro check \[s\].
    #[schemars(extend("x-unit" = "s"), transform = ge(0.0))]
    pub gyro_check_persistence_s: f64,
    /// Commanded wheel torque against the measured speed change: threshold [N·m].
    #[schemars(extend("x-unit" = "N·m"), transform = gt(0.0))]
    pub wheel_check_nm: Option<f64>,
    /// Time constant of the wheel check's residual filter \[s\].
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub wheel_check_time_constant_s: f64,
    /// Persistence of the wheel check \[s\].
    #[schemars(extend("x-unit" = "s"), transform = ge(0.0))]
    pub wheel_check_persistence_s: f64,
    /// Commanded thruster torque against the measured body acceleration: threshold [N·m].
    #[schemars(extend("x-unit" = "N·m"), transform = gt(0.0))]
    pub thruster_check_nm: Option<f64>,
    /// Time constant of the thruster check's residual filter \[s\].
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub thruster_check_time_constant_s: f64,
    /// Persistence of the thruster check \[s\].
    #[schemars(extend("x-unit" = "s"), transform = ge(0.0))]
    pub thruster_check_persistence_s: f64,
    /// Longest gap without a valid gyro reading \[s\].
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub gyro_dropout_s: Option<f64>,
    /// Longest gap without a valid star-tracker reading \[s\].
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub star_tracker_dropout_s: Option<f64>,
    /// Longest gap without a valid sun reading outside predicted eclipses \[s\].
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub sun_dropout_s: Option<f64>,
    /// Longest gap without a valid earth-sensor reading \[s\].
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub earth_dropout_s: Option<f64>,
    /// Longest gap without a valid magnetometer reading \[s\].
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub magnetometer_dropout_s: Option<f64>,
    /// Time a valid star tracker may be rejected before the estimator restarts from it \[s\].
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub reacquire_after_s: Option<f64>,
}

defaults!(Fdir {
    gyro_check_deg_s: None,
    gyro_check_time_constant_s: 1.0,
    gyro_check_persistence_s: 5.0,
    wheel_check_nm: None,
    wheel_check_time_constant_s: 0.5,
    wheel_check_persistence_s: 1.0,
    thruster_check_nm: None,
    thruster_check_time_constant_s: 0.5,
    thruster_check_persistence_s: 1.0,
    gyro_dropout_s: None,
    star_tracker_dropout_s: None,
    sun_dropout_s: None,
    earth_dropout_s: None,
    magnetometer_dropout_s: None,
    reacquire_after_s: None,
});
