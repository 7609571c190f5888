//! `configs/geo_normal_whecon.toml` over a sidereal day with and without the earth
//! sensor's 0.03° noise: over the hours the sun is behind the solar-pressure plate (no
//! solar torque), zero-mean noise must leave no mean roll. The mechanism this guards
//! against: WHECON's filter started at rest on one noisy sample `n₀` gives the roll
//! impulse `k_xd n₀` (and `−a_ψ k_xd n₀` on yaw) whose response through the slow WHECON
//! poles of Sidi Eq. 8.3.19 (ξω_n1 ≈ 3.2·10⁻⁵ rad/s, 8.6 h) lasted the whole night
//! (`fsw::bias_modes`: the filter now settles before its torque is applied).

#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::Path;

use aocs::closed_loop::Harness;
use aocs::fsw::estimation::angles_from_nadir;
use aocs::resolve::{Overrides, resolve};
use aocs::scenario;

/// Mean true roll [deg] over the steps without solar torque, and their number.
fn mean_roll_without_solar_torque(noise: bool) -> (f64, usize) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/geo_normal_whecon.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let mut s = scenario::parse("geo_normal_whecon.toml", &text).unwrap();
    if !noise {
        s.edge.spacecraft.sensors.earth_sensor.as_mut().unwrap().noise_deg = 0.0;
    }
    let mut sim = Harness::new(resolve(&s, &Overrides::default()).unwrap()).unwrap();
    let (mut sum, mut count) = (0.0, 0usize);
    while !sim.finished() {
        if !sim.step(&[]).unwrap() {
            continue;
        }
        let plant = sim.plant();
        if plant.torques().solar_pressure.norm() > 0.0 {
            continue;
        }
        let n = plant.sensor_truth().nadir_body();
        sum += angles_from_nadir(&aocs::fsw::Vector3::new(n.x, n.y, n.z)).roll;
        count += 1;
    }
    ((sum / count as f64).to_degrees(), count)
}

#[test]
fn geo_normal_whecon_earth_sensor_noise_leaves_no_roll_bias_without_solar_torque() {
    let (noisy, n) = mean_roll_without_solar_torque(true);
    let (clean, m) = mean_roll_without_solar_torque(false);
    println!(
        "mean true roll without solar torque: {noisy:.5} deg with noise, {clean:.5} deg without ({n} and {m} steps)"
    );
    // About half the day is in the plate's shadow.
    assert!(n > 300_000 && n.abs_diff(m) < 600, "{n} {m}");
    assert!((noisy - clean).abs() < 0.01, "noise moves the mean roll by {} deg", noisy - clean);
}
