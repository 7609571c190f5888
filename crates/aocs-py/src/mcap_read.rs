//! The time histories of a run, read back from its MCAP log (the file `aocs run` writes).
//!
//! Every periodic channel is written once per log step, in the same order, so sample `i`
//! of each channel belongs to the same time; the events channel is written as things
//! happen. Only the channels [`RunData`] holds are decoded.

use serde::Deserialize;
use serde_json::Value;

/// A run's arrays, one row per log sample (SI unless the name carries a unit).
#[derive(Debug, Default, Clone, PartialEq)]
pub struct RunData {
    /// Log times [s].
    pub t: Vec<f64>,
    /// True attitude, inertial -> body, scalar last.
    pub quaternion: Vec<[f64; 4]>,
    /// True inertial body rate, body axes [rad/s].
    pub body_rate: Vec<[f64; 3]>,
    /// True attitude error roll, pitch, yaw against the FSW's target [deg].
    pub attitude_error_deg: Vec<[f64; 3]>,
    /// Wheel speeds [rpm], one row per sample.
    pub wheel_speed_rpm: Vec<Vec<f64>>,
    /// Commanded thruster on-times of the cycle [s], one row per sample.
    pub thruster_on_time: Vec<Vec<f64>>,
    /// Flight-software mode per sample.
    pub mode: Vec<String>,
    /// Events: the message fields plus `time_s`.
    pub events: Vec<serde_json::Map<String, Value>>,
}

#[derive(Deserialize)]
struct TruthAttitude {
    q: [f64; 4],
    rate_rad_s: [f64; 3],
}

#[derive(Deserialize)]
struct AttitudeError {
    roll_deg: f64,
    pitch_deg: f64,
    yaw_deg: f64,
}

#[derive(Deserialize)]
struct Wheels {
    speed_rpm: Vec<f64>,
}

#[derive(Deserialize)]
struct Commands {
    thruster_on_time_s: Vec<f64>,
}

#[derive(Deserialize)]
struct Mode {
    mode: String,
}

#[allow(clippy::cast_precision_loss)]
fn seconds(log_time_ns: u64) -> f64 {
    log_time_ns as f64 * 1e-9
}

fn parse<'a, T: Deserialize<'a>>(topic: &str, data: &'a [u8]) -> Result<T, String> {
    serde_json::from_slice(data).map_err(|e| format!("{topic}: {e}"))
}

impl RunData {
    fn push(&mut self, topic: &str, log_time: u64, data: &[u8]) -> Result<(), String> {
        match topic {
            "/truth/attitude" => {
                let m: TruthAttitude = parse(topic, data)?;
                self.t.push(seconds(log_time));
                self.quaternion.push(m.q);
                self.body_rate.push(m.rate_rad_s);
            }
            "/fsw/attitude_error" => {
                let m: AttitudeError = parse(topic, data)?;
                self.attitude_error_deg.push([m.roll_deg, m.pitch_deg, m.yaw_deg]);
            }
            "/wheels" => self.wheel_speed_rpm.push(parse::<Wheels>(topic, data)?.speed_rpm),
            "/fsw/commands" => self.thruster_on_time.push(parse::<Commands>(topic, data)?.thruster_on_time_s),
            "/fsw/mode" => self.mode.push(parse::<Mode>(topic, data)?.mode),
            "/fsw/events" => {
                let mut m: serde_json::Map<String, Value> = parse(topic, data)?;
                m.insert("time_s".to_owned(), Value::from(seconds(log_time)));
                self.events.push(m);
            }
            _ => {}
        }
        Ok(())
    }

    /// Checks that the periodic channels have one sample per log time.
    fn check(&self) -> Result<(), String> {
        let n = self.t.len();
        let lengths = [
            ("/fsw/attitude_error", self.attitude_error_deg.len()),
            ("/wheels", self.wheel_speed_rpm.len()),
            ("/fsw/commands", self.thruster_on_time.len()),
            ("/fsw/mode", self.mode.len()),
        ];
        match lengths.iter().find(|(_, len)| *len != n) {
            Some((topic, len)) => Err(format!("{topic} has {len} samples, /truth/attitude {n}")),
            None => Ok(()),
        }
    }
}

/// Reads the arrays of a run from the bytes of its MCAP file.
///
/// # Errors
/// A file that is not a complete MCAP log of a run.
pub fn read(bytes: &[u8]) -> Result<RunData, String> {
    let mut data = RunData::default();
    for message in mcap::MessageStream::new(bytes).map_err(|e| e.to_string())? {
        let m = message.map_err(|e| e.to_string())?;
        data.push(&m.channel.topic, m.log_time, &m.data)?;
    }
    data.check()?;
    Ok(data)
}
