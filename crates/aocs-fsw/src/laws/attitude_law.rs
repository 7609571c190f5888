//! One of the error laws of Sidi §7.2, chosen at run time and driven by quaternions: the
//! law a three-axis mode flies (see `modes::ModeProfile`).

use super::error_law::{ErrorGeometry, ErrorLaw};
use super::{DcmLaw, ErrorLawConfig, EulerAngleLaw, EulerAngleLawConfig, EulerAxisLaw, LawOutput, PdGains};
use super::{FilteredPdConfig, FilteredPdLaw, Pid, PidConfig, QuaternionLaw, RateInput};
use crate::Vector3;
use crate::attitude::{EulerAngles, EulerSequence, Quaternion};
use crate::error::{ConfigError, positive};

/// The error laws of §7.2 (and a PID) that a mode can fly with guidance; the
/// time-optimal law of §7.6 is flown by the executive from the slew parameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum LawChoice {
    /// Quaternion error law, Eq. 7.2.15 (large angles; the default).
    #[default]
    Quaternion,
    /// Euler-angle error law, Eq. 7.2.2, on the angles of the body relative to the
    /// target frame in the given sequence (small angles only, §7.2.1).
    EulerAngle(EulerSequence),
    /// Direction-cosine error-matrix law, Eq. 7.2.10.
    Dcm,
    /// Euler-axis (eigen-axis) law, Eq. 7.2.12.
    EulerAxis,
    /// The quaternion law plus an integral of its error signal per axis (the PID of
    /// Sidi Eq. 5.2.1, §5.2, with the derivative on the measured rate).
    Pid,
    /// The per-axis quasi-time-optimal law of §7.6 (Eqs. 7.6.21-7.6.23).
    TimeOptimal,
    /// The sampled PD and noise-filter network of the PWM loop, Eq. 9.4.5, with the
    /// optional integrator of Example 9.4.1, on the attitude error alone.
    FilteredPd,
}

impl LawChoice {
    /// Telemetry code (explicit; the Euler sequence is not in it).
    pub const fn code(self) -> u8 {
        match self {
            Self::Quaternion => 0,
            Self::EulerAngle(_) => 1,
            Self::Dcm => 2,
            Self::EulerAxis => 3,
            Self::Pid => 4,
            Self::TimeOptimal => 5,
            Self::FilteredPd => 6,
        }
    }

    /// The scenario name.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Quaternion => "quaternion",
            Self::EulerAngle(_) => "euler_angle",
            Self::Dcm => "dcm",
            Self::EulerAxis => "euler_axis",
            Self::Pid => "pid",
            Self::TimeOptimal => "time_optimal",
            Self::FilteredPd => "filtered_pd",
        }
    }
}

/// The integral action of [`LawChoice::Pid`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct IntegralConfig {
    /// Zero of the PI network `K (1 + ω_z / s)` [rad/s], > 0: `K_i = K ω_z`. Place it
    /// well below the crossover so the margins stay (Sidi §9.4, Example 9.4.1: 0.05
    /// rad/s under a 0.75 rad/s crossover).
    pub zero: f64,
    /// Bound on each axis' integral torque as a fraction of the torque limit, in (0, 1].
    pub limit_fraction: f64,
}

impl Default for IntegralConfig {
    /// A zero at 0.01 rad/s (a tenth of the default 0.1 rad/s pointing bandwidth) and
    /// half the torque limit.
    fn default() -> Self {
        Self { zero: 0.01, limit_fraction: 0.5 }
    }
}

/// The quaternion law with a clamped integral of its error per axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PidLaw {
    core: ErrorLaw,
    integrators: [Pid; 3],
}

impl PidLaw {
    /// Builds the law: the proportional and rate gains of `law`, `K_i = K ω_z` per axis.
    ///
    /// # Errors
    /// See [`ErrorLawConfig::validate`]; `integral.zero` not > 0, `limit_fraction` not
    /// in (0, 1]; a torque limit is needed for the integral bound.
    pub fn try_new(law: ErrorLawConfig, integral: IntegralConfig) -> Result<Self, ConfigError> {
        let core = ErrorLaw::try_new(law)?;
        positive("integral.zero", integral.zero)?;
        crate::error::in_range("integral.limit_fraction", integral.limit_fraction, f64::MIN_POSITIVE, 1.0)?;
        let limit = law.torque_limit.ok_or(ConfigError::new("torque_limit", crate::error::Problem::Inconsistent))?;
        let axis = |k: f64, l: f64| {
            let limit = l * integral.limit_fraction;
            Pid::try_new(PidConfig { kp: 0.0, ki: k * integral.zero, kd: 0.0, output_limit: l, integral_limit: limit })
        };
        let g = law.gains.k;
        Ok(Self { core, integrators: [axis(g.x, limit.x)?, axis(g.y, limit.y)?, axis(g.z, limit.z)?] })
    }

    /// One step over `dt` \[s\] from the attitude `state` to `target`.
    pub fn step(&mut self, state: &Quaternion, target: &Quaternion, rates: &RateInput, dt: f64) -> LawOutput {
        let Some(geometry) = quaternion_geometry(state, target) else { return self.core.hold() };
        let e = geometry.error;
        let mut integral = Vector3::zeros();
        for ((pid, i), e) in self.integrators.iter_mut().zip(integral.iter_mut()).zip(e.iter()) {
            *i = pid.step(*e, 0.0, dt).integral;
        }
        self.core.step_with(&geometry, rates, &integral)
    }
}

/// What the laws need beyond the PD gains: the integral of [`LawChoice::Pid`], the
/// network of [`LawChoice::FilteredPd`] and its sample time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LawParameters {
    /// Integral action of the PID.
    pub integral: IntegralConfig,
    /// Filter and integrator of the sampled network.
    pub filtered_pd: FilteredPdConfig,
    /// Sample time of the network (the FSW period) \[s\].
    pub sample_time: f64,
}

/// The law a mode flies (held by value: the flight crate does not allocate, so the
/// PID's integrators make the enum as large as its largest variant).
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AttitudeLaw {
    /// Eq. 7.2.15.
    Quaternion(QuaternionLaw),
    /// Eq. 7.2.2, relative to the target frame.
    EulerAngle(EulerAngleLaw),
    /// Eq. 7.2.10.
    Dcm(DcmLaw),
    /// Eq. 7.2.12.
    EulerAxis(EulerAxisLaw),
    /// Eq. 7.2.15 with integral action.
    Pid(PidLaw),
    /// Eq. 9.4.5 (and the integrator of Example 9.4.1).
    FilteredPd(FilteredPdLaw),
}

impl AttitudeLaw {
    /// Builds the law `choice` ([`LawChoice::TimeOptimal`] flies the quaternion law
    /// here: its linear range, used while no attitude fix exists).
    ///
    /// # Errors
    /// The chosen law's own checks.
    pub fn try_new(choice: LawChoice, law: ErrorLawConfig, parameters: &LawParameters) -> Result<Self, ConfigError> {
        Ok(match choice {
            LawChoice::Quaternion | LawChoice::TimeOptimal => Self::Quaternion(QuaternionLaw::try_new(law)?),
            LawChoice::EulerAngle(sequence) => {
                Self::EulerAngle(EulerAngleLaw::try_new(EulerAngleLawConfig { law, sequence })?)
            }
            LawChoice::Dcm => Self::Dcm(DcmLaw::try_new(law)?),
            LawChoice::EulerAxis => Self::EulerAxis(EulerAxisLaw::try_new(law)?),
            LawChoice::Pid => Self::Pid(PidLaw::try_new(law, parameters.integral)?),
            LawChoice::FilteredPd => {
                Self::FilteredPd(FilteredPdLaw::try_new(law, parameters.filtered_pd, parameters.sample_time)?)
            }
        })
    }

    /// The PD gains.
    pub fn gains(&self) -> &PdGains {
        match self {
            Self::Quaternion(l) => &l.config().gains,
            Self::EulerAngle(l) => &l.config().gains,
            Self::Dcm(l) => &l.config().gains,
            Self::EulerAxis(l) => &l.config().gains,
            Self::Pid(l) => &l.core.config().gains,
            Self::FilteredPd(l) => &l.config().gains,
        }
    }

    /// One step over `dt` \[s\] from the attitude `state` (inertial -> body) to `target`
    /// (inertial -> target).
    pub fn step(&mut self, state: &Quaternion, target: &Quaternion, rates: &RateInput, dt: f64) -> LawOutput {
        match self {
            Self::Quaternion(l) => l.step(state, target, rates),
            Self::EulerAngle(l) => {
                // The body relative to the target frame: q_E⁻¹ = (q_S⁻¹ q_T)⁻¹.
                let relative = state.error_to(target).conjugate();
                l.step(&l.angles_of(&relative), &EulerAngles::default(), rates)
            }
            Self::Dcm(l) => l.step(&state.dcm(), &target.dcm(), rates),
            Self::EulerAxis(l) => l.step(&state.dcm(), &target.dcm(), rates),
            Self::Pid(l) => l.step(state, target, rates, dt),
            Self::FilteredPd(l) => l.step(state, target, rates),
        }
    }
}

/// The quaternion law's geometry (Eqs. 7.2.13-7.2.15), if both quaternions normalise.
pub(crate) fn quaternion_geometry(state: &Quaternion, target: &Quaternion) -> Option<ErrorGeometry> {
    let (s, t) = (state.try_normalize()?, target.try_normalize()?);
    let qe = s.error_to(&t);
    Some(ErrorGeometry {
        error: qe.vector() * (2.0 * qe.scalar()),
        angle: qe.angle(),
        body_from_ref: s.dcm().0,
        target_from_body: qe.dcm().0,
    })
}
