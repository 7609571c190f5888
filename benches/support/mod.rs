//! Shared set-ups of the benchmarks: the flight software brought into a mode by driving
//! it closed loop against the plant through the runner's bus, so that each benchmarked
//! `Fsw::step` starts from a state and a sensor frame the mission really produces.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used, clippy::panic)] // bench set-up may panic

pub mod geo;

use std::path::{Path, PathBuf};

use aocs::closed_loop::bus::Bus;
use aocs::closed_loop::plant_setup::{plant_config, residual_rod};
use aocs::fsw::fsw::{Fsw, FswConfig, SensorFrame, StepOutput};
use aocs::fsw::modes::ModeId;
use aocs::plant::{ActuatorInputs, Plant};
use aocs::scenario::{self, Scenario};

/// A shipped scenario, by file name in `configs/`.
pub fn config_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("configs").join(name)
}

/// Loads a shipped scenario.
pub fn load(name: &str) -> Scenario {
    scenario::load(&config_path(name)).unwrap()
}

/// A flight-software state and the frame of its next cycle.
#[derive(Clone)]
pub struct Captured {
    /// The flight software after the warm-up.
    pub fsw: Fsw,
    /// The sensor frame of the next cycle (as the bus made it).
    pub frame: SensorFrame,
    /// What that next cycle produced (to check which branches the benchmark covers).
    pub output: StepOutput,
}

/// Plant, bus and flight software stepped together at one 0.1 s rate (no faults, no
/// timeline, no logging: the runner's loop without its ground side).
pub struct Driver {
    /// The plant (truth).
    pub plant: Plant,
    bus: Bus,
    /// The flight software.
    pub fsw: Fsw,
    inputs: ActuatorInputs,
    dt: f64,
    /// Time [s].
    pub t: f64,
}

impl Driver {
    /// The plant of `scenario` with the flight software of `config`.
    pub fn new(scenario: &Scenario, config: FswConfig) -> Self {
        let plant_cfg = plant_config(scenario, scenario.edge.sim.seed).unwrap();
        let residual = residual_rod(scenario).map(|r| r.max_dipole);
        let bus = Bus::new(&plant_cfg, scenario.edge.spacecraft.torquers.len(), residual);
        let inputs =
            ActuatorInputs::zeros(plant_cfg.body.wheels.len(), plant_cfg.thrusters.len(), plant_cfg.torquers.len());
        let dt = config.period;
        assert!((scenario.edge.sim.dt_s - dt).abs() < 1e-12, "driver runs dynamics at the FSW period");
        Self { plant: Plant::try_new(plant_cfg).unwrap(), bus, fsw: Fsw::try_new(config).unwrap(), inputs, dt, t: 0.0 }
    }

    /// The frame the bus gives at the current time.
    pub fn frame(&mut self) -> SensorFrame {
        let outputs = self.plant.sense();
        let truth = self.plant.sensor_truth();
        self.bus.frame(self.t, &outputs, &truth, self.plant.orbit().velocity)
    }

    /// One cycle: sense, `Fsw::step`, actuate, propagate.
    pub fn cycle(&mut self) -> (SensorFrame, StepOutput) {
        let frame = self.frame();
        let out = self.fsw.step(&frame, &[]);
        self.bus.inputs(&out.commands, 0.0, self.dt, &mut self.inputs);
        self.plant.step(self.dt, &self.inputs);
        self.t += self.dt;
        (frame, out)
    }

    /// Runs until `mode` has been active for `hold` [s] (panics after `limit` [s]), then
    /// captures the state and the next frame.
    pub fn capture_in(&mut self, mode: ModeId, hold: f64, limit: f64) -> Captured {
        let mut since = None;
        while self.t < limit {
            let fsw = self.fsw.clone();
            let (frame, output) = self.cycle();
            if output.telemetry.mode == mode {
                let start = *since.get_or_insert(self.t);
                if self.t - start >= hold {
                    return Captured { fsw, frame, output };
                }
            } else {
                since = None;
            }
        }
        panic!("{mode:?} not held {hold} s within {limit} s (now {:?})", self.fsw.mode());
    }
}

/// `FswConfig::example_three_axis` with the pointing target of `configs/leo_rw_slew.toml`
/// (star tracker clear of the sun and the earth), the plant of that scenario, brought
/// from its 5 deg/s tumble to 200 s of fine pointing with the scenario's fault
/// detectors: quaternion law, four-wheel
/// distribution with null-space control, and magnetic unloading of the momentum the
/// detumble left in the wheels.
pub fn fine_pointing() -> Captured {
    let scenario = load("leo_rw_slew.toml");
    let mut config = FswConfig::example_three_axis();
    let from_scenario = aocs::scenario::fsw_config::fsw_config(&scenario.edge).unwrap();
    config.initial_target = from_scenario.initial_target;
    // The scenario's fault detectors: its wheel check sits above the plant tachometers'
    // quantisation (the example's 0.02 N·m isolates a healthy wheel against them).
    config.fdir = from_scenario.fdir;
    let c = Driver::new(&scenario, config).capture_in(ModeId::FinePointing, 200.0, 4000.0);
    let cmd = &c.output.commands;
    assert!(cmd.dipole.norm() > 0.0, "magnetic unloading must be active in the benchmarked cycle");
    assert!(cmd.wheel_torque.iter().take(4).all(|u| *u != 0.0), "all four wheels must be commanded");
    c
}
