//! `aocs mc`: a campaign of 20 runs of a 60 s `[ci]` variant of the LEO
//! scenario with dispersions; `--replay K` reproduces run K's summary row exactly (and
//! its resolved scenario reruns it under `aocs run`); the percentile statistics and the
//! pass rate agree with the per-run rows; the rows do not depend on the job count.

#![allow(clippy::unwrap_used, clippy::expect_used)] // tests may panic

use std::path::{Path, PathBuf};
use std::process::Command;

use aocs::monte_carlo::table::{cell, line};
use serde_json::Value;

const RUNS: usize = 20;

/// `configs/leo_rw_slew.toml` up to its `[ci]` table (so without its `[dispersions]`).
fn leo_head() -> String {
    let base = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/leo_rw_slew.toml")).unwrap();
    base[..base.find("[ci]").unwrap()].to_owned()
}

/// The LEO scenario with a 60 s `[ci]` variant (detumble only, so the criteria are the
/// wheel-speed limit and staying in rate damping) and dispersions.
fn scenario(dir: &Path) -> PathBuf {
    let text = format!(
        "{}[ci]\nduration_s = 60.0\n\n[ci.pass]\nfinal_mode = \"rate_damping\"\nmax_wheel_speed_rpm = 1000.0\n\n\
         [dispersions]\ninertia_scale = {{ normal = 0.03 }}\nwheel_misalignment_deg = {{ normal = 0.1 }}\n\
         gyro_bias_deg_s = {{ uniform = 0.001 }}\nsensor_noise_scale = {{ uniform = 0.2 }}\n\
         initial_attitude_deg = {{ normal = 30.0 }}\ninitial_rate_deg_s = {{ normal = 1.0 }}\n",
        leo_head()
    );
    let path = dir.join("leo_mc.toml");
    std::fs::write(&path, text).unwrap();
    path
}

fn aocs(args: &[&str]) -> (Option<i32>, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_aocs")).args(args).output().unwrap();
    (o.status.code(), String::from_utf8_lossy(&o.stderr).into_owned())
}

/// Splits a CSV line (quoted cells may hold commas and doubled quotes).
fn split(line: &str) -> Vec<String> {
    let (mut cells, mut cur, mut quoted) = (Vec::new(), String::new(), false);
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => cells.push(std::mem::take(&mut cur)),
            _ => cur.push(c),
        }
    }
    cells.push(cur);
    cells
}

/// Percentile by linear interpolation between closest ranks, written here again so the
/// test does not take the implementation's word for it.
fn percentile(sorted: &[f64], p: f64) -> f64 {
    let h = p / 100.0 * (sorted.len() - 1) as f64;
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(sorted.len() - 1);
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

struct Campaign {
    header: Vec<String>,
    lines: Vec<String>,
}

fn campaign(file: &Path, out: &Path, jobs: &str) -> Campaign {
    let (code, err) = aocs(&[
        "mc",
        file.to_str().unwrap(),
        "--ci",
        "--runs",
        "20",
        "--seed",
        "11",
        "-j",
        jobs,
        "-q",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(matches!(code, Some(0 | 1)), "{code:?}: {err}");
    let text = std::fs::read_to_string(out.join("runs.csv")).unwrap();
    let mut lines = text.lines().map(str::to_owned);
    let header = split(&lines.next().unwrap());
    Campaign { header, lines: lines.collect() }
}

#[test]
fn replay_reproduces_rows_and_statistics_agree_with_them() {
    let tmp = std::env::temp_dir().join(format!("aocs-mc-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let file = scenario(&tmp);
    let c = campaign(&file, &tmp.join("two_jobs"), "2");
    assert_eq!(c.lines.len(), RUNS);
    let rows: Vec<Vec<String>> = c.lines.iter().map(|l| split(l)).collect();
    let col = |name: &str| c.header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name}"));
    // Every run has its own seed, dispersions and outcome.
    let seeds: std::collections::BTreeSet<&String> = rows.iter().map(|r| &r[col("seed")]).collect();
    assert_eq!(seeds.len(), RUNS);
    let rates: std::collections::BTreeSet<&String> = rows.iter().map(|r| &r[col("final_rate_deg_s")]).collect();
    assert_eq!(rates.len(), RUNS, "dispersed runs must differ");
    assert!(rows.iter().enumerate().all(|(k, r)| r[col("run")] == k.to_string()));

    // Same campaign on one job: the same rows, byte for byte.
    let one = campaign(&file, &tmp.join("one_job"), "1");
    assert_eq!(one.lines, c.lines);

    // --replay K: the summary of the replayed run is row K, and its resolved scenario
    // reruns it under `aocs run`.
    for k in [0usize, 13] {
        let dir = tmp.join(format!("replay-{k}"));
        let (code, err) = aocs(&[
            "mc",
            file.to_str().unwrap(),
            "--ci",
            "--seed",
            "11",
            "--replay",
            &k.to_string(),
            "-q",
            "-o",
            dir.to_str().unwrap(),
        ]);
        assert!(matches!(code, Some(0 | 1)), "{err}");
        assert!(std::fs::metadata(dir.join("run.mcap")).unwrap().len() > 0);
        let summary: serde_json::Map<String, Value> =
            serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
        // The row is the summary's keys after the values the run drew (`drawn.*`).
        let row = split(&c.lines[k]);
        let summary_cells = split(&line(&c.header, k, &summary));
        for ((name, got), want) in c.header.iter().zip(&summary_cells).zip(&row) {
            assert!(name.starts_with("drawn.") || got == want, "replay of run {k}: {name} {got} vs {want}");
        }
        let rerun = tmp.join(format!("rerun-{k}"));
        let resolved = dir.join("resolved.toml");
        let (code, err) = aocs(&["run", resolved.to_str().unwrap(), "--ci", "-q", "-o", rerun.to_str().unwrap()]);
        assert!(matches!(code, Some(0 | 1)), "{err}");
        assert_eq!(
            std::fs::read(rerun.join("summary.json")).unwrap(),
            std::fs::read(dir.join("summary.json")).unwrap()
        );
    }

    // stats.csv: every numeric column, its count, extremes, mean and percentiles.
    let stats = std::fs::read_to_string(tmp.join("two_jobs/stats.csv")).unwrap();
    let mut stat_lines = stats.lines();
    let stat_header = split(stat_lines.next().unwrap());
    let mut checked = 0;
    for l in stat_lines {
        let s = split(l);
        let values: Vec<f64> =
            rows.iter().map(|r| &r[col(&s[0])]).filter(|v| !v.is_empty()).map(|v| v.parse().unwrap()).collect();
        let mut sorted = values.clone();
        sorted.sort_by(f64::total_cmp);
        assert_eq!(s[1], values.len().to_string(), "{}", s[0]);
        let mean = values.iter().sum::<f64>() / values.len() as f64;
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1e-300);
        for (name, got) in stat_header.iter().zip(&s).skip(2) {
            let got: f64 = got.parse().unwrap();
            let want = match name.as_str() {
                "mean" => mean,
                "std" => (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (values.len() - 1) as f64).sqrt(),
                "min" => sorted[0],
                "max" => sorted[sorted.len() - 1],
                p => percentile(&sorted, p.trim_start_matches('p').parse().unwrap()),
            };
            assert!(close(got, want), "{} {name}: {got} vs {want}", s[0]);
        }
        checked += 1;
    }
    assert!(checked > 20, "only {checked} metrics");

    // The pass rate is the fraction of rows that passed.
    let report: Value =
        serde_json::from_str(&std::fs::read_to_string(tmp.join("two_jobs/campaign.json")).unwrap()).unwrap();
    let passed = rows.iter().filter(|r| r[col("passed")] == "true").count();
    assert_eq!(report["pass_rate"].as_f64().unwrap(), passed as f64 / RUNS as f64);
    assert_eq!(report["runs_done"], RUNS);
    std::fs::remove_dir_all(&tmp).ok();
}

#[test]
fn a_fixed_list_of_the_wrong_length_is_named() {
    let base = leo_head();
    let text = format!("{base}\n[dispersions]\nwheel_misalignment_deg = {{ fixed = [0.1, 0.2] }}\n");
    let e = aocs::scenario::parse("x.toml", &text).and_then(|s| aocs::resolve::check(&s)).unwrap_err().to_string();
    assert!(e.contains("dispersions.wheel_misalignment_deg.fixed must have 12 values (one per element), got 2"), "{e}");
    let text = format!("{base}\n[dispersions]\ninertia_scale = {{ normal = -1.0 }}\n");
    let e = aocs::scenario::parse("x.toml", &text).and_then(|s| aocs::resolve::check(&s)).unwrap_err().to_string();
    assert!(e.contains("dispersions.inertia_scale.normal must be >= 0, got -1"), "{e}");
    assert_eq!(cell(Some(&Value::Null)), "");
}
