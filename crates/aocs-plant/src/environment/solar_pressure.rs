//! Solar radiation pressure force and torque from flat surfaces (Sidi App. C.3).

use nalgebra::Vector3;

use super::surface::{ForceTorque, Surface};

/// Solar radiation pressure on the surfaces, body axes, for the unit sun direction
/// `sun_body` (from the spacecraft towards the sun) and the momentum flux `pressure`
/// [N/m^2] (Sidi: P = F_e / c = 4.5e-6 N/m^2 at 1 AU; zero in eclipse).
///
/// Per facet with incidence `cos(gamma) = n . s > 0` (unlit facets feel nothing; no
/// self-shadowing), Sidi Eq. C.3.1 in vector form:
/// `F = -P S cos(gamma) [(1 - eta) s + 2 eta cos(gamma) n]`, i.e. a normal component
/// `P S (1 + eta) cos^2(gamma)` into the surface and a tangential one
/// `P S (1 - eta) sin(gamma) cos(gamma)` away from the sun.
pub fn solar_pressure(surfaces: &[Surface], sun_body: &Vector3<f64>, pressure: f64) -> ForceTorque {
    let Some(s) = sun_body.try_normalize(1e-12) else {
        return ForceTorque::default();
    };
    ForceTorque::sum(surfaces, |f| {
        let cos_gamma = f.normal_body.dot(&s);
        if cos_gamma <= 0.0 {
            return Vector3::zeros();
        }
        let eta = f.reflectivity;
        -(s * (1.0 - eta) + f.normal_body * (2.0 * eta * cos_gamma)) * (pressure * f.area * cos_gamma)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plate(reflectivity: f64) -> Surface {
        Surface {
            area: 6.0,
            normal_body: Vector3::x(),
            centre_body: Vector3::new(0.0, 4.0, 0.0),
            reflectivity,
            drag_coefficient: 2.2,
        }
    }

    #[test]
    fn sun_line_and_cross_components_of_sidi_c_3_2_and_c_3_3() {
        let (p, eta, gamma) = (4.6e-6, 0.2, 0.4f64);
        let s = Vector3::new(gamma.cos(), 0.0, gamma.sin());
        let ft = solar_pressure(&[plate(eta)], &s, p);
        let ps = p * 6.0;
        let along = -ft.force.dot(&s);
        let cross = (ft.force + s * along).norm();
        assert!((along - ps * gamma.cos() * (1.0 + eta * (2.0 * gamma).cos())).abs() < 1e-18);
        assert!((cross - ps * eta * gamma.cos() * (2.0 * gamma).sin()).abs() < 1e-18);
        // Moment arm 4 m along Y.
        assert!((ft.torque - Vector3::new(0.0, 4.0, 0.0).cross(&ft.force)).norm() < 1e-20);
        // Unlit from behind.
        assert_eq!(solar_pressure(&[plate(eta)], &(-s), p), ForceTorque::default());
    }
}
