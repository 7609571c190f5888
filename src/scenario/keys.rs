//! The reference of every scenario key: type, unit, default, range and meaning.
//!
//! One table, [`KEYS`], drives three things so they cannot drift apart: the generic
//! range checks of [`check_ranges`], the reference `aocs schema` prints
//! ([`reference`]), and the tests that check it covers exactly the keys the parser
//! accepts and the defaults the parser applies.

use std::fmt::Write as _;

use super::error::ScenarioError;
use super::path::{KeyPath, SpanIndex};

/// What values a numeric key accepts (applied to each element of an array).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Range {
    /// Any finite value.
    Any,
    /// Strictly positive.
    Positive,
    /// Zero or positive.
    NonNegative,
    /// Within `[min, max]`, both inclusive.
    Closed(f64, f64),
    /// Within `[min, max)`.
    HalfOpen(f64, f64),
}

impl Range {
    /// Whether `v` is accepted.
    pub fn accepts(self, v: f64) -> bool {
        v.is_finite()
            && match self {
                Range::Any => true,
                Range::Positive => v > 0.0,
                Range::NonNegative => v >= 0.0,
                Range::Closed(lo, hi) => (lo..=hi).contains(&v),
                Range::HalfOpen(lo, hi) => (lo..hi).contains(&v),
            }
    }

    /// The requirement as a phrase that follows the key (`must be > 0`).
    pub fn describe(self) -> String {
        match self {
            Range::Any => "must be finite".to_owned(),
            Range::Positive => "must be > 0".to_owned(),
            Range::NonNegative => "must be >= 0".to_owned(),
            Range::Closed(lo, hi) => format!("must be in [{lo}, {hi}]"),
            Range::HalfOpen(lo, hi) => format!("must be in [{lo}, {hi})"),
        }
    }
}

/// Whether a key must be given.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Presence {
    /// The key must be present (when its table is).
    Required,
    /// Absent means "not used" (an optional table or criterion).
    Absent,
    /// Absent means this value, written as TOML.
    Value(&'static str),
}

/// Metadata of one key.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KeyInfo {
    /// Dotted path with `[]` for array elements: `spacecraft.wheels[].max_torque_nm`.
    pub path: &'static str,
    /// TOML type: `float`, `integer`, `string`, `bool`, `table`, `array of tables`,
    /// `[float; 3]`, `one of a | b`, ...
    pub kind: &'static str,
    /// Unit (matches the key's suffix), `-` for dimensionless.
    pub unit: &'static str,
    /// Default when absent.
    pub default: Presence,
    /// Accepted range of numeric values.
    pub range: Range,
    /// What it means.
    pub doc: &'static str,
}

const fn key(
    path: &'static str,
    kind: &'static str,
    unit: &'static str,
    default: Presence,
    range: Range,
    doc: &'static str,
) -> KeyInfo {
    KeyInfo { path, kind, unit, default, range, doc }
}

const fn table(path: &'static str, default: Presence, doc: &'static str) -> KeyInfo {
    KeyInfo { path, kind: "table", unit: "-", default, range: Range::Any, doc }
}

const fn tables(path: &'static str, doc: &'static str) -> KeyInfo {
    KeyInfo { path, kind: "array of tables", unit: "-", default: Presence::Value("[]"), range: Range::Any, doc }
}

use Presence::{Absent, Required, Value};
use Range::{Any, Closed, HalfOpen, NonNegative, Positive};

const PASS_DOC: &str = "pass criteria";

/// Every key a scenario may contain.
pub const KEYS: &[KeyInfo] = &[
    key("schema_version", "integer", "-", Required, Any, "scenario schema version; this build reads 1"),
    key("name", "string", "-", Required, Any, "short name, used in the default output directory"),
    key("description", "string", "-", Value("\"\""), Any, "one-line description shown by `aocs list`"),
    table("sim", Required, "simulation length and fixed rates"),
    key("sim.duration_s", "float", "s", Required, Positive, "simulated duration"),
    key("sim.dt_s", "float", "s", Value("0.01"), Closed(1e-6, 10.0), "dynamics integration step"),
    key(
        "sim.fsw_rate_hz",
        "float",
        "Hz",
        Value("10.0"),
        Positive,
        "flight-software rate; period a whole number of dt_s",
    ),
    key("sim.log_rate_hz", "float", "Hz", Value("1.0"), Positive, "telemetry log rate; period a whole number of dt_s"),
    key("sim.seed", "integer", "-", Value("0"), NonNegative, "random seed of sensor noise (`--seed` overrides)"),
    key("sim.integrator", "one of rk4", "-", Value("\"rk4\""), Any, "plant integration method"),
    table("spacecraft", Required, "mass properties, actuators and sensors"),
    key("spacecraft.mass_kg", "float", "kg", Required, Positive, "total mass"),
    key(
        "spacecraft.inertia_kg_m2",
        "[[float; 3]; 3]",
        "kg·m²",
        Required,
        Any,
        "inertia about the centre of mass, body axes; symmetric positive definite",
    ),
    key(
        "spacecraft.initial_attitude_q",
        "[float; 4]",
        "-",
        Value("[0.0, 0.0, 0.0, 1.0]"),
        Closed(-1.0, 1.0),
        "initial quaternion body from reference, scalar last; unit norm",
    ),
    key(
        "spacecraft.initial_rate_deg_s",
        "[float; 3]",
        "deg/s",
        Value("[0.0, 0.0, 0.0]"),
        Any,
        "initial body rate, body axes",
    ),
    key("spacecraft.srp_area_m2", "float", "m²", Value("0.0"), NonNegative, "solar-pressure area"),
    key(
        "spacecraft.srp_cp_offset_m",
        "[float; 3]",
        "m",
        Value("[0.0, 0.0, 0.0]"),
        Any,
        "solar-pressure centre offset from the centre of mass",
    ),
    key(
        "spacecraft.residual_dipole_am2",
        "[float; 3]",
        "A·m²",
        Value("[0.0, 0.0, 0.0]"),
        Any,
        "residual magnetic dipole",
    ),
    tables("spacecraft.wheels", "reaction or momentum wheels; with any, they must span all three axes"),
    key("spacecraft.wheels[].axis", "[float; 3]", "-", Required, Any, "spin axis, body axes (normalised on load)"),
    key("spacecraft.wheels[].inertia_kg_m2", "float", "kg·m²", Required, Positive, "rotor inertia about the spin axis"),
    key("spacecraft.wheels[].max_torque_nm", "float", "N·m", Required, Positive, "torque limit"),
    key("spacecraft.wheels[].max_speed_rpm", "float", "rpm", Required, Positive, "speed limit"),
    key("spacecraft.wheels[].initial_speed_rpm", "float", "rpm", Value("0.0"), Any, "initial speed, within the limit"),
    key(
        "spacecraft.wheels[].tachometer_counts_per_rev",
        "float",
        "-",
        Value("64.0"),
        Positive,
        "tachometer resolution: counts per revolution in its 0.1 s gate",
    ),
    tables("spacecraft.thrusters", "thrusters"),
    key(
        "spacecraft.thrusters[].position_m",
        "[float; 3]",
        "m",
        Required,
        Any,
        "position from the centre of mass, body axes",
    ),
    key(
        "spacecraft.thrusters[].direction",
        "[float; 3]",
        "-",
        Required,
        Any,
        "force direction, body axes (normalised on load)",
    ),
    key("spacecraft.thrusters[].force_n", "float", "N", Required, Positive, "thrust when on"),
    key("spacecraft.thrusters[].min_on_time_s", "float", "s", Value("0.0"), NonNegative, "minimum on-time"),
    key("spacecraft.thrusters[].isp_s", "float", "s", Value("220.0"), Positive, "specific impulse"),
    key(
        "spacecraft.thrusters[].branch",
        "string",
        "-",
        Value("\"primary\""),
        Any,
        "\"primary\" or \"redundant\": the set whose latch valve feeds it (primary ones listed first)",
    ),
    table("spacecraft.engine", Absent, "apogee engine (Sidi §1.2.1); the plant fires it while the FSW commands it"),
    key("spacecraft.engine.thrust_n", "float", "N", Required, Positive, "thrust"),
    key("spacecraft.engine.isp_s", "float", "s", Required, Positive, "specific impulse"),
    key(
        "spacecraft.engine.position_m",
        "[float; 3]",
        "m",
        Required,
        Any,
        "point of the nominal thrust line from the centre of mass, body axes",
    ),
    key(
        "spacecraft.engine.direction",
        "[float; 3]",
        "-",
        Required,
        Any,
        "nominal thrust direction, body axes (normalised on load)",
    ),
    key(
        "spacecraft.engine.misalignment_deg",
        "float",
        "deg",
        Value("0.0"),
        Closed(0.0, 10.0),
        "angle of the actual thrust from the nominal direction",
    ),
    key(
        "spacecraft.engine.misalignment_azimuth_deg",
        "float",
        "deg",
        Value("0.0"),
        Closed(-360.0, 360.0),
        "azimuth of the misalignment about the nominal direction",
    ),
    tables("spacecraft.torquers", "magnetic torquers"),
    key("spacecraft.torquers[].axis", "[float; 3]", "-", Required, Any, "dipole axis, body axes (normalised on load)"),
    key("spacecraft.torquers[].max_dipole_am2", "float", "A·m²", Required, Positive, "dipole saturation"),
    table("spacecraft.sensors", Value("{}"), "attitude sensors; each present when its table is"),
    table("spacecraft.sensors.gyro", Absent, "rate gyro package"),
    key(
        "spacecraft.sensors.gyro.noise_deg_s",
        "float",
        "deg/s",
        Value("0.0"),
        NonNegative,
        "white rate noise, one sigma per sample",
    ),
    key(
        "spacecraft.sensors.gyro.bias_deg_s",
        "[float; 3]",
        "deg/s",
        Value("[0.0, 0.0, 0.0]"),
        Any,
        "constant bias, body axes",
    ),
    table("spacecraft.sensors.star_tracker", Absent, "star tracker"),
    key(
        "spacecraft.sensors.star_tracker.noise_arcsec",
        "float",
        "arcsec",
        Value("0.0"),
        NonNegative,
        "attitude noise per axis, one sigma",
    ),
    key(
        "spacecraft.sensors.star_tracker.sun_exclusion_deg",
        "float",
        "deg",
        Value("0.0"),
        Closed(0.0, 90.0),
        "exclusion half-angle about the sun",
    ),
    key(
        "spacecraft.sensors.star_tracker.bias_arcsec",
        "[float; 3]",
        "arcsec",
        Value("[3.0, 3.0, 3.0]"),
        Any,
        "constant attitude bias (misalignment), small rotation per body axis",
    ),
    table("spacecraft.sensors.sun_sensor", Absent, "sun sensor"),
    key(
        "spacecraft.sensors.sun_sensor.noise_deg",
        "float",
        "deg",
        Value("0.0"),
        NonNegative,
        "direction noise, one sigma",
    ),
    key(
        "spacecraft.sensors.sun_sensor.fov_deg",
        "float",
        "deg",
        Value("60.0"),
        Closed(0.0, 180.0),
        "field-of-view half-angle",
    ),
    key(
        "spacecraft.sensors.sun_sensor.boresight",
        "[float; 3]",
        "-",
        Value("[0.0, 0.0, 1.0]"),
        Any,
        "boresight, body axes (normalised on load)",
    ),
    table("spacecraft.sensors.coarse_sun_sensor", Absent, "coarse sun sensors (wide field)"),
    key(
        "spacecraft.sensors.coarse_sun_sensor.noise_deg",
        "float",
        "deg",
        Value("1.0"),
        NonNegative,
        "direction noise, one sigma",
    ),
    table("spacecraft.sensors.earth_sensor", Absent, "earth (horizon) sensor"),
    key(
        "spacecraft.sensors.earth_sensor.noise_deg",
        "float",
        "deg",
        Value("0.0"),
        NonNegative,
        "roll and pitch noise, one sigma",
    ),
    table("spacecraft.sensors.magnetometer", Absent, "three-axis magnetometer"),
    key(
        "spacecraft.sensors.magnetometer.noise_nt",
        "float",
        "nT",
        Value("0.0"),
        NonNegative,
        "field noise per axis, one sigma",
    ),
    table("orbit", Value("{}"), "Keplerian elements at the epoch and perturbations"),
    key(
        "orbit.semi_major_axis_m",
        "float",
        "m",
        Value("7000000.0"),
        Positive,
        "semi-major axis; perigee above the earth's surface",
    ),
    key("orbit.eccentricity", "float", "-", Value("0.0"), HalfOpen(0.0, 1.0), "eccentricity"),
    key("orbit.inclination_deg", "float", "deg", Value("0.0"), Closed(0.0, 180.0), "inclination"),
    key("orbit.raan_deg", "float", "deg", Value("0.0"), Closed(-360.0, 360.0), "right ascension of the ascending node"),
    key("orbit.arg_perigee_deg", "float", "deg", Value("0.0"), Closed(-360.0, 360.0), "argument of perigee"),
    key("orbit.true_anomaly_deg", "float", "deg", Value("0.0"), Closed(-360.0, 360.0), "true anomaly at the epoch"),
    key("orbit.epoch_j2000_day", "float", "day", Value("0.0"), Any, "epoch, days since J2000.0"),
    key("orbit.gravity_gradient", "bool", "-", Value("true"), Any, "gravity-gradient torque on"),
    key("orbit.solar_pressure", "bool", "-", Value("false"), Any, "solar-radiation-pressure torque on"),
    key("orbit.magnetic", "bool", "-", Value("false"), Any, "residual-dipole magnetic torque on"),
    key("orbit.j2", "bool", "-", Value("false"), Any, "J2 orbit perturbation on"),
    table("fsw", Value("{}"), "flight-software configuration"),
    key(
        "fsw.initial_mode",
        "string",
        "-",
        Value("\"standby\""),
        Any,
        "mode the flight software starts in (a mode name)",
    ),
    key(
        "fsw.initial_target_euler_deg",
        "[float; 3]",
        "deg",
        Value("[0.0, 0.0, 0.0]"),
        Closed(-180.0, 180.0),
        "initial pointing target, roll-pitch-yaw 3-2-1, body from inertial",
    ),
    table("fsw.estimator", Value("{}"), "attitude determination (MEKF) and the sensor noise it assumes"),
    key("fsw.estimator.gyro_arw_deg_rt_s", "float", "deg/√s", Value("0.00057"), Positive, "gyro angle random walk"),
    key(
        "fsw.estimator.gyro_rrw_deg_s_rt_s",
        "float",
        "deg/s^1.5",
        Value("5.7e-7"),
        Positive,
        "gyro rate (bias) random walk",
    ),
    key(
        "fsw.estimator.initial_attitude_sigma_deg",
        "float",
        "deg",
        Value("3.0"),
        Positive,
        "initial attitude 1-sigma per axis",
    ),
    key(
        "fsw.estimator.initial_bias_sigma_deg_s",
        "float",
        "deg/s",
        Value("0.003"),
        Positive,
        "initial gyro-bias 1-sigma per axis",
    ),
    key(
        "fsw.estimator.innovation_gate",
        "float",
        "-",
        Value("1000.0"),
        Positive,
        "chi-square gate of measurement updates (3 degrees of freedom)",
    ),
    key(
        "fsw.estimator.star_tracker_sigma_arcsec",
        "float",
        "arcsec",
        Value("5.0"),
        Positive,
        "star-tracker 1-sigma per axis",
    ),
    key("fsw.estimator.sun_sigma_deg", "float", "deg", Value("0.05"), Positive, "fine sun sensor 1-sigma"),
    key("fsw.estimator.coarse_sun_sigma_deg", "float", "deg", Value("1.0"), Positive, "coarse sun sensor 1-sigma"),
    key("fsw.estimator.earth_sigma_deg", "float", "deg", Value("0.1"), Positive, "earth sensor 1-sigma"),
    key(
        "fsw.estimator.magnetometer_sigma_deg",
        "float",
        "deg",
        Value("1.0"),
        Positive,
        "magnetometer direction 1-sigma",
    ),
    table("fsw.pointing", Value("{}"), "three-axis quaternion law (Sidi Eq. 7.2.15), gains from Eq. 7.6.7"),
    key(
        "fsw.pointing.natural_frequency_rad_s",
        "float",
        "rad/s",
        Value("0.1"),
        Positive,
        "closed-loop natural frequency",
    ),
    key("fsw.pointing.damping", "float", "-", Value("0.9"), Positive, "damping ratio"),
    key(
        "fsw.pointing.torque_limit_nm",
        "[float; 3]",
        "N·m",
        Value("[0.2, 0.2, 0.2]"),
        Positive,
        "per-axis torque limit of the law",
    ),
    table("fsw.rate_damping", Value("{}"), "rate damping after separation or tumbling"),
    key("fsw.rate_damping.bdot_gain_am2_s_t", "float", "A·m²·s/T", Absent, Positive, "B-dot gain (needs torquers)"),
    key(
        "fsw.rate_damping.wheel_gain_nms",
        "[float; 3]",
        "N·m·s/rad",
        Absent,
        NonNegative,
        "wheel rate-feedback gain per axis",
    ),
    table("fsw.sun_pointing", Value("{}"), "sun acquisition, sun pointing and safe mode"),
    key(
        "fsw.sun_pointing.body_axis",
        "[float; 3]",
        "-",
        Value("[-1.0, 0.0, 0.0]"),
        Any,
        "body axis pointed at the sun",
    ),
    key(
        "fsw.sun_pointing.roll_rate_deg_s",
        "float",
        "deg/s",
        Value("0.0"),
        Any,
        "roll rate about the sun line once pointed",
    ),
    key(
        "fsw.sun_pointing.search_rate_deg_s",
        "[float; 3]",
        "deg/s",
        Value("[0.0, 0.0, 0.5]"),
        Any,
        "body rate of the sun search",
    ),
    table("fsw.slew", Value("{}"), "slews: profiled eigen-axis, or time-optimal per axis"),
    key("fsw.slew.max_rate_deg_s", "float", "deg/s", Value("1.0"), Positive, "eigen-axis rate limit"),
    key(
        "fsw.slew.max_acceleration_deg_s2",
        "float",
        "deg/s²",
        Value("0.05"),
        Positive,
        "eigen-axis acceleration limit",
    ),
    key(
        "fsw.slew.time_optimal",
        "bool",
        "-",
        Value("false"),
        Any,
        "per-axis quasi-time-optimal law (Sidi §7.6) instead of the profile",
    ),
    key(
        "fsw.slew.time_optimal_margin",
        "float",
        "-",
        Value("0.0"),
        HalfOpen(-1.0, 1.0),
        "margin factor p of the switching curve (Eq. 7.6.23)",
    ),
    key(
        "fsw.slew.time_optimal_delay_s",
        "float",
        "s",
        Value("0.0"),
        NonNegative,
        "largest loop delay compensated (Eq. 7.6.23)",
    ),
    table("fsw.wheels", Value("{}"), "wheel management (3 or more spacecraft.wheels)"),
    key(
        "fsw.wheels.saturation",
        "one of scale_vector | clip_each",
        "-",
        Value("\"scale_vector\""),
        Any,
        "saturation handling (Sidi §7.3.4)",
    ),
    key(
        "fsw.wheels.null_space_gain_per_s",
        "float",
        "1/s",
        Absent,
        Positive,
        "null-space momentum decay rate (Sidi §7.3.5)",
    ),
    key("fsw.wheels.bias_speed_rpm", "[float]", "rpm", Absent, Any, "null-space bias speed per wheel"),
    table("fsw.fdir", Value("{}"), "fault detection: each detector is on when its threshold or gap is given"),
    key("fsw.fdir.gyro_check_deg_s", "float", "deg/s", Absent, Positive, "gyro against star-tracker rate threshold"),
    key("fsw.fdir.gyro_check_time_constant_s", "float", "s", Value("1.0"), Positive, "gyro check residual filter"),
    key("fsw.fdir.gyro_check_persistence_s", "float", "s", Value("5.0"), NonNegative, "gyro check persistence"),
    key("fsw.fdir.wheel_check_nm", "float", "N·m", Absent, Positive, "wheel torque residual threshold"),
    key("fsw.fdir.wheel_check_time_constant_s", "float", "s", Value("0.5"), Positive, "wheel check residual filter"),
    key("fsw.fdir.wheel_check_persistence_s", "float", "s", Value("1.0"), NonNegative, "wheel check persistence"),
    key("fsw.fdir.thruster_check_nm", "float", "N·m", Absent, Positive, "thruster torque residual threshold"),
    key(
        "fsw.fdir.thruster_check_time_constant_s",
        "float",
        "s",
        Value("0.5"),
        Positive,
        "thruster check residual filter",
    ),
    key("fsw.fdir.thruster_check_persistence_s", "float", "s", Value("1.0"), NonNegative, "thruster check persistence"),
    key("fsw.fdir.gyro_dropout_s", "float", "s", Absent, Positive, "longest gap without a valid gyro reading"),
    key("fsw.fdir.star_tracker_dropout_s", "float", "s", Absent, Positive, "longest star-tracker gap"),
    key("fsw.fdir.sun_dropout_s", "float", "s", Absent, Positive, "longest sun-sensor gap outside predicted eclipses"),
    key("fsw.fdir.earth_dropout_s", "float", "s", Absent, Positive, "longest earth-sensor gap"),
    key("fsw.fdir.magnetometer_dropout_s", "float", "s", Absent, Positive, "longest magnetometer gap"),
    key(
        "fsw.fdir.reacquire_after_s",
        "float",
        "s",
        Absent,
        Positive,
        "rejection time before restarting the estimator from the star tracker",
    ),
    table("fsw.unloading", Absent, "magnetic unloading (Sidi §7.5)"),
    key("fsw.unloading.gain_per_s", "float", "1/s", Required, Positive, "gain of Eq. 7.5.1"),
    key(
        "fsw.unloading.nominal_momentum_nms",
        "[float; 3]",
        "N·m·s",
        Value("[0.0, 0.0, 0.0]"),
        Any,
        "nominal wheel momentum, body axes",
    ),
    key("fsw.unloading.min_field_t", "float", "T", Value("1e-6"), Positive, "smallest usable field"),
    key("fsw.unloading.start_nms", "float", "N·m·s", Required, Positive, "excess momentum that starts unloading"),
    key("fsw.unloading.stop_nms", "float", "N·m·s", Required, NonNegative, "excess momentum that stops it (< start)"),
    table("fsw.thrusters", Absent, "the FSW uses spacecraft.thrusters (selection of Sidi §9.2.2)"),
    table("fsw.thrusters.pwpf", Absent, "per-axis PWPF of the three-axis thruster modes (§9.3.2); absent: direct"),
    key("fsw.thrusters.pwpf.gain", "float", "-", Required, Positive, "filter gain K_p"),
    key("fsw.thrusters.pwpf.time_constant_s", "float", "s", Required, Positive, "filter time constant"),
    key("fsw.thrusters.pwpf.u_on_nm", "float", "N·m", Required, Positive, "trigger on-threshold"),
    key("fsw.thrusters.pwpf.u_off_nm", "float", "N·m", Required, NonNegative, "trigger off-threshold (< u_on_nm)"),
    table("fsw.apogee_boost", Absent, "apogee burn ended by delta-V (needs spacecraft.engine; mass from spacecraft)"),
    key(
        "fsw.apogee_boost.delta_v_m_s",
        "float",
        "m/s",
        Required,
        Positive,
        "velocity increment of each burn until a load_burn telecommand",
    ),
    key("fsw.apogee_boost.max_duration_s", "float", "s", Value("3600.0"), Positive, "longest burn"),
    table("fsw.momentum_wheel", Absent, "momentum wheel and the bias loops of normal mode (Sidi §1.2, Ch. 8)"),
    key("fsw.momentum_wheel.wheel", "integer", "-", Value("0"), NonNegative, "which spacecraft.wheels, on ±Y_B"),
    key(
        "fsw.momentum_wheel.nominal_momentum_nms",
        "float",
        "N·m·s",
        Required,
        Any,
        "nominal momentum along the wheel axis; the bias must point along -Y_B",
    ),
    key("fsw.momentum_wheel.run_up_torque_nm", "float", "N·m", Required, Positive, "run-up torque (<= wheel limit)"),
    table(
        "fsw.momentum_wheel.pitch",
        Value("{}"),
        "pitch loop on the wheel (Eq. 8.8.10: K_y = I_y wn², k_yd = 2 zeta wn I_y)",
    ),
    key(
        "fsw.momentum_wheel.pitch.natural_frequency_rad_s",
        "float",
        "rad/s",
        Value("0.05"),
        Positive,
        "pitch natural frequency",
    ),
    key("fsw.momentum_wheel.pitch.damping", "float", "-", Value("0.7"), Positive, "pitch damping ratio"),
    key(
        "fsw.momentum_wheel.pitch.filter_corner_rad_s",
        "float",
        "rad/s",
        Value("0.3"),
        Positive,
        "corner of the two-pole earth-sensor pitch filter",
    ),
    table("fsw.momentum_wheel.whecon", Value("{}"), "WHECON design specification (Sidi §8.3.2)"),
    key(
        "fsw.momentum_wheel.whecon.roll_torque_nm",
        "float",
        "N·m",
        Value("5e-6"),
        Positive,
        "largest constant roll disturbance torque T_dx",
    ),
    key(
        "fsw.momentum_wheel.whecon.roll_error_deg",
        "float",
        "deg",
        Value("0.05"),
        Positive,
        "allowed steady roll error under T_dx",
    ),
    key(
        "fsw.momentum_wheel.whecon.damping",
        "float",
        "-",
        Value("0.7"),
        Closed(0.0, 1.0),
        "damping ratio of both closed-loop pole pairs",
    ),
    key(
        "fsw.momentum_wheel.whecon.filter_corner_rad_s",
        "float",
        "rad/s",
        Value("0.2"),
        Positive,
        "corner of the earth-sensor filter 1/(1 + s/wc)²",
    ),
    key(
        "fsw.momentum_wheel.whecon.orbit_rate_rad_s",
        "float",
        "rad/s",
        Absent,
        Positive,
        "orbit rate of the design; absent: mean motion of [orbit]",
    ),
    table("fsw.momentum_wheel.dumping", Required, "momentum dumping by thruster pulses (Sidi §8.7.4)"),
    key(
        "fsw.momentum_wheel.dumping.start_nms",
        "float",
        "N·m·s",
        Required,
        Positive,
        "excess momentum that starts dumping",
    ),
    key(
        "fsw.momentum_wheel.dumping.stop_nms",
        "float",
        "N·m·s",
        Required,
        NonNegative,
        "excess momentum that stops it (< start)",
    ),
    key(
        "fsw.momentum_wheel.dumping.max_impulse_nms",
        "float",
        "N·m·s",
        Value("0.1"),
        Positive,
        "largest momentum removed by one pulse",
    ),
    key("fsw.momentum_wheel.dumping.pulse_interval_s", "float", "s", Value("60.0"), Positive, "time between pulses"),
    key(
        "fsw.momentum_wheel.modulator_bit_nms",
        "float",
        "N·m·s",
        Value("0.02"),
        Positive,
        "impulse bit of the integrating modulators of the bias modes",
    ),
    table("fsw.spin", Absent, "spin-stabilised modes about +Z_B (Sidi Ch. 6); needs fsw.thrusters"),
    key("fsw.spin.spin_rate_rpm", "float", "rpm", Required, Positive, "spin rate of spin_up and the precession"),
    key("fsw.spin.spin_time_constant_s", "float", "s", Value("60.0"), Positive, "time constant of the spin-rate loop"),
    key("fsw.spin.max_spin_torque_nm", "float", "N·m", Required, Positive, "largest spin-up torque"),
    table("fsw.spin.anc", Required, "active nutation control of the spinning burn (Sidi §6.3, Eq. 6.3.1)"),
    key("fsw.spin.anc.band_low_rad_s", "float", "rad/s", Required, Positive, "lower corner of the band-pass filter"),
    key("fsw.spin.anc.band_high_rad_s", "float", "rad/s", Required, Positive, "upper corner of the band-pass filter"),
    key("fsw.spin.anc.torque_nm", "float", "N·m", Required, Positive, "thruster torque F Delta"),
    key("fsw.spin.anc.on_threshold_deg_s", "float", "deg/s", Required, Positive, "filtered rate that fires"),
    key(
        "fsw.spin.anc.off_threshold_deg_s",
        "float",
        "deg/s",
        Required,
        NonNegative,
        "filtered rate that stops firing (< on)",
    ),
    key("fsw.spin.anc.axes", "one of x | y | both", "-", Value("\"both\""), Any, "controlled transverse axes"),
    table("fsw.spin.despin", Required, "bang-bang despin and denutation (Sidi §6.5, Eq. 6.5.5)"),
    key("fsw.spin.despin.torque_nm", "[float; 3]", "N·m", Required, Positive, "thruster torque about each body axis"),
    key("fsw.spin.despin.dead_zone_deg_s", "[float; 3]", "deg/s", Required, NonNegative, "rate dead zone per axis"),
    table("fsw.spin.precession", Absent, "precession by kicks (Reasenberg TM98-05), the sun as inertial Z"),
    key("fsw.spin.precession.scheme", "one of small_kicks | kick_pair", "-", Required, Any, "scheme A or B"),
    key(
        "fsw.spin.precession.jets",
        "[integer]",
        "-",
        Required,
        NonNegative,
        "spacecraft.thrusters used as jets; torque r x F, min on-time theirs",
    ),
    key("fsw.spin.precession.lead_time_s", "float", "s", Value("60.0"), Positive, "mode entry to the first kick"),
    key("fsw.spin.precession.kick_angle_deg", "float", "deg", Absent, Closed(0.0, 90.0), "kick angle nu (small_kicks)"),
    key(
        "fsw.spin.precession.precession_per_rotation_deg",
        "float",
        "deg",
        Absent,
        Positive,
        "mean precession per rotation (small_kicks)",
    ),
    key("fsw.spin.precession.intervals", "integer", "-", Absent, Positive, "kick intervals flown (small_kicks)"),
    key(
        "fsw.spin.precession.separation_rotations",
        "float",
        "-",
        Absent,
        Positive,
        "separation of the two kicks in rotations (kick_pair)",
    ),
    key(
        "fsw.spin.precession.precession_per_pair_deg",
        "float",
        "deg",
        Absent,
        Positive,
        "precession of each pair (kick_pair)",
    ),
    key(
        "fsw.spin.precession.cycle",
        "one of every_rotation | three_rotation",
        "-",
        Absent,
        Any,
        "pair schedule (kick_pair)",
    ),
    tables("fsw.modes", "the mission sequence: rules of each mode used (safe is added, terminal, if not listed)"),
    key("fsw.modes[].mode", "string", "-", Required, Any, "the mode (a mode name)"),
    key("fsw.modes[].timeout_s", "float", "s", Absent, Positive, "watchdog on the mode's duration"),
    key("fsw.modes[].timeout_to", "string", "-", Absent, Any, "mode entered when the watchdog expires"),
    key(
        "fsw.modes[].max_attitude_error_deg",
        "float",
        "deg",
        Absent,
        Positive,
        "attitude error that sends the mode to safe",
    ),
    key("fsw.modes[].max_rate_deg_s", "float", "deg/s", Absent, Positive, "body rate that sends the mode to safe"),
    key("fsw.modes[].safe_on", "[string]", "-", Value("[]"), Any, "faults (names) that send the mode to safe"),
    key("fsw.modes[].fault_hold_s", "float", "s", Value("0.0"), NonNegative, "persistence before the fallback"),
    tables("fsw.modes[].transitions", "transitions out of the mode, evaluated in order (at most 4)"),
    key("fsw.modes[].transitions[].to", "string", "-", Required, Any, "mode entered"),
    key(
        "fsw.modes[].transitions[].guard",
        "one of attitude_and_rate_below | rate_below | sensor_valid | elapsed_in_mode | at_time | wheel_at_speed | burn_complete",
        "-",
        Required,
        Any,
        "condition",
    ),
    key("fsw.modes[].transitions[].hold_s", "float", "s", Value("0.0"), NonNegative, "time the guard must hold"),
    key(
        "fsw.modes[].transitions[].attitude_deg",
        "float",
        "deg",
        Absent,
        Positive,
        "attitude-error limit (attitude_and_rate_below)",
    ),
    key(
        "fsw.modes[].transitions[].rate_deg_s",
        "float",
        "deg/s",
        Absent,
        Positive,
        "rate limit (attitude_and_rate_below, rate_below)",
    ),
    key("fsw.modes[].transitions[].sensor", "string", "-", Absent, Any, "sensor that must be valid (sensor_valid)"),
    key("fsw.modes[].transitions[].elapsed_s", "float", "s", Absent, NonNegative, "time in mode (elapsed_in_mode)"),
    key("fsw.modes[].transitions[].at_s", "float", "s", Absent, Any, "on-board time (at_time)"),
    key(
        "fsw.modes[].transitions[].wheel_fraction",
        "float",
        "-",
        Absent,
        Positive,
        "wheel momentum fraction of the bias (wheel_at_speed)",
    ),
    tables("timeline", "telecommands at times"),
    key("timeline[].time_s", "float", "s", Required, NonNegative, "when the command is sent; within sim.duration_s"),
    key(
        "timeline[].command",
        "one of set_mode | point_at | set_wheel_health | load_burn | select_thruster_branch",
        "-",
        Required,
        Any,
        "the telecommand",
    ),
    key("timeline[].mode", "string", "-", Absent, Any, "target mode, a flight-software mode name (set_mode)"),
    key(
        "timeline[].target_euler_deg",
        "[float; 3]",
        "deg",
        Absent,
        Closed(-180.0, 180.0),
        "target roll, pitch, yaw, 3-2-1, body from inertial (point_at)",
    ),
    key("timeline[].wheel", "integer", "-", Absent, NonNegative, "wheel index from 0 (set_wheel_health)"),
    key("timeline[].healthy", "bool", "-", Absent, Any, "whether the wheel may be used (set_wheel_health)"),
    key(
        "timeline[].branch",
        "string",
        "-",
        Absent,
        Any,
        "\"primary\" or \"redundant\": thruster branch to fly (select_thruster_branch)",
    ),
    key("timeline[].delta_v_m_s", "float", "m/s", Absent, Positive, "velocity increment of the next burn (load_burn)"),
    key("timeline[].max_duration_s", "float", "s", Absent, Positive, "longest duration of the next burn (load_burn)"),
    tables("faults", "faults injected into the plant at times"),
    key("faults[].time_s", "float", "s", Required, NonNegative, "fault start; within sim.duration_s"),
    key(
        "faults[].kind",
        "one of wheel_failure | wheel_stuck | sensor_bias_jump | sensor_dropout | thruster_stuck_on | thruster_stuck_off",
        "-",
        Required,
        Any,
        "what fails",
    ),
    key(
        "faults[].index",
        "integer",
        "-",
        Absent,
        NonNegative,
        "wheel or thruster index from 0 (wheel and thruster faults)",
    ),
    key(
        "faults[].sensor",
        "one of gyro | star_tracker | sun_sensor | coarse_sun_sensor | earth_sensor | magnetometer",
        "-",
        Absent,
        Any,
        "sensor affected (sensor faults)",
    ),
    key("faults[].bias", "[float; 3]", "deg/s (gyro) or deg", Absent, Any, "bias step (sensor_bias_jump)"),
    key("faults[].duration_s", "float", "s", Absent, Positive, "fault length; absent means to the end"),
    table("pass", Value("{}"), "declared pass criteria of the full run; each present is evaluated"),
    key("pass.final_mode", "string", "-", Absent, Any, "mode the run must end in (a mode name)"),
    key(
        "pass.mode_sequence",
        "[string]",
        "-",
        Absent,
        Any,
        "modes the run must enter in this order from its initial mode (others may come between)",
    ),
    key(
        "pass.max_pointing_error_deg",
        "float",
        "deg",
        Absent,
        Positive,
        "largest attitude error on any axis after pointing_after_s",
    ),
    key("pass.pointing_after_s", "float", "s", Value("0.0"), NonNegative, "start of the pointing window"),
    key(
        "pass.settle_s",
        "float",
        "s",
        Value("0.0"),
        NonNegative,
        "time after each mode entry left out of that mode's error statistics",
    ),
    key("pass.max_final_rate_deg_s", "float", "deg/s", Absent, Positive, "largest body rate magnitude at the end"),
    key("pass.max_wheel_speed_rpm", "float", "rpm", Absent, Positive, "largest wheel speed over the run"),
    key("pass.max_thruster_on_time_s", "float", "s", Absent, NonNegative, "largest total thruster on-time"),
    key(
        "pass.min_spin_axis_travel_deg",
        "float",
        "deg",
        Absent,
        NonNegative,
        "smallest angle of body +Z (the spin axis) between start and end",
    ),
    key(
        "pass.max_spin_axis_travel_deg",
        "float",
        "deg",
        Absent,
        NonNegative,
        "largest angle of body +Z (the spin axis) between start and end",
    ),
    table("ci", Absent, "shorter variant for the test suite (`aocs run --ci`)"),
    key("ci.duration_s", "float", "s", Required, Positive, "simulated duration of the CI variant"),
    table("ci.pass", Value("{}"), "criteria of the CI variant (replace [pass])"),
    key("ci.pass.final_mode", "string", "-", Absent, Any, PASS_DOC),
    key("ci.pass.mode_sequence", "[string]", "-", Absent, Any, PASS_DOC),
    key("ci.pass.max_pointing_error_deg", "float", "deg", Absent, Positive, PASS_DOC),
    key("ci.pass.pointing_after_s", "float", "s", Value("0.0"), NonNegative, PASS_DOC),
    key("ci.pass.settle_s", "float", "s", Value("0.0"), NonNegative, PASS_DOC),
    key("ci.pass.max_final_rate_deg_s", "float", "deg/s", Absent, Positive, PASS_DOC),
    key("ci.pass.max_wheel_speed_rpm", "float", "rpm", Absent, Positive, PASS_DOC),
    key("ci.pass.max_thruster_on_time_s", "float", "s", Absent, NonNegative, PASS_DOC),
    key("ci.pass.min_spin_axis_travel_deg", "float", "deg", Absent, NonNegative, PASS_DOC),
    key("ci.pass.max_spin_axis_travel_deg", "float", "deg", Absent, NonNegative, PASS_DOC),
    table(
        "dispersions",
        Value("{}"),
        "how the truth differs from the nominal spacecraft: `aocs mc` draws each spread per run, `aocs run` applies `fixed` ones only",
    ),
    key("dispersions.inertia_scale", SPREAD, "-", Absent, NonNegative, "relative error of Ixx, Iyy, Izz (3)"),
    key("dispersions.com_offset_m", SPREAD, "m", Absent, NonNegative, "centre-of-mass offset, body axes (3)"),
    key(
        "dispersions.wheel_misalignment_deg",
        SPREAD,
        "deg",
        Absent,
        NonNegative,
        "rotation vector of each wheel axis (3 per wheel)",
    ),
    key(
        "dispersions.thruster_misalignment_deg",
        SPREAD,
        "deg",
        Absent,
        NonNegative,
        "rotation vector of each thruster direction (3 per thruster)",
    ),
    key("dispersions.gyro_bias_deg_s", SPREAD, "deg/s", Absent, NonNegative, "added to the gyro bias (3)"),
    key("dispersions.sensor_noise_scale", SPREAD, "-", Absent, NonNegative, "relative error of every sensor noise (1)"),
    key("dispersions.initial_attitude_deg", SPREAD, "deg", Absent, NonNegative, "rotation of the initial attitude (3)"),
    key("dispersions.initial_rate_deg_s", SPREAD, "deg/s", Absent, NonNegative, "added to the initial rate (3)"),
    key(
        "dispersions.residual_dipole_scale",
        SPREAD,
        "-",
        Absent,
        NonNegative,
        "relative error of the residual dipole (1)",
    ),
    key(
        "dispersions.solar_pressure_scale",
        SPREAD,
        "-",
        Absent,
        NonNegative,
        "relative error of the solar-pressure area (1)",
    ),
];

/// The type of a `[dispersions]` entry: one spread, `normal` and `uniform` in the key's
/// unit (one sigma, half-width), `fixed` one value or one per element. The range is
/// that of the widths; element counts are in the meaning.
const SPREAD: &str = "spread: { normal = float }, { uniform = float } or { fixed = float or [float] }";

/// The metadata of the key whose pattern (`a.b[].c`) is `pattern`.
pub fn lookup(pattern: &str) -> Option<&'static KeyInfo> {
    KEYS.iter().find(|k| k.path == pattern)
}

/// Checks every numeric value of the document against its key's [`Range`].
///
/// # Errors
/// The first value out of range, located at its key.
pub fn check_ranges(file: &str, index: &SpanIndex<'_>, doc: &toml::Table) -> Result<(), ScenarioError> {
    walk_table(doc, &KeyPath::root(), &mut |path, value| {
        let Some(info) = lookup(&leaf_pattern(path)) else { return Ok(()) };
        if info.range.accepts(value) {
            Ok(())
        } else {
            Err(ScenarioError::at(file, index, path, format!("{}, got {value}", info.range.describe())))
        }
    })
}

/// The pattern of the key that holds a leaf: array indices inside a value (vector and
/// matrix elements) belong to the key itself.
fn leaf_pattern(path: &KeyPath) -> String {
    let pattern = path.pattern();
    let mut trimmed = pattern.as_str();
    while lookup(trimmed).is_none() {
        match trimmed.strip_suffix("[]") {
            Some(shorter) => trimmed = shorter,
            None => break,
        }
    }
    trimmed.to_owned()
}

type Visit<'a> = dyn FnMut(&KeyPath, f64) -> Result<(), ScenarioError> + 'a;

fn walk_table(table: &toml::Table, path: &KeyPath, visit: &mut Visit<'_>) -> Result<(), ScenarioError> {
    table.iter().try_for_each(|(k, v)| walk_value(v, &path.key(k), visit))
}

fn walk_value(value: &toml::Value, path: &KeyPath, visit: &mut Visit<'_>) -> Result<(), ScenarioError> {
    match value {
        toml::Value::Float(f) => visit(path, *f),
        #[allow(clippy::cast_precision_loss)]
        toml::Value::Integer(i) => visit(path, *i as f64),
        toml::Value::Array(a) => a.iter().enumerate().try_for_each(|(i, v)| walk_value(v, &path.index(i), visit)),
        toml::Value::Table(t) => walk_table(t, path, visit),
        _ => Ok(()),
    }
}

/// The reference of every key, as `aocs schema` prints it.
pub fn reference() -> String {
    let mut out = String::from(
        "# Scenario schema reference (schema_version = 1)\n\n\
         Every dimensioned key carries its unit as a suffix. `[]` marks an element of an array of tables.\n\n\
         | key | type | unit | default | range | meaning |\n|---|---|---|---|---|---|\n",
    );
    for k in KEYS {
        let default = match k.default {
            Required => "required".to_owned(),
            Absent => "absent".to_owned(),
            Value(v) => format!("`{v}`"),
        };
        let range = if k.kind.contains("float") || k.kind.contains("integer") {
            k.range.describe().trim_start_matches("must be ").to_owned()
        } else {
            "-".to_owned()
        };
        let _ = writeln!(out, "| `{}` | {} | {} | {} | {} | {} |", k.path, k.kind, k.unit, default, range, k.doc);
    }
    out
}
