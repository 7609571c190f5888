//! PWPF tests with Example 9.3.1's parameters (K = 2, τ = 0.5 s, U_on = 1, U_off = 0.1,
//! U_m = 9.5), against the closed-form on- and off-times (exact logarithms of
//! Eqs. 9.3.6 and 9.3.9).

use super::*;

const K: f64 = 2.0;
const TAU: f64 = 0.5;
const U_ON: f64 = 1.0;
const U_OFF: f64 = 0.1;
const U_M: f64 = 9.5;

fn example_9_3_1() -> Pwpf {
    Pwpf::try_new(PwpfConfig { gain: K, time_constant: TAU, u_on: U_ON, u_off: U_OFF, u_max: U_M }).unwrap()
}

fn closed_form_on(input: f64) -> f64 {
    TAU * ((K * U_M - K * input + U_ON) / (K * U_M - K * input + U_OFF)).ln()
}

fn closed_form_off(input: f64) -> f64 {
    TAU * ((K * input - U_OFF) / (K * input - U_ON)).ln()
}

/// (on-time, off-time) of the limit cycle, measured at the modulator's own switches.
fn measured_cycle(input: f64) -> (f64, f64) {
    let mut m = example_9_3_1();
    let first = m.time_to_switch(input).expect("fires");
    assert_eq!(m.step(input, first).state, input.signum() as i8);
    let on = m.time_to_switch(input).expect("switches off");
    assert_eq!(m.step(input, on).state, 0);
    let off = m.time_to_switch(input).expect("fires again");
    (on, off)
}

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

#[test]
fn sidi_example_9_3_1_no_firing_at_or_below_the_dead_zone() {
    let mut m = example_9_3_1();
    assert_eq!(m.dead_zone(), 0.5);
    for input in [0.0, 0.3, 0.5, -0.5] {
        assert_eq!(m.time_to_switch(input), None, "input {input}");
        let out = m.step(input, 1000.0);
        assert_eq!((out.on_time, out.switches), (0.0, 0), "input {input}");
    }
}

#[test]
fn sidi_example_9_3_1_minimum_pulse_and_saturation() {
    let (on, _) = measured_cycle(0.5 * (1.0 + 1e-9));
    std::eprintln!("PWPF minimum pulse {on:.6} s (book 0.02426)");
    assert!(rel(on, 0.02426) < 1e-3, "{on}");
    let m = example_9_3_1();
    assert!((m.saturation_input() - 9.55).abs() < 1e-12);
    let mut m = example_9_3_1();
    let input = 9.55 * (1.0 + 1e-9);
    let first = m.time_to_switch(input).unwrap();
    let _ = m.step(input, first);
    assert_eq!(m.time_to_switch(input), None, "stays on above saturation");
    let out = m.step(input, 100.0);
    assert_eq!((out.on_time, out.state), (100.0, 1));
    let (on, _) = measured_cycle(9.5);
    assert!(on.is_finite() && on > 1.0, "just below saturation the pulses are long: {on}");
}

#[test]
fn sidi_example_9_3_1_on_and_off_times_match_the_closed_form() {
    let (on, off) = measured_cycle(2.0);
    std::eprintln!("PWPF input 2: on {on:.6} s, off {off:.6} s (0.02895, 0.1312)");
    assert!(rel(on, 0.02895) < 1e-3 && rel(off, 0.1312) < 1e-3, "{on} {off}");
    let mut input = 0.5 * (1.0 + 1e-6);
    while input < 9.55 {
        let (on, off) = measured_cycle(input);
        assert!(rel(on, closed_form_on(input)) < 1e-3, "on at {input}: {on}");
        assert!(rel(off, closed_form_off(input)) < 1e-3, "off at {input}: {off}");
        let (on_n, off_n) = measured_cycle(-input);
        assert!(rel(on_n, on) < 1e-9 && rel(off_n, off) < 1e-9, "symmetric at {input}");
        input += 0.25;
    }
}

#[test]
fn duty_cycle_is_monotonic_in_the_input() {
    let mut last = 0.0;
    let mut input = 0.51;
    while input < 9.54 {
        let (on, off) = measured_cycle(input);
        let duty = on / (on + off);
        assert!(duty > last, "duty {duty} at {input} after {last}");
        last = duty;
        input += 0.01;
    }
}

#[test]
fn long_steps_resolve_every_switch_exactly() {
    // Steps of 0.3 s contain whole pulses (t_on = 0.029 s); the mean output must still
    // equal the limit-cycle duty cycle.
    let input = 2.0;
    let (on, off) = measured_cycle(input);
    let mut m = example_9_3_1();
    let mut total_on = 0.0;
    let mut switches = 0;
    let (dt, steps) = (0.3, 4000);
    for _ in 0..steps {
        let out = m.step(input, dt);
        total_on += out.on_time;
        switches += out.switches;
        assert!(!out.invalid);
    }
    let duty = total_on / (dt * steps as f64);
    assert!(rel(duty, on / (on + off)) < 1e-3, "{duty}");
    assert!(switches > 1000);
}

#[test]
fn parameters_and_inputs_are_checked() {
    let bad = PwpfConfig { gain: K, time_constant: TAU, u_on: 0.1, u_off: 0.1, u_max: U_M };
    assert_eq!(Pwpf::try_new(bad).unwrap_err(), ConfigError::new("u_off", Problem::Inconsistent));
    let bad = PwpfConfig { gain: K, time_constant: 0.0, u_on: U_ON, u_off: U_OFF, u_max: U_M };
    assert_eq!(Pwpf::try_new(bad).unwrap_err().parameter, "time_constant");
    let mut m = example_9_3_1();
    assert!(m.step(f64::NAN, 0.1).invalid);
    assert!(m.step(1.0, -0.1).invalid);
    assert_eq!(m.state(), (0.0, 0));
}

/// The decay kept for the fixed step and the phase durations kept between switches
/// change no bit (against a modulator that recomputes them every step), and the
/// crossing-ratio bound that spares the `log` skips exactly the steps whose next switch
/// (`time_to_switch`, with its `log`) lies beyond the step: inputs swept through the
/// dead zone, the firing range and saturation, both signs, at 0.1 s steps.
#[test]
fn the_kept_decay_and_phase_times_change_no_output() {
    let (mut kept, mut fresh) = (example_9_3_1(), example_9_3_1());
    let dt = 0.1;
    let mut switched = 0;
    for k in 0..20_000 {
        let input = 12.0 * libm::sin(k as f64 * 0.0137) * libm::cos(k as f64 * 0.0011);
        let first = kept.time_to_switch(input);
        fresh.step_decay = StepDecay::NONE;
        (fresh.on_phase.ratio, fresh.off_phase.ratio) = (f64::NAN, f64::NAN);
        let out = kept.step(input, dt);
        assert_eq!(out, fresh.step(input, dt), "step {k}");
        assert_eq!(kept.filter.to_bits(), fresh.filter.to_bits(), "step {k}");
        assert_eq!(out.switches > 0, first.is_some_and(|t| t <= dt), "step {k}: {first:?}");
        switched += usize::from(out.switches > 0);
    }
    assert!(switched > 1000, "{switched} steps switched");
}
