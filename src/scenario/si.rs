//! The scenario in SI units: the only place degrees, rpm and arcseconds are converted.

use aocs_fsw::attitude::{EulerAngles, EulerSequence, Quaternion};
use aocs_fsw::fsw::{ParameterTable, Telecommand};
use aocs_fsw::modes::ModeId;

use super::Scenario;
use super::consistency::steps_per_period;
use super::edge::{CommandKind, FaultKind, Pass, SensorKind};

/// Gravity of the specific-impulse definition, the same for the plant's propellant
/// flow and the flight software's burn model [m/s²].
pub const STANDARD_GRAVITY_M_S2: f64 = 9.81;

/// Mean motion `n = √(μ/a³)` of an orbit of semi-major axis `a` [m] about the plant's
/// earth [rad/s].
pub fn mean_motion(a: f64) -> f64 {
    (aocs_plant::orbit::CentralBody::SIDI.mu / a.powi(3)).sqrt()
}

/// Degrees to radians.
pub fn deg(v: f64) -> f64 {
    v.to_radians()
}

/// Revolutions per minute to rad/s.
pub fn rpm(v: f64) -> f64 {
    v * core::f64::consts::TAU / 60.0
}

/// rad/s to revolutions per minute (for the summary's rpm keys).
pub fn to_rpm(v: f64) -> f64 {
    v * 60.0 / core::f64::consts::TAU
}

/// Arcseconds to radians.
pub fn arcsec(v: f64) -> f64 {
    (v / 3600.0).to_radians()
}

/// Fixed rates of a run, in dynamics steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rates {
    /// Dynamics step [s].
    pub dt: f64,
    /// Number of dynamics steps in the run.
    pub steps: u64,
    /// Dynamics steps per FSW cycle.
    pub fsw_divider: u64,
    /// Dynamics steps per log sample.
    pub log_divider: u64,
}

/// Run-time overrides from the command line.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Overrides {
    /// Run the `[ci]` variant.
    pub ci: bool,
    /// Duration override [s].
    pub duration: Option<f64>,
    /// Seed override.
    pub seed: Option<u64>,
}

/// A telecommand at a time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimedCommand {
    /// Send time [s].
    pub time: f64,
    /// The flight software's telecommand.
    pub command: Telecommand,
}

/// The quaternion (body from inertial) of roll, pitch, yaw [rad] in the 3-2-1 sequence.
pub fn quaternion_321(euler: [f64; 3]) -> Quaternion {
    let [roll, pitch, yaw] = euler;
    EulerAngles { roll, pitch, yaw }.dcm(EulerSequence::S321).to_quaternion()
}

/// A plant fault, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Fault {
    /// Wheel `index` gives no torque.
    WheelFailure(usize),
    /// Wheel `index` is stuck at its speed.
    WheelStuck(usize),
    /// A bias step on a sensor [rad/s for the gyro, rad otherwise].
    SensorBiasJump(SensorKind, [f64; 3]),
    /// The sensor gives no valid output.
    SensorDropout(SensorKind),
    /// Thruster `index` fires continuously.
    ThrusterStuckOn(usize),
    /// Thruster `index` does not fire.
    ThrusterStuckOff(usize),
}

/// A fault over a time window.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimedFault {
    /// Start [s].
    pub start: f64,
    /// End [s] (infinite for permanent faults).
    pub end: f64,
    /// The fault.
    pub fault: Fault,
}

/// Pass criteria, SI.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Criteria {
    /// Required final mode.
    pub final_mode: Option<String>,
    /// Modes to pass through in this order.
    pub mode_sequence: Option<Vec<String>>,
    /// Largest attitude error on any axis [rad] after `pointing_after` [s].
    pub max_pointing_error: Option<f64>,
    /// Start of the pointing window [s].
    pub pointing_after: f64,
    /// Time after each mode entry left out of that mode's statistics [s].
    pub settle: f64,
    /// Largest final body rate magnitude [rad/s].
    pub max_final_rate: Option<f64>,
    /// Largest wheel speed [rad/s].
    pub max_wheel_speed: Option<f64>,
    /// Largest total thruster on-time [s].
    pub max_thruster_on_time: Option<f64>,
    /// Smallest angle between body +Z at the start and at the end [rad].
    pub min_spin_axis_travel: Option<f64>,
    /// Largest angle between body +Z at the start and at the end [rad].
    pub max_spin_axis_travel: Option<f64>,
}

impl From<&Pass> for Criteria {
    fn from(p: &Pass) -> Self {
        Self {
            final_mode: p.final_mode.clone(),
            mode_sequence: p.mode_sequence.clone(),
            max_pointing_error: p.max_pointing_error_deg.map(deg),
            pointing_after: p.pointing_after_s,
            settle: p.settle_s,
            max_final_rate: p.max_final_rate_deg_s.map(deg),
            max_wheel_speed: p.max_wheel_speed_rpm.map(rpm),
            max_thruster_on_time: p.max_thruster_on_time_s,
            min_spin_axis_travel: p.min_spin_axis_travel_deg.map(deg),
            max_spin_axis_travel: p.max_spin_axis_travel_deg.map(deg),
        }
    }
}

impl Scenario {
    /// Simulated duration after overrides [s].
    pub fn duration(&self, o: &Overrides) -> f64 {
        match (o.duration, &self.edge.ci) {
            (Some(d), _) => d,
            (None, Some(ci)) if o.ci => ci.duration_s,
            _ => self.edge.sim.duration_s,
        }
    }

    /// The seed after overrides.
    pub fn seed(&self, o: &Overrides) -> u64 {
        o.seed.unwrap_or(self.edge.sim.seed)
    }

    /// Fixed rates of the run.
    pub fn rates(&self, o: &Overrides) -> Rates {
        let sim = &self.edge.sim;
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let steps = (self.duration(o) / sim.dt_s).round().max(0.0) as u64;
        Rates {
            dt: sim.dt_s,
            steps,
            fsw_divider: steps_per_period(sim.dt_s, sim.fsw_rate_hz).unwrap_or(1),
            log_divider: steps_per_period(sim.dt_s, sim.log_rate_hz).unwrap_or(1),
        }
    }

    /// The pass criteria that apply (`[ci.pass]` with `--ci`).
    pub fn criteria(&self, o: &Overrides) -> Criteria {
        match &self.edge.ci {
            Some(ci) if o.ci => Criteria::from(&ci.pass),
            _ => Criteria::from(&self.edge.pass),
        }
    }

    /// The timeline in time order, SI.
    pub fn timeline(&self) -> Vec<TimedCommand> {
        let mut out: Vec<TimedCommand> = self
            .edge
            .timeline
            .iter()
            .map(|e| TimedCommand {
                time: e.time_s,
                command: match e.command {
                    CommandKind::SetMode => {
                        Telecommand::GoToMode(e.mode.as_deref().and_then(ModeId::from_name).unwrap_or_default())
                    }
                    CommandKind::PointAt => {
                        Telecommand::PointAt(quaternion_321(e.target_euler_deg.unwrap_or_default().map(deg)))
                    }
                    CommandKind::SetWheelHealth => Telecommand::SetWheelHealth {
                        wheel: u8::try_from(e.wheel.unwrap_or(0)).unwrap_or(u8::MAX),
                        healthy: e.healthy.unwrap_or(true),
                    },
                    CommandKind::SelectThrusterBranch => {
                        Telecommand::SelectThrusterBranch(e.branch.unwrap_or_default().into())
                    }
                    CommandKind::LoadBurn => Telecommand::LoadParameters {
                        activate_at: e.time_s,
                        table: ParameterTable::ApogeeBurn {
                            delta_v: e.delta_v_m_s.unwrap_or_default(),
                            max_duration: e.max_duration_s.unwrap_or_default(),
                        },
                    },
                },
            })
            .collect();
        out.sort_by(|a, b| a.time.total_cmp(&b.time));
        out
    }

    /// The faults in time order, SI.
    pub fn faults(&self) -> Vec<TimedFault> {
        let mut out: Vec<TimedFault> = self
            .edge
            .faults
            .iter()
            .map(|f| {
                let index = f.index.unwrap_or(0);
                let sensor = f.sensor.unwrap_or(SensorKind::Gyro);
                let bias = f.bias.unwrap_or_default().map(deg);
                TimedFault {
                    start: f.time_s,
                    end: f.duration_s.map_or(f64::INFINITY, |d| f.time_s + d),
                    fault: match f.kind {
                        FaultKind::WheelFailure => Fault::WheelFailure(index),
                        FaultKind::WheelStuck => Fault::WheelStuck(index),
                        FaultKind::SensorBiasJump => Fault::SensorBiasJump(sensor, bias),
                        FaultKind::SensorDropout => Fault::SensorDropout(sensor),
                        FaultKind::ThrusterStuckOn => Fault::ThrusterStuckOn(index),
                        FaultKind::ThrusterStuckOff => Fault::ThrusterStuckOff(index),
                    },
                }
            })
            .collect();
        out.sort_by(|a, b| a.start.total_cmp(&b.start));
        out
    }
}
