//! `aocs mc configs/leo_rw_slew.toml --runs 200 --ci`: `runs.csv` has a column per
//! drawn element, `report.html` a histogram per `[pass]` metric and a scatter
//! per drawn column whose Spearman rho (recomputed here from `runs.csv`) is the
//! largest of that column's, the pass rate's Wilson interval is that of the rows, and
//! the replay command printed for the worst run (worst recomputed here from the margins
//! to the limits) gives its row back, drawn values included.

#![allow(clippy::unwrap_used, clippy::expect_used)] // tests may panic

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use aocs::monte_carlo::confidence::{Z_95, wilson};

const RUNS: usize = 200;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn aocs(args: &[&str]) -> (Option<i32>, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_aocs")).current_dir(root()).args(args).output().unwrap();
    (o.status.code(), String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned())
}

/// `runs.csv` as maps from column to cell (no cell of this scenario is quoted).
fn read_rows(path: &Path) -> (Vec<String>, Vec<BTreeMap<String, String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(str::to_owned).collect();
    let rows = lines.map(|l| header.iter().cloned().zip(l.split(',').map(str::to_owned)).collect()).collect();
    (header, rows)
}

/// The drawn columns this scenario must have: each `[dispersions]` key's elements, 3
/// per wheel for the wheel axes, 1 for a scale factor, else 3 (one per body axis).
fn expected_drawn(scenario: &toml::Table) -> Vec<String> {
    let wheels = scenario["spacecraft"]["wheels"].as_array().unwrap().len();
    let order = [
        "inertia_scale",
        "com_offset_m",
        "wheel_misalignment_deg",
        "thruster_misalignment_deg",
        "gyro_bias_deg_s",
        "sensor_noise_scale",
        "initial_attitude_deg",
        "initial_rate_deg_s",
        "residual_dipole_scale",
        "solar_pressure_scale",
    ];
    let dispersions = scenario["dispersions"].as_table().unwrap();
    assert!(!dispersions.contains_key("thruster_misalignment_deg"));
    let mut out = Vec::new();
    for key in order.iter().filter(|k| dispersions.contains_key(**k)) {
        match *key {
            "wheel_misalignment_deg" => {
                (0..wheels).for_each(|w| (0..3).for_each(|i| out.push(format!("drawn.{key}[{w}][{i}]"))));
            }
            k if k.ends_with("_scale") && k != "inertia_scale" => out.push(format!("drawn.{key}[0]")),
            _ => (0..3).for_each(|i| out.push(format!("drawn.{key}[{i}]"))),
        }
    }
    out
}

/// Fractional ranks (ties share their mean rank), written again here.
fn ranks(x: &[f64]) -> Vec<f64> {
    x.iter()
        .map(|v| {
            let below = x.iter().filter(|w| *w < v).count() as f64;
            let equal = x.iter().filter(|w| *w == v).count() as f64;
            below + (equal + 1.0) / 2.0
        })
        .collect()
}

fn spearman(x: &[f64], y: &[f64]) -> f64 {
    let (rx, ry) = (ranks(x), ranks(y));
    let n = x.len() as f64;
    let (mx, my) = (rx.iter().sum::<f64>() / n, ry.iter().sum::<f64>() / n);
    let sxy: f64 = rx.iter().zip(&ry).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = rx.iter().map(|a| (a - mx).powi(2)).sum();
    let syy: f64 = ry.iter().map(|b| (b - my).powi(2)).sum();
    sxy / (sxx * syy).sqrt()
}

fn num(row: &BTreeMap<String, String>, key: &str) -> Option<f64> {
    row.get(key).and_then(|c| c.parse().ok())
}

/// The run's margin as the report defines it: the smallest (limit - value) / limit of
/// its `max_*` criteria, -inf for a failed criterion without a number or an
/// incomplete run.
fn margin(row: &BTreeMap<String, String>, criteria: &[String]) -> f64 {
    if row["complete"] != "true" {
        return f64::NEG_INFINITY;
    }
    criteria
        .iter()
        .map(|c| match (num(row, &format!("pass.{c}.value")), num(row, &format!("pass.{c}.limit"))) {
            (Some(v), Some(l)) => (l - v) / l,
            _ if row[&format!("pass.{c}.verdict")] == "fail" => f64::NEG_INFINITY,
            _ => f64::INFINITY,
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn a_200_run_campaign_reports_every_criterion_and_drawn_quantity_and_replays_its_worst_run() {
    let tmp = std::env::temp_dir().join(format!("aocs-mc-report-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    let out = tmp.join("campaign");
    let runs = RUNS.to_string();
    let (code, stdout, err) = aocs(&[
        "mc",
        "configs/leo_rw_slew.toml",
        "--runs",
        &runs,
        "--ci",
        "-j",
        "2",
        "-q",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(matches!(code, Some(0 | 1)), "{code:?}: {err}");

    // runs.csv: one column per drawn element, each holding what that run drew.
    let scenario: toml::Table =
        toml::from_str(&std::fs::read_to_string(root().join("configs/leo_rw_slew.toml")).unwrap()).unwrap();
    let drawn = expected_drawn(&scenario);
    assert_eq!(drawn.len(), 25);
    let (header, rows) = read_rows(&out.join("runs.csv"));
    assert_eq!(rows.len(), RUNS);
    let in_file: Vec<&String> = header.iter().filter(|h| h.starts_with("drawn.")).collect();
    assert_eq!(in_file, drawn.iter().collect::<Vec<_>>());
    for d in &drawn {
        let values: Vec<f64> = rows.iter().map(|r| num(r, d).unwrap()).collect();
        let distinct: std::collections::BTreeSet<u64> = values.iter().map(|v| v.to_bits()).collect();
        assert_eq!(distinct.len(), RUNS, "{d}: every run draws its own value");
        // Uniform spreads stay inside their half-widths (gyro bias 0.001 deg/s, noise 20 %).
        let half = if d.contains("gyro_bias") {
            0.001
        } else if d.contains("noise") {
            0.2
        } else {
            f64::INFINITY
        };
        assert!(values.iter().all(|v| v.abs() <= half), "{d}");
    }
    let seeds: std::collections::BTreeSet<&String> = rows.iter().map(|r| &r["seed"]).collect();
    assert_eq!(seeds.len(), RUNS, "every run has its own noise seed");

    // The 95 % interval of the pass rate is the Wilson interval of the rows' passes.
    let passed = rows.iter().filter(|r| r["passed"] == "true").count();
    let campaign: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("campaign.json")).unwrap()).unwrap();
    let (lo, hi) = wilson(passed, RUNS, Z_95).unwrap();
    let ci = &campaign["pass_rate_ci95"];
    assert!((ci[0].as_f64().unwrap() - lo).abs() < 1e-12 && (ci[1].as_f64().unwrap() - hi).abs() < 1e-12, "{ci}");

    // report.html: a histogram per criterion of [ci.pass] (runs per outcome for the mode
    // and the sequence); a scatter per drawn column, against the criterion of
    // largest |rho|, with that rho.
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    let numeric: Vec<String> = ["max_pointing_error_deg", "max_wheel_speed_rpm"].map(str::to_owned).to_vec();
    for c in ["final_mode", "mode_sequence", "max_pointing_error_deg", "max_wheel_speed_rpm"] {
        assert!(html.contains(&format!("<figure id=\"histogram-{c}\"><svg")), "no histogram of {c}");
    }
    let figure = |id: &str| {
        let start = html.find(&format!("<figure id=\"{id}\">")).unwrap_or_else(|| panic!("no figure {id}"));
        html[start..start + html[start..].find("</figure>").unwrap()].to_owned()
    };
    for d in &drawn {
        let svg = figure(&format!("scatter-{d}"));
        let rho: Vec<(f64, &String)> = numeric
            .iter()
            .map(|c| {
                let (x, y): (Vec<f64>, Vec<f64>) =
                    rows.iter().filter_map(|r| Some((num(r, d)?, num(r, &format!("pass.{c}.value"))?))).unzip();
                (spearman(&x, &y), c)
            })
            .collect();
        let (best, criterion) = rho.iter().max_by(|a, b| a.0.abs().total_cmp(&b.0.abs())).unwrap();
        let title = format!("{criterion}: Spearman rho = {best:+.3}");
        assert!(svg.contains(&title), "{d}: want {title:?}");
        let points = rows.iter().filter(|r| num(r, &format!("pass.{criterion}.value")).is_some()).count();
        assert_eq!(svg.matches("<circle").count(), points, "{d}: one point per run");
    }

    // The worst run: the smallest margin, printed with the command that replays it.
    let criteria: Vec<String> =
        header.iter().filter_map(|h| h.strip_prefix("pass.")?.strip_suffix(".verdict").map(str::to_owned)).collect();
    let margins: Vec<f64> = rows.iter().map(|r| margin(r, &criteria)).collect();
    let worst = (0..RUNS).min_by(|a, b| margins[*a].total_cmp(&margins[*b])).unwrap();
    let line = stdout.lines().find(|l| l.starts_with("worst run ")).unwrap_or_else(|| panic!("{stdout}"));
    assert!(line.starts_with(&format!("worst run {worst} (margin {:.4}", margins[worst])), "{line} vs run {worst}");
    let command: Vec<&str> = line.split(": ").nth(1).unwrap().split(' ').collect();
    assert_eq!(command[..2], ["aocs", "mc"]);
    let (code, _, err) = aocs(&command[1..]);
    assert!(matches!(code, Some(0 | 1)), "{err}");
    let replayed = out.join(format!("run-{worst}"));
    let summary: serde_json::Map<String, serde_json::Value> =
        serde_json::from_str(&std::fs::read_to_string(replayed.join("summary.json")).unwrap()).unwrap();
    let row = &rows[worst];
    for column in header.iter().filter(|h| *h != "run" && !h.starts_with("drawn.")) {
        assert_eq!(aocs::monte_carlo::table::cell(summary.get(column)), row[column], "replayed {column}");
    }
    // Its resolved scenario holds the drawn values of the row, element by element.
    let resolved: toml::Table =
        toml::from_str(&std::fs::read_to_string(replayed.join("resolved.toml")).unwrap()).unwrap();
    let fixed: Vec<f64> = drawn
        .iter()
        .map(|d| d.trim_start_matches("drawn."))
        .scan((String::new(), 0), |(key, i), d| {
            let k = d[..d.find('[').unwrap()].to_owned();
            *i = if *key == k { *i + 1 } else { 0 };
            *key = k;
            let list = resolved["dispersions"][key.as_str()]["fixed"].as_array().unwrap();
            Some(list[*i].as_float().unwrap())
        })
        .collect();
    for (d, v) in drawn.iter().zip(fixed) {
        assert_eq!(num(row, d).unwrap(), v, "{d}");
    }
    std::fs::remove_dir_all(&tmp).ok();
}
