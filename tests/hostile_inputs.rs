//! The ground tools against a hostile user, 45 cases: each is exit 2 (or 3 for I/O)
//! with a message naming the file (and the key where there is one), never a panic, and
//! never a write outside the run's output directory. Every case runs in a sandbox of
//! its own, whose whole tree is compared before and after; the cases that must run
//! (planted symbolic links) check that the link's target is untouched.

mod runner_support;
use runner_support::{small_spacecraft, three_wheels};

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A valid scenario: three wheels and a gyro, 2 s of flight.
const BASE: &str = concat!(
    r#"schema_version = 1
name = "hostile"
[sim]
duration_s = 2.0
dt_s = 0.1
fsw_rate_hz = 10.0
log_rate_hz = 1.0
"#,
    small_spacecraft!(),
    r#"initial_attitude_q = [0.0, 0.0, 0.0, 1.0]
initial_rate_deg_s = [0.1, 0.0, 0.0]
"#,
    three_wheels!(),
    r#"[spacecraft.sensors.gyro]
[spacecraft.sensors.star_tracker]
[fsw]
initial_target_euler_deg = [0.0, 0.0, 0.0]
[[timeline]]
time_s = 1.0
command = "point_at"
target_euler_deg = [1.0, 0.0, 0.0]
"#
);

/// A sandbox directory of its own for `case`, empty.
fn sandbox(case: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("aocs-hostile-{}", std::process::id())).join(case);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(d.join("work")).unwrap();
    d
}

/// Every path below `dir` (links not followed).
fn tree(dir: &Path) -> BTreeSet<PathBuf> {
    let mut out = BTreeSet::new();
    let mut stack = vec![dir.to_owned()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).into_iter().flatten().flatten() {
            let p = e.path();
            if p.symlink_metadata().is_ok_and(|m| m.is_dir()) {
                stack.push(p.clone());
            }
            out.insert(p);
        }
    }
    out
}

/// `aocs ARGS` in `cwd`: exit code and stderr.
fn aocs(cwd: &Path, args: &[&str]) -> (Option<i32>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_aocs")).current_dir(cwd).args(args).output().unwrap();
    (out.status.code(), String::from_utf8_lossy(&out.stderr).into_owned())
}

/// `BASE` with `line` (a `key = value` of it, matched by its start) replaced by `with`.
fn edited(line: &str, with: &str) -> String {
    let mut found = false;
    let text: Vec<String> = BASE
        .lines()
        .map(|l| {
            if !found && l.starts_with(line) {
                found = true;
                with.to_owned()
            } else {
                l.to_owned()
            }
        })
        .collect();
    assert!(found, "no line {line}");
    text.join("\n") + "\n"
}

/// `text` as the scenario: `aocs check` and `aocs run` (into `work/out`, and with the
/// default output directory) are both exit `code` with a first line that starts with
/// the file's name and contains `needle`, no panic, and nothing written in the sandbox.
fn rejected(case: &str, text: &str, code: i32, needle: &str) {
    let dir = sandbox(case);
    let work = dir.join("work");
    std::fs::write(work.join("s.toml"), text).unwrap();
    let before = tree(&dir);
    for args in [&["check", "s.toml"][..], &["run", "--quiet", "-o", "out", "s.toml"], &["run", "--quiet", "s.toml"]] {
        let (got, stderr) = aocs(&work, args);
        let first = stderr.lines().next().unwrap_or("");
        assert_eq!(got, Some(code), "{case} {args:?}: {stderr}");
        assert!(first.starts_with("s.toml"), "{case} {args:?}: {first}");
        assert!(first.contains(needle), "{case} {args:?}: {first:?} lacks {needle:?}");
        assert!(!stderr.contains("panicked"), "{case}: {stderr}");
        assert_eq!(tree(&dir), before, "{case} {args:?} wrote files");
    }
}

#[test]
fn path_traversal_and_odd_names_are_refused() {
    for (case, name) in [
        ("name_parent", "../../escape"),
        ("name_absolute", "/tmp/aocs-escape"),
        ("name_hidden", ".hidden"),
        ("name_slash", "a/b"),
        ("name_empty", ""),
        ("name_newline", "a\\nb"),
        ("name_backslash", "a\\\\b"),
        ("name_long", &"n".repeat(65)),
    ] {
        rejected(case, &edited("name =", &format!("name = \"{name}\"")), 2, "name ");
    }
}

#[test]
fn non_finite_values_of_every_float_kind_are_refused_at_their_key() {
    for (case, line, with, key) in [
        ("nan_duration", "duration_s", "duration_s = nan", "sim.duration_s"),
        ("inf_duration", "duration_s", "duration_s = inf", "sim.duration_s"),
        ("nan_mass", "mass_kg", "mass_kg = nan", "spacecraft.mass_kg"),
        (
            "nan_matrix",
            "inertia_kg_m2 = [[",
            "inertia_kg_m2 = [[nan, 0.0, 0.0], [0.0, 12.0, 0.0], [0.0, 0.0, 8.0]]",
            "inertia_kg_m2",
        ),
        ("inf_vector", "initial_rate_deg_s", "initial_rate_deg_s = [inf, 0.0, 0.0]", "initial_rate_deg_s"),
        ("nan_quaternion", "initial_attitude_q", "initial_attitude_q = [nan, 0.0, 0.0, 1.0]", "initial_attitude_q"),
        ("inf_wheel", "max_torque_nm", "max_torque_nm = -inf", "max_torque_nm"),
        ("nan_timeline", "time_s", "time_s = nan", "timeline[0].time_s"),
        ("nan_target", "target_euler_deg", "target_euler_deg = [nan, 0.0, 0.0]", "target_euler_deg"),
    ] {
        rejected(case, &edited(line, with), 2, key);
    }
}

#[test]
fn arrays_of_the_wrong_length_in_every_array_key_kind_are_refused() {
    for (case, line, with, message) in [
        (
            "quaternion_5",
            "initial_attitude_q",
            "initial_attitude_q = [0.0, 0.0, 0.0, 1.0, 0.0]",
            "initial_attitude_q must have 4 values, got 5",
        ),
        (
            "matrix_4x4",
            "inertia_kg_m2 = [[",
            "inertia_kg_m2 = [[10.0, 0.0, 0.0, 0.0], [0.0, 12.0, 0.0, 0.0], [0.0, 0.0, 8.0, 0.0], [0.0, 0.0, 0.0, 1.0]]",
            "inertia_kg_m2 must have 3 values, got 4",
        ),
        (
            "matrix_row_4",
            "inertia_kg_m2 = [[",
            "inertia_kg_m2 = [[10.0, 0.0, 0.0, 0.0], [0.0, 12.0, 0.0], [0.0, 0.0, 8.0]]",
            "inertia_kg_m2[0] must have 3 values, got 4",
        ),
        ("axis_4", "axis = [1.0", "axis = [1.0, 0.0, 0.0, 0.0]", "wheels[0].axis must have 3 values, got 4"),
        (
            "euler_4",
            "initial_target_euler_deg",
            "initial_target_euler_deg = [0.0, 0.0, 0.0, 0.0]",
            "initial_target_euler_deg must have 3 values, got 4",
        ),
        (
            "timeline_euler_4",
            "target_euler_deg",
            "target_euler_deg = [1.0, 0.0, 0.0, 0.0]",
            "timeline[0].target_euler_deg must have 3 values, got 4",
        ),
        ("vector_2", "initial_rate_deg_s", "initial_rate_deg_s = [0.1, 0.0]", "initial_rate_deg_s"),
    ] {
        rejected(case, &edited(line, with), 2, message);
    }
}

#[test]
fn durations_beyond_the_ceiling_or_without_a_step_are_refused() {
    rejected("duration_1e308", &edited("duration_s", "duration_s = 1e308"), 2, "sim.duration_s must be at most");
    rejected("duration_1e12", &edited("duration_s", "duration_s = 1e12"), 2, "sim.duration_s must be at most");
    let dir = sandbox("zero_steps");
    let work = dir.join("work");
    std::fs::write(work.join("s.toml"), BASE).unwrap();
    let before = tree(&dir);
    for args in [&["run", "--quiet", "--duration", "0.01", "s.toml"][..], &["run", "--duration", "nan", "s.toml"]] {
        let (code, stderr) = aocs(&work, args);
        assert_eq!(code, Some(2), "{args:?}: {stderr}");
        assert!(stderr.starts_with("s.toml: --duration"), "{stderr}");
    }
    let (code, stderr) = aocs(&work, &["run", "--quiet", "--max-output", "1K", "s.toml"]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("would take about") && stderr.contains("--max-output"), "{stderr}");
    assert_eq!(tree(&dir), before);
}

#[test]
fn files_that_are_not_scenarios_are_refused() {
    let dir = sandbox("files");
    let work = dir.join("work");
    std::fs::write(work.join("big.toml"), format!("{BASE}# {}\n", "x".repeat(2 << 20))).unwrap();
    std::fs::write(work.join("latin1.toml"), b"name = \"caf\xe9\"\n").unwrap();
    std::fs::create_dir(work.join("dir.toml")).unwrap();
    let fifo = Command::new("mkfifo").arg(work.join("fifo.toml")).status().unwrap();
    assert!(fifo.success());
    let nested_arrays = format!("schema_version = 1\nname = \"n\"\nx = {}{}\n", "[".repeat(50_000), "]".repeat(50_000));
    std::fs::write(work.join("nested_arrays.toml"), nested_arrays).unwrap();
    let nested_tables = format!("schema_version = 1\nname = \"n\"\n{} = 1\n", vec!["t"; 20_000].join("."));
    std::fs::write(work.join("nested_tables.toml"), nested_tables).unwrap();
    let before = tree(&dir);
    for (file, needle) in [
        ("big.toml", "a scenario may have"),
        ("latin1.toml", "is not UTF-8"),
        ("dir.toml", "is not a regular file"),
        ("fifo.toml", "is not a regular file"),
        ("/dev/zero", "is not a regular file"),
        ("nested_arrays.toml", "TOML syntax error"),
        ("nested_tables.toml", ""),
        ("missing.toml", "cannot read"),
    ] {
        for args in [&["check", file][..], &["run", "--quiet", "-o", "out", file]] {
            let (code, stderr) = aocs(&work, args);
            assert_eq!(code, Some(2), "{file} {args:?}: {stderr}");
            assert!(stderr.starts_with(file) && stderr.contains(needle), "{file}: {stderr}");
            assert!(!stderr.contains("panicked"), "{file}: {stderr}");
        }
    }
    assert_eq!(tree(&dir), before);
}

/// With `--force`, links planted under the runner's names in the output directory are
/// replaced, not followed: their targets keep their bytes.
#[test]
fn symbolic_links_in_the_output_directory_are_never_followed() {
    let dir = sandbox("links");
    let work = dir.join("work");
    std::fs::write(work.join("s.toml"), BASE).unwrap();
    let out = work.join("out");
    std::fs::create_dir(&out).unwrap();
    let victims: Vec<(PathBuf, &str)> =
        ["run.mcap", "summary.json", "wheels.svg"].iter().map(|n| (dir.join(format!("victim-{n}")), *n)).collect();
    for (victim, name) in &victims {
        std::fs::write(victim, "precious").unwrap();
        std::os::unix::fs::symlink(victim, out.join(name)).unwrap();
    }
    let (code, stderr) = aocs(&work, &["run", "--quiet", "--force", "--plots", "-o", "out", "s.toml"]);
    assert!(matches!(code, Some(0 | 1)), "{stderr}");
    for (victim, name) in &victims {
        assert_eq!(std::fs::read_to_string(victim).unwrap(), "precious", "{name} followed its link");
        assert!(!out.join(name).symlink_metadata().unwrap().file_type().is_symlink(), "{name} is still a link");
    }
    // Without --force an existing directory is refused and nothing changes.
    let before = tree(&dir);
    let (code, stderr) = aocs(&work, &["run", "--quiet", "-o", "out", "s.toml"]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("use --force"), "{stderr}");
    assert_eq!(tree(&dir), before);
    // The scenario itself under a runner's name is never overwritten.
    std::fs::write(out.join("summary.json"), BASE).unwrap();
    let (code, stderr) = aocs(&out, &["run", "--quiet", "--force", "-o", ".", "summary.json"]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("would overwrite the scenario file"), "{stderr}");
    assert_eq!(std::fs::read_to_string(out.join("summary.json")).unwrap(), BASE);
}

#[test]
fn a_closed_standard_output_ends_quietly() {
    for args in [&["schema"][..], &["list", "--dir", "configs"], &["check", "configs/leo_rw_slew.toml"]] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_aocs"))
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .args(args)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(matches!(out.status.code(), Some(0 | 2)), "{args:?}: {:?} {stderr}", out.status);
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    }
}
