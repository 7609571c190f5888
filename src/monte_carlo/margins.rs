//! How far each run of a campaign stayed from its `[pass]` limits, and which runs came
//! closest: the worst runs of the report.
//!
//! The margin of a numeric criterion is the distance to its limit on the passing side,
//! relative to the limit: `(limit - value) / |limit|` for a `max_*` criterion and
//! `(value - limit) / |limit|` for a `min_*` one (absolute when the limit is 0), so 0.2
//! is 20 % of the limit to spare and a negative margin a violation. Relative margins
//! compare criteria of different units. A run's margin is its smallest one; a
//! criterion that failed with no number (a wrong final mode, a missed mode sequence, a
//! pointing window the run never reached) and an incomplete run count -∞.

use std::collections::BTreeSet;

use serde_json::Value;

use super::table::Row;

/// The `[pass]` criteria the rows evaluated (`pass.X.verdict`), sorted.
pub fn criteria(rows: &[(usize, Row)]) -> Vec<String> {
    let names: BTreeSet<&str> = rows
        .iter()
        .flat_map(|(_, r)| r.keys().filter_map(|k| k.strip_prefix("pass.")?.strip_suffix(".verdict")))
        .collect();
    names.into_iter().map(str::to_owned).collect()
}

/// The value of criterion `name` in `row`, if a number.
pub fn value(row: &Row, name: &str) -> Option<f64> {
    row.get(&format!("pass.{name}.value")).and_then(Value::as_f64)
}

/// The limit of criterion `name` in `row`, if a number.
pub fn limit(row: &Row, name: &str) -> Option<f64> {
    row.get(&format!("pass.{name}.limit")).and_then(Value::as_f64)
}

/// Whether `row` failed criterion `name`.
pub fn failed(row: &Row, name: &str) -> bool {
    row.get(&format!("pass.{name}.verdict")).and_then(Value::as_str) == Some("fail")
}

/// The margin of criterion `name` in `row` (see the module): `None` for a criterion
/// with no numeric limit that held, -∞ for one that failed with no number.
pub fn margin(row: &Row, name: &str) -> Option<f64> {
    let Some(l) = limit(row, name) else { return failed(row, name).then_some(f64::NEG_INFINITY) };
    let Some(v) = value(row, name) else { return failed(row, name).then_some(f64::NEG_INFINITY) };
    let scale = if l == 0.0 { 1.0 } else { l.abs() };
    Some(if name.starts_with("min_") { v - l } else { l - v } / scale)
}

/// A run's margin and the criterion that sets it.
#[derive(Debug, Clone, PartialEq)]
pub struct RunMargin {
    /// Run index.
    pub run: usize,
    /// Its smallest margin (+∞ when no criterion has one).
    pub margin: f64,
    /// The criterion of that margin (`complete` for a run that did not complete).
    pub criterion: String,
}

/// The margin of run `run` (see the module).
pub fn run_margin(run: usize, row: &Row, names: &[String]) -> RunMargin {
    if row.get("complete") != Some(&Value::Bool(true)) {
        return RunMargin { run, margin: f64::NEG_INFINITY, criterion: "complete".to_owned() };
    }
    let smallest = names.iter().filter_map(|n| margin(row, n).map(|m| (m, n))).min_by(|a, b| a.0.total_cmp(&b.0));
    let (margin, criterion) = smallest.map_or((f64::INFINITY, String::new()), |(m, n)| (m, n.clone()));
    RunMargin { run, margin, criterion }
}

/// The `n` runs of smallest margin, smallest first (ties by run index).
pub fn worst(rows: &[(usize, Row)], n: usize) -> Vec<RunMargin> {
    let names = criteria(rows);
    let mut all: Vec<RunMargin> = rows.iter().map(|(k, r)| run_margin(*k, r, &names)).collect();
    all.sort_by(|a, b| a.margin.total_cmp(&b.margin).then(a.run.cmp(&b.run)));
    all.truncate(n);
    all
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn row(v: Value) -> Row {
        serde_json::from_value(v).unwrap()
    }

    #[test]
    fn margins_are_relative_to_the_limit_and_the_smallest_ranks_the_run() {
        let a = row(json!({"complete": true,
            "pass.max_pointing_error_deg.value": 0.04, "pass.max_pointing_error_deg.limit": 0.05,
            "pass.max_pointing_error_deg.verdict": "pass",
            "pass.max_wheel_speed_rpm.value": 1200.0, "pass.max_wheel_speed_rpm.limit": 4800.0,
            "pass.max_wheel_speed_rpm.verdict": "pass",
            "pass.final_mode.value": "fine_pointing", "pass.final_mode.limit": "fine_pointing",
            "pass.final_mode.verdict": "pass"}));
        assert!((margin(&a, "max_pointing_error_deg").unwrap() - 0.2).abs() < 1e-12);
        assert!((margin(&a, "max_wheel_speed_rpm").unwrap() - 0.75).abs() < 1e-12);
        assert_eq!(margin(&a, "final_mode"), None);
        let travel = row(json!({"pass.min_spin_axis_travel_deg.value": 9.0,
            "pass.min_spin_axis_travel_deg.limit": 10.0, "pass.min_spin_axis_travel_deg.verdict": "fail"}));
        assert!((margin(&travel, "min_spin_axis_travel_deg").unwrap() + 0.1).abs() < 1e-12);
        let mut b = a.clone();
        b.insert("pass.max_pointing_error_deg.value".into(), json!(0.06));
        b.insert("pass.max_pointing_error_deg.verdict".into(), json!("fail"));
        let mut c = a.clone();
        c.insert("pass.final_mode.verdict".into(), json!("fail"));
        let mut d = a.clone();
        d.insert("pass.max_pointing_error_deg.value".into(), Value::Null);
        d.insert("pass.max_pointing_error_deg.verdict".into(), json!("fail"));
        let mut e = a.clone();
        e.insert("complete".into(), json!(false));
        let rows = vec![(0, a), (1, b), (2, c), (3, d), (4, e)];
        let w = worst(&rows, 4);
        let order: Vec<(usize, &str)> = w.iter().map(|m| (m.run, m.criterion.as_str())).collect();
        assert_eq!(
            order,
            [(2, "final_mode"), (3, "max_pointing_error_deg"), (4, "complete"), (1, "max_pointing_error_deg")]
        );
        assert!((w[3].margin + 0.2).abs() < 1e-12);
    }
}
