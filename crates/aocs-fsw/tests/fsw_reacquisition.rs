//! The estimator recovers from a single bad gyro sample. Found by the hostile-input
//! property test: one plausible but wrong gyro sample (0.5 rad/s for one 0.1 s cycle)
//! moves the estimate 2.9 deg off, after which the innovation gate rejected every
//! star-tracker update for ever. The re-acquisition detector now re-initialises the
//! estimator from the star tracker once it has been rejected for `reacquire_after`.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests may panic

use aocs_fsw::Vector3;
use aocs_fsw::attitude::{Quaternion, propagate};
use aocs_fsw::events::EventKind;
use aocs_fsw::fsw::{Fsw, FswConfig, Reading, SensorFrame};
use aocs_fsw::modes::Fault;

#[test]
fn a_single_bad_gyro_sample_is_recovered_by_reacquisition() {
    let config = FswConfig::example_three_axis();
    let after = config.fdir.reacquire_after.unwrap();
    let mut fsw = Fsw::try_new(config).unwrap();
    let (q0, w) = (Quaternion::new(0.1, 0.2, 0.3, 0.9).try_normalize().unwrap(), Vector3::new(0.01, -0.02, 0.005));
    let glitch = 30;
    let mut rejected_from = None;
    let mut detected = None;
    for k in 1..400u32 {
        let t = f64::from(k) * config.period;
        let q = propagate(&q0, &w, t);
        let gyro = if k == glitch { w + Vector3::new(0.5, 0.0, 0.0) } else { w };
        let frame = SensorFrame {
            time: t,
            gyro: Reading::valid(gyro),
            star_tracker: Reading::valid(q),
            ..SensorFrame::default()
        };
        let out = fsw.step(&frame, &[]);
        if out.telemetry.updates.star_tracker_gated {
            rejected_from.get_or_insert(t);
        }
        for e in out.telemetry.events.iter() {
            if let EventKind::FaultDetected(d) = e.kind {
                assert_eq!(d.fault, Fault::StarTrackerRejected, "{d:?}");
                detected.get_or_insert((t, d));
            }
        }
        let error = out.telemetry.attitude.error_to(&q).angle();
        if k < glitch {
            assert!(error < 1e-6);
        }
        if detected.is_some_and(|(at, _)| t > at) {
            assert!(out.telemetry.updates.star_tracker && error < 1e-4, "{error} rad at {t} s");
        }
    }
    let from = rejected_from.expect("the glitch was not rejected by the gate");
    let (at, d) = detected.expect("no re-acquisition");
    println!("star tracker rejected from {from:.1} s, re-acquired at {at:.1} s ({:.1} s)", d.measured);
    assert!((at - from - after).abs() <= config.period + 1e-9, "re-acquired {} s after the rejection began", at - from);
}
