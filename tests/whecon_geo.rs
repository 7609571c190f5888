//! WHECON closed loop against the plant's rigid body with a momentum wheel at GEO
//! (Sidi Example 8.3.2): roll from the earth sensor only, yaw never measured.

use aocs_fsw::bias::analysis::{BiasVehicle, BiasVehicleConfig};
use aocs_fsw::bias::pitch::{PitchConfig, PitchController};
use aocs_fsw::bias::whecon::{Whecon, WheconConfig, WheconSpec, design_whecon, whecon_steady_state};
use aocs_plant::dynamics::rigid_body::{RigidBody, RigidBodyConfig, WheelConfig, inertia_tensor};
use nalgebra::{Matrix3, UnitQuaternion, Vector3};

const WO: f64 = 7.2921e-5;
const H: f64 = 20.0;
const WHEEL_J: f64 = 0.5;

/// Passive DCM from inertial to the orbit frame R (Z_R nadir, Y_R = −orbit normal),
/// which rotates at −ω_o about Y_R (Sidi Eq. 4.7.20) and coincides with I at t = 0.
fn dcm_orbit_from_inertial(t: f64) -> Matrix3<f64> {
    let (s, c) = (-WO * t).sin_cos();
    Matrix3::new(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c)
}

/// Roll, pitch, yaw (3-2-1) of the body relative to R from `A_BR` [rad].
fn euler_321(a: &Matrix3<f64>) -> (f64, f64, f64) {
    (a[(1, 2)].atan2(a[(2, 2)]), -a[(0, 2)].asin(), a[(0, 1)].atan2(a[(0, 0)]))
}

#[test]
fn sidi_example_8_3_2_whecon_two_geo_days_against_the_rigid_body() {
    let (ix, iy, iz) = (800.0, 900.0, 1000.0);
    let vehicle =
        BiasVehicle::try_new(BiasVehicleConfig { roll_inertia: ix, yaw_inertia: iz, momentum_bias: H, orbit_rate: WO })
            .unwrap();
    let gains = design_whecon(&vehicle, &WheconSpec { torque_x: 5e-6, roll_error: 0.05f64.to_radians(), damping: 0.7 })
        .unwrap();
    let mut whecon = Whecon::try_new(WheconConfig { gains, filter_corner: 0.2 }).unwrap();
    let mut pitch = PitchController::try_new(PitchConfig {
        proportional: iy * 0.01,
        derivative: 2.0 * 0.7 * 0.1 * iy,
        filter_corner: 0.5,
    })
    .unwrap();
    let inertia = inertia_tensor(ix, iy, iz, 0.0, 0.0, 0.0);
    let mut body = RigidBody::try_new(RigidBodyConfig {
        inertia,
        wheels: vec![WheelConfig {
            axis_body: Vector3::y(),
            spin_inertia: WHEEL_J,
            initial_speed: -H / WHEEL_J,
            max_motor_torque: None,
        }],
        initial_attitude: UnitQuaternion::identity(),
        initial_rate: Vector3::new(0.0, -WO, 0.0),
        ..RigidBodyConfig::default()
    })
    .unwrap();
    let disturbance = Vector3::new(5e-6, 0.0, 5e-6);
    let dt = 0.5;
    let steps = (2.0 * 86_164.0 / dt) as usize;
    let (mut roll_sum, mut roll_count, mut max_yaw, mut yaw_end) = (0.0, 0usize, 0.0f64, 0.0);
    for k in 0..steps {
        let t = k as f64 * dt;
        let a_bi = body.dcm_body_from_inertial();
        let a_br = a_bi * dcm_orbit_from_inertial(t).transpose();
        let (roll, theta, yaw) = euler_321(&a_br);
        // Earth sensor: roll and pitch only.
        let ry = whecon.step(roll, dt);
        let py = pitch.step(theta, dt);
        let control = Vector3::new(ry.torque_x, 0.0, ry.torque_z);
        body.step_with(dt, &[py.wheel_torque], |time, q, _| {
            // Gravity gradient 3ω_o² ĉ × (I ĉ) with ĉ the nadir in body axes.
            let a_br = q.to_rotation_matrix().into_inner().transpose() * dcm_orbit_from_inertial(time).transpose();
            let nadir = a_br * Vector3::z();
            disturbance + control + 3.0 * WO * WO * nadir.cross(&(inertia * nadir))
        });
        if t > 86_164.0 {
            roll_sum += roll;
            roll_count += 1;
        }
        max_yaw = max_yaw.max(yaw.abs());
        yaw_end = yaw;
    }
    let roll_mean = (roll_sum / roll_count as f64).to_degrees();
    let (roll_ss, yaw_ss) = whecon_steady_state(&vehicle, &gains, 5e-6, 5e-6);
    println!(
        "WHECON GEO: mean roll day 2 = {roll_mean:.5} deg (analytic {:.5}), yaw end = {:.4} deg (analytic {:.4}), max |yaw| = {:.4} deg",
        roll_ss.to_degrees(),
        yaw_end.to_degrees(),
        yaw_ss.to_degrees(),
        max_yaw.to_degrees()
    );
    assert!((roll_mean - 0.050).abs() < 0.005, "roll {roll_mean}");
    assert!(max_yaw.to_degrees() < 0.4, "yaw {}", max_yaw.to_degrees());
    // The wheel kept its bias (pitch loop on the wheel).
    let h_wheel = body.wheel_momenta()[0];
    assert!((h_wheel + H).abs() < 0.05 * H, "{h_wheel}");
}
