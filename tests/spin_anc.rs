//! Sidi Example 6.3.1: active nutation control of a minor-axis spinner on an
//! energy-dissipating plant (the plant's rigid body with a fluid-damped wheel on Y_B,
//! the passive damper of §6.6.1, which destabilises a minor-axis spin).

use aocs_fsw::spin::anc::{Anc, AncAxes, AncConfig, spinner_nutation_frequency};
use aocs_plant::dynamics::rigid_body::{RigidBody, RigidBodyConfig, WheelConfig, inertia_tensor};
use nalgebra::{UnitQuaternion, Vector3};

const DAMPER_J: f64 = 1.0;
/// Viscous coefficient of the damper wheel [N·m·s].
const DAMPER_D: f64 = 2.0;

/// Nutation angle: between body Z and the total angular momentum [rad].
fn nutation_angle(body: &RigidBody) -> f64 {
    let h = body.angular_momentum_body();
    (h.x.hypot(h.y)).atan2(h.z)
}

/// Runs 60 s from ω = (0.5, 0, 10) rad/s; returns (initial, final envelope, energy drop).
fn run(with_anc: bool) -> (f64, f64, f64) {
    let inertia = inertia_tensor(100.0, 140.0, 40.0, 0.0, 0.0, 0.0);
    let mut body = RigidBody::try_new(RigidBodyConfig {
        inertia,
        wheels: vec![WheelConfig {
            axis_body: Vector3::y(),
            spin_inertia: DAMPER_J,
            initial_speed: 0.0,
            max_motor_torque: None,
        }],
        initial_attitude: UnitQuaternion::identity(),
        initial_rate: Vector3::new(0.5, 0.0, 10.0),
        ..RigidBodyConfig::default()
    })
    .unwrap();
    let dt = 0.001;
    let mut anc = Anc::try_new(AncConfig {
        band_low: 3.0,
        band_high: 10.0,
        torque: 12.0 * 0.5,
        on_threshold: 0.02,
        off_threshold: 0.005,
        sample_time: 5.0 * dt,
        axes: AncAxes::X,
    })
    .unwrap();
    let initial = nutation_angle(&body);
    let energy0 = body.kinetic_energy();
    let mut torque = Vector3::zeros();
    let mut envelope: f64 = 0.0;
    let steps = 60_000;
    for k in 0..steps {
        if with_anc && k % 5 == 0 {
            torque = anc.step(&body.body_rate()).torque;
        }
        // Fluid damper: motor torque −D Ω on the wheel (Ω relative to the body).
        let damper = -DAMPER_D * body.wheel_speeds()[0];
        body.step(dt, &[damper], &torque);
        if k > steps - 2000 {
            envelope = envelope.max(nutation_angle(&body));
        }
    }
    (initial, envelope, energy0 - body.kinetic_energy())
}

#[test]
fn sidi_example_6_3_1_anc_damps_the_dissipative_minor_axis_spinner() {
    let w = spinner_nutation_frequency(&Vector3::new(100.0, 140.0, 40.0), 10.0);
    assert!(w > 3.0 && w < 10.0);
    let (initial, free, dissipated) = run(false);
    let (_, controlled, _) = run(true);
    println!(
        "Example 6.3.1: nutation {:.3} deg initially, {:.3} deg after 60 s free, {:.4} deg after 60 s with ANC",
        initial.to_degrees(),
        free.to_degrees(),
        controlled.to_degrees()
    );
    assert!(dissipated > 0.0);
    assert!(free > 1.1 * initial, "free {free} vs {initial}");
    assert!(controlled < 0.1 * initial, "controlled {controlled} vs {initial}");
}
