//! `configs/leo_rw_slew.toml` flown with every attitude law of the mode profiles in
//! `fine_pointing` and `slew`, and with every attitude source, closed loop against the
//! plant: each combination meets the scenario's own `[pass]` table (the full 12,000 s
//! run, which holds the 90° slew, and the `[ci]` variant). Printed per combination: the
//! peak and RMS pointing error per axis after `pointing_after_s`, and the time in `slew`.
//!
//! The `gyroless` source flies the profiled slew (0.8 °/s, inside the star tracker's
//! 1 °/s tracking), and, with the gyro removed, the whole `[ci]` acquisition from the
//! tumble: above the tracker's limit its rate comes from the magnetometer's and the sun's
//! directions (`estimation::VectorRateEstimator`), then from the tracker (Sidi §7.2.6).
//! Its hold on the tracker alone, gyro removed, is the last test here.
//!
//! The `direct` source flies the gyro as measured, bias included: its pointing carries
//! the PD law's steady error to a rate offset `b`, `(K_d/K) b = (2ζ/ω_n) b`
//! (Eq. 7.6.7 gains), 0.025° on the X axis for the scenario's 0.0014 °/s bias at
//! ω_n = 0.1 rad/s, ζ = 0.9 — above the 0.01° of `[pass]`. It is checked against that
//! prediction, and flown bias-free (the perfect-sensor study it is for) against `[pass]`.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::Path;

use aocs::closed_loop::Harness;
use aocs::report::record::Record;
use aocs::report::summary::{ExitReason, RunId, build};
use aocs::resolve::{Overrides, resolve};
use aocs::run::observed_step;
use aocs::scenario;
use serde_json::Value;
use toml::{Table, Value as Toml};

const DEG: f64 = std::f64::consts::PI / 180.0;

/// The scenario with `keys` set in the `[[fsw.modes]]` entries of `modes`, and `edit`
/// applied to the whole document.
fn variant(modes: &[&str], keys: &[(&str, &str)], edit: impl Fn(&mut Table)) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/leo_rw_slew.toml");
    let mut doc: Table = std::fs::read_to_string(path).unwrap().parse().unwrap();
    let entries = doc["fsw"]["modes"].as_array().unwrap().clone();
    let entries = entries
        .into_iter()
        .map(|mut e| {
            let t = e.as_table_mut().unwrap();
            if modes.contains(&t["mode"].as_str().unwrap()) {
                for (k, v) in keys {
                    t.insert((*k).to_owned(), Toml::String((*v).to_owned()));
                }
            }
            e
        })
        .collect();
    doc.get_mut("fsw").unwrap().as_table_mut().unwrap().insert("modes".to_owned(), Toml::Array(entries));
    edit(&mut doc);
    toml::to_string(&doc).unwrap()
}

/// What a run measured.
struct Flown {
    summary: serde_json::Map<String, Value>,
    rms: [f64; 3],
    /// Each mode entered and when \[s\].
    entered: Vec<(&'static str, f64)>,
}

fn fly(text: &str, ci: bool) -> Flown {
    let s = scenario::parse("leo_rw_slew.toml", text).unwrap();
    let resolved = resolve(&s, &Overrides { ci, ..Overrides::default() }).unwrap();
    let spec = resolved.spec.clone();
    let criteria = spec.criteria.clone();
    let mut h = Harness::new(resolved).unwrap();
    let mut record = Record::new(criteria.settle, criteria.pointing_after, h.hardware().thrusters.len());
    let (mut sq, mut n) = ([0.0; 3], 0.0);
    let mut entered: Vec<(&'static str, f64)> = Vec::new();
    while !h.finished() {
        observed_step(&mut h, &mut record, None).unwrap();
        let mode = h.last_output().telemetry.mode.name();
        if entered.last().is_none_or(|(m, _)| *m != mode) {
            entered.push((mode, h.time()));
        }
        if h.time() >= criteria.pointing_after {
            let e = h.truth_error();
            for (s, x) in sq.iter_mut().zip(e.iter()) {
                *s += x * x;
            }
            n += 1.0;
        }
    }
    let id = RunId { scenario: &spec.name, seed: spec.seed, ci, duration: spec.duration };
    let summary = build(&id, &record, &criteria, &ExitReason::Completed);
    Flown { summary, rms: sq.map(|s| (s / n).sqrt() / DEG), entered }
}

fn axes(s: &serde_json::Map<String, Value>, key: &str) -> [f64; 3] {
    ["roll", "pitch", "yaw"].map(|a| s[&format!("{key}_{a}_deg")].as_f64().unwrap())
}

/// Flies `text` full and `[ci]`, prints the table row, and returns the failures.
fn check(name: &str, text: &str) -> Vec<String> {
    let mut failures = Vec::new();
    for ci in [false, true] {
        let f = fly(text, ci);
        let s = &f.summary;
        let peak = axes(s, "peak_pointing_error");
        let slew = s.get("mode.slew.time_s").and_then(Value::as_f64);
        println!(
            "{name:<26} {:<4} peak [{:.4}, {:.4}, {:.4}] deg  rms [{:.4}, {:.4}, {:.4}] deg  slew {}",
            if ci { "ci" } else { "full" },
            peak[0],
            peak[1],
            peak[2],
            f.rms[0],
            f.rms[1],
            f.rms[2],
            slew.map_or("-".to_owned(), |t| format!("{t:.1} s")),
        );
        if s["passed"] != Value::Bool(true) {
            let failed: Vec<&String> = s.keys().filter(|k| k.ends_with(".verdict") && s[*k] != "pass").collect();
            failures.push(format!("{name} ({}): {failed:?}", if ci { "ci" } else { "full" }));
        }
    }
    failures
}

const POINTING: [&str; 2] = ["fine_pointing", "slew"];

#[test]
fn every_law_flies_fine_pointing_and_the_slew_within_the_pass_table() {
    let laws: [&[(&str, &str)]; 6] = [
        &[("law", "quaternion")],
        &[("law", "euler_angle"), ("euler_sequence", "321")],
        &[("law", "dcm")],
        &[("law", "euler_axis")],
        &[("law", "pid")],
        &[("law", "time_optimal")],
    ];
    let mut failures = Vec::new();
    for keys in laws {
        let name = keys.iter().map(|(_, v)| *v).collect::<Vec<_>>().join(" ");
        failures.extend(check(&name, &variant(&POINTING, keys, |_| {})));
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// The gyro's bias set to zero (`direct` flies the gyro as measured).
fn bias_free(doc: &mut Table) {
    let gyro = doc["spacecraft"]["sensors"]["gyro"].clone();
    let mut gyro = gyro.as_table().unwrap().clone();
    gyro.insert("bias_deg_s".to_owned(), Toml::Array(vec![Toml::Float(0.0); 3]));
    let sensors = doc.get_mut("spacecraft").unwrap().get_mut("sensors").unwrap().as_table_mut().unwrap();
    sensors.insert("gyro".to_owned(), Toml::Table(gyro));
}

#[test]
fn every_attitude_source_flies_within_the_pass_table() {
    let mut failures = check("estimator mekf", &variant(&POINTING, &[("estimator", "mekf")], |_| {}));
    failures.extend(check("estimator gyroless, slew", &variant(&["slew"], &[("estimator", "gyroless")], |_| {})));
    failures.extend(check("estimator direct, no bias", &variant(&POINTING, &[("estimator", "direct")], bias_free)));
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn the_direct_source_carries_the_gyro_bias_into_the_pointing_as_the_pd_law_predicts() {
    let f = fly(&variant(&POINTING, &[("estimator", "direct")], |_| {}), false);
    // (K_d / K) b = (2 ζ / ω_n) b per axis, from the scenario's [fsw.pointing] and gyro bias.
    let (wn, zeta, bias) = (0.1, 0.9, [0.0014, -0.0008, 0.0011]);
    let predicted = bias.map(|b: f64| 2.0 * zeta / wn * b.abs());
    let final_error = axes(&f.summary, "final_error");
    println!("direct with bias: final error {final_error:?} deg, predicted |(2 zeta/wn) b| {predicted:?} deg");
    // The star tracker's 5 arcsec noise (0.0014 deg) and the orbit's slow torques move the
    // error by less than a fifth of the prediction on the largest axis.
    assert!((final_error[0].abs() - predicted[0]).abs() < 0.2 * predicted[0], "{final_error:?}");
    assert!(final_error.iter().zip(predicted).all(|(e, p)| e.abs() < 1.3 * p + 0.002), "{final_error:?}");
}

/// The spacecraft's gyro removed, and with it the checks that read it.
fn without_gyro(doc: &mut Table) {
    let sensors = doc.get_mut("spacecraft").unwrap().get_mut("sensors").unwrap().as_table_mut().unwrap();
    sensors.remove("gyro");
    let fdir = doc.get_mut("fsw").unwrap().get_mut("fdir").unwrap().as_table_mut().unwrap();
    fdir.remove("gyro_check_deg_s");
    fdir.remove("gyro_dropout_s");
}

/// The whole `[ci]` sequence on the `gyroless` source, gyro removed: from the 5°/s-per-axis
/// tumble B-dot and the wheels damp on the rate from the magnetometer's and the sun's
/// directions (the star tracker cannot track above 1°/s), sun acquisition flies the sun
/// law on it, and the star tracker's §7.2.6 rate takes over once it tracks. The
/// magnetometer's direction noise is its 50 nT on the ~30 µT field at 700 km: 0.1°.
#[test]
fn gyroless_in_every_mode_without_a_gyro_flies_the_ci_acquisition_within_its_pass_table() {
    let modes = ["rate_damping", "sun_acquisition", "fine_pointing", "slew"];
    let text = variant(&modes, &[("estimator", "gyroless")], |doc| {
        without_gyro(doc);
        let fsw = doc.get_mut("fsw").unwrap().as_table_mut().unwrap();
        let estimator: Table = toml::from_str("magnetometer_sigma_deg = 0.1").unwrap();
        fsw.insert("estimator".to_owned(), Toml::Table(estimator));
    });
    let f = fly(&text, true);
    let s = &f.summary;
    let peak = axes(s, "peak_pointing_error");
    println!("gyroless, no gyro, ci: modes entered {:?}", f.entered);
    println!(
        "gyroless, no gyro, ci: peak [{:.4}, {:.4}, {:.4}] deg  rms [{:.4}, {:.4}, {:.4}] deg after 1200 s",
        peak[0], peak[1], peak[2], f.rms[0], f.rms[1], f.rms[2]
    );
    let sequence: Vec<&str> = f.entered.iter().map(|(m, _)| *m).collect();
    assert_eq!(sequence, ["rate_damping", "sun_acquisition", "fine_pointing"]);
    let failed: Vec<&String> = s.keys().filter(|k| k.ends_with(".verdict") && s[*k] != "pass").collect();
    assert!(s["passed"] == Value::Bool(true), "{failed:?}");
    // [ci.pass]: 0.05 deg after 1200 s.
    assert!(peak.iter().all(|p| *p < 0.05), "{peak:?}");
}

/// `leo_rw_slew`'s spacecraft without its gyro, at rest on its fine-pointing target, in
/// `fine_pointing` on the `gyroless` source for one orbit.
fn gyroless_hold() -> String {
    let target = aocs::resolve::units::quaternion_321([81.8 * DEG, 0.0, -150.0 * DEG]);
    variant(&[], &[], |doc| {
        without_gyro(doc);
        let sc = doc.get_mut("spacecraft").unwrap().as_table_mut().unwrap();
        sc.insert("initial_attitude_q".to_owned(), Toml::Array(target.q.iter().map(|x| Toml::Float(*x)).collect()));
        sc.insert("initial_rate_deg_s".to_owned(), Toml::Array(vec![Toml::Float(0.0); 3]));
        let fsw = doc.get_mut("fsw").unwrap().as_table_mut().unwrap();
        fsw.insert("initial_mode".to_owned(), Toml::String("fine_pointing".to_owned()));
        let hold: Table =
            toml::from_str("mode = 'fine_pointing'\nestimator = 'gyroless'\nsafe_on = ['star_tracker_invalid']")
                .unwrap();
        fsw.insert("modes".to_owned(), Toml::Array(vec![Toml::Table(hold)]));
        doc.remove("timeline");
        doc.remove("pass");
        doc.remove("ci");
        doc.remove("dispersions");
    })
}

#[test]
fn gyroless_fine_pointing_on_the_star_tracker_alone_holds_within_0_02_deg_3_sigma() {
    let s = scenario::parse("gyroless_hold.toml", &gyroless_hold()).unwrap();
    let orbit = 2.0 * std::f64::consts::PI * (s.edge.orbit.semi_major_axis_m.powi(3) / 3.986_004_418e14).sqrt();
    let resolved = resolve(&s, &Overrides { duration: Some(orbit), ..Overrides::default() }).unwrap();
    let sensors = &resolved.plant.sensors;
    assert!(sensors.rate_gyros.is_empty() && sensors.rate_integrating_gyros.is_empty(), "the gyro is removed");
    let mut h = Harness::new(resolved).unwrap();
    let (mut sum, mut sq, mut rate_sq, mut n) = ([0.0; 3], [0.0; 3], 0.0, 0.0);
    while !h.finished() {
        if !h.step(&[]).unwrap() {
            continue;
        }
        let tm = h.last_output().telemetry;
        assert_eq!(tm.mode, aocs::fsw::modes::ModeId::FinePointing, "left fine pointing at {} s", h.time());
        let e = h.truth_error();
        for ((s, q), x) in sum.iter_mut().zip(sq.iter_mut()).zip(e.iter()) {
            *s += x;
            *q += x * x;
        }
        rate_sq += (tm.rate - h.plant().body_rate()).norm_squared();
        n += 1.0;
    }
    let three_sigma = std::array::from_fn::<f64, 3, _>(|i| 3.0 * (sq[i] / n - (sum[i] / n).powi(2)).sqrt() / DEG);
    let mean = sum.map(|s| s / n / DEG);
    let rate_rms = (rate_sq / n).sqrt();
    println!(
        "gyroless hold, one orbit: 3 sigma {three_sigma:?} deg, mean {mean:?} deg, rate error RMS {rate_rms:e} rad/s"
    );
    // The bounds: 0.02 deg 3 sigma per axis (the 5 arcsec star tracker is 0.0014 deg
    // 1 sigma) and a rate error RMS below 1e-4 rad/s (the raw difference of two 5 arcsec
    // samples 0.1 s apart is 3.4e-4 rad/s 1 sigma; the 1 rad/s filter takes it far below).
    assert!(three_sigma.iter().all(|s| *s < 0.02), "{three_sigma:?}");
    assert!(mean.iter().all(|m| m.abs() < 0.02), "{mean:?}");
    assert!(rate_rms < 1e-4, "{rate_rms}");
}
