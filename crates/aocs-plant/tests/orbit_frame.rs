//! The orbit reference frame of Sidi §4.7.2: axes and angular rate.

use aocs_plant::orbit::{
    CentralBody, Cowell, CowellConfig, Elements, OrbitFrame, OrbitState, Perturbations, ThrustInput,
    dcm_ref_from_inertial, propagate_two_body,
};
use nalgebra::{Matrix3, Vector3};

const MU: f64 = 3.986e14;

fn skew(w: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -w.z, w.y, w.z, 0.0, -w.x, -w.y, w.x, 0.0)
}

#[test]
fn axes_point_nadir_along_velocity_and_minus_orbit_normal() {
    let r = 7_000e3;
    let s = OrbitState::new(Vector3::new(r, 0.0, 0.0), Vector3::new(0.0, (MU / r).sqrt(), 0.0));
    let a = dcm_ref_from_inertial(&s);
    assert!((a * a.transpose() - Matrix3::identity()).norm() < 1e-15);
    assert!((a.determinant() - 1.0).abs() < 1e-15);
    assert!((a * -s.position.normalize() - Vector3::z()).norm() < 1e-15, "Z_R nadir");
    assert!((a * s.velocity.normalize() - Vector3::x()).norm() < 1e-15, "X_R along velocity");
    assert!((a * s.angular_momentum().normalize() + Vector3::y()).norm() < 1e-15, "Y_R = -orbit normal");
    let frame = OrbitFrame::new(&s, &(-MU * s.position / r.powi(3)));
    // Sidi Eq. 4.7.20: omega_RI = [0, -omega0, 0].
    assert!((frame.rate_ref - Vector3::new(0.0, -(MU / r.powi(3)).sqrt(), 0.0)).norm() < 1e-18);
}

/// dA/dt = -[omega x] A (Sidi Eq. 4.7.12) checked by central differences.
fn check_rate(states: [OrbitState; 3], acceleration: Vector3<f64>, h: f64) {
    let [a, b, c] = states.map(|s| dcm_ref_from_inertial(&s));
    let derivative = (c - a) / (2.0 * h);
    let omega = OrbitFrame::new(&states[1], &acceleration).rate_ref;
    let expected = -skew(&omega) * b;
    let scale = omega.norm();
    assert!((derivative - expected).norm() < 1e-6 * scale, "{derivative} vs {expected}");
}

#[test]
fn frame_rate_matches_the_derivative_of_the_dcm_on_an_ellipse() {
    let el = Elements::try_new(Elements {
        semi_major_axis: 12_000e3,
        eccentricity: 0.3,
        inclination: 0.35,
        raan: 0.7,
        arg_perigee: 1.0,
        mean_anomaly: 0.4,
    })
    .unwrap();
    let s = el.to_state(MU);
    let h = 0.5;
    let states = [-h, 0.0, h].map(|t| propagate_two_body(&s, t, MU).unwrap());
    check_rate(states, -MU * states[1].position / states[1].position.norm().powi(3), h);
}

#[test]
fn frame_rate_includes_the_turn_of_the_orbit_plane_under_j2() {
    // A large fictitious J2 makes the out-of-plane rate visible above the differencing error.
    let body = CentralBody { mu: MU, radius: 6_378e3, j2: 0.05 };
    let el = Elements::try_new(Elements {
        semi_major_axis: 7_000e3,
        eccentricity: 0.01,
        inclination: 0.9,
        raan: 0.2,
        arg_perigee: 0.3,
        mean_anomaly: 1.2,
    })
    .unwrap();
    let make = |s0| {
        Cowell::try_new(CowellConfig {
            body,
            perturbations: Perturbations { j2: true, ..Perturbations::default() },
            epoch: 0.0,
            initial: s0,
            initial_mass: 100.0,
        })
        .unwrap()
    };
    let mut c = make(el.to_state(MU));
    let h = 0.05;
    let s0 = c.state();
    c.step(h, &ThrustInput::default());
    let s1 = c.state();
    let acc = c.acceleration(h, &s1, 100.0);
    c.step(h, &ThrustInput::default());
    let s2 = c.state();
    let frame = OrbitFrame::new(&s1, &acc);
    assert!(frame.rate_ref.z.abs() > 1e-3 * frame.rate_ref.norm(), "plane turns: {:?}", frame.rate_ref);
    check_rate([s0, s1, s2], acc, h);
}
