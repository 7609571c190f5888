//! Rigid body with N reaction/momentum wheels in gyrostat form (Sidi §4.5, §7.3.1).
//!
//! Model (the same as Basilisk's hub with balanced wheels, so the fixtures in
//! `reference/basilisk/` apply directly):
//!
//! - `inertia` is the whole spacecraft's inertia tensor about its centre of mass in body
//!   axes, **including** the wheels as if they were locked (Sidi Eq. 4.2.9: products of
//!   inertia enter with minus signs, see [`inertia_tensor`]).
//! - Wheel i has the unit spin axis `g_i`, spin inertia `J_i` and speed `Omega_i`
//!   relative to the body (a state). Its motor torque `u_i` acts on the wheel about
//!   `+g_i`; the body feels `-u_i g_i` (Sidi Eq. 7.3.2).
//! - Total angular momentum in body axes `H = I omega + sum_i J_i Omega_i g_i`; Euler's
//!   equation in gyrostat form (Sidi Eq. 4.5.1 with wheels, §4.8)
//!   `dH/dt|_B + omega x H = L_ext` and the wheel equations
//!   `J_i (g_i . domega/dt + dOmega_i/dt) = u_i` give
//!   `(I - sum_i J_i g_i g_i^T) domega/dt = L_ext - omega x H - sum_i u_i g_i` and
//!   `dOmega_i/dt = u_i / J_i - g_i . domega/dt`.
//! - Attitude: quaternion of B relative to the inertial frame with Sidi Eq. 4.7.13 (see
//!   [`super::attitude`]); it is renormalised after every step.
//! - Kinetic energy (body plus rotors):
//!   `T = 1/2 omega^T I omega + sum_i J_i Omega_i (Omega_i / 2 + g_i . omega)`.
//!
//! Inputs are held constant over a step (zero-order hold); a state-dependent external
//! torque (gravity gradient, ...) is evaluated at every integrator stage by
//! [`RigidBody::step_with`].

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

use super::attitude::{dcm_body_from_inertial, from_scalar_last, quaternion_rate, to_scalar_last};
use crate::error::{PlantConfigError, Problem, finite, finite3, positive, unit3};
use crate::integrator::{DormandPrince45, DormandPrinceConfig, Rk4};

/// Number of attitude states ahead of the wheel speeds: quaternion (4) and rate (3).
const RIGID_STATES: usize = 7;

/// Inertia tensor from moments and products of inertia, Sidi Eq. 4.2.9: the products are
/// the positive integrals `I_xy = int x y dm` and enter the matrix with a minus sign [kg m^2].
pub fn inertia_tensor(ixx: f64, iyy: f64, izz: f64, ixy: f64, ixz: f64, iyz: f64) -> Matrix3<f64> {
    Matrix3::new(ixx, -ixy, -ixz, -ixy, iyy, -iyz, -ixz, -iyz, izz)
}

/// One reaction or momentum wheel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelConfig {
    /// Spin axis in body axes; normalised by [`RigidBody::try_new`] [-].
    pub axis_body: Vector3<f64>,
    /// Rotor spin inertia about the spin axis [kg m^2].
    pub spin_inertia: f64,
    /// Initial rotor speed relative to the body, positive about `axis_body` [rad/s].
    pub initial_speed: f64,
    /// Motor torques beyond +- this value are clipped [N m]; `None` applies them as given.
    pub max_motor_torque: Option<f64>,
}

/// Which integrator advances the body.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum IntegratorChoice {
    /// Classic fixed-step RK4, one step per call of `step` (the default).
    #[default]
    Rk4,
    /// Adaptive Dormand-Prince 5(4) inside each call of `step`, for reference runs.
    DormandPrince45(DormandPrinceConfig),
}

/// Configuration of a [`RigidBody`]. Build it with struct-update syntax from
/// `RigidBodyConfig::default()` so that fields added later keep their defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct RigidBodyConfig {
    /// Inertia tensor about the centre of mass in body axes, wheels included as locked
    /// rotors; symmetric positive definite, see [`inertia_tensor`] [kg m^2].
    pub inertia: Matrix3<f64>,
    /// The wheels, in the order of the motor-torque inputs.
    pub wheels: Vec<WheelConfig>,
    /// Initial attitude of the body relative to the inertial frame (convention in
    /// [`super::attitude`]).
    pub initial_attitude: UnitQuaternion<f64>,
    /// Initial body rate relative to the inertial frame, body axes [rad/s].
    pub initial_rate: Vector3<f64>,
    /// Integrator.
    pub integrator: IntegratorChoice,
}

impl Default for RigidBodyConfig {
    /// Unit inertia, no wheels, at rest with the body aligned with the inertial frame, RK4.
    fn default() -> Self {
        Self {
            inertia: Matrix3::identity(),
            wheels: Vec::new(),
            initial_attitude: UnitQuaternion::identity(),
            initial_rate: Vector3::zeros(),
            integrator: IntegratorChoice::Rk4,
        }
    }
}

/// Flags raised by the last `step` when it had to sanitise its inputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct InputFlags {
    /// A motor torque was non-finite (applied as zero) or the slice had the wrong length
    /// (missing torques are zero, extra ones are ignored).
    pub motor_torque_rejected: bool,
    /// A motor torque was clipped to its wheel's `max_motor_torque`.
    pub motor_torque_clipped: bool,
    /// The external torque was non-finite at some stage (applied as zero).
    pub external_torque_rejected: bool,
    /// The step size was not finite and positive (the step was skipped).
    pub step_rejected: bool,
}

/// Constant physical parameters of the gyrostat.
#[derive(Debug, Clone)]
struct Gyrostat {
    inertia: Matrix3<f64>,
    /// `(I - sum_i J_i g_i g_i^T)^-1` [1/(kg m^2)].
    reduced_inverse: Matrix3<f64>,
    axes: Vec<Vector3<f64>>,
    spin_inertia: Vec<f64>,
    max_torque: Vec<Option<f64>>,
}

impl Gyrostat {
    /// State derivative for motor torques `u` [N m] and external torque `l` [N m, body].
    fn derivative(&self, x: &[f64], u: &[f64], l: &Vector3<f64>, dx: &mut [f64]) {
        let q = [x[0], x[1], x[2], x[3]];
        let w = Vector3::new(x[4], x[5], x[6]);
        let speeds = &x[RIGID_STATES..];
        let mut h = self.inertia * w;
        let mut rhs = *l;
        for ((g, j), (om, ui)) in self.axes.iter().zip(&self.spin_inertia).zip(speeds.iter().zip(u)) {
            h += g * (j * om);
            rhs -= g * *ui;
        }
        rhs -= w.cross(&h);
        let w_dot = self.reduced_inverse * rhs;
        dx[..4].copy_from_slice(&quaternion_rate(&q, &w));
        dx[4..RIGID_STATES].copy_from_slice(w_dot.as_slice());
        for ((d, g), (j, ui)) in dx[RIGID_STATES..].iter_mut().zip(&self.axes).zip(self.spin_inertia.iter().zip(u)) {
            *d = ui / j - g.dot(&w_dot);
        }
    }
}

/// Rigid body with N wheels (gyrostat), the plant's attitude truth.
#[derive(Debug, Clone)]
pub struct RigidBody {
    params: Gyrostat,
    /// `[q1, q2, q3, q4, wx, wy, wz, Omega_1 .. Omega_N]`.
    state: Vec<f64>,
    time: f64,
    rk4: Rk4,
    dormand_prince: Option<DormandPrince45>,
    applied_torques: Vec<f64>,
    flags: InputFlags,
}

/// Checks that `inertia` is a physical inertia tensor: finite, symmetric, positive definite
/// and with principal moments obeying the triangle inequality (Sidi §4.4).
fn check_inertia(parameter: &'static str, inertia: &Matrix3<f64>) -> Result<(), PlantConfigError> {
    inertia.iter().try_for_each(|&v| finite(parameter, v).map(|_| ()))?;
    let scale = inertia.abs().max();
    if (inertia - inertia.transpose()).abs().max() > 1e-12 * scale {
        return Err(PlantConfigError::new(parameter, Problem::Inconsistent));
    }
    let moments = inertia.symmetric_eigenvalues();
    if moments.iter().any(|&m| m <= 0.0) {
        return Err(PlantConfigError::new(parameter, Problem::NotPositive));
    }
    let sum = moments.sum();
    if moments.iter().any(|&m| m > sum - m + 1e-12 * scale) {
        return Err(PlantConfigError::new(parameter, Problem::Inconsistent));
    }
    Ok(())
}

/// `(I - sum_i J_i g_i g_i^T)^-1`, or an error if the rotors' spin inertia leaves the body
/// nothing (the matrix is not positive definite).
fn reduced_inverse(
    inertia: &Matrix3<f64>,
    axes: &[Vector3<f64>],
    js: &[f64],
) -> Result<Matrix3<f64>, PlantConfigError> {
    let reduced = axes.iter().zip(js).fold(*inertia, |m, (g, j)| m - g * g.transpose() * *j);
    reduced.cholesky().map(|c| c.inverse()).ok_or(PlantConfigError::new("wheels.spin_inertia", Problem::Inconsistent))
}

impl RigidBody {
    /// Builds the body from a checked configuration.
    ///
    /// # Errors
    /// Non-finite values; an inertia that is not symmetric positive definite or violates
    /// the triangle inequality; a zero wheel axis; a non-positive spin inertia or torque
    /// limit; rotors whose spin inertia exceeds the body's (`I - sum J g g^T` not positive
    /// definite); bad Dormand-Prince tolerances.
    pub fn try_new(config: RigidBodyConfig) -> Result<Self, PlantConfigError> {
        check_inertia("inertia", &config.inertia)?;
        finite3("initial_rate", &config.initial_rate)?;
        let mut axes = Vec::with_capacity(config.wheels.len());
        let mut js = Vec::with_capacity(config.wheels.len());
        let mut clips = Vec::with_capacity(config.wheels.len());
        let mut state = Vec::with_capacity(RIGID_STATES + config.wheels.len());
        state.extend_from_slice(&to_scalar_last(&config.initial_attitude));
        state.extend_from_slice(config.initial_rate.as_slice());
        for (i, w) in config.wheels.iter().enumerate() {
            axes.push(unit3("wheels.axis_body", &w.axis_body).map_err(|e| e.at(i))?);
            js.push(positive("wheels.spin_inertia", w.spin_inertia).map_err(|e| e.at(i))?);
            state.push(finite("wheels.initial_speed", w.initial_speed).map_err(|e| e.at(i))?);
            if let Some(limit) = w.max_motor_torque {
                positive("wheels.max_motor_torque", limit).map_err(|e| e.at(i))?;
            }
            clips.push(w.max_motor_torque);
        }
        let reduced_inverse = reduced_inverse(&config.inertia, &axes, &js)?;
        let dormand_prince = match config.integrator {
            IntegratorChoice::Rk4 => None,
            IntegratorChoice::DormandPrince45(dp) => Some(DormandPrince45::try_new(dp, state.len())?),
        };
        let n = config.wheels.len();
        Ok(Self {
            params: Gyrostat { inertia: config.inertia, reduced_inverse, axes, spin_inertia: js, max_torque: clips },
            rk4: Rk4::new(state.len()),
            state,
            time: 0.0,
            dormand_prince,
            applied_torques: vec![0.0; n],
            flags: InputFlags::default(),
        })
    }

    /// Advances the body by `dt` [s] with the wheel motor torques `wheel_motor_torques`
    /// [N m, one per wheel, about `+axis_body`] and the external torque
    /// `external_torque_body` [N m, body axes], both held over the step.
    pub fn step(&mut self, dt: f64, wheel_motor_torques: &[f64], external_torque_body: &Vector3<f64>) {
        let l = *external_torque_body;
        self.step_with(dt, wheel_motor_torques, |_, _, _| l);
    }

    /// As [`RigidBody::step`], with the external torque [N m, body axes] computed by
    /// `external_torque(t, attitude, body_rate)` at every integrator stage from the stage's
    /// time [s], attitude and body rate [rad/s] (e.g. gravity gradient).
    pub fn step_with<F>(&mut self, dt: f64, wheel_motor_torques: &[f64], mut external_torque: F)
    where
        F: FnMut(f64, &UnitQuaternion<f64>, &Vector3<f64>) -> Vector3<f64>,
    {
        self.flags = InputFlags::default();
        if !(dt.is_finite() && dt > 0.0) {
            self.flags.step_rejected = true;
            return;
        }
        self.hold_motor_torques(wheel_motor_torques);
        let params = &self.params;
        let u = &self.applied_torques;
        let mut rejected = false;
        let t0 = self.time;
        let mut f = |t: f64, x: &[f64], dx: &mut [f64]| {
            let q = from_scalar_last([x[0], x[1], x[2], x[3]]);
            let w = Vector3::new(x[4], x[5], x[6]);
            let mut l = external_torque(t, &q, &w);
            if !l.iter().all(|v| v.is_finite()) {
                rejected = true;
                l = Vector3::zeros();
            }
            params.derivative(x, u, &l, dx);
        };
        match self.dormand_prince.as_mut() {
            None => self.rk4.step(&mut f, t0, &mut self.state, dt),
            Some(dp) => dp.integrate(&mut f, t0, &mut self.state, t0 + dt),
        }
        self.flags.external_torque_rejected = rejected;
        self.time = t0 + dt;
        self.normalise_attitude();
    }

    /// Sanitises and clips the motor torques into `applied_torques`.
    fn hold_motor_torques(&mut self, torques: &[f64]) {
        if torques.len() != self.applied_torques.len() {
            self.flags.motor_torque_rejected = true;
        }
        for (i, (applied, limit)) in self.applied_torques.iter_mut().zip(&self.params.max_torque).enumerate() {
            let u = torques.get(i).copied().unwrap_or(0.0);
            *applied = if u.is_finite() {
                u
            } else {
                self.flags.motor_torque_rejected = true;
                0.0
            };
            if let Some(m) = limit
                && applied.abs() > *m
            {
                self.flags.motor_torque_clipped = true;
                *applied = applied.clamp(-m, *m);
            }
        }
    }

    /// Renormalises the quaternion part of the state (and keeps the state finite).
    fn normalise_attitude(&mut self) {
        let q = from_scalar_last([self.state[0], self.state[1], self.state[2], self.state[3]]);
        self.state[..4].copy_from_slice(&to_scalar_last(&q));
    }

    /// Simulation time since construction [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Attitude of the body relative to the inertial frame (convention in [`super::attitude`]).
    pub fn attitude(&self) -> UnitQuaternion<f64> {
        from_scalar_last(self.quaternion())
    }

    /// Attitude as Sidi's scalar-last quaternion `[q1, q2, q3, q4]` of B relative to I.
    pub fn quaternion(&self) -> [f64; 4] {
        [self.state[0], self.state[1], self.state[2], self.state[3]]
    }

    /// Sidi's A(q): maps inertial components into body components [-].
    pub fn dcm_body_from_inertial(&self) -> Matrix3<f64> {
        dcm_body_from_inertial(&self.attitude())
    }

    /// Body rate relative to the inertial frame, body axes [rad/s].
    pub fn body_rate(&self) -> Vector3<f64> {
        Vector3::new(self.state[4], self.state[5], self.state[6])
    }

    /// Wheel speeds relative to the body, in wheel order [rad/s].
    pub fn wheel_speeds(&self) -> &[f64] {
        &self.state[RIGID_STATES..]
    }

    /// Axial angular momentum of each rotor in the inertial sense,
    /// `J_i (Omega_i + g_i . omega)` [N m s].
    pub fn wheel_momenta(&self) -> Vec<f64> {
        let w = self.body_rate();
        self.wheel_speeds()
            .iter()
            .zip(&self.params.axes)
            .zip(&self.params.spin_inertia)
            .map(|((om, g), j)| j * (om + g.dot(&w)))
            .collect()
    }

    /// Wheel spin axes in body axes (unit vectors), in wheel order [-].
    pub fn wheel_axes(&self) -> &[Vector3<f64>] {
        &self.params.axes
    }

    /// Wheel spin inertias, in wheel order [kg m^2].
    pub fn wheel_spin_inertias(&self) -> &[f64] {
        &self.params.spin_inertia
    }

    /// The motor torques applied over the last step, after sanitising and clipping [N m].
    pub fn applied_motor_torques(&self) -> &[f64] {
        &self.applied_torques
    }

    /// What the last step had to sanitise.
    pub fn input_flags(&self) -> InputFlags {
        self.flags
    }

    /// Inertia tensor of the whole spacecraft (locked rotors), body axes [kg m^2].
    pub fn inertia(&self) -> Matrix3<f64> {
        self.params.inertia
    }

    /// Total angular momentum about the centre of mass in body axes,
    /// `I omega + sum_i J_i Omega_i g_i` [N m s].
    pub fn angular_momentum_body(&self) -> Vector3<f64> {
        let w = self.body_rate();
        self.wheel_speeds()
            .iter()
            .zip(&self.params.axes)
            .zip(&self.params.spin_inertia)
            .fold(self.params.inertia * w, |h, ((om, g), j)| h + g * (j * om))
    }

    /// Total angular momentum in inertial components, `A^T H_B` [N m s]; constant without
    /// external torque.
    pub fn angular_momentum_inertial(&self) -> Vector3<f64> {
        self.dcm_body_from_inertial().transpose() * self.angular_momentum_body()
    }

    /// Rotational kinetic energy of body and rotors,
    /// `1/2 omega^T I omega + sum_i J_i Omega_i (Omega_i / 2 + g_i . omega)` [J].
    pub fn kinetic_energy(&self) -> f64 {
        let w = self.body_rate();
        let rotors: f64 = self
            .wheel_speeds()
            .iter()
            .zip(&self.params.axes)
            .zip(&self.params.spin_inertia)
            .map(|((om, g), j)| j * om * (0.5 * om + g.dot(&w)))
            .sum();
        0.5 * w.dot(&(self.params.inertia * w)) + rotors
    }

    /// Replaces the attitude (e.g. to start a scenario).
    pub fn set_attitude(&mut self, attitude: &UnitQuaternion<f64>) {
        self.state[..4].copy_from_slice(&to_scalar_last(attitude));
    }

    /// Replaces the body rate [rad/s, body axes]; non-finite components are ignored.
    pub fn set_body_rate(&mut self, rate: &Vector3<f64>) {
        if rate.iter().all(|v| v.is_finite()) {
            self.state[4..RIGID_STATES].copy_from_slice(rate.as_slice());
        }
    }

    /// Replaces the inertia tensor (mass properties that change as propellant is used),
    /// keeping the body rate and wheel speeds.
    ///
    /// # Errors
    /// As [`RigidBody::try_new`] for `inertia`; the body is left unchanged on error.
    pub fn set_inertia(&mut self, inertia: &Matrix3<f64>) -> Result<(), PlantConfigError> {
        check_inertia("inertia", inertia)?;
        self.params.reduced_inverse = reduced_inverse(inertia, &self.params.axes, &self.params.spin_inertia)?;
        self.params.inertia = *inertia;
        Ok(())
    }
}
