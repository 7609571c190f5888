//! The rigid body against Basilisk 2.12.1 (fixtures and tolerances in
//! `fixtures/basilisk/README.md`): the plant integrates a scalar-last quaternion with RK4
//! at the fixture's step, which the README expects to agree to about 1e-12; the tolerances
//! below are the README's suggested ones (100x margin).

mod common;

use aocs_plant::dynamics::{RigidBody, RigidBodyConfig, WheelConfig};
use common::{Fixture, from_mrp, quaternion_difference};
use nalgebra::{Matrix3, Vector3};

const TOL_ATTITUDE: f64 = 1e-10;
const TOL_RATE: f64 = 1e-12;
const TOL_WHEEL: f64 = 1e-10;
const TOL_MOMENTUM: f64 = 1e-9;
const TOL_ENERGY: f64 = 1e-9;

fn inertia() -> Matrix3<f64> {
    Matrix3::from_diagonal(&Vector3::new(900.0, 800.0, 600.0))
}

/// Worst differences over all rows: (attitude, rate, wheel speed, H_N, T).
#[derive(Debug, Default)]
struct Worst {
    attitude: f64,
    rate: f64,
    wheel: f64,
    momentum: f64,
    energy: f64,
}

/// Runs `body` through the fixture at `steps_per_second` steps per second, with the motor
/// torques `u(t_k)` (t_k the double nearest `k / steps_per_second`) held over each step, and
/// records the worst differences.
fn compare(fx: &Fixture, body: &mut RigidBody, steps_per_second: f64, u: impl Fn(f64) -> Vec<f64>) -> Worst {
    let dt = 1.0 / steps_per_second;
    let mut worst = Worst::default();
    let mut k = 0usize;
    for row in &fx.rows {
        let t = row[fx.col("t_s")];
        while (k as f64) * dt < t - 0.5 * dt {
            body.step(dt, &u(k as f64 / steps_per_second), &Vector3::zeros());
            k += 1;
        }
        assert_eq!(k, (t / dt).round() as usize);
        worst.attitude = worst.attitude.max(quaternion_difference(body.quaternion(), fx.quaternion(row)));
        worst.rate = worst.rate.max((body.body_rate() - fx.vec3(row, "omega_BN_B_", "_radps")).amax());
        for (i, om) in body.wheel_speeds().iter().enumerate() {
            worst.wheel = worst.wheel.max((om - row[fx.col(&format!("Omega_{}_radps", i + 1))]).abs());
        }
        worst.momentum = worst.momentum.max((body.angular_momentum_inertial() - fx.vec3(row, "H_N_", "_Nms")).amax());
        worst.energy = worst.energy.max((body.kinetic_energy() - row[fx.col("T_rot_J")]).abs());
    }
    worst
}

#[test]
fn basilisk_case_a_torque_free_asymmetric_body() {
    let fx = Fixture::load("case_A_torque_free.csv");
    let mut body = RigidBody::try_new(RigidBodyConfig {
        inertia: inertia(),
        initial_attitude: from_mrp([0.1, 0.2, -0.3]),
        initial_rate: Vector3::new(0.1, -0.05, 0.08),
        ..RigidBodyConfig::default()
    })
    .unwrap();
    let w = compare(&fx, &mut body, 100.0, |_| vec![]);
    println!("case A worst: {w:?}");
    assert!(w.attitude < TOL_ATTITUDE && w.rate < TOL_RATE && w.momentum < TOL_MOMENTUM && w.energy < TOL_ENERGY);
}

#[test]
fn basilisk_case_b_three_wheels_zero_order_hold_torques() {
    let fx = Fixture::load("case_B_gyrostat_3rw_zoh.csv");
    let js = 0.07957747154594767;
    let wheel = |axis, speed| WheelConfig {
        axis_body: axis,
        spin_inertia: js,
        initial_speed: speed,
        max_motor_torque: Some(0.2),
    };
    let mut body = RigidBody::try_new(RigidBodyConfig {
        inertia: inertia(),
        wheels: vec![
            wheel(Vector3::x(), 10.471975511965976),
            wheel(Vector3::y(), 20.94395102393195),
            wheel(Vector3::z(), 31.41592653589793),
        ],
        initial_attitude: from_mrp([0.1, 0.2, -0.3]),
        initial_rate: Vector3::new(0.001, -0.01, 0.03),
        ..RigidBodyConfig::default()
    })
    .unwrap();
    // u_j(t_k) = 0.05 sin(2 pi t_k / 100 + (j - 1)), t_k the double nearest k/10.
    let u = |t: f64| (0..3).map(|j| 0.05 * (2.0 * std::f64::consts::PI * t / 100.0 + j as f64).sin()).collect();
    let w = compare(&fx, &mut body, 10.0, u);
    println!("case B worst: {w:?}");
    assert!(!body.input_flags().motor_torque_clipped);
    assert!(
        w.attitude < TOL_ATTITUDE
            && w.rate < TOL_RATE
            && w.wheel < TOL_WHEEL
            && w.momentum < TOL_MOMENTUM
            && w.energy < TOL_ENERGY
    );
}
