//! The flight software tells a locked wheel from one whose drive failed, closed loop on
//! `configs/wheel_failure.toml` (four skewed wheels, fine pointing, the wheel check at
//! 0.05 N·m): the plant's `wheel_stuck` (rotor locked, its momentum to the body) is
//! detected as `wheel_stuck`, its `wheel_failure` (drive off, rotor coasting) as
//! `wheel_failure` alone; both isolate the wheel.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::Path;

use aocs::closed_loop::Harness;
use aocs::fsw::events::EventKind;
use aocs::fsw::modes::Fault;
use aocs::resolve::{Overrides, resolve};
use aocs::scenario;

/// The faults the flight software detected on the injected wheel, with `kind` injected.
fn detected(kind: &str) -> Vec<(Fault, u8)> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/wheel_failure.toml");
    let text =
        std::fs::read_to_string(path).unwrap().replace("kind = \"wheel_failure\"", &format!("kind = \"{kind}\""));
    let s = scenario::parse("wheel_failure.toml", &text).unwrap();
    let resolved = resolve(&s, &Overrides { ci: true, ..Overrides::default() }).unwrap();
    let mut h = Harness::new(resolved).unwrap();
    let mut found = Vec::new();
    while !h.finished() {
        if h.step(&[]).unwrap() {
            for e in h.last_output().telemetry.events.iter() {
                if let EventKind::FaultDetected(d) = e.kind {
                    found.push((d.fault, d.unit));
                }
            }
        }
    }
    found
}

#[test]
fn a_locked_wheel_is_reported_stuck_and_a_coasting_one_failed() {
    let stuck = detected("wheel_stuck");
    let failed = detected("wheel_failure");
    println!("wheel_stuck injected: {stuck:?}\nwheel_failure injected: {failed:?}");
    assert!(stuck.contains(&(Fault::WheelStuck, 1)), "{stuck:?}");
    assert!(!stuck.contains(&(Fault::WheelFailure, 1)), "{stuck:?}");
    assert!(failed.contains(&(Fault::WheelFailure, 1)), "{failed:?}");
    assert!(!failed.contains(&(Fault::WheelStuck, 1)), "{failed:?}");
}
