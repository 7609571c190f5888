//! The campaign's tables: one summary row per run (`runs.csv`, the flat summary keys as
//! columns), percentile statistics of every numeric column (`stats.csv`), and the pass
//! rates of the whole run and of each `[pass]` criterion.

use std::collections::BTreeSet;
use std::fmt::Write as _;

use serde_json::{Map, Value};

/// One run's summary.
pub type Row = Map<String, Value>;

/// The percentiles of `stats.csv` [%].
pub const PERCENTILES: [f64; 7] = [1.0, 5.0, 25.0, 50.0, 75.0, 95.0, 99.0];

/// A CSV cell: numbers in JSON's shortest exact form, strings quoted when needed,
/// absent or null values empty.
pub fn cell(v: Option<&Value>) -> String {
    match v {
        None | Some(Value::Null) => String::new(),
        Some(Value::String(s)) if s.contains([',', '"', '\n']) => format!("\"{}\"", s.replace('"', "\"\"")),
        Some(Value::String(s)) => s.clone(),
        Some(other) => other.to_string(),
    }
}

/// The CSV line of run `index`.
pub fn line(columns: &[String], index: usize, row: &Row) -> String {
    columns.iter().map(|c| if c == "run" { index.to_string() } else { cell(row.get(c)) }).collect::<Vec<_>>().join(",")
}

/// Splits a CSV line written by [`line`] into its cells (quoted cells may hold commas
/// and doubled quotes); the cells come back quoted as they were written.
fn split(line: &str) -> Vec<String> {
    let (mut cells, mut cur, mut quoted) = (Vec::new(), String::new(), false);
    for c in line.chars() {
        match c {
            '"' => {
                quoted = !quoted;
                cur.push(c);
            }
            ',' if !quoted => cells.push(std::mem::take(&mut cur)),
            _ => cur.push(c),
        }
    }
    cells.push(cur);
    cells
}

/// The value of a cell written by [`cell`]: empty is absent, `true`/`false` and JSON
/// numbers are themselves, anything else a string (unquoted).
fn value(cell: &str) -> Option<Value> {
    match cell {
        "" => None,
        "true" => Some(Value::Bool(true)),
        "false" => Some(Value::Bool(false)),
        _ => match serde_json::from_str::<Value>(cell) {
            Ok(v @ Value::Number(_)) => Some(v),
            _ => {
                let unquoted =
                    cell.strip_prefix('"').and_then(|c| c.strip_suffix('"')).map(|c| c.replace("\"\"", "\""));
                Some(Value::String(unquoted.unwrap_or_else(|| cell.to_owned())))
            }
        },
    }
}

/// The runs of a campaign as `runs.csv` holds them: fixed columns (`run` first), one
/// line of cells per finished run, kept in run order whatever the order they finished
/// in, so a campaign resumed from its file ends with the same bytes as one never
/// interrupted.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Table {
    columns: Vec<String>,
    lines: std::collections::BTreeMap<usize, String>,
}

impl Table {
    /// An empty table of `columns` (after `run`).
    pub fn new(columns: Vec<String>) -> Self {
        Self { columns: std::iter::once("run".to_owned()).chain(columns).collect(), lines: Default::default() }
    }

    /// The header line.
    pub fn header(&self) -> String {
        self.columns.join(",")
    }

    /// Adds run `index` and returns its line.
    pub fn insert(&mut self, index: usize, row: &Row) -> String {
        let l = line(&self.columns, index, row);
        self.lines.insert(index, l.clone());
        l
    }

    /// The table in `text` (a `runs.csv`), which must have `header`.
    ///
    /// # Errors
    /// Another header, or a line that does not start with a run index.
    pub fn parse(text: &str, header: &str) -> Result<Self, String> {
        let mut lines = text.lines();
        let found = lines.next().unwrap_or("");
        if found != header {
            return Err("its header is not this campaign's (another scenario, criteria or mode set)".to_owned());
        }
        let columns: Vec<String> = header.split(',').map(str::to_owned).collect();
        let mut table = Self { columns, lines: Default::default() };
        for l in lines.filter(|l| !l.is_empty()) {
            let index = l.split(',').next().and_then(|i| i.parse().ok()).ok_or_else(|| format!("bad line {l:?}"))?;
            table.lines.insert(index, l.to_owned());
        }
        Ok(table)
    }

    /// Whether run `index` is in the table.
    pub fn contains(&self, index: usize) -> bool {
        self.lines.contains_key(&index)
    }

    /// Runs in the table.
    pub fn len(&self) -> usize {
        self.lines.len()
    }

    /// Whether the table has no run.
    pub fn is_empty(&self) -> bool {
        self.lines.is_empty()
    }

    /// `runs.csv`: the header and one line per run, in run order.
    pub fn to_csv(&self) -> String {
        let mut out = self.header();
        out.push('\n');
        for l in self.lines.values() {
            out.push_str(l);
            out.push('\n');
        }
        out
    }

    /// The rows, read back from the cells: (run index, scalar summary).
    pub fn rows(&self) -> Vec<(usize, Row)> {
        self.lines
            .iter()
            .map(|(k, l)| {
                let row = self.columns.iter().zip(split(l)).filter_map(|(c, v)| value(&v).map(|v| (c.clone(), v)));
                (*k, row.filter(|(c, _)| c != "run").collect())
            })
            .collect()
    }
}

/// The columns of `rows`: `run`, then every key whose value is not an array or an
/// object in some row, sorted.
fn columns(rows: &[Row]) -> Vec<String> {
    let keys: BTreeSet<&String> =
        rows.iter().flat_map(|r| r.iter().filter(|(_, v)| !v.is_array() && !v.is_object()).map(|(k, _)| k)).collect();
    std::iter::once("run".to_owned()).chain(keys.into_iter().cloned()).collect()
}

/// The `p`-th percentile [%] of sorted `x`, interpolated linearly between closest ranks
/// (Hyndman and Fan's definition 7, numpy's default).
pub fn percentile(sorted: &[f64], p: f64) -> f64 {
    let Some(last) = sorted.len().checked_sub(1) else { return f64::NAN };
    #[allow(clippy::cast_precision_loss)]
    let h = p / 100.0 * last as f64;
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let lo = (h.floor() as usize).min(last);
    let (a, b) = (sorted.get(lo).copied().unwrap_or(f64::NAN), sorted.get(lo + 1).copied());
    b.map_or(a, |b| a + (h - lo as f64) * (b - a))
}

/// Statistics of one numeric column.
#[derive(Debug, Clone, PartialEq)]
pub struct Stats {
    /// Runs with a number in the column.
    pub count: usize,
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation (n - 1).
    pub std: f64,
    /// Smallest value.
    pub min: f64,
    /// [`PERCENTILES`], in order.
    pub percentiles: [f64; 7],
    /// Largest value.
    pub max: f64,
}

/// The statistics of `values` (any order), or `None` when empty.
pub fn stats(values: &[f64]) -> Option<Stats> {
    let mut x = values.to_vec();
    x.sort_by(f64::total_cmp);
    let (min, max) = (*x.first()?, *x.last()?);
    #[allow(clippy::cast_precision_loss)]
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let var = if x.len() > 1 { x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0) } else { 0.0 };
    Some(Stats { count: x.len(), mean, std: var.sqrt(), min, percentiles: PERCENTILES.map(|p| percentile(&x, p)), max })
}

/// `stats.csv`: one line per numeric column of `rows`.
pub fn stats_csv(rows: &[(usize, Row)]) -> String {
    let plain: Vec<Row> = rows.iter().map(|(_, r)| r.clone()).collect();
    let mut out = String::from("metric,count,mean,std,min");
    for p in PERCENTILES {
        let _ = write!(out, ",p{p}");
    }
    out.push_str(",max\n");
    for col in columns(&plain).iter().filter(|c| *c != "run") {
        let values: Vec<f64> = plain.iter().filter_map(|r| r.get(col).and_then(Value::as_f64)).collect();
        let numeric = plain.iter().any(|r| r.get(col).is_some_and(Value::is_number));
        let Some(s) = stats(&values).filter(|_| numeric) else { continue };
        let _ = write!(out, "{col},{},{},{},{}", s.count, num(s.mean), num(s.std), num(s.min));
        for p in s.percentiles {
            let _ = write!(out, ",{}", num(p));
        }
        let _ = writeln!(out, ",{}", num(s.max));
    }
    out
}

fn num(v: f64) -> String {
    cell(serde_json::Number::from_f64(v).map(Value::Number).as_ref())
}

/// How many runs held a criterion, of how many that evaluated it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PassCount {
    /// Runs that held it.
    pub hits: usize,
    /// Runs that evaluated it.
    pub runs: usize,
}

impl PassCount {
    /// The fraction that held it (NaN for no run).
    pub fn rate(self) -> f64 {
        #[allow(clippy::cast_precision_loss)]
        if self.runs == 0 { f64::NAN } else { self.hits as f64 / self.runs as f64 }
    }

    /// The 95 % Wilson score interval of the rate ([`super::confidence::wilson`]).
    pub fn ci95(self) -> Option<(f64, f64)> {
        super::confidence::wilson(self.hits, self.runs, super::confidence::Z_95)
    }
}

/// The runs of `rows` whose `passed` is true, and per criterion (`pass.X.verdict`) the
/// runs where it held, among runs that evaluated it.
pub fn pass_counts(rows: &[Row]) -> (PassCount, Vec<(String, PassCount)>) {
    let passed = rows.iter().filter(|r| r.get("passed") == Some(&Value::Bool(true))).count();
    let criteria: BTreeSet<&String> = rows.iter().flat_map(|r| r.keys().filter(|k| k.ends_with(".verdict"))).collect();
    let per = criteria
        .into_iter()
        .map(|k| {
            let verdicts: Vec<&Value> = rows.iter().filter_map(|r| r.get(k)).collect();
            let hits = verdicts.iter().filter(|v| v.as_str() == Some("pass")).count();
            let name = k.trim_start_matches("pass.").trim_end_matches(".verdict").to_owned();
            (name, PassCount { hits, runs: verdicts.len() })
        })
        .collect();
    (PassCount { hits: passed, runs: rows.len() }, per)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn percentiles_interpolate_between_ranks() {
        let x = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert_eq!(percentile(&x, 50.0), 3.0);
        assert_eq!(percentile(&x, 0.0), 1.0);
        assert_eq!(percentile(&x, 100.0), 5.0);
        assert!((percentile(&x, 95.0) - 4.8).abs() < 1e-12);
        assert_eq!(percentile(&[7.0], 25.0), 7.0);
        assert!(percentile(&[], 50.0).is_nan());
        let s = stats(&[2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]).unwrap();
        assert_eq!((s.mean, s.min, s.max, s.count), (5.0, 2.0, 9.0, 8));
        assert!((s.std - (32.0f64 / 7.0).sqrt()).abs() < 1e-12);
    }

    #[test]
    fn rows_become_csv_lines_in_run_order_and_read_back() {
        let a: Row = serde_json::from_value(json!({"passed": true, "x_deg": 0.5, "mode": "a,b", "t": [1]})).unwrap();
        let b: Row = serde_json::from_value(json!({"passed": false, "x_deg": null, "y": 2})).unwrap();
        let columns = ["mode", "passed", "x_deg", "y"].map(str::to_owned).to_vec();
        let mut table = Table::new(columns);
        assert_eq!(table.insert(1, &b), "1,,false,,2");
        assert_eq!(table.insert(0, &a), "0,\"a,b\",true,0.5,");
        let csv = table.to_csv();
        assert_eq!(csv, "run,mode,passed,x_deg,y\n0,\"a,b\",true,0.5,\n1,,false,,2\n");
        let back = Table::parse(&csv, &table.header()).unwrap();
        assert_eq!(back, table);
        let rows = back.rows();
        assert_eq!(rows[0].1["mode"], "a,b");
        assert_eq!(rows[0].1["x_deg"], 0.5);
        assert!(!rows[1].1.contains_key("x_deg"));
        let plain: Vec<Row> = rows.into_iter().map(|(_, r)| r).collect();
        assert_eq!(pass_counts(&plain).0, PassCount { hits: 1, runs: 2 });
        assert!(Table::parse(&csv, "run,other").is_err());
    }
}
