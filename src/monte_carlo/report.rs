//! `report.html`: the campaign's pass rates with their 95 % confidence intervals, its
//! worst runs with the command that replays each, the histogram of every numeric
//! `[pass]` metric against its limit, and each drawn quantity against the criterion it
//! moves most (Spearman's rank correlation).
//!
//! One self-contained HTML file, the charts inline SVG, no script and no external
//! file: it opens offline in any browser and travels as one attachment; the same data
//! as numbers are in `runs.csv` and `campaign.json`.

use std::fmt::Write as _;

use super::charts::{self, Axis};
use super::margins::{self, RunMargin};
use super::rank_correlation::spearman;
use super::table::{PassCount, Row};

/// How many worst runs the report lists.
pub const WORST_RUNS: usize = 10;

/// What the report is about.
#[derive(Clone)]
#[allow(missing_debug_implementations)] // holds the replay command's closure
pub struct Context<'a> {
    /// Title: the scenario, its variant and seed.
    pub title: String,
    /// The campaign's rows (run index, row), in run order.
    pub rows: &'a [(usize, Row)],
    /// The drawn-value columns.
    pub drawn: &'a [String],
    /// Whole-run pass count and per criterion.
    pub passes: &'a (PassCount, Vec<(String, PassCount)>),
    /// The worst runs, smallest margin first.
    pub worst: &'a [RunMargin],
    /// The command replaying run K.
    pub replay: &'a dyn Fn(usize) -> String,
}

/// HTML text with `&`, `<`, `>` and `"` escaped.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// A rate and its interval in percent, e.g. `97.5 % (94.3 - 98.9 %)`.
pub fn rate_text(c: PassCount) -> String {
    let ci =
        c.ci95().map_or_else(String::new, |(lo, hi)| format!(" (95 % CI {:.1} - {:.1} %)", 100.0 * lo, 100.0 * hi));
    format!("{:.1} %{ci}", 100.0 * c.rate())
}

/// The numeric criteria: those with a numeric limit in some row.
fn numeric_criteria(rows: &[(usize, Row)]) -> Vec<String> {
    margins::criteria(rows).into_iter().filter(|n| rows.iter().any(|(_, r)| margins::limit(r, n).is_some())).collect()
}

/// The column `name` of every row, `None` where absent or not a number.
fn column(rows: &[(usize, Row)], name: &str) -> Vec<Option<f64>> {
    rows.iter().map(|(_, r)| r.get(name).and_then(serde_json::Value::as_f64)).collect()
}

/// The pairs (drawn, criterion value) of the runs with both, and whether each failed.
fn pairs(rows: &[(usize, Row)], drawn: &str, criterion: &str) -> (Vec<(f64, f64)>, Vec<bool>) {
    let x = column(rows, drawn);
    rows.iter()
        .zip(x)
        .filter_map(|((_, r), x)| Some(((x?, margins::value(r, criterion)?), margins::failed(r, criterion))))
        .unzip()
}

fn pass_table(out: &mut String, passes: &(PassCount, Vec<(String, PassCount)>)) {
    out.push_str("<h2>Pass rates</h2>\n<table>\n<tr><th>criterion</th><th>held</th><th>runs</th><th>rate (95 % Wilson score interval)</th></tr>\n");
    let all = std::iter::once(("every criterion (passed)", passes.0));
    for (name, c) in all.chain(passes.1.iter().map(|(n, c)| (n.as_str(), *c))) {
        let _ = writeln!(
            out,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(name),
            c.hits,
            c.runs,
            rate_text(c)
        );
    }
    out.push_str("</table>\n");
}

fn worst_table(out: &mut String, cx: &Context<'_>) {
    let _ = writeln!(
        out,
        "<h2>Worst {} runs</h2>\n<p>A criterion's margin is its distance to the limit on the passing side \
         relative to the limit, (limit - value) / |limit| for max_*, (value - limit) / |limit| for min_*: \
         0.2 leaves 20 % of the limit, below 0 is a violation. A run's margin is its smallest; a criterion \
         failed with no number (mode, sequence, a window never reached) or an incomplete run is -inf. \
         Each command rewrites that run alone with its MCAP log and summary.</p>",
        cx.worst.len()
    );
    out.push_str("<table>\n<tr><th>#</th><th>run</th><th>margin</th><th>set by</th><th>replay</th></tr>\n");
    for (i, w) in cx.worst.iter().enumerate() {
        let _ = writeln!(
            out,
            "<tr><td>{}</td><td>{}</td><td>{:.4}</td><td>{}</td><td><code>{}</code></td></tr>",
            i + 1,
            w.run,
            w.margin,
            esc(&w.criterion),
            esc(&(cx.replay)(w.run))
        );
    }
    out.push_str("</table>\n");
}

fn histograms(out: &mut String, cx: &Context<'_>, numeric: &[String]) -> Result<(), String> {
    out.push_str(
        "<h2>Pass metrics against their limits</h2>\n<p>Red line: the limit; a criterion with no number \
         shows its runs per outcome, red where it fails.</p>\n<div class=\"grid\">\n",
    );
    for name in numeric {
        let values: Vec<f64> = cx.rows.iter().filter_map(|(_, r)| margins::value(r, name)).collect();
        let limit = cx.rows.iter().find_map(|(_, r)| margins::limit(r, name));
        let missing = cx.rows.len() - values.len();
        let title = format!("{name} ({} runs, {missing} with no value)", values.len());
        let label = format!("pass.{name}.value");
        let svg = charts::metric_histogram(&title, Axis { label: &label, values: &values }, limit)?;
        let _ = writeln!(out, "<figure id=\"histogram-{}\">{svg}</figure>", esc(name));
    }
    for name in margins::criteria(cx.rows).iter().filter(|n| !numeric.contains(n)) {
        let required = cx.rows.iter().find_map(|(_, r)| r.get(&format!("pass.{name}.limit"))?.as_str());
        let title = required.map_or_else(|| name.clone(), |l| format!("{name} (limit {l})"));
        let svg = charts::outcome_bars(&title, &format!("pass.{name}.value"), &outcomes(cx.rows, name))?;
        let _ = writeln!(out, "<figure id=\"histogram-{}\">{svg}</figure>", esc(name));
    }
    out.push_str("</div>\n");
    Ok(())
}

/// The outcomes of criterion `name` with no number: its value where a string (a final
/// mode), else its verdict (a mode sequence), with the runs of each and whether it failed.
fn outcomes(rows: &[(usize, Row)], name: &str) -> Vec<(String, usize, bool)> {
    let mut counts = std::collections::BTreeMap::<String, (usize, bool)>::new();
    for (_, r) in rows {
        let verdict = r.get(&format!("pass.{name}.verdict")).and_then(serde_json::Value::as_str);
        let Some(verdict) = verdict else { continue };
        let value = r.get(&format!("pass.{name}.value")).and_then(serde_json::Value::as_str).unwrap_or(verdict);
        let entry = counts.entry(value.to_owned()).or_default();
        *entry = (entry.0 + 1, entry.1 || verdict == "fail");
    }
    counts.into_iter().map(|(k, (n, f))| (k, n, f)).collect()
}

/// Spearman's rho of every drawn quantity (rows) against every numeric criterion.
fn correlations(cx: &Context<'_>, numeric: &[String]) -> Vec<Vec<Option<f64>>> {
    cx.drawn.iter().map(|d| numeric.iter().map(|c| spearman(&pairs(cx.rows, d, c).0)).collect()).collect()
}

fn rho_text(rho: Option<f64>) -> String {
    rho.map_or_else(|| "n/a".to_owned(), |r| format!("{r:+.3}"))
}

fn sensitivity(out: &mut String, cx: &Context<'_>, numeric: &[String]) -> Result<(), String> {
    out.push_str(
        "<h2>Sensitivity</h2>\n<p>Spearman's rank correlation rho of each drawn quantity with each numeric \
         criterion's value over the runs (n/a: constant); each drawn quantity is plotted against the \
         criterion of largest |rho|, runs that failed it in red, its limit the red line.</p>\n",
    );
    let rho = correlations(cx, numeric);
    out.push_str("<table>\n<tr><th>drawn</th>");
    for c in numeric {
        let _ = write!(out, "<th>{}</th>", esc(c));
    }
    out.push_str("</tr>\n");
    for (d, row) in cx.drawn.iter().zip(&rho) {
        let cells: String = row.iter().map(|r| format!("<td>{}</td>", rho_text(*r))).collect();
        let _ = writeln!(out, "<tr><td>{}</td>{cells}</tr>", esc(d));
    }
    out.push_str("</table>\n<div class=\"grid\">\n");
    for (d, row) in cx.drawn.iter().zip(&rho) {
        let strongest = row.iter().enumerate().max_by(|a, b| {
            let key = |r: &Option<f64>| r.map_or(-1.0, f64::abs);
            key(a.1).total_cmp(&key(b.1)).then(b.0.cmp(&a.0))
        });
        let Some((i, r)) = strongest else { continue };
        let c = &numeric[i];
        let (points, failed) = pairs(cx.rows, d, c);
        let (x, y): (Vec<f64>, Vec<f64>) = points.into_iter().unzip();
        let limit = cx.rows.iter().find_map(|(_, row)| margins::limit(row, c));
        let title = format!("{c}: Spearman rho = {}", rho_text(*r));
        let label = format!("pass.{c}.value");
        let svg =
            charts::scatter(&title, Axis { label: d, values: &x }, Axis { label: &label, values: &y }, &failed, limit)?;
        let _ = writeln!(out, "<figure id=\"scatter-{}\">{svg}</figure>", esc(d));
    }
    out.push_str("</div>\n");
    Ok(())
}

const STYLE: &str = "body{font-family:sans-serif;margin:2em;max-width:1240px}table{border-collapse:collapse;margin:1em 0}\
td,th{border:1px solid #ccc;padding:2px 8px;text-align:left}code{font-size:90%}\
.grid{display:flex;flex-wrap:wrap;gap:8px}figure{margin:0}";

/// The report's HTML document.
///
/// # Errors
/// A chart that could not be drawn.
pub fn html(cx: &Context<'_>) -> Result<String, String> {
    let mut out = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>{t}</title><style>{STYLE}</style></head>\n<body>\n<h1>{t}</h1>\n<p>{} runs.</p>\n",
        cx.rows.len(),
        t = esc(&cx.title)
    );
    let numeric = numeric_criteria(cx.rows);
    pass_table(&mut out, cx.passes);
    worst_table(&mut out, cx);
    histograms(&mut out, cx, &numeric)?;
    sensitivity(&mut out, cx, &numeric)?;
    out.push_str("</body>\n</html>\n");
    Ok(out)
}
