//! The structure shared by the four attitude error laws of Sidi §7.2: PD on the law's
//! error signal with stabilising rate feedback, body rates relative to the reference
//! frame (§4.7.6), feed-forward of the commanded motion (§7.3.2) and vector saturation.

use super::{PdGains, scale_into_limits};
use crate::error::{ConfigError, positive3};
use crate::{Matrix3, Vector3};

/// How much of the commanded motion is fed forward (Sidi §7.3.2, Fig. 7.3.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(u8)]
pub enum FeedForward {
    /// Pure PD regulation on the attitude error.
    #[default]
    None = 0,
    /// Add `K_d ω_com` (K1 = K_d, Eq. 7.3.10): zero error on a rate ramp.
    Rate = 1,
    /// Add `K_d ω_com + I ω̇_com` (K2 = I_s, §7.3.2, after Eq. 7.3.11): zero error on a
    /// parabola.
    RateAndAcceleration = 2,
}

/// Configuration shared by the four attitude error laws.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ErrorLawConfig {
    /// PD gains per body axis (design them with [`PdGains::design`]).
    pub gains: PdGains,
    /// Principal inertias [kg·m²], used by the acceleration feed-forward (`K2 = I`).
    pub inertia: Vector3,
    /// Which commanded terms are fed forward.
    pub feed_forward: FeedForward,
    /// Per-axis torque limit [N·m]; `None` for no limit (the §7.2.5 comparison). The
    /// whole vector is scaled so that the rotation axis is kept.
    pub torque_limit: Option<Vector3>,
}

impl ErrorLawConfig {
    /// Checks every parameter.
    ///
    /// # Errors
    /// `gains.k`/`gains.kd` (see [`PdGains::validate`]), `inertia` or `torque_limit`
    /// not finite and > 0.
    pub fn validate(&self) -> Result<(), ConfigError> {
        self.gains.validate()?;
        positive3("inertia", &self.inertia)?;
        self.torque_limit.as_ref().map_or(Ok(()), |l| positive3("torque_limit", l))
    }
}

/// The measured and commanded rates a law step needs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RateInput {
    /// Measured inertial body rate ω_BI (gyros), body axes [rad/s].
    pub body_rate: Vector3,
    /// Rate of the reference frame relative to inertial space ω_RI, reference axes
    /// [rad/s]: zero for an inertial reference, `(0, −ω_o, 0)` for the orbit frame of
    /// §4.7.2. It is removed from the body rate: `ω_BR = ω_BI − A_S ω_RI` (Eq. 4.7.1).
    pub reference_rate: Vector3,
    /// Commanded rate of the target frame relative to the reference frame, target axes
    /// [rad/s] (used with [`FeedForward::Rate`] and up).
    pub command_rate: Vector3,
    /// Commanded angular acceleration of the target frame, target axes [rad/s²] (used
    /// with [`FeedForward::RateAndAcceleration`]).
    pub command_acceleration: Vector3,
}

impl RateInput {
    /// Regulation to a fixed target in an inertial reference: only the body rate
    /// [rad/s] is non-zero.
    pub fn inertial(body_rate: Vector3) -> Self {
        Self { body_rate, ..Self::default() }
    }

    fn is_finite(&self) -> bool {
        [self.body_rate, self.reference_rate, self.command_rate, self.command_acceleration]
            .iter()
            .all(|v| v.iter().all(|x| x.is_finite()))
    }
}

/// What a law step did, for telemetry (explicit discriminants).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(u8)]
pub enum LawStatus {
    /// The torque is the unsaturated law output.
    #[default]
    Nominal = 0,
    /// The torque was scaled into the limits.
    Saturated = 1,
    /// An input (or the computed torque) was not finite: the last output is held.
    HeldNonFinite = 2,
}

/// Every term of one attitude-law step, body axes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[must_use]
pub struct LawOutput {
    /// The law's attitude error signal `e` (command minus state for small angles) \[rad\].
    pub error: Vector3,
    /// Euler-axis error angle α of the error rotation, in [0, π] \[rad\] (Eq. 7.2.11).
    pub error_angle: f64,
    /// Body rate relative to the reference frame ω_BR [rad/s].
    pub relative_rate: Vector3,
    /// `K ∘ e` [N·m].
    pub proportional: Vector3,
    /// `−K_d ∘ ω_BR` [N·m].
    pub derivative: Vector3,
    /// `K_d ∘ ω_com` in body axes [N·m] (zero unless fed forward).
    pub rate_feed_forward: Vector3,
    /// `I ∘ ω̇_com` in body axes [N·m] (zero unless fed forward).
    pub acceleration_feed_forward: Vector3,
    /// `K_i ∘ ∫e dt` [N·m] (zero but in the PID law).
    pub integral: Vector3,
    /// Sum of the terms before saturation [N·m].
    pub unsaturated: Vector3,
    /// Common saturation factor in [0, 1] [-].
    pub scale: f64,
    /// Torque to apply to the body [N·m].
    pub torque: Vector3,
    /// What happened in this step.
    pub status: LawStatus,
}

/// The attitude-independent part of a law: validated configuration and the last output.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ErrorLaw {
    config: ErrorLawConfig,
    last: LawOutput,
}

/// Geometry of one step, computed by the law from its attitude representation.
pub(crate) struct ErrorGeometry {
    /// The law's error signal [rad].
    pub error: Vector3,
    /// Euler-axis error angle [rad].
    pub angle: f64,
    /// `A_S`: reference -> body components.
    pub body_from_ref: Matrix3,
    /// `Ã = A_T A_Sᵀ`: body -> target components.
    pub target_from_body: Matrix3,
}

impl ErrorLaw {
    pub(crate) fn try_new(config: ErrorLawConfig) -> Result<Self, ConfigError> {
        config.validate()?;
        Ok(Self { config, last: LawOutput { scale: 1.0, ..LawOutput::default() } })
    }

    pub(crate) fn config(&self) -> &ErrorLawConfig {
        &self.config
    }

    /// The last output again, flagged as held (non-finite input).
    pub(crate) fn hold(&mut self) -> LawOutput {
        self.last.status = LawStatus::HeldNonFinite;
        self.last
    }

    /// One law step: `T = K e − K_d ω_BR + K_d ω_com + I ω̇_com`, scaled into the limits.
    pub(crate) fn step(&mut self, g: &ErrorGeometry, rates: &RateInput) -> LawOutput {
        self.step_with(g, rates, &Vector3::zeros())
    }

    /// [`Self::step`] with the integral term `integral` [N·m] added before the limits.
    pub(crate) fn step_with(&mut self, g: &ErrorGeometry, rates: &RateInput, integral: &Vector3) -> LawOutput {
        let finite = |m: &Matrix3| m.iter().all(|x| x.is_finite());
        let inputs_finite = rates.is_finite()
            && g.error.iter().all(|x| x.is_finite())
            && g.angle.is_finite()
            && finite(&g.body_from_ref)
            && finite(&g.target_from_body);
        if !inputs_finite {
            return self.hold();
        }
        let c = &self.config;
        let relative_rate = rates.body_rate - g.body_from_ref * rates.reference_rate;
        let (rate_ff, accel_ff) = self.feed_forward(&g.target_from_body.transpose(), rates);
        let proportional = c.gains.k.component_mul(&g.error);
        let derivative = -c.gains.kd.component_mul(&relative_rate);
        let unsaturated = proportional + derivative + rate_ff + accel_ff + integral;
        if !unsaturated.iter().all(|x| x.is_finite()) {
            return self.hold();
        }
        let limits = c.torque_limit.unwrap_or(Vector3::repeat(f64::INFINITY));
        let scaled = scale_into_limits(&unsaturated, &limits);
        self.last = LawOutput {
            error: g.error,
            error_angle: g.angle,
            relative_rate,
            proportional,
            derivative,
            rate_feed_forward: rate_ff,
            acceleration_feed_forward: accel_ff,
            integral: *integral,
            unsaturated,
            scale: scaled.scale,
            torque: scaled.value,
            status: if scaled.scale < 1.0 { LawStatus::Saturated } else { LawStatus::Nominal },
        };
        self.last
    }

    /// `(K_d ∘ ω_com, I ∘ ω̇_com)` in body axes as configured, from the commanded motion
    /// in target axes and `body_from_target = Ãᵀ` [N·m].
    fn feed_forward(&self, body_from_target: &Matrix3, rates: &RateInput) -> (Vector3, Vector3) {
        let c = &self.config;
        let rate = || c.gains.kd.component_mul(&(body_from_target * rates.command_rate));
        match c.feed_forward {
            FeedForward::None => (Vector3::zeros(), Vector3::zeros()),
            FeedForward::Rate => (rate(), Vector3::zeros()),
            FeedForward::RateAndAcceleration => {
                (rate(), c.inertia.component_mul(&(body_from_target * rates.command_acceleration)))
            }
        }
    }
}

/// Shared unit-test fixtures and checks for the four laws.
#[cfg(test)]
pub(crate) mod fixtures {
    use super::*;
    use crate::attitude::Quaternion;
    use crate::laws::LoopShape;

    /// The §7.2.5 inertia and gains (ωn = 1 rad/s, ξ = 1), optional torque limit.
    pub fn config(feed_forward: FeedForward, torque_limit: Option<Vector3>) -> ErrorLawConfig {
        let inertia = Vector3::new(1000.0, 500.0, 700.0);
        let gains = PdGains::design(&inertia, &LoopShape::uniform(1.0, 1.0)).unwrap();
        ErrorLawConfig { gains, inertia, feed_forward, torque_limit }
    }

    /// Every way a shared config can be invalid, with the parameter it must name.
    pub fn bad_configs() -> [(ErrorLawConfig, &'static str); 5] {
        let good = config(FeedForward::None, None);
        let mut k = good;
        k.gains.k.y = 0.0;
        let mut kd = good;
        kd.gains.kd.z = -1.0;
        let mut inertia = good;
        inertia.inertia.x = f64::NAN;
        let mut limit = good;
        limit.torque_limit = Some(Vector3::new(1.0, -1.0, 1.0));
        let mut limit_inf = good;
        limit_inf.torque_limit = Some(Vector3::new(1.0, 1.0, f64::INFINITY));
        [(k, "gains.k"), (kd, "gains.kd"), (inertia, "inertia"), (limit, "torque_limit"), (limit_inf, "torque_limit")]
    }

    /// A law under test, driven by quaternions whatever its representation.
    pub trait TestLaw: Sized {
        fn make(config: ErrorLawConfig) -> Result<Self, ConfigError>;
        fn step_q(&mut self, state: &Quaternion, target: &Quaternion, rates: &RateInput) -> LawOutput;
        fn step_non_finite_attitude(&mut self) -> LawOutput;
    }

    fn axis(i: usize) -> Vector3 {
        Vector3::ith(i, 1.0)
    }

    /// Implements [`TestLaw`] for a law and generates the shared acceptance checks as
    /// named tests in the calling test module.
    macro_rules! shared_law_tests {
        (
            $law:ty,
            make($c:ident) $make:block,
            step_q($l:ident, $s:ident, $t:ident, $r:ident) $step:block,
            non_finite($n:ident) $non_finite:block
        ) => {
            use $crate::laws::error_law::fixtures;
            impl fixtures::TestLaw for $law {
                fn make($c: $crate::laws::ErrorLawConfig) -> Result<Self, $crate::ConfigError> $make
                fn step_q(
                    &mut self,
                    $s: &$crate::attitude::Quaternion,
                    $t: &$crate::attitude::Quaternion,
                    $r: &$crate::laws::RateInput,
                ) -> $crate::laws::LawOutput {
                    let $l = self;
                    $step
                }
                fn step_non_finite_attitude(&mut self) -> $crate::laws::LawOutput {
                    let $n = self;
                    $non_finite
                }
            }
            #[test]
            fn torque_has_the_sign_of_a_small_error_on_each_axis() {
                fixtures::error_has_the_sign_of_the_torque::<$law>();
            }
            #[test]
            fn body_rate_is_damped_with_the_stabilising_sign() {
                fixtures::rate_is_damped::<$law>();
            }
            #[test]
            fn reference_frame_rate_is_removed_from_the_body_rate() {
                fixtures::reference_rate_is_removed::<$law>();
            }
            #[test]
            fn feed_forward_cancels_a_tracked_motion() {
                fixtures::feed_forward_cancels_a_tracked_motion::<$law>();
            }
            #[test]
            fn saturation_scales_the_whole_torque_vector() {
                fixtures::saturation_keeps_the_axis::<$law>();
            }
            #[test]
            fn non_finite_input_holds_the_last_output() {
                fixtures::non_finite_input_holds_the_last_output::<$law>();
            }
            #[test]
            fn constructor_names_the_bad_parameter() {
                fixtures::bad_configs_are_rejected::<$law>();
            }
        };
    }
    pub(crate) use shared_law_tests;

    /// Small positive (and negative) error on one axis: torque on that axis with the
    /// error's sign, magnitude K_i·angle, and no torque on the other axes.
    pub fn error_has_the_sign_of_the_torque<L: TestLaw>() {
        let c = config(FeedForward::None, None);
        let state = Quaternion::IDENTITY;
        for i in 0..3 {
            for sign in [1.0, -1.0] {
                let mut law = L::make(c).unwrap();
                let angle = sign * 1e-3;
                let target = state * Quaternion::from_axis_angle(&axis(i), angle);
                let t = law.step_q(&state, &target, &RateInput::default()).torque;
                assert_eq!(t[i].signum(), sign, "axis {i}: torque {t}");
                assert!((t[i] - c.gains.k[i] * angle).abs() < 1e-3 * (c.gains.k[i] * angle).abs(), "axis {i}: {t}");
                assert!((0..3).filter(|&j| j != i).all(|j| t[j].abs() < 1e-5 * t[i].abs()), "axis {i}: {t}");
            }
        }
    }

    /// Zero error and a body rate: `T = −K_d ω`.
    pub fn rate_is_damped<L: TestLaw>() {
        let c = config(FeedForward::None, None);
        let mut law = L::make(c).unwrap();
        let q = Quaternion::from_axis_angle(&Vector3::new(1.0, 1.0, 0.0), 0.5);
        let w = Vector3::new(0.01, -0.02, 0.03);
        let out = law.step_q(&q, &q, &RateInput::inertial(w));
        assert!((out.torque + c.gains.kd.component_mul(&w)).amax() < 1e-12, "{}", out.torque);
        assert!((out.derivative - out.torque).amax() < 1e-12);
    }

    /// A body that co-rotates with an orbit reference frame has no relative rate.
    pub fn reference_rate_is_removed<L: TestLaw>() {
        let mut law = L::make(config(FeedForward::None, None)).unwrap();
        let q = Quaternion::from_axis_angle(&Vector3::new(0.3, 1.0, -0.2), 0.4);
        let omega_ri = Vector3::new(0.0, -1.1e-3, 0.0);
        let rates = RateInput { body_rate: q.ref_to_body(&omega_ri), reference_rate: omega_ri, ..RateInput::default() };
        let out = law.step_q(&q, &q, &rates);
        assert!(out.relative_rate.amax() < 1e-15 && out.torque.amax() < 1e-12, "{}", out.torque);
    }

    /// The body follows a target that turns and accelerates: with feed-forward the
    /// rate term is cancelled and the acceleration term is `I ω̇_com`.
    pub fn feed_forward_cancels_a_tracked_motion<L: TestLaw>() {
        let q = Quaternion::from_axis_angle(&Vector3::new(-0.3, 1.0, 0.6), 0.8);
        let target = q * Quaternion::from_axis_angle(&axis(2), 0.1);
        let rate_t = Vector3::new(0.01, -0.02, 0.005);
        let accel_t = Vector3::new(1e-3, 2e-3, -3e-3);
        let body_from_target = q.dcm().0 * target.dcm().0.transpose();
        let rates = RateInput {
            body_rate: body_from_target * rate_t,
            reference_rate: Vector3::zeros(),
            command_rate: rate_t,
            command_acceleration: accel_t,
        };
        let plain = L::make(config(FeedForward::None, None)).unwrap().step_q(&q, &target, &rates);
        let c = config(FeedForward::RateAndAcceleration, None);
        let ff = L::make(c).unwrap().step_q(&q, &target, &rates);
        assert!((ff.rate_feed_forward + ff.derivative).amax() < 1e-12);
        let accel = c.inertia.component_mul(&(body_from_target * accel_t));
        assert!((ff.acceleration_feed_forward - accel).amax() < 1e-12);
        assert!((ff.torque - plain.proportional - accel).amax() < 1e-9);
        assert!(plain.rate_feed_forward == Vector3::zeros() && plain.derivative.amax() > 1.0);
        let rate_only = L::make(config(FeedForward::Rate, None)).unwrap().step_q(&q, &target, &rates);
        assert!(rate_only.acceleration_feed_forward == Vector3::zeros());
        assert!((rate_only.torque - plain.proportional).amax() < 1e-9);
    }

    /// A large error with a limit: scaled as a whole, inside the limits.
    pub fn saturation_keeps_the_axis<L: TestLaw>() {
        let limit = Vector3::new(0.5, 0.4, 0.3);
        let mut law = L::make(config(FeedForward::None, Some(limit))).unwrap();
        let target = Quaternion::from_axis_angle(&Vector3::new(1.0, -2.0, 0.7), 0.3);
        let out = law.step_q(&Quaternion::IDENTITY, &target, &RateInput::inertial(Vector3::new(0.01, 0.0, 0.0)));
        assert_eq!(out.status, LawStatus::Saturated);
        assert!(out.scale > 0.0 && out.scale < 1.0);
        assert!((0..3).all(|i| out.torque[i].abs() <= limit[i] * (1.0 + 1e-15)));
        assert!((0..3).any(|i| (out.torque[i].abs() - limit[i]).abs() < 1e-12));
        assert!((out.torque.normalize() - out.unsaturated.normalize()).amax() < 1e-12);
    }

    /// Non-finite attitude or rates hold the last output; huge finite input stays finite.
    pub fn non_finite_input_holds_the_last_output<L: TestLaw>() {
        let mut law = L::make(config(FeedForward::RateAndAcceleration, None)).unwrap();
        let target = Quaternion::from_axis_angle(&axis(0), 0.1);
        let good = law.step_q(&Quaternion::IDENTITY, &target, &RateInput::inertial(Vector3::new(0.0, 0.01, 0.0)));
        assert_eq!(good.status, LawStatus::Nominal);
        let held = law.step_non_finite_attitude();
        assert_eq!((held.status, held.torque), (LawStatus::HeldNonFinite, good.torque));
        for bad in [f64::NAN, f64::INFINITY] {
            let rates = RateInput { command_acceleration: Vector3::new(0.0, bad, 0.0), ..RateInput::default() };
            let held = law.step_q(&Quaternion::IDENTITY, &target, &rates);
            assert_eq!((held.status, held.torque), (LawStatus::HeldNonFinite, good.torque));
        }
        let huge = RateInput { body_rate: Vector3::repeat(f64::MAX), ..RateInput::default() };
        let out = law.step_q(&Quaternion::IDENTITY, &target, &huge);
        assert!(out.torque.iter().all(|x| x.is_finite()));
        let mut limited = L::make(config(FeedForward::None, Some(Vector3::repeat(1.0)))).unwrap();
        let out = limited.step_q(&Quaternion::IDENTITY, &target, &RateInput::inertial(Vector3::repeat(1e300)));
        assert!(out.torque.iter().all(|x| x.is_finite() && x.abs() <= 1.0));
    }

    pub fn bad_configs_are_rejected<L: TestLaw>() {
        for (bad, name) in bad_configs() {
            assert_eq!(L::make(bad).err().map(|e| e.parameter), Some(name));
        }
    }
}
