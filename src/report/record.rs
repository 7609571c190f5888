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
    /// The flight software's target attitude, inertial to target, scalar last [-].
    pub target: [f64; 4],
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
    /// Largest absolute error per axis from the settle time after the last target change
    /// on \[rad\] (None before any settled sample).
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
    last_target: Option<[f64; 4]>,
    target_changed: f64,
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

/// Smallest rotation of the target between two flight-software cycles that counts as a
/// new target rather than one tracked \[rad\]: 1 deg, ten times what the fastest tracked
/// target of the shipped scenarios (a 0.8-5 deg/s slew reference, a 0.5 deg/s sun search,
/// the orbit frame at 0.06 deg/s) turns in a 0.1 s cycle, far below the jumps of a mode
/// that points elsewhere or a `point_at` command (tens of degrees).
pub const TARGET_JUMP: f64 = 1.0 * std::f64::consts::PI / 180.0;

/// The angle of the rotation between two attitude quaternions, `2 acos |q_a · q_b|`
/// (Sidi Eq. 7.2.14's error angle, for either sign of either quaternion) \[rad\].
fn rotation_between(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    let dot: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    2.0 * dot.abs().min(1.0).acos()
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
    /// An empty record; `settle` \[s\] after each target change (the first sample, a
    /// target turning by more than [`TARGET_JUMP`] in one cycle) is left out of the
    /// modes' error statistics, and the pointing peak counts from `pointing_after` \[s\].
    pub fn new(settle: f64, pointing_after: f64, thrusters: usize) -> Self {
        Self { settle, pointing_after, actuators: Flows::new(thrusters), ..Self::default() }
    }

    /// Adds one flight-software cycle.
    pub fn sample(&mut self, s: &Sample<'_>) {
        if self.mode != s.mode {
            self.mode = s.mode.to_owned();
        }
        if self.last_target.is_none_or(|last| rotation_between(&last, &s.target) > TARGET_JUMP) {
            self.target_changed = s.time;
        }
        self.last_target = Some(s.target);
        let dt = self.last_time.map_or(0.0, |t| s.time - t);
        self.last_time = Some(s.time);
        self.time = s.time;
        let settled = s.time - self.target_changed >= self.settle;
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
            target: h.last_output().telemetry.target.q,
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

    /// Inertial to target: a rotation by `deg` about Z.
    fn about_z(deg: f64) -> [f64; 4] {
        let half = deg.to_radians() / 2.0;
        [0.0, 0.0, half.sin(), half.cos()]
    }

    fn feed(r: &mut Record, time: f64, mode: &str, target: [f64; 4], err_deg: f64) {
        let e = err_deg.to_radians();
        r.sample(&Sample {
            time,
            mode,
            profile: aocs_fsw::modes::ModeProfile::default(),
            target,
            attitude_error: [e, -2.0 * e, 0.0],
            rate: 0.0,
            wheel_speed: &[1.0, -3.0],
            wheel_momentum: &[0.1, -0.3],
            spin_axis: [0.0, time.to_radians().sin(), time.to_radians().cos()],
        });
    }

    #[test]
    fn mode_time_and_peaks_settled_after_the_target_switch() {
        let mut r = Record::new(10.0, 0.0, 0);
        for i in 0..=100 {
            let t = f64::from(i);
            // `normal` points 90 deg away from `acquire`'s target, with a 3 deg transient.
            let (mode, target, err) = if i < 50 {
                ("acquire", about_z(0.0), 5.0)
            } else {
                ("normal", about_z(90.0), if i < 55 { 3.0 } else { 0.1 })
            };
            feed(&mut r, t, mode, target, err);
        }
        assert!((r.modes["acquire"].time - 49.0).abs() < 1e-12);
        assert!((r.modes["normal"].time - 51.0).abs() < 1e-12);
        // The 3 deg transient after the switch falls in the 10 s settling window.
        let peak = r.modes["normal"].peak_error.unwrap();
        assert!((peak[1].to_degrees() - 0.2).abs() < 1e-9);
        assert!((r.peak_pointing_error.unwrap()[1].to_degrees() - 10.0).abs() < 1e-9);
        assert_eq!(r.peak_wheel_speed, vec![1.0, 3.0]);
        // The axis turned 1 deg per sample about X.
        assert!((r.spin_axis_travel().to_degrees() - 100.0).abs() < 1e-9);
    }

    #[test]
    fn settling_restarts_on_a_new_target_in_the_mode_and_not_on_an_entry_that_keeps_it() {
        let mut r = Record::new(10.0, 0.0, 0);
        for i in 0..=100 {
            let t = f64::from(i);
            // `hold` enters at 20 s on the same target (a 2 deg error counts at once); a
            // new target 30 deg away at 60 s gives a 4 deg transient for 5 s, then 0.5 deg.
            let target = about_z(if i < 60 { 0.0 } else { 30.0 });
            let err = match i {
                0..20 => 0.1,
                20..22 => 2.0,
                60..65 => 4.0,
                _ => 0.5,
            };
            feed(&mut r, t, if i < 20 { "acquire" } else { "hold" }, target, err);
        }
        // Roll peak in `hold`: the 2 deg right after its entry, not the 4 deg after 60 s.
        assert!((r.modes["hold"].peak_error.unwrap()[0].to_degrees() - 2.0).abs() < 1e-9);
        // A target tracked at 0.5 deg per cycle (under TARGET_JUMP) never restarts it.
        let mut tracked = Record::new(10.0, 0.0, 0);
        for i in 0..=30 {
            let err = if i == 15 { 3.0 } else { 0.1 };
            feed(&mut tracked, f64::from(i), "hold", about_z(0.5 * f64::from(i)), err);
        }
        assert!((tracked.modes["hold"].peak_error.unwrap()[0].to_degrees() - 3.0).abs() < 1e-9);
    }
}
