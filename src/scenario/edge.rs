//! Edge types: the scenario file exactly as written, in the file's units.
//!
//! These are deserialised from TOML with unknown keys rejected; every dimensioned key
//! carries its unit as a suffix. Nothing here is SI unless the suffix says so:
//! conversion of degrees, rpm and arcseconds into SI happens in
//! [`crate::resolve::units`] only.
//!
//! Each key is described once, here, and its JSON Schema ([`super::schema`]) is derived
//! from these types: the doc comment is its description, the serde default its default,
//! `#[schemars(extend("x-unit" = "s"))]` its unit (on every numeric key, `-` when
//! dimensionless; it applies to every number under the key) and a bound transform
//! ([`gt`], [`ge`], [`closed`], [`half_open`]) its range, applied to each element of an
//! array; a string key that takes a flight-software name has a [`names`] transform,
//! its choices. `aocs schema`, the range checks and `schema/scenario.schema.json` come
//! from that schema.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::edge_fsw::Sequence;
use super::names;
use super::schema::{closed, ge, gt, half_open, le};

/// The scenario schema version this build reads.
pub const SCHEMA_VERSION: i64 = 1;

/// A whole scenario file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Scenario schema version; this build reads 1 [-].
    #[schemars(extend("x-unit" = "-", "const" = SCHEMA_VERSION))]
    pub schema_version: i64,
    /// Short name, used in the default output directory.
    pub name: String,
    /// One-line description, shown by `aocs list`.
    #[serde(default)]
    pub description: String,
    /// Simulation length and fixed rates.
    pub sim: Sim,
    /// Mass properties, actuators and sensors.
    pub spacecraft: Spacecraft,
    /// Keplerian elements at the epoch and the perturbations modelled.
    #[serde(default)]
    pub orbit: Orbit,
    /// Flight-software configuration.
    #[serde(default)]
    pub fsw: super::edge_fsw::Fsw,
    /// Telecommands at times.
    #[serde(default)]
    pub timeline: Vec<TimelineEntry>,
    /// Faults injected into the plant at times.
    #[serde(default)]
    pub faults: Vec<FaultEntry>,
    /// Declared pass criteria of the full run; each one present is evaluated.
    #[serde(default)]
    pub pass: Pass,
    /// Shorter variant for the test suite (`aocs run --ci`).
    #[serde(default)]
    pub ci: Option<Ci>,
    /// How the truth differs from the nominal spacecraft: `aocs mc` draws each spread
    /// per run, `aocs run` applies `fixed` ones only.
    #[serde(default, skip_serializing_if = "super::edge_dispersions::Dispersions::is_empty")]
    #[schemars(extend("default" = {}))]
    pub dispersions: super::edge_dispersions::Dispersions,
}

/// `[sim]`: simulation length and fixed rates.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Sim {
    /// Simulated duration \[s\].
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub duration_s: f64,
    /// Dynamics integration step \[s\].
    #[serde(default = "default_dt_s")]
    #[schemars(extend("x-unit" = "s"), transform = closed(1e-6, 10.0))]
    pub dt_s: f64,
    /// Flight-software rate \[Hz\]; its period must be a whole number of `dt_s`.
    #[serde(default = "default_fsw_rate_hz")]
    #[schemars(extend("x-unit" = "Hz"), transform = gt(0.0))]
    pub fsw_rate_hz: f64,
    /// Telemetry log rate \[Hz\] of every channel group that `[sim.log]` leaves out;
    /// its period must be a whole number of `dt_s`.
    #[serde(default = "default_log_rate_hz")]
    #[schemars(extend("x-unit" = "Hz"), transform = gt(0.0))]
    pub log_rate_hz: f64,
    /// Log rate of each channel group.
    #[serde(default, skip_serializing_if = "LogRates::is_empty")]
    #[schemars(extend("default" = {}))]
    pub log: LogRates,
    /// Random seed of sensor noise (`--seed` overrides) [-].
    #[serde(default)]
    #[schemars(extend("x-unit" = "-"))]
    pub seed: u64,
    /// Integration method of the plant dynamics.
    #[serde(default)]
    pub integrator: Integrator,
}

/// `[sim.log]`: the log rate of each channel group \[Hz\], `sim.log_rate_hz` where left
/// out; 0 logs the group only at the start and the end of the run. A rate's period must
/// be a whole number of `sim.dt_s`. Events (`/fsw/events`, `/log`) are logged when they
/// happen.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LogRates {
    /// `/truth/attitude`, `/truth/attitude_error`, `/truth/orbit`, `/tf`, `/scene` \[Hz\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(extend("x-unit" = "Hz"), transform = ge(0.0))]
    pub truth_hz: Option<f64>,
    /// `/sensors/*` \[Hz\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(extend("x-unit" = "Hz"), transform = ge(0.0))]
    pub sensors_hz: Option<f64>,
    /// `/fsw/estimate`, `/fsw/attitude_error`, `/fsw/mode` \[Hz\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(extend("x-unit" = "Hz"), transform = ge(0.0))]
    pub estimate_hz: Option<f64>,
    /// `/fsw/law`, `/fsw/commands`, `/actuators/applied` \[Hz\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(extend("x-unit" = "Hz"), transform = ge(0.0))]
    pub commands_hz: Option<f64>,
    /// `/wheels` \[Hz\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(extend("x-unit" = "Hz"), transform = ge(0.0))]
    pub wheels_hz: Option<f64>,
}

impl LogRates {
    /// Whether no group has its own rate.
    pub fn is_empty(&self) -> bool {
        *self == Self::default()
    }

    /// The rates in [`crate::scenario::log_group::LogGroup::ALL`] order, `None` where left out.
    pub fn by_group(&self) -> [Option<f64>; 5] {
        [self.truth_hz, self.sensors_hz, self.estimate_hz, self.commands_hz, self.wheels_hz]
    }
}

/// Integration method of the plant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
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
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spacecraft {
    /// Total mass \[kg\].
    #[schemars(extend("x-unit" = "kg"), transform = gt(0.0))]
    pub mass_kg: f64,
    /// Inertia matrix about the centre of mass, body axes, rows; symmetric positive
    /// definite [kg·m²].
    #[schemars(extend("x-unit" = "kg·m²"))]
    pub inertia_kg_m2: [[f64; 3]; 3],
    /// Initial attitude quaternion, body from reference, scalar last; a norm within
    /// 1e-3 of 1 is normalised, with a note in the summary when it is off by more than
    /// 1e-6 (absent: the identity, or `initial_attitude_euler_deg`) [-].
    #[serde(default)]
    #[schemars(extend("x-unit" = "-"))]
    pub initial_attitude_q: Option<[f64; 4]>,
    /// Initial attitude, body from reference, as the angles about X, Y and Z (roll,
    /// pitch, yaw) of `initial_attitude_euler_sequence`; instead of
    /// `initial_attitude_q` \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = closed(-180.0, 180.0))]
    pub initial_attitude_euler_deg: Option<[f64; 3]>,
    /// Rotation sequence of `initial_attitude_euler_deg`, axes in the order applied.
    #[serde(default = "default_euler_sequence")]
    pub initial_attitude_euler_sequence: Sequence,
    /// Initial body rate relative to inertial, body axes [deg/s].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg/s"))]
    pub initial_rate_deg_s: [f64; 3],
    /// Solar-pressure area \[m²\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "m²"), transform = ge(0.0))]
    pub srp_area_m2: f64,
    /// Solar-pressure centre offset from the centre of mass, body axes \[m\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "m"))]
    pub srp_cp_offset_m: [f64; 3],
    /// A constant disturbance torque fixed in the body, body axes (the `D` of the Sidi
    /// §9.4 examples) [N·m].
    #[serde(default)]
    #[schemars(extend("x-unit" = "N·m"))]
    pub disturbance_torque_nm: [f64; 3],
    /// Residual magnetic dipole, body axes [A·m²].
    #[serde(default)]
    #[schemars(extend("x-unit" = "A·m²"))]
    pub residual_dipole_am2: [f64; 3],
    /// Reaction or momentum wheels; with any, they must span all three axes.
    #[serde(default)]
    pub wheels: Vec<Wheel>,
    /// Thrusters.
    #[serde(default)]
    pub thrusters: Vec<Thruster>,
    /// Apogee engine (Sidi §1.2.1); the plant fires it while the flight software
    /// commands it.
    #[serde(default)]
    pub engine: Option<Engine>,
    /// Magnetic torquers.
    #[serde(default)]
    pub torquers: Vec<Torquer>,
    /// Attitude sensors; each one is present when its table is.
    #[serde(default)]
    pub sensors: Sensors,
    /// Flexible panel pairs (Sidi §10.2.2), coupled to the body in the plant.
    #[serde(default)]
    pub appendages: Vec<super::edge_structure::Appendage>,
    /// Propellant tanks: with any, propellant use moves the plant's mass, centre of
    /// mass and inertia (their slosh modes coupled to the body, Sidi §10.4.3).
    #[serde(default)]
    pub tanks: Vec<super::edge_structure::Tank>,
}

fn default_euler_sequence() -> Sequence {
    Sequence::S321
}

/// `[[spacecraft.wheels]]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Wheel {
    /// Spin axis, body axes (normalised on load) [-].
    #[schemars(extend("x-unit" = "-"))]
    pub axis: [f64; 3],
    /// Rotor inertia about the spin axis [kg·m²].
    #[schemars(extend("x-unit" = "kg·m²"), transform = gt(0.0))]
    pub inertia_kg_m2: f64,
    /// Torque limit [N·m].
    #[schemars(extend("x-unit" = "N·m"), transform = gt(0.0))]
    pub max_torque_nm: f64,
    /// Speed limit ω_max \[rpm\]: the drive's accelerating torque falls to zero there
    /// (back-EMF, Sidi Fig. C.4.3), over `speed_limit_band_rpm` below it.
    #[schemars(extend("x-unit" = "rpm"), transform = gt(0.0))]
    pub max_speed_rpm: f64,
    /// Band below `max_speed_rpm` over which the accelerating torque falls linearly to
    /// zero, at most `max_speed_rpm` (default 5 % of it; 0 is a hard cut-off) \[rpm\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "rpm"), transform = ge(0.0))]
    pub speed_limit_band_rpm: Option<f64>,
    /// Viscous bearing friction B, torque per relative speed (Sidi Fig. C.4.2)
    /// [N·m·s/rad].
    #[serde(default)]
    #[schemars(extend("x-unit" = "N·m·s/rad"), transform = ge(0.0))]
    pub viscous_friction_nms_per_rad: f64,
    /// Coulomb bearing friction T_C, below `max_torque_nm` (Sidi Fig. C.4.2) [N·m].
    #[serde(default)]
    #[schemars(extend("x-unit" = "N·m"), transform = ge(0.0))]
    pub coulomb_friction_nm: f64,
    /// Quantum of the motor torque command (the drive's DAC LSB); 0 for none [N·m].
    #[serde(default)]
    #[schemars(extend("x-unit" = "N·m"), transform = ge(0.0))]
    pub torque_lsb_nm: f64,
    /// White motor-torque noise, 1σ per dynamics step [N·m].
    #[serde(default)]
    #[schemars(extend("x-unit" = "N·m"), transform = ge(0.0))]
    pub torque_noise_nm: f64,
    /// Initial speed, within the speed limit \[rpm\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "rpm"))]
    pub initial_speed_rpm: f64,
    /// Tachometer resolution: counts per revolution in its 0.1 s gate [-].
    #[serde(default = "default_tachometer_counts")]
    #[schemars(extend("x-unit" = "-"), transform = gt(0.0))]
    pub tachometer_counts_per_rev: f64,
}

fn default_tachometer_counts() -> f64 {
    64.0
}

/// `[[spacecraft.thrusters]]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Thruster {
    /// Position from the centre of mass, body axes \[m\].
    #[schemars(extend("x-unit" = "m"))]
    pub position_m: [f64; 3],
    /// Force direction, body axes (normalised on load) [-].
    #[schemars(extend("x-unit" = "-"))]
    pub direction: [f64; 3],
    /// Thrust when on \[N\].
    #[schemars(extend("x-unit" = "N"), transform = gt(0.0))]
    pub force_n: f64,
    /// Minimum on-time \[s\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "s"), transform = ge(0.0))]
    pub min_on_time_s: f64,
    /// Specific impulse \[s\].
    #[serde(default = "default_isp_s")]
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub isp_s: f64,
    /// The set whose latch valve feeds it (Sidi §1.2.1, App. C.2); the primary set's
    /// thrusters are listed before the redundant set's.
    #[serde(default)]
    pub branch: ThrusterBranch,
}

/// `spacecraft.thrusters[].branch`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, JsonSchema)]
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
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Engine {
    /// Thrust \[N\].
    #[schemars(extend("x-unit" = "N"), transform = gt(0.0))]
    pub thrust_n: f64,
    /// Specific impulse \[s\].
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub isp_s: f64,
    /// Where the nominal thrust line is applied, from the centre of mass, body axes \[m\].
    #[schemars(extend("x-unit" = "m"))]
    pub position_m: [f64; 3],
    /// Nominal thrust direction, body axes (normalised on load) [-].
    #[schemars(extend("x-unit" = "-"))]
    pub direction: [f64; 3],
    /// Angle between the actual and the nominal thrust direction \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = closed(0.0, 10.0))]
    pub misalignment_deg: f64,
    /// Azimuth of the misalignment about the nominal direction \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = closed(-360.0, 360.0))]
    pub misalignment_azimuth_deg: f64,
}

/// `[[spacecraft.torquers]]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Torquer {
    /// Dipole axis, body axes (normalised on load) [-].
    #[schemars(extend("x-unit" = "-"))]
    pub axis: [f64; 3],
    /// Dipole saturation [A·m²].
    #[schemars(extend("x-unit" = "A·m²"), transform = gt(0.0))]
    pub max_dipole_am2: f64,
}

/// `[spacecraft.sensors]`: each sensor is present when its table is.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Sensors {
    /// Rate-integrating gyro package.
    #[serde(default)]
    pub gyro: Option<Gyro>,
    /// Star tracker.
    #[serde(default)]
    pub star_tracker: Option<StarTracker>,
    /// Fine sun sensor.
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

/// `[spacecraft.sensors.gyro]`: a rate gyro on the body axes sampled at the FSW rate,
/// with the error terms of a data sheet (Sidi §B.5; the noise model of IEEE Std 952).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Gyro {
    /// White rate noise, one sigma per sample at the FSW rate [deg/s]: the angle random
    /// walk `N = noise_deg_s·√T` deg/√s of the period `T = 1/sim.fsw_rate_hz` in
    /// seconds, that is `60·noise_deg_s·√T` deg/√h. Exclusive with
    /// `angle_random_walk_deg_rt_h`.
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg/s"), transform = ge(0.0))]
    pub noise_deg_s: f64,
    /// Angle random walk N, the white rate noise density [deg/√h] (1 deg/√h =
    /// 1/60 deg/√s): the rate's Allan deviation `N/√τ`, each sample's noise
    /// `N/√T` at the FSW period T (0: `noise_deg_s` sets it).
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg/√h"), transform = ge(0.0))]
    pub angle_random_walk_deg_rt_h: f64,
    /// Rate random walk K, the random walk of the bias [deg/h/√h] (1 deg/h/√h =
    /// 1/216,000 deg/s^1.5): the rate's Allan deviation `K·√(τ/3)`, the bias changing by
    /// `K·√T` per sample.
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg/h/√h"), transform = ge(0.0))]
    pub rate_random_walk_deg_h_rt_h: f64,
    /// Bias instability B, the flicker floor `0.664·B` of the rate's Allan deviation
    /// [deg/h], modelled as a Gauss-Markov bias of correlation time
    /// `bias_correlation_time_s`.
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg/h"), transform = ge(0.0))]
    pub bias_instability_deg_h: f64,
    /// Correlation time T of the bias instability's Gauss-Markov bias; its Allan
    /// deviation peaks, at the floor, at τ = 1.89 T \[s\].
    #[serde(default = "default_bias_correlation_time_s")]
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub bias_correlation_time_s: f64,
    /// Constant bias, body axes [deg/s].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg/s"))]
    pub bias_deg_s: [f64; 3],
    /// Scale-factor error per axis \[ppm\] (10,000 ppm = 1 %, Table B.5.1's bound).
    #[serde(default)]
    #[schemars(extend("x-unit" = "ppm"), transform = closed(-500_000.0, 500_000.0))]
    pub scale_factor_ppm: [f64; 3],
    /// Axis misalignment and non-orthogonality \[arcsec\]: row i, column j (i ≠ j) is the
    /// small angle by which gyro axis i senses body axis j, so the measured rate is
    /// `(E + diag(scale factor) + M) ω`; the diagonal is zero (`scale_factor_ppm`).
    #[serde(default)]
    #[schemars(extend("x-unit" = "arcsec"))]
    pub misalignment_arcsec: [[f64; 3]; 3],
    /// Output quantisation (LSB) per axis; 0 for none [deg/s].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg/s"), transform = ge(0.0))]
    pub lsb_deg_s: f64,
    /// Measurement range ±range per axis; beyond it the output clips and is invalid, 0
    /// for unlimited (default 15: the RIGA of Table B.5.1) [deg/s].
    #[serde(default = "default_gyro_range_deg_s")]
    #[schemars(extend("x-unit" = "deg/s"), transform = ge(0.0))]
    pub range_deg_s: f64,
}

fn default_bias_correlation_time_s() -> f64 {
    100.0
}
fn default_gyro_range_deg_s() -> f64 {
    15.0
}

/// `[spacecraft.sensors.star_tracker]`: a star tracker on the body axes, boresight +Z_B
/// (Sidi §B.4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StarTracker {
    /// Attitude noise about each cross-boresight axis, one sigma, and about the
    /// boresight unless `about_boresight_noise_arcsec` is given \[arcsec\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "arcsec"), transform = ge(0.0))]
    pub noise_arcsec: f64,
    /// Attitude noise about the boresight (roll), one sigma: larger than across it,
    /// about 8× for a narrow field (default `noise_arcsec`) \[arcsec\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "arcsec"), transform = ge(0.0))]
    pub about_boresight_noise_arcsec: Option<f64>,
    /// Exclusion half-angle about the sun \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = closed(0.0, 90.0))]
    pub sun_exclusion_deg: f64,
    /// Exclusion angle from the earth's limb (albedo) \[deg\].
    #[serde(default = "default_earth_limb_exclusion_deg")]
    #[schemars(extend("x-unit" = "deg"), transform = closed(0.0, 90.0))]
    pub earth_limb_exclusion_deg: f64,
    /// Exclusion half-angle about the moon \[deg\].
    #[serde(default = "default_moon_exclusion_deg")]
    #[schemars(extend("x-unit" = "deg"), transform = closed(0.0, 90.0))]
    pub moon_exclusion_deg: f64,
    /// Largest body rate at which the tracker tracks (default 1: the CT-601's reduced
    /// performance, Table B.4.7) [deg/s].
    #[serde(default = "default_star_tracker_max_rate_deg_s")]
    #[schemars(extend("x-unit" = "deg/s"), transform = gt(0.0))]
    pub max_rate_deg_s: f64,
    /// Constant attitude bias (misalignment), a small rotation per body axis \[arcsec\].
    #[serde(default = "default_star_tracker_bias")]
    #[schemars(extend("x-unit" = "arcsec"))]
    pub bias_arcsec: [f64; 3],
    /// Update rate (default 10: the CT-601); the runner reads the tracker once per FSW
    /// cycle, so it delivers at most at `sim.fsw_rate_hz` \[Hz\].
    #[serde(default = "default_star_tracker_rate_hz")]
    #[schemars(extend("x-unit" = "Hz"), transform = gt(0.0))]
    pub update_rate_hz: f64,
    /// Delay from exposure to output; the FSW reads the held previous attitude until
    /// then \[s\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "s"), transform = ge(0.0))]
    pub latency_s: f64,
}

fn default_star_tracker_bias() -> [f64; 3] {
    [3.0; 3]
}
fn default_earth_limb_exclusion_deg() -> f64 {
    20.0
}
fn default_moon_exclusion_deg() -> f64 {
    10.0
}
fn default_star_tracker_max_rate_deg_s() -> f64 {
    1.0
}
fn default_star_tracker_rate_hz() -> f64 {
    10.0
}

/// `[spacecraft.sensors.sun_sensor]`: a two-axis fine (digital) sun sensor (Sidi §B.3.3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SunSensor {
    /// Noise of each sun angle, one sigma \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = ge(0.0))]
    pub noise_deg: f64,
    /// Quantisation (LSB) of each sun angle; 0 for none \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = ge(0.0))]
    pub lsb_deg: f64,
    /// Mounting misalignment: the actual sensor frame is the nominal one turned by this
    /// small rotation vector, sensor axes \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"))]
    pub misalignment_deg: [f64; 3],
    /// Field-of-view half-angle about the boresight \[deg\].
    #[serde(default = "default_sun_fov_deg")]
    #[schemars(extend("x-unit" = "deg"), transform = gt(0.0), transform = le(180.0))]
    pub fov_deg: f64,
    /// Boresight, body axes (normalised on load) [-].
    #[serde(default = "default_boresight")]
    #[schemars(extend("x-unit" = "-"))]
    pub boresight: [f64; 3],
}

fn default_sun_fov_deg() -> f64 {
    60.0
}
fn default_boresight() -> [f64; 3] {
    [0.0, 0.0, 1.0]
}

/// `[spacecraft.sensors.coarse_sun_sensor]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CoarseSunSensor {
    /// Direction noise, one sigma \[deg\].
    #[serde(default = "default_coarse_noise_deg")]
    #[schemars(extend("x-unit" = "deg"), transform = ge(0.0))]
    pub noise_deg: f64,
}

fn default_coarse_noise_deg() -> f64 {
    1.0
}

/// `[spacecraft.sensors.earth_sensor]`: an infrared horizon sensor on the body axes,
/// boresight +Z_B at nadir (Sidi §B.2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EarthSensor {
    /// Roll and pitch noise, one sigma \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = ge(0.0))]
    pub noise_deg: f64,
    /// Quantisation (LSB) of roll and pitch; 0 for none \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = ge(0.0))]
    pub lsb_deg: f64,
    /// Mounting misalignment: the actual sensor frame is the nominal one turned by this
    /// small rotation vector, sensor axes \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"))]
    pub misalignment_deg: [f64; 3],
}

/// `[spacecraft.sensors.magnetometer]`: a three-axis magnetometer on the body axes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Magnetometer {
    /// Field noise per axis, one sigma \[nT\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "nT"), transform = ge(0.0))]
    pub noise_nt: f64,
    /// Quantisation (LSB) per axis; 0 for none \[nT\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "nT"), transform = ge(0.0))]
    pub lsb_nt: f64,
    /// Mounting misalignment: the actual sensor frame is the nominal one turned by this
    /// small rotation vector, sensor axes \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"))]
    pub misalignment_deg: [f64; 3],
}

/// `[orbit]`: Keplerian elements at the epoch and the perturbations modelled.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Orbit {
    /// Semi-major axis; the perigee must be above the earth's surface \[m\].
    #[serde(default = "default_sma_m")]
    #[schemars(extend("x-unit" = "m"), transform = gt(0.0))]
    pub semi_major_axis_m: f64,
    /// Eccentricity [-].
    #[serde(default)]
    #[schemars(extend("x-unit" = "-"), transform = half_open(0.0, 1.0))]
    pub eccentricity: f64,
    /// Inclination \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = closed(0.0, 180.0))]
    pub inclination_deg: f64,
    /// Right ascension of the ascending node \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = closed(-360.0, 360.0))]
    pub raan_deg: f64,
    /// Argument of perigee \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = closed(-360.0, 360.0))]
    pub arg_perigee_deg: f64,
    /// True anomaly at the epoch \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = closed(-360.0, 360.0))]
    pub true_anomaly_deg: f64,
    /// Epoch as days since J2000.0 (2000-01-01 12:00 TT) \[day\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "day"))]
    pub epoch_j2000_day: f64,
    /// Gravity-gradient torque on.
    #[serde(default = "yes")]
    pub gravity_gradient: bool,
    /// Solar radiation pressure: `true` for the torque on the `spacecraft.srp_area_m2`
    /// plate (Sidi App. C.3), or a table that also puts the force on the orbit (Sidi Eq.
    /// 2.8.23); `false` for none.
    #[serde(default)]
    #[schemars(extend("default" = false))]
    pub solar_pressure: SolarPressure,
    /// Residual-dipole magnetic torque on.
    #[serde(default)]
    pub magnetic: bool,
    /// Earth oblateness on the orbit (Sidi §2.8.2, Example 2.8.3): `true` for J2 =
    /// 1.0826e-3, a number for the coefficient itself, `false` for none [-].
    #[serde(default)]
    #[schemars(extend("x-unit" = "-", "default" = false))]
    pub j2: J2,
    /// Third bodies whose attraction perturbs the orbit (Sidi Eq. 2.8.16), each at most
    /// once.
    #[serde(default)]
    pub third_body: Vec<ThirdBody>,
    /// Atmospheric drag on the orbit (Sidi Example 2.7.1), when the table is present; the
    /// attitude feels no drag torque from it.
    #[serde(default)]
    pub drag: Option<OrbitDrag>,
}

/// `orbit.drag = { area_m2, cd, density_kg_m3, reference_altitude_m, scale_height_m }`:
/// F = ½ ρ v² C_d S against the velocity relative to the co-rotating atmosphere (Sidi
/// Example 2.7.1), ρ = ρ₀ exp(−(h − h₀)/H); a scale height much larger than the decay
/// gives the example's constant density.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct OrbitDrag {
    /// Equivalent surface S in the direction of motion \[m²\].
    #[schemars(extend("x-unit" = "m²"), transform = ge(0.0))]
    pub area_m2: f64,
    /// Drag coefficient C_d [-].
    #[schemars(extend("x-unit" = "-"), transform = ge(0.0))]
    pub cd: f64,
    /// Density ρ₀ at the reference altitude [kg/m³].
    #[schemars(extend("x-unit" = "kg/m³"), transform = ge(0.0))]
    pub density_kg_m3: f64,
    /// Reference altitude h₀ above the equatorial radius \[m\].
    #[schemars(extend("x-unit" = "m"))]
    pub reference_altitude_m: f64,
    /// Scale height H \[m\].
    #[schemars(extend("x-unit" = "m"), transform = gt(0.0))]
    pub scale_height_m: f64,
}

/// `orbit.j2`: the second zonal harmonic on the orbit, switched or given.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum J2 {
    /// `true`: the central body's J2; `false`: none.
    On(bool),
    /// The coefficient J2 [-].
    Coefficient(#[schemars(transform = ge(0.0))] f64),
}

impl Default for J2 {
    fn default() -> Self {
        Self::On(false)
    }
}

/// A third body of `orbit.third_body`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ThirdBody {
    /// The sun, at the position of the plant's ephemeris (Sidi §2.9.3).
    Sun,
    /// The moon, at the position of the plant's ephemeris (Sidi §2.9.3).
    Moon,
}

/// `orbit.solar_pressure`: switched, or with the orbit's cannonball force.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum SolarPressure {
    /// `true`: the torque on the `spacecraft.srp_area_m2` plate; the orbit feels no force.
    On(bool),
    /// The torque as with `true`, and the force |F| = P A C_p on the orbit (Sidi Eq.
    /// 2.8.23), away from the sun.
    Orbit(SolarPressureOrbit),
}

impl Default for SolarPressure {
    fn default() -> Self {
        Self::On(false)
    }
}

impl SolarPressure {
    /// Whether solar pressure acts at all (the torque on the spacecraft's plate).
    pub fn is_on(self) -> bool {
        !matches!(self, Self::On(false))
    }
}

/// `orbit.solar_pressure = { area_m2, cr }`: the cannonball model of Sidi Eq. 2.8.23.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SolarPressureOrbit {
    /// Cross-section A perpendicular to the sun line \[m²\].
    #[schemars(extend("x-unit" = "m²"), transform = ge(0.0))]
    pub area_m2: f64,
    /// Pressure coefficient C_p: 1 for a black body, 2 for a body reflecting all light
    /// back to the sun (Sidi §2.8.4) [-].
    #[schemars(extend("x-unit" = "-"), transform = closed(0.0, 2.0))]
    pub cr: f64,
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
            solar_pressure: SolarPressure::default(),
            magnetic: false,
            j2: J2::default(),
            third_body: Vec::new(),
            drag: None,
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
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TimelineEntry {
    /// When the command is sent, within `sim.duration_s` \[s\].
    #[schemars(extend("x-unit" = "s"), transform = ge(0.0))]
    pub time_s: f64,
    /// The telecommand.
    pub command: CommandKind,
    /// Target mode, a flight-software mode name (`set_mode`).
    #[serde(default)]
    #[schemars(transform = names::modes)]
    pub mode: Option<String>,
    /// Target attitude, body from inertial, as roll, pitch, yaw of the 3-2-1 sequence
    /// (`point_at`) \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = closed(-180.0, 180.0))]
    pub target_euler_deg: Option<[f64; 3]>,
    /// Wheel index from 0 (`set_wheel_health`) [-].
    #[serde(default)]
    #[schemars(extend("x-unit" = "-"))]
    pub wheel: Option<usize>,
    /// Whether the wheel may be used (`set_wheel_health`).
    #[serde(default)]
    pub healthy: Option<bool>,
    /// Velocity increment of the next apogee burn (`load_burn`) [m/s].
    #[serde(default)]
    #[schemars(extend("x-unit" = "m/s"), transform = gt(0.0))]
    pub delta_v_m_s: Option<f64>,
    /// Longest duration of the next apogee burn (`load_burn`) \[s\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub max_duration_s: Option<f64>,
    /// Thruster branch to fly (`select_thruster_branch`).
    #[serde(default)]
    pub branch: Option<ThrusterBranch>,
}

/// Telecommands a timeline can send (the flight software's `Telecommand`s).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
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
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FaultEntry {
    /// When the fault starts, within `sim.duration_s` \[s\].
    #[schemars(extend("x-unit" = "s"), transform = ge(0.0))]
    pub time_s: f64,
    /// What fails.
    pub kind: FaultKind,
    /// Wheel or thruster index, from 0 (wheel and thruster faults) [-].
    #[serde(default)]
    #[schemars(extend("x-unit" = "-"))]
    pub index: Option<usize>,
    /// Sensor affected (sensor faults).
    #[serde(default)]
    pub sensor: Option<SensorKind>,
    /// Bias step added to the sensor (`sensor_bias_jump`): [deg/s] for the gyro,
    /// \[deg\] otherwise.
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg/s (gyro) or deg"))]
    pub bias: Option<[f64; 3]>,
    /// How long the fault lasts; absent means until the end \[s\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub duration_s: Option<f64>,
}

/// Faults the plant can suffer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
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

/// A sensor, by the name of its table (what a fault or a `sensor_valid` guard addresses).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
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
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Pass {
    /// Mode the run must end in (a mode name).
    #[serde(default)]
    #[schemars(transform = names::modes)]
    pub final_mode: Option<String>,
    /// Modes the run must enter in this order, from its initial mode (others may come
    /// between).
    #[serde(default)]
    #[schemars(transform = names::modes)]
    pub mode_sequence: Option<Vec<String>>,
    /// Largest allowed attitude error on any axis after `pointing_after_s` \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = gt(0.0))]
    pub max_pointing_error_deg: Option<f64>,
    /// Start of the pointing window \[s\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "s"), transform = ge(0.0))]
    pub pointing_after_s: f64,
    /// Time after each change of the flight software's target (the start, a mode entry
    /// that points elsewhere, `point_at`) left out of the modes' error statistics \[s\];
    /// absent: [`crate::resolve::criteria::DEFAULT_SETTLE_S`] (300 s).
    #[serde(default)]
    #[schemars(extend("x-unit" = "s"), transform = ge(0.0))]
    pub settle_s: Option<f64>,
    /// Largest allowed body rate magnitude at the end [deg/s].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg/s"), transform = gt(0.0))]
    pub max_final_rate_deg_s: Option<f64>,
    /// Largest allowed wheel speed over the whole run \[rpm\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "rpm"), transform = gt(0.0))]
    pub max_wheel_speed_rpm: Option<f64>,
    /// Largest allowed total thruster on-time \[s\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "s"), transform = ge(0.0))]
    pub max_thruster_on_time_s: Option<f64>,
    /// Smallest allowed angle between body +Z (the spin axis) at the start and at the
    /// end: how far a spinner's axis was precessed \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = ge(0.0))]
    pub min_spin_axis_travel_deg: Option<f64>,
    /// Largest allowed angle between body +Z (the spin axis) at the start and at the
    /// end \[deg\].
    #[serde(default)]
    #[schemars(extend("x-unit" = "deg"), transform = ge(0.0))]
    pub max_spin_axis_travel_deg: Option<f64>,
}

/// `[ci]`: the shorter variant of the scenario for the test suite.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Ci {
    /// Simulated duration of the CI variant \[s\].
    #[schemars(extend("x-unit" = "s"), transform = gt(0.0))]
    pub duration_s: f64,
    /// Criteria of the CI variant (replace `[pass]`).
    #[serde(default)]
    pub pass: Pass,
}
