//! The initial attitude keys of `[spacecraft]`: `initial_attitude_euler_deg` in
//! `initial_attitude_euler_sequence` as the alternative to `initial_attitude_q` (both at
//! once rejected at file:line:col), and the quaternion normalised when its norm is
//! within 1e-3 of 1 (a note in the summary) and rejected beyond, with its norm.

mod runner_support;
use runner_support::{small_spacecraft, three_wheels};

use aocs::interrupt::Interrupt;
use aocs::resolve::fsw_config::fsw_config;
use aocs::resolve::{Overrides, Resolved, resolve};
use aocs::run::{self, Exit, RunOptions};
use aocs::scenario::{self, ScenarioError};
use nalgebra::UnitQuaternion;

const SCENARIO: &str = concat!(
    r#"schema_version = 1
name = "attitude"
[sim]
duration_s = 1.0
dt_s = 0.1
fsw_rate_hz = 2.0
log_rate_hz = 1.0
"#,
    small_spacecraft!(),
    r#"ATTITUDE
"#,
    three_wheels!(),
    r#"[spacecraft.sensors.gyro]
[spacecraft.sensors.star_tracker]
"#
);

/// The scenario with `attitude` (lines of `[spacecraft]`), and its text.
fn text(attitude: &str) -> String {
    SCENARIO.replace("ATTITUDE", attitude)
}

fn resolved(attitude: &str) -> Result<Resolved, ScenarioError> {
    resolve(&scenario::parse("attitude.toml", &text(attitude))?, &Overrides::default())
}

fn initial(attitude: &str) -> UnitQuaternion<f64> {
    resolved(attitude).unwrap_or_else(|e| panic!("{e}")).plant.body.initial_attitude
}

/// Largest component difference of two quaternions of the same rotation (q and -q are).
fn difference(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>) -> f64 {
    (a.coords - b.coords).amax().min((a.coords + b.coords).amax())
}

#[test]
fn ninety_degrees_about_one_axis_is_the_quaternion_of_that_turn_in_every_sequence() {
    let h = 0.5_f64.sqrt();
    for axis in 0..3 {
        let mut angles = [0.0; 3];
        angles[axis] = 90.0;
        let mut q = [0.0, 0.0, 0.0, h];
        q[axis] = h;
        let from_q = initial(&format!("initial_attitude_q = {q:?}"));
        for sequence in ["321", "123", "213"] {
            let from_euler = initial(&format!(
                "initial_attitude_euler_deg = {angles:?}\ninitial_attitude_euler_sequence = \"{sequence}\""
            ));
            let d = difference(&from_euler, &from_q);
            assert!(d < 1e-12, "axis {axis}, sequence {sequence}: {d}");
        }
    }
}

#[test]
fn euler_angles_take_the_conversion_of_the_pointing_target_and_their_sequence() {
    let angles = [10.0, -20.0, 30.0];
    let r = resolved(&format!("initial_attitude_euler_deg = {angles:?}")).unwrap();
    // `fsw.initial_target_euler_deg` is roll, pitch, yaw of the 3-2-1 sequence, the
    // default sequence of the initial attitude.
    let fsw_text = format!("{}[fsw]\ninitial_target_euler_deg = {angles:?}\n", text(""));
    let fsw = fsw_config(&scenario::parse("t.toml", &fsw_text).unwrap().edge).unwrap();
    let [x, y, z, w] = fsw.initial_target.q;
    let target_q = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, x, y, z));
    let d = difference(&r.plant.body.initial_attitude, &target_q);
    assert!(d < 1e-12, "{d}");
    // 1-2-3 applies the same angles in another order: another attitude.
    let other = initial(&format!("initial_attitude_euler_deg = {angles:?}\ninitial_attitude_euler_sequence = \"123\""));
    assert!(other.angle_to(&r.plant.body.initial_attitude).to_degrees() > 1.0);
    // Neither key: the identity.
    assert!(difference(&initial(""), &UnitQuaternion::identity()) < 1e-15);
}

/// sin 45° = cos 45° to 4 decimals, as pasted into a scenario.
#[allow(clippy::approx_constant)]
const PASTED: f64 = 0.7071;

#[test]
fn a_quaternion_within_1e_3_of_unit_norm_is_normalised_with_a_note() {
    // 90 deg about X pasted with 4 decimals: norm 0.99999...
    let r = resolved(&format!("initial_attitude_q = [{PASTED}, 0.0, 0.0, {PASTED}]")).unwrap();
    let norm = (2.0 * PASTED.powi(2)).sqrt();
    assert_eq!(r.spec.notes, [format!("spacecraft.initial_attitude_q had norm {norm} and was normalised")]);
    let q = r.plant.body.initial_attitude;
    assert!((q.norm() - 1.0).abs() < 1e-15 && (q.i - PASTED / norm).abs() < 1e-15, "{q:?}");
    for (line, off) in [("[0.0, 0.0, 0.0, 1.0009]", 9e-4), ("[0.0, 0.0, 0.0, 0.9991]", -9e-4)] {
        let r = resolved(&format!("initial_attitude_q = {line}")).unwrap_or_else(|e| panic!("{line}: {e}"));
        assert_eq!(r.spec.notes.len(), 1, "{line}");
        assert!(r.spec.notes[0].contains(&format!("norm {}", 1.0 + off)), "{:?}", r.spec.notes);
        assert!(difference(&r.plant.body.initial_attitude, &UnitQuaternion::identity()) < 1e-15);
    }
    // Unit to 1e-6 (7 decimals) needs no word.
    assert!(resolved("initial_attitude_q = [0.7071068, 0.0, 0.0, 0.7071068]").unwrap().spec.notes.is_empty());
}

#[test]
fn a_quaternion_2e_3_off_unit_norm_is_rejected_at_its_line_with_its_norm() {
    for (q, norm) in [("[0.0, 0.0, 0.0, 1.002]", "1.002"), ("[0.0, 0.0, 0.0, 0.998]", "0.998")] {
        let e = resolved(&format!("initial_attitude_q = {q}")).expect_err(q);
        assert_eq!((e.line, e.col, e.key.as_str()), (11, 1, "spacecraft.initial_attitude_q"), "{e}");
        assert!(e.message.ends_with(&format!("got norm {norm}")), "{e}");
        assert!(e.message.contains("within 0.001"), "{e}");
    }
}

#[test]
fn both_keys_at_once_are_rejected_at_the_euler_angles() {
    let e = resolved("initial_attitude_q = [0.0, 0.0, 0.0, 1.0]\ninitial_attitude_euler_deg = [0.0, 0.0, 0.0]")
        .expect_err("both");
    assert_eq!((e.line, e.col, e.key.as_str()), (12, 1, "spacecraft.initial_attitude_euler_deg"), "{e}");
    assert!(e.to_string().starts_with("attitude.toml:12:1: "), "{e}");
    assert!(e.message.contains("spacecraft.initial_attitude_q"), "{e}");
}

/// The summary of a run of the scenario with `attitude`.
fn summary(name: &str, attitude: &str) -> serde_json::Map<String, serde_json::Value> {
    let dir = std::env::temp_dir().join(format!("aocs-attitude-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    run::prepare_dir(&dir, Some(std::path::Path::new("attitude.toml")), false).unwrap();
    let options = RunOptions { quiet: true, ..RunOptions::default() };
    assert_eq!(run::execute(resolved(attitude).unwrap(), &options, &dir, &Interrupt::default()), Exit::Pass);
    let s = serde_json::from_slice(&std::fs::read(dir.join(aocs::output::SUMMARY_FILE)).unwrap()).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    s
}

#[test]
fn the_summary_has_notes_only_when_a_quaternion_was_normalised() {
    let noted = summary("noted", "initial_attitude_q = [0.7071, 0.0, 0.0, 0.7071]");
    let notes = noted["notes"].as_array().unwrap();
    assert_eq!(notes.len(), 1);
    assert!(notes[0].as_str().unwrap().starts_with("spacecraft.initial_attitude_q had norm 0.99999"), "{notes:?}");
    assert!(!summary("unit", "initial_attitude_q = [0.0, 0.0, 0.0, 1.0]").contains_key("notes"));
}
