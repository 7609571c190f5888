//! Running a scenario: output directory, MCAP log, the step loop, interrupt, summary,
//! and the exit code.
//!
//! [`execute`] drives any [`Simulation`] step by step at the scenario's fixed rates and
//! owns everything on the ground side: a run that fails or is interrupted still
//! finishes its MCAP file and writes a summary with `complete = false`; an existing
//! output directory is never overwritten without `--force`; the scenario file is only
//! read.

use std::fmt;
use std::fs::File;
use std::path::{Path, PathBuf};

use crate::interrupt::Interrupt;
use crate::plots::{self, PlotOptions};
use crate::progress::Progress;
use crate::record::Record;
use crate::scenario::Scenario;
use crate::scenario::si::{Overrides, Rates};
use crate::summary::{self, ExitReason, RunId};
use crate::telemetry::sink::LogFile;
use crate::telemetry::{McapLog, RunInfo, TelemetryError};

/// The process exit codes of `aocs`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Exit {
    /// The run completed and met its `[pass]` criteria (or `check` found no error).
    Pass = 0,
    /// The run completed but a `[pass]` criterion failed.
    Fail = 1,
    /// Bad input: a scenario error, a missing file, an existing output directory.
    BadInput = 2,
    /// A runtime or I/O error.
    Runtime = 3,
    /// Interrupted by SIGINT.
    Interrupted = 130,
}

/// The telemetry log of a run on disk.
pub type FileLog = McapLog<LogFile>;

/// A failure during the run.
#[derive(Debug)]
pub enum RunError {
    /// Writing telemetry failed.
    Telemetry(TelemetryError),
    /// The simulation cannot go on (e.g. a non-finite plant state).
    Simulation(String),
}

impl fmt::Display for RunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RunError::Telemetry(e) => write!(f, "{e}"),
            RunError::Simulation(e) => write!(f, "simulation failed: {e}"),
        }
    }
}

impl std::error::Error for RunError {}

impl From<TelemetryError> for RunError {
    fn from(e: TelemetryError) -> Self {
        RunError::Telemetry(e)
    }
}

/// Where one step's outputs go.
pub struct Outputs<'a> {
    /// The MCAP log.
    pub log: &'a mut FileLog,
    /// The summary statistics.
    pub record: &'a mut Record,
    /// Whether this step is a log step (every `log_divider` steps).
    pub log_step: bool,
}

/// A closed-loop simulation the runner advances one dynamics step at a time.
pub trait Simulation {
    /// Advances dynamics step `step` (from `step·dt` to `(step+1)·dt`), logging to `out`.
    ///
    /// # Errors
    /// A telemetry failure, or a state from which the simulation cannot go on.
    fn step(&mut self, step: u64, rates: &Rates, out: &mut Outputs<'_>) -> Result<(), RunError>;

    /// The current flight-software mode, for the progress line.
    fn mode(&self) -> &str;
}

/// Options of `aocs run`.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// Output directory (default `out/<name>-<seed>/`).
    pub out_dir: Option<PathBuf>,
    /// `--ci`, `--duration`, `--seed`.
    pub overrides: Overrides,
    /// Overwrite an existing output directory.
    pub force: bool,
    /// No progress line.
    pub quiet: bool,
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
}

/// The files of a run.
pub const MCAP_FILE: &str = "run.mcap";
/// The summary file of a run.
pub const SUMMARY_FILE: &str = "summary.json";

/// The output directory of a run.
pub fn out_dir(scenario: &Scenario, options: &RunOptions) -> PathBuf {
    options.out_dir.clone().unwrap_or_else(|| {
        let seed = scenario.seed(&options.overrides);
        PathBuf::from("out").join(format!("{}-{seed}", scenario.edge.name))
    })
}

/// Creates the output directory: an existing one is an error unless `force`; with
/// `force`, only the runner's own files in it are replaced.
///
/// # Errors
/// A message for the user (exit 2 for an existing directory, 3 for an I/O error).
pub fn prepare_dir(dir: &Path, scenario_file: &Path, force: bool) -> Result<(), (Exit, String)> {
    if dir.exists() && !force {
        return Err((
            Exit::BadInput,
            format!("{}: output directory exists (use --force to overwrite it)", dir.display()),
        ));
    }
    std::fs::create_dir_all(dir).map_err(|e| (Exit::Runtime, format!("{}: cannot create: {e}", dir.display())))?;
    let scenario = scenario_file.canonicalize().ok();
    for name in [MCAP_FILE, SUMMARY_FILE] {
        let target = dir.join(name);
        if scenario.is_some() && target.canonicalize().ok() == scenario {
            return Err((Exit::BadInput, format!("{}: would overwrite the scenario file", target.display())));
        }
    }
    Ok(())
}

/// Writes the plots of the finished log `mcap_path` into `dir`; false after reporting a
/// failure on stderr, naming the file.
fn write_plots(id: &RunId<'_>, options: &RunOptions, mcap_path: &Path, dir: &Path) -> bool {
    let ci = if id.ci { " (ci)" } else { "" };
    let plot_options =
        PlotOptions { title: format!("{}{ci}, seed {}", id.scenario, id.seed), fail_write: options.fail_plot_write };
    match plots::write_all(mcap_path, dir, &plot_options) {
        Ok(_) => true,
        Err(e) => {
            eprintln!("aocs: {e}");
            false
        }
    }
}

/// Runs `sim` for the scenario and writes `run.mcap`, `summary.json` and, with
/// `options.plots`, the plots ([`plots::files`]) into `dir`.
/// Returns the exit code and prints errors on stderr.
pub fn execute(
    scenario: &Scenario,
    options: &RunOptions,
    dir: &Path,
    sim: &mut dyn Simulation,
    interrupt: &Interrupt,
) -> Exit {
    let o = &options.overrides;
    let rates = scenario.rates(o);
    let seed = scenario.seed(o);
    let info = RunInfo {
        scenario_name: &scenario.edge.name,
        scenario_file: &scenario.file,
        scenario_text: &scenario.text,
        seed,
        ci: o.ci,
    };
    let mcap_path = dir.join(MCAP_FILE);
    let mut log = match File::create(&mcap_path)
        .map_err(|e| e.to_string())
        .and_then(|f| McapLog::create(LogFile::new(f, options.fail_mcap_after_bytes), &info).map_err(|e| e.to_string()))
    {
        Ok(log) => log,
        Err(e) => {
            eprintln!("aocs: {}: {e}", mcap_path.display());
            return Exit::Runtime;
        }
    };
    let criteria = scenario.criteria(o);
    let mut record = Record::new(criteria.settle, criteria.pointing_after, scenario.edge.spacecraft.thrusters.len());
    let mut progress = Progress::new(scenario.duration(o), options.quiet);
    let mut exit = ExitReason::Completed;
    let mut steps_done = 0;
    for step in 0..rates.steps {
        if interrupt.raised() || options.interrupt_after_steps.is_some_and(|n| step >= n) {
            exit = ExitReason::Interrupted;
            break;
        }
        let mut out = Outputs { log: &mut log, record: &mut record, log_step: step.is_multiple_of(rates.log_divider) };
        if let Err(e) = sim.step(step, &rates, &mut out) {
            exit = ExitReason::Error(e.to_string());
            break;
        }
        steps_done = step + 1;
        #[allow(clippy::cast_precision_loss)]
        progress.update(step as f64 * rates.dt, sim.mode());
    }
    progress.finish();
    let mut code = match &exit {
        ExitReason::Completed => Exit::Pass,
        ExitReason::Interrupted => Exit::Interrupted,
        ExitReason::Error(e) => {
            eprintln!("aocs: {e}");
            Exit::Runtime
        }
    };
    if let Err(e) = log.finish() {
        eprintln!("aocs: {}: {e}", mcap_path.display());
        code = Exit::Runtime;
        if exit == ExitReason::Completed {
            exit = ExitReason::Error(e.to_string());
        }
    }
    if let Some(start) = options.timing_start {
        crate::timing::report(start.elapsed(), steps_done, rates.dt);
    }
    let id = RunId { scenario: &scenario.edge.name, seed, ci: o.ci, duration: scenario.duration(o) };
    let summary = summary::build(&id, &record, &criteria, &exit);
    let summary_path = dir.join(SUMMARY_FILE);
    let written = if options.fail_summary_write {
        Err(std::io::Error::other("summary write failed (test hook)"))
    } else {
        summary::write(&summary_path, &summary)
    };
    if let Err(e) = written {
        eprintln!("aocs: {}: {e}", summary_path.display());
        return Exit::Runtime;
    }
    if options.plots && !write_plots(&id, options, &mcap_path, dir) {
        code = Exit::Runtime;
    }
    if code == Exit::Pass && !summary::passed(&summary) {
        eprintln!("aocs: {}: pass criteria failed", scenario.file);
        for (k, v) in summary.iter().filter(|(k, v)| k.ends_with(".verdict") && v.as_str() == Some("fail")) {
            let name = k.trim_end_matches(".verdict");
            eprintln!(
                "  {name}: value {} limit {} ({v})",
                summary[&format!("{name}.value")],
                summary[&format!("{name}.limit")]
            );
        }
        code = Exit::Fail;
    }
    code
}
