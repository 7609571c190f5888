//! The sampled control network of the PWM loop (Sidi §9.4, Fig. 9.4.1): the PD with its
//! noise filter, `G(s) = (K + K_d s)/(1 + τ s)`, by the Tustin transform (Eq. 9.4.5),
//! in series with the optional integrator `1 + ω_z/s` of Example 9.4.1, on the sampled
//! attitude error alone (the rate comes from the network, not from a gyro).
//!
//! Per axis, with `T` the sample time, Eq. 9.4.5 as a difference equation:
//!
//! `u_k = [(K T + 2K_d) e_k + (K T − 2K_d) e_{k−1} − (T − 2τ) u_{k−1}] / (T + 2τ)`.
//!
//! The integrator is the exact Tustin transform of `1 + ω_z/s`,
//! `G₁(z) = [(2/ω_z + T) z − (2/ω_z − T)] / ((2/ω_z)(z − 1))`, with its zero at `ω_z`
//! (the book's printed form with `1/ω_z`, `(20.25z − 19.75)/(20(z − 1))` for
//! `ω_z = 0.05`, `T = 0.25`, puts the zero at `2ω_z`). Written as
//! `G₁ G = G + (ω_z/s) G`, its state is the trapezoidal integral
//! `I_k = I_{k−1} + (ω_z T/2)(u_k + u_{k−1})`, bounded by the torque limit (no
//! wind-up while the thrusters saturate). The output `u_k + I_k` is scaled as a vector
//! into the torque limits (§7.4.3). With `K = ω_n² J`, `K_d = 2ξω_n J` (Sidi §9.4, Example 9.4.1), the
//! steady-state error to a constant disturbance `D` is `D/K` without the integrator
//! (Eq. 9.4.8) and zero with it.
//!
//! The first step starts from the steady state of its error (no derivative kick on mode
//! entry). The rate and acceleration feed-forwards of the §7.2 laws do not apply: the
//! network is for holds.

use super::attitude_law::quaternion_geometry;
use super::{ErrorLawConfig, LawOutput, LawStatus, RateInput, scale_into_limits};
use crate::Vector3;
use crate::attitude::Quaternion;
use crate::error::{ConfigError, non_negative, positive};

/// Parameters of the network beyond the PD gains.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FilteredPdConfig {
    /// Noise-filter time constant `τ` of Eq. 9.4.5 \[s\], >= 0.
    pub filter_time_constant: f64,
    /// Zero `ω_z` of the integrator `1 + ω_z/s` [rad/s], well below the crossover
    /// (Example 9.4.1: 0.05 rad/s under 0.75 rad/s); `None` for no integrator.
    pub integrator_zero: Option<f64>,
}

impl Default for FilteredPdConfig {
    /// Example 9.4.1's filter, τ = 0.3 s, without the integrator.
    fn default() -> Self {
        Self { filter_time_constant: 0.3, integrator_zero: None }
    }
}

/// The difference-equation coefficients of one axis (Eq. 9.4.5 and `G₁`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NetworkCoefficients {
    /// Weight of `e_k`: `(K T + 2K_d)/(T + 2τ)` [N·m/rad].
    pub b0: f64,
    /// Weight of `e_{k−1}`: `(K T − 2K_d)/(T + 2τ)` [N·m/rad].
    pub b1: f64,
    /// Weight of `−u_{k−1}`: `(T − 2τ)/(T + 2τ)` [-].
    pub a1: f64,
    /// Trapezoidal integrator gain `ω_z T/2` (0 without the integrator) [-].
    pub integrator: f64,
}

impl NetworkCoefficients {
    /// Coefficients for the gains `k` [N·m/rad], `kd` [N·m·s/rad], the sample time `t`
    /// \[s\] and `config`.
    pub fn new(k: f64, kd: f64, t: f64, config: &FilteredPdConfig) -> Self {
        let tau = config.filter_time_constant;
        let d = t + 2.0 * tau;
        Self {
            b0: (k * t + 2.0 * kd) / d,
            b1: (k * t - 2.0 * kd) / d,
            a1: (t - 2.0 * tau) / d,
            integrator: config.integrator_zero.map_or(0.0, |wz| wz * t / 2.0),
        }
    }
}

/// One axis of the network with its state.
#[derive(Debug, Clone, Copy, PartialEq)]
struct AxisNetwork {
    c: NetworkCoefficients,
    /// Steady-state gain `K` (for the bumpless start) [N·m/rad].
    k: f64,
    /// Bound of the integral [N·m].
    limit: f64,
    last_error: f64,
    last_output: f64,
    integral: f64,
    started: bool,
}

impl AxisNetwork {
    fn new(c: NetworkCoefficients, k: f64, limit: f64) -> Self {
        Self { c, k, limit, last_error: 0.0, last_output: 0.0, integral: 0.0, started: false }
    }

    /// `(u_k, I_k)` [N·m] for the error `e` \[rad\].
    fn step(&mut self, e: f64) -> (f64, f64) {
        if !self.started {
            (self.last_error, self.last_output, self.started) = (e, self.k * e, true);
        }
        let c = &self.c;
        let u = c.b0 * e + c.b1 * self.last_error - c.a1 * self.last_output;
        let integral = self.integral + c.integrator * (u + self.last_output);
        self.integral = integral.clamp(-self.limit, self.limit);
        (self.last_error, self.last_output) = (e, u);
        (u, self.integral)
    }
}

/// The filtered PD network with its optional integrator, per body axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilteredPdLaw {
    config: ErrorLawConfig,
    axes: [AxisNetwork; 3],
    last: LawOutput,
}

impl FilteredPdLaw {
    /// Builds the network of `law`'s gains at the sample time `sample_time` \[s\].
    ///
    /// # Errors
    /// See [`ErrorLawConfig::validate`]; `sample_time` not > 0,
    /// `filter_time_constant` negative, `integrator_zero` not > 0.
    pub fn try_new(law: ErrorLawConfig, network: FilteredPdConfig, sample_time: f64) -> Result<Self, ConfigError> {
        law.validate()?;
        positive("sample_time", sample_time)?;
        non_negative("filtered_pd.filter_time_constant", network.filter_time_constant)?;
        if let Some(wz) = network.integrator_zero {
            positive("filtered_pd.integrator_zero", wz)?;
        }
        let limits = law.torque_limit.unwrap_or(Vector3::repeat(f64::INFINITY));
        let axis = |k: f64, kd: f64, limit: f64| {
            AxisNetwork::new(NetworkCoefficients::new(k, kd, sample_time, &network), k, limit)
        };
        let (g, l) = (law.gains, limits);
        let axes = [axis(g.k.x, g.kd.x, l.x), axis(g.k.y, g.kd.y, l.y), axis(g.k.z, g.kd.z, l.z)];
        Ok(Self { config: law, axes, last: LawOutput { scale: 1.0, ..LawOutput::default() } })
    }

    /// The PD gains, limits and inertia.
    pub fn config(&self) -> &ErrorLawConfig {
        &self.config
    }

    /// The coefficients of the X axis' difference equation.
    pub fn coefficients(&self) -> NetworkCoefficients {
        self.axes.first().map(|a| a.c).unwrap_or(NetworkCoefficients { b0: 0.0, b1: 0.0, a1: 0.0, integrator: 0.0 })
    }

    /// One sample from the attitude `state` to `target` (both inertial -> frame); the
    /// rates are used for the reported relative rate only.
    pub fn step(&mut self, state: &Quaternion, target: &Quaternion, rates: &RateInput) -> LawOutput {
        let Some(g) = quaternion_geometry(state, target) else { return self.hold() };
        if !(g.error.iter().all(|x| x.is_finite()) && g.angle.is_finite()) {
            return self.hold();
        }
        let mut network = Vector3::zeros();
        let mut integral = Vector3::zeros();
        for ((axis, e), (u, i)) in
            self.axes.iter_mut().zip(g.error.iter()).zip(network.iter_mut().zip(integral.iter_mut()))
        {
            (*u, *i) = axis.step(*e);
        }
        let unsaturated = network + integral;
        let limits = self.config.torque_limit.unwrap_or(Vector3::repeat(f64::INFINITY));
        let scaled = scale_into_limits(&unsaturated, &limits);
        self.last = LawOutput {
            error: g.error,
            error_angle: g.angle,
            relative_rate: rates.body_rate - g.body_from_ref * rates.reference_rate,
            proportional: network,
            integral,
            unsaturated,
            scale: scaled.scale,
            torque: scaled.value,
            status: if scaled.scale < 1.0 { LawStatus::Saturated } else { LawStatus::Nominal },
            ..LawOutput::default()
        };
        self.last
    }

    fn hold(&mut self) -> LawOutput {
        self.last.status = LawStatus::HeldNonFinite;
        self.last
    }
}

#[cfg(test)]
mod tests;
