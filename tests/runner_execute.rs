//! The run orchestration against a simple simulation: exit codes, interrupt, I/O errors,
//! the --force rule and determinism. (The closed loop has its own tests.)

mod runner_support;

use std::path::{Path, PathBuf};

use aocs::interrupt::Interrupt;
use aocs::record::Sample;
use aocs::run::{self, Exit, Outputs, RunError, RunOptions, Simulation};
use aocs::scenario::si::Rates;
use aocs::scenario::{self, Scenario};
use aocs::telemetry::messages::{FrameTransform, Mode, TruthAttitude};
use aocs::telemetry::writer::log_time_ns;
use runner_support::read_mcap;

const SCENARIO: &str = r#"
schema_version = 1
name = "coast"
[sim]
duration_s = 100.0
dt_s = 0.1
fsw_rate_hz = 2.0
log_rate_hz = 1.0
[spacecraft]
mass_kg = 100.0
inertia_kg_m2 = [[10.0, 0.0, 0.0], [0.0, 12.0, 0.0], [0.0, 0.0, 8.0]]
[[spacecraft.wheels]]
axis = [1.0, 0.0, 0.0]
inertia_kg_m2 = 0.01
max_torque_nm = 0.05
max_speed_rpm = 6000.0
[[spacecraft.wheels]]
axis = [0.0, 1.0, 0.0]
inertia_kg_m2 = 0.01
max_torque_nm = 0.05
max_speed_rpm = 6000.0
[[spacecraft.wheels]]
axis = [0.0, 0.0, 1.0]
inertia_kg_m2 = 0.01
max_torque_nm = 0.05
max_speed_rpm = 6000.0
[spacecraft.sensors.gyro]
[spacecraft.sensors.star_tracker]
[pass]
final_mode = "fine_pointing"
max_pointing_error_deg = 1.0
pointing_after_s = 10.0
"#;

/// A body spinning about Z at a constant rate; the "error" is a fixed 0.5 deg.
struct Coast {
    rate: f64,
    error_deg: f64,
}

impl Simulation for Coast {
    fn step(&mut self, step: u64, rates: &Rates, out: &mut Outputs<'_>) -> Result<(), RunError> {
        let t = step as f64 * rates.dt;
        let half = 0.5 * self.rate * t;
        let q = [0.0, 0.0, half.sin(), half.cos()];
        if step.is_multiple_of(rates.fsw_divider) {
            let e = self.error_deg.to_radians();
            out.record.sample(&Sample {
                time: t,
                mode: "fine_pointing",
                attitude_error: [e, 0.0, 0.0],
                rate: self.rate,
                wheel_speed: &[],
                wheel_momentum: &[],
                spin_axis: [0.0, 0.0, 1.0],
            });
        }
        if out.log_step {
            out.log.log(t, &TruthAttitude { q, rate_rad_s: [0.0, 0.0, self.rate], euler_deg: [0.0; 3] })?;
            out.log.log(t, &FrameTransform::body_in_inertial(log_time_ns(t), q))?;
            out.log.log(t, &Mode { mode: "fine_pointing".into(), mode_id: 15 })?;
        }
        if !t.is_finite() {
            return Err(RunError::Simulation("time".into()));
        }
        Ok(())
    }
    fn mode(&self) -> &str {
        "fine_pointing"
    }
}

fn scenario() -> Scenario {
    scenario::parse("coast.toml", SCENARIO).unwrap()
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("aocs-exec-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn execute(dir: &Path, options: &RunOptions, error_deg: f64) -> Exit {
    run::prepare_dir(dir, std::path::Path::new("coast.toml"), options.force).unwrap();
    run::execute(&scenario(), options, dir, &mut Coast { rate: 0.01, error_deg }, &Interrupt::default())
}

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(dir.join(run::SUMMARY_FILE)).unwrap()).unwrap()
}

#[test]
fn completed_run_passes_and_logs_at_the_log_rate() {
    let dir = tmp("pass");
    let options = RunOptions { quiet: true, ..RunOptions::default() };
    assert_eq!(execute(&dir, &options, 0.5), Exit::Pass);
    let s = summary(&dir);
    assert_eq!(s["complete"], true);
    assert_eq!(s["exit_reason"], "completed");
    assert_eq!(s["pass.max_pointing_error_deg.verdict"], "pass");
    let c = read_mcap(&std::fs::read(dir.join(run::MCAP_FILE)).unwrap());
    // 100 s at 1 Hz: samples at t = 0, 1, ..., 99.
    assert_eq!(c.messages["/truth/attitude"].len(), 100);
    assert_eq!(c.messages["/tf"].len(), 100);
    assert_eq!(c.messages["/tf"][99].0, 99_000_000_000);
}

#[test]
fn failed_criterion_exits_1() {
    let dir = tmp("fail");
    let options = RunOptions { quiet: true, ..RunOptions::default() };
    assert_eq!(execute(&dir, &options, 2.0), Exit::Fail);
    assert_eq!(summary(&dir)["pass.max_pointing_error_deg.verdict"], "fail");
}

#[test]
fn interrupted_run_exits_130_with_a_readable_log_and_incomplete_summary() {
    let dir = tmp("interrupt");
    let options = RunOptions { quiet: true, interrupt_after_steps: Some(555), ..RunOptions::default() };
    assert_eq!(execute(&dir, &options, 0.5), Exit::Interrupted);
    let s = summary(&dir);
    assert_eq!(s["complete"], false);
    assert_eq!(s["exit_reason"], "interrupted");
    assert_eq!(s["passed"], false);
    let c = read_mcap(&std::fs::read(dir.join(run::MCAP_FILE)).unwrap());
    // Steps 0..554 ran: log steps 0, 10, ..., 550.
    assert_eq!(c.messages["/truth/attitude"].len(), 56);
}

#[test]
fn interrupt_flag_stops_the_run() {
    let dir = tmp("flag");
    run::prepare_dir(&dir, std::path::Path::new("coast.toml"), false).unwrap();
    let flag = Interrupt::default();
    flag.raise();
    let options = RunOptions { quiet: true, ..RunOptions::default() };
    assert_eq!(
        run::execute(&scenario(), &options, &dir, &mut Coast { rate: 0.0, error_deg: 0.0 }, &flag),
        Exit::Interrupted
    );
    assert_eq!(summary(&dir)["complete"], false);
}

#[test]
fn summary_write_error_exits_3_and_leaves_a_readable_log() {
    let dir = tmp("summary-io");
    let options = RunOptions { quiet: true, fail_summary_write: true, ..RunOptions::default() };
    assert_eq!(execute(&dir, &options, 0.5), Exit::Runtime);
    let c = read_mcap(&std::fs::read(dir.join(run::MCAP_FILE)).unwrap());
    assert_eq!(c.messages["/fsw/mode"].len(), 100);
}

#[test]
fn existing_output_directory_needs_force() {
    let dir = tmp("force");
    let options = RunOptions { quiet: true, ..RunOptions::default() };
    assert_eq!(execute(&dir, &options, 0.5), Exit::Pass);
    let err = run::prepare_dir(&dir, std::path::Path::new("coast.toml"), false).unwrap_err();
    assert_eq!(err.0, Exit::BadInput);
    assert!(err.1.contains("use --force"), "{}", err.1);
    assert!(run::prepare_dir(&dir, std::path::Path::new("coast.toml"), true).is_ok());
}

#[test]
fn same_scenario_and_seed_give_identical_files() {
    let (a, b) = (tmp("det-a"), tmp("det-b"));
    let options = RunOptions { quiet: true, ..RunOptions::default() };
    execute(&a, &options, 0.5);
    execute(&b, &options, 0.5);
    assert_eq!(std::fs::read(a.join("summary.json")).unwrap(), std::fs::read(b.join("summary.json")).unwrap());
    assert_eq!(std::fs::read(a.join("run.mcap")).unwrap(), std::fs::read(b.join("run.mcap")).unwrap());
}
