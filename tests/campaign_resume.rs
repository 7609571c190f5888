//! A campaign keeps every run it finished whatever stops it: `aocs mc --runs 200 --ci`
//! on `configs/leo_rw_slew.toml` killed (SIGKILL) once `runs.csv` holds 20 rows keeps
//! them, `--resume` completes the campaign, and its `runs.csv` is byte for byte the one
//! of a campaign never interrupted (its drawn-value columns and report included);
//! stopped by SIGTERM it exits 143 and writes the
//! statistics of the runs it finished.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

const RUNS: &str = "200";

fn scenario() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/leo_rw_slew.toml")
}

fn mc(extra: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_aocs"));
    c.arg("mc").arg(scenario()).args(["--ci", "--runs", RUNS, "-q"]).args(extra);
    c.stdout(Stdio::null()).stderr(Stdio::null());
    c
}

/// The complete lines of `runs.csv` in `dir` (a line cut by a kill is not complete).
fn rows(dir: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(dir.join("runs.csv")).unwrap_or_default();
    let complete = text.rfind('\n').map_or("", |i| &text[..i]);
    complete.lines().skip(1).map(str::to_owned).collect()
}

/// Waits until `runs.csv` in `dir` has at least `n` rows, then sends `signal` to `child`.
fn stop_after(child: &mut Child, dir: &Path, n: usize, signal: &str) {
    let start = Instant::now();
    while rows(dir).len() < n {
        assert!(child.try_wait().unwrap().is_none(), "the campaign ended before {n} rows");
        assert!(start.elapsed() < Duration::from_secs(120), "no {n} rows in 120 s");
        std::thread::sleep(Duration::from_millis(20));
    }
    let status = Command::new("kill").args([signal, &child.id().to_string()]).status().unwrap();
    assert!(status.success());
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("aocs-resume-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn a_killed_campaign_keeps_its_runs_and_resumes_to_the_uninterrupted_table() {
    let (killed, whole) = (tmp("killed"), tmp("whole"));
    let mut child = mc(&["-o", killed.to_str().unwrap()]).spawn().unwrap();
    stop_after(&mut child, &killed, 20, "-KILL");
    child.wait().unwrap();
    let kept = rows(&killed);
    assert!(kept.len() >= 20, "{}", kept.len());
    let status = mc(&["--resume", killed.to_str().unwrap()]).status().unwrap();
    assert!(matches!(status.code(), Some(0 | 1)), "{status}");
    let resumed = rows(&killed);
    for row in &kept {
        assert!(resumed.contains(row), "a finished run was lost or changed: {row}");
    }
    let status = mc(&["-o", whole.to_str().unwrap()]).status().unwrap();
    assert!(matches!(status.code(), Some(0 | 1)), "{status}");
    let (a, b) = (std::fs::read(killed.join("runs.csv")).unwrap(), std::fs::read(whole.join("runs.csv")).unwrap());
    assert_eq!(resumed.len(), 200);
    assert!(a == b, "the resumed runs.csv differs from the uninterrupted one");
    assert_eq!(std::fs::read(killed.join("stats.csv")).unwrap(), std::fs::read(whole.join("stats.csv")).unwrap());
    // The report of the resumed campaign is the uninterrupted one's (its replay
    // commands name its own directory).
    let report =
        |dir: &Path| std::fs::read_to_string(dir.join("report.html")).unwrap().replace(dir.to_str().unwrap(), "DIR");
    assert!(report(&killed) == report(&whole), "the resumed report.html differs from the uninterrupted one");
    std::fs::remove_dir_all(&killed).ok();
    std::fs::remove_dir_all(&whole).ok();
}

#[test]
fn a_terminated_campaign_writes_the_statistics_of_what_finished() {
    let dir = tmp("term");
    let mut child = mc(&["-o", dir.to_str().unwrap()]).spawn().unwrap();
    stop_after(&mut child, &dir, 20, "-TERM");
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(143));
    let done = rows(&dir).len();
    assert!((20..200).contains(&done), "{done}");
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("campaign.json")).unwrap()).unwrap();
    assert_eq!(report["runs_done"], done);
    let stats = std::fs::read_to_string(dir.join("stats.csv")).unwrap();
    let passed = stats.lines().find(|l| l.starts_with("final_rate_deg_s,")).unwrap();
    assert_eq!(passed.split(',').nth(1).unwrap(), done.to_string(), "{passed}");
    std::fs::remove_dir_all(&dir).ok();
}
