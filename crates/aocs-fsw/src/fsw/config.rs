//! The configuration of the whole flight software, validated once by `Fsw::try_new`.

use super::InputLimits;
use super::executive::pointing_law;
use super::mission_config::validate_mission;
pub use super::mission_config::{EngineConfig, MomentumWheelConfig, PrecessionSetup, SpinConfig, ThrustersConfig};
use super::thruster_chain::four_thruster_control;
use crate::Vector3;
use crate::actuation::ThrusterSelection;
use crate::actuation::{BdotConfig, PwmLaw, WheelSaturation, WheelSetConfig};
use crate::attitude::Quaternion;
use crate::capacity::MAX_WHEELS;
use crate::error::{ConfigError, Problem, positive, positive3};
use crate::estimation::{MekfConfig, RateEstimatorConfig, VectorRateConfig};
use crate::laws::{FilteredPdConfig, IntegralConfig, LawChoice};
use crate::modes::fdir::FdirConfig;
use crate::modes::{
    Actuation, AttitudeSource, Controller, ModeBehaviour, ModeId, SensorStatus, SequenceConfig, ThrusterModulation,
};
use crate::momentum::{MagneticUnloadingConfig, NullSpaceConfig, NullSpaceTarget, UnloadTriggerConfig};
use crate::slew::ThreeAxisTimeOptimalConfig;

/// Attitude determination: the filter and the noise of each attitude sensor.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct EstimatorConfig {
    /// Gyro noise, initial uncertainty and innovation gate of the filter.
    pub mekf: MekfConfig,
    /// Star-tracker 1-σ noise per axis \[rad\].
    pub star_tracker_sigma: f64,
    /// Fine sun sensor 1-σ noise per axis \[rad\].
    pub sun_sigma: f64,
    /// Coarse sun sensor 1-σ noise per axis \[rad\].
    pub coarse_sun_sigma: f64,
    /// Earth sensor 1-σ noise per axis \[rad\].
    pub earth_sigma: f64,
    /// Magnetometer direction 1-σ noise per axis \[rad\].
    pub magnetometer_sigma: f64,
}

impl Default for EstimatorConfig {
    /// The noise of a FOG-class gyro (1e-5 rad/√s ARW, 1e-8 rad/s/√s RRW), a 5 arcsec
    /// star tracker, 0.05° fine and 1° coarse sun sensors, a 0.1° earth sensor and a 1°
    /// magnetometer direction, from 0.05 rad and 10°/h of initial uncertainty.
    fn default() -> Self {
        const DEG: f64 = core::f64::consts::PI / 180.0;
        Self {
            mekf: MekfConfig {
                gyro_angle_random_walk: 1e-5,
                gyro_rate_random_walk: 1e-8,
                initial_attitude_sigma: 0.05,
                initial_bias_sigma: 10.0 * DEG / 3600.0,
                innovation_gate: 1.0e3,
            },
            star_tracker_sigma: 5.0 * DEG / 3600.0,
            sun_sigma: 0.05 * DEG,
            coarse_sun_sigma: DEG,
            earth_sigma: 0.1 * DEG,
            magnetometer_sigma: DEG,
        }
    }
}

impl EstimatorConfig {
    fn validate(&self) -> Result<(), ConfigError> {
        positive("estimator.star_tracker_sigma", self.star_tracker_sigma)?;
        positive("estimator.sun_sigma", self.sun_sigma)?;
        positive("estimator.coarse_sun_sigma", self.coarse_sun_sigma)?;
        positive("estimator.earth_sigma", self.earth_sigma)?;
        positive("estimator.magnetometer_sigma", self.magnetometer_sigma).map(|_| ())
    }
}

/// The reaction-wheel assembly as the flight software knows it.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct WheelsConfig {
    /// Geometry, torque limits and saturation policy (Sidi §7.3.4).
    pub set: WheelSetConfig,
    /// Spin inertia of each wheel [kg·m²] (slots beyond `set.count` unused).
    pub inertia: [f64; MAX_WHEELS],
    /// Decay rate of the null-space momentum of redundant sets [1/s] (Sidi §7.3.5);
    /// `None` for no management.
    pub null_space_gain: Option<f64>,
    /// What the null-space momentum is driven to.
    pub null_space_target: NullSpaceTarget,
}

impl WheelsConfig {
    /// The null-space manager's configuration, if management is on.
    pub fn null_space(&self) -> Option<NullSpaceConfig> {
        self.null_space_gain.map(|gain| NullSpaceConfig {
            gain,
            wheel_inertia: self.inertia,
            target: self.null_space_target,
        })
    }

    /// Momentum of each wheel [N·m·s] from its speed [rad/s] (`h = J ω`).
    pub fn momentum(&self, speed: &[f64; MAX_WHEELS]) -> [f64; MAX_WHEELS] {
        core::array::from_fn(|i| speed.get(i).zip(self.inertia.get(i)).map_or(0.0, |(w, j)| w * j))
    }

    fn validate(&self) -> Result<(), ConfigError> {
        self.inertia.iter().take(self.set.count).try_for_each(|&j| positive("wheels.inertia", j).map(|_| ()))
    }
}

/// Magnetic unloading of the wheels (Sidi §7.5) with its hysteresis trigger.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct UnloadingConfig {
    /// Cross-product law (gain, nominal momentum, dipole limit).
    pub law: MagneticUnloadingConfig,
    /// Start/stop thresholds on the excess momentum norm [N·m·s].
    pub trigger: UnloadTriggerConfig,
}

/// The three-axis pointing law (Sidi Eq. 7.2.15) and its loop shape.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PointingConfig {
    /// Closed-loop natural frequency ωn [rad/s] (gains from Sidi Eq. 7.6.7).
    pub natural_frequency: f64,
    /// Damping ratio ζ.
    pub damping: f64,
    /// Per-axis torque limit of the law [N·m]; the vector is scaled as a whole.
    pub torque_limit: Vector3,
}

/// Rate damping after separation or tumbling.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct RateDampingConfig {
    /// B-dot with the magnetic torquers, when the spacecraft has them.
    pub bdot: Option<BdotConfig>,
    /// Rate-feedback gain of the wheels, `T = -K_d ω` [N·m·s/rad]; `None` for B-dot only.
    pub wheel_gain: Option<Vector3>,
}

/// Sun pointing (sun acquisition, sun pointing and safe modes, Sidi Table 1.1 events 5-6).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SunPointingConfig {
    /// Body axis to point at the sun (Sidi §1.2: -X_B), unit vector.
    pub body_axis: Vector3,
    /// Roll rate about the sun line once pointed [rad/s] (Table 1.1: 0.5 deg/s).
    pub roll_rate: f64,
    /// Body rate commanded while the sun is not seen (sun search) [rad/s].
    pub search_rate: Vector3,
}

/// How the `slew` mode turns to its target: a profiled eigen-axis slew within rate and
/// acceleration limits (the default), or, with `time_optimal`, the per-axis
/// quasi-time-optimal law of Sidi §7.6 (bang-bang on the switching curve of
/// Eq. 7.6.21 with the delay compensation of Eq. 7.6.23, linear near the target).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SlewLimits {
    /// Eigen-axis rate limit [rad/s].
    pub max_rate: f64,
    /// Eigen-axis acceleration limit [rad/s²].
    pub max_acceleration: f64,
    /// The per-axis time-optimal law instead of the profile, if set.
    #[cfg_attr(feature = "serde", serde(default))]
    pub time_optimal: Option<ThreeAxisTimeOptimalConfig>,
}

/// Parameters of the methods a mode's profile may choose (`modes::ModeProfile`).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ProfileParameters {
    /// Integral action of the `pid` law.
    pub integral: IntegralConfig,
    /// Rate filter of the `gyroless` source (Sidi §7.2.6).
    pub rate_filter: RateEstimatorConfig,
    /// The rate of the `gyroless` source from the measured directions, while the star
    /// tracker does not track.
    #[cfg_attr(feature = "serde", serde(default))]
    pub vector_rate: VectorRateConfig,
    /// Noise filter and integrator of the `filtered_pd` law (Sidi Eq. 9.4.5).
    #[cfg_attr(feature = "serde", serde(default))]
    pub filtered_pd: FilteredPdConfig,
    /// Pulse-width law of the `pwm` thruster modulation (Sidi Eq. 9.4.6 or 9.4.4).
    #[cfg_attr(feature = "serde", serde(default))]
    pub pwm: PwmLaw,
}

impl Default for ProfileParameters {
    /// [`IntegralConfig::default`]; a 1 rad/s rate filter (ten times the default
    /// pointing bandwidth) restarting after a 1 s star-tracker gap;
    /// [`VectorRateConfig::default`]; [`FilteredPdConfig::default`]; the
    /// momentum-matched PWM (Eq. 9.4.6).
    fn default() -> Self {
        Self {
            integral: IntegralConfig::default(),
            rate_filter: RateEstimatorConfig { bandwidth: 1.0, max_gap: 1.0 },
            vector_rate: VectorRateConfig::default(),
            filtered_pd: FilteredPdConfig::default(),
            pwm: PwmLaw::default(),
        }
    }
}

/// Everything `Fsw::try_new` needs.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FswConfig {
    /// FSW cycle period \[s\].
    pub period: f64,
    /// Principal moments of inertia [kg·m²], for gain design.
    pub inertia: Vector3,
    /// The mission sequence.
    pub sequence: SequenceConfig,
    /// Plausibility limits of the input checks.
    pub input_limits: InputLimits,
    /// Which sensors are fitted: faults of sensors that are not fitted are not raised.
    pub fitted_sensors: SensorStatus,
    /// Attitude determination.
    pub estimator: EstimatorConfig,
    /// Reaction wheels, if any.
    pub wheels: Option<WheelsConfig>,
    /// Saturation dipole of each magnetic torquer [A·m²], if any.
    pub max_dipole: Option<f64>,
    /// Magnetic unloading, if any (needs wheels and torquers).
    pub unloading: Option<UnloadingConfig>,
    /// Three-axis pointing law.
    pub pointing: PointingConfig,
    /// Rate damping.
    pub rate_damping: RateDampingConfig,
    /// Sun pointing.
    pub sun_pointing: SunPointingConfig,
    /// Profiled slews.
    pub slew: SlewLimits,
    /// Initial inertial pointing target of `fine_pointing` (reference -> body).
    pub initial_target: Quaternion,
    /// Reaction thrusters, if any (the GEO and spinning missions).
    pub thrusters: Option<ThrustersConfig>,
    /// Apogee boost motor, if any.
    pub engine: Option<EngineConfig>,
    /// Momentum wheel and the bias loops of `normal`, if any.
    pub momentum_wheel: Option<MomentumWheelConfig>,
    /// Spin-stabilised modes, if any.
    pub spin: Option<SpinConfig>,
    /// Fault detectors (gyro, dropouts, wheels, star-tracker re-acquisition); the wheel
    /// check is inactive without wheels.
    pub fdir: FdirConfig,
    /// Parameters of the laws and sources the modes' profiles choose.
    #[cfg_attr(feature = "serde", serde(default))]
    pub profile_parameters: ProfileParameters,
}

impl Default for FswConfig {
    /// The smallest flight software that flies, as a start for building one: a 0.1 s
    /// cycle; unit principal moments of inertia; three reaction wheels on the body axes
    /// (0.01 kg·m², 0.05 N·m, the torque vector scaled into the limits); a gyro and coarse sun sensors fitted;
    /// `standby` waiting for the ground and falling back above 10°/s to `safe`, which
    /// points −X_B at the sun (Sidi §1.2) with the pointing law at ωn = 0.1 rad/s,
    /// ζ = 0.7, limited to 0.05 N·m; the estimator's default noise
    /// ([`EstimatorConfig::default`]); slews of 1°/s and 0.05°/s²; no fault detector. Set at least the
    /// inertia, the actuators, the sensors and the sequence of your spacecraft;
    /// [`FswConfig::validate`] (called by `Fsw::try_new`) checks the result.
    fn default() -> Self {
        const DEG: f64 = core::f64::consts::PI / 180.0;
        let mut sequence = SequenceConfig::default();
        if let Some(standby) = sequence.rules_mut(crate::modes::ModeId::Standby) {
            standby.enabled = true;
            standby.terminal = true;
            standby.max_rate = Some(10.0 * DEG);
        }
        if let Some(safe) = sequence.rules_mut(crate::modes::ModeId::Safe) {
            safe.enabled = true;
            safe.terminal = true;
        }
        let mut axes = [Vector3::zeros(); MAX_WHEELS];
        let mut max_torque = [0.0; MAX_WHEELS];
        let mut inertia = [0.0; MAX_WHEELS];
        for (i, axis) in [Vector3::x(), Vector3::y(), Vector3::z()].into_iter().enumerate() {
            if let (Some(a), Some(t), Some(j)) = (axes.get_mut(i), max_torque.get_mut(i), inertia.get_mut(i)) {
                (*a, *t, *j) = (axis, 0.05, 0.01);
            }
        }
        let set = WheelSetConfig { count: 3, axes, max_torque, saturation: WheelSaturation::ScaleVector };
        Self {
            period: 0.1,
            inertia: Vector3::repeat(1.0),
            sequence,
            input_limits: InputLimits::default(),
            fitted_sensors: SensorStatus { gyro: true, coarse_sun: true, ..SensorStatus::default() },
            estimator: EstimatorConfig::default(),
            wheels: Some(WheelsConfig {
                set,
                inertia,
                null_space_gain: None,
                null_space_target: NullSpaceTarget::Zero,
            }),
            max_dipole: None,
            unloading: None,
            pointing: PointingConfig { natural_frequency: 0.1, damping: 0.7, torque_limit: Vector3::repeat(0.05) },
            rate_damping: RateDampingConfig { bdot: None, wheel_gain: None },
            sun_pointing: SunPointingConfig { body_axis: -Vector3::x(), roll_rate: 0.0, search_rate: Vector3::zeros() },
            slew: SlewLimits { max_rate: DEG, max_acceleration: 0.05 * DEG, time_optimal: None },
            initial_target: Quaternion::IDENTITY,
            thrusters: None,
            engine: None,
            momentum_wheel: None,
            spin: None,
            fdir: FdirConfig::default(),
            profile_parameters: ProfileParameters::default(),
        }
    }
}

impl FswConfig {
    /// Checks what the components do not check themselves.
    ///
    /// # Errors
    /// The first inconsistent parameter.
    pub fn validate(&self) -> Result<(), ConfigError> {
        positive("period", self.period)?;
        positive3("inertia", &self.inertia)?;
        self.sequence.validate()?;
        self.estimator.validate()?;
        if let Some(w) = &self.wheels {
            w.validate()?;
        }
        if let Some(m) = self.max_dipole {
            positive("max_dipole", m)?;
        }
        if self.unloading.is_some() && (self.wheels.is_none() || self.max_dipole.is_none()) {
            return Err(ConfigError::new("unloading", Problem::Inconsistent));
        }
        if self.rate_damping.bdot.is_some() && self.max_dipole.is_none() {
            return Err(ConfigError::new("rate_damping.bdot", Problem::Inconsistent));
        }
        if self.sun_pointing.body_axis.try_normalize(1e-9).is_none() {
            return Err(ConfigError::new("sun_pointing.body_axis", Problem::Singular));
        }
        positive("slew.max_rate", self.slew.max_rate)?;
        positive("slew.max_acceleration", self.slew.max_acceleration)?;
        if self.initial_target.try_normalize().is_none() {
            return Err(ConfigError::new("initial_target", Problem::NotFinite));
        }
        validate_mission(
            self.period,
            self.thrusters.as_ref(),
            self.engine.as_ref(),
            self.momentum_wheel.as_ref(),
            self.spin.as_ref(),
        )?;
        self.fdir.validate()
    }

    /// What the profile of `mode` needs: a law other than the quaternion law, or a
    /// chosen actuation, only where a three-axis law flies; the time-optimal law its
    /// parameters (`slew.time_optimal`); a sensor-only source a star tracker (and the
    /// `direct` source a gyro); the actuation its actuators; the thruster modulation
    /// the thrusters it needs (`check_thruster_modulation`). The law's own checks run
    /// here too.
    ///
    /// # Errors
    /// `profile.law`, `profile.source` or `profile.actuation` [`Problem::Unsupported`],
    /// `profile.thrusters`, or the law's parameter.
    pub fn check_profile(&self, mode: ModeId) -> Result<(), ConfigError> {
        let profile = self.sequence.rules(mode).profile;
        let three_axis = matches!(ModeBehaviour::of(mode).controller, Controller::ThreeAxis | Controller::WheelRunUp);
        let fitted = self.fitted_sensors;
        let law_ok = match profile.law {
            LawChoice::Quaternion => true,
            LawChoice::TimeOptimal => three_axis && self.slew.time_optimal.is_some(),
            _ => three_axis,
        };
        if !law_ok {
            return Err(ConfigError::new("profile.law", Problem::Unsupported));
        }
        let p = self.pointing;
        pointing_law(self, profile.law, p.natural_frequency, p.damping)?;
        let source_ok = match profile.source {
            AttitudeSource::Mekf => true,
            AttitudeSource::Gyroless => fitted.star_tracker,
            AttitudeSource::Direct => fitted.star_tracker && fitted.gyro,
        };
        if !source_ok {
            return Err(ConfigError::new("profile.source", Problem::Unsupported));
        }
        let actuation_ok = match profile.actuation {
            Actuation::Auto => true,
            Actuation::Wheels => three_axis && self.wheels.is_some(),
            Actuation::Thrusters => three_axis && self.thrusters.is_some(),
        };
        if !actuation_ok {
            return Err(ConfigError::new("profile.actuation", Problem::Unsupported));
        }
        self.check_thruster_modulation(mode, three_axis)
    }

    /// Whether the torque of a three-axis mode with `actuation` goes to the thrusters.
    fn flies_thrusters(&self, actuation: Actuation) -> bool {
        match actuation {
            Actuation::Thrusters => self.thrusters.is_some(),
            Actuation::Auto => self.wheels.is_none() && self.thrusters.is_some(),
            Actuation::Wheels => false,
        }
    }

    /// What the profile's thruster modulation needs: `pwm` and `four_thruster` a
    /// three-axis mode whose torque goes to the thrusters; `pwpf` and `pwm` a set that
    /// pairs up (Sidi §9.2.2) when they fly; `four_thruster` a primary set of exactly
    /// four whose torques positively span (§9.5) and no redundant branch.
    ///
    /// # Errors
    /// `profile.thrusters` [`Problem::Unsupported`] (no thrusters flown),
    /// [`Problem::Inconsistent`] (a set without pairs for `pwpf`/`pwm`, or one that is
    /// not four spanning thrusters for `four_thruster`) or [`Problem::TooMany`] (a
    /// redundant branch with `four_thruster`).
    fn check_thruster_modulation(&self, mode: ModeId, three_axis: bool) -> Result<(), ConfigError> {
        let profile = self.sequence.rules(mode).profile;
        let flown = three_axis && self.flies_thrusters(profile.actuation);
        let error = |p| Err(ConfigError::new("profile.thrusters", p));
        let Some(t) = self.thrusters.as_ref().filter(|_| flown) else {
            return if profile.thrusters == ThrusterModulation::Pwpf { Ok(()) } else { error(Problem::Unsupported) };
        };
        match profile.thrusters {
            ThrusterModulation::FourThruster if t.redundant.is_some() => error(Problem::TooMany),
            ThrusterModulation::FourThruster if four_thruster_control(&t.set).is_err() => error(Problem::Inconsistent),
            ThrusterModulation::FourThruster => Ok(()),
            _ if ThrusterSelection::try_new(t.set).is_err() => error(Problem::Inconsistent),
            _ => Ok(()),
        }
    }
}
