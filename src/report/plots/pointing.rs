//! The pointing plot: the cumulative distribution of the pointing error over the
//! pointing window (`[pass] pointing_after_s` on) against the requirement
//! (`[pass] max_pointing_error_deg`) when the scenario states one. A sample's error is
//! its largest axis, |roll|, |pitch| or |yaw| (`/truth/attitude_error`), the quantity the
//! requirement bounds (see [`crate::report::summary::evaluate`]).

use plotters::prelude::*;

use super::chart::{Area, BUCKETS, PANEL_HEIGHT, WIDTH, builder, err, legend, log_tick, note, tick};
use super::data::RunData;
use crate::resolve::Criteria;

/// Axis label of the pointing error.
pub const ERROR_LABEL: &str = "pointing error, largest axis [deg]";
/// Axis label of the cumulative fraction.
pub const FRACTION_LABEL: &str = "samples at or below [%]";

/// Smallest error the axis shows, relative to the largest (or the requirement): three
/// decades, where the distribution of a pointing error is read; the samples below are
/// drawn at it.
const DECADES: f64 = 1e-3;

/// Title band height \[px\].
const TITLE_HEIGHT: u32 = 40;

/// The window and requirement of the pointing plot.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pointing {
    /// Start of the pointing window \[s\].
    pub after_s: f64,
    /// The requirement \[deg\], when the scenario states one.
    pub limit_deg: Option<f64>,
}

impl Pointing {
    /// The window and requirement of `criteria`.
    pub fn of(criteria: &Criteria) -> Self {
        Self { after_s: criteria.pointing_after, limit_deg: criteria.max_pointing_error.map(f64::to_degrees) }
    }
}

/// The largest |axis error| of each logged sample from `after_s` \[s\] on \[deg\],
/// ascending.
pub fn sorted_errors(data: &RunData, after_s: f64) -> Vec<f64> {
    let Some(first) = data.attitude_error_deg.first() else { return Vec::new() };
    let worst = |i: usize| {
        data.attitude_error_deg.iter().filter_map(|s| s.points.get(i)).fold(0.0_f64, |m, p| m.max(p.1.abs()))
    };
    let mut e: Vec<f64> = first
        .points
        .iter()
        .enumerate()
        .filter(|(_, p)| p.0 >= after_s)
        .map(|(i, _)| worst(i))
        .filter(|v| v.is_finite())
        .collect();
    e.sort_by(f64::total_cmp);
    e
}

/// Points (error \[deg\], percentage of samples at or below it) of the ascending
/// `errors`, thinned to about two per horizontal pixel (the curve is monotonic, so no
/// step wider than a pixel is lost).
pub fn distribution(errors: &[f64]) -> Vec<(f64, f64)> {
    let n = errors.len();
    let step = n.div_ceil(2 * BUCKETS).max(1);
    #[allow(clippy::cast_precision_loss)]
    let point = |k: usize| errors.get(k).map(|e| (*e, 100.0 * (k + 1) as f64 / n as f64));
    let mut points: Vec<(f64, f64)> = (0..n).step_by(step).chain(n.checked_sub(1)).filter_map(point).collect();
    points.dedup();
    points
}

/// Percentage of `errors` at or below `limit`.
pub fn within(errors: &[f64], limit: f64) -> f64 {
    #[allow(clippy::cast_precision_loss)]
    let share = errors.iter().filter(|e| **e <= limit).count() as f64 / errors.len().max(1) as f64;
    100.0 * share
}

/// The pointing plot of the run.
///
/// # Errors
/// A plotting failure.
pub fn pointing(title: &str, data: &RunData, window: &Pointing) -> Result<String, String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, TITLE_HEIGHT + PANEL_HEIGHT)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let heading = format!("{title}: pointing error from {} s", tick(&window.after_s));
        let area = root.titled(&heading, ("sans-serif", 22)).map_err(err)?;
        draw(&area, &sorted_errors(data, window.after_s), window)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

fn draw(area: &Area<'_>, errors: &[f64], window: &Pointing) -> Result<(), String> {
    let (Some(lo), Some(hi)) = (errors.first(), errors.last()) else {
        return note(area, &format!("no attitude error logged from {} s on", tick(&window.after_s)));
    };
    let top = hi.max(window.limit_deg.unwrap_or(0.0));
    let floor = lo.max(top * DECADES).min(window.limit_deg.unwrap_or(f64::INFINITY));
    let floor = if floor > 0.0 { floor } else { 1e-6 };
    let mut chart =
        builder(area, 40, 80).build_cartesian_2d((floor..top * 2.0).log_scale(), 0.0..100.0).map_err(err)?;
    chart
        .configure_mesh()
        .x_labels(8)
        .x_desc(ERROR_LABEL)
        .y_desc(FRACTION_LABEL)
        .x_label_formatter(&log_tick)
        .y_label_formatter(&tick)
        .draw()
        .map_err(err)?;
    let curve: Vec<(f64, f64)> = distribution(errors).into_iter().map(|(e, p)| (e.max(floor), p)).collect();
    let blue = RGBColor(31, 119, 180).stroke_width(2);
    chart
        .draw_series(LineSeries::new(curve, blue))
        .map_err(err)?
        .label(format!("{} samples", errors.len()))
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], blue));
    if let Some(limit) = window.limit_deg {
        let red = RGBColor(200, 0, 0).stroke_width(2);
        let label = format!("requirement {} deg: {:.1} % within", log_tick(&limit), within(errors, limit));
        chart
            .draw_series(std::iter::once(PathElement::new(vec![(limit, 0.0), (limit, 100.0)], red)))
            .map_err(err)?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], red));
    }
    legend(&mut chart, SeriesLabelPosition::UpperLeft)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_distribution_reaches_every_sample_and_is_thinned() {
        let errors: Vec<f64> = (1..=10_000).map(|i| f64::from(i) * 1e-4).collect();
        let d = distribution(&errors);
        assert!(d.len() <= 2 * BUCKETS + 1, "{}", d.len());
        assert_eq!(d.last(), Some(&(1.0, 100.0)));
        assert!(d.windows(2).all(|w| w[0].0 <= w[1].0 && w[0].1 < w[1].1));
        // 25 of 10 000 errors at or below 2.5e-3 deg.
        assert!((within(&errors, 2.5e-3) - 0.25).abs() < 1e-9);
    }
}
