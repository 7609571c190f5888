//! The `slew` mode flying the per-axis quasi-time-optimal law (Sidi §7.6) closed loop
//! on the plant's rigid body: Example 7.6.1's axis (I = 600 kg·m², T_max = 0.4 N·m,
//! ωn = 0.5 rad/s, ξ = 1, a 2° command) on three orthogonal wheels clipped at 0.4 N·m,
//! with the flight software's 10 Hz cycle (zero-order hold, no computation delay) and
//! perfect gyro and star tracker, through the runner's harness. Simulated span: 60 s.
//!
//! Bounds from the book (§7.6): the ideal bang-bang switch is at 7.236 s and the
//! rest-to-rest minimum time 2·sqrt(θ I / T_max) = 14.47 s: the first zero crossing of
//! the error comes no later than that plus one sample, and no earlier than
//! sqrt(2 θ I / T_max) = 10.23 s (full torque accelerating all the way); the overshoot is
//! below the 4.6 % that pure ZOH gives at a 0.2 s sample in Example 7.6.1,
//! twice this loop's sample.

#![allow(clippy::unwrap_used, clippy::expect_used)]

mod closed_loop_support;

use aocs::fsw::Vector3;
use aocs::fsw::attitude::Quaternion;
use aocs::fsw::fsw::{FswConfig, Telecommand};
use aocs::fsw::laws::LawChoice;
use aocs::fsw::modes::ModeId;
use aocs::fsw::slew::ThreeAxisTimeOptimalConfig;
use aocs::plant::PlantConfig;
use aocs::plant::dynamics::{RigidBodyConfig, WheelConfig, from_scalar_last};
use nalgebra::Matrix3;

const DEG: f64 = std::f64::consts::PI / 180.0;
const I: f64 = 600.0;
const T_MAX: f64 = 0.4;

fn config() -> FswConfig {
    let mut c = FswConfig::example_three_axis();
    c.inertia = Vector3::repeat(I);
    let w = c.wheels.as_mut().unwrap();
    w.set.count = 3;
    w.set.axes = [Vector3::x(), Vector3::y(), Vector3::z(), Vector3::zeros(), Vector3::zeros(), Vector3::zeros()];
    w.set.max_torque = [T_MAX, T_MAX, T_MAX, 0.0, 0.0, 0.0];
    w.inertia = [0.1, 0.1, 0.1, 0.0, 0.0, 0.0];
    w.null_space_gain = None;
    c.unloading = None;
    c.pointing.natural_frequency = 0.5;
    c.pointing.damping = 1.0;
    c.pointing.torque_limit = Vector3::repeat(T_MAX);
    c.slew.time_optimal = Some(ThreeAxisTimeOptimalConfig {
        inertia: c.inertia,
        torque_max: Vector3::repeat(T_MAX),
        wn: 0.5,
        zeta: 1.0,
        margin: 0.0,
        delay: 0.0,
    });
    if let Some(slew) = c.sequence.rules_mut(ModeId::Slew) {
        slew.profile.law = LawChoice::TimeOptimal;
    }
    c.sequence.initial = ModeId::FinePointing;
    c
}

/// Example 7.6.1's body (I = 600 kg·m² about every axis) at rest at the identity, on
/// three orthogonal 0.1 kg·m² wheels clipped at 0.4 N·m, with perfect sensors.
fn plant(config: &FswConfig) -> PlantConfig {
    let wheels = (0..3)
        .map(|i| WheelConfig {
            axis_body: nalgebra::Vector3::from(config.wheels.unwrap().set.axes[i]),
            spin_inertia: 0.1,
            initial_speed: 0.0,
            max_motor_torque: Some(T_MAX),
        })
        .collect();
    let body = RigidBodyConfig {
        inertia: Matrix3::from_diagonal_element(I),
        wheels,
        initial_attitude: from_scalar_last([0.0, 0.0, 0.0, 1.0]),
        ..RigidBodyConfig::default()
    };
    let mut p = PlantConfig::new(body, closed_loop_support::leo_orbit(0.0, 1000.0));
    p.sensors = closed_loop_support::perfect_sensors(3, config.period);
    p
}

#[test]
fn sidi_example_7_6_1_axis_slews_time_optimally_in_the_slew_mode() {
    let config = config();
    let mut sim = closed_loop_support::fly(config, plant(&config));
    let command = 2.0 * DEG;
    let target = Quaternion::from_axis_angle(&Vector3::x(), command);
    let dt = config.period;
    let mut tcs = vec![Telecommand::PointAt(target), Telecommand::GoToMode(ModeId::Slew)];
    let (mut first_reversal, mut first_crossing, mut peak) = (None, None, 0.0f64);
    let mut last_torque = 0.0;
    let mut modes = vec![];
    for _ in 0..600 {
        let t = sim.time();
        sim.step(&tcs).unwrap();
        tcs.clear();
        let out = *sim.last_output();
        if modes.last() != Some(&out.telemetry.mode) {
            modes.push(out.telemetry.mode);
        }
        // Body torque about X is minus the X wheel's momentum rate.
        let torque_x = -out.commands.wheel_torque[0];
        if first_reversal.is_none() && last_torque > 0.5 * T_MAX && torque_x < 0.0 {
            first_reversal = Some(t);
        }
        last_torque = torque_x;
        let attitude = sim.plant().attitude();
        let angle = 2.0 * attitude.coords.x.atan2(attitude.coords.w);
        let error = command - angle;
        if first_crossing.is_none() && error <= 0.0 {
            first_crossing = Some(t + dt);
        }
        if first_crossing.is_some() {
            peak = peak.max(-error);
        }
    }
    let reversal = first_reversal.expect("the torque never reversed");
    let crossing = first_crossing.expect("the error never crossed zero");
    let overshoot = peak / command;
    let minimum_time = 2.0 * (command * I / T_MAX).sqrt();
    let final_error = sim.true_attitude().error_to(&target).angle();
    println!(
        "time-optimal slew: reversal {reversal:.2} s (ideal 7.24), crossing {crossing:.2} s (bound {minimum_time:.2}), \
         overshoot {:.2} %, final {:.5} deg, modes {modes:?}",
        100.0 * overshoot,
        final_error / DEG
    );
    assert!((reversal - 7.236).abs() <= 0.05 * 7.236 + dt, "reversal at {reversal} s");
    let earliest = (2.0 * command * I / T_MAX).sqrt();
    assert!((earliest..=minimum_time + dt).contains(&crossing), "first crossing at {crossing} s");
    assert!(overshoot < 0.046, "overshoot {overshoot}");
    assert!(final_error < 0.01 * command, "final error {final_error} rad");
    assert_eq!(modes, vec![ModeId::Slew, ModeId::FinePointing], "the slew ends in fine pointing");
}
