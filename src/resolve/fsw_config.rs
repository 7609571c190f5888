//! The scenario's `[fsw]` table and spacecraft, converted into the flight software's
//! SI [`FswConfig`] ([`fsw_config`]) and checked by `Fsw::try_new` ([`build`]).

use aocs_fsw::Vector3;
use aocs_fsw::actuation::PwmLaw;
use aocs_fsw::actuation::{BdotConfig, WheelSaturation, WheelSetConfig};
use aocs_fsw::attitude::EulerSequence;
use aocs_fsw::capacity::{MAX_TRANSITIONS_PER_MODE, MAX_WHEELS};
use aocs_fsw::estimation::{MekfConfig, RateEstimatorConfig, VectorRateConfig};
use aocs_fsw::fsw::{
    EstimatorConfig, Fsw, FswConfig, InputLimits, PointingConfig, ProfileParameters, RateDampingConfig, SlewLimits,
    SunPointingConfig, UnloadingConfig, WheelsConfig,
};
use aocs_fsw::laws::{FilteredPdConfig, IntegralConfig, LawChoice};
use aocs_fsw::modes::fdir::{DropoutConfig, FdirConfig, MonitorConfig};
use aocs_fsw::modes::{
    Actuation, AttitudeSource, Fault, FaultFlags, Guard, ModeId, ModeProfile, ModeRules, Sensor, SensorStatus,
    SequenceConfig, ThrusterModulation, Timeout, Transition,
};
use aocs_fsw::momentum::{MagneticUnloadingConfig, NullSpaceTarget, UnloadTriggerConfig};
use aocs_fsw::slew::ThreeAxisTimeOptimalConfig;

use super::consistency::{Failure, arguments};
use super::fsw_mission;
use super::units::{arcsec, deg, quaternion_321, rpm};
use crate::scenario::KeyPath;
use crate::scenario::edge::{ScenarioFile, SensorKind};
use crate::scenario::edge_fsw::{self, GuardKind, Saturation};

fn at(text: &str) -> KeyPath {
    KeyPath::parse(text)
}

fn mode(path: KeyPath, name: &str) -> Result<ModeId, Failure> {
    ModeId::from_name(name).ok_or_else(|| {
        let names: Vec<&str> = ModeId::ALL.iter().map(|m| m.name()).collect();
        (path, format!("must be a mode name ({}), got \"{name}\"", names.join(", ")))
    })
}

fn fault(path: KeyPath, name: &str) -> Result<Fault, Failure> {
    Fault::ALL.iter().copied().find(|f| f.name() == name).ok_or_else(|| {
        let names: Vec<&str> = Fault::ALL.iter().map(|f| f.name()).collect();
        (path, format!("must be a fault name ({}), got \"{name}\"", names.join(", ")))
    })
}

/// The flight software's name of a sensor.
fn sensor(kind: SensorKind) -> Sensor {
    match kind {
        SensorKind::Gyro => Sensor::Gyro,
        SensorKind::StarTracker => Sensor::StarTracker,
        SensorKind::SunSensor => Sensor::Sun,
        SensorKind::CoarseSunSensor => Sensor::CoarseSun,
        SensorKind::EarthSensor => Sensor::Earth,
        SensorKind::Magnetometer => Sensor::Magnetometer,
    }
}

fn v3(a: [f64; 3]) -> Vector3 {
    Vector3::new(a[0], a[1], a[2])
}

/// The guard of a transition, with its arguments checked against its kind.
fn guard(path: &KeyPath, t: &edge_fsw::Transition) -> Result<Guard, Failure> {
    let args: [(&str, bool); 6] = [
        ("attitude_deg", t.attitude_deg.is_some()),
        ("rate_deg_s", t.rate_deg_s.is_some()),
        ("sensor", t.sensor.is_some()),
        ("elapsed_s", t.elapsed_s.is_some()),
        ("at_s", t.at_s.is_some()),
        ("wheel_fraction", t.wheel_fraction.is_some()),
    ];
    let needs: &[&str] = match t.guard {
        GuardKind::AttitudeAndRateBelow => &["attitude_deg", "rate_deg_s"],
        GuardKind::RateBelow => &["rate_deg_s"],
        GuardKind::SensorValid => &["sensor"],
        GuardKind::ElapsedInMode => &["elapsed_s"],
        GuardKind::AtTime => &["at_s"],
        GuardKind::WheelAtSpeed => &["wheel_fraction"],
        GuardKind::BurnComplete => &[],
    };
    arguments(path, &args, needs, "this guard")?;
    let g = |v: Option<f64>| v.unwrap_or_default();
    Ok(match t.guard {
        GuardKind::AttitudeAndRateBelow => {
            Guard::AttitudeAndRateBelow { attitude: deg(g(t.attitude_deg)), rate: deg(g(t.rate_deg_s)) }
        }
        GuardKind::RateBelow => Guard::RateBelow(deg(g(t.rate_deg_s))),
        // `arguments` made sure the sensor is given.
        GuardKind::SensorValid => Guard::SensorValid(sensor(t.sensor.unwrap_or(SensorKind::Gyro))),
        GuardKind::ElapsedInMode => Guard::ElapsedInMode(g(t.elapsed_s)),
        GuardKind::AtTime => Guard::AtTime(g(t.at_s)),
        GuardKind::WheelAtSpeed => Guard::WheelAtSpeed(g(t.wheel_fraction)),
        GuardKind::BurnComplete => Guard::BurnComplete,
    })
}

fn mode_rules(path: &KeyPath, r: &edge_fsw::ModeRules) -> Result<ModeRules, Failure> {
    if r.transitions.len() > MAX_TRANSITIONS_PER_MODE {
        return Err((
            path.key("transitions"),
            format!("has {} entries, more than the capacity of {MAX_TRANSITIONS_PER_MODE}", r.transitions.len()),
        ));
    }
    let mut transitions = [None; MAX_TRANSITIONS_PER_MODE];
    for ((i, t), slot) in r.transitions.iter().enumerate().zip(transitions.iter_mut()) {
        let tp = path.key("transitions").index(i);
        *slot = Some(Transition { to: mode(tp.key("to"), &t.to)?, guard: guard(&tp, t)?, hold: t.hold_s });
    }
    let timeout = match (r.timeout_s, &r.timeout_to) {
        (Some(after), Some(to)) => Some(Timeout { after, fallback: mode(path.key("timeout_to"), to)? }),
        (None, None) => None,
        (Some(_), None) => return Err((path.key("timeout_to"), "is required with timeout_s".to_owned())),
        (None, Some(_)) => return Err((path.key("timeout_s"), "is required with timeout_to".to_owned())),
    };
    let mut safe_on = FaultFlags::default();
    for (i, name) in r.safe_on.iter().enumerate() {
        safe_on.set(fault(path.key("safe_on").index(i), name)?, true);
    }
    Ok(ModeRules {
        enabled: true,
        terminal: transitions.iter().all(Option::is_none) && timeout.is_none(),
        transitions,
        timeout,
        max_attitude_error: r.max_attitude_error_deg.map(deg),
        max_rate: r.max_rate_deg_s.map(deg),
        safe_on,
        fault_hold: r.fault_hold_s,
        profile: profile(path, r)?,
    })
}

/// The methods of a `[[fsw.modes]]` entry.
fn profile(path: &KeyPath, r: &edge_fsw::ModeRules) -> Result<ModeProfile, Failure> {
    use edge_fsw::{Actuation as A, Law, Source};
    let law = match (r.law, r.euler_sequence) {
        (Law::EulerAngle, Some(s)) => LawChoice::EulerAngle(euler_sequence(s)),
        (Law::EulerAngle, None) => {
            return Err((path.key("euler_sequence"), "is required with law = \"euler_angle\"".to_owned()));
        }
        (_, Some(_)) => return Err((path.key("euler_sequence"), "applies only to law = \"euler_angle\"".to_owned())),
        (Law::Quaternion, None) => LawChoice::Quaternion,
        (Law::Dcm, None) => LawChoice::Dcm,
        (Law::EulerAxis, None) => LawChoice::EulerAxis,
        (Law::Pid, None) => LawChoice::Pid,
        (Law::TimeOptimal, None) => LawChoice::TimeOptimal,
        (Law::FilteredPd, None) => LawChoice::FilteredPd,
    };
    let source = match r.estimator {
        Source::Mekf => AttitudeSource::Mekf,
        Source::Gyroless => AttitudeSource::Gyroless,
        Source::Direct => AttitudeSource::Direct,
    };
    let actuation = match r.actuation {
        A::Auto => Actuation::Auto,
        A::Wheels => Actuation::Wheels,
        A::Thrusters => Actuation::Thrusters,
    };
    let thrusters = match r.thrusters {
        edge_fsw::ThrusterModulation::Pwpf => ThrusterModulation::Pwpf,
        edge_fsw::ThrusterModulation::Pwm => ThrusterModulation::Pwm,
        edge_fsw::ThrusterModulation::FourThruster => ThrusterModulation::FourThruster,
    };
    Ok(ModeProfile { law, source, actuation, thrusters })
}

/// The flight software's rotation sequence of a scenario's sequence name.
pub fn euler_sequence(s: edge_fsw::Sequence) -> EulerSequence {
    use edge_fsw::Sequence as S;
    match s {
        S::S123 => EulerSequence::S123,
        S::S132 => EulerSequence::S132,
        S::S213 => EulerSequence::S213,
        S::S231 => EulerSequence::S231,
        S::S312 => EulerSequence::S312,
        S::S321 => EulerSequence::S321,
    }
}

/// The rules of the initial mode when `[fsw.modes]` lists none: it stays there, and
/// falls back to `safe` after 10 s of invalid or non-finite gyro data.
fn default_rules() -> ModeRules {
    let mut safe_on = FaultFlags::default();
    safe_on.set(Fault::GyroInvalid, true);
    safe_on.set(Fault::NonFiniteInput, true);
    ModeRules { enabled: true, terminal: true, safe_on, fault_hold: 10.0, ..ModeRules::default() }
}

fn sequence(s: &ScenarioFile) -> Result<SequenceConfig, Failure> {
    let initial = mode(at("fsw.initial_mode"), &s.fsw.initial_mode)?;
    let mut seq = SequenceConfig { initial, ..SequenceConfig::default() };
    let mut seen: Vec<ModeId> = Vec::new();
    for (i, r) in s.fsw.modes.iter().enumerate() {
        let path = at("fsw.modes").index(i);
        let id = mode(path.key("mode"), &r.mode)?;
        if seen.contains(&id) {
            return Err((path.key("mode"), format!("lists {} a second time", r.mode)));
        }
        seen.push(id);
        if let Some(slot) = seq.rules_mut(id) {
            *slot = mode_rules(&path, r)?;
        }
    }
    if s.fsw.modes.is_empty()
        && let Some(slot) = seq.rules_mut(initial)
    {
        *slot = default_rules();
    }
    if let Some(slot) = seq.rules_mut(ModeId::Safe)
        && !slot.enabled
    {
        *slot = ModeRules { enabled: true, terminal: true, ..ModeRules::default() };
    }
    Ok(seq)
}

fn wheels(s: &ScenarioFile) -> Result<Option<WheelsConfig>, Failure> {
    let w = &s.spacecraft.wheels;
    if w.len() < 3 {
        return Ok(None);
    }
    let mut set = WheelSetConfig::pyramid(0.0, 0.0);
    set.count = w.len();
    set.saturation = match s.fsw.wheels.saturation {
        Saturation::ScaleVector => WheelSaturation::ScaleVector,
        Saturation::ClipEach => WheelSaturation::ClipEach,
    };
    let mut inertia = [0.0; MAX_WHEELS];
    for (i, wheel) in w.iter().enumerate() {
        if let (Some(axis), Some(t), Some(j)) = (set.axes.get_mut(i), set.max_torque.get_mut(i), inertia.get_mut(i)) {
            *axis = v3(wheel.axis).normalize();
            *t = wheel.max_torque_nm;
            *j = wheel.inertia_kg_m2;
        }
    }
    let null_space_target = match &s.fsw.wheels.bias_speed_rpm {
        None => NullSpaceTarget::Zero,
        Some(b) if b.len() == w.len() => {
            let mut speeds = [0.0; MAX_WHEELS];
            speeds.iter_mut().zip(b).for_each(|(o, v)| *o = rpm(*v));
            NullSpaceTarget::BiasSpeed(speeds)
        }
        Some(b) => {
            return Err((
                at("fsw.wheels.bias_speed_rpm"),
                format!("must have one entry per wheel ({}), got {}", w.len(), b.len()),
            ));
        }
    };
    Ok(Some(WheelsConfig { set, inertia, null_space_gain: s.fsw.wheels.null_space_gain_per_s, null_space_target }))
}

fn fitted(s: &ScenarioFile) -> SensorStatus {
    let x = &s.spacecraft.sensors;
    SensorStatus {
        gyro: x.gyro.is_some(),
        star_tracker: x.star_tracker.is_some(),
        sun: x.sun_sensor.is_some(),
        coarse_sun: x.coarse_sun_sensor.is_some(),
        earth: x.earth_sensor.is_some(),
        magnetometer: x.magnetometer.is_some(),
    }
}

/// The fault detectors of `[fsw.fdir]`, SI.
fn fdir(f: &edge_fsw::Fdir) -> FdirConfig {
    let monitor =
        |threshold: f64, time_constant: f64, persistence: f64| MonitorConfig { threshold, time_constant, persistence };
    FdirConfig {
        gyro_check: f
            .gyro_check_deg_s
            .map(|t| monitor(deg(t), f.gyro_check_time_constant_s, f.gyro_check_persistence_s)),
        wheel_check: f.wheel_check_nm.map(|t| monitor(t, f.wheel_check_time_constant_s, f.wheel_check_persistence_s)),
        thruster_check: f
            .thruster_check_nm
            .map(|t| monitor(t, f.thruster_check_time_constant_s, f.thruster_check_persistence_s)),
        dropout: DropoutConfig {
            gyro: f.gyro_dropout_s,
            star_tracker: f.star_tracker_dropout_s,
            sun: f.sun_dropout_s,
            earth: f.earth_dropout_s,
            magnetometer: f.magnetometer_dropout_s,
        },
        reacquire_after: f.reacquire_after_s,
    }
}

/// The flight software's configuration for scenario `s` (checked by [`build`]).
///
/// # Errors
/// A name that is not a mode, fault or sensor, a guard with the wrong arguments, or a
/// section that needs hardware the spacecraft lacks.
pub fn fsw_config(s: &ScenarioFile) -> Result<FswConfig, Failure> {
    let f = &s.fsw;
    let e = &f.estimator;
    let j = s.spacecraft.inertia_kg_m2;
    let max_dipole = s.spacecraft.torquers.iter().map(|t| t.max_dipole_am2).reduce(f64::min);
    let unloading = f.unloading.as_ref().map(|u| UnloadingConfig {
        law: MagneticUnloadingConfig {
            gain: u.gain_per_s,
            nominal_momentum: v3(u.nominal_momentum_nms),
            max_dipole: max_dipole.unwrap_or(0.0),
            min_field: u.min_field_t,
        },
        trigger: UnloadTriggerConfig { start: u.start_nms, stop: u.stop_nms },
    });
    let period = 1.0 / s.sim.fsw_rate_hz;
    let config = FswConfig {
        period,
        inertia: Vector3::new(j[0][0], j[1][1], j[2][2]),
        sequence: sequence(s)?,
        input_limits: InputLimits::default(),
        fitted_sensors: fitted(s),
        estimator: EstimatorConfig {
            mekf: MekfConfig {
                gyro_angle_random_walk: deg(e.gyro_arw_deg_rt_s),
                gyro_rate_random_walk: deg(e.gyro_rrw_deg_s_rt_s),
                initial_attitude_sigma: deg(e.initial_attitude_sigma_deg),
                initial_bias_sigma: deg(e.initial_bias_sigma_deg_s),
                innovation_gate: e.innovation_gate,
            },
            star_tracker_sigma: arcsec(e.star_tracker_sigma_arcsec),
            sun_sigma: deg(e.sun_sigma_deg),
            coarse_sun_sigma: deg(e.coarse_sun_sigma_deg),
            earth_sigma: deg(e.earth_sigma_deg),
            magnetometer_sigma: deg(e.magnetometer_sigma_deg),
        },
        wheels: wheels(s)?,
        max_dipole,
        unloading,
        pointing: PointingConfig {
            natural_frequency: f.pointing.natural_frequency_rad_s,
            damping: f.pointing.damping,
            torque_limit: v3(f.pointing.torque_limit_nm),
        },
        rate_damping: RateDampingConfig {
            bdot: f
                .rate_damping
                .bdot_gain_am2_s_t
                .map(|gain| BdotConfig { gain, max_dipole: max_dipole.unwrap_or(0.0) }),
            wheel_gain: f.rate_damping.wheel_gain_nms.map(v3),
        },
        sun_pointing: SunPointingConfig {
            body_axis: v3(f.sun_pointing.body_axis),
            roll_rate: deg(f.sun_pointing.roll_rate_deg_s),
            search_rate: v3(f.sun_pointing.search_rate_deg_s.map(deg)),
        },
        slew: SlewLimits {
            max_rate: deg(f.slew.max_rate_deg_s),
            max_acceleration: deg(f.slew.max_acceleration_deg_s2),
            time_optimal: f.modes.iter().any(|m| m.law == edge_fsw::Law::TimeOptimal).then_some(
                ThreeAxisTimeOptimalConfig {
                    inertia: Vector3::new(j[0][0], j[1][1], j[2][2]),
                    torque_max: v3(f.pointing.torque_limit_nm),
                    wn: f.pointing.natural_frequency_rad_s,
                    zeta: f.pointing.damping,
                    margin: f.slew.time_optimal_margin,
                    delay: f.slew.time_optimal_delay_s,
                },
            ),
        },
        initial_target: quaternion_321(f.initial_target_euler_deg.map(deg)),
        thrusters: fsw_mission::thrusters(s, period)?,
        engine: fsw_mission::engine(s)?,
        momentum_wheel: fsw_mission::momentum_wheel(s, period)?,
        spin: fsw_mission::spin(s, period)?,
        fdir: fdir(&f.fdir),
        profile_parameters: ProfileParameters {
            integral: IntegralConfig { zero: f.pid.integral_zero_rad_s, limit_fraction: f.pid.integral_limit_fraction },
            rate_filter: RateEstimatorConfig { bandwidth: f.gyroless.bandwidth_rad_s, max_gap: f.gyroless.max_gap_s },
            vector_rate: VectorRateConfig {
                bandwidth: f.gyroless.direction_bandwidth_rad_s,
                ..VectorRateConfig::default()
            },
            filtered_pd: FilteredPdConfig {
                filter_time_constant: f.filtered_pd.filter_time_constant_s,
                integrator_zero: f.filtered_pd.integrator_zero_rad_s,
            },
            pwm: match f.thrusters.as_ref().map(|t| t.pwm.law) {
                Some(crate::scenario::edge_mission::PwmLaw::UnitImpulse) => PwmLaw::UnitImpulse,
                _ => PwmLaw::MomentumMatched,
            },
        },
    };
    if config.unloading.is_some() && (config.wheels.is_none() || config.max_dipole.is_none()) {
        return Err((at("fsw.unloading"), "needs three or more spacecraft.wheels and spacecraft.torquers".to_owned()));
    }
    if config.rate_damping.bdot.is_some() && config.max_dipole.is_none() {
        return Err((at("fsw.rate_damping.bdot_gain_am2_s_t"), "needs spacecraft.torquers".to_owned()));
    }
    Ok(config)
}

/// The flight software of `config`: the one `Fsw::try_new` of a run, with its rejection
/// at the scenario key it concerns.
///
/// # Errors
/// A configuration the flight software rejects.
pub fn build(config: FswConfig, s: &ScenarioFile) -> Result<Fsw, Failure> {
    if let Some(failure) = profile_failure(&config, s) {
        return Err(failure);
    }
    Fsw::try_new(config).map_err(|e| match e.parameter {
        "sequence.safe_reachable" => (
            at("fsw.modes"),
            "must give every mode a way to safe: safe_on, max_rate_deg_s or max_attitude_error_deg, \
             or transitions or a timeout towards a mode that has one"
                .to_owned(),
        ),
        _ => (at("fsw"), format!("is rejected by the flight software: {} {}", e.parameter, e.problem.describe())),
    })
}

/// What the `thrusters` choice of the mode entry `r` lacks, with `n` thrusters fitted.
fn thrusters_failure(problem: aocs_fsw::Problem, r: &edge_fsw::ModeRules, n: usize) -> String {
    use edge_fsw::ThrusterModulation as M;
    match (problem, r.thrusters) {
        (aocs_fsw::Problem::Unsupported, _) => format!(
            "a pwm or four_thruster mode needs thrusters: spacecraft.thrusters, [fsw.thrusters] and a three-axis \
             mode whose torque they realise (actuation = \"thrusters\", or no wheels), not {}",
            r.mode
        ),
        (aocs_fsw::Problem::TooMany, _) => {
            "four_thruster flies the primary set alone: remove the redundant branch".to_owned()
        }
        (_, M::FourThruster) => format!(
            "four_thruster needs exactly four spacecraft.thrusters whose torques positively span 3-space \
             (Sidi §9.5), not {n}"
        ),
        _ => "pwpf and pwm need opposing thruster pairs (Sidi §9.2.2); a set of four without them flies \
              thrusters = \"four_thruster\""
            .to_owned(),
    }
}

/// The first `[[fsw.modes]]` entry whose profile the spacecraft cannot fly, at the key
/// concerned, saying what it needs.
fn profile_failure(config: &FswConfig, s: &ScenarioFile) -> Option<Failure> {
    s.fsw.modes.iter().enumerate().find_map(|(i, r)| {
        let mode = ModeId::from_name(&r.mode)?;
        let e = config.check_profile(mode).err()?;
        let path = at("fsw.modes").index(i);
        Some(match e.parameter {
            "profile.law" => (
                path.key("law"),
                format!(
                    "\"{}\" does not fly in {}: the laws are for the three-axis modes",
                    config.sequence.rules(mode).profile.law.name(),
                    r.mode
                ),
            ),
            "profile.source" => {
                (path.key("estimator"), "needs a spacecraft.sensors.star_tracker (and direct a gyro too)".to_owned())
            }
            "profile.actuation" => (
                path.key("actuation"),
                format!("needs the actuators it names on the spacecraft and a three-axis mode, not {}", r.mode),
            ),
            "profile.thrusters" => {
                (path.key("thrusters"), thrusters_failure(e.problem, r, s.spacecraft.thrusters.len()))
            }
            other => (path.key("law"), format!("is rejected by the flight software: {other} {}", e.problem.describe())),
        })
    })
}
