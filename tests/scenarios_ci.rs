//! Every shipped scenario in `configs/` runs closed loop with `--ci` (its shorter variant
//! with its own `[ci.pass]` criteria) through the `aocs` binary, exits 0 and meets those
//! criteria; the same scenario and seed twice give byte-identical summaries and identical
//! MCAP message payloads.

mod runner_support;

use std::path::{Path, PathBuf};
use std::process::Command;

fn scenarios() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs");
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).collect();
    files.retain(|p| p.extension().is_some_and(|x| x == "toml"));
    files.sort();
    files
}

fn run_ci(scenario: &Path, out: &Path) -> (Option<i32>, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_aocs"))
        .args(["run", "--ci", "--quiet", "--force", "-o"])
        .arg(out)
        .arg(scenario)
        .output()
        .unwrap();
    (o.status.code(), String::from_utf8_lossy(&o.stderr).into_owned())
}

#[test]
fn every_shipped_scenario_passes_its_ci_variant() {
    let files = scenarios();
    assert!(!files.is_empty(), "no scenarios in configs/");
    let tmp = std::env::temp_dir().join(format!("aocs-scenarios-ci-{}", std::process::id()));
    let mut failures = Vec::new();
    for file in &files {
        let name = file.file_stem().unwrap().to_string_lossy().into_owned();
        let out = tmp.join(&name);
        let (code, stderr) = run_ci(file, &out);
        let summary: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
        println!("{name}: exit {code:?}, passed {}", summary["passed"]);
        if code != Some(0) || summary["passed"] != serde_json::Value::Bool(true) || summary["complete"] != true {
            failures.push(format!("{name}: exit {code:?}: {stderr}"));
        }
    }
    std::fs::remove_dir_all(&tmp).ok();
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn same_scenario_and_seed_give_identical_summaries() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/leo_rw_slew.toml");
    let tmp = std::env::temp_dir().join(format!("aocs-determinism-{}", std::process::id()));
    let read = |dir: &Path| std::fs::read(dir.join("summary.json")).unwrap();
    let (a, b) = (tmp.join("a"), tmp.join("b"));
    assert_eq!(run_ci(&file, &a).0, Some(0));
    assert_eq!(run_ci(&file, &b).0, Some(0));
    assert_eq!(read(&a), read(&b));
    let mcap = |dir: &Path| runner_support::read_mcap(&std::fs::read(dir.join("run.mcap")).unwrap());
    let (ma, mb) = (mcap(&a), mcap(&b));
    assert!(ma.messages.values().map(Vec::len).sum::<usize>() > 1000);
    assert_eq!(ma.messages, mb.messages);
    std::fs::remove_dir_all(&tmp).ok();
}

#[test]
fn wheel_failure_is_isolated_by_the_flight_software_during_the_slew() {
    // Wheel 1 fails at 230 s, 30 s into a slew that takes 133 s at the scenario's limits
    // (90 deg / 0.8 deg/s + 0.8 / 0.075 s, plus the 10 s guard hold): the wheel check must
    // isolate it before the slew would have ended, and the slew still ends in fine pointing.
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/wheel_failure.toml");
    let out = std::env::temp_dir().join(format!("aocs-wheel-failure-{}", std::process::id()));
    assert_eq!(run_ci(&file, &out).0, Some(0));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    std::fs::remove_dir_all(&out).ok();
    let faults = summary["faults"].as_array().unwrap();
    let detected = faults
        .iter()
        .find(|f| f["name"] == "wheel_failure" && f["origin"] == "fsw")
        .expect("the flight software never flagged the wheel");
    let t = detected["time_s"].as_f64().unwrap();
    println!("wheel failure injected at 230 s, isolated at {t} s");
    assert!(t > 230.0 && t < 200.0 + 133.0, "isolated at {t} s");
    assert_eq!(summary["final_mode"], "fine_pointing");
}

#[test]
fn thruster_failure_logs_the_branch_switch_on_the_commands_channel() {
    // Thruster 0 sticks open at 300 s; the flight software flies branch B from its
    // detection on, and /fsw/commands says so at every log sample after it.
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/thruster_failure.toml");
    let out = std::env::temp_dir().join(format!("aocs-thruster-failure-{}", std::process::id()));
    assert_eq!(run_ci(&file, &out).0, Some(0));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let contents = runner_support::read_mcap(&std::fs::read(out.join("run.mcap")).unwrap());
    std::fs::remove_dir_all(&out).ok();
    let detected = summary["faults"].as_array().unwrap().iter().find(|f| f["name"] == "thruster_failure");
    let t = detected.expect("the flight software never flagged the thruster")["time_s"].as_f64().unwrap();
    let commands = &contents.messages["/fsw/commands"];
    for (ns, m) in commands {
        let (time, branch) = (*ns as f64 * 1e-9, m["thruster_branch"].as_str().unwrap());
        let expected = if time < t { "primary" } else { "redundant" };
        assert_eq!(branch, expected, "at {time} s (detected at {t} s)");
    }
    println!("thruster failure at 300 s, detected at {t} s; {} command samples checked", commands.len());
}
