//! `aocs run --plots`: every plot family is written from the run's MCAP file, as an SVG
//! document with its title, axis labels and one curve per logged quantity holding every
//! log sample; a failing plot write exits 3 and leaves the MCAP file readable; the data
//! read back carries the units the labels state. A long run's time reads in hours, no
//! text leaves the figure, actuators are numbered and coloured by their index in the
//! scenario, modes by their id, and every fault marker is labelled.

mod runner_support;

use std::io::Cursor;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use aocs::report::plots::{self, RunData, actuators, attitude, chart, modes, pointing, wheels};
use aocs::resolve::{Overrides, resolve};
use aocs::scenario;
use aocs::telemetry::messages::{self, Applied, AttitudeError};
use aocs::telemetry::{McapLog, RunInfo};

const SCENARIO: &str = "configs/leo_rw_slew.toml";

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("aocs-plots-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn run(out: &Path, extra: &[&str]) -> Output {
    run_scenario(SCENARIO, out, &[&["--ci"], extra].concat())
}

fn run_scenario(scenario: &str, out: &Path, extra: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_aocs"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["run", "--plots", "--quiet", "-o"])
        .arg(out)
        .args(extra)
        .arg(scenario)
        .output()
        .unwrap()
}

/// An attribute's value in an element's opening tag.
fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    Some(tag.split_once(&format!(" {name}=\""))?.1.split_once('"')?.0)
}

/// Every `<text>` element: (opening tag's attributes, trimmed contents).
fn text_elements(svg: &str) -> Vec<(&str, &str)> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let (tag, rest) = t.split_once('>')?;
            Some((tag, rest.split_once("</text>")?.0.trim()))
        })
        .collect()
}

/// The figure's size from the root element's `viewBox` [px].
fn view_box(svg: &str) -> (f64, f64) {
    let root = svg.split_once('>').unwrap().0;
    let v: Vec<f64> = attr(root, "viewBox").unwrap().split_whitespace().map(|x| x.parse().unwrap()).collect();
    assert_eq!(v[..2], [0.0, 0.0]);
    (v[2], v[3])
}

/// Every text of `svg` whose extent, at 0.6 font sizes per character (wider than the
/// average sans-serif glyph) and one font size tall, is not inside the view box:
/// a clipped tick or label.
fn texts_outside(svg: &str) -> Vec<String> {
    let (width, height) = view_box(svg);
    let mut out = Vec::new();
    for (tag, text) in text_elements(svg) {
        let num = |name| attr(tag, name).unwrap().parse::<f64>().unwrap();
        let (x, y, size) = (num("x"), num("y"), num("font-size"));
        #[allow(clippy::cast_precision_loss)]
        let long = 0.6 * size * text.chars().count() as f64;
        let (start, end) = match attr(tag, "text-anchor") {
            Some("start") => (0.0, long),
            Some("end") => (-long, 0.0),
            _ => (-long / 2.0, long / 2.0),
        };
        // plotters' vertical anchors: top (`dy="0.76em"`), centre, bottom (`-0.5ex`).
        let (below, above) = match attr(tag, "dy") {
            Some("0.76em") => (0.0, size),
            Some("-0.5ex") => (-size, 0.0),
            _ => (-size / 2.0, size / 2.0),
        };
        // Rotated labels (the value axes') run along y.
        let (x0, x1, y0, y1) = if attr(tag, "transform").is_some() {
            (x - size, x + size, y + start, y + end)
        } else {
            (x + start, x + end, y + below, y + above)
        };
        if x0 < 0.0 || x1 > width || y0 < 0.0 || y1 > height {
            out.push(format!("{text:?} at ({x}, {y})"));
        }
    }
    out
}

/// The stroke colour of every curve, in drawing order.
fn curve_colours(svg: &str) -> Vec<String> {
    svg.split("<polyline")
        .skip(1)
        .filter(|p| p.split_once("points=\"").unwrap().1.split_once('"').unwrap().0.split_whitespace().count() > 4)
        .map(|p| attr(p, "stroke").unwrap().to_owned())
        .collect()
}

/// The trimmed contents of every `<text>` element.
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| Some(t.split_once('>')?.1.split_once("</text>")?.0.trim().to_owned()))
        .collect()
}

/// The points of every `<polyline>` element.
fn polylines(svg: &str) -> Vec<Vec<(f64, f64)>> {
    svg.split("<polyline")
        .skip(1)
        .map(|p| {
            let points = p.split_once("points=\"").unwrap().1.split_once('"').unwrap().0;
            points
                .split_whitespace()
                .map(|xy| {
                    let (x, y) = xy.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect()
        })
        .collect()
}

/// Curves with more points than an axis, a legend swatch or a marker line has.
fn curves(svg: &str) -> Vec<Vec<(f64, f64)>> {
    polylines(svg).into_iter().filter(|p| p.len() > 4).collect()
}

fn assert_well_formed(name: &str, svg: &str) {
    assert!(svg.starts_with("<svg"), "{name}: does not start with <svg");
    assert!(svg.trim_end().ends_with("</svg>"), "{name}: not closed");
    assert_eq!(svg.matches("<text").count(), svg.matches("</text>").count(), "{name}: unbalanced <text>");
    for bad in ["NaN", "inf"] {
        assert!(!svg.contains(bad), "{name}: contains {bad}");
    }
}

#[test]
fn ci_run_writes_every_plot_with_labels_and_every_log_sample() {
    let dir = tmp("ci");
    let o = run(&dir, &[]);
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    let s = scenario::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join(SCENARIO)).unwrap();
    let overrides = Overrides { ci: true, ..Overrides::default() };
    let rates = resolve(&s, &overrides).unwrap().rates;
    // One log sample every divider dynamics steps from step 0, and one at the end (every
    // group at the scenario's rate).
    let divider = rates.log_dividers[0].unwrap();
    assert!(rates.log_dividers.iter().all(|d| *d == Some(divider)));
    let samples = rates.steps.div_ceil(divider) as usize + 1;
    let n_wheels = s.edge.spacecraft.wheels.len();
    assert_eq!(n_wheels, 4);
    assert!(s.edge.spacecraft.thrusters.is_empty(), "the thruster plot below expects none");
    // (file, title, value-axis labels, curves: one per axis or wheel and panel)
    let expected: [(&str, &str, Vec<&str>, usize); 5] = [
        (
            "attitude_error.svg",
            "attitude error",
            vec![attitude::ERROR_LABEL, attitude::ABS_ERROR_LABEL, attitude::ATTITUDE_LABEL],
            12,
        ),
        ("body_rate.svg", "body rate", vec![attitude::RATE_LABEL], 3),
        ("wheels.svg", "reaction wheels", vec![wheels::SPEED_LABEL, wheels::MOMENTUM_LABEL], 2 * n_wheels),
        ("thrusters.svg", "thruster firings", vec![actuators::DUTY_LABEL], 0),
        ("torquers.svg", "magnetic torquers", vec![actuators::DIPOLE_LABEL], 3),
    ];
    for (file, what, labels, n_curves) in &expected {
        let svg = std::fs::read_to_string(dir.join(file)).unwrap();
        assert_well_formed(file, &svg);
        let t = texts(&svg);
        assert!(t.contains(&format!("leo_rw_slew (ci), seed 1: {what}")), "{file}: title missing in {t:?}");
        // 1500 s: under two hours, in seconds.
        for label in labels.iter().chain([&chart::SECONDS.label]) {
            assert!(t.iter().any(|x| x == label), "{file}: no label {label:?}");
        }
        let c = curves(&svg);
        assert_eq!(c.len(), *n_curves, "{file}: curves");
        // 1500 s at 1 Hz stays under the decimation limit: every sample is drawn.
        assert!(
            c.iter().all(|p| p.len() == samples),
            "{file}: {:?} != {samples}",
            c.iter().map(Vec::len).collect::<Vec<_>>()
        );
    }
    let thrusters = std::fs::read_to_string(dir.join("thrusters.svg")).unwrap();
    assert!(texts(&thrusters).iter().any(|t| t == "no thrusters in this run"));

    let timeline = std::fs::read_to_string(dir.join("mode_timeline.svg")).unwrap();
    assert_well_formed("mode_timeline.svg", &timeline);
    let t = texts(&timeline);
    assert!(t.iter().any(|x| x == modes::MODE_LABEL) && t.iter().any(|x| x == chart::SECONDS.label));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let transitions = summary["transitions"].as_array().unwrap();
    assert!(transitions.len() >= 2, "the CI run goes through at least three modes");
    for tr in transitions {
        for key in ["from", "to"] {
            let mode = tr[key].as_str().unwrap();
            assert!(t.iter().any(|x| x == mode), "timeline has no band for {mode}");
        }
    }
    // One bar per stretch in a mode: the transitions plus the first mode.
    let bars = timeline.split("<rect").filter(|r| r.contains("opacity=\"0.6\"")).count();
    assert_eq!(bars, transitions.len() + 1);
    assert_eq!(plots::files().len(), expected.len() + 2, "the timeline and the pointing plot");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn plot_write_error_exits_3_naming_the_file_and_leaves_a_readable_log() {
    let dir = tmp("fail");
    let o = run(&dir, &["--test-fail-plot-write"]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(3), "{stderr}");
    let first = dir.join(plots::files()[0]);
    assert!(stderr.contains(&format!("{}: plot write failed", first.display())), "{stderr}");
    assert!(!first.exists());
    let c = runner_support::read_mcap(&std::fs::read(dir.join("run.mcap")).unwrap());
    assert_eq!(c.messages["/fsw/mode"].len(), 1501);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["complete"], true);
    std::fs::remove_dir_all(&dir).ok();
}

/// An in-memory MCAP file holding `log`'s messages.
fn mcap_with(log: impl FnOnce(&mut McapLog<Cursor<Vec<u8>>>)) -> Vec<u8> {
    let info = RunInfo { scenario_name: "t", scenario_file: "t.toml", scenario_text: "", seed: 0, ci: false };
    let mut mcap = McapLog::create(Cursor::new(Vec::new()), &info).unwrap();
    log(&mut mcap);
    mcap.into_inner().unwrap().into_inner()
}

#[test]
fn thruster_duty_is_the_summed_on_time_over_each_interval_per_thruster() {
    // Thruster 1 fires 25 ms in every other 0.5 s interval, thruster 0 never; the first
    // message (at t = 0) covers no time and draws no point.
    let on = |i: u32| if i % 2 == 1 { 0.025 } else { 0.0 };
    let bytes = mcap_with(|m| {
        for i in 0..10 {
            let a = Applied {
                interval_s: if i == 0 { 0.0 } else { 0.5 },
                thruster_on_time_sum_s: vec![0.0, on(i)],
                ..Applied::default()
            };
            m.log(messages::ACTUATORS_APPLIED, f64::from(i) * 0.5, &a).unwrap();
        }
    });
    let data = RunData::from_mcap(&bytes).unwrap();
    assert_eq!(data.thruster_duty_percent.len(), 2);
    let t2 = &data.thruster_duty_percent[1];
    assert_eq!(t2.name, "thruster 1", "numbered from 0, as the scenario's thrusters");
    assert_eq!(t2.points.len(), 9);
    for (i, (t, duty)) in (1..10).zip(&t2.points) {
        assert!((t - f64::from(i) * 0.5).abs() < 1e-9);
        assert!((duty - on(i) / 0.5 * 100.0).abs() < 1e-9, "{duty}");
    }
    assert!((data.end_time - 4.5).abs() < 1e-9);
    let svg = actuators::thrusters("t", &data).unwrap();
    assert_well_formed("thrusters", &svg);
    assert_eq!(curves(&svg).len(), 2);
    let t = texts(&svg);
    assert!(t.iter().any(|x| x == "thruster 0") && t.iter().any(|x| x == "thruster 1"));
}

#[test]
fn log_panel_draws_zero_error_at_its_floor() {
    // Roll exactly zero throughout (a zero has no logarithm), pitch decaying 1 -> 1e-9 deg.
    let bytes = mcap_with(|m| {
        for i in 0..10 {
            let e = AttitudeError { error_deg: vec![0.0, 10f64.powi(-i), -0.5], ..AttitudeError::default() };
            m.log(messages::TRUTH_ATTITUDE_ERROR, f64::from(i), &e).unwrap();
        }
    });
    let data = RunData::from_mcap(&bytes).unwrap();
    let (range, floor) = chart::log_range(&data.attitude_error_deg);
    // Seven decades below the 1 deg peak; the plot shows |error| up to twice the peak.
    assert!((floor - chart::LOG_DECADES).abs() < 1e-20, "{floor}");
    assert_eq!(range.end, 2.0);
    let svg = attitude::attitude_error("t", &data).unwrap();
    assert_well_formed("attitude_error", &svg);
    let c = curves(&svg);
    assert_eq!(c.len(), 6, "no attitude logged: the error panels only");
    // On the log panel (the last three curves) the zero roll error lies on the floor,
    // the lowest pixel row any curve reaches.
    let lowest = c[3..].iter().flatten().map(|p| p.1).fold(f64::MIN, f64::max);
    assert!(c[3].iter().all(|p| p.1 == lowest), "{:?}", c[3]);
}

#[test]
fn a_log_without_actuator_channels_still_gets_every_plot_with_notes() {
    use aocs::telemetry::messages::Mode;
    let dir = tmp("sparse");
    std::fs::create_dir_all(&dir).unwrap();
    let mcap = dir.join("run.mcap");
    let bytes = mcap_with(|m| {
        for i in 0..5 {
            m.log(messages::FSW_MODE, f64::from(i), &Mode { mode: "safe".into(), mode_id: 2, ..Mode::default() })
                .unwrap();
        }
    });
    std::fs::write(&mcap, bytes).unwrap();
    let options = plots::PlotOptions { title: "sparse".into(), ..plots::PlotOptions::default() };
    let written = plots::write_all(&mcap, &dir, &options).unwrap();
    assert_eq!(written, plots::files().map(|f| dir.join(f)).to_vec());
    for path in &written {
        assert_well_formed(&path.display().to_string(), &std::fs::read_to_string(path).unwrap());
    }
    let wheels = std::fs::read_to_string(dir.join("wheels.svg")).unwrap();
    assert_eq!(texts(&wheels).iter().filter(|t| *t == "no reaction wheels in this run").count(), 2);
    assert!(curves(&wheels).is_empty());
    let timeline = std::fs::read_to_string(dir.join("mode_timeline.svg")).unwrap();
    assert!(texts(&timeline).iter().any(|t| t == "safe"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn an_unreadable_log_is_a_plot_error_naming_it() {
    let dir = tmp("garbage");
    std::fs::create_dir_all(&dir).unwrap();
    let mcap = dir.join("run.mcap");
    std::fs::write(&mcap, b"not an mcap file").unwrap();
    let e = plots::write_all(&mcap, &dir, &plots::PlotOptions::default()).unwrap_err();
    assert_eq!(e.path, mcap);
    assert!(e.to_string().starts_with(&format!("{}: cannot read for plots", mcap.display())), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}

fn read(dir: &Path, file: &str) -> String {
    std::fs::read_to_string(dir.join(file)).unwrap()
}

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&read(dir, "summary.json")).unwrap()
}

#[test]
fn a_long_run_reads_in_hours_keeps_every_text_in_the_figure_and_shows_the_slew() {
    let dir = tmp("long");
    let o = run_scenario(SCENARIO, &dir, &[]);
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    // 12 000 s is 3.3 h: from two hours on, the time axis is in hours.
    for file in plots::files() {
        let svg = read(&dir, file);
        assert_well_formed(file, &svg);
        let outside = texts_outside(&svg);
        assert!(outside.is_empty(), "{file}: outside the figure: {outside:?}");
        if file != "pointing.svg" {
            let t = texts(&svg);
            assert!(t.iter().any(|x| x == chart::HOURS.label), "{file}: no {:?}", chart::HOURS.label);
            assert!(!t.iter().any(|x| x == chart::SECONDS.label), "{file}");
        }
    }
    // The attitude panel draws the attitude and its target: the 90 deg slew commanded
    // at 3000 s turns the attitude, which ends on the new target.
    let data = RunData::from_mcap(&std::fs::read(dir.join("run.mcap")).unwrap()).unwrap();
    assert_eq!(data.attitude_deg.len(), 6);
    let at = |s: &plots::data::Series, t: f64| s.points.iter().find(|p| p.0 >= t).unwrap().1;
    let (targets, attitude) = data.attitude_deg.split_at(3);
    assert!(targets.iter().all(|s| s.reference) && attitude.iter().all(|s| !s.reference));
    let turned = attitude.iter().map(|s| (at(s, 3500.0) - at(s, 2990.0)).abs()).fold(0.0, f64::max);
    assert!(turned > 45.0, "the slew turned the Euler angles by {turned} deg");
    // Within the run's [pass] max_pointing_error_deg of 0.01 deg per body axis from
    // 5000 s on, seen through the 3-2-1 kinematics: an error δ per axis moves roll by at
    // most δ (1 + 2 |tan θ|) and yaw by 2 δ / |cos θ|, both below δ (1 + 2 / |cos θ|), at
    // the target's pitch θ (-81.8 deg here, a factor 15).
    let cos_pitch = at(&targets[1], 6000.0).to_radians().cos().abs();
    let bound = 0.01 * (1.0 + 2.0 / cos_pitch);
    for (target, angle) in targets.iter().zip(attitude) {
        let off = (at(target, 6000.0) - at(angle, 6000.0)).abs();
        assert!(off < bound, "{} is {off} deg off its target (bound {bound} deg)", angle.name);
    }
    // Wheels are numbered and coloured by their index in the scenario, as the summary
    // numbers them, and keep their colour from one panel to the next.
    let wheels = read(&dir, "wheels.svg");
    let s = summary(&dir);
    for i in 0..4 {
        assert!(texts(&wheels).contains(&format!("wheel {i}")));
        assert!(s.get(format!("wheel.{i}.peak_speed_rpm")).is_some());
    }
    let colours = curve_colours(&wheels);
    assert_eq!(colours.len(), 8);
    assert_eq!(colours[..4], colours[4..]);
    assert_eq!(colours[..4].iter().collect::<std::collections::BTreeSet<_>>().len(), 4);
    // The pointing plot: the distribution against the 0.01 deg requirement, which the
    // run met (exit 0) on every sample from 5000 s on.
    let p = texts(&read(&dir, "pointing.svg"));
    assert!(p.contains(&"leo_rw_slew, seed 1: pointing error from 5000 s".to_owned()), "{p:?}");
    assert!(p.contains(&"requirement 0.01 deg: 100.0 % within".to_owned()), "{p:?}");
    let window = data.attitude_error_deg[0].points.iter().filter(|p| p.0 >= 5000.0).count();
    assert!(window.abs_diff(7000) <= 1, "1 Hz from 5000 s to 12 000 s: {window}");
    assert!(p.contains(&format!("{window} samples")), "{p:?}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_tick_at_the_end_of_the_time_axis_stays_in_the_figure() {
    // 6000 s: a tick on the last pixel of the axis, its label centred on it.
    use aocs::telemetry::messages::Mode;
    let bytes = mcap_with(|m| {
        for i in 0..=60 {
            let t = f64::from(i) * 100.0;
            let e = AttitudeError { error_deg: vec![0.1, -0.2, 0.3], ..AttitudeError::default() };
            m.log(messages::TRUTH_ATTITUDE_ERROR, t, &e).unwrap();
            m.log(messages::FSW_MODE, t, &Mode { mode: "safe".into(), mode_id: 18, ..Mode::default() }).unwrap();
        }
    });
    let data = RunData::from_mcap(&bytes).unwrap();
    let options = plots::PlotOptions { title: "t".into(), ..plots::PlotOptions::default() };
    for (file, svg) in plots::render_all(&options, &data).unwrap() {
        assert!(texts(&svg).iter().any(|t| t == "6000") || file == "pointing.svg", "{file}: no tick at 6000 s");
        let outside = texts_outside(&svg);
        assert!(outside.is_empty(), "{file}: outside the figure: {outside:?}");
    }
}

#[test]
fn every_thruster_has_its_own_colour_and_number_and_every_fault_marker_a_label() {
    let dir = tmp("thrusters");
    let o = run_scenario("configs/thruster_failure.toml", &dir, &["--ci"]);
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    let s = scenario::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/thruster_failure.toml")).unwrap();
    let n = s.edge.spacecraft.thrusters.len();
    assert_eq!(n, 12);
    let svg = read(&dir, "thrusters.svg");
    let colours = curve_colours(&svg);
    assert_eq!(colours.len(), n);
    assert_eq!(colours.iter().collect::<std::collections::BTreeSet<_>>().len(), n, "{colours:?}");
    let t = texts(&svg);
    let summary = summary(&dir);
    for i in 0..n {
        assert!(t.contains(&format!("thruster {i}")), "no legend for thruster {i}");
        assert!(summary.get(format!("thruster.{i}.on_time_s")).is_some());
    }
    // The injected stuck thruster and the flight software's detection, each labelled.
    let data = RunData::from_mcap(&std::fs::read(dir.join("run.mcap")).unwrap()).unwrap();
    let faults: Vec<String> = data
        .markers
        .iter()
        .filter(|m| m.kind != plots::data::MarkerKind::Telecommand)
        .map(plots::data::Marker::label)
        .collect();
    assert!(faults.len() >= 2, "{faults:?}");
    let timeline = texts(&read(&dir, "mode_timeline.svg"));
    for name in &faults {
        let labels = timeline.iter().filter(|t| *t == name).count();
        let markers = faults.iter().filter(|f| f == &name).count();
        assert!(labels >= markers, "{name}: {markers} markers, {labels} labels");
    }
    let outside = texts_outside(&read(&dir, "mode_timeline.svg"));
    assert!(outside.is_empty(), "{outside:?}");
    std::fs::remove_dir_all(&dir).ok();
}

/// The fill colour of each mode bar of a timeline, in time order.
fn bar_colours(svg: &str) -> Vec<String> {
    svg.split("<rect").filter(|r| r.contains("opacity=\"0.6\"")).map(|r| attr(r, "fill").unwrap().to_owned()).collect()
}

#[test]
fn a_mode_has_the_same_colour_in_runs_with_different_mode_sets() {
    use aocs::telemetry::messages::Mode;
    let timeline = |modes: &[(&str, i64)]| {
        let bytes = mcap_with(|m| {
            for (i, (mode, id)) in modes.iter().enumerate() {
                #[allow(clippy::cast_precision_loss)]
                let t = i as f64 * 10.0;
                m.log(messages::FSW_MODE, t, &Mode { mode: (*mode).into(), mode_id: *id, ..Mode::default() }).unwrap();
            }
        });
        bar_colours(&modes::timeline("t", &RunData::from_mcap(&bytes).unwrap()).unwrap())
    };
    // fine_pointing is the second band of one run and the first of the other.
    let a = timeline(&[("rate_damping", 1), ("fine_pointing", 15)]);
    let b = timeline(&[("fine_pointing", 15), ("safe", 18)]);
    assert_eq!(a.len(), 2);
    assert_eq!(b.len(), 2);
    assert_eq!(a[1], b[0], "fine_pointing");
    assert_ne!(a[0], a[1]);
    assert_ne!(b[0], b[1]);
    assert_eq!(
        a[1],
        format!("#{:02X}{:02X}{:02X}", modes::mode_colour(15).0, modes::mode_colour(15).1, modes::mode_colour(15).2)
    );
}

#[test]
fn pointing_plot_without_a_requirement_or_samples_says_so() {
    let data = RunData::default();
    let svg = pointing::pointing("t", &data, &pointing::Pointing { after_s: 100.0, limit_deg: None }).unwrap();
    assert_well_formed("pointing", &svg);
    assert!(texts(&svg).contains(&"no attitude error logged from 100 s on".to_owned()));
}
