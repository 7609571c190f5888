//! Drives a scenario through the runner's closed loop step by step, with the MCAP log
//! written to a temporary file, for tests that watch every FSW cycle.
#![allow(dead_code, clippy::unwrap_used)]

use std::fs::File;
use std::path::{Path, PathBuf};

use aocs::closed_loop::ClosedLoop;
use aocs::record::Record;
use aocs::run::{Outputs, Simulation};
use aocs::scenario::edge::{CommandKind, FaultEntry, FaultKind, SensorKind, TimelineEntry};
use aocs::scenario::{self, Scenario, si::Overrides};
use aocs::telemetry::sink::LogFile;
use aocs::telemetry::{McapLog, RunInfo};

/// A shipped scenario, `configs/<name>.toml`.
pub fn shipped(name: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs").join(format!("{name}.toml"));
    scenario::load(&path).unwrap()
}

/// Runs `s` for `duration` s; `each(sim, t)` sees the loop after every dynamics step at
/// time `t` [s], and `cycle` is whether an FSW cycle ran at `t`. Returns the loop.
pub fn run(s: &Scenario, duration: f64, tag: &str, mut each: impl FnMut(&ClosedLoop, f64, bool)) -> ClosedLoop {
    let overrides = Overrides { duration: Some(duration), ..Overrides::default() };
    let rates = s.rates(&overrides);
    let mut sim = ClosedLoop::try_new(s, &overrides).unwrap();
    let dir: PathBuf = std::env::temp_dir().join(format!("aocs-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let info = RunInfo { scenario_name: tag, scenario_file: tag, scenario_text: &s.text, seed: 0, ci: false };
    let mut log = McapLog::create(LogFile::new(File::create(dir.join("run.mcap")).unwrap(), None), &info).unwrap();
    let mut record = Record::new(0.0, 0.0, 0);
    for step in 0..rates.steps {
        let t = step as f64 * rates.dt;
        sim.step(step, &rates, &mut Outputs { log: &mut log, record: &mut record, log_step: false }).unwrap();
        each(&sim, t, step.is_multiple_of(rates.fsw_divider));
    }
    std::fs::remove_dir_all(&dir).ok();
    sim
}

/// A `[[faults]]` entry of `kind` from `time_s` [s], with no unit, sensor, bias or
/// duration (set those on the result).
pub fn fault(time_s: f64, kind: FaultKind) -> FaultEntry {
    FaultEntry { time_s, kind, index: None, sensor: None, bias: None, duration_s: None }
}

/// Sensor dropouts of every sensor in `sensors` from `time_s` [s] for `duration_s` [s]
/// (`None`: to the end).
pub fn dropouts(sensors: &[SensorKind], time_s: f64, duration_s: Option<f64>) -> Vec<FaultEntry> {
    sensors
        .iter()
        .map(|s| FaultEntry { sensor: Some(*s), duration_s, ..fault(time_s, FaultKind::SensorDropout) })
        .collect()
}

/// A `[[timeline]]` entry sending `command` at `time_s` [s], with no arguments (set
/// those on the result).
pub fn command(time_s: f64, command: CommandKind) -> TimelineEntry {
    TimelineEntry {
        time_s,
        command,
        mode: None,
        target_euler_deg: None,
        wheel: None,
        healthy: None,
        delta_v_m_s: None,
        max_duration_s: None,
        branch: None,
    }
}
