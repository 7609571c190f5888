//! Basilisk case C (fixture README): gravity-gradient torque on I = diag(900, 800, 600)
//! kg m^2 in a circular 700 km orbit, attitude unstable and tumbling through all
//! orientations relative to the Hill frame over two orbits. The orbit is propagated with
//! RK4 at the same step and the torque is evaluated at every attitude stage at the
//! Hermite-interpolated position (fourth-order accurate, so the difference from
//! Basilisk's joint state vector is at the level of the integration error, ~1e-12).

mod common;

use aocs_plant::dynamics::{RigidBody, RigidBodyConfig, dcm_body_from_inertial, from_scalar_last};
use aocs_plant::environment::gravity_gradient_torque;
use aocs_plant::integrator::{Rk4, hermite_position};
use common::{Fixture, from_mrp, quaternion_difference};
use nalgebra::{Matrix3, Vector3};

const MU: f64 = 3.986004415e14;

#[test]
fn basilisk_case_c_gravity_gradient_torque_formula() {
    let fx = Fixture::load("case_C_gravity_gradient.csv");
    let inertia = Matrix3::from_diagonal(&Vector3::new(900.0, 800.0, 600.0));
    let mut worst = 0.0f64;
    for row in &fx.rows {
        let a = dcm_body_from_inertial(&from_scalar_last(fx.quaternion(row)));
        let torque = gravity_gradient_torque(MU, &(a * fx.vec3(row, "r_N_", "_m")), &inertia);
        let expected = fx.vec3(row, "L_gg_B_", "_Nm");
        worst = worst.max((torque - expected).amax() / expected.norm().max(1e-12));
    }
    println!("worst relative torque difference {worst:e}");
    assert!(worst < 1e-10);
}

#[test]
fn basilisk_case_c_tumbling_body_in_circular_orbit() {
    let fx = Fixture::load("case_C_gravity_gradient.csv");
    let inertia = Matrix3::from_diagonal(&Vector3::new(900.0, 800.0, 600.0));
    let mut body = RigidBody::try_new(RigidBodyConfig {
        inertia,
        initial_attitude: from_mrp([0.2033341964217472, 0.05990259263642082, 0.13787170199922943]),
        initial_rate: Vector3::new(-3.7000676926581735e-05, 3.69781371139229e-05, 0.001058915300324678),
        ..RigidBodyConfig::default()
    })
    .unwrap();
    let mut orbit =
        [6129845.847248793, 3539068.1499999994, 0.0, -2653.1660628656605, 4595.418421800807, 5306.332125731321];
    let mut rk4 = Rk4::new(6);
    let mut two_body = |_t: f64, x: &[f64], dx: &mut [f64]| {
        let r = Vector3::new(x[0], x[1], x[2]);
        let a = -r * (MU / r.norm().powi(3));
        dx[..3].copy_from_slice(&x[3..]);
        dx[3..].copy_from_slice(a.as_slice());
    };
    let dt = 0.1;
    let (mut worst_q, mut worst_w, mut worst_r) = (0.0f64, 0.0f64, 0.0f64);
    let mut k = 0usize;
    for row in &fx.rows {
        let t = row[fx.col("t_s")];
        while (k as f64) * dt < t - 0.5 * dt {
            let t0 = body.time();
            let (r0, v0) = (Vector3::new(orbit[0], orbit[1], orbit[2]), Vector3::new(orbit[3], orbit[4], orbit[5]));
            rk4.step(&mut two_body, t0, &mut orbit, dt);
            let (r1, v1) = (Vector3::new(orbit[0], orbit[1], orbit[2]), Vector3::new(orbit[3], orbit[4], orbit[5]));
            body.step_with(dt, &[], |t, q, _| {
                let r = hermite_position(&r0, &v0, &r1, &v1, dt, (t - t0) / dt);
                gravity_gradient_torque(MU, &(dcm_body_from_inertial(q) * r), &inertia)
            });
            k += 1;
        }
        worst_q = worst_q.max(quaternion_difference(body.quaternion(), fx.quaternion(row)));
        worst_w = worst_w.max((body.body_rate() - fx.vec3(row, "omega_BN_B_", "_radps")).amax());
        worst_r = worst_r.max((Vector3::new(orbit[0], orbit[1], orbit[2]) - fx.vec3(row, "r_N_", "_m")).amax());
    }
    println!("case C worst: q {worst_q:e}, omega {worst_w:e}, r {worst_r:e}");
    // README tolerances: attitude 1e-10, omega 1e-12 rad/s, position 1e-5 m.
    assert!(worst_q < 1e-10 && worst_w < 1e-12 && worst_r < 1e-5);
}
