//! Construction checks, input sanitising and the internal-torque physics of `RigidBody`.

use aocs_plant::dynamics::{RigidBody, RigidBodyConfig, WheelConfig, inertia_tensor};
use aocs_plant::error::Problem;
use nalgebra::{Matrix3, Vector3};

fn wheel(axis: Vector3<f64>) -> WheelConfig {
    WheelConfig { axis_body: axis, spin_inertia: 0.05, initial_speed: 0.0, max_motor_torque: Some(0.1) }
}

fn config() -> RigidBodyConfig {
    RigidBodyConfig {
        inertia: inertia_tensor(900.0, 800.0, 600.0, 20.0, -15.0, 10.0),
        wheels: vec![wheel(Vector3::x()), wheel(Vector3::y()), wheel(Vector3::z())],
        initial_rate: Vector3::new(0.01, 0.02, -0.01),
        ..RigidBodyConfig::default()
    }
}

#[test]
fn products_of_inertia_enter_with_minus_signs_eq_4_2_9() {
    let i = inertia_tensor(10.0, 20.0, 30.0, 1.0, 2.0, 3.0);
    assert_eq!(i, Matrix3::new(10.0, -1.0, -2.0, -1.0, 20.0, -3.0, -2.0, -3.0, 30.0));
}

#[test]
fn rejects_unphysical_configurations_naming_the_parameter() {
    let err = |c: RigidBodyConfig| RigidBody::try_new(c).unwrap_err();
    let mut c = config();
    c.inertia.m12 += 1.0;
    assert_eq!(
        (err(c).parameter, err(config_with_inertia(Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 3.0)))).problem),
        ("inertia", Problem::Inconsistent)
    );
    let e = err(config_with_inertia(Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 1.0))));
    assert_eq!(e.problem, Problem::NotPositive);
    let mut c = config();
    c.wheels[1].axis_body = Vector3::zeros();
    let e = err(c);
    assert_eq!((e.parameter, e.index, e.problem), ("wheels.axis_body", Some(1), Problem::Singular));
    let mut c = config();
    c.wheels[2].spin_inertia = 0.0;
    assert_eq!(err(c).index, Some(2));
    let mut c = config();
    c.wheels[0].spin_inertia = 1000.0;
    assert_eq!(err(c).parameter, "wheels.spin_inertia");
    let mut c = config();
    c.initial_rate.x = f64::NAN;
    assert_eq!(err(c).problem, Problem::NotFinite);
}

fn config_with_inertia(inertia: Matrix3<f64>) -> RigidBodyConfig {
    RigidBodyConfig { inertia, ..config() }
}

#[test]
fn motor_torques_are_clipped_and_bad_inputs_flagged() {
    let mut b = RigidBody::try_new(config()).unwrap();
    b.step(0.1, &[1.0, -0.05, f64::NAN], &Vector3::zeros());
    assert_eq!(b.applied_motor_torques(), &[0.1, -0.05, 0.0]);
    let flags = b.input_flags();
    assert!(flags.motor_torque_clipped && flags.motor_torque_rejected);
    b.step(0.1, &[0.0, 0.0], &Vector3::new(f64::INFINITY, 0.0, 0.0));
    assert!(b.input_flags().motor_torque_rejected && b.input_flags().external_torque_rejected);
    assert!(b.body_rate().iter().all(|v| v.is_finite()));
    let before = b.quaternion();
    b.step(f64::NAN, &[0.0; 3], &Vector3::zeros());
    assert!(b.input_flags().step_rejected && b.quaternion() == before);
}

#[test]
fn motor_torque_is_internal_and_spins_the_wheel_against_the_body() {
    // Body at rest, wheel 1 on X: after t seconds of torque u the rotor's inertial axial
    // momentum is u t, the rest of the body (I - J about X) carries -u t, the total stays zero.
    let mut c = config();
    c.inertia = Matrix3::from_diagonal(&Vector3::new(900.0, 800.0, 600.0));
    c.initial_rate = Vector3::zeros();
    let mut b = RigidBody::try_new(c).unwrap();
    for _ in 0..100 {
        b.step(0.1, &[0.05, 0.0, 0.0], &Vector3::zeros());
    }
    let t = 10.0;
    assert!((b.wheel_momenta()[0] - 0.05 * t).abs() < 1e-12);
    assert!((b.body_rate().x * (900.0 - 0.05) + 0.05 * t).abs() < 1e-12);
    assert!(b.angular_momentum_inertial().norm() < 1e-13);
    // Energy input is the motor power integral: T = (u t)^2 / 2 (1/J + 1/(I - J)) here.
    let expected = 0.5 * (0.05 * t).powi(2) * (1.0 / 0.05 + 1.0 / (900.0 - 0.05));
    assert!((b.kinetic_energy() / expected - 1.0).abs() < 1e-9, "{} {}", b.kinetic_energy(), expected);
}

#[test]
fn external_torque_changes_inertial_momentum_at_its_rate() {
    let mut b = RigidBody::try_new(RigidBodyConfig { initial_rate: Vector3::zeros(), ..config() }).unwrap();
    let torque = Vector3::new(0.0, 0.0, 0.01);
    for _ in 0..10 {
        b.step(0.1, &[0.0; 3], &torque);
    }
    // Attitude stays near identity for this short, small push.
    assert!((b.angular_momentum_inertial() - torque * 1.0).norm() < 1e-9);
}
