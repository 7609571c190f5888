//! Gyroscopic decoupling of a three-axis law (Sidi §4.8, Eq. 4.8.14).

use crate::Vector3;

/// `ω × (I ω + h_w)` [N·m] for the body rate `rate` [rad/s], principal inertias
/// `inertia` [kg·m²] and wheel momentum `h_wheels` [N·m·s], body axes: the coupling terms
/// of Euler's equation with wheels, added to a law's torque so that each axis sees the
/// double integrator it was designed for (large rates in slews, and the wheels' stored
/// momentum). Zero when not finite.
pub fn gyroscopic_torque(inertia: &Vector3, rate: &Vector3, h_wheels: &Vector3) -> Vector3 {
    let h = inertia.component_mul(rate) + h_wheels;
    let t = rate.cross(&h);
    if t.iter().all(|x| x.is_finite()) { t } else { Vector3::zeros() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cancels_the_coupling_of_euler_s_equation() {
        // Spinning about Z at 0.1 rad/s with 10 N m s of wheel momentum along X:
        // ω × h = 0.1 z × (10 x + 8 z) = 1 y.
        let t = gyroscopic_torque(&Vector3::new(120.0, 100.0, 80.0), &(Vector3::z() * 0.1), &(Vector3::x() * 10.0));
        assert!((t - Vector3::y()).amax() < 1e-12);
        assert_eq!(
            gyroscopic_torque(&Vector3::repeat(1.0), &Vector3::repeat(f64::NAN), &Vector3::zeros()),
            Vector3::zeros()
        );
    }
}
