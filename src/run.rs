//! Running a scenario: output directory, MCAP log, the step loop, interrupt, summary,
//! and the exit code.
//!
//! [`execute`] drives the [`Harness`] of a resolved scenario step by step ([`drive`],
//! the loop Monte Carlo uses too) and owns everything on the ground side: a run that fails or is interrupted still
//! finishes its MCAP file and writes a summary with `complete = false`; an existing
//! output directory is never overwritten without `--force`; the scenario file is only
//! read.

use std::fmt;
use std::path::{Path, PathBuf};

use crate::closed_loop::{Harness, SimulationError};
use crate::interrupt::{Interrupt, Signal};
use crate::output::{self, MCAP_FILE, RESOLVED_FILE, SUMMARY_FILE};
use crate::progress::Progress;
use crate::report::plots::pointing::Pointing;
use crate::report::plots::{self, PlotOptions};
use crate::report::record::Record;
use crate::report::results;
use crate::report::summary::{self, ExitReason, RunId};
use crate::resolve::{Criteria, Resolved, RunSpec};
use crate::telemetry::sink::LogFile;
use crate::telemetry::{Logger, McapLog, RunInfo, TelemetryError};

/// How `aocs` ends, and its process exit code ([`Exit::code`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Exit {
    /// The run completed and met its `[pass]` criteria (or `check` found no error): 0.
    Pass,
    /// The run completed but a `[pass]` criterion failed: 1.
    Fail,
    /// Bad input: a scenario error, a missing file, an existing output directory: 2.
    BadInput,
    /// A runtime or I/O error: 3.
    Runtime,
    /// Stopped by a signal: 128 + its number (130 SIGINT, 143 SIGTERM, 129 SIGHUP).
    Interrupted(Signal),
}

impl Exit {
    /// The process exit code.
    pub const fn code(self) -> u8 {
        match self {
            Exit::Pass => 0,
            Exit::Fail => 1,
            Exit::BadInput => 2,
            Exit::Runtime => 3,
            Exit::Interrupted(s) => s.exit_code(),
        }
    }
}

/// The telemetry of a run, logged to its file on disk.
pub type FileLog = Logger<LogFile>;

/// A failure during the run.
#[derive(Debug)]
pub enum RunError {
    /// Writing telemetry failed.
    Telemetry(TelemetryError),
    /// The simulation cannot go on (e.g. a non-finite plant state).
    Simulation(SimulationError),
}

impl fmt::Display for RunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RunError::Telemetry(e) => write!(f, "{e}"),
            RunError::Simulation(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for RunError {}

impl From<TelemetryError> for RunError {
    fn from(e: TelemetryError) -> Self {
        RunError::Telemetry(e)
    }
}

impl From<SimulationError> for RunError {
    fn from(e: SimulationError) -> Self {
        RunError::Simulation(e)
    }
}

/// One dynamics step of `h`, observed: its events, FSW cycle and what the actuators
/// delivered into `record` and, when given, the MCAP `log` (events as they happen, each
/// channel group at its rate).
///
/// # Errors
/// A telemetry write failure or a simulation that cannot go on.
pub fn observed_step(h: &mut Harness, record: &mut Record, mut log: Option<&mut FileLog>) -> Result<(), RunError> {
    let cycle = h.begin_step(&[]);
    for event in h.events() {
        record.event(event);
    }
    if cycle {
        record.cycle(h);
    }
    if let Some(log) = log.as_deref_mut() {
        log.before_step(h);
    }
    h.end_step()?;
    record.actuators.add_step(h.plant(), h.rates().dt);
    if let Some(log) = log {
        log.after_step(h)?;
    }
    Ok(())
}

/// Drives `h` to the end of its run (or until `stop` says so before a step), observing
/// every step into `record` and `log`; `progress` is redrawn as it goes.
pub fn drive(
    h: &mut Harness,
    record: &mut Record,
    mut log: Option<&mut FileLog>,
    stop: &dyn Fn(u64) -> Option<Signal>,
    progress: &mut Progress,
) -> ExitReason {
    while !h.finished() {
        if let Some(signal) = stop(h.step_index()) {
            return ExitReason::Interrupted(signal);
        }
        if let Err(e) = observed_step(h, record, log.as_deref_mut()) {
            return ExitReason::Error(e.to_string());
        }
        progress.update(h.time(), h.fsw().mode().name());
    }
    ExitReason::Completed
}

/// Options of `aocs run`.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// Output directory (default `out/<name>-<seed>/`).
    pub out_dir: Option<PathBuf>,
    /// Overwrite an existing output directory.
    pub force: bool,
    /// Nothing on stderr but errors: no progress line, no results block.
    pub quiet: bool,
    /// Print the summary on stdout too, as `summary.json` holds it.
    pub json: bool,
    /// Write the scenario as run ([`RunSpec::text`]) as `resolved.toml` (for `--set`).
    pub write_resolved: bool,
    /// Test hook: behave as if SIGINT arrived after this many steps.
    pub interrupt_after_steps: Option<u64>,
    /// Test hook: fail the summary write with an I/O error.
    pub fail_summary_write: bool,
    /// `--timing`: when the timed span began (after scenario validation); the loop's
    /// wall time is printed on stderr once the last MCAP message is written.
    pub timing_start: Option<std::time::Instant>,
    /// `--plots`: write SVG plots from the finished MCAP file.
    pub plots: bool,
    /// Test hook: fail the plot write with an I/O error.
    pub fail_plot_write: bool,
    /// Test hook: fail every MCAP write past this many bytes.
    pub fail_mcap_after_bytes: Option<u64>,
    /// Kept up to date with the run's time and mode (for a progress display elsewhere).
    pub watch: Option<std::sync::Arc<crate::progress::Watch>>,
}

/// The output directory of a run.
pub fn out_dir(spec: &RunSpec, options: &RunOptions) -> PathBuf {
    options.out_dir.clone().unwrap_or_else(|| PathBuf::from("out").join(format!("{}-{}", spec.name, spec.seed)))
}

/// What one sample of one channel group takes in the MCAP file, at most, for the
/// estimate of [`check_room`] \[bytes\] (protobuf, zstd-compressed).
pub const LOG_BYTES_PER_SAMPLE: u64 = 256;

/// The default ceiling of a run's estimated MCAP size (`--max-output`) \[bytes\].
pub const DEFAULT_MAX_OUTPUT: u64 = 20 << 30;

/// The estimated size of the MCAP log of `rates` \[bytes\].
pub fn estimated_log_bytes(rates: &crate::resolve::Rates) -> u64 {
    rates.log_samples().saturating_mul(LOG_BYTES_PER_SAMPLE)
}

/// Refuses, before the first step, a run whose estimated MCAP log exceeds `max_output`
/// \[bytes\] or the free space where `dir` is.
///
/// # Errors
/// A message with the estimate and the limit it exceeds.
pub fn check_room(rates: &crate::resolve::Rates, dir: &Path, max_output: u64) -> Result<(), String> {
    let estimate = estimated_log_bytes(rates);
    let mib = |b: u64| b as f64 / f64::from(1u32 << 20);
    if estimate > max_output {
        return Err(format!(
            "the run's log would take about {:.0} MiB, more than --max-output {:.0} MiB (raise it, or lower sim.log_rate_hz or the duration)",
            mib(estimate),
            mib(max_output)
        ));
    }
    match output::free_space(dir) {
        Some(free) if estimate > free => Err(format!(
            "the run's log would take about {:.0} MiB, more than the {:.0} MiB free at {}",
            mib(estimate),
            mib(free),
            dir.display()
        )),
        _ => Ok(()),
    }
}

/// Creates the output directory: an existing one is an error unless `force`; with
/// `force`, the runner's own files in it ([`output::runner_files`]) are removed first,
/// and nothing else. `scenario_file` is the scenario's file, if it has one (a runner's
/// file must not replace it).
///
/// # Errors
/// A message for the user (exit 2 for an existing directory or one that holds the
/// scenario under a runner's name, 3 for an I/O error).
pub fn prepare_dir(dir: &Path, scenario_file: Option<&Path>, force: bool) -> Result<(), (Exit, String)> {
    if dir.symlink_metadata().is_ok() && !force {
        return Err((
            Exit::BadInput,
            format!("{}: output directory exists (use --force to overwrite it)", dir.display()),
        ));
    }
    std::fs::create_dir_all(dir).map_err(|e| (Exit::Runtime, format!("{}: cannot create: {e}", dir.display())))?;
    let names = output::runner_files();
    let scenario = scenario_file.and_then(|f| f.canonicalize().ok());
    for name in &names {
        let target = dir.join(name);
        if scenario.is_some() && target.canonicalize().ok() == scenario {
            return Err((Exit::BadInput, format!("{}: would overwrite the scenario file", target.display())));
        }
    }
    output::remove_entries(dir, &names).map_err(|e| (Exit::Runtime, format!("cannot clear the output directory: {e}")))
}

/// Writes the plots of the finished log `mcap_path` into `dir` (the pointing plot against
/// `criteria`) and returns their paths; `None` after reporting a failure on stderr, naming
/// the file.
fn write_plots(
    id: &RunId<'_>,
    criteria: &Criteria,
    options: &RunOptions,
    mcap_path: &Path,
    dir: &Path,
) -> Option<Vec<PathBuf>> {
    let ci = if id.ci { " (ci)" } else { "" };
    let plot_options = PlotOptions {
        title: format!("{}{ci}, seed {}", id.scenario, id.seed),
        pointing: Pointing::of(criteria),
        fail_write: options.fail_plot_write,
    };
    match plots::write_all(mcap_path, dir, &plot_options) {
        Ok(files) => Some(files),
        Err(e) => {
            crate::err!("aocs: {e}");
            None
        }
    }
}

/// Runs `resolved` closed loop and writes `run.mcap`, `summary.json` and, with
/// `options.plots`, the plots ([`plots::files`]) into `dir`.
/// Returns the exit code and prints errors on stderr.
pub fn execute(resolved: Resolved, options: &RunOptions, dir: &Path, interrupt: &Interrupt) -> Exit {
    let spec = resolved.spec.clone();
    match Harness::new(resolved) {
        Ok(mut h) => execute_on(&spec, &mut h, options, dir, interrupt),
        Err(e) => {
            crate::err!("aocs: {}: {e}", spec.file);
            Exit::Runtime
        }
    }
}

/// [`execute`] on a harness the caller keeps (to look at the final state).
pub fn execute_on(spec: &RunSpec, h: &mut Harness, options: &RunOptions, dir: &Path, interrupt: &Interrupt) -> Exit {
    let id = RunId { scenario: &spec.name, seed: spec.seed, ci: spec.ci, duration: spec.duration };
    let info = RunInfo {
        scenario_name: &spec.name,
        scenario_file: &spec.file,
        scenario_text: &spec.text,
        seed: spec.seed,
        ci: spec.ci,
    };
    let mut files = Vec::new();
    if options.write_resolved {
        if let Err(e) = output::write_atomic(dir, RESOLVED_FILE, spec.text.as_bytes()) {
            crate::err!("aocs: {}: {e}", dir.join(RESOLVED_FILE).display());
            return Exit::Runtime;
        }
        files.push(dir.join(RESOLVED_FILE));
    }
    let mcap_path = dir.join(MCAP_FILE);
    let mut log = match output::create_new(dir, MCAP_FILE)
        .map_err(|e| e.to_string())
        .and_then(|f| McapLog::create(LogFile::new(f, options.fail_mcap_after_bytes), &info).map_err(|e| e.to_string()))
        .and_then(|log| Logger::start(log, h.plant()).map_err(|e| e.to_string()))
    {
        Ok(log) => log,
        Err(e) => {
            crate::err!("aocs: {}: {e}", mcap_path.display());
            return Exit::Runtime;
        }
    };
    let criteria = &spec.criteria;
    let mut record = Record::new(criteria.settle, criteria.pointing_after, h.hardware().thrusters.len());
    let mut progress = Progress::new(spec.duration, options.quiet).watched(options.watch.clone());
    let stop = |step: u64| {
        interrupt.signal().or(options.interrupt_after_steps.filter(|n| step >= *n).map(|_| Signal::Interrupt))
    };
    let mut exit = drive(h, &mut record, Some(&mut log), &stop, &mut progress);
    progress.finish(h.time(), h.fsw().mode().name());
    let mut code = match &exit {
        ExitReason::Completed => Exit::Pass,
        ExitReason::Interrupted(s) => Exit::Interrupted(*s),
        ExitReason::Error(e) => {
            crate::err!("aocs: {e}");
            Exit::Runtime
        }
    };
    if let Err(e) = log.finish(h) {
        crate::err!("aocs: {}: {e}", mcap_path.display());
        code = Exit::Runtime;
        if exit == ExitReason::Completed {
            exit = ExitReason::Error(e.to_string());
        }
    }
    if let Some(start) = options.timing_start {
        crate::timing::report(start.elapsed(), h.step_index(), h.rates().dt);
    }
    let mut summary = summary::build(&id, &record, criteria, &exit);
    if !spec.notes.is_empty() {
        summary.insert("notes".into(), serde_json::json!(spec.notes));
    }
    let summary_path = dir.join(SUMMARY_FILE);
    let written = if options.fail_summary_write {
        Err(std::io::Error::other("summary write failed (test hook)"))
    } else {
        summary::write(dir, SUMMARY_FILE, &summary)
    };
    if let Err(e) = written {
        crate::err!("aocs: {}: {e}", summary_path.display());
        return Exit::Runtime;
    }
    if options.plots {
        match write_plots(&id, criteria, options, &mcap_path, dir) {
            Some(plots) => files.extend(plots),
            None => code = Exit::Runtime,
        }
    }
    files.splice(0..0, [mcap_path, summary_path]);
    if code == Exit::Pass && !summary::passed(&summary) {
        code = Exit::Fail;
    }
    report(&summary, criteria, dir, &files, options, code)
}

/// The end of a run on the terminal: the results block on stderr unless `quiet`, the
/// summary on stdout with `json`. Returns `code`, or exit 3 if stdout failed.
fn report(
    summary: &serde_json::Map<String, serde_json::Value>,
    criteria: &crate::resolve::Criteria,
    dir: &Path,
    files: &[PathBuf],
    options: &RunOptions,
    code: Exit,
) -> Exit {
    if !options.quiet {
        let context = results::Context { pointing_after: criteria.pointing_after, dir, files };
        crate::err!("{}", results::block(summary, &context));
    }
    if options.json {
        return crate::console::written(crate::console::out(format_args!("{}", summary::to_text(summary))), code);
    }
    code
}
