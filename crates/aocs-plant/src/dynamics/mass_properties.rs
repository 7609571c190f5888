//! Mass properties that change as propellant is used (issue 6; Sidi Ch. 3 for the
//! propellant use itself).
//!
//! Model (a project assumption; the book gives none): the spacecraft is a dry part of fixed
//! mass and inertia plus propellant whose inertia about the spacecraft's centre of mass
//! scales linearly with the propellant mass left, from `full_propellant_inertia` at
//! `propellant_capacity` to zero when empty; the centre of mass does not move. When the
//! inertia changes the body rate is kept: the expelled propellant carries its own share
//! `delta_I omega` of the angular momentum away (jet damping is neglected).

use nalgebra::Matrix3;

use crate::error::{PlantConfigError, Problem, finite, non_negative, positive};

/// Dry and propellant mass properties.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassPropertiesConfig {
    /// Dry mass [kg].
    pub dry_mass: f64,
    /// Dry inertia about the centre of mass, body axes (wheels locked) [kg m^2].
    pub dry_inertia: Matrix3<f64>,
    /// Propellant mass the tanks hold when full [kg].
    pub propellant_capacity: f64,
    /// Propellant mass at the start [kg], at most `propellant_capacity`.
    pub initial_propellant: f64,
    /// Inertia of a full propellant load about the centre of mass, body axes [kg m^2]
    /// (symmetric positive semi-definite).
    pub full_propellant_inertia: Matrix3<f64>,
}

/// The spacecraft's current mass and inertia.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    config: MassPropertiesConfig,
    propellant: f64,
}

impl MassProperties {
    /// Checks the configuration.
    ///
    /// # Errors
    /// Non-positive dry mass or capacity, an initial load beyond the capacity, a
    /// propellant inertia that is not symmetric positive semi-definite, non-finite values.
    /// The dry inertia is checked when it reaches the rigid body.
    pub fn try_new(config: MassPropertiesConfig) -> Result<Self, PlantConfigError> {
        positive("dry_mass", config.dry_mass)?;
        positive("propellant_capacity", config.propellant_capacity)?;
        non_negative("initial_propellant", config.initial_propellant)?;
        if config.initial_propellant > config.propellant_capacity {
            return Err(PlantConfigError::new("initial_propellant", Problem::Inconsistent));
        }
        for (name, m) in
            [("dry_inertia", &config.dry_inertia), ("full_propellant_inertia", &config.full_propellant_inertia)]
        {
            m.iter().try_for_each(|&v| finite(name, v).map(|_| ()))?;
        }
        let p = &config.full_propellant_inertia;
        if (p - p.transpose()).amax() > 1e-12 * p.amax().max(1.0) || p.symmetric_eigenvalues().min() < -1e-12 * p.amax()
        {
            return Err(PlantConfigError::new("full_propellant_inertia", Problem::Inconsistent));
        }
        Ok(Self { config, propellant: config.initial_propellant })
    }

    /// Propellant left [kg].
    pub fn propellant(&self) -> f64 {
        self.propellant
    }

    /// Total mass [kg].
    pub fn mass(&self) -> f64 {
        self.config.dry_mass + self.propellant
    }

    /// Inertia about the centre of mass, body axes:
    /// `I_dry + (m_p / m_capacity) I_propellant_full` [kg m^2].
    pub fn inertia(&self) -> Matrix3<f64> {
        self.config.dry_inertia
            + self.config.full_propellant_inertia * (self.propellant / self.config.propellant_capacity)
    }

    /// Uses up to `mass` [kg] of propellant and returns what was actually used (none for a
    /// negative or non-finite request, at most what is left).
    pub fn consume(&mut self, mass: f64) -> f64 {
        let used = if mass.is_finite() { mass.clamp(0.0, self.propellant) } else { 0.0 };
        self.propellant -= used;
        used
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    fn config() -> MassPropertiesConfig {
        MassPropertiesConfig {
            dry_mass: 1200.0,
            dry_inertia: Matrix3::from_diagonal(&Vector3::new(900.0, 800.0, 600.0)),
            propellant_capacity: 800.0,
            initial_propellant: 800.0,
            full_propellant_inertia: Matrix3::from_diagonal(&Vector3::new(200.0, 200.0, 100.0)),
        }
    }

    #[test]
    fn inertia_and_mass_fall_linearly_with_propellant_use() {
        let mut mp = MassProperties::try_new(config()).unwrap();
        assert_eq!(mp.mass(), 2000.0);
        assert_eq!(mp.consume(200.0), 200.0);
        assert!((mp.inertia() - Matrix3::from_diagonal(&Vector3::new(1050.0, 950.0, 675.0))).amax() < 1e-12);
        assert_eq!(mp.consume(f64::NAN), 0.0);
        assert_eq!(mp.consume(-5.0), 0.0);
        assert_eq!(mp.consume(1e6), 600.0);
        assert_eq!(mp.mass(), 1200.0);
        assert_eq!(mp.inertia(), config().dry_inertia);
    }

    #[test]
    fn rejects_overfilled_tanks() {
        let bad = MassPropertiesConfig { initial_propellant: 900.0, ..config() };
        assert_eq!(MassProperties::try_new(bad).unwrap_err().parameter, "initial_propellant");
    }
}
