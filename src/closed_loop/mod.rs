//! The closed loop between the plant and the flight software.
//!
//! Each dynamics step `k` (from `k·dt` to `(k+1)·dt`):
//! 1. on an FSW step (every `fsw_divider` dynamics steps) the plant's sensors are read,
//!    converted by the [`bus::Bus`] into a `SensorFrame`, corrupted by any active
//!    sensor fault, and given to `Fsw::step` with the telecommands due; its events go
//!    to the record and the `/fsw/events` channel;
//! 2. the commands of the current FSW cycle become the plant's inputs for this step
//!    (thrusters fire from the start of the cycle), corrupted by any active actuator
//!    fault, and the plant advances by `dt`;
//! 3. on a log step, every channel is written.

pub mod bus;
pub mod events;
pub mod faults;
pub mod plant_setup;
pub mod telemetry;

use aocs_fsw::attitude::Quaternion;
use aocs_fsw::fsw::{Fsw, SensorFrame, StepOutput, Telecommand};
use aocs_plant::dynamics::to_scalar_last;
use aocs_plant::{ActuatorInputs, Plant};

use crate::record::Sample;
use crate::run::{Outputs, RunError, Simulation};
use crate::scenario::Scenario;
use crate::scenario::fsw_config::fsw_config;
use crate::scenario::si::{Overrides, Rates, TimedCommand, TimedFault};
use bus::Bus;

/// The plant and the flight software, stepped together at fixed rates.
pub struct ClosedLoop {
    plant: Plant,
    fsw: Fsw,
    bus: Bus,
    timeline: Vec<TimedCommand>,
    next_command: usize,
    faults: Vec<TimedFault>,
    faults_started: Vec<bool>,
    /// Output of the FSW cycle in progress.
    last: StepOutput,
    /// The frame that cycle read.
    frame: SensorFrame,
    inputs: ActuatorInputs,
    /// Spin inertia of each wheel [kg·m²].
    wheel_inertia: Vec<f64>,
    /// Force [N] and specific impulse [s] of each thruster.
    thrusters: Vec<(f64, f64)>,
    /// Thrust [N] and specific impulse [s] of the apogee engine, if fitted.
    engine: Option<(f64, f64)>,
    /// Time the current FSW cycle began [s].
    cycle_start: f64,
}

impl std::fmt::Debug for ClosedLoop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ClosedLoop").field("time", &self.plant.time()).field("mode", &self.fsw.mode()).finish()
    }
}

impl ClosedLoop {
    /// Builds the plant and the flight software of `scenario`.
    ///
    /// # Errors
    /// A configuration the plant or the flight software rejects.
    pub fn try_new(scenario: &Scenario, overrides: &Overrides) -> Result<Self, String> {
        // The plant and the bus are the spacecraft as built (fixed dispersions applied);
        // the flight software is configured from the nominal scenario.
        let truth = crate::monte_carlo::truth(scenario);
        let config = plant_setup::plant_config(&truth, scenario.seed(overrides))?;
        let residual = plant_setup::residual_rod(&truth).map(|r| r.max_dipole);
        let branches = scenario.edge.spacecraft.thrusters.iter().map(|t| t.branch.into()).collect();
        let bus = Bus::new(&config, scenario.edge.spacecraft.torquers.len(), residual).with_thruster_branches(branches);
        let wheel_inertia = config.body.wheels.iter().map(|w| w.spin_inertia).collect();
        let thrusters = config.thrusters.iter().map(|t| (t.force, t.isp)).collect();
        let inputs = ActuatorInputs::zeros(config.body.wheels.len(), config.thrusters.len(), config.torquers.len());
        let plant = Plant::try_new(config).map_err(|e| format!("the plant rejects the scenario: {e}"))?;
        let fsw_cfg = fsw_config(&scenario.edge).map_err(|(path, message)| format!("{path} {message}"))?;
        let fsw = Fsw::try_new(fsw_cfg).map_err(|e| {
            format!("the flight software rejects the scenario: {} {}", e.parameter, e.problem.describe())
        })?;
        let faults = scenario.faults();
        Ok(Self {
            plant,
            fsw,
            bus,
            timeline: scenario.timeline(),
            next_command: 0,
            faults_started: vec![false; faults.len()],
            faults,
            last: StepOutput::default(),
            frame: SensorFrame::default(),
            inputs,
            wheel_inertia,
            thrusters,
            engine: scenario.edge.spacecraft.engine.as_ref().map(|e| (e.thrust_n, e.isp_s)),
            cycle_start: 0.0,
        })
    }

    /// The plant (truth).
    pub fn plant(&self) -> &Plant {
        &self.plant
    }

    /// The flight software.
    pub fn fsw(&self) -> &Fsw {
        &self.fsw
    }

    /// The output of the FSW cycle in progress.
    pub fn last_output(&self) -> &StepOutput {
        &self.last
    }

    /// The sensor frame the FSW cycle in progress read (faults applied).
    pub fn frame(&self) -> &SensorFrame {
        &self.frame
    }

    /// The plant's inputs of the last dynamics step, as delivered (faults and latch
    /// valves applied).
    pub fn plant_inputs(&self) -> &ActuatorInputs {
        &self.inputs
    }

    /// The telecommands due at `t` [s], in time order.
    fn due_commands(&mut self, t: f64) -> Vec<(f64, Telecommand)> {
        let due: Vec<(f64, Telecommand)> = self
            .timeline
            .iter()
            .skip(self.next_command)
            .take_while(|c| c.time <= t + 1e-9)
            .map(|c| (c.time, c.command))
            .collect();
        self.next_command += due.len();
        due
    }

    /// One FSW cycle at time `t` [s].
    fn fsw_cycle(&mut self, t: f64, out: &mut Outputs<'_>) -> Result<(), RunError> {
        let outputs = self.plant.sense();
        let truth = self.plant.sensor_truth();
        let mut frame = self.bus.frame(t, &outputs, &truth, self.plant.orbit().velocity);
        faults::corrupt_frame(&self.faults, t, &mut frame);
        let due = self.due_commands(t);
        let commands: Vec<Telecommand> = due.iter().map(|(_, c)| *c).collect();
        self.last = self.fsw.step(&frame, &commands);
        self.frame = frame;
        self.cycle_start = t;
        events::telecommands(t, &due, out)?;
        events::fsw_events(&self.last, out)?;
        events::fault_onsets(t, &self.faults, &mut self.faults_started, out)?;
        self.record_sample(t, out);
        Ok(())
    }

    fn record_sample(&self, t: f64, out: &mut Outputs<'_>) {
        let speeds = self.plant.wheel_speeds();
        let momenta: Vec<f64> = speeds.iter().zip(&self.wheel_inertia).map(|(w, j)| w * j).collect();
        let error = self.truth_error();
        out.record.sample(&Sample {
            time: t,
            mode: self.fsw.mode().name(),
            attitude_error: [error.x, error.y, error.z],
            rate: self.plant.body_rate().norm(),
            wheel_speed: speeds,
            wheel_momentum: &momenta,
            spin_axis: self.spin_axis(),
        });
    }

    /// True body +Z in inertial axes [-].
    fn spin_axis(&self) -> [f64; 3] {
        let q_true = Quaternion { q: to_scalar_last(&self.plant.attitude()) };
        let z = q_true.conjugate().ref_to_body(&nalgebra::Vector3::z());
        [z.x, z.y, z.z]
    }

    /// The true pointing error against the FSW's target, `2 q_vec` of the error
    /// quaternion per body axis [rad].
    pub fn truth_error(&self) -> nalgebra::Vector3<f64> {
        let q_true = Quaternion { q: to_scalar_last(&self.plant.attitude()) };
        q_true.error_to(&self.last.telemetry.target).vector() * 2.0
    }
}

impl Simulation for ClosedLoop {
    fn step(&mut self, step: u64, rates: &Rates, out: &mut Outputs<'_>) -> Result<(), RunError> {
        #[allow(clippy::cast_precision_loss)]
        let t = step as f64 * rates.dt;
        if step.is_multiple_of(rates.fsw_divider) {
            self.fsw_cycle(t, out)?;
        }
        self.bus.inputs(&self.last.commands, t - self.cycle_start, rates.dt, &mut self.inputs);
        faults::corrupt_inputs(&self.faults, t, rates.dt, &mut self.inputs);
        self.bus.latch_valves(&self.last.commands, &mut self.inputs);
        for (i, (on, (force, isp))) in self.inputs.thruster_on_times.iter().zip(&self.thrusters).enumerate() {
            out.record.thruster_firing(i, *on, *force, *isp);
        }
        if let (Some((thrust, isp)), true) = (self.engine, self.inputs.engine_on) {
            out.record.engine_firing(rates.dt, thrust, isp);
        }
        if out.log_step {
            telemetry::log_all(self, t, out)?;
        }
        self.plant.step(rates.dt, &self.inputs);
        let rate = self.plant.body_rate();
        if !rate.iter().all(|x| x.is_finite()) {
            return Err(RunError::Simulation(format!("the plant state is not finite at t = {t} s")));
        }
        Ok(())
    }

    fn mode(&self) -> &str {
        self.fsw.mode().name()
    }
}
