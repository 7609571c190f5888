//! The run orchestration on a small spacecraft at rest: exit codes, interrupt, I/O
//! errors, the --force rule and determinism. (The closed loop has its own tests.)

mod runner_support;
use runner_support::{small_spacecraft, three_wheels};

use std::path::{Path, PathBuf};

use aocs::interrupt::Interrupt;
use aocs::resolve::{Overrides, Resolved, resolve};
use aocs::run::{self, Exit, RunOptions};
use aocs::scenario;
use runner_support::read_mcap;

const SCENARIO: &str = concat!(
    r#"
schema_version = 1
name = "coast"
[sim]
duration_s = 100.0
dt_s = 0.1
fsw_rate_hz = 2.0
log_rate_hz = 1.0
"#,
    small_spacecraft!(),
    three_wheels!(),
    r#"[spacecraft.sensors.gyro]
[spacecraft.sensors.star_tracker]
[pass]
max_final_rate_deg_s = LIMIT
"#
);

/// The spacecraft starts at rest and stays there: a final-rate limit of 1 deg/s holds,
/// one of 1e-12 deg/s cannot (gyro noise keeps the rate loop working).
fn scenario(limit_deg_s: f64) -> Resolved {
    let text = SCENARIO.replace("LIMIT", &format!("{limit_deg_s:?}"));
    resolve(&scenario::parse("coast.toml", &text).unwrap(), &Overrides::default()).unwrap()
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("aocs-exec-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn execute(dir: &Path, options: &RunOptions, limit_deg_s: f64) -> Exit {
    run::prepare_dir(dir, Some(std::path::Path::new("coast.toml")), options.force).unwrap();
    run::execute(scenario(limit_deg_s), options, dir, &Interrupt::default())
}

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(dir.join(aocs::output::SUMMARY_FILE)).unwrap()).unwrap()
}

#[test]
fn completed_run_passes_and_logs_at_the_log_rate() {
    let dir = tmp("pass");
    let options = RunOptions { quiet: true, ..RunOptions::default() };
    assert_eq!(execute(&dir, &options, 1.0), Exit::Pass);
    let s = summary(&dir);
    assert_eq!(s["complete"], true);
    assert_eq!(s["exit_reason"], "completed");
    assert_eq!(s["pass.max_final_rate_deg_s.verdict"], "pass");
    let c = read_mcap(&std::fs::read(dir.join(aocs::output::MCAP_FILE)).unwrap());
    // 100 s at 1 Hz: samples at t = 0, 1, ..., 99 and the final state at t = 100.
    assert_eq!(c.messages["/truth/attitude"].len(), 101);
    assert_eq!(c.messages["/tf"].len(), 101);
    assert_eq!(c.messages["/tf"][99].0, 99_000_000_000);
    assert_eq!(c.messages["/tf"][100].0, 100_000_000_000);
}

#[test]
fn failed_criterion_exits_1() {
    let dir = tmp("fail");
    let options = RunOptions { quiet: true, ..RunOptions::default() };
    assert_eq!(execute(&dir, &options, 1e-12), Exit::Fail);
    assert_eq!(summary(&dir)["pass.max_final_rate_deg_s.verdict"], "fail");
}

#[test]
fn interrupted_run_exits_130_with_a_readable_log_and_incomplete_summary() {
    let dir = tmp("interrupt");
    let options = RunOptions { quiet: true, interrupt_after_steps: Some(555), ..RunOptions::default() };
    assert_eq!(execute(&dir, &options, 1.0), Exit::Interrupted(aocs::interrupt::Signal::Interrupt));
    let s = summary(&dir);
    assert_eq!(s["complete"], false);
    assert_eq!(s["exit_reason"], "interrupted");
    assert_eq!(s["passed"], false);
    let c = read_mcap(&std::fs::read(dir.join(aocs::output::MCAP_FILE)).unwrap());
    // Steps 0..554 ran: log steps 0, 10, ..., 550, and the state where it stopped.
    assert_eq!(c.messages["/truth/attitude"].len(), 57);
    assert_eq!(c.messages["/truth/attitude"][56].0, 55_500_000_000);
}

#[test]
fn interrupt_flag_stops_the_run() {
    let dir = tmp("flag");
    run::prepare_dir(&dir, Some(std::path::Path::new("coast.toml")), false).unwrap();
    let flag = Interrupt::default();
    flag.raise();
    let options = RunOptions { quiet: true, ..RunOptions::default() };
    assert_eq!(
        run::execute(scenario(1.0), &options, &dir, &flag),
        Exit::Interrupted(aocs::interrupt::Signal::Interrupt)
    );
    assert_eq!(summary(&dir)["complete"], false);
}

#[test]
fn summary_write_error_exits_3_and_leaves_a_readable_log() {
    let dir = tmp("summary-io");
    let options = RunOptions { quiet: true, fail_summary_write: true, ..RunOptions::default() };
    assert_eq!(execute(&dir, &options, 1.0), Exit::Runtime);
    let c = read_mcap(&std::fs::read(dir.join(aocs::output::MCAP_FILE)).unwrap());
    assert_eq!(c.messages["/fsw/mode"].len(), 101);
}

#[test]
fn existing_output_directory_needs_force() {
    let dir = tmp("force");
    let options = RunOptions { quiet: true, ..RunOptions::default() };
    assert_eq!(execute(&dir, &options, 1.0), Exit::Pass);
    let err = run::prepare_dir(&dir, Some(std::path::Path::new("coast.toml")), false).unwrap_err();
    assert_eq!(err.0, Exit::BadInput);
    assert!(err.1.contains("use --force"), "{}", err.1);
    assert!(run::prepare_dir(&dir, Some(std::path::Path::new("coast.toml")), true).is_ok());
}

#[test]
fn same_scenario_and_seed_give_identical_files() {
    let (a, b) = (tmp("det-a"), tmp("det-b"));
    let options = RunOptions { quiet: true, ..RunOptions::default() };
    execute(&a, &options, 1.0);
    execute(&b, &options, 1.0);
    assert_eq!(std::fs::read(a.join("summary.json")).unwrap(), std::fs::read(b.join("summary.json")).unwrap());
    assert_eq!(std::fs::read(a.join("run.mcap")).unwrap(), std::fs::read(b.join("run.mcap")).unwrap());
}
