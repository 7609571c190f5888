//! The `aocs` command line: `run`, `check`, `list`, `schema`.

use std::path::{Path, PathBuf};

use clap::{Parser, Subcommand};

use crate::interrupt::Interrupt;
use crate::run::{self, Exit, RunOptions};
use crate::scenario::{self, si::Overrides};

/// Attitude and orbit control scenarios: run, check and list them.
#[derive(Debug, Parser)]
#[command(name = "aocs", version, about, long_about = None)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run a scenario closed loop; writes run.mcap and summary.json.
    ///
    /// Exit codes: 0 pass, 1 pass criteria failed, 2 bad input, 3 runtime or I/O
    /// error, 130 interrupted.
    Run(RunArgs),
    /// Run a Monte Carlo campaign over the scenario's [dispersions] and noise seeds;
    /// writes runs.csv, stats.csv and campaign.json (or, with --replay K, run K's
    /// resolved.toml, run.mcap and summary.json).
    ///
    /// Exit codes: 0 every run passed, 1 some run failed its criteria, 2 bad input,
    /// 3 runtime or I/O error, 130 interrupted.
    Mc(McArgs),
    /// Validate scenarios without running them (exit 2 on the first bad file).
    Check {
        /// Scenario files.
        #[arg(required = true)]
        scenarios: Vec<PathBuf>,
    },
    /// List the shipped scenarios in configs/ with their descriptions.
    List {
        /// Directory to list.
        #[arg(long, default_value = "configs")]
        dir: PathBuf,
    },
    /// Print the reference of every scenario key (type, unit, default, range).
    Schema,
}

/// Arguments of `aocs run`.
#[derive(Debug, clap::Args)]
pub struct RunArgs {
    /// Scenario file (TOML).
    pub scenario: PathBuf,
    /// Output directory [default: out/<name>-<seed>/].
    #[arg(short, long)]
    pub out: Option<PathBuf>,
    /// Simulated duration override [s].
    #[arg(long)]
    pub duration: Option<f64>,
    /// Noise seed override.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Run the scenario's shorter [ci] variant with its own pass criteria.
    #[arg(long)]
    pub ci: bool,
    /// Also write SVG plots into the output directory.
    #[arg(long)]
    pub plots: bool,
    /// Overwrite the runner's files in an existing output directory.
    #[arg(long)]
    pub force: bool,
    /// No progress line on stderr.
    #[arg(short, long)]
    pub quiet: bool,
    /// Print the wall time of the run loop (after scenario validation to the last MCAP
    /// message written) and the real-time factor on stderr; nothing goes into the files.
    #[arg(long)]
    pub timing: bool,
    /// Test hook: stop as if interrupted after N dynamics steps.
    #[arg(long, hide = true)]
    pub test_interrupt_after_steps: Option<u64>,
    /// Test hook: fail the summary write with an I/O error.
    #[arg(long, hide = true)]
    pub test_fail_summary_write: bool,
    /// Test hook: fail the plot write with an I/O error.
    #[arg(long, hide = true)]
    pub test_fail_plot_write: bool,
    /// Test hook: fail every MCAP write past this many bytes (a full disk).
    #[arg(long, hide = true)]
    pub test_fail_mcap_after_bytes: Option<u64>,
}

/// Arguments of `aocs mc`.
#[derive(Debug, clap::Args)]
pub struct McArgs {
    /// Scenario file (TOML).
    pub scenario: PathBuf,
    /// Number of runs.
    #[arg(long, default_value_t = 100)]
    pub runs: usize,
    /// Worker threads [default: one per core].
    #[arg(short, long)]
    pub jobs: Option<usize>,
    /// Campaign seed; run K's seed derives from (seed, K) [default: the scenario's].
    #[arg(long)]
    pub seed: Option<u64>,
    /// Output directory [default: out/<name>-mc-<seed>/, run-<K>/ in it for --replay].
    #[arg(short, long)]
    pub out: Option<PathBuf>,
    /// Redo run K alone, writing its resolved scenario, MCAP file and summary.
    #[arg(long)]
    pub replay: Option<usize>,
    /// Run the scenario's shorter [ci] variant with its own pass criteria.
    #[arg(long)]
    pub ci: bool,
    /// Simulated duration override [s].
    #[arg(long)]
    pub duration: Option<f64>,
    /// Overwrite the campaign's files in an existing output directory.
    #[arg(long)]
    pub force: bool,
    /// No progress line on stderr.
    #[arg(short, long)]
    pub quiet: bool,
}

/// Runs the command line and returns the exit code.
pub fn main(cli: Cli) -> Exit {
    match cli.command {
        Command::Run(args) => run_command(&args),
        Command::Mc(args) => mc_command(&args),
        Command::Check { scenarios } => check(&scenarios),
        Command::List { dir } => list(&dir),
        Command::Schema => {
            print!("{}", scenario::keys::reference());
            Exit::Pass
        }
    }
}

fn check(files: &[PathBuf]) -> Exit {
    let mut exit = Exit::Pass;
    for file in files {
        match scenario::load(file) {
            Ok(_) => println!("{}: ok", file.display()),
            Err(e) => {
                eprintln!("{e}");
                exit = Exit::BadInput;
            }
        }
    }
    exit
}

fn list(dir: &Path) -> Exit {
    let mut files: Vec<PathBuf> = match std::fs::read_dir(dir) {
        Ok(entries) => entries
            .filter_map(Result::ok)
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .collect(),
        Err(e) => {
            eprintln!("aocs: {}: {e}", dir.display());
            return Exit::BadInput;
        }
    };
    files.sort();
    let mut exit = Exit::Pass;
    for file in files {
        match scenario::load(&file) {
            Ok(s) => println!("{:<28} {}", file.display(), s.edge.description),
            Err(e) => {
                eprintln!("{e}");
                exit = Exit::BadInput;
            }
        }
    }
    exit
}

fn run_command(args: &RunArgs) -> Exit {
    let scenario = match scenario::load(&args.scenario) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{e}");
            return Exit::BadInput;
        }
    };
    let timing_start = args.timing.then(std::time::Instant::now);
    if let Some(d) = args.duration
        && !(d.is_finite() && d > 0.0)
    {
        eprintln!("aocs: --duration must be > 0 s, got {d}");
        return Exit::BadInput;
    }
    if args.ci && scenario.edge.ci.is_none() {
        eprintln!("{}: --ci needs a [ci] table in the scenario", scenario.file);
        return Exit::BadInput;
    }
    let options = RunOptions {
        out_dir: args.out.clone(),
        overrides: Overrides { ci: args.ci, duration: args.duration, seed: args.seed },
        force: args.force,
        quiet: args.quiet,
        interrupt_after_steps: args.test_interrupt_after_steps,
        fail_summary_write: args.test_fail_summary_write,
        timing_start,
        plots: args.plots,
        fail_plot_write: args.test_fail_plot_write,
        fail_mcap_after_bytes: args.test_fail_mcap_after_bytes,
    };
    let dir = run::out_dir(&scenario, &options);
    if let Err((code, message)) = run::prepare_dir(&dir, &args.scenario, args.force) {
        eprintln!("aocs: {message}");
        return code;
    }
    let mut sim = match crate::closed_loop::ClosedLoop::try_new(&scenario, &options.overrides) {
        Ok(sim) => sim,
        Err(e) => {
            eprintln!("{}: {e}", scenario.file);
            return Exit::BadInput;
        }
    };
    let interrupt = Interrupt::install();
    run::execute(&scenario, &options, &dir, &mut sim, &interrupt)
}

fn mc_command(args: &McArgs) -> Exit {
    let scenario = match scenario::load(&args.scenario) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{e}");
            return Exit::BadInput;
        }
    };
    if args.ci && scenario.edge.ci.is_none() {
        eprintln!("{}: --ci needs a [ci] table in the scenario", scenario.file);
        return Exit::BadInput;
    }
    if args.duration.is_some_and(|d| !(d.is_finite() && d > 0.0)) || args.runs == 0 || args.jobs == Some(0) {
        eprintln!("aocs: --runs and --jobs must be >= 1 and --duration > 0 s");
        return Exit::BadInput;
    }
    let options = crate::monte_carlo::McOptions {
        runs: args.runs,
        jobs: args.jobs,
        seed: args.seed,
        out_dir: args.out.clone(),
        ci: args.ci,
        duration: args.duration,
        replay: args.replay,
        force: args.force,
        quiet: args.quiet,
    };
    let dir = options.dir(&scenario);
    if let Err((code, message)) = run::prepare_dir(&dir, &args.scenario, args.force) {
        eprintln!("aocs: {message}");
        return code;
    }
    let interrupt = Interrupt::install();
    match args.replay {
        Some(k) => crate::monte_carlo::replay(&scenario, &options, k, &dir, &interrupt),
        None => crate::monte_carlo::campaign(&scenario, &options, &dir, &interrupt),
    }
}
