//! Edge types: the scenario file exactly as written, in the file's units.
//!
//! These are deserialised from TOML with unknown keys rejected; every dimensioned key
//! carries its unit as a suffix. Nothing here is SI unless the suffix says so:
//! conversion of degrees, rpm and arcseconds into SI happens in [`super::si`] only.
//! The reference of every key (unit, default, range) is [`super::keys::KEYS`].

use serde::{Deserialize, Serialize};

/// The scenario schema version this build reads.
pub const SCHEMA_VERSION: i64 = 1;

/// A whole scenario file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Schema version; must equal [`SCHEMA_VERSION`].
    pub schema_version: i64,
    /// Short name, used in the default output directory.
    pub name: String,
    /// One-line description (shown by `aocs list`).
    #[serde(default)]
    pub description: String,
    /// Simulation rates and length.
    pub sim: Sim,
    /// The spacecraft.
    pub spacecraft: Spacecraft,
    /// The orbit.
    #[serde(default)]
    pub orbit: Orbit,
    /// Flight-software configuration.
    #[serde(default)]
    pub fsw: super::edge_fsw::Fsw,
    /// Telecommands at times.
    #[serde(default)]
    pub timeline: Vec<TimelineEntry>,
    /// Faults injected at times.
    #[serde(default)]
    pub faults: Vec<FaultEntry>,
    /// Declared pass criteria of the full run.
    #[serde(default)]
    pub pass: Pass,
    /// The shorter variant used by the test suite (`aocs run --ci`).
    #[serde(default)]
    pub ci: Option<Ci>,
    /// How the spacecraft as built differs from the nominal one (`aocs mc`).
    #[serde(default, skip_serializing_if = "super::edge_dispersions::Dispersions::is_empty")]
    pub dispersions: super::edge_dispersions::Dispersions,
}

/// `[sim]`: simulation length and fixed rates.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sim {
    /// Simulated duration [s].
    pub duration_s: f64,
    /// Dynamics integration step [s].
    #[serde(default = "default_dt_s")]
    pub dt_s: f64,
    /// Flight-software rate [Hz]; its period must be a whole number of dynamics steps.
    #[serde(default = "default_fsw_rate_hz")]
    pub fsw_rate_hz: f64,
    /// Telemetry log rate [Hz]; its period must be a whole number of dynamics steps.
    #[serde(default = "default_log_rate_hz")]
    pub log_rate_hz: f64,
    /// Random seed of sensor noise.
    #[serde(default)]
    pub seed: u64,
    /// Integrator of the plant dynamics.
    #[serde(default)]
    pub integrator: Integrator,
}

/// Integration method of the plant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Integrator {
    /// Classical fourth-order Runge-Kutta.
    #[default]
    Rk4,
}

fn default_dt_s() -> f64 {
    0.01
}
fn default_fsw_rate_hz() -> f64 {
    10.0
}
fn default_log_rate_hz() -> f64 {
    1.0
}

/// `[spacecraft]`: mass properties, actuators and sensors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spacecraft {
    /// Total mass [kg].
    pub mass_kg: f64,
    /// Inertia matrix about the centre of mass, body axes, rows [kg·m²].
    pub inertia_kg_m2: [[f64; 3]; 3],
    /// Initial attitude quaternion, body from reference, scalar last [-].
    #[serde(default = "default_q")]
    pub initial_attitude_q: [f64; 4],
    /// Initial body rate relative to inertial, body axes [deg/s].
    #[serde(default)]
    pub initial_rate_deg_s: [f64; 3],
    /// Solar-pressure area [m²].
    #[serde(default)]
    pub srp_area_m2: f64,
    /// Solar-pressure centre offset from the centre of mass, body axes [m].
    #[serde(default)]
    pub srp_cp_offset_m: [f64; 3],
    /// Residual magnetic dipole, body axes [A·m²].
    #[serde(default)]
    pub residual_dipole_am2: [f64; 3],
    /// Reaction or momentum wheels.
    #[serde(default)]
    pub wheels: Vec<Wheel>,
    /// Thrusters.
    #[serde(default)]
    pub thrusters: Vec<Thruster>,
    /// Apogee (liquid apogee) engine.
    #[serde(default)]
    pub engine: Option<Engine>,
    /// Magnetic torquers.
    #[serde(default)]
    pub torquers: Vec<Torquer>,
    /// Attitude sensors.
    #[serde(default)]
    pub sensors: Sensors,
}

fn default_q() -> [f64; 4] {
    [0.0, 0.0, 0.0, 1.0]
}

/// `[[spacecraft.wheels]]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Wheel {
    /// Spin axis, body axes (normalised on load) [-].
    pub axis: [f64; 3],
    /// Rotor inertia about the spin axis [kg·m²].
    pub inertia_kg_m2: f64,
    /// Torque limit [N·m].
    pub max_torque_nm: f64,
    /// Speed limit [rpm].
    pub max_speed_rpm: f64,
    /// Initial speed [rpm].
    #[serde(default)]
    pub initial_speed_rpm: f64,
    /// Tachometer resolution: counts per revolution in its 0.1 s gate [-].
    #[serde(default = "default_tachometer_counts")]
    pub tachometer_counts_per_rev: f64,
}

fn default_tachometer_counts() -> f64 {
    64.0
}

/// `[[spacecraft.thrusters]]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Thruster {
    /// Position from the centre of mass, body axes [m].
    pub position_m: [f64; 3],
    /// Force direction, body axes (normalised on load) [-].
    pub direction: [f64; 3],
    /// Thrust when on [N].
    pub force_n: f64,
    /// Minimum on-time [s].
    #[serde(default)]
    pub min_on_time_s: f64,
    /// Specific impulse [s].
    #[serde(default = "default_isp_s")]
    pub isp_s: f64,
    /// The set whose latch valve feeds it (Sidi §1.2.1, App. C.2); the primary set's
    /// thrusters are listed before the redundant set's.
    #[serde(default)]
    pub branch: ThrusterBranch,
}

/// `spacecraft.thrusters[].branch`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ThrusterBranch {
    /// Set A, flown from start-up.
    #[default]
    Primary,
    /// Set B, flown once the flight software isolates set A.
    Redundant,
}

impl From<ThrusterBranch> for aocs_fsw::fsw::ThrusterBranch {
    fn from(b: ThrusterBranch) -> Self {
        match b {
            ThrusterBranch::Primary => Self::Primary,
            ThrusterBranch::Redundant => Self::Redundant,
        }
    }
}

fn default_isp_s() -> f64 {
    220.0
}

/// `[spacecraft.engine]`: the apogee engine (Sidi §1.2.1: 420 N) as the plant models it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Engine {
    /// Thrust [N].
    pub thrust_n: f64,
    /// Specific impulse [s].
    pub isp_s: f64,
    /// Where the nominal thrust line is applied, from the centre of mass, body axes [m].
    pub position_m: [f64; 3],
    /// Nominal thrust direction, body axes (normalised on load) [-].
    pub direction: [f64; 3],
    /// Angle between the actual and the nominal thrust direction [deg].
    #[serde(default)]
    pub misalignment_deg: f64,
    /// Azimuth of the misalignment about the nominal direction [deg].
    #[serde(default)]
    pub misalignment_azimuth_deg: f64,
}

/// `[[spacecraft.torquers]]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Torquer {
    /// Dipole axis, body axes (normalised on load) [-].
    pub axis: [f64; 3],
    /// Dipole saturation [A·m²].
    pub max_dipole_am2: f64,
}

/// `[spacecraft.sensors]`: each sensor is present when its table is.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sensors {
    /// Rate-integrating gyro package.
    #[serde(default)]
    pub gyro: Option<Gyro>,
    /// Star tracker.
    #[serde(default)]
    pub star_tracker: Option<StarTracker>,
    /// Sun sensor.
    #[serde(default)]
    pub sun_sensor: Option<SunSensor>,
    /// Coarse sun sensors (wide field).
    #[serde(default)]
    pub coarse_sun_sensor: Option<CoarseSunSensor>,
    /// Earth (horizon) sensor.
    #[serde(default)]
    pub earth_sensor: Option<EarthSensor>,
    /// Three-axis magnetometer.
    #[serde(default)]
    pub magnetometer: Option<Magnetometer>,
}

/// `[spacecraft.sensors.gyro]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Gyro {
    /// White rate noise, one sigma per sample [deg/s].
    #[serde(default)]
    pub noise_deg_s: f64,
    /// Constant bias, body axes [deg/s].
    #[serde(default)]
    pub bias_deg_s: [f64; 3],
}

/// `[spacecraft.sensors.star_tracker]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StarTracker {
    /// Attitude noise per axis, one sigma [arcsec].
    #[serde(default)]
    pub noise_arcsec: f64,
    /// Exclusion half-angle about the sun [deg].
    #[serde(default)]
    pub sun_exclusion_deg: f64,
    /// Constant attitude bias (misalignment), a small rotation per body axis [arcsec].
    #[serde(default = "default_star_tracker_bias")]
    pub bias_arcsec: [f64; 3],
}

fn default_star_tracker_bias() -> [f64; 3] {
    [3.0; 3]
}

/// `[spacecraft.sensors.sun_sensor]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SunSensor {
    /// Direction noise, one sigma [deg].
    #[serde(default)]
    pub noise_deg: f64,
    /// Field-of-view half-angle about the boresight [deg].
    #[serde(default = "default_sun_fov_deg")]
    pub fov_deg: f64,
    /// Boresight, body axes (normalised on load) [-].
    #[serde(default = "default_boresight")]
    pub boresight: [f64; 3],
}

fn default_sun_fov_deg() -> f64 {
    60.0
}
fn default_boresight() -> [f64; 3] {
    [0.0, 0.0, 1.0]
}

/// `[spacecraft.sensors.coarse_sun_sensor]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoarseSunSensor {
    /// Direction noise, one sigma [deg].
    #[serde(default = "default_coarse_noise_deg")]
    pub noise_deg: f64,
}

fn default_coarse_noise_deg() -> f64 {
    1.0
}

/// `[spacecraft.sensors.earth_sensor]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EarthSensor {
    /// Roll and pitch noise, one sigma [deg].
    #[serde(default)]
    pub noise_deg: f64,
}

/// `[spacecraft.sensors.magnetometer]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Magnetometer {
    /// Field noise per axis, one sigma [nT].
    #[serde(default)]
    pub noise_nt: f64,
}

/// `[orbit]`: Keplerian elements at the epoch and the perturbations modelled.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Orbit {
    /// Semi-major axis [m].
    #[serde(default = "default_sma_m")]
    pub semi_major_axis_m: f64,
    /// Eccentricity [-].
    #[serde(default)]
    pub eccentricity: f64,
    /// Inclination [deg].
    #[serde(default)]
    pub inclination_deg: f64,
    /// Right ascension of the ascending node [deg].
    #[serde(default)]
    pub raan_deg: f64,
    /// Argument of perigee [deg].
    #[serde(default)]
    pub arg_perigee_deg: f64,
    /// True anomaly at the epoch [deg].
    #[serde(default)]
    pub true_anomaly_deg: f64,
    /// Epoch as days since J2000.0 (2000-01-01 12:00 TT) [day].
    #[serde(default)]
    pub epoch_j2000_day: f64,
    /// Gravity-gradient torque on.
    #[serde(default = "yes")]
    pub gravity_gradient: bool,
    /// Solar-radiation-pressure torque on.
    #[serde(default)]
    pub solar_pressure: bool,
    /// Residual-dipole magnetic torque on.
    #[serde(default)]
    pub magnetic: bool,
    /// J2 orbit perturbation on.
    #[serde(default)]
    pub j2: bool,
}

impl Default for Orbit {
    fn default() -> Self {
        Self {
            semi_major_axis_m: default_sma_m(),
            eccentricity: 0.0,
            inclination_deg: 0.0,
            raan_deg: 0.0,
            arg_perigee_deg: 0.0,
            true_anomaly_deg: 0.0,
            epoch_j2000_day: 0.0,
            gravity_gradient: true,
            solar_pressure: false,
            magnetic: false,
            j2: false,
        }
    }
}

fn default_sma_m() -> f64 {
    7.0e6
}
fn yes() -> bool {
    true
}

/// `[[timeline]]`: one telecommand at a time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimelineEntry {
    /// When the command is sent [s].
    pub time_s: f64,
    /// The command.
    pub command: CommandKind,
    /// Target mode (`set_mode`).
    #[serde(default)]
    pub mode: Option<String>,
    /// Target attitude, body from inertial, as roll, pitch, yaw of the 3-2-1 sequence
    /// (`point_at`) [deg].
    #[serde(default)]
    pub target_euler_deg: Option<[f64; 3]>,
    /// Wheel index from 0 (`set_wheel_health`).
    #[serde(default)]
    pub wheel: Option<usize>,
    /// Whether the wheel may be used (`set_wheel_health`).
    #[serde(default)]
    pub healthy: Option<bool>,
    /// Velocity increment of the next apogee burn (`load_burn`) [m/s].
    #[serde(default)]
    pub delta_v_m_s: Option<f64>,
    /// Longest duration of the next apogee burn (`load_burn`) [s].
    #[serde(default)]
    pub max_duration_s: Option<f64>,
    /// Thruster branch to fly (`select_thruster_branch`).
    #[serde(default)]
    pub branch: Option<ThrusterBranch>,
}

/// Telecommands a timeline can send (the flight software's `Telecommand`s).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CommandKind {
    /// Force a mode (needs `mode`).
    SetMode,
    /// Set the pointing target and the end attitude of the next slew (needs
    /// `target_euler_deg`).
    PointAt,
    /// Mark a wheel failed or recovered (needs `wheel` and `healthy`).
    SetWheelHealth,
    /// Load the next apogee burn, active at once (needs `delta_v_m_s` and
    /// `max_duration_s`).
    LoadBurn,
    /// Fly a thruster branch, declared usable (needs `branch`).
    SelectThrusterBranch,
}

/// `[[faults]]`: one fault injected into the plant at a time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FaultEntry {
    /// When the fault starts [s].
    pub time_s: f64,
    /// What fails.
    pub kind: FaultKind,
    /// Wheel or thruster index, from 0 (wheel and thruster faults).
    #[serde(default)]
    pub index: Option<usize>,
    /// Sensor affected (sensor faults).
    #[serde(default)]
    pub sensor: Option<SensorKind>,
    /// Bias added to the sensor (`sensor_bias_jump`): [deg/s] for the gyro, [deg] otherwise.
    #[serde(default)]
    pub bias: Option<[f64; 3]>,
    /// How long the fault lasts; absent means until the end [s].
    #[serde(default)]
    pub duration_s: Option<f64>,
}

/// Faults the plant can suffer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FaultKind {
    /// The wheel gives no torque and spins down freely.
    WheelFailure,
    /// The wheel is stuck at its speed.
    WheelStuck,
    /// A step in a sensor's bias.
    SensorBiasJump,
    /// The sensor gives no valid output.
    SensorDropout,
    /// The thruster fires continuously.
    ThrusterStuckOn,
    /// The thruster does not fire.
    ThrusterStuckOff,
}

/// Sensors a fault can address.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SensorKind {
    /// `[spacecraft.sensors.gyro]`.
    Gyro,
    /// `[spacecraft.sensors.star_tracker]`.
    StarTracker,
    /// `[spacecraft.sensors.sun_sensor]`.
    SunSensor,
    /// `[spacecraft.sensors.coarse_sun_sensor]`.
    CoarseSunSensor,
    /// `[spacecraft.sensors.earth_sensor]`.
    EarthSensor,
    /// `[spacecraft.sensors.magnetometer]`.
    Magnetometer,
}

/// `[pass]` (and `[ci.pass]`): declared criteria; each one present is evaluated.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pass {
    /// Mode the run must end in.
    #[serde(default)]
    pub final_mode: Option<String>,
    /// Modes the run must enter in this order, from its initial mode (others may come
    /// between).
    #[serde(default)]
    pub mode_sequence: Option<Vec<String>>,
    /// Largest allowed attitude error (any axis) after `pointing_after_s` [deg].
    #[serde(default)]
    pub max_pointing_error_deg: Option<f64>,
    /// Start of the pointing window [s].
    #[serde(default)]
    pub pointing_after_s: f64,
    /// Time after each mode entry left out of that mode's error statistics [s].
    #[serde(default)]
    pub settle_s: f64,
    /// Largest allowed body rate magnitude at the end [deg/s].
    #[serde(default)]
    pub max_final_rate_deg_s: Option<f64>,
    /// Largest allowed wheel speed over the whole run [rpm].
    #[serde(default)]
    pub max_wheel_speed_rpm: Option<f64>,
    /// Largest allowed total thruster on-time [s].
    #[serde(default)]
    pub max_thruster_on_time_s: Option<f64>,
    /// Smallest allowed angle between body +Z at the start and at the end (how far a
    /// spinner's axis was precessed) [deg].
    #[serde(default)]
    pub min_spin_axis_travel_deg: Option<f64>,
    /// Largest allowed angle between body +Z at the start and at the end [deg].
    #[serde(default)]
    pub max_spin_axis_travel_deg: Option<f64>,
}

/// `[ci]`: the shorter variant of the scenario for the test suite.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Ci {
    /// Simulated duration of the CI variant [s].
    pub duration_s: f64,
    /// Criteria of the CI variant (replace `[pass]`).
    #[serde(default)]
    pub pass: Pass,
}
