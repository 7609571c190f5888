//! The mode timeline: one band per flight-software mode (ordered by mode id, so the
//! nominal sequence reads upwards), a bar where the mode was active in the mode id's
//! fixed colour ([`colour`], the same in every run), and vertical markers from
//! `/fsw/events`, each labelled with what happened: faults raised or injected (red),
//! faults cleared (green), telecommands (grey).

use plotters::prelude::*;

use super::chart::{Area, TimeAxis, WIDTH, builder, colour, err, legend, tick};
use super::data::{MarkerKind, RunData};

/// Value-axis label of the timeline.
pub const MODE_LABEL: &str = "flight-software mode";

/// Height of the timeline figure \[px\].
const HEIGHT: u32 = 420;

/// Rows of marker labels under the top of the plot, so labels of close markers do not
/// overlap; the k-th marker's label is on row k mod [`LABEL_ROWS`].
const LABEL_ROWS: usize = 4;

/// Marker-label height \[px\].
const LABEL_SIZE: u32 = 12;

/// The mode name at band `v` of the value axis, or nothing between bands.
fn band_label(names: &[(i64, String)], v: f64) -> String {
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let index = v.round() as usize;
    match names.get(index) {
        Some((_, name)) if (v - v.round()).abs() < 1e-6 && v >= -1e-6 => name.clone(),
        _ => String::new(),
    }
}

/// The mode timeline of the run.
///
/// # Errors
/// A plotting failure.
pub fn timeline(title: &str, data: &RunData) -> Result<String, String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let area = root.titled(&format!("{title}: mode timeline"), ("sans-serif", 22)).map_err(err)?;
        draw(&area, data)?;
        root.present().map_err(err)?;
    }
    Ok(svg)
}

/// The colour of mode `id`'s bars.
pub fn mode_colour(id: i64) -> RGBColor {
    colour(usize::try_from(id).unwrap_or(0))
}

fn draw(area: &Area<'_>, data: &RunData) -> Result<(), String> {
    let names = data.mode_names();
    let time = TimeAxis::of(data.end_time);
    #[allow(clippy::cast_precision_loss)]
    let top = names.len().max(1) as f64 - 0.5;
    let mut chart = builder(area, 40, 150).build_cartesian_2d(time.range(data.end_time), -0.5..top).map_err(err)?;
    chart
        .configure_mesh()
        .disable_y_mesh()
        .y_labels(4 * names.len() + 4)
        .y_label_formatter(&|v| band_label(&names, *v))
        .x_label_formatter(&tick)
        .x_desc(time.label)
        .y_desc(MODE_LABEL)
        .draw()
        .map_err(err)?;
    let band = |id: i64| names.iter().position(|(n, _)| *n == id);
    #[allow(clippy::cast_precision_loss)]
    let bars = data.mode_segments().into_iter().filter_map(|(t0, t1, id)| {
        band(id).map(|i| {
            let corners = [(time.at(t0), i as f64 - 0.35), (time.at(t1), i as f64 + 0.35)];
            Rectangle::new(corners, mode_colour(id).mix(0.6).filled())
        })
    });
    chart.draw_series(bars).map_err(err)?;
    let kinds = [
        (MarkerKind::FaultRaised, "fault raised", RGBColor(200, 0, 0)),
        (MarkerKind::FaultCleared, "fault cleared", RGBColor(0, 150, 60)),
        (MarkerKind::Telecommand, "telecommand", RGBColor(110, 110, 110)),
    ];
    let mut any = false;
    for (kind, label, colour) in kinds {
        let at: Vec<f64> = data.markers.iter().filter(|m| m.kind == kind).map(|m| time.at(m.time)).collect();
        if at.is_empty() {
            continue;
        }
        any = true;
        let style = colour.stroke_width(1);
        chart
            .draw_series(at.into_iter().map(|t| PathElement::new(vec![(t, -0.5), (t, top)], style)))
            .map_err(err)?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(2)));
    }
    let mid = time.range(data.end_time).end / 2.0;
    for (k, m) in data.markers.iter().enumerate() {
        let t = time.at(m.time);
        let label = EmptyElement::at((t, top)) + marker_label(m.label(), k, t > mid);
        chart.draw_series(std::iter::once(label)).map_err(err)?;
    }
    if any { legend(&mut chart, SeriesLabelPosition::LowerRight) } else { Ok(()) }
}

/// The label of the `k`-th marker, in pixels from the top of its line: `name` beside
/// the line on the side with room (left of it in the plot's right half, so it stays in
/// the figure), on row k mod [`LABEL_ROWS`].
fn marker_label(name: String, k: usize, right_half: bool) -> Text<'static, (i32, i32), String> {
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    let (h, dx) = if right_half { (HPos::Right, -3) } else { (HPos::Left, 3) };
    #[allow(clippy::cast_possible_truncation, clippy::cast_possible_wrap)]
    let dy = 2 + (k % LABEL_ROWS) as i32 * (LABEL_SIZE as i32 + 2);
    let style = TextStyle::from(("sans-serif", LABEL_SIZE)).pos(Pos::new(h, VPos::Top));
    Text::new(name, (dx, dy), style)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bands_are_labelled_by_mode_name_only_at_their_centre() {
        let names = vec![(3, "rate_damping".to_owned()), (7, "fine_pointing".to_owned())];
        assert_eq!(band_label(&names, 0.0), "rate_damping");
        assert_eq!(band_label(&names, 1.0), "fine_pointing");
        assert_eq!(band_label(&names, 0.5), "");
        assert_eq!(band_label(&names, -0.5), "");
        assert_eq!(band_label(&names, 2.0), "");
    }
}
