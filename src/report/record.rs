//! Statistics of a run, gathered sample by sample for the summary.
//!
//! The runner feeds a [`Sample`] at every flight-software cycle, and reports mode
//! transitions, faults and thruster firings as they happen; [`Record`] keeps only what
//! the summary needs (peaks, finals, totals), so memory does not grow with the run.

use std::collections::BTreeMap;

use aocs_fsw::events::EventKind;
use aocs_fsw::modes::ModeProfile;

use crate::closed_loop::events::{FSW_DETECTED, cause};
use crate::closed_loop::flows::Flows;
use crate::closed_loop::{Harness, RunEvent, What};

/// The state of the spacecraft at one flight-software cycle, SI.
#[derive(Debug, Clone, Copy)]
pub struct Sample<'a> {
    /// Simulation time \[s\].
    pub time: f64,
    /// Flight-software mode name.
    pub mode: &'a str,
    /// The methods the mode flew.
    pub profile: ModeProfile,
    /// Attitude error roll, pitch, yaw \[rad\].
    pub attitude_error: [f64; 3],
    /// Body rate magnitude [rad/s].
    pub rate: f64,
    /// Wheel speeds [rad/s].
    pub wheel_speed: &'a [f64],
    /// Wheel angular momenta [N·m·s].
    pub wheel_momentum: &'a [f64],
    /// True body +Z axis in inertial axes (the spin axis of a spinner) [-].
    pub spin_axis: [f64; 3],
}

/// A mode transition.
#[derive(Debug, Clone, PartialEq)]
pub struct Transition {
    /// When \[s\].
    pub time: f64,
    /// Mode left.
    pub from: String,
    /// Mode entered.
    pub to: String,
    /// Why.
    pub reason: String,
}

/// A fault raised by the flight software or injected into the plant.
#[derive(Debug, Clone, PartialEq)]
pub struct FaultRecord {
    /// When \[s\].
    pub time: f64,
    /// Which fault.
    pub name: String,
    /// `detected` (raised by the flight software) or `injected` (from `[faults]`).
    pub origin: String,
    /// Why.
    pub reason: String,
}

/// Error statistics of one mode.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ModeStats {
    /// Time spent in the mode \[s\].
    pub time: f64,
    /// Largest absolute error per axis after settling \[rad\] (None before any sample).
    pub peak_error: Option<[f64; 3]>,
    /// Last error per axis in the mode \[rad\].
    pub final_error: Option<[f64; 3]>,
    /// The methods the mode flew (the last cycle's).
    pub profile: ModeProfile,
}

/// Everything the summary reports, gathered during the run.
#[derive(Debug, Clone, Default)]
pub struct Record {
    settle: f64,
    pointing_after: f64,
    last_time: Option<f64>,
    mode_entered: f64,
    /// Current (last sampled) mode.
    pub mode: String,
    /// Statistics per mode.
    pub modes: BTreeMap<String, ModeStats>,
    /// Mode transitions in order.
    pub transitions: Vec<Transition>,
    /// Faults in order.
    pub faults: Vec<FaultRecord>,
    /// Largest absolute error per axis from `pointing_after` on \[rad\].
    pub peak_pointing_error: Option<[f64; 3]>,
    /// Last attitude error \[rad\].
    pub final_error: [f64; 3],
    /// Last body rate magnitude [rad/s].
    pub final_rate: f64,
    /// Largest absolute speed per wheel [rad/s].
    pub peak_wheel_speed: Vec<f64>,
    /// Largest absolute axial momentum `J (Ω + g·ω)` per wheel [N·m·s].
    pub peak_wheel_momentum: Vec<f64>,
    /// What the actuators delivered over the run.
    pub actuators: Flows,
    /// Telecommands sent.
    pub telecommands: u64,
    /// Simulation time reached \[s\].
    pub time: f64,
    /// Body +Z in inertial axes at the first sample [-].
    pub initial_spin_axis: Option<[f64; 3]>,
    /// Body +Z in inertial axes at the last sample [-].
    pub final_spin_axis: [f64; 3],
}

fn peak(acc: Option<[f64; 3]>, e: [f64; 3]) -> [f64; 3] {
    let a = acc.unwrap_or([0.0; 3]);
    [a[0].max(e[0].abs()), a[1].max(e[1].abs()), a[2].max(e[2].abs())]
}

fn grow_max(acc: &mut Vec<f64>, values: &[f64]) {
    if acc.len() < values.len() {
        acc.resize(values.len(), 0.0);
    }
    for (a, v) in acc.iter_mut().zip(values) {
        *a = a.max(v.abs());
    }
}

impl Record {
    /// An empty record; `settle` \[s\] is left out of each mode's statistics after entry
    /// and the pointing peak counts from `pointing_after` \[s\].
    pub fn new(settle: f64, pointing_after: f64, thrusters: usize) -> Self {
        Self { settle, pointing_after, actuators: Flows::new(thrusters), ..Self::default() }
    }

    /// Adds one flight-software cycle.
    pub fn sample(&mut self, s: &Sample<'_>) {
        if self.mode != s.mode {
            self.mode = s.mode.to_owned();
            self.mode_entered = s.time;
        }
        let dt = self.last_time.map_or(0.0, |t| s.time - t);
        self.last_time = Some(s.time);
        self.time = s.time;
        let settled = s.time - self.mode_entered >= self.settle;
        let stats = self.modes.entry(s.mode.to_owned()).or_default();
        stats.time += dt;
        stats.profile = s.profile;
        if settled {
            stats.peak_error = Some(peak(stats.peak_error, s.attitude_error));
            stats.final_error = Some(s.attitude_error);
        }
        if s.time >= self.pointing_after {
            self.peak_pointing_error = Some(peak(self.peak_pointing_error, s.attitude_error));
        }
        self.final_error = s.attitude_error;
        self.final_rate = s.rate;
        self.initial_spin_axis.get_or_insert(s.spin_axis);
        self.final_spin_axis = s.spin_axis;
        grow_max(&mut self.peak_wheel_speed, s.wheel_speed);
        grow_max(&mut self.peak_wheel_momentum, s.wheel_momentum);
    }

    /// Records a mode transition.
    pub fn transition(&mut self, t: Transition) {
        self.transitions.push(t);
    }

    /// Records a fault.
    pub fn fault(&mut self, f: FaultRecord) {
        self.faults.push(f);
    }

    /// Angle between body +Z at the first and at the last sample \[rad\]: how far a
    /// spinner's spin axis moved (0 before any sample).
    pub fn spin_axis_travel(&self) -> f64 {
        let a = nalgebra::Vector3::from(self.initial_spin_axis.unwrap_or(self.final_spin_axis));
        let b = nalgebra::Vector3::from(self.final_spin_axis);
        a.cross(&b).norm().atan2(a.dot(&b))
    }

    /// The modes in the order they were entered, from the initial one.
    pub fn visited_modes(&self) -> Vec<&str> {
        let first = self.transitions.first().map_or(self.mode.as_str(), |t| t.from.as_str());
        std::iter::once(first).chain(self.transitions.iter().map(|t| t.to.as_str())).collect()
    }

    /// Keeps what the summary needs of `event`: transitions, faults, telecommands.
    pub fn event(&mut self, event: &RunEvent) {
        let time = event.time;
        match &event.what {
            What::Telecommand { .. } => self.telecommands += 1,
            What::Fsw(EventKind::ModeTransition { from, to, cause: c }) => self.transition(Transition {
                time,
                from: from.name().to_owned(),
                to: to.name().to_owned(),
                reason: cause(c),
            }),
            What::Fsw(EventKind::FaultRaised(f)) => self.fault(FaultRecord {
                time,
                name: f.name().to_owned(),
                origin: "fsw".to_owned(),
                reason: FSW_DETECTED.to_owned(),
            }),
            What::FaultInjected(_) => self.fault(FaultRecord {
                time,
                name: event.name(),
                origin: "injected".to_owned(),
                reason: event.reason(),
            }),
            What::Fsw(_) | What::EventsDropped(_) => {}
        }
    }

    /// Adds the FSW cycle that `h` has just run.
    pub fn cycle(&mut self, h: &Harness) {
        let speeds = h.plant().wheel_speeds();
        let momenta = h.plant().body().wheel_momenta();
        let error = h.truth_error();
        self.sample(&Sample {
            time: h.time(),
            mode: h.fsw().mode().name(),
            profile: h.last_output().telemetry.profile,
            attitude_error: [error.x, error.y, error.z],
            rate: h.plant().body_rate().norm(),
            wheel_speed: speeds,
            wheel_momentum: &momenta,
            spin_axis: h.spin_axis(),
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn feed(r: &mut Record, time: f64, mode: &str, err_deg: f64) {
        let e = err_deg.to_radians();
        r.sample(&Sample {
            time,
            mode,
            profile: aocs_fsw::modes::ModeProfile::default(),
            attitude_error: [e, -2.0 * e, 0.0],
            rate: 0.0,
            wheel_speed: &[1.0, -3.0],
            wheel_momentum: &[0.1, -0.3],
            spin_axis: [0.0, time.to_radians().sin(), time.to_radians().cos()],
        });
    }

    #[test]
    fn mode_time_and_settled_peaks() {
        let mut r = Record::new(10.0, 0.0, 0);
        for i in 0..=100 {
            let t = f64::from(i);
            let (mode, err) = if i < 50 { ("acquire", 5.0) } else { ("normal", if i < 55 { 3.0 } else { 0.1 }) };
            feed(&mut r, t, mode, err);
        }
        assert!((r.modes["acquire"].time - 49.0).abs() < 1e-12);
        assert!((r.modes["normal"].time - 51.0).abs() < 1e-12);
        // The 3 deg transient at entry falls in the 10 s settling window.
        let peak = r.modes["normal"].peak_error.unwrap();
        assert!((peak[1].to_degrees() - 0.2).abs() < 1e-9);
        assert!((r.peak_pointing_error.unwrap()[1].to_degrees() - 10.0).abs() < 1e-9);
        assert_eq!(r.peak_wheel_speed, vec![1.0, 3.0]);
        // The axis turned 1 deg per sample about X.
        assert!((r.spin_axis_travel().to_degrees() - 100.0).abs() < 1e-9);
    }
}
