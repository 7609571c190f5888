//! The gyro's noise as the scenario configures it: six hours of its static output, taken
//! from the plant the runner resolves (`[spacecraft.sensors.gyro]` with
//! `angle_random_walk_deg_rt_h` N and `rate_random_walk_deg_h_rt_h` K), have the
//! overlapping Allan deviation of IEEE Std 952 (the relations the plant's gyro module
//! states): `sigma(tau)^2 = N^2/tau + K^2 tau/3`, the angle random walk's `N/sqrt(tau)`
//! where it dominates and the rate random walk's `K sqrt(tau/3)` where that one does.
//!
//! N and K are chosen so that `N/K = 1.5 s`: the angle random walk holds at least 95 % of
//! the Allan variance for `tau <= 0.39 N/K = 0.59 s` and the rate random walk for
//! `tau >= 7.55 N/K = 11.3 s` (`N^2/tau` against `K^2 tau/3`), so at the 10 Hz gyro rate
//! three octaves (0.1, 0.2, 0.4 s) are the angle random walk's and three or more (12.8 s
//! on) the rate random walk's inside six hours; there the dominant term alone gives the
//! deviation to within 2.6 % (`1 - sqrt(0.95)`). The body is at rest (no environment
//! torque, no actuator), so the output is the noise alone.
//!
//! Tolerance: the estimate at each octave tau is the mean of the three axes' overlapping
//! Allan variances, a chi-square variable of `nu` equivalent degrees of freedom, so its
//! deviation has a relative standard error of `1/sqrt(2 nu)`. For the overlapping
//! estimator on `n` angle points at averaging factor `m`, `nu` is
//! `(3(n-1)/(2m) - 2(n-2)/n) 4m^2/(4m^2+5)` for white rate noise and
//! `(n-2)/m ((n-1)^2 - 3m(n-1) + 4m^2)/(n-3)^2` for a random-walk rate (the smaller of the
//! two is used at every tau), three times that over three axes. The test
//! asserts 10 % at every octave tau whose standard error is at most 10 %/3.5, so a
//! correct gyro fails with a probability below 5e-4 per point.

mod runner_support;
use runner_support::three_wheels;

use aocs::resolve::{Overrides, resolve};
use aocs::scenario;
use aocs_plant::plant::{ActuatorInputs, Plant};

/// Angle random walk N [deg/√h].
const ARW_DEG_RT_H: f64 = 0.01;
/// Rate random walk K [deg/h/√h], so that N/K = 1.5 s (1 deg/√h per 1 deg/h/√h is
/// 3600 s).
const RRW_DEG_H_RT_H: f64 = 24.0;
/// Gyro (FSW) rate [Hz].
const RATE_HZ: f64 = 10.0;
/// Length of the record \[s\].
const RECORD_S: f64 = 6.0 * 3600.0;

/// A spacecraft at rest, its wheels (which the flight software needs) at rest and
/// commanded nothing, with only the gyro, in a torque-free orbit.
fn scenario_text() -> String {
    format!(
        concat!(
            r#"
schema_version = 1
name = "gyro_allan"
[sim]
duration_s = {RECORD_S}
dt_s = 0.1
fsw_rate_hz = {RATE_HZ}
log_rate_hz = 1.0
[spacecraft]
mass_kg = 100.0
inertia_kg_m2 = [[10.0, 0.0, 0.0], [0.0, 12.0, 0.0], [0.0, 0.0, 8.0]]
"#,
            three_wheels!(),
            r#"[spacecraft.sensors.gyro]
angle_random_walk_deg_rt_h = {ARW_DEG_RT_H}
rate_random_walk_deg_h_rt_h = {RRW_DEG_H_RT_H}
[orbit]
gravity_gradient = false
"#
        ),
        RECORD_S = RECORD_S,
        RATE_HZ = RATE_HZ,
        ARW_DEG_RT_H = ARW_DEG_RT_H,
        RRW_DEG_H_RT_H = RRW_DEG_H_RT_H,
    )
}

/// The overlapping Allan variance at averaging factor `m` of the angle record `theta`
/// (the integrated rate, one point per sample period `tau0` \[s\]) [(rad/s)^2]:
/// `sum (theta[k+2m] - 2 theta[k+m] + theta[k])^2 / (2 tau^2 (n - 2m))`, tau = m tau0.
fn overlapping_allan_variance(theta: &[f64], m: usize, tau0: f64) -> f64 {
    let n = theta.len();
    let tau = m as f64 * tau0;
    let sum: f64 = (0..n - 2 * m).map(|k| (theta[k + 2 * m] - 2.0 * theta[k + m] + theta[k]).powi(2)).sum();
    sum / (2.0 * tau * tau * (n - 2 * m) as f64)
}

/// Equivalent degrees of freedom of the overlapping Allan variance of a random-walk
/// rate, `n` angle points at averaging factor `m` [-] (the smaller of the two noises').
fn degrees_of_freedom(n: usize, m: usize) -> f64 {
    let (n, m) = (n as f64, m as f64);
    let rate_random_walk = (n - 2.0) / m * ((n - 1.0).powi(2) - 3.0 * m * (n - 1.0) + 4.0 * m * m) / (n - 3.0).powi(2);
    let white = (3.0 * (n - 1.0) / (2.0 * m) - 2.0 * (n - 2.0) / n) * 4.0 * m * m / (4.0 * m * m + 5.0);
    rate_random_walk.min(white)
}

#[test]
fn allan_deviation_of_six_hours_static_matches_the_configured_arw_and_rrw() {
    let s = scenario::parse("gyro_allan.toml", &scenario_text()).unwrap();
    let resolved = resolve(&s, &Overrides::default()).unwrap();
    let mut plant = Plant::try_new(resolved.plant).unwrap();
    let tau0 = 1.0 / RATE_HZ;
    let samples = (RECORD_S * RATE_HZ).round() as usize;
    let inputs = ActuatorInputs::zeros(3, 0, 0);
    // The angle record per axis: theta[0] = 0, theta[k+1] = theta[k] + omega_k tau0.
    let mut theta = [vec![0.0; samples + 1], vec![0.0; samples + 1], vec![0.0; samples + 1]];
    for k in 0..samples {
        let reading = plant.sense().rate_gyros[0];
        assert!(reading.valid && (reading.time - k as f64 * tau0).abs() < 1e-6, "sample {k} at {}", reading.time);
        for (axis, record) in theta.iter_mut().enumerate() {
            record[k + 1] = record[k] + reading.value[axis] * tau0;
        }
        plant.step(tau0, &inputs);
    }
    assert_eq!(plant.body_rate(), nalgebra::Vector3::zeros(), "the body must stay at rest");

    // In SI: N [rad/√s] = N [deg/√h] (π/180) / √3600, K [rad/s^1.5] = K [deg/h/√h] (π/180) / 3600^1.5.
    let n = ARW_DEG_RT_H.to_radians() / 3600f64.sqrt();
    let k = RRW_DEG_H_RT_H.to_radians() / 3600f64.powf(1.5);
    let (mut arw_points, mut rrw_points) = (0, 0);
    println!("   tau [s]   sigma [rad/s]   N/sqrt(tau)   K sqrt(tau/3)   ratio   std error");
    for octave in 0.. {
        let m = 1usize << octave;
        let error = 1.0 / (2.0 * 3.0 * degrees_of_freedom(samples + 1, m)).sqrt();
        if error > 0.1 / 3.5 {
            break;
        }
        let tau = m as f64 * tau0;
        let avar = theta.iter().map(|t| overlapping_allan_variance(t, m, tau0)).sum::<f64>() / 3.0;
        let (white, walk) = (n * n / tau, k * k * tau / 3.0);
        let ratio = (avar / (white + walk)).sqrt();
        println!(
            "{tau:10.1}   {:13.4e}   {:11.4e}   {:13.4e}   {ratio:.4}   {error:.4}",
            avar.sqrt(),
            white.sqrt(),
            walk.sqrt()
        );
        assert!((ratio - 1.0).abs() < 0.1, "tau = {tau} s: sigma / model = {ratio}");
        // Where one term dominates, it alone is the deviation: N/sqrt(tau), K sqrt(tau/3).
        for (term, points, name) in [(white, &mut arw_points, "N/sqrt(tau)"), (walk, &mut rrw_points, "K sqrt(tau/3)")]
        {
            if term >= 0.95 * (white + walk) {
                let ratio = (avar / term).sqrt();
                assert!((ratio - 1.0).abs() < 0.1, "tau = {tau} s: sigma / {name} = {ratio}");
                *points += 1;
            }
        }
    }
    assert!(arw_points >= 3 && rrw_points >= 3, "{arw_points} ARW-dominated, {rrw_points} RRW-dominated tau points");
}
