//! Magnetic torquer (torqrod) dipole model (Sidi C.5).
//!
//! The commanded dipole maps to the produced one linearly up to the linear limit, then
//! approaches the saturation dipole smoothly:
//! m = m_lin + (m_sat − m_lin) tanh((|m_c| − m_lin)/(m_sat − m_lin)) beyond m_lin, which is
//! continuous with slope 1 at the linear limit (Fig. C.5.1; ITHACO Table C.5.1 gives the
//! linear and saturation moments). A residual dipole (Table C.5.1) is always present. The
//! torque on the spacecraft is m × B with the true field in body axes (Eq. C.5.1).

use crate::error::{PlantConfigError, Problem, finite3, positive, unit3};
use nalgebra::Vector3;

/// Configuration of a [`MagneticTorquer`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MagneticTorquerConfig {
    /// Rod axis, body axes (normalised).
    pub axis: Vector3<f64>,
    /// End of the linear range [A·m²] (TR100CFR: 110).
    pub linear_dipole: f64,
    /// Saturation dipole [A·m²] (TR100CFR: 130), > the linear limit.
    pub saturation_dipole: f64,
    /// Residual dipole, body axes [A·m²] (TR100CFR: 1.0 along the rod).
    pub residual_dipole: Vector3<f64>,
}

impl Default for MagneticTorquerConfig {
    /// ITHACO TR100CFR on X_B (Table C.5.1).
    fn default() -> Self {
        Self { axis: Vector3::x(), linear_dipole: 110.0, saturation_dipole: 130.0, residual_dipole: Vector3::x() }
    }
}

/// A magnetic torquer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MagneticTorquer {
    config: MagneticTorquerConfig,
}

impl MagneticTorquer {
    /// Builds the torquer.
    ///
    /// # Errors
    /// A zero axis, a non-positive linear limit, a saturation dipole not above it, or a
    /// non-finite residual.
    pub fn try_new(mut config: MagneticTorquerConfig) -> Result<Self, PlantConfigError> {
        config.axis = unit3("axis", &config.axis)?;
        positive("linear_dipole", config.linear_dipole)?;
        positive("saturation_dipole", config.saturation_dipole)?;
        if config.saturation_dipole <= config.linear_dipole {
            return Err(PlantConfigError::new("saturation_dipole", Problem::Inconsistent));
        }
        finite3("residual_dipole", &config.residual_dipole)?;
        Ok(Self { config })
    }

    /// Produced dipole along the rod for a commanded dipole `command` [A·m²] (no residual);
    /// a non-finite command gives 0.
    pub fn rod_dipole(&self, command: f64) -> f64 {
        let (lin, sat) = (self.config.linear_dipole, self.config.saturation_dipole);
        if !command.is_finite() {
            0.0
        } else if command.abs() <= lin {
            command
        } else {
            (lin + (sat - lin) * ((command.abs() - lin) / (sat - lin)).tanh()).copysign(command)
        }
    }

    /// Total dipole, body axes [A·m²]: the rod's plus the residual.
    pub fn dipole(&self, command: f64) -> Vector3<f64> {
        self.config.axis * self.rod_dipole(command) + self.config.residual_dipole
    }
}
