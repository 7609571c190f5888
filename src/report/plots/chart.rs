//! Time-series panels on plotters' SVG backend, shared by every plot family.
//!
//! A figure is a title over panels stacked vertically, all against simulation time.
//! Text is written as SVG `<text>` elements that the viewer renders with its own fonts
//! (plotters without its `ttf` feature), so no font is read here.

use std::fmt::Display;
use std::ops::Range;

use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::coord::{CoordTranslate, Shift};
use plotters::prelude::*;

use super::data::{Series, decimate};

/// Figure width \[px\].
pub const WIDTH: u32 = 1200;
/// Height of one panel \[px\].
pub const PANEL_HEIGHT: u32 = 380;
/// Title band height \[px\].
const TITLE_HEIGHT: u32 = 40;
/// Samples kept per series: two per horizontal pixel (see [`decimate`]).
pub const BUCKETS: usize = WIDTH as usize;
/// Margin round a chart \[px\].
pub const MARGIN: u32 = 10;
/// Margin right of a chart \[px\]: room for the right half of a tick label centred on
/// the end of the axis (eight characters at plotters' 10 px tick font, 6 px each).
pub const RIGHT_MARGIN: u32 = 40;

/// The unit of the time axis, chosen from the length of the run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeAxis {
    /// Seconds per unit.
    pub unit_s: f64,
    /// The axis label, e.g. `time [h]`.
    pub label: &'static str,
}

/// Seconds, for runs under two hours.
pub const SECONDS: TimeAxis = TimeAxis { unit_s: 1.0, label: "time [s]" };
/// Hours, for runs from two hours to two days.
pub const HOURS: TimeAxis = TimeAxis { unit_s: 3600.0, label: "time [h]" };
/// Days, for runs of two days and more.
pub const DAYS: TimeAxis = TimeAxis { unit_s: 86_400.0, label: "time [d]" };

impl TimeAxis {
    /// The unit of a run ending at `end_time` \[s\]: the largest in which the run lasts
    /// at least two units, so the axis has ticks a reader counts in (0-7200 s, 2-48 h,
    /// then days).
    pub fn of(end_time: f64) -> Self {
        [DAYS, HOURS].into_iter().find(|u| end_time >= 2.0 * u.unit_s).unwrap_or(SECONDS)
    }

    /// Simulation time `t` \[s\] in this unit.
    pub fn at(self, t: f64) -> f64 {
        t / self.unit_s
    }

    /// The axis in this unit: the whole log, never empty.
    pub fn range(self, end_time: f64) -> Range<f64> {
        0.0..self.at(if end_time > 0.0 { end_time } else { 1.0 })
    }
}

/// A linear tick label: at most three decimals, without trailing zeros (`1400`, `2.5`).
pub fn tick(v: &f64) -> String {
    let text = format!("{v:.3}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" { "0".to_owned() } else { text.to_owned() }
}

/// A backend or layout failure, as text.
pub fn err<E: Display>(e: E) -> String {
    e.to_string()
}

/// The drawing area of one panel.
pub type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// One panel: curves against time with a labelled value axis.
#[derive(Debug, Clone, Copy)]
pub struct Panel<'a> {
    /// Value-axis label with its unit, e.g. `attitude error \[deg\]`.
    pub y_label: &'a str,
    /// The curves.
    pub series: &'a [Series],
    /// Plot `|value|` on a logarithmic axis instead of the value on a linear one.
    pub log_abs: bool,
    /// Shown in the panel when there is nothing to draw, e.g. `no thrusters in this run`.
    pub empty_note: &'a str,
}

/// Renders `title` over `panels` into an SVG document.
///
/// # Errors
/// A plotters layout or drawing failure.
pub fn figure(title: &str, end_time: f64, panels: &[Panel<'_>]) -> Result<String, String> {
    let mut svg = String::new();
    {
        #[allow(clippy::cast_possible_truncation)]
        let height = TITLE_HEIGHT + PANEL_HEIGHT * panels.len().max(1) as u32;
        let root = SVGBackend::with_string(&mut svg, (WIDTH, height)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let root = root.titled(title, ("sans-serif", 22)).map_err(err)?;
        let areas = root.split_evenly((panels.len().max(1), 1));
        let time = TimeAxis::of(end_time);
        for (area, panel) in areas.iter().zip(panels) {
            draw_panel(area, time, end_time, panel)?;
        }
        root.present().map_err(err)?;
    }
    Ok(svg)
}

/// A linear value range holding every point with a 5 % margin, never empty.
pub fn linear_range(series: &[Series]) -> Range<f64> {
    let values = series.iter().flat_map(|s| s.points.iter().map(|p| p.1)).filter(|v| v.is_finite());
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if lo > hi {
        return -1.0..1.0;
    }
    let pad = if hi > lo { 0.05 * (hi - lo) } else { 0.5 * lo.abs().max(1.0) };
    lo - pad..hi + pad
}

/// Smallest |value| a log panel resolves, relative to its largest: 1e-7 (seven decades
/// from the largest error down to, say, 0.1 µrad for a 1 rad peak).
pub const LOG_DECADES: f64 = 1e-7;

/// A log range for `|value|` and the floor below which values are drawn at the floor
/// (a zero has no logarithm).
pub fn log_range(series: &[Series]) -> (Range<f64>, f64) {
    let abs = series.iter().flat_map(|s| s.points.iter().map(|p| p.1.abs())).filter(|v| v.is_finite() && *v > 0.0);
    let (lo, hi) = abs.fold((f64::INFINITY, 0.0_f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if hi <= 0.0 {
        return (1e-3..1.0, 1e-3);
    }
    let floor = lo.max(hi * LOG_DECADES);
    (floor..hi * 2.0, floor)
}

fn draw_panel(area: &Area<'_>, time: TimeAxis, end_time: f64, panel: &Panel<'_>) -> Result<(), String> {
    let in_unit = |s: &Series, value: &dyn Fn(f64) -> f64| Series {
        points: s.points.iter().map(|p| (time.at(p.0), value(p.1))).collect(),
        ..s.clone()
    };
    let x = time.range(end_time);
    if panel.log_abs {
        let (range, floor) = log_range(panel.series);
        let curves: Vec<Series> = panel.series.iter().map(|s| in_unit(s, &|v| v.abs().max(floor))).collect();
        draw_curves(area, (x, time.label), range.log_scale(), &log_tick, &Panel { series: &curves, ..*panel })
    } else {
        let curves: Vec<Series> = panel.series.iter().map(|s| in_unit(s, &|v| v)).collect();
        draw_curves(area, (x, time.label), linear_range(panel.series), &tick, &Panel { series: &curves, ..*panel })
    }
}

/// A log-axis tick label: three significant digits (plotters prints `9.999999999e-5`
/// for 1e-4), in exponent form below 1e-3 and from 1e5.
pub fn log_tick(v: &f64) -> String {
    let r: f64 = format!("{v:.2e}").parse().unwrap_or(*v);
    if r != 0.0 && !(1e-3..1e5).contains(&r.abs()) { format!("{r:e}") } else { format!("{r}") }
}

/// A tick-label formatter.
pub type Formatter<'f> = &'f dyn Fn(&f64) -> String;

/// A chart on `area` with the margins every plot uses, x and y label areas of
/// `x_label` and `y_label` pixels.
pub fn builder<'a, 'b>(area: &'a Area<'b>, x_label: u32, y_label: u32) -> ChartBuilder<'a, 'b, SVGBackend<'b>> {
    let mut b = ChartBuilder::on(area);
    b.margin(MARGIN).margin_right(RIGHT_MARGIN).x_label_area_size(x_label).y_label_area_size(y_label);
    b
}

fn draw_curves<Y>(
    area: &Area<'_>,
    (x, x_label): (Range<f64>, &str),
    y: Y,
    y_format: Formatter<'_>,
    panel: &Panel<'_>,
) -> Result<(), String>
where
    Y: AsRangedCoord<Value = f64>,
    Y::CoordDescType: ValueFormatter<f64>,
{
    let mut chart = builder(area, 40, 80).build_cartesian_2d(x, y).map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(panel.y_label)
        .x_label_formatter(&tick)
        .y_label_formatter(y_format)
        .draw()
        .map_err(err)?;
    let drawn: Vec<&Series> = panel.series.iter().filter(|s| !s.points.is_empty()).collect();
    if drawn.is_empty() {
        return note(area, panel.empty_note);
    }
    for s in drawn {
        let style = style(s);
        chart
            .draw_series(LineSeries::new(decimate(&s.points, BUCKETS), style))
            .map_err(err)?
            .label(s.name.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], style));
    }
    legend(&mut chart, SeriesLabelPosition::UpperRight)
}

/// The legend of `chart`'s labelled series at `position`.
///
/// # Errors
/// A plotting failure.
pub fn legend<'a, 'b: 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, SVGBackend<'b>, CT>,
    position: SeriesLabelPosition,
) -> Result<(), String> {
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(err)
}

/// `text` in the middle of `area`, for a panel with nothing to draw.
///
/// # Errors
/// A plotting failure.
pub fn note(area: &Area<'_>, text: &str) -> Result<(), String> {
    let (w, h) = area.dim_in_pixel();
    #[allow(clippy::cast_possible_wrap)]
    let at = (w as i32 / 2, h as i32 / 2);
    let style = TextStyle::from(("sans-serif", 18)).pos(text_anchor_centre());
    area.draw(&Text::new(text, at, style)).map_err(err)
}

/// The fixed colours, one per index: roll/x red, pitch/y green, yaw/z blue as on most
/// GNC plots, then the rest of the Tableau 20 palette (the ten strong colours, then
/// their light variants).
const PALETTE: [RGBColor; 20] = [
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
    RGBColor(255, 152, 150),
    RGBColor(152, 223, 138),
    RGBColor(174, 199, 232),
    RGBColor(255, 187, 120),
    RGBColor(197, 176, 213),
    RGBColor(196, 156, 148),
    RGBColor(247, 182, 210),
    RGBColor(199, 199, 199),
    RGBColor(219, 219, 141),
    RGBColor(158, 218, 229),
];

/// How `s` is drawn: a line of its colour, or wide and pale beneath the others for a
/// reference.
pub fn style(s: &Series) -> ShapeStyle {
    let c = colour(s.colour);
    if s.reference { c.mix(0.35).stroke_width(5) } else { c.stroke_width(1) }
}

/// The colour of index `i` (an axis, a wheel or thruster as the scenario numbers it, a
/// mode id): the same in every plot and every run. Indices 20 apart share one; no
/// shipped scenario has more than 12 actuators of a kind, and the modes number 19.
pub fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

fn text_anchor_centre() -> plotters::style::text_anchor::Pos {
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    Pos::new(HPos::Center, VPos::Center)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_time_unit_follows_the_duration() {
        assert_eq!(TimeAxis::of(1500.0), SECONDS);
        assert_eq!(TimeAxis::of(7199.0), SECONDS);
        assert_eq!(TimeAxis::of(7200.0), HOURS);
        // geo_mission: 44.7 h.
        assert_eq!(TimeAxis::of(160_940.0), HOURS);
        assert_eq!(TimeAxis::of(172_800.0), DAYS);
        assert!((HOURS.range(160_940.0).end - 44.705_555).abs() < 1e-5);
    }

    #[test]
    fn linear_ticks_are_short() {
        assert_eq!(tick(&1400.0), "1400");
        assert_eq!(tick(&2.5), "2.5");
        assert_eq!(tick(&-0.0001), "0");
        assert_eq!(tick(&0.125), "0.125");
    }

    #[test]
    fn log_ticks_are_short() {
        assert_eq!(log_tick(&9.999_999_999e-5), "1e-4");
        assert_eq!(log_tick(&0.009_999_999_9), "0.01");
        assert_eq!(log_tick(&100.000_000_01), "100");
        assert_eq!(log_tick(&2.5e-7), "2.5e-7");
        assert_eq!(log_tick(&1e6), "1e6");
    }
}
