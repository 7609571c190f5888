//! Every shipped scenario, full and `[ci]` variant, against outputs recorded from an
//! earlier build: `summary.json` byte for byte, and every MCAP channel's message
//! payloads (with log time, publish time and sequence) through a SHA-256 digest and a
//! message count. A refactor must leave these unchanged; a change meant to alter
//! behaviour re-records them (`AOCS_RECORD_GOLDEN=1 cargo test --release --test
//! golden_outputs`) and lists in its commit which keys and channels moved and why.
//!
//! The recordings live in `tests/golden/`: `<scenario>[.ci].summary.json` and
//! `<scenario>[.ci].mcap-digest.json`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use sha2::{Digest, Sha256};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn recording() -> bool {
    std::env::var_os("AOCS_RECORD_GOLDEN").is_some()
}

/// Per channel: message count and the SHA-256 of every message's log time, publish
/// time, sequence, payload length and payload, in file order.
fn digest(mcap: &[u8]) -> String {
    let mut channels: BTreeMap<String, (u64, Sha256)> = BTreeMap::new();
    for message in mcap::MessageStream::new(mcap).expect("MCAP stream") {
        let m = message.expect("readable message");
        let (count, hash) = channels.entry(m.channel.topic.clone()).or_insert_with(|| (0, Sha256::new()));
        *count += 1;
        hash.update(m.log_time.to_le_bytes());
        hash.update(m.publish_time.to_le_bytes());
        hash.update(m.sequence.to_le_bytes());
        hash.update((m.data.len() as u64).to_le_bytes());
        hash.update(&m.data);
    }
    let map: serde_json::Map<String, serde_json::Value> = channels
        .into_iter()
        .map(|(topic, (count, hash))| {
            let hex: String = hash.finalize().iter().map(|b| format!("{b:02x}")).collect();
            (topic, serde_json::json!({ "messages": count, "sha256": hex }))
        })
        .collect();
    serde_json::to_string_pretty(&serde_json::Value::Object(map)).expect("JSON") + "\n"
}

fn check(name: &str, ci: bool) {
    let scenario = root().join("configs").join(format!("{name}.toml"));
    let variant = if ci { ".ci" } else { "" };
    let out = std::env::temp_dir().join(format!("aocs-golden-{}-{name}{variant}", std::process::id()));
    let mut command = Command::new(env!("CARGO_BIN_EXE_aocs"));
    command.args(["run", "--quiet", "--force", "-o"]).arg(&out).arg(&scenario);
    if ci {
        command.arg("--ci");
    }
    let status = command.output().expect("aocs runs").status;
    assert!(matches!(status.code(), Some(0 | 1)), "{name}{variant}: exit {status}");
    let summary = std::fs::read(out.join("summary.json")).expect("summary.json");
    let mcap = digest(&std::fs::read(out.join("run.mcap")).expect("run.mcap"));
    std::fs::remove_dir_all(&out).ok();
    let golden = |kind: &str| -> PathBuf { root().join("tests/golden").join(format!("{name}{variant}.{kind}")) };
    if recording() {
        std::fs::write(golden("summary.json"), &summary).expect("write the recording");
        std::fs::write(golden("mcap-digest.json"), &mcap).expect("write the recording");
        return;
    }
    let recorded = std::fs::read(golden("summary.json")).expect("a recorded summary (AOCS_RECORD_GOLDEN=1)");
    assert!(
        summary == recorded,
        "{name}{variant}: summary.json differs from tests/golden:\n{}",
        changed_keys(&recorded, &summary)
    );
    let recorded = std::fs::read_to_string(golden("mcap-digest.json")).expect("a recorded digest");
    assert_eq!(mcap, recorded, "{name}{variant}: MCAP payloads differ from tests/golden");
}

/// The summary keys whose values differ, for the failure message.
fn changed_keys(recorded: &[u8], now: &[u8]) -> String {
    let parse = |b: &[u8]| -> BTreeMap<String, serde_json::Value> { serde_json::from_slice(b).unwrap_or_default() };
    let (a, b) = (parse(recorded), parse(now));
    let keys: std::collections::BTreeSet<&String> = a.keys().chain(b.keys()).collect();
    keys.into_iter()
        .filter(|k| a.get(*k) != b.get(*k))
        .map(|k| format!("  {k}: {:?} -> {:?}\n", a.get(k), b.get(k)))
        .collect()
}

macro_rules! golden {
    ($($test:ident: $name:literal, $ci:expr;)*) => {
        $(#[test] fn $test() { check($name, $ci); })*

        /// Every shipped scenario has its two tests above.
        #[test]
        fn every_shipped_scenario_is_recorded() {
            let mut listed: Vec<&str> = vec![$($name),*];
            listed.dedup();
            let mut shipped: Vec<String> = std::fs::read_dir(root().join("configs"))
                .unwrap()
                .filter_map(|e| e.ok()?.path().file_stem()?.to_str().map(str::to_owned))
                .collect();
            shipped.sort();
            assert_eq!(listed, shipped);
        }
    };
}

golden! {
    bench_rw_feedback_full: "bench_rw_feedback", false;
    bench_rw_feedback_ci: "bench_rw_feedback", true;
    flexible_panels_full: "flexible_panels", false;
    flexible_panels_ci: "flexible_panels", true;
    four_thruster_hold_full: "four_thruster_hold", false;
    four_thruster_hold_ci: "four_thruster_hold", true;
    geo_mission_full: "geo_mission", false;
    geo_mission_ci: "geo_mission", true;
    geo_normal_whecon_full: "geo_normal_whecon", false;
    geo_normal_whecon_ci: "geo_normal_whecon", true;
    leo_rw_slew_full: "leo_rw_slew", false;
    leo_rw_slew_ci: "leo_rw_slew", true;
    spin_precession_fame_full: "spin_precession_fame", false;
    spin_precession_fame_ci: "spin_precession_fame", true;
    spin_transfer_full: "spin_transfer", false;
    spin_transfer_ci: "spin_transfer", true;
    thruster_failure_full: "thruster_failure", false;
    thruster_failure_ci: "thruster_failure", true;
    thruster_hold_pwm_full: "thruster_hold_pwm", false;
    thruster_hold_pwm_ci: "thruster_hold_pwm", true;
    thruster_hold_pwpf_full: "thruster_hold_pwpf", false;
    thruster_hold_pwpf_ci: "thruster_hold_pwpf", true;
    time_optimal_slew_full: "time_optimal_slew", false;
    time_optimal_slew_ci: "time_optimal_slew", true;
    wheel_failure_full: "wheel_failure", false;
    wheel_failure_ci: "wheel_failure", true;
}
