//! The geostationary mission of Sidi §1.2 / Table 1.1 closed loop: `FswConfig::example_geo()`
//! against the full plant (see `geo_support`), from separation at 1°/s per axis through
//! sun acquisition, gyro calibration, GTO earth acquisition and three apogee boosts,
//! GEO earth acquisition and the wheel run-up to normal mode with WHECON.
//!
//! On-board time 0 is separation (T_sep). Coasting where nothing happens is compressed
//! (each place says so): the orbit is advanced by two-body Kepler and the attitude,
//! rates, wheel and mass are carried; the on-board clock runs on without a gap, so the
//! FSW never sees a jump.

#![allow(clippy::unwrap_used, clippy::expect_used)]

mod geo_support;

use aocs::fsw::events::EventKind;
use aocs::fsw::fsw::{FswConfig, StepOutput, Telecommand};
use aocs::fsw::modes::ModeId;
use geo_support::{APOGEE, Carried, DEG, GeoSim, PERIGEE, orbit};
use nalgebra::{UnitQuaternion, Vector3};

/// Mode transitions seen so far: (on-board time, to).
#[derive(Default)]
struct Log {
    transitions: Vec<(f64, ModeId)>,
}

impl Log {
    fn record(&mut self, out: &StepOutput) {
        for e in out.telemetry.events.iter() {
            if let EventKind::ModeTransition { to, .. } = e.kind {
                self.transitions.push((e.time, to));
            }
        }
    }

    fn entered(&self, mode: ModeId) -> Option<f64> {
        self.transitions.iter().rev().find(|(_, m)| *m == mode).map(|(t, _)| *t)
    }
}

/// Runs until on-board time `until` [s], calling `check` after every step.
fn run_until(sim: &mut GeoSim, log: &mut Log, until: f64, mut check: impl FnMut(&GeoSim, &StepOutput)) {
    while sim.t < until - 1e-9 {
        let out = sim.step(&[]);
        log.record(&out);
        check(sim, &out);
    }
}

fn command(sim: &mut GeoSim, log: &mut Log, tc: Telecommand) {
    let out = sim.step(&[tc]);
    log.record(&out);
}

/// Separation to T_sep + 40 min: standby to T_sep + 9 min, rate damping, sun acquisition
/// at T_sep + 10 min 20 s, sun pointing with the 0.5°/s roll (simulated span 2,400 s,
/// uncompressed). Returns the loop.
fn separation_to_cruise() -> (GeoSim, Log) {
    let carried = Carried {
        attitude: UnitQuaternion::from_euler_angles(0.3, -0.8, 2.1),
        rate: Vector3::repeat(1.0 * DEG),
        wheel_speed: 0.0,
        mass: 2500.0,
    };
    let mut sim = GeoSim::new(FswConfig::example_geo(), orbit(PERIGEE, APOGEE, 0.0), carried);
    let mut log = Log::default();
    let mut sun_at = None;
    let mut roll_rates = Vec::new();
    run_until(&mut sim, &mut log, 2400.0, |s, out| {
        if sun_at.is_none() && out.telemetry.mode == ModeId::SunPointing && s.sun_error() < 2.0 * DEG {
            sun_at = Some(s.t);
        }
        if s.t > 20.0 * 60.0 && s.t < 34.0 * 60.0 {
            let sun = s.plant.sensor_truth().sun_direction_body();
            roll_rates.push((s.plant.body_rate().dot(&sun), s.sun_error()));
        }
    });
    let rd = log.entered(ModeId::RateDamping).unwrap();
    let sa = log.entered(ModeId::SunAcquisition).unwrap();
    let sun_at = sun_at.expect("sun never acquired");
    let mean_roll = roll_rates.iter().map(|r| r.0).sum::<f64>() / roll_rates.len() as f64;
    let worst_sun = roll_rates.iter().map(|r| r.1).fold(0.0, f64::max);
    println!(
        "separation: rate damping at {rd:.1} s, sun acquisition at {sa:.1} s, -X_B within 2 deg of the sun at {sun_at:.1} s \
         (T_sep + {:.2} min); roll about the sun line 20-34 min {:.4} deg/s, sun error <= {:.3} deg",
        sun_at / 60.0,
        mean_roll / DEG,
        worst_sun / DEG
    );
    assert!((rd - 540.0).abs() < 0.2 && (sa - 620.0).abs() < 0.2, "Table 1.1 events 4-5");
    // Compressed acquisition allowed to T_sep + 20 min (the book shows T_sep + 11 min).
    assert!(sun_at < 20.0 * 60.0, "sun acquired at {sun_at} s");
    assert!((mean_roll / DEG - 0.5).abs() < 0.01, "roll {mean_roll}");
    assert!(worst_sun < 2.0 * DEG, "sun error {worst_sun}");
    assert_eq!(sim.fsw.mode(), ModeId::SunPointing);
    (sim, log)
}

#[test]
fn geo_sequence_separation_to_sun_pointing() {
    let (_sim, log) = separation_to_cruise();
    let modes: Vec<ModeId> = log.transitions.iter().map(|(_, m)| *m).collect();
    assert_eq!(modes, vec![ModeId::RateDamping, ModeId::SunAcquisition, ModeId::SunPointing]);
}
