//! The results block `aocs run` ends with on stderr: how the run ended, each `[pass]`
//! criterion with its value, limit and verdict, the key figures and the files written.
//! Everything in it is read from the summary object, so the block and `summary.json`
//! (and `--json`) never disagree.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde_json::{Map, Value};

/// Width of the name column.
const NAME: usize = 26;

/// Significant digits of a number in the block.
const DIGITS: i32 = 4;

/// A number rounded to [`DIGITS`] significant digits, without trailing zeros (no
/// exponent for the magnitudes a run reports).
fn number(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let decimals = (DIGITS - 1 - v.abs().log10().floor() as i32).max(0) as usize;
    let fixed = format!("{v:.decimals$}");
    if fixed.contains('.') { fixed.trim_end_matches('0').trim_end_matches('.').to_owned() } else { fixed }
}

/// A summary value as a person reads it: numbers rounded, strings bare, lists joined.
fn text(v: &Value) -> String {
    match v {
        Value::Null => "-".to_owned(),
        Value::String(s) => s.clone(),
        Value::Number(n) => n.as_f64().map_or_else(|| n.to_string(), number),
        Value::Array(items) => items.iter().map(text).collect::<Vec<_>>().join(" > "),
        other => other.to_string(),
    }
}

/// The largest of the `{prefix}_{roll,pitch,yaw}_deg` values of `summary`, if any is a
/// number.
fn largest_axis(summary: &Map<String, Value>, prefix: &str) -> Option<f64> {
    ["roll", "pitch", "yaw"]
        .iter()
        .filter_map(|axis| summary.get(&format!("{prefix}_{axis}_deg")).and_then(Value::as_f64))
        .map(f64::abs)
        .reduce(f64::max)
}

/// The `[pass]` criteria of `summary`, by name, in key order.
fn criteria(summary: &Map<String, Value>) -> impl Iterator<Item = &str> {
    summary.keys().filter_map(|k| k.strip_prefix("pass.")?.strip_suffix(".verdict"))
}

/// What the block shows besides the summary: where the pointing window starts and
/// which files were written.
#[derive(Debug, Clone, Copy)]
pub struct Context<'a> {
    /// Start of the pointing window (`[pass] pointing_after_s`) \[s\].
    pub pointing_after: f64,
    /// The output directory.
    pub dir: &'a Path,
    /// The files written in it.
    pub files: &'a [PathBuf],
}

/// The results block of `summary`, several lines.
pub fn block(summary: &Map<String, Value>, context: &Context<'_>) -> String {
    let get = |k: &str| summary.get(k).unwrap_or(&Value::Null);
    let ci = if get("ci") == &Value::Bool(true) { " [ci]" } else { "" };
    let verdict = if crate::report::summary::passed(summary) { "PASS" } else { "FAIL" };
    let mut out = String::new();
    let mut line = |name: &str, value: String| {
        let _ = writeln!(out, "  {name:<NAME$} {value}");
    };
    line(
        "run",
        format!(
            "{}{ci}, seed {}: {}, {} of {} s simulated",
            text(get("scenario")),
            text(get("seed")),
            text(get("exit_reason")),
            text(get("simulated_time_s")),
            text(get("planned_duration_s"))
        ),
    );
    for name in criteria(summary) {
        let at = |what: &str| text(get(&format!("pass.{name}.{what}")));
        line(name, format!("{}  (limit {})  {}", at("value"), at("limit"), at("verdict")));
    }
    line("final mode", text(get("final_mode")));
    let pointing = largest_axis(summary, "peak_pointing_error").map_or_else(|| "-".to_owned(), number);
    line("peak pointing error", format!("{pointing} deg (after {} s)", number(context.pointing_after)));
    line("peak wheel speed", format!("{} rpm", text(get("peak_wheel_speed_rpm"))));
    line("propellant", format!("{} kg", text(get("propellant_kg"))));
    line("output", context.dir.display().to_string());
    for file in context.files {
        line("", file.display().to_string());
    }
    format!("results\n{out}{verdict}")
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn numbers_keep_four_significant_digits() {
        assert_eq!(number(4123.46), "4123");
        assert_eq!(number(0.012_345_6), "0.01235");
        assert_eq!(number(1500.0), "1500");
        assert_eq!(number(0.0), "0");
        assert_eq!(number(-0.25), "-0.25");
    }

    #[test]
    fn block_lists_criteria_figures_and_files() {
        let summary: Map<String, Value> = serde_json::from_value(json!({
            "ci": true, "scenario": "s", "seed": 7, "exit_reason": "completed", "passed": false,
            "simulated_time_s": 10.0, "planned_duration_s": 10.0, "final_mode": "normal",
            "peak_pointing_error_roll_deg": -0.2, "peak_pointing_error_pitch_deg": 0.1,
            "peak_pointing_error_yaw_deg": null, "peak_wheel_speed_rpm": 4000.0, "propellant_kg": 0.0,
            "pass.final_mode.value": "normal", "pass.final_mode.limit": "normal", "pass.final_mode.verdict": "pass",
            "pass.max_wheel_speed_rpm.value": 4000.0, "pass.max_wheel_speed_rpm.limit": 3000.0,
            "pass.max_wheel_speed_rpm.verdict": "fail",
        }))
        .unwrap();
        let files = [PathBuf::from("d/run.mcap")];
        let text = block(&summary, &Context { pointing_after: 5.0, dir: Path::new("d"), files: &files });
        assert!(text.contains("s [ci], seed 7: completed, 10 of 10 s simulated"), "{text}");
        assert!(text.contains("max_wheel_speed_rpm        4000  (limit 3000)  fail"), "{text}");
        assert!(text.contains("peak pointing error        0.2 deg (after 5 s)"), "{text}");
        assert!(text.contains("d/run.mcap"), "{text}");
        assert!(text.ends_with("\nFAIL"), "{text}");
    }
}
