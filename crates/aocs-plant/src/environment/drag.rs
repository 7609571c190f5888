//! Aerodynamic drag for low orbits (Sidi §2.7, Example 2.7.1).

use nalgebra::Vector3;

use super::surface::{ForceTorque, Surface};
use crate::error::{PlantConfigError, finite, non_negative, positive};

/// Earth rotation rate, for the co-rotating atmosphere [rad/s].
pub const EARTH_ROTATION_RATE: f64 = 7.292_115_9e-5;

/// Exponential atmosphere `rho = rho_0 exp(-(h - h_0) / H)` co-rotating with the Earth (a
/// project assumption; Sidi Example 2.7.1 uses a constant density, i.e. a huge `H`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExponentialAtmosphere {
    /// Density at the reference altitude [kg/m^3].
    pub reference_density: f64,
    /// Reference altitude above the equatorial radius \[m\].
    pub reference_altitude: f64,
    /// Scale height \[m\].
    pub scale_height: f64,
}

impl ExponentialAtmosphere {
    /// Density at `altitude` \[m\] [kg/m^3].
    pub fn density(&self, altitude: f64) -> f64 {
        self.reference_density * (-(altitude - self.reference_altitude) / self.scale_height).exp()
    }

    /// Checks the parameters.
    ///
    /// # Errors
    /// A negative or non-finite density, a non-finite reference altitude or a
    /// non-positive scale height.
    pub fn validate(&self) -> Result<(), PlantConfigError> {
        non_negative("atmosphere.reference_density", self.reference_density)?;
        finite("atmosphere.reference_altitude", self.reference_altitude)?;
        positive("atmosphere.scale_height", self.scale_height)?;
        Ok(())
    }
}

/// Velocity relative to the atmosphere co-rotating about the inertial Z axis,
/// `v - omega_E x r` [m/s], for inertial position `r` \[m\] and velocity `v` [m/s].
pub fn velocity_relative_to_atmosphere(r: &Vector3<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    v - Vector3::z().cross(r) * EARTH_ROTATION_RATE
}

/// Drag force and torque on the surfaces, body axes, for atmospheric density `density`
/// [kg/m^3] and the spacecraft's velocity relative to the atmosphere `velocity_body`
/// [m/s, body axes]. Each facet facing the flow (`n . v_hat > 0`) contributes
/// `F = -1/2 rho C_d S (n . v_hat) |v|^2 v_hat` (Sidi Example 2.7.1's `F_p = ½ ρ v² C_d S`, before Eq. 2.7.17, with the projected area).
pub fn drag(surfaces: &[Surface], density: f64, velocity_body: &Vector3<f64>) -> ForceTorque {
    let speed = velocity_body.norm();
    if speed <= 0.0 {
        return ForceTorque::default();
    }
    let v_hat = velocity_body / speed;
    ForceTorque::sum(surfaces, |f| {
        let projection = f.normal_body.dot(&v_hat);
        if projection <= 0.0 {
            return Vector3::zeros();
        }
        -v_hat * (0.5 * density * f.drag_coefficient * f.area * projection * speed * speed)
    })
}

/// Semi-major-axis decay of a circular orbit under constant density, Sidi Eq. 2.7.17
/// (Example 2.7.1): `da/dt = -rho sqrt(a mu) C_d S / m` [m/s], for density `density`
/// [kg/m^3], semi-major axis `a` \[m\], gravitational parameter `mu` [m^3/s^2], drag
/// coefficient `cd` [-], area `area` [m^2] and mass `mass` \[kg\].
pub fn circular_orbit_decay_rate(density: f64, a: f64, mu: f64, cd: f64, area: f64, mass: f64) -> f64 {
    -density * (a * mu).sqrt() * cd * area / mass
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sidi_example_2_7_1_decay_rate_follows_from_the_drag_force() {
        // A plate facing the flow on a circular orbit: the drag power F.v lowers the orbit
        // energy E = -mu / (2a), so da/dt = 2 a^2 / mu (F . v) / m.
        let (mu, a, rho, cd, area, mass): (f64, f64, f64, f64, f64, f64) =
            (3.986004418e14, 6_778_137.0, 3e-12, 2.2, 4.0, 500.0);
        let v = (mu / a).sqrt();
        let plate = Surface {
            area,
            normal_body: Vector3::x(),
            centre_body: Vector3::zeros(),
            reflectivity: 0.0,
            drag_coefficient: cd,
        };
        let velocity = Vector3::new(v, 0.0, 0.0);
        let ft = drag(&[plate], rho, &velocity);
        let from_force = 2.0 * a * a / mu * ft.force.dot(&velocity) / mass;
        let closed_form = circular_orbit_decay_rate(rho, a, mu, cd, area, mass);
        assert!((from_force / closed_form - 1.0).abs() < 1e-12, "{from_force} {closed_form}");
        // Edge-on and back faces feel nothing; an offset centre gives the moment.
        let offset = Surface { centre_body: Vector3::new(0.0, 0.5, 0.0), ..plate };
        let ft = drag(&[offset], rho, &velocity);
        assert!((ft.torque - Vector3::new(0.0, 0.5, 0.0).cross(&ft.force)).norm() < 1e-24);
        assert_eq!(drag(&[plate], rho, &Vector3::new(0.0, v, 0.0)), ForceTorque::default());
    }
}
