//! Closed loop, the wheels' Coulomb friction shows in the pointing where a wheel's speed
//! crosses zero, and stays within what the loop allows: `configs/leo_rw_slew.toml` flown
//! with and without `coulomb_friction_nm = 1e-4` on its four wheels (a small bearing's
//! Coulomb torque; Sidi Fig. C.4.2's model, viscous plus Coulomb).
//!
//! At a crossing the friction torque on the body flips by `2 T_C` along the wheel axis
//! `a_i`. The fine-pointing loop is the PD of Eq. 7.6.7 (`K = ω_n² I`, ζ = 0.9: the
//! step-disturbance overshoot is `e^{−πζ/√(1−ζ²)}` = 0.15 %), so a crossing moves body
//! axis k by at most `2 T_C |a_ik| / K_k`; all wheels crossing together at most the sum
//! over i. Checked after `pointing_after_s`: wheels do cross; the peak error per axis
//! grows by at least 30 % of one wheel's step (visible: the smoothed Coulomb term of a
//! slow crossing spreads the step over a time comparable to the loop's 11 s, so less than
//! the full step shows), and by no more than the all-wheels bound.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::Path;

use aocs::closed_loop::Harness;
use aocs::resolve::{Overrides, resolve};
use aocs::scenario;

const DEG: f64 = std::f64::consts::PI / 180.0;
const T_C: f64 = 1e-4;

/// Peak absolute pointing error per axis after `pointing_after_s` [rad] and the number
/// of wheel zero crossings in that span.
fn fly(coulomb: f64) -> ([f64; 3], usize) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/leo_rw_slew.toml");
    let text = std::fs::read_to_string(path)
        .unwrap()
        .replace("max_speed_rpm = 6000.0\n", &format!("max_speed_rpm = 6000.0\ncoulomb_friction_nm = {coulomb:e}\n"));
    let s = scenario::parse("leo_rw_slew.toml", &text).unwrap();
    let resolved = resolve(&s, &Overrides::default()).unwrap();
    let after = resolved.spec.criteria.pointing_after;
    let mut h = Harness::new(resolved).unwrap();
    let (mut peak, mut crossings, mut last) = ([0.0f64; 3], 0, None::<Vec<f64>>);
    while !h.finished() {
        if !h.step(&[]).unwrap() || h.time() < after {
            continue;
        }
        let e = h.truth_error();
        for (p, x) in peak.iter_mut().zip(e.iter()) {
            *p = p.max(x.abs());
        }
        let speeds = h.plant().wheel_speeds().to_vec();
        if let Some(prev) = &last {
            crossings += prev.iter().zip(&speeds).filter(|(a, b)| a.signum() != b.signum()).count();
        }
        last = Some(speeds);
    }
    (peak, crossings)
}

#[test]
fn coulomb_friction_shows_at_the_zero_crossings_within_the_loop_bound() {
    let (clean, _) = fly(0.0);
    let (rough, crossings) = fly(T_C);
    // Wheel axes of the pyramid (35.26 deg): |a_x|, |a_y| of the X and Y pairs, |a_z| of all.
    let (s, c) = (0.816_496_580_927_726, 0.577_350_269_189_626);
    let k = [0.01 * 120.0, 0.01 * 100.0, 0.01 * 80.0];
    let one = [2.0 * T_C * s / k[0], 2.0 * T_C * s / k[1], 2.0 * T_C * c / k[2]];
    let all = [2.0 * one[0], 2.0 * one[1], 4.0 * one[2]];
    let grown: Vec<f64> = rough.iter().zip(clean).map(|(r, c)| r - c).collect();
    println!(
        "crossings {crossings}; peak without {:?} deg, with {:?} deg; one wheel's step {:?} deg, all {:?} deg",
        clean.map(|x| x / DEG),
        rough.map(|x| x / DEG),
        one.map(|x| x / DEG),
        all.map(|x| x / DEG)
    );
    assert!(crossings > 0, "no wheel crossed zero");
    for axis in 0..3 {
        assert!(grown[axis] >= 0.3 * one[axis], "axis {axis}: grew {} rad", grown[axis]);
        assert!(grown[axis] <= all[axis] * 1.002, "axis {axis}: grew {} rad", grown[axis]);
    }
}
