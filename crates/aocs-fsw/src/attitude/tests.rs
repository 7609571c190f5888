//! Attitude convention tests against independent oracles (Sidi Appendix A).

use super::dcm::Branch;
use super::*;
use crate::{Matrix3, Vector3};
use core::f64::consts::PI;
use proptest::prelude::*;

const TOL: f64 = 1e-12;

fn deg(x: f64) -> f64 {
    x.to_radians()
}

/// Axis-angle form of the DCM, Eq. A.4.7: `A = cos α 1 + (1 - cos α) e eᵀ - sin α [E]`.
fn axis_angle_dcm(e: &Vector3, alpha: f64) -> Matrix3 {
    let e = e.normalize();
    let big_e = Matrix3::new(0.0, -e.z, e.y, e.z, 0.0, -e.x, -e.y, e.x, 0.0);
    Matrix3::identity() * alpha.cos() + e * e.transpose() * (1.0 - alpha.cos()) - big_e * alpha.sin()
}

/// Elementary rotations of Eqs. A.3.2-A.3.4, written out independently of `euler.rs`.
fn a_psi(x: f64) -> Matrix3 {
    Matrix3::new(x.cos(), x.sin(), 0.0, -x.sin(), x.cos(), 0.0, 0.0, 0.0, 1.0)
}
fn a_theta(x: f64) -> Matrix3 {
    Matrix3::new(x.cos(), 0.0, -x.sin(), 0.0, 1.0, 0.0, x.sin(), 0.0, x.cos())
}
fn a_phi(x: f64) -> Matrix3 {
    Matrix3::new(1.0, 0.0, 0.0, 0.0, x.cos(), x.sin(), 0.0, -x.sin(), x.cos())
}

fn max_abs(m: &Matrix3) -> f64 {
    m.iter().fold(0.0, |a, x| a.max(x.abs()))
}

fn assert_mat(a: &Matrix3, b: &Matrix3, tol: f64) {
    let d = max_abs(&(a - b));
    assert!(d <= tol, "matrices differ by {d:e}:\n{a}\n{b}");
}

fn same_attitude(a: &Quaternion, b: &Quaternion) -> f64 {
    let d1 = (0..4).map(|i| (a.q[i] - b.q[i]).abs()).fold(0.0, f64::max);
    let d2 = (0..4).map(|i| (a.q[i] + b.q[i]).abs()).fold(0.0, f64::max);
    d1.min(d2)
}

/// Edge cases: identity, 180 deg about each axis and off-axis, q4 near 0, tiny angles.
fn edge_quaternions() -> [Quaternion; 9] {
    let axis = Vector3::new(1.0, -2.0, 0.5);
    [
        Quaternion::IDENTITY,
        Quaternion::new(1.0, 0.0, 0.0, 0.0),
        Quaternion::new(0.0, 1.0, 0.0, 0.0),
        Quaternion::new(0.0, 0.0, 1.0, 0.0),
        Quaternion::from_axis_angle(&axis, PI),
        Quaternion::from_axis_angle(&axis, PI - 1e-9),
        Quaternion::from_axis_angle(&axis, -PI + 1e-7),
        Quaternion::from_axis_angle(&axis, 1e-10),
        Quaternion::new(0.5, 0.5, 0.5, 1e-12).try_normalize().unwrap(),
    ]
}

fn unit_quaternion() -> impl Strategy<Value = Quaternion> {
    prop::array::uniform4(-1.0f64..1.0)
        .prop_filter("non-degenerate", |v| v.iter().map(|x| x * x).sum::<f64>() > 1e-3)
        .prop_map(|v| Quaternion { q: v }.try_normalize().unwrap())
}

#[test]
fn dcm_of_quaternion_equals_axis_angle_form_a_4_7() {
    let axes = [Vector3::x(), Vector3::y(), Vector3::z(), Vector3::new(1.0, -2.0, 0.5), Vector3::new(-0.3, 0.2, 0.9)];
    for axis in axes {
        for alpha in [0.0, 1e-9, 0.3, 1.0, PI / 2.0, 2.5, PI - 1e-9, PI, -1.2] {
            let q = Quaternion::from_axis_angle(&axis, alpha);
            assert_mat(&q.dcm().0, &axis_angle_dcm(&axis, alpha), TOL);
        }
    }
}

#[test]
fn dcm_of_quaternion_equals_product_of_elementary_rotations() {
    // A_321 = A_φ A_θ A_ψ (Eq. A.3.7) against q = q_ψ q_θ q_φ (first ψ, Eq. A.4.21).
    let cases =
        [(40.0, -40.0, -60.0), (4.0, -4.0, -6.0), (179.9, 10.0, -179.9), (-90.0, 89.0, 180.0), (0.0, 0.0, 180.0)];
    for (phi, theta, psi) in cases {
        let (phi, theta, psi) = (deg(phi), deg(theta), deg(psi));
        let q = Quaternion::from_axis_angle(&Vector3::z(), psi)
            * Quaternion::from_axis_angle(&Vector3::y(), theta)
            * Quaternion::from_axis_angle(&Vector3::x(), phi);
        assert_mat(&q.dcm().0, &(a_phi(phi) * a_theta(theta) * a_psi(psi)), TOL);
    }
}

#[test]
fn edge_quaternions_match_both_oracles() {
    for q in edge_quaternions() {
        let alpha = 2.0 * q.vector().norm().atan2(q.scalar());
        let axis = if q.vector().norm() > 0.0 { q.vector() } else { Vector3::x() };
        assert_mat(&q.dcm().0, &axis_angle_dcm(&axis, alpha), TOL);
        let a = q.dcm().0;
        assert_mat(&(a * a.transpose()), &Matrix3::identity(), TOL);
    }
}

#[test]
fn golden_vectors_of_eq_a_3_6_and_a_4_16() {
    // A_321(40, -40, -60 deg) (Eq. A.3.6) and its quaternion via A.4.16, against values
    // computed independently to six decimals.
    let a = EulerAngles::new(deg(40.0), deg(-40.0), deg(-60.0)).dcm(EulerSequence::S321).0;
    let printed =
        Matrix3::new(0.383022, -0.663414, 0.642788, 0.456826, 0.740843, 0.492404, -0.802872, 0.105040, 0.586824);
    assert_mat(&a, &printed, 0.5e-6);
    let q = Dcm(a).to_quaternion();
    let q_printed = [0.117638, -0.439032, -0.340205, 0.823209];
    for (x, y) in q.q.iter().zip(q_printed) {
        assert!((x - y).abs() <= 0.5e-6, "{:?}", q.q);
    }
    assert!((q.angle().to_degrees() - 69.1854).abs() <= 0.5e-4);
    // Composition: q_ψ(30°) then q_θ(20°).
    let qpsi = Quaternion::new(0.0, 0.0, deg(15.0).sin(), deg(15.0).cos());
    let qtheta = Quaternion::new(0.0, deg(10.0).sin(), 0.0, deg(10.0).cos());
    let qq = qpsi * qtheta;
    for (x, y) in qq.q.iter().zip([-0.044943, 0.167731, 0.254887, 0.951251]) {
        assert!((x - y).abs() <= 0.5e-6, "{:?}", qq.q);
    }
    let printed = Matrix3::new(0.813798, 0.469846, -0.342020, -0.5, 0.866025, 0.0, 0.296198, 0.171010, 0.939693);
    assert_mat(&qq.dcm().0, &printed, 0.5e-6);
    assert_mat(&qq.dcm().0, &(a_theta(deg(20.0)) * a_psi(deg(30.0))), TOL);
}

#[test]
fn quaternion_round_trips_through_every_extraction_branch() {
    // One quaternion dominated by each component, so each branch is the best-conditioned.
    let cases = [
        (Quaternion::new(0.1, -0.2, 0.3, 0.9), Branch::Q4),
        (Quaternion::new(0.9, 0.2, -0.3, 0.1), Branch::Q1),
        (Quaternion::new(-0.2, 0.9, 0.1, -0.3), Branch::Q2),
        (Quaternion::new(0.3, 0.1, -0.9, 0.2), Branch::Q3),
    ];
    for (q, branch) in cases {
        let q = q.try_normalize().unwrap();
        let dcm = q.dcm();
        assert_eq!(dcm.best_branch(), branch);
        assert!(same_attitude(&dcm.to_quaternion(), &q) < TOL);
        // Every branch is exact where its divisor is not small (all four components >= 0.1).
        for b in [Branch::Q1, Branch::Q2, Branch::Q3, Branch::Q4] {
            assert!(same_attitude(&dcm.extract(b), &q) < 1e-11, "{b:?} on {:?}", q.q);
        }
    }
    for q in edge_quaternions() {
        assert!(same_attitude(&q.dcm().to_quaternion(), &q) < TOL, "{:?}", q.q);
        assert!(q.dcm().to_quaternion().scalar() >= 0.0);
    }
}

#[test]
fn composition_equals_dcm_product_in_the_books_order() {
    let q = Quaternion::new(0.2, -0.4, 0.1, 0.7).try_normalize().unwrap();
    let p = Quaternion::new(-0.6, 0.1, 0.5, 0.3).try_normalize().unwrap();
    assert_mat(&(q * p).dcm().0, &(p.dcm() * q.dcm()).0, TOL);
    // Matrix form of Eq. A.4.22 (with q'' on the left) equals Eq. A.4.21.
    let [p1, p2, p3, p4] = p.q;
    let m = nalgebra::Matrix4::new(p4, p3, -p2, p1, -p3, p4, p1, p2, p2, -p1, p4, p3, -p1, -p2, -p3, p4);
    let v = m * nalgebra::Vector4::from(q.q);
    for i in 0..4 {
        assert!((v[i] - (q * p).q[i]).abs() < TOL);
    }
}

#[test]
fn nalgebra_conversion_is_explicit_and_consistent() {
    let q = Quaternion::new(0.2, -0.4, 0.1, 0.7).try_normalize().unwrap();
    let p = Quaternion::new(-0.6, 0.1, 0.5, 0.3).try_normalize().unwrap();
    let n = q.to_nalgebra();
    // nalgebra stores [i, j, k, w]; Quaternion::new takes (w, i, j, k).
    for (a, b) in n.coords.iter().zip(q.q) {
        assert!((a - b).abs() < TOL);
    }
    assert_mat(&n.to_rotation_matrix().matrix().transpose(), &q.dcm().0, TOL);
    assert!(same_attitude(&Quaternion::from_nalgebra(&(q.to_nalgebra() * p.to_nalgebra())), &(q * p)) < TOL);
    assert!(same_attitude(&Quaternion::from_nalgebra(&n), &q) < TOL);
}

#[test]
fn error_quaternion_maps_state_to_target() {
    let s = Quaternion::new(0.2, -0.4, 0.1, 0.7).try_normalize().unwrap();
    let t = Quaternion::new(-0.6, 0.1, 0.5, 0.3).try_normalize().unwrap();
    let e = s.error_to(&t);
    // A(q_E) = A(q_T) A(q_S)ᵀ (Eq. 7.2.13) and q4 >= 0 (short way).
    assert_mat(&e.dcm().0, &(t.dcm().0 * s.dcm().0.transpose()), TOL);
    assert!(e.scalar() >= 0.0);
    assert!(same_attitude(&(-s).error_to(&t), &e) < TOL);
    // Small error: 2 q_vec ≈ command minus state.
    let small = EulerAngles::new(1e-4, -2e-4, 3e-4).dcm(EulerSequence::S321).to_quaternion();
    let e = Quaternion::IDENTITY.error_to(&small);
    assert!((2.0 * e.vector() - Vector3::new(1e-4, -2e-4, 3e-4)).norm() < 1e-7);
}

#[test]
fn all_six_euler_matrices_are_rotations_and_round_trip() {
    let (phi, theta, psi) = (deg(25.0), deg(-35.0), deg(70.0));
    let printed_213 = {
        let (cf, sf, ct, st, cp, sp) = (phi.cos(), phi.sin(), theta.cos(), theta.sin(), psi.cos(), psi.sin());
        // Eq. A.3.9 as printed.
        Matrix3::new(
            cp * ct + sp * sf * st,
            sp * cf,
            -cp * st + sp * sf * ct,
            -sp * ct + cp * sf * st,
            cp * cf,
            sp * st + cp * sf * ct,
            cf * st,
            -sf,
            cf * ct,
        )
    };
    let printed_132_22 = psi.cos() * phi.cos(); // Eq. A.3.10 (2,2), with the cψcφ fix.
    let angles = EulerAngles::new(phi, theta, psi);
    for seq in EulerSequence::ALL {
        let a = angles.dcm(seq).0;
        assert_mat(&(a * a.transpose()), &Matrix3::identity(), TOL);
        assert!((a.determinant() - 1.0).abs() < TOL);
        let back = EulerAngles::from_dcm(&Dcm(a), seq);
        assert!(
            (back.roll - phi).abs() < 1e-12 && (back.pitch - theta).abs() < 1e-12 && (back.yaw - psi).abs() < 1e-12,
            "{seq:?}: {back:?}"
        );
        // Independent product of the elementary rotations, first angle on the right.
        let by_axis = [a_phi(phi), a_theta(theta), a_psi(psi)];
        let [i, j, k] = seq.axes();
        assert_mat(&a, &(by_axis[k] * by_axis[j] * by_axis[i]), TOL);
    }
    assert_mat(&angles.dcm(EulerSequence::S213).0, &printed_213, TOL);
    assert!((angles.dcm(EulerSequence::S132).0[(1, 1)] - printed_132_22).abs() < TOL);
    // Small angles, Eq. A.3.13: A ≈ 1 - [α×] for every sequence.
    let small = EulerAngles::new(1e-6, -2e-6, 3e-6);
    for seq in EulerSequence::ALL {
        let approx = Matrix3::identity() - skew(&Vector3::new(1e-6, -2e-6, 3e-6));
        assert_mat(&small.dcm(seq).0, &approx, 1e-11);
    }
}

#[test]
fn euler_extraction_at_the_singularity_reproduces_the_matrix() {
    // Middle angle ±90°: only first ± last is defined; documented result is first = 0.
    for seq in EulerSequence::ALL {
        let [i, j, _] = seq.axes();
        for mid in [PI / 2.0, -PI / 2.0] {
            let mut by_axis = [0.3, -0.7, 1.1];
            by_axis[j] = mid;
            let angles = EulerAngles::new(by_axis[0], by_axis[1], by_axis[2]);
            let dcm = angles.dcm(seq);
            let back = EulerAngles::from_dcm(&dcm, seq);
            let back_by_axis = [back.roll, back.pitch, back.yaw];
            assert_eq!(back_by_axis[i], 0.0, "{seq:?}");
            assert!((back_by_axis[j] - mid).abs() < 1e-6);
            assert_mat(&back.dcm(seq).0, &dcm.0, 1e-9);
        }
    }
}

#[test]
fn one_full_turn_of_kinematics_returns_to_the_start() {
    let q0 = Quaternion::new(0.2, -0.4, 0.1, 0.7).try_normalize().unwrap();
    let omega = Vector3::new(0.01, -0.02, 0.015);
    let steps = 10_000;
    let dt = 2.0 * PI / omega.norm() / steps as f64;
    let mut q = q0;
    for _ in 0..steps {
        q = propagate(&q, &omega, dt);
        assert!((q.norm() - 1.0).abs() < TOL);
    }
    // A full turn is q -> -q: the same attitude.
    assert!(same_attitude(&q, &q0) < 1e-9, "{:?} vs {:?}", q.q, q0.q);
    // Half a turn about ω matches the axis-angle oracle; and the derivative is Eq. 7.2.20's inverse.
    let half = (0..steps / 2).fold(q0, |q, _| propagate(&q, &omega, dt));
    assert_mat(&half.dcm().0, &(axis_angle_dcm(&omega, PI) * q0.dcm().0), 1e-9);
    let w = body_rate_from_derivative(&q0, &quaternion_derivative(&q0, &omega));
    assert!((w - omega).norm() < 1e-15);
}

#[test]
fn derivative_matches_dcm_kinematics_4_7_11() {
    // Ȧ = [Ω] A with [Ω] = -[ω×], checked by finite differences of A(q(t)).
    let q = Quaternion::new(0.3, 0.1, -0.5, 0.8).try_normalize().unwrap();
    let omega = Vector3::new(0.3, -0.1, 0.2);
    let h = 1e-6;
    let a_dot = (propagate(&q, &omega, h).dcm().0 - propagate(&q, &omega, -h).dcm().0) / (2.0 * h);
    assert_mat(&a_dot, &(-skew(&omega) * q.dcm().0), 1e-8);
}

#[test]
fn non_finite_input_is_contained() {
    let q = Quaternion::new(0.3, 0.1, -0.5, 0.8).try_normalize().unwrap();
    assert_eq!(propagate(&q, &Vector3::new(f64::NAN, 0.0, 0.0), 1.0), q);
    assert_eq!(propagate(&q, &Vector3::x(), f64::INFINITY), q);
    assert_eq!(Quaternion::new(0.0, 0.0, 0.0, 0.0).try_normalize(), None);
    assert_eq!(Quaternion::new(f64::NAN, 0.0, 0.0, 1.0).dcm(), Dcm::identity());
    assert_eq!(Quaternion::from_axis_angle(&Vector3::zeros(), 1.0), Quaternion::IDENTITY);
    assert!((wrap_pi(3.0 * PI) - PI).abs() < TOL && (wrap_pi(-PI) - PI).abs() < TOL);
    assert!(wrap_pi(-PI + 1e-9) < 0.0);
}

proptest! {
    #[test]
    fn dcm_is_orthonormal(q in unit_quaternion()) {
        let a = q.dcm().0;
        prop_assert!(max_abs(&(a * a.transpose() - Matrix3::identity())) < TOL);
        prop_assert!((a.determinant() - 1.0).abs() < TOL);
        let alpha = 2.0 * q.vector().norm().atan2(q.scalar());
        prop_assert!(max_abs(&(a - axis_angle_dcm(&q.vector(), alpha))) < TOL);
    }

    #[test]
    fn composition_is_associative(a in unit_quaternion(), b in unit_quaternion(), c in unit_quaternion()) {
        prop_assert!(same_attitude(&((a * b) * c), &(a * (b * c))) < TOL);
        prop_assert!(max_abs(&((a * b).dcm().0 - b.dcm().0 * a.dcm().0)) < TOL);
    }

    #[test]
    fn conversions_round_trip(q in unit_quaternion(), phi in -3.1f64..3.1, theta in -1.5f64..1.5, psi in -3.1f64..3.1) {
        prop_assert!(same_attitude(&q.dcm().to_quaternion(), &q) < TOL);
        prop_assert!(same_attitude(&Quaternion::from_nalgebra(&q.to_nalgebra()), &q) < TOL);
        for seq in EulerSequence::ALL {
            let angles = EulerAngles::new(phi, theta, psi);
            // The middle angle of each sequence must stay inside (-π/2, π/2).
            let mid = [phi, theta, psi][seq.axes()[1]];
            prop_assume!(mid.abs() < 1.5);
            let back = EulerAngles::from_dcm(&angles.dcm(seq), seq);
            prop_assert!((back.roll - phi).abs() < 1e-9 && (back.pitch - theta).abs() < 1e-9 && (back.yaw - psi).abs() < 1e-9);
        }
    }

    #[test]
    fn rate_between_inverts_propagate(q in unit_quaternion(), x in -0.5f64..0.5, y in -0.5f64..0.5, z in -0.5f64..0.5, dt in 0.01f64..2.0) {
        // Rotations below π (|ω| dt < 1.5 rad here) are recovered exactly.
        let w = Vector3::new(x, y, z);
        let back = rate_between(&q, &propagate(&q, &w, dt), dt).unwrap();
        prop_assert!((back - w).norm() < 1e-9, "{back} vs {w}");
        prop_assert!(rate_between(&q, &q, 0.0).is_none());
    }
}
