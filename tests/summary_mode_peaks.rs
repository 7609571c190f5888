//! The summary's per-mode peak errors count from the settle time after the last change
//! of the flight software's target, not from the switch itself: in `leo_rw_slew --ci`
//! fine pointing takes over from sun acquisition with a target about 90 deg away, and
//! its reported peak is its pointing once converged, inside the `[ci.pass]` limit.

use std::path::Path;
use std::process::Command;

use aocs::report::plots::RunData;
use aocs::resolve::criteria::DEFAULT_SETTLE_S;

#[test]
fn the_fine_pointing_peak_leaves_out_the_target_switch_on_entry() {
    let dir = std::env::temp_dir().join(format!("aocs-mode-peaks-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let o = Command::new(env!("CARGO_BIN_EXE_aocs"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["run", "--ci", "--quiet", "-o"])
        .arg(&dir)
        .arg("configs/leo_rw_slew.toml")
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let entry = summary["transitions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["to"] == "fine_pointing")
        .and_then(|t| t["time_s"].as_f64())
        .unwrap();
    // The switch: the first logged error in fine pointing is tens of degrees.
    let data = RunData::from_mcap(&std::fs::read(dir.join("run.mcap")).unwrap()).unwrap();
    let first =
        data.attitude_error_deg.iter().filter_map(|s| s.points.iter().find(|p| p.0 >= entry)).map(|p| p.1.abs());
    let switch = first.fold(0.0, f64::max);
    assert!(switch > 45.0, "the error on entry is {switch} deg");
    // The scenario gives no settle_s, and the run ends long after entry + settle.
    assert!(
        !std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/leo_rw_slew.toml"))
            .unwrap()
            .contains("settle_s")
    );
    assert!(entry + DEFAULT_SETTLE_S < summary["simulated_time_s"].as_f64().unwrap());
    // [ci.pass] max_pointing_error_deg: what fine pointing must hold once converged.
    let limit = summary["pass.max_pointing_error_deg.limit"].as_f64().unwrap();
    for axis in ["roll", "pitch", "yaw"] {
        let peak = summary[format!("mode.fine_pointing.peak_error_{axis}_deg")].as_f64().unwrap();
        assert!(peak < limit, "{axis}: {peak} deg, limit {limit} deg");
    }
    std::fs::remove_dir_all(&dir).ok();
}
