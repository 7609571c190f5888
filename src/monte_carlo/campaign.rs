//! `aocs mc`: a Monte Carlo campaign over a scenario's dispersions and noise seeds, in
//! parallel, and `--replay K`, which redoes run K alone with its files.
//!
//! Run `k` is the scenario resolved for `run_seed(S, k)` ([`super::draw`]) and run
//! closed loop exactly as `aocs run` would run it, but with no MCAP file (the log goes
//! to the null device and only events reach it): its summary is the row. `--replay K`
//! writes the resolved scenario as `resolved.toml`, reads it back, and runs it through
//! the runner into `run.mcap` and `summary.json`, which therefore equal row K.

use std::fs::File;
use std::path::{Path, PathBuf};

use rayon::prelude::*;
use serde_json::{Value, json};

use super::draw::{resolve, run_seed};
use super::progress::CampaignProgress;
use super::table::{self, Row};
use crate::closed_loop::ClosedLoop;
use crate::interrupt::Interrupt;
use crate::record::Record;
use crate::run::{self, Exit, FileLog, Outputs, RunOptions, Simulation};
use crate::scenario::Scenario;
use crate::scenario::si::Overrides;
use crate::summary::{self, ExitReason, RunId};
use crate::telemetry::sink::LogFile;
use crate::telemetry::{McapLog, RunInfo};

/// The platform's null device: the campaign's runs write no file.
const NULL_DEVICE: &str = if cfg!(windows) { "NUL" } else { "/dev/null" };

/// The file name of the resolved scenario that `--replay` writes.
pub const RESOLVED_FILE: &str = "resolved.toml";

/// Options of `aocs mc`.
#[derive(Debug, Clone, Default)]
pub struct McOptions {
    /// Number of runs.
    pub runs: usize,
    /// Worker threads (default: one per core).
    pub jobs: Option<usize>,
    /// Campaign seed (default: the scenario's `[sim] seed`).
    pub seed: Option<u64>,
    /// Output directory (default `out/<name>-mc-<seed>/`, and `run-<K>/` in it for a replay).
    pub out_dir: Option<PathBuf>,
    /// Run the `[ci]` variant.
    pub ci: bool,
    /// Duration override [s].
    pub duration: Option<f64>,
    /// Redo this run alone, with its files.
    pub replay: Option<usize>,
    /// Overwrite an existing output directory.
    pub force: bool,
    /// No progress line or timing on stderr.
    pub quiet: bool,
}

impl McOptions {
    fn overrides(&self) -> Overrides {
        Overrides { ci: self.ci, duration: self.duration, seed: None }
    }

    /// The campaign seed for `scenario`.
    pub fn seed(&self, scenario: &Scenario) -> u64 {
        self.seed.unwrap_or(scenario.edge.sim.seed)
    }

    /// The output directory.
    pub fn dir(&self, scenario: &Scenario) -> PathBuf {
        let base = PathBuf::from("out").join(format!("{}-mc-{}", scenario.edge.name, self.seed(scenario)));
        match (&self.out_dir, self.replay) {
            (Some(d), _) => d.clone(),
            (None, Some(k)) => base.join(format!("run-{k}")),
            (None, None) => base,
        }
    }
}

/// Scenario of run `k` of the campaign seeded `seed` (not re-parsed: see [`replay`]).
pub fn run_scenario(s: &Scenario, seed: u64, k: usize) -> Scenario {
    let edge = resolve(&s.edge, run_seed(seed, k as u64));
    Scenario { file: format!("{}#run-{k}", s.file), text: String::new(), edge }
}

/// Runs `s` closed loop with no MCAP file and returns its summary.
pub fn simulate(s: &Scenario, o: &Overrides) -> Row {
    let (rates, criteria) = (s.rates(o), s.criteria(o));
    let mut record = Record::new(criteria.settle, criteria.pointing_after, s.edge.spacecraft.thrusters.len());
    let info =
        RunInfo { scenario_name: &s.edge.name, scenario_file: &s.file, scenario_text: "", seed: s.seed(o), ci: o.ci };
    let exit = match (ClosedLoop::try_new(s, o), null_log(&info)) {
        (Err(e), _) | (_, Err(e)) => ExitReason::Error(e),
        (Ok(mut sim), Ok(mut log)) => {
            let mut exit = ExitReason::Completed;
            for step in 0..rates.steps {
                let mut out = Outputs { log: &mut log, record: &mut record, log_step: false };
                if let Err(e) = sim.step(step, &rates, &mut out) {
                    exit = ExitReason::Error(e.to_string());
                    break;
                }
            }
            exit
        }
    };
    let id = RunId { scenario: &s.edge.name, seed: s.seed(o), ci: o.ci, duration: s.duration(o) };
    summary::build(&id, &record, &criteria, &exit)
}

fn null_log(info: &RunInfo<'_>) -> Result<FileLog, String> {
    let file = File::create(NULL_DEVICE).map_err(|e| format!("{NULL_DEVICE}: {e}"))?;
    McapLog::create(LogFile::new(file, None), info).map_err(|e| e.to_string())
}

/// Runs the campaign and writes `runs.csv`, `stats.csv` and `campaign.json` into `dir`.
/// Exit 0 when every run passed, 1 when some failed, 130 when interrupted.
pub fn campaign(s: &Scenario, options: &McOptions, dir: &Path, interrupt: &Interrupt) -> Exit {
    let seed = options.seed(s);
    let o = options.overrides();
    let pool = match rayon::ThreadPoolBuilder::new().num_threads(options.jobs.unwrap_or(0)).build() {
        Ok(p) => p,
        Err(e) => {
            eprintln!("aocs: cannot start the worker threads: {e}");
            return Exit::Runtime;
        }
    };
    let progress = CampaignProgress::new(options.runs, options.quiet);
    let rows: Vec<(usize, Row)> = pool.install(|| {
        (0..options.runs)
            .into_par_iter()
            .filter_map(|k| {
                if interrupt.raised() {
                    return None;
                }
                let row = simulate(&run_scenario(s, seed, k), &o);
                progress.run_done(summary::passed(&row));
                Some((k, row))
            })
            .collect()
    });
    progress.finish(options.quiet, pool.current_num_threads());
    if let Err(e) = write_outputs(s, options, dir, &rows) {
        eprintln!("aocs: {}: {e}", dir.display());
        return Exit::Runtime;
    }
    if rows.len() < options.runs {
        eprintln!("aocs: interrupted after {} of {} runs", rows.len(), options.runs);
        return Exit::Interrupted;
    }
    let plain: Vec<Row> = rows.into_iter().map(|(_, r)| r).collect();
    if table::pass_rates(&plain).0 < 1.0 { Exit::Fail } else { Exit::Pass }
}

fn write_outputs(s: &Scenario, options: &McOptions, dir: &Path, rows: &[(usize, Row)]) -> std::io::Result<()> {
    std::fs::write(dir.join("runs.csv"), table::runs_csv(rows))?;
    std::fs::write(dir.join("stats.csv"), table::stats_csv(rows))?;
    let plain: Vec<Row> = rows.iter().map(|(_, r)| r.clone()).collect();
    let (rate, per) = table::pass_rates(&plain);
    let criteria: serde_json::Map<String, Value> = per.iter().map(|(k, v)| (k.clone(), rate_json(*v))).collect();
    let report = json!({
        "scenario": s.edge.name,
        "scenario_file": s.file,
        "seed": options.seed(s),
        "ci": options.ci,
        "planned_duration_s": s.duration(&options.overrides()),
        "runs_planned": options.runs,
        "runs_done": rows.len(),
        "pass_rate": rate_json(rate),
        "criteria_pass_rate": criteria,
        "dispersions": serde_json::to_value(&s.edge.dispersions).unwrap_or(Value::Null),
    });
    let mut text = serde_json::to_string_pretty(&report).map_err(std::io::Error::other)?;
    text.push('\n');
    std::fs::write(dir.join("campaign.json"), text)?;
    let passed = plain.iter().filter(|r| summary::passed(r)).count();
    println!("{}: {passed} of {} runs passed ({:.1} %)", s.file, rows.len(), 100.0 * rate);
    for (name, r) in &per {
        println!("  {name}: {:.1} % pass", 100.0 * r);
    }
    println!("{}: runs.csv, stats.csv, campaign.json", dir.display());
    Ok(())
}

fn rate_json(v: f64) -> Value {
    serde_json::Number::from_f64(v).map_or(Value::Null, Value::Number)
}

/// `--replay K`: writes run K's resolved scenario, reads it back and runs it through
/// the runner (MCAP and summary) into `dir`.
pub fn replay(s: &Scenario, options: &McOptions, k: usize, dir: &Path, interrupt: &Interrupt) -> Exit {
    let resolved = run_scenario(s, options.seed(s), k);
    let path = dir.join(RESOLVED_FILE);
    let header = format!(
        "# Run {k} of `aocs mc {} --seed {}`: every dispersion drawn (fixed), [sim] seed = the run's seed.\n",
        s.file,
        options.seed(s)
    );
    let text = match toml::to_string(&resolved.edge) {
        Ok(t) => header + &t,
        Err(e) => {
            eprintln!("aocs: cannot write the resolved scenario: {e}");
            return Exit::Runtime;
        }
    };
    if let Err(e) = std::fs::write(&path, &text) {
        eprintln!("aocs: {}: {e}", path.display());
        return Exit::Runtime;
    }
    let scenario = match crate::scenario::parse(&path.display().to_string(), &text) {
        Ok(r) if r.edge == resolved.edge => r,
        Ok(_) => {
            eprintln!("aocs: {}: the resolved scenario does not read back identically", path.display());
            return Exit::Runtime;
        }
        Err(e) => {
            eprintln!("{e}");
            return Exit::Runtime;
        }
    };
    let run_options = RunOptions {
        out_dir: Some(dir.to_owned()),
        overrides: options.overrides(),
        force: true,
        quiet: options.quiet,
        ..RunOptions::default()
    };
    let mut sim = match ClosedLoop::try_new(&scenario, &run_options.overrides) {
        Ok(sim) => sim,
        Err(e) => {
            eprintln!("{}: {e}", scenario.file);
            return Exit::BadInput;
        }
    };
    run::execute(&scenario, &run_options, dir, &mut sim, interrupt)
}
