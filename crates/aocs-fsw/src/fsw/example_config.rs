//! A complete, documented example configuration: a small three-axis LEO spacecraft with
//! four skewed reaction wheels, magnetic torquers and a star tracker. Embedders start
//! from it; tests and the embedding example use it.

use super::{
    EstimatorConfig, FswConfig, InputLimits, PointingConfig, RateDampingConfig, SlewLimits, SunPointingConfig,
    UnloadingConfig, WheelsConfig,
};
use crate::Vector3;
use crate::actuation::{BdotConfig, WheelSetConfig};
use crate::attitude::Quaternion;
use crate::capacity::MAX_WHEELS;
use crate::modes::fdir::{DropoutConfig, FdirConfig, MonitorConfig};
use crate::modes::{
    Fault, FaultFlags, Guard, ModeId, ModeProfile, ModeRules, SensorStatus, SequenceConfig, Timeout, Transition,
};
use crate::momentum::{MagneticUnloadingConfig, NullSpaceTarget, UnloadTriggerConfig};

const DEG: f64 = core::f64::consts::PI / 180.0;

impl FswConfig {
    /// The example spacecraft: principal inertia (120, 100, 80) kg·m², four wheels of the
    /// book's pyramid (Fig. 7.3.5, β = 35.26°), 0.2 N·m and 0.05 kg·m² each, 50 A·m²
    /// torquers, a 5 arcsec star tracker, a 10 Hz cycle.
    ///
    /// Sequence: `rate_damping` (B-dot and wheel rate feedback) → `sun_acquisition` once
    /// the rate is below 0.05°/s for 60 s → `fine_pointing` once the sun is within 2° and
    /// the rate below 0.05°/s for 60 s. `slew` is entered by telecommand and returns to
    /// `fine_pointing` within 0.05° and 0.01°/s held 10 s. Every mode but `safe` falls
    /// back to `safe` above 10°/s, and the pointing modes on a star-tracker outage of
    /// 600 s; `safe` (sun-safe search) waits for the ground.
    ///
    /// Fault detection ([`FdirConfig`]): a gyro disagreeing with the star tracker by more
    /// than 0.05°/s (τ = 1 s) for 5 s has its bias re-estimated; a wheel whose torque
    /// residual exceeds 0.02 N·m (10 % of its limit, τ = 0.5 s) for 1 s is isolated; the
    /// gyro may drop out for 1 s, the star tracker and magnetometer for 60 s, the sun
    /// sensors for 60 s outside eclipse; a star tracker rejected for 10 s re-initialises
    /// the estimator.
    pub fn example_three_axis() -> Self {
        let inertia = Vector3::new(120.0, 100.0, 80.0);
        let mut set = WheelSetConfig::pyramid(libm::atan(libm::sqrt(0.5)), 0.2);
        set.max_torque = [0.2, 0.2, 0.2, 0.2, 0.0, 0.0];
        let mut inertia_w = [0.0; MAX_WHEELS];
        inertia_w.iter_mut().take(4).for_each(|j| *j = 0.05);
        Self {
            period: 0.1,
            inertia,
            sequence: example_sequence(),
            input_limits: InputLimits::default(),
            fitted_sensors: SensorStatus {
                gyro: true,
                star_tracker: true,
                sun: true,
                coarse_sun: true,
                earth: false,
                magnetometer: true,
            },
            estimator: EstimatorConfig::default(),
            wheels: Some(WheelsConfig {
                set,
                inertia: inertia_w,
                null_space_gain: Some(0.01),
                null_space_target: NullSpaceTarget::Zero,
            }),
            max_dipole: Some(50.0),
            unloading: Some(UnloadingConfig {
                law: MagneticUnloadingConfig {
                    gain: 0.005,
                    nominal_momentum: Vector3::zeros(),
                    max_dipole: 50.0,
                    min_field: 1e-6,
                },
                trigger: UnloadTriggerConfig { start: 1.0, stop: 0.2 },
            }),
            pointing: PointingConfig { natural_frequency: 0.1, damping: 0.9, torque_limit: Vector3::repeat(0.2) },
            rate_damping: RateDampingConfig {
                bdot: Some(BdotConfig { gain: 5.0e5, max_dipole: 50.0 }),
                wheel_gain: Some(inertia * 0.05),
            },
            sun_pointing: SunPointingConfig {
                body_axis: -Vector3::x(),
                roll_rate: 0.0,
                search_rate: Vector3::new(0.0, 0.0, 0.5 * DEG),
            },
            // 78 % of the X-axis torque authority (0.2 N·m / 120 kg·m²) leaves margin for feedback.
            slew: SlewLimits { max_rate: 3.0 * DEG, max_acceleration: 0.075 * DEG, time_optimal: None },
            initial_target: Quaternion::IDENTITY,
            thrusters: None,
            engine: None,
            momentum_wheel: None,
            spin: None,
            fdir: FdirConfig {
                gyro_check: Some(MonitorConfig { threshold: 0.05 * DEG, time_constant: 1.0, persistence: 5.0 }),
                wheel_check: Some(MonitorConfig { threshold: 0.02, time_constant: 0.5, persistence: 1.0 }),
                thruster_check: None,
                dropout: DropoutConfig {
                    gyro: Some(1.0),
                    star_tracker: Some(60.0),
                    sun: Some(60.0),
                    earth: None,
                    magnetometer: Some(60.0),
                },
                reacquire_after: Some(10.0),
            },
            profile_parameters: super::ProfileParameters::default(),
        }
    }
}

fn rules(transitions: [Option<Transition>; 4], timeout: Option<Timeout>, safe_on: FaultFlags) -> ModeRules {
    ModeRules {
        enabled: true,
        terminal: transitions.iter().all(Option::is_none) && timeout.is_none(),
        transitions,
        timeout,
        max_attitude_error: None,
        max_rate: Some(10.0 * DEG),
        safe_on,
        fault_hold: 600.0,
        profile: ModeProfile::default(),
    }
}

fn example_sequence() -> SequenceConfig {
    let mut tracker = FaultFlags::default();
    tracker.set(Fault::StarTrackerInvalid, true);
    let none = FaultFlags::default();
    let go = |to, guard, hold| Some(Transition { to, guard, hold });
    let mut seq = SequenceConfig { initial: ModeId::RateDamping, ..SequenceConfig::default() };
    let table = [
        (
            ModeId::RateDamping,
            rules([go(ModeId::SunAcquisition, Guard::RateBelow(0.05 * DEG), 60.0), None, None, None], None, none),
        ),
        (
            ModeId::SunAcquisition,
            rules(
                [
                    go(
                        ModeId::FinePointing,
                        Guard::AttitudeAndRateBelow { attitude: 2.0 * DEG, rate: 0.05 * DEG },
                        60.0,
                    ),
                    None,
                    None,
                    None,
                ],
                Some(Timeout { after: 3600.0, fallback: ModeId::Safe }),
                none,
            ),
        ),
        (ModeId::FinePointing, rules([None; 4], None, tracker)),
        (
            ModeId::Slew,
            rules(
                [
                    go(
                        ModeId::FinePointing,
                        Guard::AttitudeAndRateBelow { attitude: 0.05 * DEG, rate: 0.01 * DEG },
                        10.0,
                    ),
                    None,
                    None,
                    None,
                ],
                Some(Timeout { after: 1800.0, fallback: ModeId::Safe }),
                tracker,
            ),
        ),
        (ModeId::Safe, ModeRules { enabled: true, terminal: true, ..ModeRules::default() }),
    ];
    for (mode, r) in table {
        if let Some(slot) = seq.rules_mut(mode) {
            *slot = r;
        }
    }
    seq
}
