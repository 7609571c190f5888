//! Telemetry payloads, one type per MCAP channel, and each channel's JSON Schema.
//!
//! Keys carry their unit as a suffix (this is an edge of the system, like the scenario
//! file); SI throughout except where the suffix says `_deg` or `_rpm`. A payload type
//! names its channel through [`Message::TOPIC`]; [`Topic::schema`] is the JSON Schema
//! that every payload of the channel validates against (checked by the tests).

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};

/// A telemetry channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Topic {
    /// True attitude and body rate, from the plant.
    TruthAttitude,
    /// True orbit state, from the plant.
    TruthOrbit,
    /// Gyro output.
    SensorGyro,
    /// Star-tracker output.
    SensorStarTracker,
    /// Sun-sensor output.
    SensorSun,
    /// Earth-sensor output.
    SensorEarth,
    /// Magnetometer output.
    SensorMagnetometer,
    /// The flight software's attitude and rate estimate.
    FswEstimate,
    /// The flight software's attitude error.
    FswAttitudeError,
    /// Actuator commands from the flight software.
    FswCommands,
    /// Wheel states, from the plant.
    Wheels,
    /// The flight software's mode.
    FswMode,
    /// Mode transitions, faults and telecommands, each with its reason.
    FswEvents,
    /// Attitude as `foxglove.FrameTransform` for Foxglove's 3D panel.
    Tf,
}

impl Topic {
    /// Every channel, in channel-id order.
    pub const ALL: [Topic; 14] = [
        Topic::TruthAttitude,
        Topic::TruthOrbit,
        Topic::SensorGyro,
        Topic::SensorStarTracker,
        Topic::SensorSun,
        Topic::SensorEarth,
        Topic::SensorMagnetometer,
        Topic::FswEstimate,
        Topic::FswAttitudeError,
        Topic::FswCommands,
        Topic::Wheels,
        Topic::FswMode,
        Topic::FswEvents,
        Topic::Tf,
    ];

    /// The MCAP topic name.
    pub const fn name(self) -> &'static str {
        match self {
            Topic::TruthAttitude => "/truth/attitude",
            Topic::TruthOrbit => "/truth/orbit",
            Topic::SensorGyro => "/sensors/gyro",
            Topic::SensorStarTracker => "/sensors/star_tracker",
            Topic::SensorSun => "/sensors/sun_sensor",
            Topic::SensorEarth => "/sensors/earth_sensor",
            Topic::SensorMagnetometer => "/sensors/magnetometer",
            Topic::FswEstimate => "/fsw/estimate",
            Topic::FswAttitudeError => "/fsw/attitude_error",
            Topic::FswCommands => "/fsw/commands",
            Topic::Wheels => "/wheels",
            Topic::FswMode => "/fsw/mode",
            Topic::FswEvents => "/fsw/events",
            Topic::Tf => "/tf",
        }
    }

    /// The schema name recorded in the MCAP file.
    pub const fn schema_name(self) -> &'static str {
        match self {
            Topic::TruthAttitude => "aocs.TruthAttitude",
            Topic::TruthOrbit => "aocs.TruthOrbit",
            Topic::SensorGyro => "aocs.Gyro",
            Topic::SensorStarTracker => "aocs.StarTracker",
            Topic::SensorSun => "aocs.SunSensor",
            Topic::SensorEarth => "aocs.EarthSensor",
            Topic::SensorMagnetometer => "aocs.Magnetometer",
            Topic::FswEstimate => "aocs.Estimate",
            Topic::FswAttitudeError => "aocs.AttitudeError",
            Topic::FswCommands => "aocs.Commands",
            Topic::Wheels => "aocs.Wheels",
            Topic::FswMode => "aocs.Mode",
            Topic::FswEvents => "aocs.Event",
            Topic::Tf => "foxglove.FrameTransform",
        }
    }

    /// The channel's JSON Schema (draft 2020-12).
    pub fn schema(self) -> Value {
        let (title, properties): (&str, Value) = match self {
            Topic::TruthAttitude => (
                "True attitude (quaternion body from inertial, scalar last) and body rate",
                json!({"q": vec_n(4, "-"), "rate_rad_s": vec_n(3, "rad/s"), "euler_deg": vec_n(3, "deg")}),
            ),
            Topic::TruthOrbit => (
                "True orbit state, inertial frame",
                json!({"position_m": vec_n(3, "m"), "velocity_m_s": vec_n(3, "m/s")}),
            ),
            Topic::SensorGyro => {
                ("Gyro output, body axes", json!({"valid": boolean(), "rate_rad_s": vec_n(3, "rad/s")}))
            }
            Topic::SensorStarTracker => {
                ("Star-tracker attitude, body from inertial", json!({"valid": boolean(), "q": vec_n(4, "-")}))
            }
            Topic::SensorSun => ("Sun direction, body axes", json!({"valid": boolean(), "direction": vec_n(3, "-")})),
            Topic::SensorEarth => (
                "Earth-sensor roll and pitch",
                json!({"valid": boolean(), "roll_rad": number("rad"), "pitch_rad": number("rad")}),
            ),
            Topic::SensorMagnetometer => {
                ("Magnetic field, body axes", json!({"valid": boolean(), "field_t": vec_n(3, "T")}))
            }
            Topic::FswEstimate => (
                "Flight-software attitude and rate estimate",
                json!({"q": vec_n(4, "-"), "rate_rad_s": vec_n(3, "rad/s"), "valid": boolean()}),
            ),
            Topic::FswAttitudeError => (
                "Attitude error: roll, pitch, yaw and the error quaternion (Sidi Eq. 7.2.13)",
                json!({"roll_deg": number("deg"), "pitch_deg": number("deg"), "yaw_deg": number("deg"),
                       "q_error": vec_n(4, "-")}),
            ),
            Topic::FswCommands => (
                "Actuator commands",
                json!({"wheel_torque_nm": vec_any("N·m"), "thruster_on_time_s": vec_any("s"),
                       "dipole_am2": vec_any("A·m²"), "thruster_branch": string()}),
            ),
            Topic::Wheels => (
                "Wheel states",
                json!({"speed_rad_s": vec_any("rad/s"), "speed_rpm": vec_any("rpm"),
                       "momentum_nms": vec_any("N·m·s"), "torque_nm": vec_any("N·m")}),
            ),
            Topic::FswMode => ("Flight-software mode", json!({"mode": string(), "mode_id": integer()})),
            Topic::FswEvents => (
                "A mode transition, fault or telecommand with its reason",
                json!({"kind": string(), "severity": string(), "name": string(), "reason": string()}),
            ),
            Topic::Tf => return frame_transform_schema(),
        };
        object(title, properties)
    }
}

fn object(title: &str, properties: Value) -> Value {
    let required: Vec<&String> = properties.as_object().map(|m| m.keys().collect()).unwrap_or_default();
    json!({
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": title,
        "type": "object",
        "properties": properties,
        "required": required,
        "additionalProperties": false,
    })
}

fn number(unit: &str) -> Value {
    json!({"type": "number", "description": format!("[{unit}]")})
}
fn integer() -> Value {
    json!({"type": "integer"})
}
fn string() -> Value {
    json!({"type": "string"})
}
fn boolean() -> Value {
    json!({"type": "boolean"})
}
fn vec_n(n: usize, unit: &str) -> Value {
    json!({"type": "array", "items": {"type": "number"}, "minItems": n, "maxItems": n, "description": format!("[{unit}]")})
}
fn vec_any(unit: &str) -> Value {
    json!({"type": "array", "items": {"type": "number"}, "description": format!("[{unit}]")})
}

/// The schema of Foxglove's `foxglove.FrameTransform` in JSON encoding.
fn frame_transform_schema() -> Value {
    let xyz = |extra: &[&str]| {
        let mut props = serde_json::Map::new();
        let mut names = vec!["x", "y", "z"];
        names.extend_from_slice(extra);
        for n in &names {
            props.insert((*n).to_owned(), json!({"type": "number"}));
        }
        json!({"type": "object", "properties": props, "required": names, "additionalProperties": false})
    };
    json!({
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "foxglove.FrameTransform",
        "description": "A transform between two reference frames in 3D space",
        "type": "object",
        "properties": {
            "timestamp": {
                "type": "object",
                "properties": {"sec": {"type": "integer", "minimum": 0}, "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}},
                "required": ["sec", "nsec"],
                "additionalProperties": false,
            },
            "parent_frame_id": {"type": "string"},
            "child_frame_id": {"type": "string"},
            "translation": xyz(&[]),
            "rotation": xyz(&["w"]),
        },
        "required": ["timestamp", "parent_frame_id", "child_frame_id", "translation", "rotation"],
        "additionalProperties": false,
    })
}

/// A payload of one channel.
pub trait Message: Serialize {
    /// The channel it goes on.
    const TOPIC: Topic;
}

macro_rules! message {
    ($ty:ident, $topic:ident, $doc:literal { $($(#[$fdoc:meta])* $field:ident : $fty:ty),* $(,)? }) => {
        #[doc = $doc]
        #[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
        pub struct $ty {
            $($(#[$fdoc])* pub $field: $fty),*
        }
        impl Message for $ty {
            const TOPIC: Topic = Topic::$topic;
        }
    };
}

message!(TruthAttitude, TruthAttitude, "`/truth/attitude`." {
    /// Quaternion body from inertial, scalar last [-].
    q: [f64; 4],
    /// Body rate relative to inertial, body axes [rad/s].
    rate_rad_s: [f64; 3],
    /// Roll, pitch, yaw (3-2-1) of body from inertial [deg].
    euler_deg: [f64; 3],
});
message!(TruthOrbit, TruthOrbit, "`/truth/orbit`." {
    /// Position, inertial [m].
    position_m: [f64; 3],
    /// Velocity, inertial [m/s].
    velocity_m_s: [f64; 3],
});
message!(Gyro, SensorGyro, "`/sensors/gyro`." {
    /// Whether the sample is valid.
    valid: bool,
    /// Measured rate, body axes [rad/s].
    rate_rad_s: [f64; 3],
});
message!(StarTracker, SensorStarTracker, "`/sensors/star_tracker`." {
    /// Whether the sample is valid.
    valid: bool,
    /// Measured quaternion body from inertial [-].
    q: [f64; 4],
});
message!(SunSensor, SensorSun, "`/sensors/sun_sensor`." {
    /// Whether the sun is in view.
    valid: bool,
    /// Unit sun direction, body axes [-].
    direction: [f64; 3],
});
message!(EarthSensor, SensorEarth, "`/sensors/earth_sensor`." {
    /// Whether the earth is in view.
    valid: bool,
    /// Roll [rad].
    roll_rad: f64,
    /// Pitch [rad].
    pitch_rad: f64,
});
message!(Magnetometer, SensorMagnetometer, "`/sensors/magnetometer`." {
    /// Whether the sample is valid.
    valid: bool,
    /// Field, body axes [T].
    field_t: [f64; 3],
});
message!(Estimate, FswEstimate, "`/fsw/estimate`." {
    /// Estimated quaternion body from reference [-].
    q: [f64; 4],
    /// Estimated body rate [rad/s].
    rate_rad_s: [f64; 3],
    /// Whether the estimate is valid.
    valid: bool,
});
message!(AttitudeError, FswAttitudeError, "`/fsw/attitude_error`." {
    /// Roll error [deg].
    roll_deg: f64,
    /// Pitch error [deg].
    pitch_deg: f64,
    /// Yaw error [deg].
    yaw_deg: f64,
    /// Error quaternion, canonical (q4 >= 0) [-].
    q_error: [f64; 4],
});
message!(Commands, FswCommands, "`/fsw/commands`." {
    /// Wheel torque commands [N·m].
    wheel_torque_nm: Vec<f64>,
    /// Thruster on-times in this FSW cycle [s].
    thruster_on_time_s: Vec<f64>,
    /// Torquer dipole commands [A·m²].
    dipole_am2: Vec<f64>,
    /// Thruster branch whose latch valve is open: `primary` or `redundant`.
    thruster_branch: String,
});
message!(Wheels, Wheels, "`/wheels`." {
    /// Wheel speeds [rad/s].
    speed_rad_s: Vec<f64>,
    /// Wheel speeds [rpm].
    speed_rpm: Vec<f64>,
    /// Wheel angular momenta [N·m·s].
    momentum_nms: Vec<f64>,
    /// Torques the wheels apply [N·m].
    torque_nm: Vec<f64>,
});
message!(Mode, FswMode, "`/fsw/mode`." {
    /// Mode name.
    mode: String,
    /// Mode identifier.
    mode_id: i64,
});
message!(Event, FswEvents, "`/fsw/events`." {
    /// `mode_transition`, `fault`, `telecommand`, `fault_injected`.
    kind: String,
    /// `info`, `warning` or `error`.
    severity: String,
    /// What happened (the new mode, the fault, the command).
    name: String,
    /// Why.
    reason: String,
});

/// A `foxglove.Time`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Default)]
pub struct Time {
    /// Whole seconds [s].
    pub sec: u64,
    /// Nanoseconds [ns].
    pub nsec: u32,
}

/// A `foxglove.Vector3`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Default)]
pub struct Xyz {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
}

/// A `foxglove.Quaternion` (Hamilton, active, scalar `w`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Default)]
pub struct Xyzw {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
    /// w.
    pub w: f64,
}

/// `/tf`: a `foxglove.FrameTransform` of the body frame in the inertial frame.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct FrameTransform {
    /// Simulation time.
    pub timestamp: Time,
    /// `inertial`.
    pub parent_frame_id: String,
    /// `body`.
    pub child_frame_id: String,
    /// Zero: the 3D panel shows the attitude [m].
    pub translation: Xyz,
    /// Rotation of the body frame in the inertial frame.
    pub rotation: Xyzw,
}

impl Message for FrameTransform {
    const TOPIC: Topic = Topic::Tf;
}

impl FrameTransform {
    /// The transform for the book's quaternion `q` (body from inertial, scalar last).
    ///
    /// Foxglove's rotation is active, child (body) to parent (inertial): the rotation
    /// matrix `A(q)ᵀ`, which is the Hamilton quaternion with the same four components
    /// (see [`aocs_fsw::attitude`], "Relation to nalgebra").
    pub fn body_in_inertial(time_ns: u64, q: [f64; 4]) -> Self {
        let [x, y, z, w] = q;
        Self {
            timestamp: time_from_ns(time_ns),
            parent_frame_id: "inertial".to_owned(),
            child_frame_id: "body".to_owned(),
            translation: Xyz::default(),
            rotation: Xyzw { x, y, z, w },
        }
    }
}

/// A `foxglove.Time` from nanoseconds.
pub fn time_from_ns(ns: u64) -> Time {
    #[allow(clippy::cast_possible_truncation)]
    Time { sec: ns / 1_000_000_000, nsec: (ns % 1_000_000_000) as u32 }
}
