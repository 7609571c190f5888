//! Forced fault in GEO normal mode (`FswConfig::example_geo()` against the full plant,
//! see `geo_support`): the earth sensor goes invalid for longer than its allowed 60 s,
//! the mode manager falls back to `safe`, which acquires the sun; after the sensor
//! returns, one ground command brings the spacecraft back through `earth_acquisition`
//! (and `station_keeping`) to `normal`. Safe mode held the sun only, so the attitude
//! about the sun line is unknown: earth acquisition rolls about the sun line at the
//! sun-pointing roll rate until the earth sensor sees the earth (Sidi §1.2, Table 1.1
//! event 11), then points +Z_B to nadir. Simulated span about 1 h 20 min, uncompressed.

#![allow(clippy::unwrap_used, clippy::expect_used)]

mod geo_support;

use aocs::fsw::events::{EventKind, TransitionCause};
use aocs::fsw::fsw::{FswConfig, Telecommand};
use aocs::fsw::modes::{Fault, ModeId};
use geo_support::{Carried, DEG, GeoSim, MU, orbit};
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

const GEO: f64 = 42_164_000.0;

#[test]
fn earth_sensor_outage_in_normal_goes_to_safe_and_back_by_telecommand() {
    let state = orbit(GEO, GEO, 0.3, 1.1);
    // Nadir attitude: Z_B to the earth, Y_B on the negative orbit normal, wheel at speed.
    let z = -state.position.normalize();
    let y = -state.angular_momentum().normalize();
    let body = Matrix3::from_columns(&[y.cross(&z), y, z]);
    let rate = (MU / GEO.powi(3)).sqrt();
    let carried = Carried {
        attitude: UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(body)),
        rate: Vector3::new(0.0, -rate, 0.0),
        wheel_speed: -35.0 / 0.07,
        mass: 1400.0,
    };
    let mut sim = GeoSim::new(FswConfig::example_geo(), state, carried);
    let mut transitions = Vec::new();
    let record = |out: &aocs::fsw::fsw::StepOutput, list: &mut Vec<(f64, ModeId, TransitionCause)>| {
        for e in out.telemetry.events.iter() {
            if let EventKind::ModeTransition { to, cause, .. } = e.kind {
                list.push((e.time, to, cause));
            }
        }
    };
    let out = sim.step(&[Telecommand::GoToMode(ModeId::StationKeeping)]);
    record(&out, &mut transitions);
    while sim.t() < 1200.0 {
        let out = sim.step(&[]);
        record(&out, &mut transitions);
    }
    assert_eq!(sim.fsw().mode(), ModeId::Normal, "{transitions:?}");
    // The outage.
    sim.fail_earth_sensor();
    let failed_at = sim.t();
    let mut sun_at = None;
    while sim.t() < failed_at + 40.0 * 60.0 {
        let out = sim.step(&[]);
        record(&out, &mut transitions);
        if sim.fsw().mode() == ModeId::Safe && sun_at.is_none() && sim.sun_error() < 2.0 * DEG {
            sun_at = Some(sim.t());
        }
    }
    let (safe_at, _, cause) = *transitions.iter().find(|(_, m, _)| *m == ModeId::Safe).expect("no safe mode");
    let sun_at = sun_at.expect("safe mode never acquired the sun");
    // Recovery: the sensor is back, and the ground commands earth acquisition once the
    // earth is out of its view (safe mode holds the sun only, so where the earth lies
    // about the sun line is left to chance; the search is what this test is about).
    sim.restore_earth_sensor();
    let restored_at = sim.t();
    loop {
        let out = sim.step(&[]);
        record(&out, &mut transitions);
        if !sim.harness.frame().earth.valid {
            break;
        }
        assert!(sim.t() < restored_at + 60.0 * 60.0, "the earth stayed in the sensor's view an hour in safe mode");
    }
    let out = sim.step(&[Telecommand::GoToMode(ModeId::EarthAcquisition)]);
    record(&out, &mut transitions);
    let recovered_at = sim.t();
    let mut earth_error: f64 = 0.0;
    let (mut search_roll, mut earth_seen) = (0.0f64, false);
    while sim.t() < recovered_at + 30.0 * 60.0 {
        let out = sim.step(&[]);
        record(&out, &mut transitions);
        earth_seen |= sim.harness.frame().earth.valid;
        if !earth_seen {
            let sun = sim.plant().sensor_truth().sun_direction_body();
            search_roll = search_roll.max(sim.plant().body_rate().dot(&sun));
        }
        if sim.fsw().mode() == ModeId::Normal {
            earth_error = earth_error.max(sim.earth_error());
        }
    }
    // The search rolled about the sun line at the configured 0.5 deg/s (the rate loop
    // holds it within 10 %) before the earth came into view.
    assert!((search_roll - 0.5 * DEG).abs() < 0.05 * DEG, "roll about the sun line {} deg/s", search_roll / DEG);
    println!(
        "fault: earth sensor lost at {failed_at:.0} s, safe at +{:.1} s ({cause:?}), sun within 2 deg at +{:.1} min; \
         back in normal at +{:.1} min after the command, earth error in normal <= {:.3} deg",
        safe_at - failed_at,
        (sun_at - safe_at) / 60.0,
        (transitions.last().unwrap().0 - recovered_at) / 60.0,
        earth_error / DEG
    );
    assert_eq!(cause, TransitionCause::Fault(Fault::EarthLost));
    assert!((safe_at - failed_at - 60.0).abs() < 0.5, "the allowed outage is 60 s");
    assert!(sun_at - safe_at < 30.0 * 60.0);
    let modes: Vec<ModeId> = transitions.iter().map(|(_, m, _)| *m).collect();
    assert_eq!(
        modes,
        vec![
            ModeId::StationKeeping,
            ModeId::Normal,
            ModeId::Safe,
            ModeId::EarthAcquisition,
            ModeId::StationKeeping,
            ModeId::Normal
        ]
    );
    assert_eq!(sim.fsw().mode(), ModeId::Normal);
    assert!(earth_error < 0.1 * DEG);
}
