//! `aocs run --plots`: every plot family is written from the run's MCAP file, as an SVG
//! document with its title, axis labels and one curve per logged quantity holding every
//! log sample; a failing plot write exits 3 and leaves the MCAP file readable; the data
//! read back carries the units the labels state.

mod runner_support;

use std::io::Cursor;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use aocs::report::plots::{self, RunData, actuators, attitude, chart, modes, wheels};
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
    Command::new(env!("CARGO_BIN_EXE_aocs"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["run", "--ci", "--plots", "--quiet", "-o"])
        .arg(out)
        .args(extra)
        .arg(SCENARIO)
        .output()
        .unwrap()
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
        ("attitude_error.svg", "attitude error", vec![attitude::ERROR_LABEL, attitude::ABS_ERROR_LABEL], 6),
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
        for label in labels.iter().chain([&chart::TIME_LABEL]) {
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
    assert!(t.iter().any(|x| x == modes::MODE_LABEL) && t.iter().any(|x| x == chart::TIME_LABEL));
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
    assert_eq!(plots::files().len(), expected.len() + 1);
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
    // Thruster 2 fires 25 ms in every other 0.5 s interval, thruster 1 never; the first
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
    assert_eq!(t2.name, "thruster 2");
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
    assert!(t.iter().any(|x| x == "thruster 1") && t.iter().any(|x| x == "thruster 2"));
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
    assert_eq!(c.len(), 6);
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
    let options = plots::PlotOptions { title: "sparse".into(), fail_write: false };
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
