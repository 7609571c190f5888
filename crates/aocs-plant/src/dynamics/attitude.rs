//! The plant's attitude representation and quaternion kinematics (Sidi Eq. 4.7.13, App. A).
//!
//! Convention, stated once for the whole plant:
//!
//! - The attitude of the body frame B relative to the inertial frame I is a nalgebra
//!   [`UnitQuaternion<f64>`]. Its storage order `coords = [i, j, k, w]` is exactly Sidi's
//!   scalar-last quaternion `q = [q1, q2, q3, q4]`: for a rotation of B relative to I by
//!   the angle `theta` about the unit axis `e`, `(q1, q2, q3) = e sin(theta/2)` and
//!   `q4 = cos(theta/2)`.
//! - nalgebra's rotation matrix of that quaternion is the *active* rotation that maps
//!   body-frame components to inertial components. Sidi's A(q) (Eq. A.4.15), which maps
//!   inertial (reference) components to body components, is its transpose:
//!   [`dcm_body_from_inertial`].
//! - Body rate `omega` is the angular velocity of B relative to I in body components
//!   [rad/s]; the kinematics are `dq/dt = 1/2 [Omega'] q` (Eq. 4.7.13), see
//!   [`quaternion_rate`].

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

/// Sidi's A(q) (Eq. A.4.15): the direction-cosine matrix mapping inertial components into
/// body components, `v_B = A v_I`.
pub fn dcm_body_from_inertial(q: &UnitQuaternion<f64>) -> Matrix3<f64> {
    q.to_rotation_matrix().into_inner().transpose()
}

/// The attitude as Sidi's scalar-last quaternion `[q1, q2, q3, q4]`.
pub fn to_scalar_last(q: &UnitQuaternion<f64>) -> [f64; 4] {
    let c = q.coords;
    [c.x, c.y, c.z, c.w]
}

/// The attitude from Sidi's scalar-last quaternion `[q1, q2, q3, q4]` (normalised here).
pub fn from_scalar_last(q: [f64; 4]) -> UnitQuaternion<f64> {
    let [q1, q2, q3, q4] = q;
    UnitQuaternion::from_quaternion(Quaternion::new(q4, q1, q2, q3))
}

/// Quaternion rate `dq/dt = 1/2 [Omega'] q` of Sidi Eq. 4.7.13 for a scalar-last
/// quaternion `q` and body rate `omega` [rad/s]:
/// `d(q1,q2,q3)/dt = 1/2 (q4 omega + q_v x omega)`, `dq4/dt = -1/2 q_v . omega`.
pub fn quaternion_rate(q: &[f64; 4], omega: &Vector3<f64>) -> [f64; 4] {
    let [q1, q2, q3, q4] = *q;
    let (wx, wy, wz) = (omega.x, omega.y, omega.z);
    [
        0.5 * (wz * q2 - wy * q3 + wx * q4),
        0.5 * (-wz * q1 + wx * q3 + wy * q4),
        0.5 * (wy * q1 - wx * q2 + wz * q4),
        0.5 * (-wx * q1 - wy * q2 - wz * q3),
    ]
}

/// Cross-product matrix `[a x]`, so that `[a x] b = a x b`.
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Sidi Eq. A.4.15 written out element by element.
    fn sidi_a_4_15(q: [f64; 4]) -> Matrix3<f64> {
        let [q1, q2, q3, q4] = q;
        Matrix3::new(
            q1 * q1 - q2 * q2 - q3 * q3 + q4 * q4,
            2.0 * (q1 * q2 + q3 * q4),
            2.0 * (q1 * q3 - q2 * q4),
            2.0 * (q1 * q2 - q3 * q4),
            -q1 * q1 + q2 * q2 - q3 * q3 + q4 * q4,
            2.0 * (q2 * q3 + q1 * q4),
            2.0 * (q1 * q3 + q2 * q4),
            2.0 * (q2 * q3 - q1 * q4),
            -q1 * q1 - q2 * q2 + q3 * q3 + q4 * q4,
        )
    }

    #[test]
    fn dcm_is_sidi_a_4_15_and_scalar_last_round_trips() {
        let q = from_scalar_last([0.1, -0.4, 0.3, 0.8]);
        let s = to_scalar_last(&q);
        assert!((dcm_body_from_inertial(&q) - sidi_a_4_15(s)).norm() < 1e-15);
        let back = to_scalar_last(&from_scalar_last(s));
        assert!(s.iter().zip(back).all(|(a, b)| (a - b).abs() < 1e-15));
        // Rotation of B by 90 deg about Z_I: the inertial X axis appears as -Y in B.
        let z90 = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2);
        let x_in_body = dcm_body_from_inertial(&z90) * Vector3::x();
        assert!((x_in_body - Vector3::new(0.0, -1.0, 0.0)).norm() < 1e-15);
    }

    #[test]
    fn quaternion_rate_gives_dcm_rate_of_eq_4_7_12() {
        // dA/dt = -[omega x] A (Sidi Eq. 4.7.11/4.7.12), checked by a central difference.
        let q = to_scalar_last(&from_scalar_last([0.2, -0.1, 0.4, 0.8]));
        let omega = Vector3::new(0.3, -0.2, 0.5);
        let qd = quaternion_rate(&q, &omega);
        let h = 1e-6;
        let step = |s: f64| std::array::from_fn::<f64, 4, _>(|i| q[i] + s * h * qd[i]);
        let a_dot = (sidi_a_4_15(step(1.0)) - sidi_a_4_15(step(-1.0))) / (2.0 * h);
        let expected = -skew(&omega) * sidi_a_4_15(q);
        assert!((a_dot - expected).norm() < 1e-9, "{}", (a_dot - expected).norm());
    }
}
