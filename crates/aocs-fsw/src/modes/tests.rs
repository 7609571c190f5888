//! Mode manager: sequence validation, guards with hold times, timeouts, fault fallback.

use super::*;
use std::{vec, vec::Vec};

use crate::events::{EventKind, EventList, Rejection, TransitionCause};

fn transition(to: ModeId, guard: Guard, hold: f64) -> Option<Transition> {
    Some(Transition { to, guard, hold })
}

/// rate_damping -> sun_acquisition (rate < 0.01 held 10 s) -> sun_pointing (terminal);
/// every mode falls back to safe on sun loss; safe returns to rate_damping by telecommand only.
fn small_sequence() -> SequenceConfig {
    let mut seq = SequenceConfig { initial: ModeId::RateDamping, ..Default::default() };
    let mut sun_lost = FaultFlags::default();
    sun_lost.set(Fault::SunLost, true);
    *seq.rules_mut(ModeId::RateDamping).unwrap() = ModeRules {
        enabled: true,
        transitions: [transition(ModeId::SunAcquisition, Guard::RateBelow(0.01), 10.0), None, None, None],
        timeout: Some(Timeout { after: 600.0, fallback: ModeId::Safe }),
        ..Default::default()
    };
    *seq.rules_mut(ModeId::SunAcquisition).unwrap() = ModeRules {
        enabled: true,
        transitions: [
            transition(ModeId::SunPointing, Guard::AttitudeAndRateBelow { attitude: 0.035, rate: 0.002 }, 5.0),
            None,
            None,
            None,
        ],
        max_rate: Some(0.1),
        safe_on: sun_lost,
        fault_hold: 20.0,
        ..Default::default()
    };
    *seq.rules_mut(ModeId::SunPointing).unwrap() =
        ModeRules { enabled: true, terminal: true, safe_on: sun_lost, fault_hold: 20.0, ..Default::default() };
    *seq.rules_mut(ModeId::Safe).unwrap() = ModeRules { enabled: true, terminal: true, ..Default::default() };
    seq
}

fn inputs(time: f64, rate: f64, attitude_error: f64) -> GuardInputs {
    GuardInputs { time, rate, attitude_error, ..Default::default() }
}

fn transitions(events: &EventList) -> impl Iterator<Item = (ModeId, ModeId, TransitionCause)> + '_ {
    events.iter().filter_map(|e| match e.kind {
        EventKind::ModeTransition { from, to, cause } => Some((from, to, cause)),
        _ => None,
    })
}

#[test]
fn a_valid_sequence_is_accepted() {
    assert!(ModeManager::try_new(small_sequence()).is_ok());
}

#[test]
fn invalid_sequences_are_rejected_naming_the_field() {
    let mut s = small_sequence();
    s.rules_mut(ModeId::SunAcquisition).unwrap().enabled = false; // referenced but missing
    assert_eq!(ModeManager::try_new(s).unwrap_err().parameter, "transition.to");

    let mut s = small_sequence();
    s.rules_mut(ModeId::SunPointing).unwrap().terminal = false; // no way out
    assert_eq!(ModeManager::try_new(s).unwrap_err().parameter, "mode.transitions");

    let mut s = small_sequence();
    s.rules_mut(ModeId::Safe).unwrap().enabled = false;
    assert!(ModeManager::try_new(s).is_err());

    let mut s = small_sequence();
    s.rules_mut(ModeId::SunPointing).unwrap().safe_on = FaultFlags::default(); // safe unreachable
    assert_eq!(ModeManager::try_new(s).unwrap_err().parameter, "sequence.safe_reachable");

    let mut s = small_sequence();
    s.rules_mut(ModeId::RateDamping).unwrap().transitions[0] =
        transition(ModeId::SunAcquisition, Guard::RateBelow(f64::NAN), 10.0);
    assert_eq!(ModeManager::try_new(s).unwrap_err().parameter, "guard.rate");

    let mut s = small_sequence();
    s.initial = ModeId::Normal;
    assert_eq!(ModeManager::try_new(s).unwrap_err().parameter, "sequence.initial");
}

#[test]
fn a_guard_fires_only_after_holding_without_interruption() {
    let mut m = ModeManager::try_new(small_sequence()).unwrap();
    let mut ev = EventList::default();
    let dt = 0.5;
    // Rate low from t = 0 to 6 s, a blip at 6 s, then low again: 10 s hold counts from 6.5 s.
    let mut t = 0.0;
    while t < 30.0 {
        let rate = if (t - 6.0f64).abs() < 1e-9 { 0.02 } else { 0.005 };
        m.step(&inputs(t, rate, 1.0), &mut ev);
        if m.mode() == ModeId::SunAcquisition {
            break;
        }
        t += dt;
    }
    assert_eq!(m.mode(), ModeId::SunAcquisition);
    assert!((t - 16.5).abs() < 1e-9, "fired at {t}");
    let tr: Vec<_> = transitions(&ev).collect();
    assert_eq!(tr, vec![(ModeId::RateDamping, ModeId::SunAcquisition, TransitionCause::Guard(0))]);
    assert_eq!(m.time_in_mode(t + 2.0), 2.0);
}

#[test]
fn the_watchdog_falls_back_after_the_timeout() {
    let mut m = ModeManager::try_new(small_sequence()).unwrap();
    let mut ev = EventList::default();
    for i in 0..=1300 {
        m.step(&inputs(i as f64 * 0.5, 1.0, 1.0), &mut ev);
    }
    assert_eq!(m.mode(), ModeId::Safe);
    let tr: Vec<_> = transitions(&ev).collect();
    assert_eq!(tr, vec![(ModeId::RateDamping, ModeId::Safe, TransitionCause::Timeout)]);
}

#[test]
fn a_persistent_fault_sends_the_mode_to_safe_and_a_transient_one_does_not() {
    let mut m = ModeManager::try_new(small_sequence()).unwrap();
    let mut ev = EventList::default();
    m.command(ModeId::SunPointing, 0.0, &mut ev).unwrap();
    let mut lost = inputs(0.0, 0.0, 0.0);
    lost.faults.set(Fault::SunLost, true);
    // 15 s of loss (below the 20 s persistence), then recovery: stays.
    for i in 0..30 {
        m.step(&GuardInputs { time: i as f64 * 0.5, ..lost }, &mut ev);
    }
    m.step(&inputs(15.0, 0.0, 0.0), &mut ev);
    assert_eq!(m.mode(), ModeId::SunPointing);
    // Then 20 s of loss: safe, with the fault as the cause, at 20 s after onset.
    let mut fired_at = None;
    for i in 0..50 {
        let t = 16.0 + i as f64 * 0.5;
        m.step(&GuardInputs { time: t, ..lost }, &mut ev);
        if m.mode() == ModeId::Safe && fired_at.is_none() {
            fired_at = Some(t);
        }
    }
    assert_eq!(fired_at, Some(36.0));
    let last = transitions(&ev).last().unwrap();
    assert_eq!(last, (ModeId::SunPointing, ModeId::Safe, TransitionCause::Fault(Fault::SunLost)));
}

#[test]
fn a_rate_limit_violation_or_nan_is_a_fault() {
    let mut m = ModeManager::try_new(small_sequence()).unwrap();
    let mut ev = EventList::default();
    m.command(ModeId::SunAcquisition, 0.0, &mut ev).unwrap();
    // fault_hold = 20 s applies to limit violations too.
    for i in 0..=40 {
        m.step(&inputs(i as f64 * 0.5, f64::NAN, 0.0), &mut ev);
    }
    assert_eq!(m.mode(), ModeId::Safe);
    let last = transitions(&ev).last().unwrap();
    assert_eq!(last.2, TransitionCause::Fault(Fault::RateLimit));
}

#[test]
fn telecommands_outside_the_sequence_are_rejected_and_change_nothing() {
    let mut m = ModeManager::try_new(small_sequence()).unwrap();
    let mut ev = EventList::default();
    assert_eq!(m.command(ModeId::Normal, 1.0, &mut ev), Err(Rejection::ModeNotInSequence));
    assert_eq!(m.mode(), ModeId::RateDamping);
    assert!(ev.is_empty());
    m.command(ModeId::Safe, 2.0, &mut ev).unwrap();
    assert_eq!(transitions(&ev).next().unwrap().2, TransitionCause::Telecommand);
}
