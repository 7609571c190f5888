//! The time series the plots draw, from a finished run's MCAP file read by the
//! telemetry's one reader ([`crate::telemetry::reader`]). Units are those a GNC
//! engineer reads: degrees, deg/s, rpm, milliseconds.

use std::collections::BTreeMap;

use aocs_fsw::attitude::Quaternion;

use crate::telemetry::channels::euler_321_deg;
use crate::telemetry::messages::{self, Event};
use crate::telemetry::reader::Log;

/// One named curve: (time \[s\], value) in time order, value in the panel's unit.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Series {
    /// Legend text.
    pub name: String,
    /// Its colour's index ([`super::chart::colour`]): the axis, or the wheel or thruster
    /// index as the scenario numbers them, so it is the same in every plot and run.
    pub colour: usize,
    /// A reference the other curves should follow (a target), drawn beneath them.
    pub reference: bool,
    /// Samples (time \[s\], value).
    pub points: Vec<(f64, f64)>,
}

/// What a timeline marker shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MarkerKind {
    /// A fault raised by the flight software or injected into the plant.
    FaultRaised,
    /// A fault the flight software cleared.
    FaultCleared,
    /// A telecommand sent or acted on.
    Telecommand,
}

impl MarkerKind {
    /// The kind of an `/fsw/events` payload; `None` for those the timeline shows as
    /// mode bands already (transitions) or not at all.
    pub fn of(event: &Event) -> Option<Self> {
        match (event.kind.as_str(), event.severity.as_str()) {
            ("fault_injected", _) => Some(MarkerKind::FaultRaised),
            ("fault", "info") => Some(MarkerKind::FaultCleared),
            ("fault", _) => Some(MarkerKind::FaultRaised),
            ("telecommand", _) => Some(MarkerKind::Telecommand),
            _ => None,
        }
    }
}

/// A logged flight-software event, for markers on the mode timeline.
#[derive(Debug, Clone, PartialEq)]
pub struct Marker {
    /// When \[s\].
    pub time: f64,
    /// What it shows.
    pub kind: MarkerKind,
    /// What happened (the fault, the command).
    pub name: String,
}

/// Longest telecommand label \[characters\] (`GoToMode(GeoEarthAcquisition)` fits); a
/// longer command is labelled by its name alone (`PointAt`, not its quaternion).
const LABEL_CHARS: usize = 32;

impl Marker {
    /// The marker's label: the fault, `… cleared`, or the command.
    pub fn label(&self) -> String {
        match self.kind {
            MarkerKind::FaultRaised => self.name.clone(),
            MarkerKind::FaultCleared => format!("{} cleared", self.name),
            MarkerKind::Telecommand if self.name.chars().count() > LABEL_CHARS => {
                self.name.split(['(', ' ']).next().unwrap_or_default().to_owned()
            }
            MarkerKind::Telecommand => self.name.clone(),
        }
    }
}

/// Everything the plots need from one run.
#[derive(Debug, Clone, Default)]
pub struct RunData {
    /// Roll, pitch, yaw of the true attitude error \[deg\] (`/truth/attitude_error`).
    pub attitude_error_deg: Vec<Series>,
    /// The true attitude's roll, pitch, yaw (3-2-1 Euler angles from inertial) and,
    /// as references, the target's \[deg\] (`/truth/attitude`,
    /// `/truth/attitude_error`'s `target_q`).
    pub attitude_deg: Vec<Series>,
    /// True body rate about x, y, z [deg/s] (`/truth/attitude`).
    pub body_rate_deg_s: Vec<Series>,
    /// Speed of each wheel \[rpm\] (`/wheels`).
    pub wheel_speed_rpm: Vec<Series>,
    /// Angular momentum of each wheel [N·m·s] (`/wheels`).
    pub wheel_momentum_nms: Vec<Series>,
    /// Duty cycle of each thruster over each log interval, from the on-time summed over
    /// every step of it \[%\] (`/actuators/applied`).
    pub thruster_duty_percent: Vec<Series>,
    /// Commanded torquer dipole about x, y, z [A·m²] (`/fsw/commands`).
    pub dipole_am2: Vec<Series>,
    /// Mode samples (time \[s\], mode id, name) (`/fsw/mode`).
    pub modes: Vec<(f64, i64, String)>,
    /// Faults and telecommands (`/fsw/events`).
    pub markers: Vec<Marker>,
    /// Last log time \[s\].
    pub end_time: f64,
}

/// Appends `values` at `t` to one series per element, creating series named by `name`
/// as vectors grow (a wheel count never changes in a run, but nothing here relies on it).
fn push_vector(series: &mut Vec<Series>, t: f64, values: &[f64], name: impl Fn(usize) -> String) {
    while series.len() < values.len() {
        let i = series.len();
        series.push(Series { name: name(i), colour: i, ..Series::default() });
    }
    for (s, v) in series.iter_mut().zip(values) {
        s.points.push((t, *v));
    }
}

fn axis(i: usize) -> String {
    ["x", "y", "z"].get(i).map_or_else(|| format!("axis {i}"), |a| (*a).to_owned())
}

/// The attitude angles' names, in the order of the logged vectors.
const EULER: [&str; 3] = ["roll", "pitch", "yaw"];

impl RunData {
    /// Reads every message of an MCAP file.
    ///
    /// # Errors
    /// A file that is not MCAP, is truncated, or holds a payload of the wrong shape.
    pub fn from_mcap(bytes: &[u8]) -> Result<Self, String> {
        Self::from_log(&Log::read(bytes)?)
    }

    /// The series of a decoded log.
    ///
    /// # Errors
    /// A payload of the wrong shape.
    pub fn from_log(log: &Log) -> Result<Self, String> {
        let mut data = RunData { end_time: log.end_time, ..RunData::default() };
        let euler = |i: usize| EULER.get(i).copied().unwrap_or("?").to_owned();
        let mut target_deg = Vec::new();
        for (t, e) in log.get(messages::TRUTH_ATTITUDE_ERROR)? {
            push_vector(&mut data.attitude_error_deg, t, &e.error_deg, euler);
            if let Ok(q) = <[f64; 4]>::try_from(e.target_q.as_slice()) {
                push_vector(&mut target_deg, t, &euler_321_deg(&Quaternion { q }), |i| format!("{} target", euler(i)));
            }
        }
        let mut attitude_deg = Vec::new();
        for (t, a) in log.get(messages::TRUTH_ATTITUDE)? {
            let rate: Vec<f64> = a.rate_rad_s.iter().map(|w| w.to_degrees()).collect();
            push_vector(&mut data.body_rate_deg_s, t, &rate, axis);
            push_vector(&mut attitude_deg, t, &a.euler_deg, euler);
        }
        // Targets first, so the attitude is drawn over them.
        data.attitude_deg =
            target_deg.into_iter().map(|s| Series { reference: true, ..s }).chain(attitude_deg).collect();
        let wheel = |i: usize| format!("wheel {i}");
        for (t, w) in log.get(messages::WHEELS)? {
            push_vector(&mut data.wheel_speed_rpm, t, &w.speed_rpm, wheel);
            push_vector(&mut data.wheel_momentum_nms, t, &w.momentum_nms, wheel);
        }
        for (t, a) in log.get(messages::ACTUATORS_APPLIED)?.into_iter().filter(|(_, a)| a.interval_s > 0.0) {
            let duty: Vec<f64> = a.thruster_on_time_sum_s.iter().map(|on| 100.0 * on / a.interval_s).collect();
            push_vector(&mut data.thruster_duty_percent, t, &duty, |i| format!("thruster {i}"));
        }
        for (t, c) in log.get(messages::FSW_COMMANDS)? {
            push_vector(&mut data.dipole_am2, t, &c.dipole_am2, axis);
        }
        data.modes = log.get(messages::FSW_MODE)?.into_iter().map(|(t, m)| (t, m.mode_id, m.mode)).collect();
        data.markers = log
            .get(messages::FSW_EVENTS)?
            .into_iter()
            .filter_map(|(t, e)| MarkerKind::of(&e).map(|kind| Marker { time: t, kind, name: e.name }))
            .collect();
        Ok(data)
    }

    /// The modes in the run ordered by mode id, each with its name.
    pub fn mode_names(&self) -> Vec<(i64, String)> {
        let names: BTreeMap<i64, &str> = self.modes.iter().map(|(_, id, name)| (*id, name.as_str())).collect();
        names.into_iter().map(|(id, name)| (id, name.to_owned())).collect()
    }

    /// Consecutive stretches in one mode: (start \[s\], end \[s\], mode id); each ends where
    /// the next begins, the last at the end of the log.
    pub fn mode_segments(&self) -> Vec<(f64, f64, i64)> {
        let mut segments: Vec<(f64, f64, i64)> = Vec::new();
        for (t, id, _) in &self.modes {
            match segments.last_mut() {
                Some(last) if last.2 == *id => last.1 = *t,
                Some(last) => {
                    last.1 = *t;
                    segments.push((*t, *t, *id));
                }
                None => segments.push((*t, *t, *id)),
            }
        }
        if let Some(last) = segments.last_mut() {
            last.1 = last.1.max(self.end_time);
        }
        segments
    }
}

/// Thins `points` to at most `2·buckets` (plus the first and last) by keeping the
/// smallest and largest value of each of `buckets` equal time slices, in time order:
/// a plot `buckets` pixels wide then shows every peak and spike of the full series,
/// while its SVG stays small for day-long runs.
pub fn decimate(points: &[(f64, f64)], buckets: usize) -> Vec<(f64, f64)> {
    let (Some(first), Some(last)) = (points.first(), points.last()) else {
        return Vec::new();
    };
    let span = last.0 - first.0;
    if points.len() <= 2 * buckets + 2 || buckets == 0 || span <= 0.0 {
        return points.to_vec();
    }
    #[allow(clippy::cast_precision_loss, clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let bucket = |p: &(f64, f64)| (((p.0 - first.0) / span * buckets as f64) as usize).min(buckets - 1);
    let mut out = vec![*first];
    let mut rest = points;
    while let Some(head) = rest.first() {
        let b = bucket(head);
        let n = rest.iter().position(|p| bucket(p) != b).unwrap_or(rest.len());
        let (slice, tail) = rest.split_at(n);
        let lo = slice.iter().copied().min_by(|a, b| a.1.total_cmp(&b.1));
        let hi = slice.iter().copied().max_by(|a, b| a.1.total_cmp(&b.1));
        if let (Some(lo), Some(hi)) = (lo, hi) {
            let (a, b) = if lo.0 <= hi.0 { (lo, hi) } else { (hi, lo) };
            out.push(a);
            if b != a {
                out.push(b);
            }
        }
        rest = tail;
    }
    out.push(*last);
    out.dedup();
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_every_spike_and_bounds_the_size() {
        // 100 000 samples of a small sine with one spike of 50 at sample 61 234.
        let points: Vec<(f64, f64)> = (0..100_000)
            .map(|i| {
                let t = f64::from(i) * 0.1;
                (t, if i == 61_234 { 50.0 } else { (t * 0.01).sin() })
            })
            .collect();
        let thin = decimate(&points, 1000);
        assert!(thin.len() <= 2 * 1000 + 2, "{}", thin.len());
        assert!(thin.contains(&points[61_234]));
        assert!(thin.windows(2).all(|w| w[0].0 <= w[1].0), "time order");
        assert_eq!(thin.first(), points.first());
        assert_eq!(thin.last(), points.last());
        // The envelope survives: the sine's extremes are within one bucket's slope of ±1.
        let max = thin.iter().filter(|p| p.1 < 2.0).map(|p| p.1).fold(f64::MIN, f64::max);
        assert!((max - 1.0).abs() < 1e-3, "{max}");
    }

    #[test]
    fn markers_are_labelled_by_what_happened() {
        let marker = |kind, name: &str| Marker { time: 0.0, kind, name: name.into() }.label();
        assert_eq!(marker(MarkerKind::FaultRaised, "wheel_failure"), "wheel_failure");
        assert_eq!(marker(MarkerKind::FaultCleared, "star_tracker_invalid"), "star_tracker_invalid cleared");
        assert_eq!(marker(MarkerKind::Telecommand, "GoToMode(GyroCalibration)"), "GoToMode(GyroCalibration)");
        assert_eq!(marker(MarkerKind::Telecommand, "PointAt(Quaternion { q: [0.1, 0.2, 0.3, 0.9] })"), "PointAt");
    }

    #[test]
    fn short_series_are_kept_whole() {
        let points = [(0.0, 1.0), (1.0, 2.0), (2.0, 0.5)];
        assert_eq!(decimate(&points, 1000), points.to_vec());
    }

    #[test]
    fn mode_segments_join_at_transitions_and_end_at_the_log_end() {
        let data = RunData {
            modes: vec![(0.0, 3, "a".into()), (1.0, 3, "a".into()), (2.0, 5, "b".into()), (3.0, 3, "a".into())],
            end_time: 4.0,
            ..RunData::default()
        };
        assert_eq!(data.mode_segments(), vec![(0.0, 2.0, 3), (2.0, 3.0, 5), (3.0, 4.0, 3)]);
        assert_eq!(data.mode_names(), vec![(3, "a".to_owned()), (5, "b".to_owned())]);
    }
}
