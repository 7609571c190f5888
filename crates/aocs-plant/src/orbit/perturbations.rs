//! Perturbing accelerations: earth oblateness J2 (Sidi §2.8.2), third bodies (§2.8.3),
//! solar radiation pressure (§2.8.4) and atmospheric drag (§2.7.3, Example 2.7.1), each
//! switchable.

use super::CentralBody;
use crate::eclipse::{ShadowModel, illumination};
use crate::environment::{ExponentialAtmosphere, velocity_relative_to_atmosphere};
use crate::ephemeris::inverse_square;
use crate::error::{PlantConfigError, non_negative, positive};
use nalgebra::Vector3;

/// Solar radiation pressure on a cannonball spacecraft (Sidi Eq. 2.8.23).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SrpConfig {
    /// Cross-section area A facing the sun \[m²\].
    pub area: f64,
    /// Pressure coefficient C_p [-]: 1 black body, 2 perfect retro-reflector (§2.8.4).
    pub pressure_coefficient: f64,
    /// Momentum flux P at 1 AU [N/m²]; Sidi uses 4.5e-6 (§2.8.4) and 4.6e-6 (App. C),
    /// 1358 W/m² / c = 4.53e-6 ([`crate::ephemeris::SOLAR_PRESSURE_1AU`]).
    pub pressure_at_1au: f64,
    /// Shadow geometry; SRP is scaled by the illuminated fraction.
    pub shadow: ShadowModel,
}

impl SrpConfig {
    /// Checks the parameters.
    ///
    /// # Errors
    /// `area` and `pressure_at_1au` >= 0, `pressure_coefficient` in [0, 2].
    pub fn validate(&self) -> Result<(), PlantConfigError> {
        non_negative("area", self.area)?;
        crate::error::in_range("pressure_coefficient", self.pressure_coefficient, 0.0, 2.0)?;
        non_negative("pressure_at_1au", self.pressure_at_1au)?;
        Ok(())
    }
}

/// Atmospheric drag on a cannonball spacecraft (Sidi Example 2.7.1): cross-section and
/// drag coefficient, and the atmosphere the attitude's drag torque also uses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DragConfig {
    /// Equivalent surface S in the direction of motion \[m²\].
    pub area: f64,
    /// Drag coefficient C_d [-].
    pub drag_coefficient: f64,
    /// Density model, co-rotating with the Earth.
    pub atmosphere: ExponentialAtmosphere,
}

impl DragConfig {
    /// Checks the parameters.
    ///
    /// # Errors
    /// `area` and `drag_coefficient` >= 0, and as [`ExponentialAtmosphere::validate`].
    pub fn validate(&self) -> Result<(), PlantConfigError> {
        non_negative("drag.area", self.area)?;
        non_negative("drag.drag_coefficient", self.drag_coefficient)?;
        self.atmosphere.validate()
    }
}

/// Which perturbations the Cowell propagator adds to the central force.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Perturbations {
    /// Earth oblateness J2 (Sidi Ex. 2.8.3).
    pub j2: bool,
    /// Solar third-body attraction (Sidi Eq. 2.8.16).
    pub sun: bool,
    /// Lunar third-body attraction (Sidi Eq. 2.8.16).
    pub moon: bool,
    /// Solar radiation pressure, when present (Sidi Eq. 2.8.23).
    pub srp: Option<SrpConfig>,
    /// Atmospheric drag, when present (Sidi Example 2.7.1).
    pub drag: Option<DragConfig>,
}

impl Perturbations {
    /// Checks the SRP and drag parameters, when they are on.
    ///
    /// # Errors
    /// As [`SrpConfig::validate`] and [`DragConfig::validate`].
    pub fn validate(&self) -> Result<(), PlantConfigError> {
        self.srp.as_ref().map_or(Ok(()), SrpConfig::validate)?;
        self.drag.as_ref().map_or(Ok(()), DragConfig::validate)
    }
}

/// J2 perturbing acceleration [m/s²] at inertial position `r` \[m\] (Sidi Ex. 2.8.3):
/// with A = ½ J2 R_e², a = μA [x(15z²/r⁷ − 3/r⁵), y(15z²/r⁷ − 3/r⁵),
/// z(15z²/r⁷ − 9/r⁵)]. The planet's pole is the inertial Z axis.
pub fn j2_acceleration(r: &Vector3<f64>, body: &CentralBody) -> Vector3<f64> {
    let rn = r.norm();
    let r2 = rn * rn;
    let k = 1.5 * body.j2 * body.mu * (body.radius * body.radius) / rn.powi(5);
    let z2 = 5.0 * r.z * r.z / r2;
    -k * Vector3::new(r.x * (1.0 - z2), r.y * (1.0 - z2), r.z * (3.0 - z2))
}

/// Third-body perturbing acceleration [m/s²], the exact form of Sidi Eq. 2.8.16:
/// μ_p (ρ/ρ³ − r_p/r_p³), with ρ = r_p − r from the spacecraft to the body.
pub fn third_body_acceleration(r: &Vector3<f64>, body_position: &Vector3<f64>, body_mu: f64) -> Vector3<f64> {
    let rho = body_position - r;
    body_mu * (rho / rho.norm().powi(3) - body_position / body_position.norm().powi(3))
}

/// SRP acceleration [m/s²] on a spacecraft of mass `mass` \[kg\] at `r` \[m\] with the sun
/// at `sun` \[m\]: |F| = P A C_p (Sidi Eq. 2.8.23) scaled by (1 AU/d)² and by the
/// illuminated fraction, directed away from the sun.
pub fn srp_acceleration(
    r: &Vector3<f64>,
    sun: &Vector3<f64>,
    mass: f64,
    srp: &SrpConfig,
    earth_radius: f64,
) -> Vector3<f64> {
    let lit = illumination(srp.shadow, r, sun, earth_radius);
    if lit == 0.0 || mass <= 0.0 {
        return Vector3::zeros();
    }
    let away = r - sun;
    let d = away.norm();
    let pressure = inverse_square(srp.pressure_at_1au, d);
    (lit * pressure * srp.area * srp.pressure_coefficient / mass) * (away / d)
}

/// Drag acceleration [m/s²] on a spacecraft of mass `mass` \[kg\] at inertial position
/// `r` \[m\] and velocity `v` [m/s]: F = ½ ρ v² C_d S (Sidi Example 2.7.1) against the
/// velocity relative to the co-rotating atmosphere v_rel = v − ω_E × r, so
/// a = −½ ρ (C_d S / m) |v_rel| v_rel, with ρ at the altitude |r| − `earth_radius` \[m\].
/// The relative velocity is the one the attitude's drag torque uses; on a circular orbit
/// the along-track part of a then gives Eq. 2.7.17 scaled by (v_rel,along / v)².
pub fn drag_acceleration(
    r: &Vector3<f64>,
    v: &Vector3<f64>,
    mass: f64,
    drag: &DragConfig,
    earth_radius: f64,
) -> Vector3<f64> {
    if mass <= 0.0 {
        return Vector3::zeros();
    }
    let relative = velocity_relative_to_atmosphere(r, v);
    let density = drag.atmosphere.density(r.norm() - earth_radius);
    (-0.5 * density * drag.drag_coefficient * drag.area / mass * relative.norm()) * relative
}

/// Validates a positive mass [kg].
pub(crate) fn check_mass(mass: f64) -> Result<f64, PlantConfigError> {
    positive("initial_mass", mass)
}
