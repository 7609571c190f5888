//! The run summary: a flat-keyed JSON object with a fixed, documented schema.
//!
//! Keys are dotted names with unit suffixes (`mode.normal.peak_error_roll_deg`); the
//! object is sorted by key, holds no wall-clock quantity, and so is byte-identical for
//! the same scenario, seed and build. The keys are documented in the README.

use serde_json::{Map, Value, json};

use aocs_fsw::laws::LawChoice;
use aocs_fsw::modes::ModeProfile;

use super::record::Record;
use crate::interrupt::Signal;
use crate::resolve::Criteria;
use crate::resolve::units::to_rpm;

/// Version of the summary schema.
pub const SUMMARY_SCHEMA_VERSION: u64 = 1;

/// How a run ended.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ExitReason {
    /// Ran to the end of the scenario.
    Completed,
    /// Stopped by a signal (or the test hook, as SIGINT).
    Interrupted(Signal),
    /// Stopped by a runtime or I/O error.
    Error(String),
}

impl ExitReason {
    /// The `exit_reason` value.
    pub fn name(&self) -> String {
        match self {
            ExitReason::Completed => "completed".to_owned(),
            ExitReason::Interrupted(Signal::Interrupt) => "interrupted".to_owned(),
            ExitReason::Interrupted(s) => format!("interrupted by {}", s.name()),
            ExitReason::Error(e) => format!("error: {e}"),
        }
    }
}

/// One evaluated `[pass]` criterion.
#[derive(Debug, Clone, PartialEq)]
pub struct CriterionResult {
    /// The criterion's key in `[pass]`.
    pub name: &'static str,
    /// What the run gave.
    pub value: Value,
    /// What the scenario allows.
    pub limit: Value,
    /// Whether it holds.
    pub passed: bool,
}

fn max3(v: [f64; 3]) -> f64 {
    v.iter().fold(0.0_f64, |a, b| a.max(b.abs()))
}

fn max_of(v: &[f64]) -> f64 {
    v.iter().fold(0.0_f64, |a, b| a.max(b.abs()))
}

/// Evaluates every criterion present in `criteria` against `record`.
pub fn evaluate(criteria: &Criteria, record: &Record) -> Vec<CriterionResult> {
    let mut out = Vec::new();
    if let Some(mode) = &criteria.final_mode {
        out.push(CriterionResult {
            name: "final_mode",
            value: json!(record.mode),
            limit: json!(mode),
            passed: &record.mode == mode,
        });
    }
    if let Some(sequence) = &criteria.mode_sequence {
        let visited = record.visited_modes();
        out.push(CriterionResult {
            name: "mode_sequence",
            passed: is_subsequence(sequence, &visited),
            value: json!(visited),
            limit: json!(sequence),
        });
    }
    let mut upper = |name, value: f64, limit: Option<f64>| {
        if let Some(limit) = limit {
            out.push(CriterionResult { name, value: json!(value), limit: json!(limit), passed: value <= limit });
        }
    };
    // An empty pointing window (the run ended before it) fails: nothing was shown.
    let pointing = record.peak_pointing_error.map_or(f64::INFINITY, |p| max3(p).to_degrees());
    upper("max_pointing_error_deg", pointing, criteria.max_pointing_error.map(f64::to_degrees));
    upper("max_final_rate_deg_s", record.final_rate.to_degrees(), criteria.max_final_rate.map(f64::to_degrees));
    upper("max_wheel_speed_rpm", to_rpm(max_of(&record.peak_wheel_speed)), criteria.max_wheel_speed.map(to_rpm));
    upper("max_thruster_on_time_s", record.actuators.total_on_time(), criteria.max_thruster_on_time);
    let travel = record.spin_axis_travel().to_degrees();
    upper("max_spin_axis_travel_deg", travel, criteria.max_spin_axis_travel.map(f64::to_degrees));
    if let Some(limit) = criteria.min_spin_axis_travel.map(f64::to_degrees) {
        out.push(CriterionResult {
            name: "min_spin_axis_travel_deg",
            value: json!(travel),
            limit: json!(limit),
            passed: travel >= limit,
        });
    }
    out
}

/// Whether `wanted` appears in `visited` in order (other entries may come between).
fn is_subsequence(wanted: &[String], visited: &[&str]) -> bool {
    let mut rest = visited.iter();
    wanted.iter().all(|w| rest.any(|v| v == w))
}

/// Finite numbers as JSON numbers, others as `null` (JSON has no infinity).
fn num(v: f64) -> Value {
    if v.is_finite() { json!(v) } else { Value::Null }
}

fn put_axes(m: &mut Map<String, Value>, prefix: &str, what: &str, e: [f64; 3]) {
    for (axis, v) in ["roll", "pitch", "yaw"].iter().zip(e) {
        m.insert(format!("{prefix}{what}_{axis}_deg"), num(v.to_degrees()));
    }
}

/// Identification of the run in the summary.
#[derive(Debug, Clone, Copy)]
pub struct RunId<'a> {
    /// Scenario name.
    pub scenario: &'a str,
    /// Noise seed.
    pub seed: u64,
    /// Whether the `[ci]` variant ran.
    pub ci: bool,
    /// Planned simulated duration \[s\].
    pub duration: f64,
}

/// The methods a mode flew: `law` (with `euler_sequence` for the Euler-angle law),
/// `estimator`, `actuation` and `thrusters`, by their scenario names.
fn put_profile(m: &mut Map<String, Value>, prefix: &str, p: &ModeProfile) {
    m.insert(format!("{prefix}law"), json!(p.law.name()));
    if let LawChoice::EulerAngle(sequence) = p.law {
        m.insert(format!("{prefix}euler_sequence"), json!(sequence.name()));
    }
    m.insert(format!("{prefix}estimator"), json!(p.source.name()));
    m.insert(format!("{prefix}actuation"), json!(p.actuation.name()));
    m.insert(format!("{prefix}thrusters"), json!(p.thrusters.name()));
}

/// Builds the summary object.
pub fn build(id: &RunId<'_>, record: &Record, criteria: &Criteria, exit: &ExitReason) -> Map<String, Value> {
    let mut m = Map::new();
    let complete = *exit == ExitReason::Completed;
    m.insert("schema_version".into(), json!(SUMMARY_SCHEMA_VERSION));
    m.insert("complete".into(), json!(complete));
    m.insert("exit_reason".into(), json!(exit.name()));
    m.insert("scenario".into(), json!(id.scenario));
    m.insert("seed".into(), json!(id.seed));
    m.insert("ci".into(), json!(id.ci));
    m.insert("planned_duration_s".into(), num(id.duration));
    m.insert("simulated_time_s".into(), num(record.time));
    m.insert("final_mode".into(), json!(record.mode));
    put_axes(&mut m, "", "final_error", record.final_error);
    put_axes(&mut m, "", "peak_pointing_error", record.peak_pointing_error.unwrap_or([f64::NAN; 3]));
    m.insert("final_rate_deg_s".into(), num(record.final_rate.to_degrees()));
    for (name, s) in &record.modes {
        m.insert(format!("mode.{name}.time_s"), num(s.time));
        put_axes(&mut m, &format!("mode.{name}."), "peak_error", s.peak_error.unwrap_or([f64::NAN; 3]));
        put_axes(&mut m, &format!("mode.{name}."), "final_error", s.final_error.unwrap_or([f64::NAN; 3]));
        put_profile(&mut m, &format!("mode.{name}."), &s.profile);
    }
    let transitions: Vec<Value> = record
        .transitions
        .iter()
        .map(|t| json!({"time_s": num(t.time), "from": t.from, "to": t.to, "reason": t.reason}))
        .collect();
    m.insert("transitions".into(), Value::Array(transitions));
    let faults: Vec<Value> = record
        .faults
        .iter()
        .map(|f| json!({"time_s": num(f.time), "name": f.name, "origin": f.origin, "reason": f.reason}))
        .collect();
    m.insert("faults_raised".into(), json!(faults.len()));
    m.insert("faults".into(), Value::Array(faults));
    m.insert("telecommands".into(), json!(record.telecommands));
    m.insert("peak_wheel_speed_rpm".into(), num(to_rpm(max_of(&record.peak_wheel_speed))));
    m.insert("peak_wheel_momentum_nms".into(), num(max_of(&record.peak_wheel_momentum)));
    for (i, (s, h)) in record.peak_wheel_speed.iter().zip(&record.peak_wheel_momentum).enumerate() {
        m.insert(format!("wheel.{i}.peak_speed_rpm"), num(to_rpm(*s)));
        m.insert(format!("wheel.{i}.peak_momentum_nms"), num(*h));
    }
    let a = &record.actuators;
    for (i, limited) in a.wheel_limited_time.iter().enumerate() {
        m.insert(format!("wheel.{i}.limited_time_s"), num(*limited));
    }
    for (i, (on, kg)) in a.thruster_on_time.iter().zip(&a.thruster_propellant).enumerate() {
        m.insert(format!("thruster.{i}.on_time_s"), num(*on));
        m.insert(format!("thruster.{i}.propellant_kg"), num(*kg));
    }
    m.insert("thruster_on_time_s".into(), num(a.total_on_time()));
    m.insert("spin_axis_travel_deg".into(), num(record.spin_axis_travel().to_degrees()));
    m.insert("engine.burn_time_s".into(), num(a.engine_burn));
    m.insert("engine.propellant_kg".into(), num(a.engine_propellant));
    m.insert("propellant_kg".into(), num(a.total_propellant()));
    let results = evaluate(criteria, record);
    let all = results.iter().all(|r| r.passed);
    for r in &results {
        m.insert(format!("pass.{}.value", r.name), r.value.clone());
        m.insert(format!("pass.{}.limit", r.name), r.limit.clone());
        m.insert(format!("pass.{}.verdict", r.name), json!(if r.passed { "pass" } else { "fail" }));
    }
    m.insert("passed".into(), json!(complete && all));
    m
}

/// Every scalar key a summary of a run with these `criteria`, `wheels` and `thrusters`
/// that enters only `modes` can hold, sorted: the columns of a campaign's table.
pub fn scalar_keys(criteria: &Criteria, wheels: usize, thrusters: usize, modes: &[&str]) -> Vec<String> {
    let mut record = Record::new(criteria.settle, criteria.pointing_after, thrusters);
    record.peak_wheel_speed = vec![0.0; wheels];
    record.peak_wheel_momentum = vec![0.0; wheels];
    for m in modes {
        record.modes.insert((*m).to_owned(), super::record::ModeStats::default());
    }
    let id = RunId { scenario: "", seed: 0, ci: false, duration: 0.0 };
    let summary = build(&id, &record, criteria, &ExitReason::Completed);
    summary.into_iter().filter(|(_, v)| !v.is_array() && !v.is_object()).map(|(k, _)| k).collect()
}

/// Whether the summary says the run passed.
pub fn passed(summary: &Map<String, Value>) -> bool {
    summary.get("passed") == Some(&Value::Bool(true))
}

/// Writes the summary ([`to_text`]) to `dir/name`, atomically (a reader sees the whole
/// file or none).
///
/// # Errors
/// The I/O error.
pub fn write(dir: &std::path::Path, name: &str, summary: &Map<String, Value>) -> std::io::Result<()> {
    crate::output::write_atomic(dir, name, to_text(summary).as_bytes())
}

/// The summary as pretty JSON with a trailing newline: the bytes of `summary.json`.
pub fn to_text(summary: &Map<String, Value>) -> String {
    // A map of JSON values with string keys always serialises.
    let mut text = serde_json::to_string_pretty(summary).unwrap_or_default();
    text.push('\n');
    text
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::record::Sample;

    fn record(err_deg: f64) -> Record {
        let mut r = Record::new(0.0, 5.0, 1);
        for i in 0..=10 {
            let e = if i < 5 { 10.0 } else { err_deg }.to_radians();
            r.sample(&Sample {
                time: f64::from(i),
                mode: "normal",
                profile: aocs_fsw::modes::ModeProfile::default(),
                target: [0.0, 0.0, 0.0, 1.0],
                attitude_error: [e, 0.0, 0.0],
                rate: 0.001,
                wheel_speed: &[100.0],
                wheel_momentum: &[1.0],
                spin_axis: [0.0, 0.0, 1.0],
            });
        }
        r
    }

    fn criteria() -> Criteria {
        Criteria {
            final_mode: Some("normal".into()),
            max_pointing_error: Some(0.5f64.to_radians()),
            pointing_after: 5.0,
            ..Criteria::default()
        }
    }

    fn id() -> RunId<'static> {
        RunId { scenario: "s", seed: 1, ci: false, duration: 10.0 }
    }

    #[test]
    fn criteria_hold_and_fail_by_value() {
        let ok = build(&id(), &record(0.1), &criteria(), &ExitReason::Completed);
        assert!(passed(&ok));
        assert_eq!(ok["pass.max_pointing_error_deg.verdict"], "pass");
        let value = ok["pass.max_pointing_error_deg.value"].as_f64().unwrap();
        assert!((value - 0.1).abs() < 1e-12, "{value}");
        let bad = build(&id(), &record(0.6), &criteria(), &ExitReason::Completed);
        assert!(!passed(&bad));
        assert_eq!(bad["pass.max_pointing_error_deg.verdict"], "fail");
        assert_eq!(bad["pass.final_mode.verdict"], "pass");
    }

    #[test]
    fn mode_sequence_holds_in_order_with_other_modes_between_and_fails_out_of_order() {
        use crate::report::record::Transition;
        let mut r = record(0.1);
        for (from, to) in [("rate_damping", "sun_acquisition"), ("sun_acquisition", "safe"), ("safe", "normal")] {
            r.transition(Transition { time: 1.0, from: from.into(), to: to.into(), reason: String::new() });
        }
        let check = |wanted: &[&str]| {
            let c = Criteria { mode_sequence: Some(wanted.iter().map(|m| (*m).to_owned()).collect()), ..criteria() };
            let s = build(&id(), &r, &c, &ExitReason::Completed);
            (s["pass.mode_sequence.verdict"] == "pass", s["pass.mode_sequence.value"].clone())
        };
        let (ok, visited) = check(&["rate_damping", "normal"]);
        assert!(ok);
        assert_eq!(visited, json!(["rate_damping", "sun_acquisition", "safe", "normal"]));
        assert!(!check(&["normal", "sun_acquisition"]).0, "out of order");
        assert!(!check(&["rate_damping", "fine_pointing"]).0, "never entered");
        assert!(!check(&["normal", "normal"]).0, "entered once only");
    }

    #[test]
    fn interrupted_run_is_incomplete_and_not_passed() {
        let s = build(&id(), &record(0.1), &criteria(), &ExitReason::Interrupted(Signal::Interrupt));
        assert_eq!(s["complete"], false);
        assert_eq!(s["exit_reason"], "interrupted");
        assert!(!passed(&s));
    }

    #[test]
    fn keys_are_flat_and_sorted_and_serialisation_is_stable() {
        let s = build(&id(), &record(0.1), &criteria(), &ExitReason::Completed);
        let keys: Vec<&String> = s.keys().collect();
        let mut sorted = keys.clone();
        sorted.sort();
        assert_eq!(keys, sorted);
        assert!(s.values().all(|v| !v.is_object()));
        assert_eq!(
            serde_json::to_string(&s).unwrap(),
            serde_json::to_string(&build(&id(), &record(0.1), &criteria(), &ExitReason::Completed)).unwrap()
        );
    }
}
