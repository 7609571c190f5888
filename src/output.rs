//! The files a run writes, in its output directory only, safely: every file is created
//! new (never through an existing entry, so a symbolic link planted under one of the
//! runner's names is never followed), whole files are written to a temporary name and
//! renamed into place (a reader never sees a half-written summary), and `--force`
//! removes the runner's own files first, and only those.

use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};

/// The MCAP log of a run.
pub const MCAP_FILE: &str = "run.mcap";
/// The summary of a run.
pub const SUMMARY_FILE: &str = "summary.json";
/// The resolved scenario of a replayed Monte Carlo run.
pub const RESOLVED_FILE: &str = "resolved.toml";
/// One summary row per Monte Carlo run.
pub const RUNS_FILE: &str = "runs.csv";
/// The statistics of every column of the runs.
pub const STATS_FILE: &str = "stats.csv";
/// The pass rates of a campaign.
pub const CAMPAIGN_FILE: &str = "campaign.json";
/// The report of a campaign: pass rates, worst runs, histograms and sensitivity.
pub const REPORT_FILE: &str = "report.html";

/// Every file the runner writes into an output directory: runs, plots, campaigns.
pub fn runner_files() -> Vec<&'static str> {
    let mut names = vec![MCAP_FILE, SUMMARY_FILE, RESOLVED_FILE, RUNS_FILE, STATS_FILE, CAMPAIGN_FILE, REPORT_FILE];
    names.extend(crate::report::plots::files());
    names
}

/// Free space for an unprivileged user on the file system that holds `path` or, when
/// `path` does not exist yet, its nearest existing ancestor \[bytes\]; `None` when it
/// cannot be told.
pub fn free_space(path: &Path) -> Option<u64> {
    let existing = path.ancestors().find(|p| p.as_os_str().is_empty() || p.exists())?;
    let probe = if existing.as_os_str().is_empty() { Path::new(".") } else { existing };
    let s = rustix::fs::statvfs(probe).ok()?;
    Some(s.f_bavail.saturating_mul(s.f_frsize))
}

/// Removes the entries `names` from `dir` (the entries themselves: a symbolic link is
/// removed, not followed); names that are not there are skipped.
///
/// # Errors
/// An entry that exists but cannot be removed.
pub fn remove_entries(dir: &Path, names: &[&str]) -> std::io::Result<()> {
    for name in names {
        let path = dir.join(name);
        if path.symlink_metadata().is_ok() {
            std::fs::remove_file(&path)
                .map_err(|e| std::io::Error::new(e.kind(), format!("{}: {e}", path.display())))?;
        }
    }
    Ok(())
}

/// Creates `dir/name` as a new file; fails if anything (a file, a link) is there.
///
/// # Errors
/// The I/O error, with the path.
pub fn create_new(dir: &Path, name: &str) -> std::io::Result<File> {
    let path = dir.join(name);
    OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&path)
        .map_err(|e| std::io::Error::new(e.kind(), format!("{}: {e}", path.display())))
}

/// The temporary name `write_atomic` writes `name` under before renaming it.
fn temporary(dir: &Path, name: &str) -> PathBuf {
    dir.join(format!(".{name}.{}.tmp", std::process::id()))
}

/// Writes `bytes` as `dir/name`: to a new temporary file, synced, then renamed over the
/// final name (which replaces an entry there, a link included, without following it).
///
/// # Errors
/// The I/O error; the temporary file is removed.
pub fn write_atomic(dir: &Path, name: &str, bytes: &[u8]) -> std::io::Result<()> {
    let tmp = temporary(dir, name);
    let written = OpenOptions::new().write(true).create_new(true).open(&tmp).and_then(|mut f| {
        f.write_all(bytes)?;
        f.sync_all()
    });
    let renamed = written.and_then(|()| std::fs::rename(&tmp, dir.join(name)));
    if renamed.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    renamed
}
