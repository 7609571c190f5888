//! `aocs mc`: a Monte Carlo campaign over a scenario's dispersions and noise seeds, in
//! parallel, and `--replay K`, which redoes run K alone with its files.
//!
//! Run `k` is the scenario resolved for `run_seed(S, k)` ([`super::draw`]) and run
//! closed loop exactly as `aocs run` would run it, but with no MCAP file (the log goes
//! to the null device and only events reach it): its summary is the row. `--replay K`
//! writes the resolved scenario as `resolved.toml`, reads it back, and runs it through
//! the runner into `run.mcap` and `summary.json`, which therefore equal row K.

use std::fs::{File, OpenOptions};
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use rayon::prelude::*;
use serde_json::{Value, json};

use super::draw::{draw, drawn_columns, drawn_values, run_seed};
use super::progress::CampaignProgress;
use super::table::{self, Row, Table};
use super::{margins, report};
use crate::closed_loop::Harness;
use crate::interrupt::Interrupt;
use crate::output::{self, CAMPAIGN_FILE, REPORT_FILE, RESOLVED_FILE, RUNS_FILE, STATS_FILE};
use crate::progress::Progress;
use crate::report::record::Record;
use crate::report::summary::{self, ExitReason, RunId};
use crate::resolve::{self, Overrides};
use crate::run::{self, Exit, RunOptions};
use crate::scenario::Scenario;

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
    /// Duration override \[s\].
    pub duration: Option<f64>,
    /// Redo this run alone, with its files.
    pub replay: Option<usize>,
    /// Overwrite an existing output directory.
    pub force: bool,
    /// No progress line or timing on stderr.
    pub quiet: bool,
    /// Continue the campaign in the output directory: skip the runs its `runs.csv` has.
    pub resume: bool,
}

impl McOptions {
    fn overrides(&self) -> Overrides {
        Overrides { ci: self.ci, duration: self.duration, seed: None }
    }

    /// The campaign seed for `scenario`.
    pub fn seed(&self, scenario: &Scenario) -> u64 {
        self.seed.unwrap_or(scenario.edge.sim.seed)
    }

    /// The command that replays run `k` of the campaign over `s` into `dir/run-<k>`:
    /// its scenario file, seed, variant and duration, the arguments shell-quoted.
    pub fn replay_command(&self, s: &Scenario, k: usize, dir: &Path) -> String {
        let mut args = vec!["aocs".to_owned(), "mc".to_owned(), s.file.clone(), "--seed".to_owned()];
        args.push(self.seed(s).to_string());
        args.extend(self.ci.then(|| "--ci".to_owned()));
        args.extend(self.duration.into_iter().flat_map(|d| ["--duration".to_owned(), d.to_string()]));
        args.extend(["--replay".to_owned(), k.to_string(), "-o".to_owned()]);
        args.push(dir.join(format!("run-{k}")).display().to_string());
        args.iter().map(|a| shell_quote(a)).collect::<Vec<_>>().join(" ")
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

/// `a` as one POSIX shell word: itself when made of safe characters, else in single
/// quotes.
fn shell_quote(a: &str) -> String {
    let safe = |c: char| c.is_ascii_alphanumeric() || "-_./=:,+@%".contains(c);
    if !a.is_empty() && a.chars().all(safe) { a.to_owned() } else { format!("'{}'", a.replace('\'', "'\\''")) }
}

/// Scenario of run `k` of the campaign seeded `seed`: every dispersion drawn (not
/// re-parsed: see [`replay`]; the text is kept so that errors point into the file).
pub fn run_scenario(s: &Scenario, seed: u64, k: usize) -> Scenario {
    let edge = draw(&s.edge, run_seed(seed, k as u64));
    Scenario { file: format!("{}#run-{k}", s.file), text: s.text.clone(), edge, settings: s.settings.clone() }
}

/// Runs `s` closed loop with no MCAP file and returns its summary.
pub fn simulate(s: &Scenario, o: &Overrides) -> Row {
    let seed = o.seed.unwrap_or(s.edge.sim.seed);
    let planned = resolve::planned_duration(&s.edge, o);
    let (exit, record, criteria, duration) = match resolve::resolve(s, o) {
        Err(e) => {
            let criteria = resolve::criteria::of(&s.edge, o.ci);
            let record = Record::new(criteria.settle, criteria.pointing_after, s.edge.spacecraft.thrusters.len());
            (ExitReason::Error(e.to_string()), record, criteria, planned)
        }
        Ok(r) => {
            let (criteria, duration) = (r.spec.criteria.clone(), r.spec.duration);
            let mut record = Record::new(criteria.settle, criteria.pointing_after, r.plant.thrusters.len());
            let exit = match Harness::new(r) {
                Ok(mut h) => run::drive(&mut h, &mut record, None, &|_| None, &mut Progress::new(duration, true)),
                Err(e) => ExitReason::Error(e.to_string()),
            };
            (exit, record, criteria, duration)
        }
    };
    let id = RunId { scenario: &s.edge.name, seed, ci: o.ci, duration };
    summary::build(&id, &record, &criteria, &exit)
}

/// The columns of the campaign's `runs.csv`: the values each run drew
/// ([`drawn_columns`]), then every scalar summary key a run of `s` can hold (the modes
/// its sequence enables, its wheels, thrusters and criteria), fixed before the first run
/// so that rows can be appended as runs finish.
fn table_columns(s: &Scenario, o: &Overrides) -> Result<Vec<String>, String> {
    let nominal = resolve::resolve(s, o).map_err(|e| e.to_string())?;
    let sequence = &nominal.fsw.config().sequence;
    let modes: Vec<&str> =
        aocs_fsw::ModeId::ALL.iter().filter(|m| sequence.is_enabled(**m)).map(|m| m.name()).collect();
    let (wheels, thrusters) = (nominal.plant.body.wheels.len(), nominal.plant.thrusters.len());
    let summary = summary::scalar_keys(&nominal.spec.criteria, wheels, thrusters, &modes);
    Ok(drawn_columns(&s.edge).into_iter().chain(summary).collect())
}

/// `runs.csv` as it stands in `dir` (with `--resume`), or a new one with just its header.
fn open_table(dir: &Path, columns: Vec<String>, resume: bool) -> Result<(Table, File), String> {
    let fresh = Table::new(columns);
    let path = dir.join(RUNS_FILE);
    if resume {
        let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let table = Table::parse(&text, &fresh.header()).map_err(|e| format!("{}: {e}", path.display()))?;
        // The journal is rewritten whole: a line cut short by a kill is dropped.
        output::write_atomic(dir, RUNS_FILE, table.to_csv().as_bytes()).map_err(|e| e.to_string())?;
        let file = OpenOptions::new().append(true).open(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        return Ok((table, file));
    }
    let mut file = output::create_new(dir, RUNS_FILE).map_err(|e| e.to_string())?;
    writeln!(file, "{}", fresh.header()).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok((fresh, file))
}

/// Runs the campaign and writes `runs.csv`, `stats.csv` and `campaign.json` into `dir`:
/// each finished run is appended to `runs.csv` at once (so a campaign killed by any
/// signal keeps every run it finished, and `--resume` runs only the others); at the
/// end, or on SIGINT, SIGTERM or SIGHUP after the runs in progress, `runs.csv` is
/// rewritten in run order and the statistics of what finished are written. Exit 0 when
/// every run passed, 1 when some failed, 128 + the signal when stopped.
pub fn campaign(s: &Scenario, options: &McOptions, dir: &Path, interrupt: &Interrupt) -> Exit {
    let seed = options.seed(s);
    let o = options.overrides();
    let opened = table_columns(s, &o).and_then(|columns| open_table(dir, columns, options.resume));
    let (table, journal) = match opened {
        Ok(t) => t,
        Err(e) => {
            crate::err!("aocs: {e}");
            return Exit::BadInput;
        }
    };
    let pool = match rayon::ThreadPoolBuilder::new().num_threads(options.jobs.unwrap_or(0)).build() {
        Ok(p) => p,
        Err(e) => {
            crate::err!("aocs: cannot start the worker threads: {e}");
            return Exit::Runtime;
        }
    };
    let progress = CampaignProgress::new(options.runs - table.len().min(options.runs), options.quiet);
    let shared = Mutex::new((table, journal, None::<std::io::Error>));
    pool.install(|| {
        (0..options.runs).into_par_iter().for_each(|k| {
            if interrupt.raised() || shared.lock().is_ok_and(|g| g.0.contains(k)) {
                return;
            }
            let run = run_scenario(s, seed, k);
            let mut row = simulate(&run, &o);
            row.extend(drawn_values(&run.edge).into_iter().map(|(name, v)| (name, json!(v))));
            progress.run_done(summary::passed(&row));
            if let Ok(mut g) = shared.lock() {
                let line = g.0.insert(k, &row);
                if let Err(e) = writeln!(g.1, "{line}") {
                    g.2.get_or_insert(e);
                }
            }
        });
    });
    progress.finish(options.quiet, pool.current_num_threads());
    let (table, _, journal_error) = match shared.into_inner() {
        Ok(inner) => inner,
        Err(poisoned) => poisoned.into_inner(),
    };
    if let Some(e) = journal_error {
        crate::err!("aocs: {}: {e}", dir.join(RUNS_FILE).display());
        return Exit::Runtime;
    }
    if let Err(e) = write_outputs(s, options, dir, &table) {
        crate::err!("aocs: {}: {e}", dir.display());
        return Exit::Runtime;
    }
    if table.len() < options.runs {
        crate::err!(
            "aocs: stopped after {} of {} runs (--resume {} runs the rest)",
            table.len(),
            options.runs,
            dir.display()
        );
        return Exit::Interrupted(interrupt.signal().unwrap_or(crate::interrupt::Signal::Interrupt));
    }
    let plain: Vec<Row> = table.rows().into_iter().map(|(_, r)| r).collect();
    let all = table::pass_counts(&plain).0;
    if all.hits < all.runs { Exit::Fail } else { Exit::Pass }
}

fn write_outputs(s: &Scenario, options: &McOptions, dir: &Path, table: &Table) -> std::io::Result<()> {
    let rows = table.rows();
    output::write_atomic(dir, RUNS_FILE, table.to_csv().as_bytes())?;
    output::write_atomic(dir, STATS_FILE, table::stats_csv(&rows).as_bytes())?;
    let plain: Vec<Row> = rows.iter().map(|(_, r)| r.clone()).collect();
    let passes = table::pass_counts(&plain);
    let worst = margins::worst(&rows, report::WORST_RUNS);
    let replay = |k: usize| options.replay_command(s, k, dir);
    let criteria: serde_json::Map<String, Value> =
        passes.1.iter().map(|(k, c)| (k.clone(), rate_json(c.rate()))).collect();
    let intervals: serde_json::Map<String, Value> = passes.1.iter().map(|(k, c)| (k.clone(), ci_json(*c))).collect();
    let worst_json: Vec<Value> = worst
        .iter()
        .map(
            |w| json!({"run": w.run, "margin": rate_json(w.margin), "criterion": w.criterion, "replay": replay(w.run)}),
        )
        .collect();
    let report = json!({
        "scenario": s.edge.name,
        "scenario_file": s.file,
        "seed": options.seed(s),
        "ci": options.ci,
        "planned_duration_s": resolve::planned_duration(&s.edge, &options.overrides()),
        "runs_planned": options.runs,
        "runs_done": rows.len(),
        "pass_rate": rate_json(passes.0.rate()),
        "pass_rate_ci95": ci_json(passes.0),
        "criteria_pass_rate": criteria,
        "criteria_pass_rate_ci95": intervals,
        "worst_runs": worst_json,
        "dispersions": serde_json::to_value(&s.edge.dispersions).unwrap_or(Value::Null),
    });
    let mut text = serde_json::to_string_pretty(&report).map_err(std::io::Error::other)?;
    text.push('\n');
    output::write_atomic(dir, CAMPAIGN_FILE, text.as_bytes())?;
    let variant = if options.ci { " (ci)" } else { "" };
    let title = format!("{}{variant}: Monte Carlo campaign, seed {}", s.edge.name, options.seed(s));
    let drawn = drawn_columns(&s.edge);
    let cx = report::Context { title, rows: &rows, drawn: &drawn, passes: &passes, worst: &worst, replay: &replay };
    let html = report::html(&cx).map_err(std::io::Error::other)?;
    output::write_atomic(dir, REPORT_FILE, html.as_bytes())?;
    // The files are written; a closed or failing standard output loses only this report.
    let _ = crate::out!("{}: {} of {} runs passed, {}", s.file, passes.0.hits, rows.len(), report::rate_text(passes.0));
    for (name, c) in &passes.1 {
        let _ = crate::out!("  {name}: {} pass", report::rate_text(*c));
    }
    if let Some(w) = worst.first() {
        let _ = crate::out!("worst run {} (margin {:.4}, {}): {}", w.run, w.margin, w.criterion, replay(w.run));
    }
    let _ = crate::out!("{}: runs.csv, stats.csv, campaign.json, report.html", dir.display());
    Ok(())
}

/// A 95 % interval as `[low, high]`, or `null` for no run.
fn ci_json(c: table::PassCount) -> Value {
    c.ci95().map_or(Value::Null, |(lo, hi)| json!([rate_json(lo), rate_json(hi)]))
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
            crate::err!("aocs: cannot write the resolved scenario: {e}");
            return Exit::Runtime;
        }
    };
    if let Err(e) = output::write_atomic(dir, RESOLVED_FILE, text.as_bytes()) {
        crate::err!("aocs: {}: {e}", path.display());
        return Exit::Runtime;
    }
    let scenario = match crate::scenario::parse(&path.display().to_string(), &text) {
        Ok(r) if r.edge == resolved.edge => r,
        Ok(_) => {
            crate::err!("aocs: {}: the resolved scenario does not read back identically", path.display());
            return Exit::Runtime;
        }
        Err(e) => {
            crate::err!("{e}");
            return Exit::Runtime;
        }
    };
    let overrides = options.overrides();
    let resolved = match resolve::resolve(&scenario, &overrides) {
        Ok(r) => r,
        Err(e) => {
            crate::err!("{e}");
            return Exit::BadInput;
        }
    };
    let run_options =
        RunOptions { out_dir: Some(dir.to_owned()), force: true, quiet: options.quiet, ..RunOptions::default() };
    run::execute(resolved, &run_options, dir, interrupt)
}
