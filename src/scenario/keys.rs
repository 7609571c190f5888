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
    key("fsw.initial_mode", "string", "-", Absent, Any, "mode the flight software starts in (a mode name)"),
    tables("timeline", "telecommands at times"),
    key("timeline[].time_s", "float", "s", Required, NonNegative, "when the command is sent; within sim.duration_s"),
    key("timeline[].command", "one of set_mode | point_at | set_wheel_health", "-", Required, Any, "the telecommand"),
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
        "one of gyro | star_tracker | sun_sensor | earth_sensor | magnetometer",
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
    table("ci", Absent, "shorter variant for the test suite (`aocs run --ci`)"),
    key("ci.duration_s", "float", "s", Required, Positive, "simulated duration of the CI variant"),
    table("ci.pass", Value("{}"), "criteria of the CI variant (replace [pass])"),
    key("ci.pass.final_mode", "string", "-", Absent, Any, PASS_DOC),
    key("ci.pass.max_pointing_error_deg", "float", "deg", Absent, Positive, PASS_DOC),
    key("ci.pass.pointing_after_s", "float", "s", Value("0.0"), NonNegative, PASS_DOC),
    key("ci.pass.settle_s", "float", "s", Value("0.0"), NonNegative, PASS_DOC),
    key("ci.pass.max_final_rate_deg_s", "float", "deg/s", Absent, Positive, PASS_DOC),
    key("ci.pass.max_wheel_speed_rpm", "float", "rpm", Absent, Positive, PASS_DOC),
    key("ci.pass.max_thruster_on_time_s", "float", "s", Absent, NonNegative, PASS_DOC),
];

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
