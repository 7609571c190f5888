//! The `aocs` command line: `run`, `mc`, `check`, `list`, `schema`, `completions`, `man`.
// The doc comments of the argument types are the `--help` text, where `[ci]` and
// `[dispersions]` name the scenario's tables and `<name>` a placeholder, not links or
// HTML.
#![allow(rustdoc::broken_intra_doc_links, rustdoc::invalid_html_tags)]

use std::path::{Path, PathBuf};

use clap::{CommandFactory as _, Parser, Subcommand};

use crate::console::written;
use crate::interrupt::Interrupt;
use crate::resolve::{self, Overrides};
use crate::run::{self, Exit, RunOptions};
use crate::scenario::{self, Scenario, ScenarioError, Setting};
use crate::shipped::{self, Source};

/// Attitude and orbit control scenarios: run, check and list them, and describe their
/// keys.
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
    /// Run a scenario closed loop; writes run.mcap and summary.json and ends with a
    /// results block (criteria, key figures, files) on stderr.
    ///
    /// Exit codes: 0 pass, 1 pass criteria failed, 2 bad input, 3 runtime or I/O
    /// error, 130 interrupted.
    Run(RunArgs),
    /// Run a Monte Carlo campaign over the scenario's `[dispersions]` and noise seeds;
    /// writes runs.csv, stats.csv, campaign.json and report.html (or, with --replay K, run K's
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
    /// List the shipped scenarios with their descriptions: those in configs/ when the
    /// working directory has it, else the copies built into aocs (<shipped>/NAME.toml).
    List {
        /// Directory to list instead.
        #[arg(long)]
        dir: Option<PathBuf>,
    },
    /// Print the reference of every scenario key (type, unit, default, range, choices,
    /// meaning), or of one key.
    Schema {
        /// One key, by its dotted path: `fsw.pointing.damping`, `faults[].kind` (an
        /// unknown key is exit 2, with the closest known ones).
        key: Option<String>,
        /// Print the scenario's JSON Schema (draft 2020-12) instead: the contents of
        /// schema/scenario.schema.json, for editors and validators.
        #[arg(long, conflicts_with = "key")]
        json: bool,
    },
    /// Print the shell completion script of `aocs` on standard output, e.g.
    /// `aocs completions bash > /etc/bash_completion.d/aocs`.
    Completions {
        /// The shell.
        shell: clap_complete::Shell,
    },
    /// Print the man page of `aocs` (roff, from the same definitions as `--help`), e.g.
    /// `aocs man > aocs.1`.
    Man {
        /// Write the pages of `aocs` and of each subcommand (aocs.1, aocs-run.1, ...)
        /// into DIR instead.
        #[arg(long, value_name = "DIR")]
        dir: Option<PathBuf>,
    },
}

/// Arguments of `aocs run`.
#[derive(Debug, clap::Args)]
pub struct RunArgs {
    /// Scenario file (TOML), or the name of a shipped one (`leo_rw_slew` for
    /// configs/leo_rw_slew.toml).
    pub scenario: PathBuf,
    /// Override a scenario key, as a TOML value (repeatable): `--set sim.duration_s=600`,
    /// `--set 'spacecraft.initial_rate_deg_s=[1,2,3]'`; checked as the file's keys are.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<Setting>,
    /// Also print the summary (summary.json) on stdout.
    #[arg(long)]
    pub json: bool,
    /// Output directory (default `out/<name>-<seed>/`).
    #[arg(short, long)]
    pub out: Option<PathBuf>,
    /// Simulated duration override, in seconds.
    #[arg(long)]
    pub duration: Option<f64>,
    /// Noise seed override.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Run the scenario's shorter `[ci]` variant with its own pass criteria.
    #[arg(long)]
    pub ci: bool,
    /// Also write SVG plots into the output directory.
    #[arg(long)]
    pub plots: bool,
    /// Overwrite the runner's files in an existing output directory.
    #[arg(long)]
    pub force: bool,
    /// Nothing on stderr but errors: no progress line, no results block.
    #[arg(short, long)]
    pub quiet: bool,
    /// Largest MCAP log to write, estimated before the first step; bytes, or with a
    /// K, M or G suffix (binary units).
    #[arg(long, default_value = "20G", value_parser = parse_size)]
    pub max_output: u64,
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
    /// Scenario file (TOML), or the name of a shipped one.
    pub scenario: PathBuf,
    /// Override a scenario key, as a TOML value (repeatable); as for `aocs run`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<Setting>,
    /// Number of runs.
    #[arg(long, default_value_t = 100)]
    pub runs: usize,
    /// Worker threads [default: one per core].
    #[arg(short, long)]
    pub jobs: Option<usize>,
    /// Campaign seed; run K's seed derives from (seed, K) [default: the scenario's].
    #[arg(long)]
    pub seed: Option<u64>,
    /// Output directory (default `out/<name>-mc-<seed>/`, `run-<K>/` in it for --replay).
    #[arg(short, long)]
    pub out: Option<PathBuf>,
    /// Redo run K alone, writing its resolved scenario, MCAP file and summary.
    #[arg(long)]
    pub replay: Option<usize>,
    /// Run the scenario's shorter `[ci]` variant with its own pass criteria.
    #[arg(long)]
    pub ci: bool,
    /// Simulated duration override, in seconds.
    #[arg(long)]
    pub duration: Option<f64>,
    /// Overwrite the campaign's files in an existing output directory.
    #[arg(long)]
    pub force: bool,
    /// Continue a stopped campaign in DIR (same scenario, runs, seed and variant): the
    /// runs its runs.csv holds are kept and not run again.
    #[arg(long, value_name = "DIR", conflicts_with_all = ["out", "replay", "force"])]
    pub resume: Option<PathBuf>,
    /// No progress line on stderr.
    #[arg(short, long)]
    pub quiet: bool,
}

/// A size in bytes: a whole number with an optional K, M or G suffix (powers of 1024).
fn parse_size(text: &str) -> Result<u64, String> {
    let (digits, shift) = match text.strip_suffix(['K', 'k']) {
        Some(d) => (d, 10),
        None => match text.strip_suffix(['M', 'm']) {
            Some(d) => (d, 20),
            None => text.strip_suffix(['G', 'g']).map_or((text, 0), |d| (d, 30)),
        },
    };
    let n: u64 = digits.parse().map_err(|_| format!("expected a size like 500M or 20G, got {text:?}"))?;
    n.checked_mul(1 << shift).ok_or_else(|| format!("{text} is too large"))
}

/// Parses `args` (the program name first) and runs them: the `aocs` binary, and
/// `aocs._aocs.cli_main` of the Python package (one parser for both). Returns the exit
/// code; `--help`, `--version` and a usage error print as clap does (stdout for the
/// first two, exit 0; stderr, exit 2).
pub fn main_from<I, T>(args: I) -> u8
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    match Cli::try_parse_from(args) {
        Ok(cli) => main(cli).code(),
        Err(e) => {
            // Printing fails only on a closed stream, where nothing can be told anyway.
            let _ = e.print();
            u8::try_from(e.exit_code()).unwrap_or(Exit::BadInput.code())
        }
    }
}

/// Runs the command line and returns the exit code.
pub fn main(cli: Cli) -> Exit {
    match cli.command {
        Command::Run(args) => run_command(&args),
        Command::Mc(args) => mc_command(&args),
        Command::Check { scenarios } => check(&scenarios),
        Command::List { dir } => list(dir.as_deref()),
        Command::Schema { key, json } => schema(key.as_deref(), json),
        Command::Completions { shell } => {
            let mut script = Vec::new();
            clap_complete::generate(shell, &mut Cli::command(), "aocs", &mut script);
            written(crate::console::out(format_args!("{}", String::from_utf8_lossy(&script))), Exit::Pass)
        }
        Command::Man { dir } => man(dir.as_deref()),
    }
}

/// `aocs man [--dir DIR]`.
fn man(dir: Option<&Path>) -> Exit {
    let mut page = Vec::new();
    let made = match dir {
        Some(dir) => clap_mangen::generate_to(Cli::command(), dir).map_err(|e| format!("{}: {e}", dir.display())),
        None => clap_mangen::Man::new(Cli::command()).render(&mut page).map_err(|e| e.to_string()),
    };
    match made {
        Ok(()) => written(crate::console::out(format_args!("{}", String::from_utf8_lossy(&page))), Exit::Pass),
        Err(e) => {
            crate::err!("aocs: man page: {e}");
            Exit::Runtime
        }
    }
}

/// `aocs schema [KEY] [--json]`.
fn schema(key: Option<&str>, json: bool) -> Exit {
    let text = match key {
        _ if json => scenario::schema::json_text(),
        None => scenario::schema::reference(),
        Some(key) => match scenario::schema::describe(key) {
            Ok(text) => text,
            Err(message) => {
                crate::err!("aocs: {message}");
                return Exit::BadInput;
            }
        },
    };
    written(crate::console::out(format_args!("{text}")), Exit::Pass)
}

/// Loads `source` and resolves every variant of it: what `aocs check` accepts.
fn load_checked(source: &Source) -> Result<Scenario, ScenarioError> {
    let s = source.load_with(&[])?;
    resolve::check(&s)?;
    Ok(s)
}

fn check(files: &[PathBuf]) -> Exit {
    let mut exit = Exit::Pass;
    for file in files {
        match load_checked(&Source::File(file.clone())) {
            Ok(_) => {
                if let Err(e) = crate::out!("{}: ok", file.display()) {
                    return written(Err(e), exit);
                }
            }
            Err(e) => {
                crate::err!("{e}");
                exit = Exit::BadInput;
            }
        }
    }
    exit
}

fn list(dir: Option<&Path>) -> Exit {
    let sources = match shipped::sources(dir) {
        Ok(sources) => sources,
        Err(e) => {
            crate::err!("aocs: {}: {e}", dir.unwrap_or(Path::new(shipped::DIR)).display());
            return Exit::BadInput;
        }
    };
    let mut exit = Exit::Pass;
    for source in sources {
        match load_checked(&source) {
            Ok(s) => {
                if let Err(e) = crate::out!("{:<28} {}", source.label(), s.edge.description) {
                    return written(Err(e), exit);
                }
            }
            Err(e) => {
                crate::err!("{e}");
                exit = Exit::BadInput;
            }
        }
    }
    exit
}

/// The scenario `arg` names with `settings` applied ([`shipped::find`]).
fn load_named(arg: &Path, settings: &[Setting]) -> Result<(Source, Scenario), String> {
    let source = shipped::find(arg).map_err(|e| format!("aocs: {}: {e}", arg.display()))?;
    let scenario = source.load_with(settings).map_err(|e| e.to_string())?;
    Ok((source, scenario))
}

fn run_command(args: &RunArgs) -> Exit {
    let overrides = Overrides { ci: args.ci, duration: args.duration, seed: args.seed };
    let loaded = load_named(&args.scenario, &args.set)
        .and_then(|(file, s)| resolve::resolve(&s, &overrides).map(|r| (file, r)).map_err(|e| e.to_string()));
    let (source, resolved) = match loaded {
        Ok(r) => r,
        Err(e) => {
            crate::err!("{e}");
            return Exit::BadInput;
        }
    };
    let timing_start = args.timing.then(std::time::Instant::now);
    let options = RunOptions {
        out_dir: args.out.clone(),
        force: args.force,
        quiet: args.quiet,
        json: args.json,
        write_resolved: !args.set.is_empty(),
        interrupt_after_steps: args.test_interrupt_after_steps,
        fail_summary_write: args.test_fail_summary_write,
        timing_start,
        plots: args.plots,
        fail_plot_write: args.test_fail_plot_write,
        fail_mcap_after_bytes: args.test_fail_mcap_after_bytes,
        watch: None,
    };
    let dir = run::out_dir(&resolved.spec, &options);
    if let Err(message) = run::check_room(&resolved.rates, &dir, args.max_output) {
        crate::err!("{}: {message}", resolved.spec.file);
        return Exit::BadInput;
    }
    if let Err((code, message)) = run::prepare_dir(&dir, source.file(), args.force) {
        crate::err!("aocs: {message}");
        return code;
    }
    let interrupt = Interrupt::install();
    run::execute(resolved, &options, &dir, &interrupt)
}

fn mc_command(args: &McArgs) -> Exit {
    let (source, scenario) = match load_named(&args.scenario, &args.set) {
        Ok(loaded) => loaded,
        Err(e) => {
            crate::err!("{e}");
            return Exit::BadInput;
        }
    };
    if args.runs == 0 || args.jobs == Some(0) {
        crate::err!("aocs: --runs and --jobs must be >= 1");
        return Exit::BadInput;
    }
    // The nominal run must resolve: a campaign's runs differ only by their draws.
    if let Err(e) = resolve::resolve(&scenario, &Overrides { ci: args.ci, duration: args.duration, seed: None }) {
        crate::err!("{e}");
        return Exit::BadInput;
    }
    let options = crate::monte_carlo::McOptions {
        runs: args.runs,
        jobs: args.jobs,
        seed: args.seed,
        out_dir: args.out.clone().or_else(|| args.resume.clone()),
        ci: args.ci,
        duration: args.duration,
        replay: args.replay,
        force: args.force,
        quiet: args.quiet,
        resume: args.resume.is_some(),
    };
    let dir = options.dir(&scenario);
    if options.resume {
        if !dir.join(crate::output::RUNS_FILE).is_file() {
            crate::err!("aocs: {}: no runs.csv to resume", dir.display());
            return Exit::BadInput;
        }
    } else if let Err((code, message)) = run::prepare_dir(&dir, source.file(), args.force) {
        crate::err!("aocs: {message}");
        return code;
    }
    let interrupt = Interrupt::install();
    match args.replay {
        Some(k) => crate::monte_carlo::replay(&scenario, &options, k, &dir, &interrupt),
        None => crate::monte_carlo::campaign(&scenario, &options, &dir, &interrupt),
    }
}
