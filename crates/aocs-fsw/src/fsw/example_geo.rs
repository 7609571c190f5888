//! Example configurations of the two other mission classes: the geostationary
//! communications satellite of Sidi §1.2 (Table 1.1 sequence) and a slowly spinning
//! survey spacecraft precessed by gas-jet kicks (Reasenberg TM98-05).

use super::{
    EngineConfig, EstimatorConfig, FswConfig, InputLimits, MomentumWheelConfig, PointingConfig, PrecessionSetup,
    RateDampingConfig, SlewLimits, SpinConfig, SunPointingConfig, ThrustersConfig,
};
use crate::Vector3;
use crate::actuation::{MAX_THRUSTERS, PwpfConfig, Thruster, ThrusterSetConfig};
use crate::attitude::Quaternion;
use crate::bias::analysis::{BiasVehicle, BiasVehicleConfig};
use crate::bias::pitch::PitchConfig;
use crate::bias::whecon::{WheconConfig, WheconGains, WheconSpec, design_whecon};
use crate::estimation::MekfConfig;
use crate::modes::{
    Fault, FaultFlags, Guard, ModeId, ModeProfile, ModeRules, SensorStatus, SequenceConfig, Timeout, Transition,
};
use crate::momentum::{ThrusterDumpingConfig, UnloadTriggerConfig};
use crate::spin::anc::{AncAxes, AncConfig};
use crate::spin::despin::DespinConfig;
use crate::spin::precession::{MAX_JETS, PrecessionConfig, Scheme};

const DEG: f64 = core::f64::consts::PI / 180.0;
const ARCSEC: f64 = DEG / 3600.0;
/// GEO orbit rate [rad/s] (one sidereal day).
const GEO_ORBIT_RATE: f64 = 7.2921e-5;

/// Principal inertia of the GEO example [kg·m²] (1.5 × 2 m body with its arrays).
const GEO_INERTIA: Vector3 = Vector3::new(1800.0, 1000.0, 2000.0);
/// Momentum-wheel bias [N·m·s] (Sidi §1.2.1: 35 N·m·s).
const GEO_BIAS: f64 = 35.0;

/// Six 10 N thrusters at 1 m arms, one per signed body axis: slots 0/1 torque ±X, 2/3
/// ±Y, 4/5 ±Z (`force` \[N\] each).
pub fn six_thruster_set(force: f64) -> [Thruster; MAX_THRUSTERS] {
    let layout = [
        (Vector3::z(), -Vector3::y()),
        (Vector3::z(), Vector3::y()),
        (Vector3::z(), Vector3::x()),
        (Vector3::z(), -Vector3::x()),
        (Vector3::x(), Vector3::y()),
        (Vector3::x(), -Vector3::y()),
    ];
    let mut set = [Thruster::default(); MAX_THRUSTERS];
    for (slot, (position, direction)) in set.iter_mut().zip(layout) {
        *slot = Thruster { position, direction, force };
    }
    set
}

/// WHECON gains of the GEO example (Sidi §8.3.2 design for a 5e-6 N·m roll torque,
/// 0.05° roll, ξ = 0.7); a failed design gives NaN gains, which `Fsw::try_new` rejects.
fn geo_whecon() -> WheconGains {
    let vehicle = BiasVehicle::try_new(BiasVehicleConfig {
        roll_inertia: GEO_INERTIA.x,
        yaw_inertia: GEO_INERTIA.z,
        momentum_bias: GEO_BIAS,
        orbit_rate: GEO_ORBIT_RATE,
    });
    let spec = WheconSpec { torque_x: 5e-6, roll_error: 0.05 * DEG, damping: 0.7 };
    vehicle.and_then(|v| design_whecon(&v, &spec)).unwrap_or(WheconGains {
        kx: f64::NAN,
        kxd: f64::NAN,
        a_psi: f64::NAN,
        natural_frequencies: (f64::NAN, f64::NAN),
    })
}

impl FswConfig {
    /// The geostationary communications satellite of Sidi §1.2: principal inertia
    /// (1800, 1000, 2000) kg·m², a 420 N apogee engine (I_sp 320 s, 2500 kg at
    /// separation), six 10 N thrusters at 1 m arms (2 ms minimum on-time, PWPF per
    /// axis), a 35 N·m·s momentum wheel on +Y_B (bias along −Y_B), gyros, fine and coarse
    /// sun sensors on −X_B and an earth sensor on +Z_B (0.03° noise). 10 Hz cycle.
    ///
    /// The sequence is Table 1.1 with on-board time 0 at separation: `standby` to
    /// T_sep + 9 min, `rate_damping` to T_sep + 10 min 20 s, `sun_acquisition` (−X_B to
    /// the sun within 2° and 0.05°/s for 10 s) then `sun_pointing` with the 0.5°/s roll,
    /// where the cruise waits for the ground. Ground commands start `gyro_calibration`
    /// (90 min, events 9-10), which leads to `earth_acquisition`; `apogee_boost`
    /// (telecommanded ignition, delta-V loaded from the ground) returns to
    /// `earth_acquisition` when the burn is complete, and the ground commands sun
    /// acquisition (event 15). In GEO the ground commands `geo_earth_acquisition`
    /// (event 32) and `wheel_run_up` (event 33); the wheel at 99.9 % of its bias for
    /// 5 min leads to `station_keeping` (event 35) and roll and pitch within 0.1° with
    /// the rate within 0.01°/s for 5 min to `normal` (event 36). `earth_acquisition`
    /// with the wheel at speed (a return from `safe`) goes to `station_keeping` after
    /// 10 min. Every mode falls back to `safe` above 5°/s; `normal` and
    /// `station_keeping` on an earth-sensor outage of 60 s; the apogee boost beyond 2°
    /// of attitude error for 5 s.
    pub fn example_geo() -> Self {
        let inertia = GEO_INERTIA;
        let gyro_arw = 3e-6;
        let mut config = Self::example_three_axis();
        config.inertia = inertia;
        config.sequence = geo_sequence();
        config.input_limits = InputLimits::default();
        config.fitted_sensors = SensorStatus {
            gyro: true,
            star_tracker: false,
            sun: true,
            coarse_sun: true,
            earth: true,
            magnetometer: false,
        };
        config.estimator = EstimatorConfig {
            mekf: MekfConfig {
                gyro_angle_random_walk: gyro_arw,
                gyro_rate_random_walk: 1e-10,
                initial_attitude_sigma: 0.05,
                initial_bias_sigma: 10.0 * DEG / 3600.0,
                innovation_gate: 1.0e3,
            },
            star_tracker_sigma: 10.0 * ARCSEC,
            sun_sigma: 0.006 * DEG,
            coarse_sun_sigma: 1.0 * DEG,
            earth_sigma: 0.03 * DEG,
            magnetometer_sigma: 1.0 * DEG,
        };
        config.wheels = None;
        config.max_dipole = None;
        config.unloading = None;
        config.pointing = PointingConfig { natural_frequency: 0.5, damping: 0.7, torque_limit: Vector3::repeat(8.0) };
        config.rate_damping = RateDampingConfig { bdot: None, wheel_gain: Some(inertia * 0.2) };
        config.sun_pointing = SunPointingConfig {
            body_axis: -Vector3::x(),
            roll_rate: 0.5 * DEG,
            search_rate: Vector3::new(0.0, 0.0, 0.5 * DEG),
        };
        config.slew = SlewLimits { max_rate: 2.0 * DEG, max_acceleration: 0.2 * DEG, time_optimal: None };
        config.initial_target = Quaternion::IDENTITY;
        let pwpf = PwpfConfig { gain: 1.0, time_constant: 0.1, u_on: 0.15, u_off: 0.05, u_max: 10.0 };
        config.thrusters = Some(ThrustersConfig {
            set: ThrusterSetConfig {
                count: 6,
                thrusters: six_thruster_set(10.0),
                sample_time: config.period,
                min_on_time: 0.002,
            },
            pwpf: Some([pwpf; 3]),
            redundant: None,
        });
        config.engine = Some(EngineConfig {
            thrust: 420.0,
            specific_impulse: 320.0,
            standard_gravity: 9.81,
            initial_mass: 2500.0,
            delta_v: 490.0,
            max_duration: 3600.0,
        });
        config.momentum_wheel = Some(geo_momentum_wheel(inertia, config.period));
        config.spin = None;
        config
    }

    /// A slowly spinning survey spacecraft (Reasenberg TM98-05's class): I₁ = 1000,
    /// I₃ = 1250 kg·m², 12 rev/day about +Z_B, six 0.02 N·m jets (slots 0-3 transverse
    /// ±X, ±Y; 4-5 ±Z), a star tracker and gyros, a 10 Hz cycle.
    ///
    /// Sequence: `spin_up` to 12 rev/day (rate error below 0.5 % for 60 s), then
    /// `spin_precession`: 0.5° per revolution for 10 revolutions by scheme A (ν = 90°,
    /// 25 kick intervals) with the sun as the memo's inertial Z, and `standby` (coasting)
    /// when the plan is flown. Every mode falls back to `safe` above 1°/s.
    pub fn example_spinner() -> Self {
        let inertia = Vector3::new(1000.0, 1000.0, 1250.0);
        let spin_rate = 2.0 * core::f64::consts::PI / 7200.0;
        let mut config = Self::example_geo();
        config.inertia = inertia;
        config.sequence = spinner_sequence(spin_rate);
        config.fitted_sensors = SensorStatus {
            gyro: true,
            star_tracker: true,
            sun: false,
            coarse_sun: false,
            earth: false,
            magnetometer: false,
        };
        config.estimator.star_tracker_sigma = 5.0 * ARCSEC;
        config.pointing = PointingConfig { natural_frequency: 0.02, damping: 0.7, torque_limit: Vector3::repeat(0.02) };
        config.rate_damping = RateDampingConfig { bdot: None, wheel_gain: Some(inertia * 0.01) };
        config.thrusters = Some(ThrustersConfig {
            set: ThrusterSetConfig {
                count: 6,
                thrusters: six_thruster_set(0.02),
                sample_time: config.period,
                min_on_time: 0.01,
            },
            pwpf: None,
            redundant: None,
        });
        config.engine = None;
        config.momentum_wheel = None;
        config.spin = Some(spinner(inertia, spin_rate, config.period));
        config
    }
}

fn geo_momentum_wheel(inertia: Vector3, period: f64) -> MomentumWheelConfig {
    // Pitch bandwidth 0.05 rad/s, ξ = 0.7 (Eq. 8.8.10 gains K_y = I_y ω², k_yd = 2ξωI_y).
    let wn = 0.05;
    MomentumWheelConfig {
        index: 0,
        axis: Vector3::y(),
        inertia: 0.07,
        max_torque: 0.1,
        nominal_momentum: -GEO_BIAS,
        run_up_torque: GEO_BIAS / 900.0,
        pitch: PitchConfig {
            proportional: inertia.y * wn * wn,
            derivative: 2.0 * 0.7 * wn * inertia.y,
            filter_corner: 0.3,
        },
        whecon: WheconConfig { gains: geo_whecon(), filter_corner: 0.2 },
        dumping: ThrusterDumpingConfig {
            axis: Vector3::y(),
            nominal_momentum: -GEO_BIAS,
            trigger: UnloadTriggerConfig { start: 0.03 * GEO_BIAS, stop: 0.005 * GEO_BIAS },
            max_impulse: 0.1,
            pulse_interval: 60.0,
            sample_time: period,
        },
        modulator: [PwpfConfig::impulse_bit(0.02, 10.0); 3],
    }
}

fn spinner(inertia: Vector3, spin_rate: f64, period: f64) -> SpinConfig {
    let torque = 0.02;
    let nutation = (inertia.z / inertia.x - 1.0) * spin_rate;
    let mut jets = [[0.0; 2]; MAX_JETS];
    let mut jet_thrusters = [0; MAX_JETS];
    for (k, (jet, slot)) in jets.iter_mut().zip(jet_thrusters.iter_mut()).take(4).enumerate() {
        // Slots 0-3 of the six-thruster set torque +X, -X, +Y, -Y.
        *jet = [[torque, 0.0], [-torque, 0.0], [0.0, torque], [0.0, -torque]].get(k).copied().unwrap_or_default();
        *slot = k;
    }
    SpinConfig {
        spin_rate,
        spin_time_constant: 2.0,
        max_spin_torque: torque,
        anc: AncConfig {
            band_low: 0.5 * nutation,
            band_high: 2.0 * nutation,
            torque,
            on_threshold: 1e-5,
            off_threshold: 2e-6,
            sample_time: period,
            axes: AncAxes::Both,
        },
        despin: DespinConfig { torque: Vector3::repeat(torque), dead_zone: Vector3::repeat(1e-4) },
        precession: Some(PrecessionSetup {
            planner: PrecessionConfig {
                transverse_inertia: inertia.x,
                spin_inertia: inertia.z,
                spin_rate,
                jets,
                jet_count: 4,
                // No minimum in the allocation: with jets 90° apart a kick near a jet
                // axis needs a short pulse on its neighbour, which the planner would
                // otherwise reject (the flown on-times are the planner's).
                minimum_on_time: 0.0,
            },
            jet_thrusters,
            scheme: Scheme::SmallKicks {
                kick_angle: 0.5 * core::f64::consts::PI,
                precession_per_rotation: 0.5 * DEG,
                intervals: 25,
            },
            lead_time: 60.0,
        }),
    }
}

/// Rules of one mode: up to four transitions, a timeout, the faults that send it to
/// `safe`, the rate limit [rad/s].
fn rules(
    transitions: &[(ModeId, Guard, f64)],
    timeout: Option<Timeout>,
    safe_on: FaultFlags,
    max_rate: f64,
) -> ModeRules {
    let mut slots = [None; 4];
    for (slot, &(to, guard, hold)) in slots.iter_mut().zip(transitions) {
        *slot = Some(Transition { to, guard, hold });
    }
    ModeRules {
        enabled: true,
        terminal: transitions.is_empty() && timeout.is_none(),
        transitions: slots,
        timeout,
        max_attitude_error: None,
        max_rate: Some(max_rate),
        safe_on,
        fault_hold: 60.0,
        profile: ModeProfile::default(),
    }
}

fn install(seq: &mut SequenceConfig, table: &[(ModeId, ModeRules)]) {
    for (mode, r) in table {
        if let Some(slot) = seq.rules_mut(*mode) {
            *slot = *r;
        }
    }
}

fn geo_sequence() -> SequenceConfig {
    let mut earth = FaultFlags::default();
    earth.set(Fault::EarthLost, true);
    let none = FaultFlags::default();
    let limit = 5.0 * DEG;
    let to_safe = |after| Some(Timeout { after, fallback: ModeId::Safe });
    let mut boost = rules(&[(ModeId::EarthAcquisition, Guard::BurnComplete, 0.0)], to_safe(4000.0), none, limit);
    boost.max_attitude_error = Some(2.0 * DEG);
    boost.fault_hold = 5.0;
    let mut seq = SequenceConfig { initial: ModeId::Standby, ..SequenceConfig::default() };
    install(
        &mut seq,
        &[
            (ModeId::Standby, rules(&[(ModeId::RateDamping, Guard::AtTime(540.0), 0.0)], None, none, 1.0)),
            (
                ModeId::RateDamping,
                rules(&[(ModeId::SunAcquisition, Guard::AtTime(620.0), 0.0)], to_safe(600.0), none, limit),
            ),
            (
                ModeId::SunAcquisition,
                rules(
                    &[(
                        ModeId::SunPointing,
                        Guard::AttitudeAndRateBelow { attitude: 2.0 * DEG, rate: 0.05 * DEG },
                        10.0,
                    )],
                    to_safe(1800.0),
                    none,
                    limit,
                ),
            ),
            (ModeId::SunPointing, rules(&[], None, none, limit)),
            (
                ModeId::GyroCalibration,
                rules(&[(ModeId::EarthAcquisition, Guard::ElapsedInMode(5400.0), 0.0)], None, none, limit),
            ),
            (
                ModeId::EarthAcquisition,
                rules(&[(ModeId::StationKeeping, Guard::WheelAtSpeed(0.9), 600.0)], None, none, limit),
            ),
            (ModeId::ApogeeBoost, boost),
            (ModeId::GeoEarthAcquisition, rules(&[], None, none, limit)),
            (
                ModeId::WheelRunUp,
                rules(&[(ModeId::StationKeeping, Guard::WheelAtSpeed(0.999), 300.0)], to_safe(1800.0), none, limit),
            ),
            (
                ModeId::StationKeeping,
                rules(
                    &[(ModeId::Normal, Guard::AttitudeAndRateBelow { attitude: 0.1 * DEG, rate: 0.01 * DEG }, 300.0)],
                    to_safe(7200.0),
                    earth,
                    limit,
                ),
            ),
            (ModeId::Normal, rules(&[], None, earth, limit)),
            (ModeId::Safe, ModeRules { enabled: true, terminal: true, ..ModeRules::default() }),
        ],
    );
    seq
}

fn spinner_sequence(spin_rate: f64) -> SequenceConfig {
    let none = FaultFlags::default();
    let limit = 1.0 * DEG;
    let mut seq = SequenceConfig { initial: ModeId::SpinUp, ..SequenceConfig::default() };
    install(
        &mut seq,
        &[
            (
                ModeId::SpinUp,
                rules(
                    &[(ModeId::SpinPrecession, Guard::RateBelow(0.005 * spin_rate), 60.0)],
                    Some(Timeout { after: 3600.0, fallback: ModeId::Safe }),
                    none,
                    limit,
                ),
            ),
            (
                ModeId::SpinPrecession,
                rules(
                    &[(ModeId::Standby, Guard::BurnComplete, 0.0)],
                    Some(Timeout { after: 80_000.0, fallback: ModeId::Safe }),
                    none,
                    limit,
                ),
            ),
            (ModeId::Standby, rules(&[], None, none, limit)),
            (ModeId::Safe, ModeRules { enabled: true, terminal: true, ..ModeRules::default() }),
        ],
    );
    seq
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fsw::Fsw;

    #[test]
    fn the_examples_build_and_name_their_bad_parameters() {
        assert!(Fsw::try_new(FswConfig::example_geo()).is_ok());
        assert!(Fsw::try_new(FswConfig::example_spinner()).is_ok());
        let g = geo_whecon();
        assert!(g.kx > 0.0 && g.kxd > 0.0 && g.a_psi > 0.0);
        let mut c = FswConfig::example_geo();
        if let Some(e) = c.engine.as_mut() {
            e.specific_impulse = 0.0;
        }
        assert_eq!(Fsw::try_new(c).unwrap_err().parameter, "engine.specific_impulse");
        let mut c = FswConfig::example_geo();
        if let Some(w) = c.momentum_wheel.as_mut() {
            w.run_up_torque = 1.0;
        }
        assert_eq!(Fsw::try_new(c).unwrap_err().parameter, "momentum_wheel.run_up_torque");
        let mut c = FswConfig::example_geo();
        c.engine = None;
        assert_eq!(Fsw::try_new(c).unwrap_err().parameter, "apogee_boost");
        let mut c = FswConfig::example_spinner();
        if let Some(p) = c.spin.as_mut().and_then(|s| s.precession.as_mut()) {
            p.jet_thrusters[0] = 9;
        }
        assert_eq!(Fsw::try_new(c).unwrap_err().parameter, "spin.precession.jet_thrusters");
        let mut c = FswConfig::example_geo();
        if let Some(t) = c.thrusters.as_mut() {
            t.set.sample_time = 0.5;
        }
        assert_eq!(Fsw::try_new(c).unwrap_err().parameter, "thrusters.set.sample_time");
    }
}
