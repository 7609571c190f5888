//! The campaign report's charts, SVG on plotters' backend with the single-run plots'
//! helpers ([`crate::report::plots::chart`]): the histogram of a `[pass]` metric over
//! the runs with its limit (or its runs per outcome when it has no number), and a drawn quantity against a criterion, run by run.

use std::ops::Range;

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::report::plots::chart::{err, linear_range};
use crate::report::plots::data::Series;

/// Chart size \[px\]: two side by side fill a 1200 px page.
const SIZE: (u32, u32) = (580, 380);
/// Bars and points of runs that held the criterion.
const PASS: RGBColor = RGBColor(31, 119, 180);
/// Points of runs that failed it, and the limit.
const FAIL: RGBColor = RGBColor(214, 39, 40);

/// One axis of a chart: its label and the values on it.
#[derive(Debug, Clone, Copy)]
pub struct Axis<'a> {
    /// Label with the unit, e.g. `pass.max_pointing_error_deg.value`.
    pub label: &'a str,
    /// Values.
    pub values: &'a [f64],
}

/// The bins of a histogram of `values` over `range`: `ceil(sqrt(n))` of them, 5 to 50.
fn bin_count(n: usize) -> usize {
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss, clippy::cast_precision_loss)]
    let b = (n as f64).sqrt().ceil() as usize;
    b.clamp(5, 50)
}

/// How many of `values` fall in each of `bins` equal bins of `range` (the last bin
/// holds its upper edge).
pub fn histogram(values: &[f64], range: &Range<f64>, bins: usize) -> Vec<usize> {
    let mut counts = vec![0; bins];
    let width = (range.end - range.start) / bins as f64;
    for v in values.iter().filter(|v| range.contains(v) || **v == range.end) {
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let i = (((v - range.start) / width) as usize).min(bins - 1);
        counts[i] += 1;
    }
    counts
}

/// A range holding `values` and `also` (the limit), 5 % margin, never empty.
fn range_with(values: &[f64], also: Option<f64>) -> Range<f64> {
    let points = values.iter().chain(also.as_ref()).map(|v| (0.0, *v)).collect();
    linear_range(&[Series { points, ..Series::default() }])
}

/// The chart type every report chart draws on.
type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// An SVG chart of `title` over `x` and `y` (value labels `y_area` px wide), drawn by
/// `draw` (mesh and series).
fn svg_chart<F>(title: &str, x: Range<f64>, y: Range<f64>, y_area: u32, draw: F) -> Result<String, String>
where
    F: FnOnce(&mut Chart<'_, '_>) -> Result<(), String>,
{
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 16))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(y_area)
            .build_cartesian_2d(x, y)
            .map_err(err)?;
        draw(&mut chart)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

/// The histogram of `metric` over the runs, binned over the values' range, the limit
/// drawn as a vertical line.
///
/// # Errors
/// A plotters layout or drawing failure.
pub fn metric_histogram(title: &str, metric: Axis<'_>, limit: Option<f64>) -> Result<String, String> {
    let (x, binned) = (range_with(metric.values, limit), range_with(metric.values, None));
    let bins = bin_count(metric.values.len());
    let counts = histogram(metric.values, &binned, bins);
    let top = counts.iter().copied().max().unwrap_or(0).max(1);
    #[allow(clippy::cast_precision_loss)]
    let height = top as f64 * 1.1;
    svg_chart(title, x, 0.0..height, 50, |chart| {
        chart.configure_mesh().x_desc(metric.label).y_desc("runs").draw().map_err(err)?;
        let width = (binned.end - binned.start) / bins as f64;
        #[allow(clippy::cast_precision_loss)]
        let bars = counts.iter().enumerate().map(|(i, c)| {
            let left = binned.start + width * i as f64;
            Rectangle::new([(left, 0.0), (left + width, *c as f64)], PASS.mix(0.7).filled())
        });
        chart.draw_series(bars).map_err(err)?;
        if let Some(l) = limit {
            chart.draw_series(LineSeries::new([(l, 0.0), (l, height)], FAIL.stroke_width(2))).map_err(err)?;
        }
        Ok(())
    })
}

/// Runs per outcome of a criterion with no number (a final mode, a verdict): one bar
/// per `(outcome, runs, failed)`, red when that outcome fails the criterion.
///
/// # Errors
/// A plotters layout or drawing failure.
pub fn outcome_bars(title: &str, label: &str, outcomes: &[(String, usize, bool)]) -> Result<String, String> {
    let top = outcomes.iter().map(|o| o.1).max().unwrap_or(0).max(1);
    #[allow(clippy::cast_precision_loss)]
    let (x, y) = (0.0..outcomes.len().max(1) as f64, 0.0..top as f64 * 1.15);
    svg_chart(title, x, y, 50, |chart| {
        chart.configure_mesh().disable_x_mesh().x_labels(0).x_desc(label).y_desc("runs").draw().map_err(err)?;
        #[allow(clippy::cast_precision_loss)]
        for (i, (name, runs, failed)) in outcomes.iter().enumerate() {
            let (x, y, color) = (i as f64, *runs as f64, if *failed { FAIL } else { PASS });
            chart
                .draw_series([Rectangle::new([(x + 0.1, 0.0), (x + 0.9, y)], color.mix(0.7).filled())])
                .map_err(err)?;
            let style = TextStyle::from(("sans-serif", 14)).pos(Pos::new(HPos::Center, VPos::Bottom));
            chart.draw_series([Text::new(format!("{name}: {runs}"), (x + 0.5, y), style)]).map_err(err)?;
        }
        Ok(())
    })
}

/// `y` against `x` run by run, runs that failed the criterion in red, its limit a
/// horizontal line.
///
/// # Errors
/// A plotters layout or drawing failure.
pub fn scatter(title: &str, x: Axis<'_>, y: Axis<'_>, failed: &[bool], limit: Option<f64>) -> Result<String, String> {
    let (xr, yr) = (range_with(x.values, None), range_with(y.values, limit));
    svg_chart(title, xr.clone(), yr, 70, |chart| {
        chart.configure_mesh().x_desc(x.label).y_desc(y.label).draw().map_err(err)?;
        let points = x.values.iter().zip(y.values).zip(failed).map(|((a, b), f)| {
            let color = if *f { FAIL } else { PASS };
            Circle::new((*a, *b), 3, color.mix(0.8).filled())
        });
        chart.draw_series(points).map_err(err)?;
        if let Some(l) = limit {
            chart.draw_series(LineSeries::new([(xr.start, l), (xr.end, l)], FAIL.stroke_width(1))).map_err(err)?;
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn histogram_counts_every_value_once() {
        let values = [0.0, 0.1, 0.5, 0.99, 1.0, 1.0];
        assert_eq!(histogram(&values, &(0.0..1.0), 4), vec![2, 0, 1, 3]);
        assert_eq!(bin_count(200), 15);
        assert_eq!(bin_count(3), 5);
    }
}
