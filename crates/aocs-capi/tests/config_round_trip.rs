//! Every configuration is expressible in C: `FswConfig -> aocs_fsw_config -> FswConfig`
//! is the identity for the documented examples, for the test configurations with every
//! mode they can fly enabled, and for variants that set every optional section and
//! every enumeration value; the C quick-start functions return the examples; unknown
//! codes are rejected with the parameter named.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing,
    clippy::arithmetic_side_effects
)] // tests may panic

use ::aocs_fsw::actuation::WheelSaturation;
use ::aocs_fsw::attitude::EulerSequence;
use ::aocs_fsw::laws::LawChoice;
use ::aocs_fsw::modes::fdir::MonitorConfig;
use ::aocs_fsw::modes::{
    Actuation, AttitudeSource, Fault, FaultFlags, Guard, ModeProfile, ModeRules, Sensor, ThrusterModulation, Timeout,
    Transition,
};
use ::aocs_fsw::momentum::NullSpaceTarget;
use ::aocs_fsw::slew::ThreeAxisTimeOptimalConfig;
use ::aocs_fsw::spin::anc::AncAxes;
use ::aocs_fsw::spin::precession::{PairCycle, Scheme};
use ::aocs_fsw::{ConfigError, Fsw, FswConfig, ModeId, Problem, Vector3};
use aocs_capi::*;

fn round_trip(name: &str, c: &FswConfig) {
    let back = FswConfig::try_from(&aocs_fsw_config::from(c)).unwrap_or_else(|e| panic!("{name}: {e}"));
    assert_eq!(&back, c, "{name} does not round-trip");
}

/// `c` with every mode it can fly enabled, terminal, falling back to safe on a rate
/// limit (as the flight software's hostile-input test builds its configurations).
fn all_modes(mut c: FswConfig) -> FswConfig {
    let fallback = ModeRules { max_rate: Some(0.2), ..c.sequence.rules(c.sequence.initial) };
    for m in ModeId::ALL {
        let before = c.sequence.rules(m);
        if before.enabled {
            continue;
        }
        *c.sequence.rules_mut(m).unwrap() =
            ModeRules { enabled: true, terminal: true, transitions: [None; 4], timeout: None, ..fallback };
        if Fsw::try_new(c).is_err() {
            *c.sequence.rules_mut(m).unwrap() = before;
        }
    }
    c
}

/// Every optional section present and every enumeration value used somewhere.
fn variants() -> Vec<(&'static str, FswConfig)> {
    let mut out = Vec::new();

    let mut c = FswConfig::example_three_axis();
    if let Some(w) = c.wheels.as_mut() {
        w.set.saturation = WheelSaturation::ClipEach;
        w.null_space_target = NullSpaceTarget::BiasSpeed([10.0, -10.0, 10.0, -10.0, 0.0, 0.0]);
        w.null_space_gain = None;
    }
    c.slew.time_optimal = Some(ThreeAxisTimeOptimalConfig {
        inertia: c.inertia,
        torque_max: Vector3::repeat(0.2),
        wn: 0.2,
        zeta: 0.9,
        margin: 0.8,
        delay: 0.1,
    });
    c.rate_damping.bdot = None;
    c.fdir.thruster_check = Some(MonitorConfig { threshold: 0.1, time_constant: 0.5, persistence: 1.0 });
    c.fdir.dropout.earth = Some(30.0);
    c.fdir.reacquire_after = None;
    // Every guard and sensor, in the transition slots of two modes, with a gap.
    let guards = [
        Guard::AttitudeAndRateBelow { attitude: 0.01, rate: 0.001 },
        Guard::RateBelow(0.002),
        Guard::SensorValid(Sensor::Gyro),
        Guard::ElapsedInMode(5.0),
        Guard::AtTime(100.0),
        Guard::WheelAtSpeed(0.9),
        Guard::BurnComplete,
    ];
    let sensors = [Sensor::StarTracker, Sensor::Sun, Sensor::CoarseSun, Sensor::Earth, Sensor::Magnetometer];
    let t = |guard| Some(Transition { to: ModeId::Safe, guard, hold: 1.5 });
    let mut safe_on = FaultFlags::default();
    for f in Fault::ALL {
        safe_on.set(f, true);
    }
    c.sequence.rules[ModeId::Despin.index()] = ModeRules {
        enabled: false,
        terminal: false,
        transitions: [t(guards[0]), None, t(guards[1]), t(guards[2])],
        timeout: Some(Timeout { after: 7.0, fallback: ModeId::Normal }),
        max_attitude_error: Some(0.3),
        max_rate: None,
        safe_on,
        fault_hold: 2.5,
        // Every field of the profile away from its default.
        profile: ModeProfile {
            law: LawChoice::EulerAngle(EulerSequence::S312),
            source: AttitudeSource::Gyroless,
            actuation: Actuation::Thrusters,
            thrusters: ThrusterModulation::Pwm,
        },
    };
    c.profile_parameters.integral.zero = 0.02;
    c.profile_parameters.integral.limit_fraction = 0.25;
    c.profile_parameters.rate_filter.bandwidth = 2.0;
    c.profile_parameters.rate_filter.max_gap = 0.5;
    c.profile_parameters.filtered_pd.filter_time_constant = 0.7;
    c.profile_parameters.filtered_pd.integrator_zero = Some(0.05);
    c.profile_parameters.pwm = ::aocs_fsw::actuation::PwmLaw::UnitImpulse;
    c.sequence.rules[ModeId::Denutation.index()] =
        ModeRules { transitions: [t(guards[3]), t(guards[4]), t(guards[5]), t(guards[6])], ..ModeRules::default() };
    c.sequence.rules[ModeId::SpinDeltaV.index()] = ModeRules {
        transitions: sensors.map(|s| t(Guard::SensorValid(s)))[..4].try_into().unwrap(),
        ..ModeRules::default()
    };
    c.sequence.rules[ModeId::SpinUp.index()] =
        ModeRules { transitions: [t(Guard::SensorValid(sensors[4])), None, None, None], ..ModeRules::default() };
    out.push(("three-axis variant", c));

    let mut c = FswConfig::example_geo();
    if let Some(t) = c.thrusters.as_mut() {
        t.redundant = Some(t.set);
        t.pwpf = None;
    }
    out.push(("geo variant", c));

    for (name, axes, scheme) in [
        ("spinner, ANC about X, scheme B every rotation", AncAxes::X, PairCycle::EveryRotation),
        ("spinner, ANC about Y, scheme B three-rotation", AncAxes::Y, PairCycle::ThreeRotation),
    ] {
        let mut c = FswConfig::example_spinner();
        if let Some(s) = c.spin.as_mut() {
            s.anc.axes = axes;
            if let Some(p) = s.precession.as_mut() {
                p.scheme = Scheme::KickPair { separation: 0.4, precession_per_pair: 0.01, cycle: scheme };
            }
        }
        out.push((name, c));
    }
    let mut c = FswConfig::example_spinner();
    if let Some(s) = c.spin.as_mut() {
        s.precession = None;
    }
    out.push(("spinner without precession", c));
    out
}

#[test]
fn every_example_and_variant_round_trips() {
    let mut three_axis = FswConfig::example_three_axis();
    three_axis.fitted_sensors.earth = true;
    let mut spinner = FswConfig::example_spinner();
    spinner.engine = FswConfig::example_geo().engine;
    let mut configs = vec![
        ("default", FswConfig::default()),
        ("three-axis example", FswConfig::example_three_axis()),
        ("geo example", FswConfig::example_geo()),
        ("spinner example", FswConfig::example_spinner()),
        ("three-axis, all modes", all_modes(three_axis)),
        ("geo, all modes", all_modes(FswConfig::example_geo())),
        ("spinner, all modes", all_modes(spinner)),
    ];
    configs.extend(variants());
    for (name, c) in &configs {
        round_trip(name, c);
    }
    println!("{} configurations round-trip", configs.len());
}

#[test]
fn quick_start_functions_return_the_examples() {
    let cases = [
        (aocs_fsw_config_default(), FswConfig::default()),
        (aocs_fsw_config_example_three_axis(), FswConfig::example_three_axis()),
        (aocs_fsw_config_example_geo(), FswConfig::example_geo()),
        (aocs_fsw_config_example_spinner(), FswConfig::example_spinner()),
    ];
    for (c, rust) in cases {
        assert_eq!(FswConfig::try_from(&c), Ok(rust));
        assert!(Fsw::try_new(rust).is_ok());
    }
}

#[test]
fn unknown_codes_are_rejected_with_their_parameter() {
    let base = aocs_fsw_config_example_geo();
    type Mutation = Box<dyn Fn(&mut aocs_fsw_config)>;
    let cases: Vec<(&str, Mutation)> = vec![
        ("sequence.initial", Box::new(|c| c.sequence.initial = 19)),
        ("transition.to", Box::new(|c| c.sequence.rules[0].transitions[0].to = 200)),
        ("guard.kind", Box::new(|c| c.sequence.rules[0].transitions[0].guard.kind = 7)),
        ("timeout.fallback", Box::new(|c| c.sequence.rules[1].timeout.fallback = 255)),
        ("safe_on", Box::new(|c| c.sequence.rules[3].safe_on = 1 << 23)),
        ("spin.anc.axes", Box::new(|c| c.spin.anc.axes = 0)),
    ];
    for (parameter, mutate) in cases {
        let mut c = base;
        mutate(&mut c);
        c.has_spin = 1;
        let e = FswConfig::try_from(&c).unwrap_err();
        assert_eq!(e, ConfigError::new(parameter, Problem::OutOfRange));
    }
    // A code in a slot that is not used is not looked at.
    let mut c = base;
    c.sequence.rules[0].transitions[3] = aocs_transition { used: 0, to: 250, ..Default::default() };
    c.sequence.rules[2].timeout.fallback = 250;
    c.sequence.rules[2].has_timeout = 0;
    let mut expected = FswConfig::example_geo();
    expected.sequence.rules[2].timeout = None;
    assert_eq!(FswConfig::try_from(&c), Ok(expected));
    // Any non-zero byte is true.
    let mut c = base;
    c.has_engine = 0xff;
    c.fitted_sensors.gyro = 0x80;
    assert_eq!(FswConfig::try_from(&c), Ok(FswConfig::example_geo()));
}
