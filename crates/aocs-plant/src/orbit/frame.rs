//! The orbit reference frame R of Sidi §4.7.2 (Eq. 4.7.14) and its angular rate.
//!
//! Z_R = −r/|r| (nadir), Y_R = (v × r)/|v × r| (minus the orbit normal), X_R = Y_R × Z_R
//! (along the velocity in the orbit plane, exactly along it for a circular orbit).

use super::OrbitState;
use nalgebra::{Matrix3, Vector3};

/// DCM mapping inertial components into R components, `v_R = A v_I` (its rows are
/// X_R, Y_R, Z_R in inertial components), Sidi Eq. 4.7.14.
pub fn dcm_ref_from_inertial(state: &OrbitState) -> Matrix3<f64> {
    let z = -state.position.normalize();
    let y = state.velocity.cross(&state.position).normalize();
    let x = y.cross(&z);
    Matrix3::from_rows(&[x.transpose(), y.transpose(), z.transpose()])
}

/// The orbit frame at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrbitFrame {
    /// DCM mapping inertial components into R components.
    pub dcm_ref_from_inertial: Matrix3<f64>,
    /// Angular velocity of R relative to the inertial frame, in R components [rad/s]:
    /// [0, −h/r², −(r/h)(a·ĥ)], which is [0, −ω₀, 0] for a circular orbit (Sidi Eq. 4.7.20).
    pub rate_ref: Vector3<f64>,
}

impl OrbitFrame {
    /// The frame of `state`, with `acceleration` [m/s²] the total inertial acceleration
    /// (only its out-of-plane part matters: it turns the orbit plane about Z_R).
    pub fn new(state: &OrbitState, acceleration: &Vector3<f64>) -> Self {
        let h = state.angular_momentum();
        let (r, h_norm) = (state.position.norm(), h.norm());
        let normal = h / h_norm;
        Self {
            dcm_ref_from_inertial: dcm_ref_from_inertial(state),
            rate_ref: Vector3::new(0.0, -h_norm / (r * r), -(r / h_norm) * acceleration.dot(&normal)),
        }
    }
}
