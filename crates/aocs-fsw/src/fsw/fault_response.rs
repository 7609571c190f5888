//! The flight software's fault detectors (`modes::fdir`) wired to its estimator and
//! actuators: each cycle they run on the checked frame, raise their faults with a
//! [`Detection`] event, and apply the recovery: bias re-estimation and re-initialisation
//! of the estimator, wheel isolation with re-distribution over the remaining wheels
//! (Sidi §7.3.4), and the switch to the redundant thruster branch (§1.2.1).

use super::{Actuators, AttitudeDetermination, CheckedFrame, FswConfig, ThrusterBranch, ThrusterChain, UpdatesUsed};
use crate::Vector3;
use crate::capacity::MAX_WHEELS;
use crate::events::{Event, EventKind, EventList};
use crate::modes::fdir::{
    Detection, DropoutMonitor, GyroCheck, Reacquisition, ThrusterCheck, ThrusterSample, WheelCheck, WheelSample,
    in_eclipse,
};
use crate::modes::{Fault, FaultFlags};

/// State of every detector and the wheel commands of the last cycle.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FaultResponse {
    gyro: GyroCheck,
    dropout: DropoutMonitor,
    wheels: WheelCheck,
    reacquisition: Reacquisition,
    isolated: [bool; MAX_WHEELS],
    /// Which isolated wheels were found locked (not coasting).
    stuck: [bool; MAX_WHEELS],
    last_wheel_torque: [f64; MAX_WHEELS],
    thrusters: ThrusterCheck,
    /// Mean thruster torque of the last cycle [N·m], when it was flown on thrusters alone.
    last_thruster_torque: Option<Vector3>,
    /// A thruster branch failed its check (branch index).
    thruster_branch_failed: [bool; 2],
    /// The orbit predicts an eclipse.
    eclipse: bool,
}

/// What the recovery actions act on.
pub struct Recovery<'a> {
    /// The attitude estimator.
    pub estimator: &'a mut AttitudeDetermination,
    /// The actuator chain.
    pub actuators: &'a mut Actuators,
    /// The thruster chain, if thrusters are fitted.
    pub thrusters: Option<&'a mut ThrusterChain>,
    /// Wheel momentum in body axes from the measured speeds [N·m·s].
    pub wheel_momentum: Vector3,
}

impl FaultResponse {
    /// One cycle at on-board time `now` [s]: returns the faults the detectors hold;
    /// `previous` are last cycle's faults (a [`Detection`] event is raised on each
    /// rising edge).
    #[allow(clippy::too_many_arguments)]
    pub fn step(
        &mut self,
        config: &FswConfig,
        checked: &CheckedFrame,
        updates: UpdatesUsed,
        recovery: Recovery<'_>,
        now: f64,
        previous: FaultFlags,
        events: &mut EventList,
    ) -> FaultFlags {
        self.track_eclipse(checked, now, events);
        let mut faults = FaultFlags::default();
        let mut raise = |d: Detection, faults: &mut FaultFlags| {
            faults.set(d.fault, true);
            if !previous.contains(d.fault) {
                events.push(Event { time: now, kind: EventKind::FaultDetected(d) });
            }
        };
        let f = &checked.frame;
        let tracker = f.star_tracker.valid.then_some(f.star_tracker.value);
        if let Some(cfg) = config.fdir.gyro_check {
            let gyro = f.gyro.valid.then_some(f.gyro.value);
            let bias = recovery.estimator.filter().bias();
            if let (Some(error), Some(q)) = (self.gyro.step(&cfg, gyro, tracker, &bias, checked.dt, now), tracker) {
                recovery.estimator.reinitialise(q, error);
                raise(detection(Fault::GyroDisagreement, 0, error.norm(), cfg.threshold), &mut faults);
            }
        }
        if let (Some(after), Some(q)) = (config.fdir.reacquire_after, tracker)
            && let Some(t) = self.reacquisition.step(after, updates.star_tracker_gated, now)
        {
            recovery.estimator.reinitialise(q, Vector3::zeros());
            raise(detection(Fault::StarTrackerRejected, 0, t, after), &mut faults);
        }
        self.dropout.step(&config.fdir.dropout, &config.fitted_sensors, &checked.status(), self.eclipse, now, |d| {
            raise(detection(d.fault, 0, d.gap, d.allowed), &mut faults);
        });
        if let (Some(cfg), Some(w)) = (config.fdir.wheel_check, &config.wheels) {
            let speed =
                core::array::from_fn(|i| f.wheel_speed.get(i).filter(|r| r.valid && i < w.set.count).map(|r| r.value));
            let isolated = self.isolated;
            let skip = |i: usize| isolated.get(i).copied().unwrap_or(true);
            let sample = WheelSample { speed: &speed, commanded: &self.last_wheel_torque, inertia: &w.inertia };
            let found = self.wheels.step(&cfg, &sample, checked.dt, now, skip);
            if let Some(fail) = found {
                // A set that cannot lose this wheel keeps it; the fault stays raised.
                let _ = recovery.actuators.set_wheel_failed(fail.wheel, true);
                if let Some(slot) = self.isolated.get_mut(fail.wheel) {
                    *slot = true;
                }
                if let Some(slot) = self.stuck.get_mut(fail.wheel) {
                    *slot = fail.stuck;
                }
                let unit = u8::try_from(fail.wheel).unwrap_or(u8::MAX);
                let fault = if fail.stuck { Fault::WheelStuck } else { Fault::WheelFailure };
                events.push(Event {
                    time: now,
                    kind: EventKind::FaultDetected(detection(fault, unit, fail.residual, cfg.threshold)),
                });
            }
        }
        faults.set(Fault::WheelFailure, self.isolated.iter().any(|&x| x));
        faults.set(Fault::WheelStuck, self.isolated.iter().zip(self.stuck.iter()).any(|(&i, &s)| i && s));
        if let (Some(cfg), Some(chain)) = (config.fdir.thruster_check, recovery.thrusters) {
            let sample = ThrusterSample {
                rate: f.gyro.valid.then_some(f.gyro.value),
                commanded: self.last_thruster_torque,
                inertia: config.inertia,
                wheel_momentum: recovery.wheel_momentum,
            };
            if let Some(residual) = self.thrusters.step(&cfg, &sample, checked.dt, now) {
                let branch = chain.branch().index();
                if let Some(slot) = self.thruster_branch_failed.get_mut(usize::from(branch)) {
                    *slot = true;
                }
                chain.select(ThrusterBranch::Redundant);
                events.push(Event {
                    time: now,
                    kind: EventKind::FaultDetected(detection(Fault::ThrusterFailure, branch, residual, cfg.threshold)),
                });
            }
        }
        faults.set(Fault::ThrusterFailure, self.thruster_branch_failed.iter().any(|&x| x));
        faults
    }

    /// The wheel torques [N·m] and the mean thruster torque [N·m] commanded this cycle
    /// (`None` unless flown on the thrusters alone), checked against the measurements
    /// of the next.
    pub fn commanded(&mut self, wheel_torque: &[f64; MAX_WHEELS], thruster_torque: Option<Vector3>) {
        self.last_wheel_torque = *wheel_torque;
        self.last_thruster_torque = thruster_torque;
    }

    /// Follows the predicted eclipse, with an event at entry and exit.
    fn track_eclipse(&mut self, checked: &CheckedFrame, now: f64, events: &mut EventList) {
        let nav = checked.frame.navigation;
        let eclipse = nav.valid && in_eclipse(&nav.value.position, &nav.value.sun_direction);
        if eclipse != self.eclipse {
            let kind = if eclipse { EventKind::EclipseEntered } else { EventKind::EclipseExited };
            events.push(Event { time: now, kind });
            self.eclipse = eclipse;
        }
    }

    /// The ground declared thruster branch `branch` usable: it is no longer isolated.
    pub fn thruster_branch_declared(&mut self, branch: ThrusterBranch) {
        if let Some(slot) = self.thruster_branch_failed.get_mut(usize::from(branch.index())) {
            *slot = false;
        }
    }

    /// Whether the orbit predicted an eclipse at the last cycle (always `false` without
    /// valid navigation data).
    pub const fn in_eclipse(&self) -> bool {
        self.eclipse
    }

    /// The ground declared wheel `index` healthy (or failed): it is no longer isolated.
    pub fn wheel_declared(&mut self, index: usize) {
        for slot in [self.isolated.get_mut(index), self.stuck.get_mut(index)].into_iter().flatten() {
            *slot = false;
        }
    }
}

fn detection(fault: Fault, unit: u8, measured: f64, threshold: f64) -> Detection {
    Detection { fault, unit, measured, threshold }
}
