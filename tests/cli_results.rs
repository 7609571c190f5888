//! What `aocs run` and `aocs mc` show a person and a script: the results block on
//! stderr, the progress line only under a terminal (a pseudo-terminal from util-linux
//! `script`), `--json` equal to `summary.json`, `--quiet` silent; `--set KEY=VALUE`
//! applied before every check and named in its errors; a shipped scenario by name.
//! Runs use the `[ci]` variant of configs/leo_rw_slew.toml.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::{Map, Value};

/// The repository root: `aocs` finds shipped scenarios in `configs/` from there.
fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// An output directory of its own for `case`, not yet created.
fn out_dir(case: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("aocs-cli-results-{}", std::process::id())).join(case);
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// `aocs ARGS` in the repository root, without a terminal.
fn aocs(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_aocs")).current_dir(root()).args(args).output().unwrap()
}

/// `aocs ARGS` under a pseudo-terminal: exit code and what the terminal showed
/// (stdout and stderr together).
fn aocs_on_terminal(args: &[&str]) -> (Option<i32>, String) {
    let quoted: Vec<String> = std::iter::once(env!("CARGO_BIN_EXE_aocs"))
        .chain(args.iter().copied())
        .map(|a| format!("'{}'", a.replace('\'', r"'\''")))
        .collect();
    let out = Command::new("script")
        .current_dir(root())
        .args(["-qec", &quoted.join(" "), "/dev/null"])
        .output()
        .expect("util-linux script");
    (out.status.code(), String::from_utf8_lossy(&out.stdout).into_owned())
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8(bytes.to_vec()).unwrap()
}

fn summary(dir: &Path) -> Map<String, Value> {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

/// The value of `name`'s row in the results block `stderr`, as words.
fn row<'a>(stderr: &'a str, name: &str) -> Vec<&'a str> {
    let line = stderr.lines().find(|l| l.split_whitespace().next() == Some(name));
    line.unwrap_or_else(|| panic!("no {name} row in {stderr}")).split_whitespace().skip(1).collect()
}

/// The results block shows every `[pass]` criterion of `summary` with its value, limit
/// and verdict, the final mode, the key figures and the files written.
fn assert_block(stderr: &str, summary: &Map<String, Value>, dir: &Path) {
    let criteria: Vec<&str> =
        summary.keys().filter_map(|k| k.strip_prefix("pass.")?.strip_suffix(".verdict")).collect();
    assert!(criteria.len() >= 4, "{criteria:?}");
    for name in criteria {
        let words = row(stderr, name);
        assert_eq!(words.last().copied(), summary[&format!("pass.{name}.verdict")].as_str(), "{name}: {stderr}");
        assert!(words.contains(&"(limit"), "{name}: {stderr}");
        if let Some(value) = summary[&format!("pass.{name}.value")].as_f64() {
            // Four significant digits.
            let shown: f64 = words[0].parse().unwrap();
            assert!((shown - value).abs() <= 5e-4 * value.abs(), "{name}: {shown} vs {value}");
        }
    }
    assert!(stderr.contains(&format!("final mode                 {}", summary["final_mode"].as_str().unwrap())));
    for (figure, key, unit) in [
        ("peak wheel speed", "peak_wheel_speed_rpm", "rpm"),
        ("propellant", "propellant_kg", "kg"),
        ("peak pointing error", "peak_pointing_error_roll_deg", "deg"),
    ] {
        let line = stderr.lines().find(|l| l.trim_start().starts_with(figure)).unwrap_or_else(|| panic!("{figure}"));
        let words: Vec<&str> = line[line.find(figure).unwrap() + figure.len()..].split_whitespace().collect();
        assert_eq!(words[1], unit, "{line}");
        let shown: f64 = words[0].parse().unwrap();
        let value = if key.starts_with("peak_pointing") {
            ["roll", "pitch", "yaw"]
                .iter()
                .map(|a| summary[&format!("peak_pointing_error_{a}_deg")].as_f64().unwrap().abs())
                .fold(0.0, f64::max)
        } else {
            summary[key].as_f64().unwrap()
        };
        assert!((shown - value).abs() <= 5e-4 * value.abs(), "{figure}: {shown} vs {value}");
    }
    for file in ["run.mcap", "summary.json"] {
        assert!(stderr.contains(&dir.join(file).display().to_string()), "{file}: {stderr}");
    }
    let verdict = if summary["passed"] == Value::Bool(true) { "PASS" } else { "FAIL" };
    assert_eq!(stderr.lines().last(), Some(verdict), "{stderr}");
}

#[test]
fn without_a_terminal_the_run_ends_with_the_results_block_and_json_equals_the_summary() {
    let dir = out_dir("json");
    let out = aocs(&["run", "leo_rw_slew", "--ci", "--json", "-o", dir.to_str().unwrap()]);
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    let s = summary(&dir);
    assert_block(&stderr, &s, &dir);
    assert!(!stderr.contains('\r') && !stderr.contains("ETA"), "progress without a terminal: {stderr:?}");
    let printed: Map<String, Value> = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(printed, s);
    assert_eq!(out.stdout, std::fs::read(dir.join("summary.json")).unwrap());
}

#[test]
fn on_a_terminal_the_run_shows_progress_then_the_results_block() {
    let dir = out_dir("terminal");
    let (code, shown) = aocs_on_terminal(&["run", "leo_rw_slew", "--ci", "-o", dir.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{shown}");
    let progress = shown.split('\r').find(|l| l.contains("ETA")).unwrap_or_else(|| panic!("no progress: {shown:?}"));
    for part in ["/ 1500.0 s", "mode ", "x real time", "ETA "] {
        assert!(progress.contains(part), "{part}: {progress:?}");
    }
    let block = shown.replace("\r\n", "\n");
    let block = &block[block.find("results\n").unwrap_or_else(|| panic!("no block: {shown:?}"))..];
    assert_block(block.trim_end(), &summary(&dir), &dir);
}

#[test]
fn quiet_prints_nothing_for_a_failed_run_and_exits_1() {
    let dir = out_dir("quiet");
    // 200 s is too short to reach fine pointing: the criteria fail.
    let (code, shown) = aocs_on_terminal(&[
        "run",
        "leo_rw_slew",
        "--ci",
        "--quiet",
        "--set",
        "ci.duration_s=200",
        "-o",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(1), "{shown}");
    assert_eq!(shown, "");
    assert_eq!(summary(&dir)["passed"], false);
}

#[test]
fn a_campaign_shows_progress_on_a_terminal_only() {
    let dir = out_dir("mc-terminal");
    let args = ["mc", "leo_rw_slew", "--ci", "--runs", "2", "--set", "ci.duration_s=100", "-o"];
    let (code, shown) = aocs_on_terminal(&[&args[..], &[dir.to_str().unwrap()]].concat());
    assert_eq!(code, Some(1), "{shown}");
    let progress = shown.split('\r').find(|l| l.contains("runs/s")).unwrap_or_else(|| panic!("{shown:?}"));
    assert!(progress.contains("run 2/2") || progress.contains("run 1/2"), "{progress:?}");
    assert!(progress.contains("ETA "), "{progress:?}");
    let dir = out_dir("mc-pipe");
    let out = aocs(&[&args[..], &[dir.to_str().unwrap()]].concat());
    let stderr = text(&out.stderr);
    assert!(!stderr.contains('\r') && !stderr.contains("runs/s"), "{stderr:?}");
}

#[test]
fn set_overrides_reach_the_run_and_its_resolved_scenario() {
    let dir = out_dir("set");
    let out = aocs(&[
        "run",
        "configs/leo_rw_slew.toml",
        "--ci",
        "--quiet",
        "--set",
        "ci.duration_s=300",
        "--set",
        "fsw.pointing.damping=0.8",
        "--set",
        "spacecraft.initial_rate_deg_s=[1,2,3]",
        "-o",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stderr));
    assert_eq!(summary(&dir)["planned_duration_s"], 300.0);
    assert_eq!(summary(&dir)["simulated_time_s"].as_f64().map(f64::round), Some(300.0));
    let resolved = std::fs::read_to_string(dir.join("resolved.toml")).unwrap();
    assert!(resolved.starts_with("# configs/leo_rw_slew.toml with --set 'ci.duration_s=300'"), "{resolved}");
    let doc: toml::Table = toml::from_str(&resolved).unwrap();
    assert_eq!(doc["ci"]["duration_s"].as_float(), Some(300.0));
    assert_eq!(doc["fsw"]["pointing"]["damping"].as_float(), Some(0.8));
    let rate: Vec<f64> =
        doc["spacecraft"]["initial_rate_deg_s"].as_array().unwrap().iter().map(|v| v.as_float().unwrap()).collect();
    assert_eq!(rate, [1.0, 2.0, 3.0]);
    // The file itself runs without resolved.toml.
    let plain = out_dir("set-none");
    let out = aocs(&["run", "leo_rw_slew", "--quiet", "--duration", "1", "-o", plain.to_str().unwrap()]);
    assert!(out.status.code().is_some_and(|c| c <= 1), "{}", text(&out.stderr));
    assert!(!plain.join("resolved.toml").exists());
}

#[test]
fn a_bad_override_is_named_in_the_error_not_a_line_of_the_file() {
    let file = "configs/leo_rw_slew.toml";
    for (arg, after) in [
        ("fsw.pointing.damping=-1", "fsw.pointing.damping must be"),
        ("sim.bogus=1", "sim.bogus is not a known key"),
        ("fsw.nosuch.x=1", "fsw.nosuch is not a known key"),
        ("sim.duration_s=soon", "sim.duration_s "),
        ("spacecraft.initial_rate_deg_s=[1,2]", "spacecraft.initial_rate_deg_s invalid length 2"),
        ("sim.fsw_rate_hz=3", "sim.fsw_rate_hz "),
        ("spacecraft.wheels[7].inertia_kg_m2=1", "spacecraft.wheels has 4 elements, no [7]"),
    ] {
        let dir = out_dir("bad-set");
        for command in ["run", "mc"] {
            let out = aocs(&[command, file, "--set", arg, "-o", dir.to_str().unwrap()]);
            let stderr = text(&out.stderr);
            assert_eq!(out.status.code(), Some(2), "{arg}: {stderr}");
            assert_eq!(stderr.lines().count(), 1, "{arg}: {stderr}");
            let expected = format!("{file}: --set {arg}: {after}");
            assert!(stderr.starts_with(&expected), "expected {expected}..., got {stderr}");
            assert!(!dir.exists(), "{arg}: output created");
        }
    }
    // An error elsewhere in the file still points at its line.
    let dir = out_dir("bad-set-file");
    let out =
        aocs(&["run", "tests/broken_scenarios/negative_mass.toml", "--set", "sim.seed=3", "-o", dir.to_str().unwrap()]);
    let stderr = text(&out.stderr);
    assert!(stderr.starts_with("tests/broken_scenarios/negative_mass.toml:"), "{stderr}");
    assert!(!stderr.contains("--set"), "{stderr}");
}

#[test]
fn a_misspelt_scenario_name_lists_the_shipped_ones() {
    let out = aocs(&["run", "leo_rw_slw", "--ci"]);
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.starts_with("aocs: leo_rw_slw: no such file, nor a shipped scenario"), "{stderr}");
    for entry in std::fs::read_dir(root().join("configs")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|x| x == "toml") {
            let name = path.file_stem().unwrap().to_str().unwrap().to_owned();
            assert!(stderr.contains(&name), "{name} not listed: {stderr}");
        }
    }
}

/// `aocs ARGS` in `dir`, without a terminal.
fn aocs_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_aocs")).current_dir(dir).args(args).output().unwrap()
}

#[test]
fn outside_the_repository_the_shipped_scenarios_come_from_the_program() {
    let empty = out_dir("empty-cwd");
    std::fs::create_dir_all(&empty).unwrap();
    let out = aocs_in(&empty, &["list"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let listed = text(&out.stdout);
    let files = aocs::shipped::files(&root().join("configs")).unwrap();
    assert_eq!(listed.lines().count(), files.len(), "{listed}");
    for file in &files {
        let name = file.file_stem().unwrap().to_str().unwrap();
        assert!(listed.lines().any(|l| l.starts_with(&format!("<shipped>/{name}.toml "))), "{name}: {listed}");
    }
    let out = aocs_in(&empty, &["run", "leo_rw_slew", "--ci", "--quiet", "-o", "out"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    // The same run as from the repository's configs/, but for the name of its source.
    let repo = out_dir("repo-cwd");
    let out = aocs(&["run", "leo_rw_slew", "--ci", "--quiet", "-o", repo.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert_eq!(summary(&empty.join("out")), summary(&repo));
    let mcap = std::fs::read(empty.join("out/run.mcap")).unwrap();
    let name = b"<shipped>/leo_rw_slew.toml";
    assert!(mcap.windows(name.len()).any(|w| w == name), "the log does not name <shipped>/leo_rw_slew.toml");
    // A scenario error in an embedded one names it so.
    let out = aocs_in(&empty, &["run", "leo_rw_slew", "--set", "sim.bogus=1", "-o", "bad"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).starts_with("<shipped>/leo_rw_slew.toml: --set sim.bogus=1: sim.bogus"));
}
