//! `aocs run --plots`: SVG plots of a finished run, made from its own MCAP file.
//!
//! Plotting reads the file back after the run, so it stays outside the simulation loop
//! and shows exactly what was logged. [`write_all`] writes one SVG per plot family into
//! the run's directory ([`files`]); every file is written for every run, with a note in
//! a panel that has nothing to show (a run without thrusters, say), so the set of files
//! does not depend on the scenario.

pub mod actuators;
pub mod attitude;
pub mod chart;
pub mod data;
pub mod modes;
pub mod pointing;
pub mod wheels;

use std::fmt;
use std::path::{Path, PathBuf};

pub use data::RunData;

/// One plot family: its file name and how it is drawn from the run's data and options.
type Family = (&'static str, fn(&PlotOptions, &RunData) -> Result<String, String>);

const FAMILIES: [Family; 7] = [
    ("attitude_error.svg", |o, d| attitude::attitude_error(&o.title, d)),
    ("body_rate.svg", |o, d| attitude::body_rate(&o.title, d)),
    ("wheels.svg", |o, d| wheels::wheels(&o.title, d)),
    ("thrusters.svg", |o, d| actuators::thrusters(&o.title, d)),
    ("torquers.svg", |o, d| actuators::torquers(&o.title, d)),
    ("mode_timeline.svg", |o, d| modes::timeline(&o.title, d)),
    ("pointing.svg", |o, d| pointing::pointing(&o.title, d, &o.pointing)),
];

/// The files `--plots` writes, in the order written.
pub fn files() -> [&'static str; 7] {
    FAMILIES.map(|(name, _)| name)
}

/// A plot that could not be made or written, with the file it concerns.
#[derive(Debug)]
pub struct PlotError {
    /// The MCAP file read or the SVG file written.
    pub path: PathBuf,
    /// What went wrong.
    pub message: String,
}

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.path.display(), self.message)
    }
}

impl std::error::Error for PlotError {}

/// How to write the plots.
#[derive(Debug, Clone, Default)]
pub struct PlotOptions {
    /// Start of every title, naming the run (e.g. `leo_rw_slew (ci), seed 1`).
    pub title: String,
    /// The pointing window and requirement of `pointing.svg`.
    pub pointing: pointing::Pointing,
    /// Test hook: fail the first SVG write with an I/O error.
    pub fail_write: bool,
}

/// Draws every plot family of `data`: (file name, SVG document).
///
/// # Errors
/// The file name of the plot that failed, and why.
pub fn render_all(
    options: &PlotOptions,
    data: &RunData,
) -> Result<Vec<(&'static str, String)>, (&'static str, String)> {
    FAMILIES.iter().map(|(name, draw)| draw(options, data).map(|svg| (*name, svg)).map_err(|e| (*name, e))).collect()
}

fn write_svg(dir: &Path, name: &str, svg: &str, fail: bool) -> std::io::Result<()> {
    if fail {
        return Err(std::io::Error::other("plot write failed (test hook)"));
    }
    crate::output::write_atomic(dir, name, svg.as_bytes())
}

/// Reads the finished MCAP file `mcap` and writes [`files`] into `dir`; returns the
/// paths written.
///
/// # Errors
/// The file that could not be read, drawn or written, and why.
pub fn write_all(mcap: &Path, dir: &Path, options: &PlotOptions) -> Result<Vec<PathBuf>, PlotError> {
    let fail = |path: &Path, message: String| PlotError { path: path.to_owned(), message };
    let bytes = std::fs::read(mcap).map_err(|e| fail(mcap, format!("cannot read for plots: {e}")))?;
    let data = RunData::from_mcap(&bytes).map_err(|e| fail(mcap, format!("cannot read for plots: {e}")))?;
    let figures = render_all(options, &data).map_err(|(name, e)| fail(&dir.join(name), e))?;
    let mut written = Vec::new();
    for (name, svg) in figures {
        let path = dir.join(name);
        write_svg(dir, name, &svg, options.fail_write).map_err(|e| fail(&path, e.to_string()))?;
        written.push(path);
    }
    Ok(written)
}
