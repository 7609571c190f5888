//! Configurations shared by the flight-software integration tests.
#![allow(dead_code, clippy::unwrap_used)]

pub mod hostile;

use aocs_fsw::Vector3;
use aocs_fsw::attitude::EulerSequence;
use aocs_fsw::fsw::{Fsw, FswConfig};
use aocs_fsw::laws::LawChoice;
use aocs_fsw::modes::fdir::MonitorConfig;
use aocs_fsw::modes::{Actuation, AttitudeSource, ModeId, ModeProfile, ModeRules, ThrusterModulation};
use aocs_fsw::slew::ThreeAxisTimeOptimalConfig;

/// `c` with every mode it can fly enabled: the extra ones terminal, falling back to
/// `safe` on the rate limit of its first mode (a mode is kept when `Fsw::try_new` accepts
/// it, i.e. its actuators and sections are configured).
pub fn all_modes(mut c: FswConfig) -> FswConfig {
    let fallback = c.sequence.rules(c.sequence.initial);
    let fallback = ModeRules { max_rate: fallback.max_rate.or(Some(0.2)), ..fallback };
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

/// `c` with a redundant thruster branch identical to its primary one and the thruster
/// check on (0.1 N·m, 0.5 s, 1 s), so that the branch switch is exercised.
pub fn redundant_thrusters(mut c: FswConfig) -> FswConfig {
    if let Some(t) = c.thrusters.as_mut() {
        t.redundant = Some(t.set);
    }
    c.fdir.thruster_check = Some(MonitorConfig { threshold: 0.1, time_constant: 0.5, persistence: 1.0 });
    c
}

/// `c` with `profile` on every enabled mode that can fly it (`Fsw::try_new` accepts it).
pub fn with_profile(mut c: FswConfig, profile: ModeProfile) -> FswConfig {
    for m in ModeId::ALL {
        if !c.sequence.is_enabled(m) {
            continue;
        }
        let before = c.sequence.rules(m).profile;
        c.sequence.rules_mut(m).unwrap().profile = profile;
        if Fsw::try_new(c).is_err() {
            c.sequence.rules_mut(m).unwrap().profile = before;
        }
    }
    c
}

/// A profile for each law, source, actuation and thruster modulation choice, paired so
/// that every choice flies: Euler-angle law on the gyroless source, DCM on the direct
/// source, Euler axis on wheels, PID on PWPF thrusters, the filtered PD on PWM
/// thrusters, time-optimal on the MEKF; and the quaternion law on the gyroless source,
/// which rate damping and sun acquisition fly too (on the rate from the measured
/// directions while the star tracker does not track). (The four-thruster selection
/// needs a set of four: `configs/four_thruster_hold.toml` flies it.)
pub fn profiles() -> [ModeProfile; 7] {
    let p = |law, source, actuation, thrusters| ModeProfile { law, source, actuation, thrusters };
    let (pwpf, pwm) = (ThrusterModulation::Pwpf, ThrusterModulation::Pwm);
    [
        p(LawChoice::EulerAngle(EulerSequence::S321), AttitudeSource::Gyroless, Actuation::Auto, pwpf),
        p(LawChoice::Dcm, AttitudeSource::Direct, Actuation::Auto, pwpf),
        p(LawChoice::EulerAxis, AttitudeSource::Mekf, Actuation::Wheels, pwpf),
        p(LawChoice::Pid, AttitudeSource::Mekf, Actuation::Thrusters, pwpf),
        p(LawChoice::FilteredPd, AttitudeSource::Mekf, Actuation::Thrusters, pwm),
        p(LawChoice::TimeOptimal, AttitudeSource::Mekf, Actuation::Auto, pwpf),
        p(LawChoice::Quaternion, AttitudeSource::Gyroless, Actuation::Auto, pwpf),
    ]
}

/// The three-axis example with a star tracker, an earth sensor and the time-optimal
/// law's parameters, so that every profile can fly on it.
fn three_axis_for_profiles() -> FswConfig {
    let mut c = FswConfig::example_three_axis();
    c.fitted_sensors.earth = true;
    c.slew.time_optimal = Some(ThreeAxisTimeOptimalConfig {
        inertia: c.inertia,
        torque_max: Vector3::repeat(0.2),
        wn: 0.1,
        zeta: 0.9,
        margin: 0.0,
        delay: 0.0,
    });
    c
}

/// The configurations the cases run, in pairs (as documented, and with every mode it
/// can fly enabled): the three example missions (the three-axis one with an earth
/// sensor fitted, the GEO one with a redundant thruster branch and the thruster check),
/// then the three-axis and GEO examples flying each of [`profiles`].
pub fn configs() -> Vec<FswConfig> {
    let mut three_axis = FswConfig::example_three_axis();
    three_axis.fitted_sensors.earth = true;
    let mut spinner = FswConfig::example_spinner();
    spinner.engine = FswConfig::example_geo().engine;
    let mut out = vec![
        FswConfig::example_three_axis(),
        all_modes(three_axis),
        FswConfig::example_geo(),
        all_modes(redundant_thrusters(FswConfig::example_geo())),
        FswConfig::example_spinner(),
        all_modes(spinner),
    ];
    for p in profiles() {
        let base =
            if p.actuation == Actuation::Thrusters { FswConfig::example_geo() } else { three_axis_for_profiles() };
        let c = with_profile(base, p);
        assert!(ModeId::ALL.iter().any(|m| c.sequence.rules(*m).profile == p), "{p:?} flies nowhere");
        out.extend([c, with_profile(all_modes(c), p)]);
    }
    out
}
