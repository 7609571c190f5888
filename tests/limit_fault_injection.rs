//! Closed-loop fallbacks to `safe` on `configs/leo_rw_slew.toml` through the
//! runner's closed loop and the plant's sensors: an attitude limit, a rate limit and the
//! watchdog on a mode's duration. Each bound is computed before the run from the
//! configured limit, its persistence (`fault_hold_s`) or timeout and the physics of the
//! violation; each test checks the transition's cause and that `safe` then holds −X_B on
//! the sun.
//!
//! The violations: a ground `point_at` 90 deg away sent to fine pointing instead of a
//! slew, with the spacecraft holding its fine-pointing target from the start (the
//! attitude error steps past its limit; or, with a rate limit, the law turns the body at
//! its torque limit until the rate passes the limit); and sun sensors and star tracker
//! dark from separation until after sun acquisition's timeout (the acquisition can never
//! complete, so its watchdog expires; safe acquires the sun once the sensors return).

#![allow(clippy::unwrap_used, clippy::expect_used)] // tests may panic

mod closed_loop_support;

use aocs::closed_loop::Harness;
use aocs::fsw::events::{EventKind, TransitionCause};
use aocs::fsw::modes::{Fault, ModeId};
use aocs::plant::dynamics::dcm_body_from_inertial;
use aocs::resolve::fsw_config::fsw_config;
use aocs::scenario::Scenario;
use aocs::scenario::edge::{CommandKind, SensorKind, TimelineEntry};
use nalgebra::Vector3;

const DEG: f64 = std::f64::consts::PI / 180.0;
/// When the bad command is sent: the estimator has converged [s].
const COMMAND_AT: f64 = 300.0;
/// Persistence of a limit violation before the fallback [s].
const HOLD: f64 = 10.0;
/// The safe mode's sun-pointing accuracy checked at the end [rad] (the acquisition
/// guard's 2 deg).
const SUN_WITHIN: f64 = 2.0 * DEG;

fn period(s: &Scenario) -> f64 {
    1.0 / s.edge.sim.fsw_rate_hz
}

/// The shipped scenario at rest on its fine-pointing target in fine pointing, with one
/// `point_at` to that target turned 90 deg about body X (the roll of the 3-2-1 sequence
/// is the last, body-X, rotation), and fine pointing given `limits`
/// (`max_attitude_error_deg`, `max_rate_deg_s`).
fn bad_point_at(limits: (Option<f64>, Option<f64>)) -> Scenario {
    let mut s = closed_loop_support::shipped("leo_rw_slew");
    s.edge.fsw.initial_mode = "fine_pointing".to_owned();
    s.edge.spacecraft.initial_attitude_q = Some(fsw_config(&s.edge).unwrap().initial_target.q);
    s.edge.spacecraft.initial_rate_deg_s = [0.0; 3];
    let [roll, pitch, yaw] = s.edge.fsw.initial_target_euler_deg;
    s.edge.timeline = vec![TimelineEntry {
        target_euler_deg: Some([roll + 90.0, pitch, yaw]),
        ..closed_loop_support::command(COMMAND_AT, CommandKind::PointAt)
    }];
    let fine = s.edge.fsw.modes.iter_mut().find(|m| m.mode == "fine_pointing").unwrap();
    (fine.max_attitude_error_deg, fine.max_rate_deg_s) = limits;
    fine.fault_hold_s = HOLD;
    s
}

/// Every mode transition (time, mode entered, cause) and the loop at the end.
fn transitions(s: &Scenario, duration: f64) -> (Vec<(f64, ModeId, TransitionCause)>, Harness) {
    let mut out = Vec::new();
    let sim = closed_loop_support::run(s, duration, |sim, t, cycle| {
        if !cycle {
            return;
        }
        for e in sim.last_output().telemetry.events.iter() {
            if let EventKind::ModeTransition { to, cause, .. } = e.kind {
                out.push((t, to, cause));
            }
        }
    });
    (out, sim)
}

/// The first transition to `safe` (time, cause) and the loop at the end.
fn run_to_safe(s: &Scenario, duration: f64) -> ((f64, TransitionCause), Harness) {
    let (all, sim) = transitions(s, duration);
    let safe = all.iter().find(|(_, to, _)| *to == ModeId::Safe).map(|&(t, _, c)| (t, c));
    (safe.unwrap_or_else(|| panic!("never fell back to safe: {all:?}")), sim)
}

/// Safe holds: still in safe, −X_B within [`SUN_WITHIN`] of the true sun, at rest.
fn assert_sun_held(sim: &Harness) {
    let plant = sim.plant();
    let truth = plant.sensor_truth();
    let sun = dcm_body_from_inertial(&plant.attitude()) * (truth.sun_position - truth.position).normalize();
    let off = sun.angle(&-Vector3::x());
    println!(
        "end of run: safe, -X_B {:.3} deg from the sun, rate {:.4} deg/s",
        off / DEG,
        plant.body_rate().norm() / DEG
    );
    assert_eq!(sim.fsw().mode(), ModeId::Safe);
    assert!(off < SUN_WITHIN, "{} deg", off / DEG);
    assert!(plant.body_rate().norm() < 0.05 * DEG);
}

#[test]
fn an_attitude_error_past_the_limit_falls_back_to_safe_after_its_persistence() {
    let s = bad_point_at((Some(5.0), None));
    let ((t, cause), sim) = run_to_safe(&s, COMMAND_AT + 1500.0);
    // The error steps to 90 deg at the command's cycle; the fallback follows the hold.
    let delay = t - COMMAND_AT;
    println!("attitude limit: safe {delay:.2} s after the command (hold {HOLD} s)");
    assert_eq!(cause, TransitionCause::Fault(Fault::AttitudeLimit));
    assert!(delay >= HOLD && delay <= HOLD + 2.0 * period(&s) + 1e-9, "{delay}");
    assert_sun_held(&sim);
}

/// The law saturates at `T_max` about X (the 90 deg error needs `K_p θ` far above it),
/// so the rate grows at most at `T_max / I_x` and passes `ω_max` no earlier than
/// `ω_max I_x / T_max`; the fallback comes `HOLD` later.
#[test]
fn a_rate_past_the_limit_falls_back_to_safe_after_its_persistence() {
    let omega_max = 0.5;
    let s = bad_point_at((None, Some(omega_max)));
    let torque_limit = s.edge.fsw.pointing.torque_limit_nm[0];
    let i_x = s.edge.spacecraft.inertia_kg_m2[0][0];
    let ramp = omega_max * DEG * i_x / torque_limit;
    let ((t, cause), sim) = run_to_safe(&s, COMMAND_AT + 1500.0);
    let delay = t - COMMAND_AT;
    println!("rate limit: safe {delay:.2} s after the command (ramp {ramp:.2} s + hold {HOLD} s)");
    assert_eq!(cause, TransitionCause::Fault(Fault::RateLimit));
    assert!(delay >= ramp + HOLD - 2.0 * period(&s), "{delay}");
    assert!(delay <= ramp + HOLD + 2.0 * period(&s) + 1e-9, "{delay}");
    assert_sun_held(&sim);
}

/// Sun sensors and star tracker dark from the start to 4000 s: without an attitude fix
/// or a sun the acquisition searches until its watchdog sends it to safe, exactly
/// `timeout_s` after it began (at about 180 s, so before the sensors return); safe then
/// acquires the sun on the sun sensors.
#[test]
fn the_watchdog_ends_a_sun_acquisition_that_cannot_complete() {
    let dark = 4000.0;
    let mut s = closed_loop_support::shipped("leo_rw_slew");
    s.edge.timeline.clear();
    let sensors = [SensorKind::SunSensor, SensorKind::CoarseSunSensor, SensorKind::StarTracker];
    s.edge.faults = closed_loop_support::dropouts(&sensors, 0.0, Some(dark));
    let rules = s.edge.fsw.modes.iter().find(|m| m.mode == "sun_acquisition").unwrap();
    let timeout = rules.timeout_s.unwrap();
    assert_eq!(rules.timeout_to.as_deref(), Some("safe"));
    let (all, sim) = transitions(&s, dark + 1500.0);
    println!("transitions {all:?}");
    let entered = all.iter().find(|(_, to, _)| *to == ModeId::SunAcquisition).expect("no sun acquisition").0;
    let &(t, _, cause) = all.iter().find(|(_, to, _)| *to == ModeId::Safe).expect("no fallback to safe");
    println!("watchdog: sun acquisition from {entered:.1} s, safe at {t:.1} s (timeout {timeout} s)");
    assert_eq!(cause, TransitionCause::Timeout);
    assert!((t - entered - timeout).abs() <= period(&s) + 1e-9, "{}", t - entered);
    assert!(t < dark, "the watchdog must fire while the sensors are dark");
    assert_sun_held(&sim);
}
