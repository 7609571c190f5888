//! Orbit: two-body and perturbed (Cowell) propagation, elements, burns, the orbit
//! reference frame and relative motion (Sidi Ch. 2, Ch. 3, §4.7.2).
//!
//! Frames: the inertial frame I is Earth-centred and non-rotating (X toward the vernal
//! equinox, Z toward the north pole, the mean equator and equinox of the simple
//! ephemeris in [`crate::ephemeris`]). Positions are in \[m\], velocities in [m/s], angles
//! in \[rad\], time in \[s\].

mod burns;
mod central_body;
mod cowell;
mod elements;
mod frame;
mod kepler;
mod maneuvers;
mod perturbations;
mod relative;
mod rk4;

pub use burns::{ImpulsiveBurn, rocket_delta_v, rocket_final_mass, rocket_propellant};
pub use central_body::CentralBody;
pub use cowell::{Cowell, CowellConfig, ThrustInput};
pub use elements::{Elements, ElementsError};
pub use frame::{OrbitFrame, dcm_ref_from_inertial};
pub use kepler::{
    eccentric_from_mean, eccentric_from_true, mean_motion, period, propagate_two_body, true_from_eccentric,
};
pub use maneuvers::{
    circularisation_delta_v, combined_plane_change_delta_v, flight_path_angle, hohmann_delta_v, plane_change_delta_v,
    vis_viva_speed,
};
pub use perturbations::{
    DragConfig, Perturbations, SrpConfig, drag_acceleration, j2_acceleration, srp_acceleration, third_body_acceleration,
};
pub use relative::{CwState, hill_relative_state, inertial_from_hill};

use nalgebra::Vector3;

/// Position and velocity of a body in the inertial frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrbitState {
    /// Position \[m\], inertial components.
    pub position: Vector3<f64>,
    /// Velocity [m/s], inertial components.
    pub velocity: Vector3<f64>,
}

impl OrbitState {
    /// A state from position \[m\] and velocity [m/s].
    pub const fn new(position: Vector3<f64>, velocity: Vector3<f64>) -> Self {
        Self { position, velocity }
    }

    /// Specific orbital energy v²/2 − μ/r [J/kg], Sidi Eq. 2.4.19.
    pub fn specific_energy(&self, mu: f64) -> f64 {
        0.5 * self.velocity.norm_squared() - mu / self.position.norm()
    }

    /// Specific angular momentum h = r × v [m²/s], Sidi Eq. 2.6.11.
    pub fn angular_momentum(&self) -> Vector3<f64> {
        self.position.cross(&self.velocity)
    }

    /// True when both vectors are finite.
    pub fn is_finite(&self) -> bool {
        self.position.iter().chain(self.velocity.iter()).all(|x| x.is_finite())
    }
}
