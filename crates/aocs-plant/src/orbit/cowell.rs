//! Cowell propagation of the translational state (Sidi §2.7.1, Eq. 2.7.3): the central
//! force plus the switchable perturbations, with an optional thrust and mass flow held
//! over each step (zero-order hold), integrated by fixed-step RK4 on (r, v, m).

use super::perturbations::{check_mass, drag_acceleration, j2_acceleration, srp_acceleration, third_body_acceleration};
use super::rk4::rk4_step;
use super::{CentralBody, OrbitState, Perturbations};
use crate::ephemeris::{MU_MOON, MU_SUN, moon_position, sun_position};
use crate::error::{PlantConfigError, finite, finite3};
use nalgebra::Vector3;

/// Configuration of a [`Cowell`] propagator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CowellConfig {
    /// Central body constants.
    pub body: CentralBody,
    /// Switchable perturbations.
    pub perturbations: Perturbations,
    /// Epoch of t = 0 [s since J2000], for the sun and moon ephemeris.
    pub epoch: f64,
    /// Initial inertial state.
    pub initial: OrbitState,
    /// Initial spacecraft mass \[kg\] (SRP, drag and thrust acceleration).
    pub initial_mass: f64,
}

/// External force and propellant flow held over one step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ThrustInput {
    /// Total thrust force on the spacecraft \[N\], inertial components.
    pub force: Vector3<f64>,
    /// Propellant mass flow [kg/s], >= 0 (Sidi Eq. C.2.1: ṁ = F/(g I_sp)).
    pub mass_flow: f64,
}

/// The Cowell orbit propagator: state, mass and time.
#[derive(Debug, Clone)]
pub struct Cowell {
    config: CowellConfig,
    state: OrbitState,
    mass: f64,
    time: f64,
    rejected_inputs: u64,
}

impl Cowell {
    /// Builds the propagator.
    ///
    /// # Errors
    /// Invalid body constants, SRP or drag parameters, a non-finite epoch or initial state, or a
    /// non-positive initial mass.
    pub fn try_new(config: CowellConfig) -> Result<Self, PlantConfigError> {
        config.body.validate()?;
        config.perturbations.validate()?;
        finite("epoch", config.epoch)?;
        finite3("initial.position", &config.initial.position)?;
        finite3("initial.velocity", &config.initial.velocity)?;
        if config.initial.position.norm() <= config.body.radius * 1e-3 {
            return Err(PlantConfigError::new("initial.position", crate::error::Problem::OutOfRange));
        }
        check_mass(config.initial_mass)?;
        Ok(Self { config, state: config.initial, mass: config.initial_mass, time: 0.0, rejected_inputs: 0 })
    }

    /// Current inertial state.
    pub fn state(&self) -> OrbitState {
        self.state
    }

    /// Current mass \[kg\].
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// Time since the start \[s\].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Epoch of the current time [s since J2000].
    pub fn epoch_now(&self) -> f64 {
        self.config.epoch + self.time
    }

    /// The configuration.
    pub fn config(&self) -> &CowellConfig {
        &self.config
    }

    /// Number of steps whose input was rejected (non-finite dt or thrust, negative flow,
    /// or a flow that would empty the spacecraft); such steps coast or are skipped.
    pub fn rejected_inputs(&self) -> u64 {
        self.rejected_inputs
    }

    /// Replaces the state (an impulsive burn, a scenario reset); the mass is kept.
    pub fn set_state(&mut self, state: OrbitState, mass: f64) {
        if state.is_finite() && mass.is_finite() && mass > 0.0 {
            self.state = state;
            self.mass = mass;
        } else {
            self.rejected_inputs += 1;
        }
    }

    /// Perturbing acceleration [m/s²] (everything but the central term) at `t` [s since
    /// start] for the inertial `state` and mass `mass` \[kg\].
    pub fn perturbing_acceleration(&self, t: f64, state: &OrbitState, mass: f64) -> Vector3<f64> {
        let p = &self.config.perturbations;
        let epoch = self.config.epoch + t;
        let r = &state.position;
        let mut a = Vector3::zeros();
        if p.j2 {
            a += j2_acceleration(r, &self.config.body);
        }
        if p.sun || p.srp.is_some() {
            let sun = sun_position(epoch);
            if p.sun {
                a += third_body_acceleration(r, &sun, MU_SUN);
            }
            if let Some(srp) = &p.srp {
                a += srp_acceleration(r, &sun, mass, srp, self.config.body.radius);
            }
        }
        if p.moon {
            a += third_body_acceleration(r, &moon_position(epoch), MU_MOON);
        }
        if let Some(drag) = &p.drag {
            a += drag_acceleration(r, &state.velocity, mass, drag, self.config.body.radius);
        }
        a
    }

    /// Total gravitational and perturbing acceleration [m/s²] (no thrust) at `t` [s since
    /// start] for the inertial `state` and mass `mass` \[kg\].
    pub fn acceleration(&self, t: f64, state: &OrbitState, mass: f64) -> Vector3<f64> {
        let r = &state.position;
        -self.config.body.mu * r / r.norm().powi(3) + self.perturbing_acceleration(t, state, mass)
    }

    /// Advances by `dt` \[s\] with `thrust` held over the step. A non-positive or
    /// non-finite `dt` does nothing; an invalid thrust is replaced by coasting and
    /// counted in [`Cowell::rejected_inputs`].
    pub fn step(&mut self, dt: f64, thrust: &ThrustInput) {
        if !(dt.is_finite() && dt > 0.0) {
            self.rejected_inputs += u64::from(dt.is_nan());
            return;
        }
        let valid = thrust.force.iter().all(|f| f.is_finite())
            && thrust.mass_flow.is_finite()
            && thrust.mass_flow >= 0.0
            && self.mass - thrust.mass_flow * dt > 0.0;
        let input = if valid {
            *thrust
        } else {
            self.rejected_inputs += 1;
            ThrustInput::default()
        };
        let (p, v) = (self.state.position, self.state.velocity);
        let x = [p.x, p.y, p.z, v.x, v.y, v.z, self.mass];
        let next = rk4_step(self.time, &x, dt, |t, x| {
            let [px, py, pz, vx, vy, vz, m] = *x;
            let state = OrbitState::new(Vector3::new(px, py, pz), Vector3::new(vx, vy, vz));
            let a = self.acceleration(t, &state, m) + input.force / m;
            [vx, vy, vz, a.x, a.y, a.z, -input.mass_flow]
        });
        let [px, py, pz, vx, vy, vz, m] = next;
        let state = OrbitState::new(Vector3::new(px, py, pz), Vector3::new(vx, vy, vz));
        if state.is_finite() {
            self.state = state;
            self.mass = m;
            self.time += dt;
        } else {
            self.rejected_inputs += 1;
        }
    }
}
